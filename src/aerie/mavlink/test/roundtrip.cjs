// Round trip with node-mavlink as an independent peer.
//   1. mavlink_roundtrip encodes sample messages (v2, v2 with cut extensions, v1); node-mavlink's
//      splitter and parser read them and every header and field must be what C++ says it wrote.
//   2. node-mavlink encodes messages of its own (v2 and v1) into a file; mavlink_roundtrip reads
//      it and checks every header and field against the values node-mavlink wrote.
// Fields are matched by name (mavlink_names.cjs), so a swap of two fields shows here too.
// Usage: node roundtrip.cjs path/to/mavlink_roundtrip path/to/mavlink_describe
'use strict';
const { execFileSync } = require('child_process');
const fs = require('fs');
const { sameName } = require('./mavlink_names.cjs');
const os = require('os');
const path = require('path');
const { Readable } = require('stream');
const {
  MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV1, MavLinkProtocolV2, minimal, common,
} = require('node-mavlink');

const program = process.argv[2];
const describe = JSON.parse(execFileSync(process.argv[3], { encoding: 'utf8' }));
// Our field names of each message, in wire order.
const ourFields = Object.fromEntries(describe.messages.map((m) => [m.name, m.fields.map((f) => f.name)]));
const registry = { ...minimal.REGISTRY, ...common.REGISTRY };
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'aerie-mavlink-'));
const failures = [];
const fail = (what) => failures.push(what);

// A value of node-mavlink's as the C++ side writes it in JSON (64-bit integers as strings).
function asJson(value) {
  if (typeof value === 'bigint') return value.toString();
  if (Array.isArray(value)) return value.map(asJson);
  return value;
}

function readPackets(buffer) {
  return new Promise((resolve, reject) => {
    const packets = [];
    const splitter = new MavLinkPacketSplitter();
    Readable.from([buffer]).pipe(splitter).pipe(new MavLinkPacketParser())
      .on('data', (p) => packets.push(p))
      .on('end', () => resolve({ packets, splitter }))
      .on('error', reject);
  });
}

async function cppToNode() {
  const frames = path.join(dir, 'cpp.bin');
  const expected = JSON.parse(execFileSync(program, ['write', frames], { encoding: 'utf8' }));
  const { packets, splitter } = await readPackets(fs.readFileSync(frames));
  if (splitter.invalidPackages !== 0) fail(`node-mavlink: ${splitter.invalidPackages} frames with a bad CRC`);
  if (splitter.unknownPackagesCount !== 0) fail(`node-mavlink: ${splitter.unknownPackagesCount} unknown frames`);
  if (packets.length !== expected.length) fail(`node-mavlink read ${packets.length} frames, C++ wrote ${expected.length}`);
  let v1 = 0;
  let truncated = 0;
  for (let i = 0; i < Math.min(packets.length, expected.length); ++i) {
    const p = packets[i];
    const e = expected[i];
    const at = `C++ frame ${i} ${e.name} v${e.version}`;
    const version = p.protocol instanceof MavLinkProtocolV1 ? 1 : 2;
    if (version !== e.version) fail(`${at}: node-mavlink sees v${version}`);
    if (version === 1) ++v1;
    if (p.header.msgid !== e.id) fail(`${at}: node-mavlink sees id ${p.header.msgid}`);
    if (p.header.seq !== e.sequence) fail(`${at}: sequence ${p.header.seq}`);
    if (p.header.sysid !== e.system_id || p.header.compid !== e.component_id) fail(`${at}: sysid/compid ${p.header.sysid}/${p.header.compid}`);
    if (p.header.payloadLength !== e.length) fail(`${at}: payload length ${p.header.payloadLength}, C++ says ${e.length}`);
    const clazz = registry[p.header.msgid];
    if (version === 2 && e.length < clazz.PAYLOAD_LENGTH) ++truncated;
    const data = p.protocol.data(p.payload, clazz);
    const names = Object.keys(e.fields);
    if (names.length !== clazz.FIELDS.length) fail(`${at}: C++ has ${names.length} fields, node-mavlink ${clazz.FIELDS.length}`);
    for (const name of names) {
      const theirs = clazz.FIELDS.find((f) => sameName(e.name, name, f.name));
      const got = theirs ? asJson(data[theirs.name]) : undefined;
      if (JSON.stringify(got) !== JSON.stringify(e.fields[name])) {
        fail(`${at}.${name}: node-mavlink reads ${JSON.stringify(got)}, C++ wrote ${JSON.stringify(e.fields[name])}`);
      }
    }
  }
  if (v1 === 0 || truncated === 0) fail(`C++ frames should include v1 (${v1}) and truncated v2 (${truncated}) ones`);
  return `node-mavlink read ${packets.length} C++ frames (${v1} v1, ${truncated} truncated v2)`;
}

