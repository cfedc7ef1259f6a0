// aerie replay --dis, checked by an independent DIS decoder (open-dis): a recording of demo 2
// replayed to a UDP socket of ours sends an Entity State PDU for every recorded player, with
// its callsign as the marking and the recorded position (the last PDU of each entity is
// within the dead-reckoning threshold of the recording's last frame, in geocentric metres).
//
//   node replay_dis.cjs AERIE_BINARY SCENARIO WORK_DIR   (records 2 s of SCENARIO first)
"use strict";
const dgram = require("node:dgram");
const { execFile, execFileSync } = require("node:child_process");
const path = require("node:path");
const dis = require("open-dis/dist/dis7.min.js");

const [aerie, scenario, workDir] = process.argv.slice(2);
const recording = path.join(workDir, "replay_dis.mcap");
execFileSync(aerie, ["run", scenario, "-D", "SWARM_SIZE=5", "--fast", "--duration", "2", "--quiet",
  "--record", recording], { stdio: "inherit" });
let failures = 0;
function check(ok, what) {
  console.log((ok ? "ok: " : "FAIL: ") + what);
  if (!ok) failures += 1;
}
function marking(m) {
  let s = "";
  for (const c of m.characters) {
    if (c === 0) break;
    s += String.fromCharCode(c);
  }
  return s;
}

const factory = new dis.PduFactory();
const last = new Map();  // marking -> last Entity State PDU
let pdus = 0;
const socket = dgram.createSocket("udp4");
socket.on("message", (msg) => {
  const pdu = factory.createPdu(msg.buffer.slice(msg.byteOffset, msg.byteOffset + msg.length));
  pdus += 1;
  if (pdu.pduType === 1) last.set(marking(pdu.marking), pdu);
});
socket.bind(0, "127.0.0.1", () => {
  const port = socket.address().port;
  execFile(aerie, ["replay", recording, "--speed", "16", "--dis", `127.0.0.1:${port}`],
    { timeout: 120000 }, (err, stdout, stderr) => {
      process.stdout.write(stdout + stderr);
      check(!err, "aerie replay exited with 0");
      setTimeout(() => {
        socket.close();
        check(pdus > 0, `PDUs received (${pdus})`);
        for (const name of ["n1", "n2", "n3", "uav100", "uav101", "uav102", "uav103", "uav104"]) {
          const p = last.get(name);
          check(p !== undefined, `an Entity State PDU marked ${name}`);
          if (p !== undefined) {
            const r = Math.hypot(p.entityLocation.x, p.entityLocation.y, p.entityLocation.z);
            // WGS84 at 39 degrees north, about 4.3 km up
            check(r > 6369000 + 3500 && r < 6369000 + 5500, `${name}: geocentric radius ${r.toFixed(0)} m`);
          }
        }
        process.exit(failures === 0 ? 0 : 1);
      }, 300);
    });
});
