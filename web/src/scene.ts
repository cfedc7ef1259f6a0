// The 3D scene: the swarm in the simulation's local frame around its reference point.
// NED (north, east, down; metres) maps to three.js's y-up frame as x = east, y = up = -down,
// z = south = -north (right-handed), so the map's north points into the screen at the start.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { CSS2DObject, CSS2DRenderer } from "three/examples/jsm/renderers/CSS2DRenderer.js";
import { ALIVE, Frame, PlayerFrame, PlayerInfo, Side } from "./protocol";

export const SIDE_COLOURS: Record<Side, number> = {
  blue: 0x3b82f6, red: 0xef4444, yellow: 0xeab308, cyan: 0x06b6d4, gray: 0x9ca3af, white: 0xf3f4f6,
};
const SELECTED_COLOUR = 0xf97316;
const SECOND_COLOUR = 0xa855f7;
const TRAIL_POINTS = 60;
const MAX_LABELS = 100;
export const ALIGN_S = 20; // seconds of flight the alignment vector is drawn as

// ?aa=0 turns antialiasing off (it costs most of a software renderer's time).
const SOFTWARE_HINT = new URLSearchParams(window.location.search).get("aa") === "0";

export function nedToThree(n: number, e: number, d: number, out = new THREE.Vector3()): THREE.Vector3 {
  return out.set(e, -d, -n);
}

// A small delta-wing aircraft in body axes (x forward, y right, z down), one unit long.
function aircraftGeometry(): THREE.BufferGeometry {
  const v = [
    // wing: nose, right tip, tail centre, left tip
    0.5, 0, 0, -0.35, 0.5, 0, -0.25, 0, 0,
    0.5, 0, 0, -0.25, 0, 0, -0.35, -0.5, 0,
    // fin (up is -z)
    -0.1, 0, 0, -0.4, 0, -0.25, -0.35, 0, 0,
  ];
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(v, 3));
  g.computeVertexNormals();
  return g;
}

interface Track {
  index: number; // instance index
  info?: PlayerInfo;
  state: PlayerFrame;
  trail: Float32Array; // TRAIL_POINTS * 3, three coords, ring buffer
  trailCount: number;
  trailHead: number;
  lastTrailTime: number;
  label?: CSS2DObject;
}

export class SwarmScene {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  private scene = new THREE.Scene();
  private labels: CSS2DRenderer;
  private mesh: THREE.InstancedMesh;
  private capacity = 0;
  private tracks = new Map<number, Track>();
  private order: number[] = []; // instance index -> id
  private infos = new Map<number, PlayerInfo>();
  private trailLines: THREE.LineSegments;
  private routeGroup = new THREE.Group();
  private vectorGroup = new THREE.Group();
  private rangeLine: THREE.Line;
  private ground: THREE.Group = new THREE.Group();
  private tmpMatrix = new THREE.Matrix4();
  private tmpColour = new THREE.Color();
  private tmpVec = new THREE.Vector3();
  private lastFollow?: THREE.Vector3;

  selected?: number;
  second?: number;
  follow = true;
  trailSeconds = 30;
  sizeM = 40;
  showLabels = true;
  showRoutes = true;
  showVectors = true;
  drawn = 0; // UAVs drawn in the last render
  private drawSize = 40; // sizeM, or larger when the camera is far, so a UAV stays a few pixels
  frames = 0; // render frames since start

