// The aerie viewer: connects to the server's WebSocket, draws every frame message it gets and
// shows the selected UAV, the range between two, the frame statistics and (for a recording)
// the playback controls.
import "./style.css";
import { decodeFrame, Frame, Hello, MODES, Playback, PlayerFrame, Stats, TextMessage } from "./protocol";
import { SwarmScene } from "./scene";
import { StatsStrip } from "./strip";

const $ = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;
const DEG = 180 / Math.PI;
const KNOT = 1852 / 3600;
const FOOT = 0.3048;

const scene = new SwarmScene($("view"));
const strip = new StatsStrip($("strip") as HTMLCanvasElement);

// What tests and scripts can read (and a few things they can do) without scraping the page.
interface AerieWindowState {
  connected: boolean;
  mode?: "live" | "replay";
  hello?: Hello;
  frame?: number;
  time_s?: number;
  frames_received: number;
  drawn: number;
  fps: number;
  timing: { update_ms: number; render_ms: number; decode_ms: number }; // smoothed, per call
  history: [number, number][]; // [performance.now() ms, simulated s] of the last frames received
  closes: string[]; // "code reason" of each closed connection
  selected?: number;
  stats?: Stats;
  playback?: Playback;
  errors: string[];
  state(id: number): PlayerFrame | undefined;
  ids(): number[];
  screenOf(id: number): { x: number; y: number } | undefined;
  cameraTarget(): [number, number, number];
  vectorsDrawn(): string[];
  orbit(bearingRad: number, elevationRad: number, distanceM: number): void;
  send(message: object): void;
}
const aerie: AerieWindowState = {
  connected: false,
  frames_received: 0,
  drawn: 0,
  fps: 0,
  timing: { update_ms: 0, render_ms: 0, decode_ms: 0 },
  history: [],
  closes: [],
  errors: [],
  state: (id) => scene.state(id),
  ids: () => scene.ids(),
  screenOf: (id) => scene.screenOf(id),
  cameraTarget: () => scene.controls.target.toArray() as [number, number, number],
  vectorsDrawn: () => scene.vectorNames(),
  orbit: (bearing, elevation, distance) => scene.orbit(bearing, elevation, distance),
  send: (m) => send(m),
};
(window as unknown as { aerie: AerieWindowState }).aerie = aerie;

let socket: WebSocket | undefined;
let latest: Frame | undefined;
let dirty = false;

function send(message: object): void {
  if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(message));
}

function connect(): void {
  const url = new URL("ws", window.location.href);
  url.protocol = window.location.protocol === "https:" ? "wss:" : "ws:";
  const ws = new WebSocket(url);
  ws.binaryType = "arraybuffer";
  socket = ws;
  ws.onopen = () => {
    aerie.connected = true;
    setConnection("connected", true);
  };
  ws.onclose = (e) => {
    aerie.connected = false;
    aerie.closes.push(`${e.code} ${e.reason}`);
    setConnection(e.reason ? `closed: ${e.reason}` : "disconnected; retrying", false);
    setTimeout(connect, 1000);
  };
  ws.onmessage = (e) => {
    if (typeof e.data === "string") {
      onText(JSON.parse(e.data) as TextMessage);
      return;
    }
    try {
      const t0 = performance.now();
      latest = decodeFrame(e.data as ArrayBuffer);
      aerie.timing.decode_ms = 0.9 * aerie.timing.decode_ms + 0.1 * (performance.now() - t0);
      aerie.frames_received++;
      aerie.history.push([performance.now(), latest.time_s]);
      if (aerie.history.length > 1000) aerie.history.splice(0, 200);
      dirty = true;
    } catch (err) {
      aerie.errors.push(String(err));
    }
  };
}

function setConnection(text: string, ok: boolean): void {
  const c = $("conn");
  c.textContent = text;
  c.className = ok ? "ok" : "bad";
}

