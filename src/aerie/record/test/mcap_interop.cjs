// The independent check of our recordings: @mcap/core (the reference TypeScript reader) reads a
// file `aerie run --record` wrote, and a CDR decoder written here from the schemas' own .msg
// text decodes its messages.
//
//   node mcap_interop.cjs AERIE_BINARY SCENARIO WORK_DIR complete|killed
//
// complete: a 4 s run of demo 2 with 5 swarming UAVs, read with McapIndexedReader (footer,
//           summary, chunk indexes, CRCs): schemas, channels, message counts, decoded fields.
// interrupted: the same in real time, stopped with SIGINT (Ctrl-C): a complete file.
// killed:   the same scenario in real time, killed with SIGKILL 2.5 s after its first chunk
//           reached the file; McapStreamReader reads what is there and the last frame must be
//           within a second (plus scheduling slack) of the simulation time at the kill.
"use strict";
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { execFileSync, spawn } = require("node:child_process");
const fs = require("node:fs");
const path = require("node:path");

const [aerie, scenario, workDir, mode] = process.argv.slice(2);
let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures += 1;
    console.error("FAIL: " + what);
  } else {
    console.log("ok: " + what);
  }
}

// zstd chunks through Debian's zstd program: another implementation than the libzstd we link.
const decompressHandlers = {
  zstd: (buffer, size) => {
    const out = execFileSync("zstd", ["-d", "-c", "-q"], { input: Buffer.from(buffer), maxBuffer: 1 << 30 });
    if (BigInt(out.length) !== size) throw new Error(`zstd gave ${out.length} bytes, chunk says ${size}`);
    return new Uint8Array(out.buffer, out.byteOffset, out.length);
  },
};

// ---- CDR from a ROS 2 .msg schema ---------------------------------------------------------------
const SIZES = { bool: 1, int8: 1, uint8: 1, byte: 1, char: 1, int16: 2, uint16: 2, int32: 4,
  uint32: 4, int64: 8, uint64: 8, float32: 4, float64: 8 };

function parseSchema(text) {
  const types = {};
  let current = [];
  types[""] = current;
  for (const raw of text.split("\n")) {
    const line = raw.replace(/#.*/, "").trim();
    if (line.startsWith("====")) continue;
    if (line.startsWith("MSG: ")) {
      current = [];
      types[line.slice(5).trim()] = current;
      continue;
    }
    if (line === "" || line.includes("=")) continue;  // blank or a constant
    const [type, name] = line.split(/\s+/);
    const m = /^([\w/]+)(\[(\d*)\])?$/.exec(type);
    current.push({ name, base: m[1], array: m[2] !== undefined, fixed: m[3] ? Number(m[3]) : 0 });
  }
  return types;
}

class CdrReader {
  constructor(bytes) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (bytes[0] !== 0 || bytes[1] !== 1) throw new Error("not little-endian CDR");
    this.pos = 4;
  }
  align(n) { while ((this.pos - 4) % n !== 0) this.pos += 1; }
  prim(type) {
    if (type === "string") {
      const n = this.prim("uint32");
      const s = Buffer.from(this.view.buffer, this.view.byteOffset + this.pos, n - 1).toString("utf8");
      this.pos += n;
      return s;
    }
    const size = SIZES[type];
    if (size === undefined) throw new Error("unknown type " + type);
    this.align(size);
    const v = this.view, p = this.pos, le = true;
    this.pos += size;
    switch (type) {
      case "bool": return v.getUint8(p) !== 0;
      case "int8": return v.getInt8(p);
      case "uint8": case "byte": case "char": return v.getUint8(p);
      case "int16": return v.getInt16(p, le);
      case "uint16": return v.getUint16(p, le);
      case "int32": return v.getInt32(p, le);
      case "uint32": return v.getUint32(p, le);
      case "int64": return v.getBigInt64(p, le);
      case "uint64": return v.getBigUint64(p, le);
      case "float32": return v.getFloat32(p, le);
      case "float64": return v.getFloat64(p, le);
    }
    throw new Error(type);
  }
}

function decodeWith(types, typeName, r) {
  const out = {};
  for (const f of types[typeName]) {
    const nested = !(f.base in SIZES) && f.base !== "string";
    const one = () => (nested ? decodeWith(types, f.base, r) : r.prim(f.base));
    if (f.array) {
      const n = f.fixed || r.prim("uint32");
      out[f.name] = Array.from({ length: n }, one);
    } else {
      out[f.name] = one();
    }
  }
  return out;
}

function decoderFor(schema) {
  const text = Buffer.from(schema.data).toString("utf8");
  const types = parseSchema(text);
  return (bytes) => {
    const r = new CdrReader(bytes);
    const msg = decodeWith(types, "", r);
    if (r.pos !== bytes.byteLength) throw new Error(`decoded ${r.pos} of ${bytes.byteLength} bytes`);
    return msg;
  };
}

