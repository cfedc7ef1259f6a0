// Compares the codec's message facts (printed by mavlink_describe) with mavlink-mappings, an
// independent generation from MAVLink's common.xml: id, name, CRC_EXTRA, payload lengths
// (base and with extensions), and every field's name, wire offset, type, array length and
// extension flag; then the constants.
//   - strictly with the mavlink-mappings node-mavlink uses (generated from common.xml of
//     2025-08): any difference fails;
//   - with interop's own mavlink-mappings 1.0.0 (an older common.xml): everything it has must
//     be the same; only extension fields newer than it may follow.
// Usage: node check_mappings.cjs path/to/mavlink_describe
'use strict';
const { execFileSync } = require('child_process');
const path = require('path');
const { sameName } = require('./mavlink_names.cjs');

const newer = require(path.join(path.dirname(require.resolve('node-mavlink')), '..', 'node_modules', 'mavlink-mappings'));
const older = require('mavlink-mappings');

const REQUIRED = [
  'HEARTBEAT', 'SYS_STATUS', 'SYSTEM_TIME', 'STATUSTEXT', 'PARAM_SET', 'PARAM_VALUE',
  'PARAM_REQUEST_READ', 'COMMAND_LONG', 'COMMAND_INT', 'COMMAND_ACK', 'SET_MODE',
  'MISSION_COUNT', 'MISSION_REQUEST', 'MISSION_REQUEST_INT', 'MISSION_ITEM', 'MISSION_ITEM_INT',
  'MISSION_ACK', 'MISSION_CURRENT', 'MISSION_ITEM_REACHED', 'MISSION_CLEAR_ALL', 'HIL_CONTROLS',
  'HIL_ACTUATOR_CONTROLS', 'HIL_SENSOR', 'HIL_GPS', 'HIL_STATE_QUATERNION',
  'GLOBAL_POSITION_INT', 'ATTITUDE', 'SET_POSITION_TARGET_GLOBAL_INT', 'TIMESYNC',
];

const ours = JSON.parse(execFileSync(process.argv[2], { encoding: 'utf8' }));
const failures = [];
const fail = (what) => failures.push(what);

// mavlink-mappings writes 'char[]' with a length, and HEARTBEAT's version as a special type.
function theirType(field) {
  const base = field.type.replace(/\[\]$/, '').replace(/^uint8_t_mavlink_version$/, 'uint8_t');
  return { base, length: field.type.endsWith('[]') ? field.length : 0 };
}

function compare(mappings, label, strict) {
  const registry = { ...mappings.minimal.REGISTRY, ...mappings.common.REGISTRY };
  let fields = 0;
  let newerFields = 0;
  for (const msg of ours.messages) {
    const where = `${label}: ${msg.name} (id ${msg.id})`;
    const cls = registry[msg.id];
    if (!cls) { fail(`${where}: no such id`); continue; }
    if (cls.MSG_NAME !== msg.name) fail(`${where}: it names id ${msg.id} ${cls.MSG_NAME}`);
    if (cls.MAGIC_NUMBER !== msg.crc_extra) fail(`${where}: CRC_EXTRA ${msg.crc_extra}, it says ${cls.MAGIC_NUMBER}`);
    const firstExtension = cls.FIELDS.find((f) => f.extension);
    const theirBase = firstExtension ? firstExtension.offset : cls.PAYLOAD_LENGTH;
    if (theirBase !== msg.base_length) fail(`${where}: base length ${msg.base_length}, it says ${theirBase}`);
    if (strict ? cls.PAYLOAD_LENGTH !== msg.length : cls.PAYLOAD_LENGTH > msg.length) {
      fail(`${where}: length ${msg.length}, it says ${cls.PAYLOAD_LENGTH}`);
    }
    if (strict ? cls.FIELDS.length !== msg.fields.length : cls.FIELDS.length > msg.fields.length) {
      fail(`${where}: ${msg.fields.length} fields, it has ${cls.FIELDS.length}`);
    }
    for (let i = 0; i < msg.fields.length; ++i) {
      const a = msg.fields[i];
      const at = `${where} field ${i} ${a.name}`;
      const b = cls.FIELDS[i];
      if (!b) {
        if (!a.extension) fail(`${at}: not an extension, and ${label} does not have it`);
        ++newerFields;
        continue;
      }
      const t = theirType(b);
      if (!sameName(msg.name, a.name, b.name)) fail(`${at}: it has ${b.name} there`);
      if (a.offset !== b.offset) fail(`${at}: offset ${a.offset}, it says ${b.offset}`);
      if (a.type !== t.base) fail(`${at}: type ${a.type}, it says ${t.base}`);
      if (a.array_length !== t.length) fail(`${at}: array length ${a.array_length}, it says ${t.length}`);
      if (a.extension !== b.extension) fail(`${at}: extension ${a.extension}, it says ${b.extension}`);
      ++fields;
    }
  }
  for (const c of ours.constants) {
    const theirs = mappings[c.module][c.enum];
    if (!theirs) { fail(`${label}: ${c.enum}: no such enum in ${c.module}`); continue; }
    if (theirs[c.name] !== c.value) fail(`${label}: ${c.enum}.${c.name}: ${c.value}, it says ${theirs[c.name]}`);
  }
  return `${label} agrees: ${ours.messages.length} messages, ${fields} fields` +
    (strict ? '' : ` (${newerFields} newer extension fields it lacks)`) + `, ${ours.constants.length} constants`;
}

