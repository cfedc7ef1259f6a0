// An independent DIS peer (the npm package open-dis, interop/) in aerie's multicast group:
// it plays another simulator's entity, flying a straight line north at 20 m/s 2 km east of
// aerie's six Reynolds UAVs (peer.epp), and decodes aerie's own PDUs. Run twice from the same
// seed: once sending, once silent (the control). The checks: aerie's PDUs decode with its
// ids; the entity arrived in aerie (its console line); and the UAVs ended nearer the entity's
// track when it was there than when it was not (they flock toward it).
//
//   node open_dis_peer.cjs AERIE PEER_EPP GROUP PORT SECONDS
'use strict';
const dgram = require('dgram');
const { spawn } = require('child_process');
const dis = require('open-dis/dist/dis7.min.js');

const [aerie, scenario, group, portText, secondsText] = process.argv.slice(2);
const port = Number(portText);
const seconds = Number(secondsText);
let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures++;
    console.error('FAIL: ' + what);
  }
}

// WGS84 and the local north/east/down axes, written here (none of aerie's code).
const deg = Math.PI / 180;
const a = 6378137.0;
const f = 1 / 298.257223563;
const e2 = f * (2 - f);
function ecef(latDeg, lonDeg, alt) {
  const p = latDeg * deg;
  const l = lonDeg * deg;
  const n = a / Math.sqrt(1 - e2 * Math.sin(p) ** 2);
  return [(n + alt) * Math.cos(p) * Math.cos(l), (n + alt) * Math.cos(p) * Math.sin(l),
          (n * (1 - e2) + alt) * Math.sin(p)];
}
const lat0 = 39;
const lon0 = -105;
const north = [-Math.sin(lat0 * deg) * Math.cos(lon0 * deg), -Math.sin(lat0 * deg) * Math.sin(lon0 * deg),
               Math.cos(lat0 * deg)];
const east = [-Math.sin(lon0 * deg), Math.cos(lon0 * deg), 0];
const add = (u, v) => u.map((x, i) => x + v[i]);
const scale = (u, s) => u.map((x) => x * s);
const dist = (u, v) => Math.hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]);
const start = add(ecef(lat0, lon0, 4267), scale(east, 2000));
const speed = 20;
const peerAt = (t) => add(start, scale(north, speed * t));

function entityState(t) {
  const p = new dis.EntityStatePdu();
  p.exerciseID = 1;
  p.entityID.siteID = 42;
  p.entityID.applicationID = 7;
  p.entityID.entityID = 1;
  p.forceId = 1;
  p.entityType.entityKind = 1;
  p.entityType.domain = 2;
  p.entityType.country = 225;
  const [x, y, z] = peerAt(t);
  p.entityLocation.x = x;
  p.entityLocation.y = y;
  p.entityLocation.z = z;
  const v = scale(north, speed);
  p.entityLinearVelocity.x = v[0];
  p.entityLinearVelocity.y = v[1];
  p.entityLinearVelocity.z = v[2];
  p.deadReckoningParameters.deadReckoningAlgorithm = 2;  // DRM_FPW
  p.marking.characterSet = 1;
  const text = 'peer';
  for (let i = 0; i < 11; i++) p.marking.characters[i] = i < text.length ? text.charCodeAt(i) : 0;
  p.length = 144;
  const buffer = new ArrayBuffer(144);
  const out = new dis.OutputStream(buffer);
  p.encodeToBinary(out);
  return Buffer.from(out.toByteArray());
}

function once(send, done) {
  const socket = dgram.createSocket({ type: 'udp4', reuseAddr: true });
  const factory = new dis.PduFactory();
  const last = new Map();  // aerie entity id -> latest location
  let aeriePdus = 0;
  let startMs = 0;
  socket.on('message', (msg) => {
    if (msg.length < 12 || msg[2] !== 1) return;
    const ab = msg.buffer.slice(msg.byteOffset, msg.byteOffset + msg.length);
    const pdu = factory.createPdu(ab);
    if (pdu.entityID.siteID !== 1 || pdu.entityID.applicationID !== 1) return;
    aeriePdus++;
    check(pdu.entityID.entityID >= 100 && pdu.entityID.entityID <= 105,
          `aerie entity id ${pdu.entityID.entityID} (want the swarm's 100..105)`);
    const l = pdu.entityLocation;
    last.set(pdu.entityID.entityID, [l.x, l.y, l.z]);
  });
  socket.bind(port, () => {
    socket.addMembership(group, '127.0.0.1');
    socket.setMulticastInterface('127.0.0.1');
    const child = spawn(aerie, ['run', scenario, '--duration', String(seconds), '--seed', '3'],
                        { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    child.stdout.on('data', (d) => { out += d; });
    child.stderr.on('data', (d) => { out += d; });
    startMs = Date.now();
    const timer = send ? setInterval(() => {
      socket.send(entityState((Date.now() - startMs) / 1000), port, group);
    }, 500) : null;
    child.on('close', (code) => {
      if (timer) clearInterval(timer);
      const t = (Date.now() - startMs) / 1000;
      check(code === 0, `aerie exited with ${code}`);
      const d = [...last.values()].map((p) => dist(p, peerAt(t)));
      const mean = d.reduce((s, x) => s + x, 0) / Math.max(d.length, 1);
      socket.close();
      done({ out, mean, uavs: d.length, aeriePdus });
    });
  });
}

once(true, (withPeer) => {
  process.stdout.write(withPeer.out);
  check(/DIS input \S+: \d+ datagrams, \d+ entity states, 1 arrivals/.test(withPeer.out),
        'the peer entity arrived in aerie');
  check(withPeer.uavs === 6, `aerie's PDUs decoded for ${withPeer.uavs} UAVs, want 6`);
  once(false, (control) => {
    check(control.uavs === 6, `control: ${control.uavs} UAVs`);
    console.log(`mean distance from the UAVs to the peer's track at the end: ${withPeer.mean.toFixed(0)} m ` +
                `with the peer, ${control.mean.toFixed(0)} m without (control); aerie sent ` +
                `${withPeer.aeriePdus} PDUs`);
    check(withPeer.mean < control.mean - 100, 'the UAVs flocked toward the peer entity');
    if (failures > 0) {
      console.error(`${failures} check(s) failed`);
      process.exit(1);
    }
    console.log('all checks passed');
  });
});