// ---- the checks ---------------------------------------------------------------------------------
function checkFrames(frames, players, label) {
  check(frames.length > 0, `${label}: frames decoded (${frames.length})`);
  for (let i = 1; i < frames.length; i += 1) {
    if (frames[i].frame !== frames[i - 1].frame + 1n) {
      check(false, `${label}: frame ${frames[i].frame} follows ${frames[i - 1].frame}`);
      return;
    }
  }
  const last = frames[frames.length - 1];
  check(Math.abs(last.time_s - Number(last.frame) * 0.02) < 1e-9, `${label}: time_s = frame / 50 Hz`);
  check(last.players.length === players.players.length, `${label}: every player in a frame`);
  const ids = players.players.map((p) => p.id).join(",");
  check(last.players.map((p) => p.id).join(",") === ids, `${label}: frame ids match /aerie/players`);
  const uav = last.players[4];  // index 4: the second swarming UAV (3 navigators first)
  const lat = (uav.lat_rad * 180) / Math.PI, lon = (uav.lon_rad * 180) / Math.PI;
  check(Math.abs(lat - 39.0084648) < 0.2 && Math.abs(lon + 104.8887177) < 0.2,
    `${label}: lat/lon near the reference point (${lat.toFixed(5)}, ${lon.toFixed(5)})`);
  check(uav.alt_m > 13000 * 0.3048 && uav.alt_m < 15000 * 0.3048, `${label}: altitude ${uav.alt_m.toFixed(1)} m`);
  check(Math.abs(uav.down_m + uav.alt_m) < 200, `${label}: down_m ~ -alt_m`);
  check(uav.airspeed_mps > 15 && uav.airspeed_mps < 40, `${label}: airspeed ${uav.airspeed_mps.toFixed(2)} m/s`);
  check((uav.flags & 3) === 3, `${label}: flags alive and UAV`);
  check(uav.mode === 1, `${label}: a swarming UAV flies in waypoint mode (1)`);
  check(last.players[0].mode === 2 && last.players[0].waypoint_valid, `${label}: a navigator flies its route (mode 2)`);
  check(!last.players[0].vectors_valid, `${label}: a navigator has no Reynolds vectors`);
  return last;
}

function checkPlayers(players) {
  check(players.players.length === 8, `players: 3 navigators + 5 swarming (${players.players.length})`);
  check(players.players[0].role === "navigator", `players: n1 is a navigator (${players.players[0].role})`);
  check(players.players[3].callsign === "uav100" && players.players[3].role === "swarm",
    `players: uav100 is a swarming UAV (${players.players[3].callsign}, ${players.players[3].role})`);
  check(players.players[3].type === "Rascal110" && players.players[3].uav === true, "players: type and UAV flag");
}

async function complete() {
  const file = path.join(workDir, "complete.mcap");
  fs.rmSync(file, { force: true });
  execFileSync(aerie, ["run", scenario, "-D", "SWARM_SIZE=5", "-D", "AGENT_RATE=2", "--fast",
    "--duration", "4", "--quiet", "--record", file], { stdio: "inherit" });
  const bytes = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const topics = new Map([...reader.channelsById.values()].map((c) => [c.topic, c]));
  check(topics.size === 3, "three channels");
  for (const [topic, schema] of [["/aerie/players", "aerie_msgs/msg/Players"],
    ["/aerie/frame", "aerie_msgs/msg/Frame"], ["/aerie/stats", "aerie_msgs/msg/Stats"]]) {
    const c = topics.get(topic);
    check(c !== undefined && c.messageEncoding === "cdr", `${topic}: cdr`);
    const s = c && reader.schemasById.get(c.schemaId);
    check(s !== undefined && s.name === schema && s.encoding === "ros2msg", `${topic}: schema ${schema}, ros2msg`);
  }
  const counts = reader.statistics.channelMessageCounts;
  check(counts.get(topics.get("/aerie/frame").id) === 201n, `201 frames (0..200) in the statistics (${counts.get(topics.get("/aerie/frame").id)})`);
  check(counts.get(topics.get("/aerie/stats").id) === 200n, "200 stats");
  check(counts.get(topics.get("/aerie/players").id) === 1n, "one players message");
  check(reader.chunkIndexes.length >= 4, `chunks of about a second (${reader.chunkIndexes.length})`);

  const decode = new Map([...reader.channelsById.values()].map((c) => [c.id, decoderFor(reader.schemasById.get(c.schemaId))]));
  const frames = [];
  let players, lastStats;
  for await (const m of reader.readMessages()) {
    const msg = decode.get(m.channelId)(m.data);
    const topic = reader.channelsById.get(m.channelId).topic;
    if (topic === "/aerie/players") players = msg;
    if (topic === "/aerie/frame") {
      frames.push(msg);
      if (m.logTime !== BigInt(Math.round(msg.time_s * 1e9))) check(false, "log time = sim time in ns");
    }
    if (topic === "/aerie/stats") lastStats = msg;
  }
  checkPlayers(players);
  const last = checkFrames(frames, players, "complete");
  check(last.frame === 200n, "last frame 200");
  const swarming = last.players.slice(3);
  check(swarming.every((p) => p.vectors_valid && p.waypoint_valid), "every swarming UAV has its vectors and waypoint");
  const u = swarming[1];
  // waypoint = own position at the decision + result, so the two are a few hundred metres apart
  check(Math.hypot(u.waypoint_north_m - u.north_m, u.waypoint_east_m - u.east_m) < 2000, "waypoint near its UAV");
  check(u.neighbours >= 4, `neighbours counted (${u.neighbours})`);
  check(lastStats.frame === 200n && lastStats.p_rt_percent > 0 && lastStats.frame_period_ms === 20,
    `stats: frame 200, P_rt ${lastStats.p_rt_percent.toFixed(1)} %`);
}

