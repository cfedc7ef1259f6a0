// The viewer protocol (docs/views.md, "Viewer protocol"): binary WebSocket messages are frame
// messages (the same bytes the recorder writes into MCAP), text messages are JSON.

export type Side = "blue" | "red" | "yellow" | "cyan" | "gray" | "white";

export interface PlayerInfo {
  id: number;
  callsign: string;
  type: string;
  side: Side;
  role: string;
  uav: boolean;
  route: [number, number, number][]; // NED metres from the reference point
}

export interface Hello {
  type: "hello";
  protocol: number;
  mode: "live" | "replay";
  frame_rate_hz: number;
  ref_lat_deg: number;
  ref_lon_deg: number;
  players: PlayerInfo[];
  start_s?: number;
  end_s?: number;
}

export interface Stats {
  type: "stats";
  frame: number;
  time_s: number;
  update_ms: number;
  update_ms_max: number; // the longest update since the previous stats message
  lag_ms: number;
  late: boolean;
  frames_on_time: number;
  p_rt_percent: number;
  frame_period_ms: number;
}

export interface Playback {
  type: "playback";
  playing: boolean;
  speed: number;
  time_s: number;
  start_s: number;
  end_s: number;
}

export type TextMessage = Hello | Stats | Playback | { type: "error"; message: string };

export const SIDES: Side[] = ["blue", "red", "yellow", "cyan", "gray", "white"];
export const MODES = ["none", "waypoint", "route", "loiter"];

// One player's state in a frame (aerie_msgs/msg/Frame, docs/views.md "Recording format"):
// SI units, NED from the reference point.
export interface PlayerFrame {
  id: number;
  flags: number; // bit 0 alive, bit 1 UAV
  lat: number;
  lon: number;
  alt: number;
  n: number;
  e: number;
  d: number;
  vn: number;
  ve: number;
  vd: number;
  phi: number;
  theta: number;
  psi: number;
  tas: number;
  detail: Detail;
}

// What an autopilot and an agent add.
export interface Detail {
  mode: number; // index into MODES: 0 none, 1 waypoint, 2 route, 3 loiter
  neighbours: number;
  separationNeighbours: number;
  waypoint?: [number, number, number]; // NED, when valid
  separation?: [number, number, number]; // Reynolds vectors (thesis Figure 26), when valid: S (m)
  alignment?: [number, number, number]; // A (m/s)
  cohesion?: [number, number, number]; // C (m)
  result?: [number, number, number]; // the weighted sum (m): waypoint offset when decided
}

export interface Frame {
  frame: number;
  time_s: number;
  players: PlayerFrame[];
}

export const ALIVE = 1;

// Reads CDR (little-endian, as ROS 2 writes it): after the 4-byte encapsulation header, each
// primitive is aligned to its size counted from the end of that header.
export class CdrReader {
  private view: DataView;
  private offset = 4;
  constructor(buffer: ArrayBuffer) {
    this.view = new DataView(buffer);
    if (buffer.byteLength < 4) throw new Error("frame message shorter than its CDR header");
    const kind = this.view.getUint8(1);
    if (this.view.getUint8(0) !== 0 || (kind !== 1 && kind !== 3)) {
      throw new Error(`not a little-endian CDR message (header ${kind})`);
    }
  }
  private align(n: number): void {
    const rel = (this.offset - 4) % n;
    if (rel !== 0) this.offset += n - rel;
    if (this.offset > this.view.byteLength) throw new Error("frame message truncated");
  }
  private take(n: number): number {
    this.align(n);
    const at = this.offset;
    this.offset += n;
    if (this.offset > this.view.byteLength) throw new Error("frame message truncated");
    return at;
  }
  u8(): number { return this.view.getUint8(this.take(1)); }
  u16(): number { return this.view.getUint16(this.take(2), true); }
  u32(): number { return this.view.getUint32(this.take(4), true); }
  i32(): number { return this.view.getInt32(this.take(4), true); }
  u64(): number { return Number(this.view.getBigUint64(this.take(8), true)); }
  i64(): number { return Number(this.view.getBigInt64(this.take(8), true)); }
  f32(): number { return this.view.getFloat32(this.take(4), true); }
  f64(): number { return this.view.getFloat64(this.take(8), true); }
  string(): string {
    const n = this.u32();
    const at = this.offset;
    this.offset += n;
    if (this.offset > this.view.byteLength) throw new Error("frame message truncated");
    const bytes = new Uint8Array(this.view.buffer, at, Math.max(0, n - 1)); // n counts the NUL
    return new TextDecoder().decode(bytes);
  }
  remaining(): number { return this.view.byteLength - this.offset; }
}

export function decodeFrame(buffer: ArrayBuffer): Frame {
  const r = new CdrReader(buffer);
  const frame = r.u64();
  const time_s = r.f64();
  const count = r.u32();
  if (count * 152 > r.remaining()) throw new Error(`frame message truncated (${count} players)`);
  const players: PlayerFrame[] = new Array(count);
  const v3 = (): [number, number, number] => [r.f32(), r.f32(), r.f32()];
  for (let i = 0; i < count; i++) {
    const id = r.u32();
    const neighbours = r.u32();
    const separationNeighbours = r.u32();
    const flags = r.u8();
    const mode = r.u8();
    const waypointValid = r.u8() !== 0;
    const vectorsValid = r.u8() !== 0;
    const lat = r.f64(), lon = r.f64(), alt = r.f64(), n = r.f64(), e = r.f64(), d = r.f64();
    const vn = r.f32(), ve = r.f32(), vd = r.f32();
    const phi = r.f32(), theta = r.f32(), psi = r.f32(), tas = r.f32();
    const waypoint = v3(), separation = v3(), alignment = v3(), cohesion = v3(), result = v3();
    const detail: Detail = { mode, neighbours, separationNeighbours };
    if (waypointValid) detail.waypoint = waypoint;
    if (vectorsValid) Object.assign(detail, { separation, alignment, cohesion, result });
    players[i] = { id, flags, lat, lon, alt, n, e, d, vn, ve, vd, phi, theta, psi, tas, detail };
  }
  return { frame, time_s, players };
}