const lines = [
  compare(newer, `node-mavlink's mavlink-mappings ${require(path.join(path.dirname(require.resolve('node-mavlink')), '..', 'node_modules', 'mavlink-mappings', 'package.json')).version}`, true),
  compare(older, `mavlink-mappings ${require('mavlink-mappings/package.json').version}`, false),
];

// The parser's runtime table says the same as the structs.
if (ours.table.length !== ours.messages.length) fail(`table has ${ours.table.length} entries, structs ${ours.messages.length}`);
for (const entry of ours.table) {
  const msg = ours.messages.find((m) => m.id === entry.id);
  if (!msg) { fail(`table entry id ${entry.id} has no struct`); continue; }
  for (const key of ['name', 'crc_extra', 'base_length', 'length']) {
    if (entry[key] !== msg[key]) fail(`table ${entry.name}: ${key} ${entry[key]}, struct ${msg[key]}`);
  }
}
// The parser's table of every message it can check: all of minimal.xml and common.xml.
{
  const registry = { ...newer.minimal.REGISTRY, ...newer.common.REGISTRY };
  const theirs = Object.values(registry);
  if (ours.known.length !== theirs.length) fail(`known messages: ${ours.known.length}, mavlink-mappings has ${theirs.length}`);
  for (const entry of ours.known) {
    const cls = registry[entry.id];
    if (!cls) { fail(`known ${entry.name} (id ${entry.id}): not in mavlink-mappings`); continue; }
    const firstExtension = cls.FIELDS.find((f) => f.extension);
    const base = firstExtension ? firstExtension.offset : cls.PAYLOAD_LENGTH;
    if (cls.MSG_NAME !== entry.name || cls.MAGIC_NUMBER !== entry.crc_extra || base !== entry.base_length || cls.PAYLOAD_LENGTH !== entry.length) {
      fail(`known ${entry.name} (id ${entry.id}): ${JSON.stringify(entry)}, mavlink-mappings ${cls.MSG_NAME} crc ${cls.MAGIC_NUMBER} base ${base} length ${cls.PAYLOAD_LENGTH}`);
    }
    const struct = ours.table.find((t) => t.id === entry.id);
    if (struct && JSON.stringify(struct) !== JSON.stringify(entry)) fail(`known ${entry.name}: differs from the struct table`);
  }
  lines.push(`known_messages() agrees: ${ours.known.length} messages of minimal.xml and common.xml`);
}

const names = new Set(ours.messages.map((m) => m.name));
for (const name of REQUIRED) if (!names.has(name)) fail(`${name}: missing from the codec`);

if (failures.length > 0) {
  for (const f of failures) console.error(`MISMATCH ${f}`);
  console.error(`${failures.length} mismatches`);
  process.exit(1);
}
for (const line of lines) console.log(line);