async function killed() {
  const file = path.join(workDir, "killed.mcap");
  fs.rmSync(file, { force: true });
  const child = spawn(aerie, ["run", scenario, "-D", "SWARM_SIZE=5", "--duration", "0", "--quiet",
    "--record", file], { stdio: "inherit" });
  // The file stays empty until the first chunk (1 s of simulated time) is written.
  const start = Date.now();
  while (!(fs.existsSync(file) && fs.statSync(file).size > 0)) {
    if (Date.now() - start > 60000) throw new Error("no chunk written within 60 s");
    await new Promise((r) => setTimeout(r, 10));
  }
  const firstChunkWall = Date.now();
  await new Promise((r) => setTimeout(r, 2500));  // mid-chunk: about 3.5 s into the run
  const simAtKill = 1.0 + (Date.now() - firstChunkWall) / 1000;
  child.kill("SIGKILL");
  await new Promise((r) => child.on("exit", r));
  const bytes = fs.readFileSync(file);
  const reader = new McapStreamReader({ decompressHandlers });
  reader.append(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.length));
  const channels = new Map(), schemas = new Map(), frames = [];
  let players, record;
  let footer = false;
  while ((record = reader.nextRecord())) {
    if (record.type === "Schema") schemas.set(record.id, record);
    if (record.type === "Channel") channels.set(record.id, { ...record, decode: decoderFor(schemas.get(record.schemaId)) });
    if (record.type === "Footer") footer = true;
    if (record.type === "Message") {
      const c = channels.get(record.channelId);
      const msg = c.decode(record.data);
      if (c.topic === "/aerie/players") players = msg;
      if (c.topic === "/aerie/frame") frames.push(msg);
    }
  }
  check(!footer && !reader.done(), "a killed run leaves no footer");
  checkPlayers(players);
  const last = checkFrames(frames, players, "killed");
  const lost = simAtKill - last.time_s;
  console.log(`killed at about t = ${simAtKill.toFixed(2)} s, last frame recorded t = ${last.time_s.toFixed(2)} s`);
  // At most a chunk (1 s) is lost; the slack covers the polling and the process start.
  check(lost <= 1.0 + 0.35 && lost >= -0.2, `lost ${lost.toFixed(2)} s of simulated time (at most about 1 s)`);
}

// Ctrl-C: the run stops at a frame boundary and the recorder closes the file, so the indexed
// reader (footer, summary) opens it and every frame up to the stop is there.
async function interrupted() {
  const file = path.join(workDir, "interrupted.mcap");
  fs.rmSync(file, { force: true });
  const child = spawn(aerie, ["run", scenario, "-D", "SWARM_SIZE=5", "--duration", "0", "--quiet",
    "--record", file], { stdio: "inherit" });
  const start = Date.now();
  while (!(fs.existsSync(file) && fs.statSync(file).size > 0)) {
    if (Date.now() - start > 60000) throw new Error("no chunk written within 60 s");
    await new Promise((r) => setTimeout(r, 10));
  }
  await new Promise((r) => setTimeout(r, 1500));
  child.kill("SIGINT");
  const code = await new Promise((r) => child.on("exit", r));
  check(code === 0, `an interrupted run exits with 0 (${code})`);
  const bytes = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const frameChannel = [...reader.channelsById.values()].find((c) => c.topic === "/aerie/frame");
  const decode = decoderFor(reader.schemasById.get(frameChannel.schemaId));
  const frames = [];
  for await (const m of reader.readMessages({ topics: ["/aerie/frame"] })) frames.push(decode(m.data));
  const counted = reader.statistics.channelMessageCounts.get(frameChannel.id);
  check(BigInt(frames.length) === counted, `the summary counts every frame (${counted})`);
  check(frames.length > 100 && frames[frames.length - 1].frame === BigInt(frames.length - 1),
    `frames 0..${frames.length - 1}, none missing, the last chunk included`);
}

const modes = { complete, killed, interrupted };
modes[mode]().then(
  () => process.exit(failures === 0 ? 0 : 1),
  (e) => { console.error(e); process.exit(1); },
);
