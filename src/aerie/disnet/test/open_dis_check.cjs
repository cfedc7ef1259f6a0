// The independent check of DisNetIO: open-dis (npm, interop/) decodes what aerie sends over
// a real UDP socket, and every field is compared with values computed here from the
// scenario, with this file's own WGS84 and attitude math (none of aerie's code).
//
//   node open_dis_check.cjs synthetic PROGRAM   four UAVs with chosen attitudes: north and
//                                               east level, banked 30 deg, and level north
//                                               at the equator (disnet_synthetic_sender)
//   node open_dis_check.cjs run AERIE FILE      `aerie run FILE --dis 127.0.0.1:PORT`
//                                               (dis_players.edl): ids, force, type,
//                                               marking, location, velocity, orientation,
//                                               heartbeats and the Remove Entity at the end
'use strict';
const dgram = require('dgram');
const { spawn } = require('child_process');
const dis = require('open-dis/dist/dis7.min.js');

const [mode, program, scenario] = process.argv.slice(2);
let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures++;
    console.error('FAIL: ' + what);
  }
}
function near(got, want, tol, what) {
  check(Math.abs(got - want) <= tol, `${what}: got ${got}, want ${want} (+-${tol})`);
}
const deg = Math.PI / 180;
// Angles compared on the circle (phi = 180 deg and -180 deg are one attitude).
function nearAngle(got, want, tol, what) {
  const d = Math.atan2(Math.sin(got - want), Math.cos(got - want));
  check(Math.abs(d) <= tol, `${what}: got ${got / deg} deg, want ${want / deg} deg`);
}

// WGS84.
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
// North, east and down unit vectors in ECEF at a latitude and longitude.
function ned(latDeg, lonDeg) {
  const p = latDeg * deg;
  const l = lonDeg * deg;
  return {
    n: [-Math.sin(p) * Math.cos(l), -Math.sin(p) * Math.sin(l), Math.cos(p)],
    e: [-Math.sin(l), Math.cos(l), 0],
    d: [-Math.cos(p) * Math.cos(l), -Math.cos(p) * Math.sin(l), -Math.sin(p)],
  };
}
const add = (u, v) => u.map((x, i) => x + v[i]);
const scale = (u, s) => u.map((x) => x * s);
const dist = (u, v) => Math.hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]);
// The body axes in ECEF that DIS Euler angles (psi about Z, theta about the new Y, phi about
// the new X) describe: the rows of R1(phi) R2(theta) R3(psi).
function bodyAxes(o) {
  const [cps, sps] = [Math.cos(o.psi), Math.sin(o.psi)];
  const [cth, sth] = [Math.cos(o.theta), Math.sin(o.theta)];
  const [cph, sph] = [Math.cos(o.phi), Math.sin(o.phi)];
  return {
    x: [cth * cps, cth * sps, -sth],
    y: [sph * sth * cps - cph * sps, sph * sth * sps + cph * cps, sph * cth],
    z: [cph * sth * cps + sph * sps, cph * sth * sps - sph * cps, cph * cth],
  };
}
// The body axes in ECEF of a body with heading, pitch and roll in the local NED frame.
function expectedAxes(latDeg, lonDeg, headingDeg, pitchDeg, rollDeg) {
  const { n, e, d } = ned(latDeg, lonDeg);
  const [cps, sps] = [Math.cos(headingDeg * deg), Math.sin(headingDeg * deg)];
  const [cth, sth] = [Math.cos(pitchDeg * deg), Math.sin(pitchDeg * deg)];
  const [cph, sph] = [Math.cos(rollDeg * deg), Math.sin(rollDeg * deg)];
  const comb = (cn, ce, cd) => add(add(scale(n, cn), scale(e, ce)), scale(d, cd));
  return {
    x: comb(cth * cps, cth * sps, -sth),
    y: comb(sph * sth * cps - cph * sps, sph * sth * sps + cph * cps, sph * cth),
    z: comb(cph * sth * cps + sph * sps, cph * sth * sps - sph * cps, cph * cth),
  };
}
function checkAxes(o, want, what) {
  const got = bodyAxes(o);
  for (const k of ['x', 'y', 'z']) {
    check(dist(got[k], want[k]) < 1e-6,
          `${what}: body ${k} axis ${JSON.stringify(got[k])}, want ${JSON.stringify(want[k])}`);
  }
}
// DIS Euler angles of a body in NED at (lat, lon), from this file's own matrices (the usual
// extraction; the tests pick attitudes away from theta = +-90 except the equator case).
function expectedEuler(latDeg, lonDeg, headingDeg, pitchDeg, rollDeg) {
  const ax = expectedAxes(latDeg, lonDeg, headingDeg, pitchDeg, rollDeg);
  return {
    psi: Math.atan2(ax.x[1], ax.x[0]),
    theta: Math.atan2(-ax.x[2], Math.hypot(ax.x[0], ax.x[1])),
    phi: Math.atan2(ax.y[2], ax.z[2]),
  };
}
function marking(m) {
  let s = '';
  for (const c of m.characters) {
    if (c === 0) break;
    s += String.fromCharCode(c);
  }
  return s;
}
function velocityOf(latDeg, lonDeg, headingDeg, speed) {
  const { n, e } = ned(latDeg, lonDeg);
  return add(scale(n, speed * Math.cos(headingDeg * deg)), scale(e, speed * Math.sin(headingDeg * deg)));
}

