// aerie-autopilot end to end over real sockets, with node-mavlink as the simulator and the
// ground station (an independent MAVLink implementation): the stand-in connects out over TCP
// (as PX4 SITL does), answers each HIL_SENSOR with one HIL_ACTUATOR_CONTROLS in lockstep,
// heartbeats over UDP as fixed-wing PX4, arms on a ground station's command once its sensors
// and GPS are good, then flies (throttle on output 4); SIGTERM stops it cleanly.
// Usage: node standin_e2e.cjs path/to/aerie-autopilot
'use strict';
const { spawn } = require('child_process');
const dgram = require('dgram');
const net = require('net');
const { PassThrough } = require('stream');
const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } = require('node-mavlink');

const program = process.argv[2];
const SYSID = 3;
const STEPS = 1000;  // 4 s of sensor time at 250 Hz
const registry = { ...minimal.REGISTRY, ...common.REGISTRY };
const simulator = new MavLinkProtocolV2(255, 0);
const gcs = new MavLinkProtocolV2(255, 190);
const failures = [];
const fail = (what) => failures.push(what);
let seqSim = 0;
let seqGcs = 0;

function sensor(step) {
  const m = new common.HilSensor();
  Object.assign(m, {
    timeUsec: BigInt(step * 4000), xacc: 0, yacc: 0, zacc: -9.80665, xgyro: 0, ygyro: 0, zgyro: 0,
    xmag: 0.21, ymag: 0, zmag: 0.42, absPressure: 1013.25, diffPressure: 2.45, pressureAlt: 100,
    temperature: 15, fieldsUpdated: 0x1FFF, id: 0,
  });
  return m;
}
function gps(step) {
  const m = new common.HilGps();
  const t = step * 0.004;
  Object.assign(m, {
    timeUsec: BigInt(step * 4000), lat: Math.round((47.397742 + 20 * t / 111195) * 1e7), lon: 85455940,
    alt: 500000, eph: 30, epv: 40, vel: 2000, vn: 2000, ve: 0, vd: 0, cog: 0, fixType: 3,
    satellitesVisible: 12, id: 0, yaw: 0,
  });
  return m;
}

function reader(stream, onMessage) {
  stream.pipe(new MavLinkPacketSplitter()).pipe(new MavLinkPacketParser()).on('data', (packet) => {
    const clazz = registry[packet.header.msgid];
    if (clazz) onMessage(packet.header, packet.protocol.data(packet.payload, clazz), clazz.MSG_NAME);
  });
}

const state = {
  sent: 0, answered: 0, armedAt: -1, armAck: null, heartbeat: null, throttleArmed: 0,
  modeAfterArm: 0, gcsPeer: null, stdout: '',
};

const tcp = net.createServer();
const udp = dgram.createSocket('udp4');

function finish(child, code) {
  tcp.close();
  udp.close();
  if (state.answered !== STEPS) fail(`answered ${state.answered} of ${STEPS} HIL_SENSOR`);
  if (!state.heartbeat) fail('no HEARTBEAT on the command link');
  else if (state.heartbeat.type !== 1 || state.heartbeat.autopilot !== 12) fail(`heartbeat type ${state.heartbeat.type} autopilot ${state.heartbeat.autopilot}`);
  if (!state.armAck || state.armAck.result !== 0) fail(`arm ack ${JSON.stringify(state.armAck)}`);
  if (state.modeAfterArm !== 129) fail(`HIL_ACTUATOR_CONTROLS.mode after arming ${state.modeAfterArm}, want 129`);
  if (!(state.throttleArmed > 0)) fail(`throttle (output 4) armed ${state.throttleArmed}`);
  if (code !== 0) fail(`exit code ${code}`);
  if (!/stopped/.test(state.stdout)) fail('no "stopped" line');
  if (!new RegExp(`${STEPS} HIL_SENSOR, \\d+ HIL_GPS, ${STEPS} HIL_ACTUATOR_CONTROLS`).test(state.stdout)) fail(`summary: ${state.stdout}`);
  if (failures.length > 0) {
    for (const f of failures) console.error(`FAIL ${f}`);
    console.error(state.stdout);
    process.exit(1);
  }
  console.log(`lockstep: ${state.answered} HIL_SENSOR answered one each; armed at step ${state.armedAt}; clean stop`);
}

tcp.listen(0, '127.0.0.1', () => {
  udp.bind(0, '127.0.0.1', () => {
    const child = spawn(program, ['--link', `tcpout://127.0.0.1:${tcp.address().port}`,
      '--command-link', `udpout://127.0.0.1:${udp.address().port}`, '--sysid', String(SYSID)]);
    child.stdout.on('data', (d) => { state.stdout += d; });
    child.stderr.on('data', (d) => { state.stdout += d; });
    child.on('exit', (code) => finish(child, code));
    const timer = setTimeout(() => { fail('timed out'); child.kill('SIGTERM'); }, 60000);

    udp.on('message', (buffer, rinfo) => {
      state.gcsPeer = rinfo;
      const datagram = new PassThrough();
      reader(datagram, (header, data, name) => {
        if (name === 'HEARTBEAT' && header.sysid === SYSID) {
          state.heartbeat = data;
          const hb = new minimal.Heartbeat();
          Object.assign(hb, { type: 6, autopilot: 8, baseMode: 0, customMode: 0, systemStatus: 4, mavlinkVersion: 3 });
          udp.send(gcs.serialize(hb, seqGcs++ % 256), rinfo.port, rinfo.address);
        }
        if (name === 'COMMAND_ACK' && data.command === 400) state.armAck = data;
      });
      datagram.end(buffer);
    });

    tcp.on('connection', (socket) => {
      let step = 0;
      const next = () => {
        ++step;
        if (step === 600 && state.gcsPeer) {
          const arm = new common.CommandLong();
          Object.assign(arm, { command: 400, targetSystem: SYSID, targetComponent: 1, confirmation: 0,
            _param1: 1, _param2: 0, _param3: 0, _param4: 0, _param5: 0, _param6: 0, _param7: 0 });
          udp.send(gcs.serialize(arm, seqGcs++ % 256), state.gcsPeer.port, state.gcsPeer.address);
        }
        const frames = [simulator.serialize(sensor(step), seqSim++ % 256)];
        if (step % 25 === 1) frames.push(simulator.serialize(gps(step), seqSim++ % 256));
        socket.write(Buffer.concat(frames));
        state.sent = step;
      };
      reader(socket, (header, data, name) => {
        if (name !== 'HIL_ACTUATOR_CONTROLS') return;
        if (Number(data.timeUsec) !== state.sent * 4000) fail(`controls for ${data.timeUsec}, sensor ${state.sent * 4000}`);
        if (Number(data.flags) !== 1) fail(`flags ${data.flags}`);
        ++state.answered;
        if (data.mode === 129 && state.armedAt < 0) state.armedAt = state.sent;
        if (data.mode === 129) { state.modeAfterArm = 129; state.throttleArmed = data.controls[4]; }
        if (state.answered < STEPS) {
          // Wait a little for the arming exchange over UDP before going on: lockstep allows it.
          if (state.sent === 600) setTimeout(next, 300); else next();
        } else {
          clearTimeout(timer);
          setTimeout(() => child.kill('SIGTERM'), 200);
        }
      });
      next();
    });
  });
});