  constructor(private container: HTMLElement) {
    this.renderer = new THREE.WebGLRenderer({ antialias: !SOFTWARE_HINT, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setSize(container.clientWidth, container.clientHeight);
    container.appendChild(this.renderer.domElement);
    this.labels = new CSS2DRenderer();
    this.labels.setSize(container.clientWidth, container.clientHeight);
    this.labels.domElement.className = "labels";
    container.appendChild(this.labels.domElement);

    this.scene.background = new THREE.Color(0x0b1220);
    this.scene.fog = new THREE.Fog(0x0b1220, 30000, 90000);
    this.camera = new THREE.PerspectiveCamera(50, container.clientWidth / container.clientHeight, 10, 200000);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.screenSpacePanning = false;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.home(new THREE.Vector3(0, 4200, 0));

    this.scene.add(new THREE.HemisphereLight(0xdbeafe, 0x1f2937, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(3, 10, 2);
    this.scene.add(sun);
    this.scene.add(this.ground, this.routeGroup, this.vectorGroup);

    this.mesh = this.makeMesh(64);
    const trailGeometry = new THREE.BufferGeometry();
    trailGeometry.setAttribute("position", new THREE.BufferAttribute(new Float32Array(0), 3));
    this.trailLines = new THREE.LineSegments(
      trailGeometry, new THREE.LineBasicMaterial({ color: 0x93c5fd, transparent: true, opacity: 0.45 }));
    this.trailLines.frustumCulled = false;
    this.scene.add(this.trailLines);

    const rangeGeometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
    this.rangeLine = new THREE.Line(rangeGeometry, new THREE.LineDashedMaterial({ color: SECOND_COLOUR, dashSize: 60, gapSize: 40 }));
    this.rangeLine.visible = false;
    this.rangeLine.frustumCulled = false;
    this.scene.add(this.rangeLine);

    this.buildGround(10000);
    window.addEventListener("resize", () => this.resize());
  }

  home(target = new THREE.Vector3(0, 4200, 0)): void {
    this.controls.target.copy(target);
    this.camera.position.set(target.x - 2500, target.y + 5500, target.z + 9000);
    this.controls.update();
    this.lastFollow = undefined;
  }

  // Puts the camera at a bearing from the target (0 north, clockwise), an elevation above its
  // horizon and a distance.
  orbit(bearingRad: number, elevationRad: number, distanceM: number): void {
    const t = this.controls.target;
    const h = Math.cos(elevationRad) * distanceM;
    this.camera.position.set(t.x + Math.sin(bearingRad) * h, t.y + Math.sin(elevationRad) * distanceM,
      t.z - Math.cos(bearingRad) * h);
    this.controls.update();
    this.lastFollow = this.lastFollow ? t.clone() : undefined;
  }

  resize(): void {
    const w = this.container.clientWidth;
    const h = this.container.clientHeight;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
  }

  // Ground at the reference point's height (0 m), a 500 m grid and range rings every nautical mile.
  private buildGround(extentM: number): void {
    this.ground.clear();
    const plane = new THREE.Mesh(
      new THREE.PlaneGeometry(extentM * 4, extentM * 4),
      new THREE.MeshLambertMaterial({ color: 0x1c2a1f }));
    plane.rotation.x = -Math.PI / 2;
    this.ground.add(plane);
    const grid = new THREE.GridHelper(extentM * 2, Math.round((extentM * 2) / 500), 0x4b5563, 0x273244);
    grid.position.y = 1;
    this.ground.add(grid);
    const nm = 1852;
    for (let r = 1; r * nm <= extentM; r++) {
      const points: THREE.Vector3[] = [];
      for (let a = 0; a <= 128; a++) {
        const t = (a / 128) * Math.PI * 2;
        points.push(new THREE.Vector3(Math.sin(t) * r * nm, 2, -Math.cos(t) * r * nm));
      }
      const ring = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
        new THREE.LineBasicMaterial({ color: 0x64748b }));
      this.ground.add(ring);
      const label = this.makeLabel(`${r} nm`, "ring-label");
      label.position.set(0, 2, -r * nm);
      this.ground.add(label);
    }
    const north = this.makeLabel("N", "north-label");
    north.position.set(0, 2, -extentM);
    this.ground.add(north);
  }

  private makeLabel(text: string, cls: string): CSS2DObject {
    const div = document.createElement("div");
    div.className = cls;
    div.textContent = text;
    return new CSS2DObject(div);
  }

  private makeMesh(capacity: number): THREE.InstancedMesh {
    if (this.mesh) {
      this.scene.remove(this.mesh);
      this.mesh.dispose();
    }
    const material = new THREE.MeshLambertMaterial({ side: THREE.DoubleSide });
    const mesh = new THREE.InstancedMesh(aircraftGeometry(), material, capacity);
    mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    mesh.frustumCulled = false;
    mesh.count = 0;
    this.capacity = capacity;
    this.scene.add(mesh);
    this.mesh = mesh;
    return mesh;
  }

  setPlayers(players: PlayerInfo[]): void {
    this.infos.clear();
    for (const p of players) this.infos.set(p.id, p);
    for (const t of this.tracks.values()) t.info = this.infos.get(t.state.id);
    this.routeGroup.clear();
    const drawnRoutes = new Set<string>();
    for (const p of players) {
      if (p.route.length === 0) continue;
      const key = JSON.stringify(p.route);
      if (drawnRoutes.has(key)) continue;
      drawnRoutes.add(key);
      const pts = p.route.map(([n, e, d]) => nedToThree(n, e, d));
      const colour = SIDE_COLOURS[p.side] ?? SIDE_COLOURS.blue;
      const loop = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(pts),
        new THREE.LineDashedMaterial({ color: colour, dashSize: 120, gapSize: 80, transparent: true, opacity: 0.7 }));
      loop.computeLineDistances();
      this.routeGroup.add(loop);
      for (const q of pts) {
        const marker = new THREE.Mesh(new THREE.OctahedronGeometry(45), new THREE.MeshBasicMaterial({ color: 0xfacc15 }));
        marker.position.copy(q);
        this.routeGroup.add(marker);
        const stalk = new THREE.Line(new THREE.BufferGeometry().setFromPoints([q, new THREE.Vector3(q.x, 0, q.z)]),
          new THREE.LineBasicMaterial({ color: 0x854d0e }));
        this.routeGroup.add(stalk);
      }
    }
  }

  info(id: number): PlayerInfo | undefined {
    return this.infos.get(id);
  }

  state(id: number): PlayerFrame | undefined {
    return this.tracks.get(id)?.state;
  }

  ids(): number[] {
    return this.order.slice(0, this.drawn);
  }

  // A new frame: positions, attitudes, trails.
  update(frame: Frame): void {
    const alive = frame.players.filter((p) => (p.flags & ALIVE) !== 0);
    if (alive.length > this.capacity) this.makeMesh(Math.max(alive.length, this.capacity * 2));
    const seen = new Set<number>();
    const trailStep = this.trailSeconds / TRAIL_POINTS;
    this.order.length = alive.length;
    for (let i = 0; i < alive.length; i++) {
      const p = alive[i];
      seen.add(p.id);
      let t = this.tracks.get(p.id);
      if (!t) {
        t = { index: i, info: this.infos.get(p.id), state: p, trail: new Float32Array(TRAIL_POINTS * 3),
          trailCount: 0, trailHead: 0, lastTrailTime: -Infinity };
        this.tracks.set(p.id, t);
      }
      if (frame.time_s < t.lastTrailTime) { // time went back (a seek): start the trail again
        t.trailCount = 0;
        t.lastTrailTime = -Infinity;
      }
      t.index = i;
      t.state = p;
      this.order[i] = p.id;
      if (this.trailSeconds > 0 && frame.time_s - t.lastTrailTime >= trailStep) {
        const at = t.trailHead * 3;
        t.trail[at] = p.e;
        t.trail[at + 1] = -p.d;
        t.trail[at + 2] = -p.n;
        t.trailHead = (t.trailHead + 1) % TRAIL_POINTS;
        t.trailCount = Math.min(t.trailCount + 1, TRAIL_POINTS);
        t.lastTrailTime = frame.time_s;
      }
    }
    for (const [id, t] of this.tracks) {
      if (!seen.has(id)) {
        if (t.label) this.scene.remove(t.label);
        this.tracks.delete(id);
      }
    }
    if (this.selected !== undefined && !this.tracks.has(this.selected)) this.selected = undefined;
    if (this.second !== undefined && !this.tracks.has(this.second)) this.second = undefined;
    this.drawn = alive.length;
    this.writeInstances();
    this.writeTrails();
    this.writeLabels();
    this.writeVectors();
  }

  private writeInstances(): void {
    const te = this.tmpMatrix.elements;
    const s = this.drawSize;
    for (const t of this.tracks.values()) {
      const p = t.state;
      const cf = Math.cos(p.phi), sf = Math.sin(p.phi);
      const ct = Math.cos(p.theta), st = Math.sin(p.theta);
      const cp = Math.cos(p.psi), sp = Math.sin(p.psi);
      // Body to NED (Z-Y-X Euler angles), rows R0 (north), R1 (east), R2 (down).
      const r00 = cp * ct, r01 = cp * st * sf - sp * cf, r02 = cp * st * cf + sp * sf;
      const r10 = sp * ct, r11 = sp * st * sf + cp * cf, r12 = sp * st * cf - cp * sf;
      const r20 = -st, r21 = ct * sf, r22 = ct * cf;
      // three = (east, -down, -north): rows R1, -R2, -R0; column-major.
      te[0] = r10 * s; te[1] = -r20 * s; te[2] = -r00 * s; te[3] = 0;
      te[4] = r11 * s; te[5] = -r21 * s; te[6] = -r01 * s; te[7] = 0;
      te[8] = r12 * s; te[9] = -r22 * s; te[10] = -r02 * s; te[11] = 0;
      te[12] = p.e; te[13] = -p.d; te[14] = -p.n; te[15] = 1;
      this.mesh.setMatrixAt(t.index, this.tmpMatrix);
      const side = t.info?.side ?? "blue";
      const colour = p.id === this.selected ? SELECTED_COLOUR : p.id === this.second ? SECOND_COLOUR : SIDE_COLOURS[side];
      this.mesh.setColorAt(t.index, this.tmpColour.setHex(colour));
    }
    this.mesh.count = this.drawn;
    this.mesh.instanceMatrix.needsUpdate = true;
    if (this.mesh.instanceColor) this.mesh.instanceColor.needsUpdate = true;
  }

  private writeTrails(): void {
    const attr = this.trailLines.geometry.getAttribute("position") as THREE.BufferAttribute;
    let needed = 0;
    for (const t of this.tracks.values()) needed += Math.max(0, t.trailCount - 1) * 6 + 6;
    let array = attr.array as Float32Array;
    if (array.length < needed) {
      array = new Float32Array(needed * 2);
      this.trailLines.geometry.setAttribute("position", new THREE.BufferAttribute(array, 3));
    }
    let k = 0;
    if (this.trailSeconds > 0) {
      for (const t of this.tracks.values()) {
        if (t.trailCount < 1) continue;
        const oldest = (t.trailHead - t.trailCount + TRAIL_POINTS) % TRAIL_POINTS;
        for (let j = 0; j < t.trailCount; j++) {
          const a = ((oldest + j) % TRAIL_POINTS) * 3;
          const bx = j + 1 < t.trailCount ? ((oldest + j + 1) % TRAIL_POINTS) * 3 : -1;
          array[k++] = t.trail[a]; array[k++] = t.trail[a + 1]; array[k++] = t.trail[a + 2];
          if (bx >= 0) {
            array[k++] = t.trail[bx]; array[k++] = t.trail[bx + 1]; array[k++] = t.trail[bx + 2];
          } else { // the newest point to the aircraft itself
            array[k++] = t.state.e; array[k++] = -t.state.d; array[k++] = -t.state.n;
          }
        }
      }
    }
    const geometry = this.trailLines.geometry;
    (geometry.getAttribute("position") as THREE.BufferAttribute).needsUpdate = true;
    geometry.setDrawRange(0, k / 3);
  }

  private writeLabels(): void {
    const all = this.showLabels && this.tracks.size <= MAX_LABELS;
    for (const t of this.tracks.values()) {
      const id = t.state.id;
      const want = this.showLabels && (all || id === this.selected || id === this.second || (t.info?.route.length ?? 0) > 0);
      if (want && !t.label) {
        t.label = this.makeLabel(t.info?.callsign ?? String(id), "uav-label");
        this.scene.add(t.label);
      } else if (!want && t.label) {
        this.scene.remove(t.label);
        t.label = undefined;
      }
      if (t.label) {
        t.label.position.set(t.state.e, -t.state.d + this.drawSize * 0.6, -t.state.n);
        t.label.element.classList.toggle("selected", id === this.selected);
      }
    }
  }

  // Reynolds vectors and the dynamic waypoint of the selected UAV (thesis Figure 26).
  writeVectors(): void {
    this.vectorGroup.traverse((o) => {
      const m = o as THREE.Mesh;
      if (m.geometry) m.geometry.dispose();
      if (m.material) (m.material as THREE.Material).dispose();
    });
    this.vectorGroup.clear();
    const t = this.selected !== undefined ? this.tracks.get(this.selected) : undefined;
    if (!t || !this.showVectors || !t.state.detail) return;
    const origin = nedToThree(t.state.n, t.state.e, t.state.d);
    const d = t.state.detail;
    const arrow = (v: [number, number, number] | undefined, colour: number, name: string) => {
      if (!v) return;
      const dir = nedToThree(v[0], v[1], v[2]);
      const length = dir.length();
      if (length < 1e-6) return;
      const a = new THREE.ArrowHelper(dir.clone().normalize(), origin, length, colour, Math.min(150, length * 0.3), Math.min(80, length * 0.15));
      a.name = name;
      this.vectorGroup.add(a);
    };
    // S and C are in metres; A is a velocity (m/s), drawn as the distance flown in ALIGN_S.
    const scaled = (v: [number, number, number] | undefined, k: number) =>
      v ? ([v[0] * k, v[1] * k, v[2] * k] as [number, number, number]) : undefined;
    arrow(d.separation, 0xef4444, "separation");
    arrow(scaled(d.alignment, ALIGN_S), 0x22c55e, "alignment");
    arrow(d.cohesion, 0x38bdf8, "cohesion");
    arrow(d.result, 0xf8fafc, "result");
    if (d.waypoint) {
      const w = nedToThree(d.waypoint[0], d.waypoint[1], d.waypoint[2]);
      this.vectorGroup.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints([origin, w]),
        new THREE.LineBasicMaterial({ color: 0xfacc15 })));
      const marker = new THREE.Mesh(new THREE.SphereGeometry(35, 12, 8), new THREE.MeshBasicMaterial({ color: 0xfacc15 }));
      marker.position.copy(w);
      marker.name = "waypoint";
      this.vectorGroup.add(marker);
    }
  }