function onText(m: TextMessage): void {
  switch (m.type) {
    case "hello":
      aerie.hello = m;
      aerie.mode = m.mode;
      scene.setPlayers(m.players);
      $("playback").hidden = m.mode !== "replay";
      if (m.mode === "replay" && m.start_s !== undefined && m.end_s !== undefined) {
        const seek = $("seek") as HTMLInputElement;
        seek.min = String(m.start_s);
        seek.max = String(m.end_s);
      }
      strip.setPeriod(1000 / m.frame_rate_hz);
      break;
    case "stats":
      aerie.stats = m;
      strip.setPeriod(m.frame_period_ms);
      strip.push(m.update_ms_max, m.late);
      $("prt").textContent = `${m.p_rt_percent.toFixed(1)} %`;
      $("update").textContent = `${m.update_ms.toFixed(2)} ms (max ${m.update_ms_max.toFixed(2)}) / ${m.frame_period_ms.toFixed(0)} ms`;
      break;
    case "playback":
      aerie.playback = m;
      showPlayback(m);
      break;
    case "error":
      aerie.errors.push(m.message);
      setConnection(m.message, true);
      break;
  }
}

function showPlayback(p: Playback): void {
  $("play").textContent = p.playing ? "⏸" : "▶";
  ($("speed") as HTMLSelectElement).value = String(p.speed);
  const seek = $("seek") as HTMLInputElement;
  seek.min = String(p.start_s);
  seek.max = String(p.end_s);
  if (!seeking) seek.value = String(p.time_s);
  $("seek-label").textContent = `${p.time_s.toFixed(1)} / ${p.end_s.toFixed(1)} s · ${p.speed}×`;
}

const fmt = (v: number, digits: number, unit: string) => `${v.toFixed(digits)} ${unit}`;

function showSelected(): void {
  const id = scene.selected;
  const p = id !== undefined ? scene.state(id) : undefined;
  aerie.selected = id;
  const set = (k: string, v: string) => ($(k).textContent = v);
  if (!p || id === undefined) {
    for (const k of ["sel-name", "sel-alt", "sel-speed", "sel-roll", "sel-pitch", "sel-yaw", "sel-mode", "sel-wp"]) set(k, "–");
    return;
  }
  const info = scene.info(id);
  set("sel-name", `${info?.callsign ?? id} (id ${id}${info ? `, ${info.role}` : ""})`);
  $("sel-alt").dataset.m = String(p.alt);
  set("sel-alt", `${fmt(p.alt, 1, "m")} · ${fmt(p.alt / FOOT, 0, "ft")} MSL`);
  $("sel-speed").dataset.mps = String(p.tas);
  set("sel-speed", `${fmt(p.tas, 1, "m/s")} · ${fmt(p.tas / KNOT, 1, "kt")} TAS`);
  set("sel-roll", fmt(p.phi * DEG, 1, "°"));
  set("sel-pitch", fmt(p.theta * DEG, 1, "°"));
  set("sel-yaw", fmt((((p.psi * DEG) % 360) + 360) % 360, 1, "°"));
  const d = p.detail;
  set("sel-mode", `${MODES[d.mode] ?? d.mode}${d.result ? ` · ${d.neighbours} neighbours, ${d.separationNeighbours} too close` : ""}`);
  set("sel-wp", d?.waypoint ? `N ${d.waypoint[0].toFixed(0)} E ${d.waypoint[1].toFixed(0)} alt ${(-d.waypoint[2]).toFixed(0)} m` : "–");
}

function showRange(): void {
  const a = scene.selected !== undefined ? scene.state(scene.selected) : undefined;
  const b = scene.second !== undefined ? scene.state(scene.second) : undefined;
  const set = (k: string, v: string) => ($(k).textContent = v);
  if (!a || !b) {
    set("range-pair", "");
    for (const k of ["range-slant", "range-horizontal", "range-dalt"]) set(k, "–");
    return;
  }
  const dn = b.n - a.n, de = b.e - a.e, dd = b.d - a.d;
  const horizontal = Math.hypot(dn, de);
  const slant = Math.hypot(dn, de, dd);
  set("range-pair", `${scene.info(a.id)?.callsign ?? a.id} → ${scene.info(b.id)?.callsign ?? b.id}`);
  set("range-slant", `${fmt(slant, 0, "m")} · ${fmt(slant / 1852, 2, "nm")}`);
  set("range-horizontal", `${fmt(horizontal, 0, "m")} · ${fmt(horizontal / 1852, 2, "nm")}`);
  set("range-dalt", `${fmt(b.alt - a.alt, 1, "m")} · ${fmt((b.alt - a.alt) / FOOT, 0, "ft")}`);
}