// Sample value number n for a field of node-mavlink's (exact in float32; strings for char[]).
function sample(field, n) {
  const one = (type, k) => {
    switch (type) {
      case 'uint64_t': return 0x1122334455667788n + BigInt(k);
      case 'int64_t': return -0x1122334455667788n + BigInt(k);
      case 'float': case 'double': return Math.fround(k * 1.5 - 7.25);
      case 'int8_t': return -((k % 120) + 1);
      case 'int16_t': return -(k * 101 + 3);
      case 'int32_t': return -(k * 100003 + 5);
      case 'uint8_t': case 'uint8_t_mavlink_version': return (k * 29 + 5) % 256;
      case 'uint16_t': return (k * 997 + 1) % 65536;
      case 'uint32_t': return (k * 2654435 + 9) >>> 0;
      default: throw new Error(`no sample for ${type}`);
    }
  };
  if (field.type === 'char[]') return `n${n}`.padEnd(Math.min(field.length, 5 + (n % 7)), 'xyz');
  if (field.type.endsWith('[]')) {
    return Array.from({ length: field.length }, (_, i) => one(field.type.slice(0, -2), n + i));
  }
  return one(field.type, n);
}

function nodeToCpp(names) {
  const buffers = [];
  const expected = [];
  const add = (protocol, version, sequence, clazz, seed, dropExtensions) => {
    const message = new clazz();
    const fields = {};
    clazz.FIELDS.forEach((f, k) => {
      const value = dropExtensions && f.extension ? (f.type === 'char[]' ? '' : (f.type.endsWith('[]') ? Array(f.length).fill(0) : (f.type.endsWith('64_t') ? 0n : 0))) : sample(f, seed + k);
      message[f.name] = value;
      const ourName = ourFields[clazz.MSG_NAME].find((n) => sameName(clazz.MSG_NAME, n, f.name));
      if (!ourName) throw new Error(`${clazz.MSG_NAME}.${f.name}: no such field of ours`);
      fields[ourName] = asJson(value);
    });
    const buffer = protocol.serialize(message, sequence);
    buffers.push(buffer);
    expected.push({
      version, sequence, system_id: protocol.sysid, component_id: protocol.compid,
      id: clazz.MSG_ID, name: clazz.MSG_NAME, length: buffer.readUInt8(1), fields,
    });
  };
  const classes = names.map((name) => Object.values(registry).find((c) => c.MSG_NAME === name));
  const v2 = new MavLinkProtocolV2(42, 17);
  const v1 = new MavLinkProtocolV1(43, 18);
  let seq = 0;
  classes.forEach((clazz, i) => add(v2, 2, seq++ % 256, clazz, 3 * i + 1, false));
  classes.forEach((clazz, i) => add(v2, 2, seq++ % 256, clazz, 3 * i + 2, true));
  classes.forEach((clazz, i) => add(v1, 1, i, clazz, 3 * i, false));
  const framesPath = path.join(dir, 'node.bin');
  const expectedPath = path.join(dir, 'node.json');
  fs.writeFileSync(framesPath, Buffer.concat(buffers));
  fs.writeFileSync(expectedPath, JSON.stringify(expected));
  try {
    const out = execFileSync(program, ['read', framesPath, expectedPath], { encoding: 'utf8' });
    return out.trim();
  } catch (e) {
    fail(`mavlink_roundtrip read: ${e.stderr || e.message}`);
    return '';
  }
}

(async () => {
  const first = await cppToNode();
  const second = nodeToCpp(describe.messages.map((m) => m.name));
  fs.rmSync(dir, { recursive: true, force: true });
  if (failures.length > 0) {
    for (const f of failures) console.error(`FAIL ${f}`);
    process.exit(1);
  }
  console.log(first);
  console.log(second);
})().catch((e) => { console.error(e); process.exit(1); });