  vectorNames(): string[] {
    return this.vectorGroup.children.map((o) => o.name).filter((n) => n !== "");
  }

  private writeRange(): void {
    const a = this.selected !== undefined ? this.tracks.get(this.selected) : undefined;
    const b = this.second !== undefined ? this.tracks.get(this.second) : undefined;
    this.rangeLine.visible = !!(a && b);
    if (!a || !b) return;
    const pos = this.rangeLine.geometry.getAttribute("position") as THREE.BufferAttribute;
    pos.setXYZ(0, a.state.e, -a.state.d, -a.state.n);
    pos.setXYZ(1, b.state.e, -b.state.d, -b.state.n);
    pos.needsUpdate = true;
    this.rangeLine.computeLineDistances();
  }

  // Screen position (CSS pixels in the canvas) of a UAV, or undefined when behind the camera.
  screenOf(id: number): { x: number; y: number } | undefined {
    const t = this.tracks.get(id);
    if (!t) return undefined;
    const v = nedToThree(t.state.n, t.state.e, t.state.d, this.tmpVec).project(this.camera);
    if (v.z > 1 || v.z < -1) return undefined;
    const rect = this.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height };
  }

  // The UAV drawn nearest to a click (within 14 px), in screen space, so small aircraft are easy to hit.
  pick(clientX: number, clientY: number): number | undefined {
    let best: number | undefined;
    let bestD = 14 * 14;
    for (const id of this.tracks.keys()) {
      const s = this.screenOf(id);
      if (!s) continue;
      const d = (s.x - clientX) ** 2 + (s.y - clientY) ** 2;
      if (d < bestD) {
        bestD = d;
        best = id;
      }
    }
    return best;
  }

  render(): void {
    const t = this.selected !== undefined ? this.tracks.get(this.selected) : undefined;
    if (t && this.follow) {
      // Follow: the camera keeps its offset from the UAV; orbiting around it still works.
      const p = nedToThree(t.state.n, t.state.e, t.state.d);
      if (this.lastFollow) {
        const delta = p.clone().sub(this.lastFollow);
        this.camera.position.add(delta);
      } else {
        // Just selected: come closer, looking from where the camera was.
        const offset = this.camera.position.clone().sub(this.controls.target);
        offset.setLength(Math.min(offset.length(), 1200));
        this.camera.position.copy(p).add(offset);
      }
      this.controls.target.copy(p);
      this.lastFollow = p;
    } else {
      this.lastFollow = undefined;
    }
    this.writeRange();
    this.routeGroup.visible = this.showRoutes;
    this.controls.update();
    const wanted = Math.max(this.sizeM, this.camera.position.distanceTo(this.controls.target) * 0.012);
    if (Math.abs(wanted - this.drawSize) > 0.05 * this.drawSize) {
      this.drawSize = wanted;
      this.writeInstances();
    }
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
    this.frames++;
  }

  refreshColours(): void {
    this.writeInstances();
    this.writeLabels();
    this.writeVectors();
  }
}