// Clicks: select (and follow) a UAV; shift-click picks the second one of the range tool.
let downAt: { x: number; y: number } | undefined;
scene.renderer.domElement.addEventListener("pointerdown", (e) => (downAt = { x: e.clientX, y: e.clientY }));
scene.renderer.domElement.addEventListener("pointerup", (e) => {
  if (!downAt || Math.hypot(e.clientX - downAt.x, e.clientY - downAt.y) > 4) return; // a drag
  const id = scene.pick(e.clientX, e.clientY);
  if (id === undefined) return;
  if (e.shiftKey && scene.selected !== undefined && id !== scene.selected) scene.second = id;
  else {
    scene.selected = id;
    if (scene.second === id) scene.second = undefined;
  }
  scene.refreshColours();
  showSelected();
  showRange();
});
$("deselect").onclick = () => {
  scene.selected = undefined;
  scene.second = undefined;
  scene.refreshColours();
  showSelected();
  showRange();
};
const follow = $("follow") as HTMLInputElement;
follow.onchange = () => (scene.follow = follow.checked);
const trail = $("trail") as HTMLInputElement;
trail.oninput = () => {
  scene.trailSeconds = Number(trail.value);
  $("trail-s").textContent = `${trail.value} s`;
};
const size = $("size") as HTMLInputElement;
size.oninput = () => {
  scene.sizeM = Number(size.value);
  $("size-m").textContent = `${size.value} m`;
  scene.refreshColours();
};
for (const [id, key] of [["labels", "showLabels"], ["routes", "showRoutes"], ["vectors", "showVectors"]] as const) {
  const box = $(id) as HTMLInputElement;
  box.onchange = () => {
    scene[key] = box.checked;
    scene.refreshColours();
  };
}
$("home").onclick = () => {
  scene.selected = undefined;
  scene.refreshColours();
  scene.home();
};

// Playback of a recording (aerie replay FILE --view).
let seeking = false;
$("play").onclick = () => send({ type: aerie.playback?.playing ? "pause" : "play" });
$("step").onclick = () => send({ type: "step", frames: 1 });
$("step-back").onclick = () => send({ type: "step", frames: -1 });
const speed = $("speed") as HTMLSelectElement;
speed.onchange = () => send({ type: "speed", speed: Number(speed.value) });
const seek = $("seek") as HTMLInputElement;
seek.oninput = () => (seeking = true);
seek.onchange = () => {
  seeking = false;
  send({ type: "seek", time_s: Number(seek.value) });
};

// The view options may also come in the URL: ?trail=60&size=80&labels=0&routes=0&vectors=0&aa=0
const params = new URLSearchParams(window.location.search);
for (const [key, box] of [["labels", "labels"], ["routes", "routes"], ["vectors", "vectors"]] as const) {
  if (params.get(key) === "0") {
    ($(box) as HTMLInputElement).checked = false;
    $(box).dispatchEvent(new Event("change"));
  }
}
for (const key of ["trail", "size"] as const) {
  const v = params.get(key);
  if (v !== null) {
    ($(key) as HTMLInputElement).value = v;
    $(key).dispatchEvent(new Event("input"));
  }
}

let fpsFrames = 0;
let fpsSince = performance.now();
function loop(): void {
  requestAnimationFrame(loop);
  if (dirty && latest) {
    dirty = false;
    const t0 = performance.now();
    scene.update(latest);
    aerie.timing.update_ms = 0.9 * aerie.timing.update_ms + 0.1 * (performance.now() - t0);
    aerie.frame = latest.frame;
    aerie.time_s = latest.time_s;
    aerie.drawn = scene.drawn;
    $("simtime").textContent = `${latest.time_s.toFixed(2)} s`;
    $("count").textContent = String(scene.drawn);
    showSelected();
    showRange();
  }
  const t1 = performance.now();
  scene.render();
  aerie.timing.render_ms = 0.9 * aerie.timing.render_ms + 0.1 * (performance.now() - t1);
  fpsFrames++;
  const now = performance.now();
  if (now - fpsSince >= 1000) {
    aerie.fps = (fpsFrames * 1000) / (now - fpsSince);
    $("fps").textContent = `${aerie.fps.toFixed(0)} fps`;
    fpsFrames = 0;
    fpsSince = now;
  }
}

connect();
loop();
