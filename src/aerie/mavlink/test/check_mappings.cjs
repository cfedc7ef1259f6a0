// Compares the codec's message facts (printed by mavlink_describe) with mavlink-mappings, an
// independent generation from MAVLink's common.xml: id, name, CRC_EXTRA, payload lengths
// (base and with extensions), and every field's name, wire offset, type, array length and
// extension flag; then the constants. Usage: node check_mappings.cjs path/to/mavlink_describe
'use strict';
const { execFileSync } = require('child_process');
const { minimal, common } = require('mavlink-mappings');

const REQUIRED = [
  'HEARTBEAT', 'SYS_STATUS', 'SYSTEM_TIME', 'STATUSTEXT', 'PARAM_SET', 'PARAM_VALUE',
  'PARAM_REQUEST_READ', 'COMMAND_LONG', 'COMMAND_INT', 'COMMAND_ACK', 'SET_MODE',
  'MISSION_COUNT', 'MISSION_REQUEST', 'MISSION_REQUEST_INT', 'MISSION_ITEM', 'MISSION_ITEM_INT',
  'MISSION_ACK', 'MISSION_CURRENT', 'MISSION_ITEM_REACHED', 'MISSION_CLEAR_ALL', 'HIL_CONTROLS',
  'HIL_ACTUATOR_CONTROLS', 'HIL_SENSOR', 'HIL_GPS', 'HIL_STATE_QUATERNION',
  'GLOBAL_POSITION_INT', 'ATTITUDE', 'SET_POSITION_TARGET_GLOBAL_INT', 'TIMESYNC',
];

const ours = JSON.parse(execFileSync(process.argv[2], { encoding: 'utf8' }));
const registry = { ...minimal.REGISTRY, ...common.REGISTRY };
const failures = [];
const fail = (what) => failures.push(what);
const camel = (snake) => snake.replace(/_([a-z0-9])/g, (_, c) => c.toUpperCase());

// mavlink-mappings writes 'char[]' with a length, and HEARTBEAT's version as a special type.
function theirType(field) {
  const base = field.type.replace(/\[\]$/, '').replace(/^uint8_t_mavlink_version$/, 'uint8_t');
  return { base, length: field.type.endsWith('[]') ? field.length : 0 };
}

let fieldsChecked = 0;
for (const msg of ours.messages) {
  const where = `${msg.name} (id ${msg.id})`;
  const cls = registry[msg.id];
  if (!cls) { fail(`${where}: no such id in mavlink-mappings`); continue; }
  if (cls.MSG_NAME !== msg.name) fail(`${where}: mavlink-mappings names id ${msg.id} ${cls.MSG_NAME}`);
  if (cls.MAGIC_NUMBER !== msg.crc_extra) fail(`${where}: CRC_EXTRA ${msg.crc_extra}, mavlink-mappings ${cls.MAGIC_NUMBER}`);
  if (cls.PAYLOAD_LENGTH !== msg.length) fail(`${where}: length ${msg.length}, mavlink-mappings ${cls.PAYLOAD_LENGTH}`);
  const firstExtension = cls.FIELDS.find((f) => f.extension);
  const theirBase = firstExtension ? firstExtension.offset : cls.PAYLOAD_LENGTH;
  if (theirBase !== msg.base_length) fail(`${where}: base length ${msg.base_length}, mavlink-mappings ${theirBase}`);
  if (cls.FIELDS.length !== msg.fields.length) {
    fail(`${where}: ${msg.fields.length} fields, mavlink-mappings ${cls.FIELDS.length}`);
  }
  const n = Math.min(cls.FIELDS.length, msg.fields.length);
  for (let i = 0; i < n; ++i) {
    const a = msg.fields[i];
    const b = cls.FIELDS[i];
    const t = theirType(b);
    const at = `${where} field ${i} ${a.name}`;
    if (camel(a.name) !== b.name) fail(`${at}: mavlink-mappings has ${b.name} there`);
    if (a.offset !== b.offset) fail(`${at}: offset ${a.offset}, mavlink-mappings ${b.offset}`);
    if (a.type !== t.base) fail(`${at}: type ${a.type}, mavlink-mappings ${t.base}`);
    if (a.array_length !== t.length) fail(`${at}: array length ${a.array_length}, mavlink-mappings ${t.length}`);
    if (a.extension !== b.extension) fail(`${at}: extension ${a.extension}, mavlink-mappings ${b.extension}`);
    ++fieldsChecked;
  }
}

// The parser's runtime table says the same as the structs.
if (ours.table.length !== ours.messages.length) fail(`table has ${ours.table.length} entries, structs ${ours.messages.length}`);
for (const entry of ours.table) {
  const msg = ours.messages.find((m) => m.id === entry.id);
  if (!msg) { fail(`table entry id ${entry.id} has no struct`); continue; }
  for (const key of ['name', 'crc_extra', 'base_length', 'length']) {
    if (entry[key] !== msg[key]) fail(`table ${entry.name}: ${key} ${entry[key]}, struct ${msg[key]}`);
  }
}

const names = new Set(ours.messages.map((m) => m.name));
for (const name of REQUIRED) if (!names.has(name)) fail(`${name}: missing from the codec`);

const modules = { minimal, common };
for (const c of ours.constants) {
  const theirs = modules[c.module][c.enum];
  if (!theirs) { fail(`${c.enum}: no such enum in mavlink-mappings ${c.module}`); continue; }
  if (theirs[c.name] !== c.value) fail(`${c.enum}.${c.name}: ${c.value}, mavlink-mappings ${theirs[c.name]}`);
}

if (failures.length > 0) {
  for (const f of failures) console.error(`MISMATCH ${f}`);
  console.error(`${failures.length} mismatches`);
  process.exit(1);
}
console.log(`mavlink-mappings agrees: ${ours.messages.length} messages, ${fieldsChecked} fields, ${ours.constants.length} constants`);