const factory = new dis.PduFactory();
const received = [];
const socket = dgram.createSocket('udp4');
socket.on('message', (msg) => {
  const ab = msg.buffer.slice(msg.byteOffset, msg.byteOffset + msg.length);
  received.push({ pdu: factory.createPdu(ab), size: msg.length });
});

function finish() {
  socket.close();
  if (failures > 0) {
    console.error(`${failures} check(s) failed`);
    process.exit(1);
  }
  console.log('all checks passed');
}

function run(cmd, args, done) {
  const child = spawn(cmd, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  child.stdout.on('data', (d) => { out += d; });
  child.stderr.on('data', (d) => { out += d; });
  const timer = setTimeout(() => { child.kill('SIGKILL'); }, 120000);
  child.on('close', (code) => {
    clearTimeout(timer);
    process.stdout.write(out);
    check(code === 0, `${cmd} exited with ${code}`);
    // Datagrams on loopback are in the socket already; give the event loop a moment.
    setTimeout(() => done(out), 300);
  });
}

function entityStates(id) {
  return received.filter((r) => r.pdu.pduType === 1 && r.pdu.entityID.entityID === id)
    .map((r) => r.pdu);
}
function removes(id) {
  return received.filter((r) => r.pdu.pduType === 12 && r.pdu.receivingEntityID.entityID === id)
    .map((r) => r.pdu);
}
function checkCommon(p, id, force, mark, what) {
  check(p.protocolVersion === 7, `${what}: protocol version ${p.protocolVersion}`);
  check(p.exerciseID === 1, `${what}: exercise ${p.exerciseID}`);
  check(p.protocolFamily === 1, `${what}: protocol family ${p.protocolFamily}`);
  check(p.length === 144, `${what}: length ${p.length}`);
  check(p.entityID.siteID === 1 && p.entityID.applicationID === 1 && p.entityID.entityID === id,
        `${what}: entity id ${JSON.stringify(p.entityID)}`);
  check(p.forceId === force, `${what}: force ${p.forceId}, want ${force}`);
  const t = p.entityType;
  check(t.entityKind === 1 && t.domain === 2 && t.country === 225 && t.category === 50 &&
        t.subcategory === 0 && t.specific === 0 && t.extra === 0,
        `${what}: entity type ${JSON.stringify(t)}`);
  check(p.marking.characterSet === 1, `${what}: marking character set ${p.marking.characterSet}`);
  check(marking(p.marking) === mark, `${what}: marking '${marking(p.marking)}', want '${mark}'`);
  check(p.deadReckoningParameters.deadReckoningAlgorithm === 5,
        `${what}: dead reckoning ${p.deadReckoningParameters.deadReckoningAlgorithm} (DRM_FVW 5)`);
  check(p.entityAppearance === (1 << 22), `${what}: appearance ${p.entityAppearance}`);
}
function checkRemove(id, what) {
  const r = removes(id);
  check(r.length === 1, `${what}: ${r.length} Remove Entity PDUs`);
  if (r.length !== 1) return;
  check(r[0].protocolFamily === 5 && r[0].length === 28, `${what}: Remove Entity header`);
  check(r[0].originatingEntityID.siteID === 1 && r[0].originatingEntityID.applicationID === 1 &&
        r[0].originatingEntityID.entityID === 0, `${what}: originating id`);
  check(r[0].receivingEntityID.siteID === 1 && r[0].receivingEntityID.applicationID === 1,
        `${what}: receiving id`);
  // The Remove comes after every Entity State of the entity.
  const last = received.map((x) => x.pdu).lastIndexOf(entityStates(id).slice(-1)[0]);
  check(received.map((x) => x.pdu).indexOf(r[0]) > last, `${what}: Remove before an Entity State`);
}
const vec = (v) => [v.x, v.y, v.z];

function checkSynthetic() {
  const cases = [
    { id: 1, mark: 'north', force: 1, lat: 39, lon: -105, alt: 3000, hdg: 0, roll: 0 },
    { id: 2, mark: 'east', force: 2, lat: 39, lon: -105, alt: 3000, hdg: 90, roll: 0 },
    { id: 3, mark: 'bank30', force: 3, lat: 39, lon: -105, alt: 3000, hdg: 0, roll: 30 },
    { id: 4, mark: 'equator', force: 0, lat: 0, lon: 0, alt: 1000, hdg: 0, roll: 0 },
  ];
  for (const c of cases) {
    const es = entityStates(c.id);
    const what = `entity ${c.id} (${c.mark})`;
    check(es.length === 1, `${what}: ${es.length} Entity State PDUs`);
    if (es.length === 0) continue;
    const p = es[0];
    checkCommon(p, c.id, c.force, c.mark, what);
    check(dist(vec(p.entityLocation), ecef(c.lat, c.lon, c.alt)) < 1e-6, `${what}: location`);
    check(dist(vec(p.entityLinearVelocity), velocityOf(c.lat, c.lon, c.hdg, 25)) < 1e-5,
          `${what}: velocity ${JSON.stringify(p.entityLinearVelocity)}`);
    checkAxes(p.entityOrientation, expectedAxes(c.lat, c.lon, c.hdg, 0, c.roll), what);
    if (c.id !== 4) {
      const want = expectedEuler(c.lat, c.lon, c.hdg, 0, c.roll);
      for (const k of ['psi', 'theta', 'phi']) {
        nearAngle(p.entityOrientation[k], want[k], 1e-6, `${what}: ${k}`);
      }
    } else {
      // At lat 0, lon 0 north is +Z: level north is theta = -90 deg.
      near(p.entityOrientation.theta, -Math.PI / 2, 1e-6, `${what}: theta`);
    }
    checkRemove(c.id, what);
  }
  // Worked values at 39 N 105 W, so the case reads by hand: level north points the nose at
  // psi = 180 - 105 = 75 deg, up out of the equatorial plane by theta = 39 - 90 = -51 deg,
  // and the right wing (east) then lies opposite psi's own y axis: phi = 180 deg.
  const n = entityStates(1)[0];
  if (n) {
    nearAngle(n.entityOrientation.psi, 75 * deg, 1e-6, 'north: psi');
    nearAngle(n.entityOrientation.theta, -51 * deg, 1e-6, 'north: theta');
    nearAngle(n.entityOrientation.phi, 180 * deg, 1e-6, 'north: phi');
  }
}

function checkRun(out) {
  check(/DIS v7 to 127\.0\.0\.1:\d+ \(UDP unicast\), exercise 1, site 1, application 1/.test(out),
        'the start line says where DIS goes');
  const players = [
    { id: 11, mark: 'north1', force: 1, lat: 39.01, lon: -105, alt: 3000, hdg: 0, v: 20 },
    { id: 12, mark: 'east1', force: 2, lat: 39, lon: -105.02, alt: 3200, hdg: 90, v: 25 },
    { id: 13, mark: 'Rascal11-13', force: 3, lat: 38.99, lon: -104.99, alt: 2800, hdg: 45, v: 30 },
  ];
  for (const c of players) {
    const es = entityStates(c.id);
    const what = `player ${c.id} (${c.mark})`;
    // 11 s of straight steady flight: the first state and heartbeats at 5 and 10 s.
    check(es.length === 3, `${what}: ${es.length} Entity State PDUs, want 3`);
    if (es.length === 0) continue;
    const p = es[0];
    checkCommon(p, c.id, c.force, c.mark, what);
    check(dist(vec(p.entityLocation), ecef(c.lat, c.lon, c.alt)) < 1e-6,
          `${what}: location ${JSON.stringify(p.entityLocation)} vs ${ecef(c.lat, c.lon, c.alt)}`);
    check(dist(vec(p.entityLinearVelocity), velocityOf(c.lat, c.lon, c.hdg, c.v)) < 1e-4,
          `${what}: velocity`);
    checkAxes(p.entityOrientation, expectedAxes(c.lat, c.lon, c.hdg, 0, 0), what);
    // Each heartbeat is where straight flight at that speed has taken the player.
    for (let k = 1; k < es.length; k++) {
      near(dist(vec(es[k].entityLocation), vec(p.entityLocation)), 5 * k * c.v, 0.05,
           `${what}: distance flown at heartbeat ${k}`);
    }
    checkRemove(c.id, what);
  }
  check(received.length === 3 * 3 + 3, `${received.length} PDUs in all, want 12`);
}

socket.bind(0, '127.0.0.1', () => {
  const port = socket.address().port;
  if (mode === 'synthetic') {
    run(program, [String(port)], () => { checkSynthetic(); finish(); });
  } else if (mode === 'run') {
    run(program, ['run', scenario, '--dis', `127.0.0.1:${port}`, '--fast', '--duration', '11'],
        (out) => { checkRun(out); finish(); });
  } else {
    console.error('usage: open_dis_check.cjs synthetic PROGRAM | run AERIE FILE');
    process.exit(2);
  }
});
