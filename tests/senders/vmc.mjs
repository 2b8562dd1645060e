// VMC as another program writes it: osc-min (a JavaScript OSC library the player shares no
// code with) encodes the bundles a VMC performer sends — nested bundles with time tags, values
// as float32, float64 and int32, the head bone's quaternion, addresses the player ignores —
// and `chartoon play --live vmc --headless --record` plays them onto the Default face through
// the shipped VRM map and through a map of the head's angles. The recorded last frame holds
// the values worked out by hand from the maps (docs/live-protocol.md, "VMC").
//   node vmc.mjs --chartoon build/bin/chartoon --repertoire repertoire --work DIR
import { spawn } from 'node:child_process';
import dgram from 'node:dgram';
import fs from 'node:fs';
import path from 'node:path';
import osc from 'osc-min';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
for (const k of ['chartoon', 'repertoire', 'work']) if (!args[k]) throw new Error(`--${k} is needed`);

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok' : 'FAILED'}: ${what}`);
  if (!ok) failures++;
}

const f32 = (v) => ({ type: 'float', value: v });
const f64 = (v) => ({ type: 'double', value: v });
const i32 = (v) => ({ type: 'integer', value: v });
const str = (v) => ({ type: 'string', value: v });
const val = (name, v) => ({ address: '/VMC/Ext/Blend/Val', args: [str(name), v] });
// Unity's quaternion (x right, y up, z forward) of a turn about one axis, in degrees.
function quaternion(axis, degrees) {
  const h = (degrees * Math.PI) / 360;
  const q = [0, 0, 0, Math.cos(h)];
  q['xyz'.indexOf(axis)] = Math.sin(h);
  return q;
}
const bone = (name, q) => ({ address: '/VMC/Ext/Bone/Pos', args: [str(name), f32(0), f32(1.4), f32(0.02), ...q.map(f32)] });

// Plays `frames` (datagrams, each a list of OSC packets) at 30 a second into a headless player,
// and returns its recording's last row by column.
async function play(name, map, frames) {
  const work = path.join(args.work, name);
  fs.rmSync(work, { recursive: true, force: true });
  fs.mkdirSync(work, { recursive: true });
  const recorded = path.join(work, 'recorded.ctmovie');
  const face = path.join(args.repertoire, 'faces/default.ctface');
  const child = spawn(args.chartoon, ['play', face, '--live', 'vmc', '--listen', 'udp://127.0.0.1:0', '--map', map, '--headless', '--duration', '3',
    '--hold', '-1', '--record', recorded, '--stats'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '', err = '';
  child.stdout.on('data', (d) => (out += d));
  child.stderr.on('data', (d) => (err += d));
  const exited = new Promise((resolve) => child.on("exit", (code, signal) => resolve(code ?? signal)));
  const listening = /listening for vmc on udp:\/\/127\.0\.0\.1:(\d+)/;
  for (let waited = 0; !listening.test(err); waited += 20) {
    if (waited > 10000) throw new Error(`the player did not say where it listens: ${err}`);
    await new Promise((r) => setTimeout(r, 20));
  }
  const port = Number(listening.exec(err)[1]);
  const socket = dgram.createSocket('udp4');
  let sent = 0;
  for (const datagram of frames) {
    for (const packet of datagram) {
      const bytes = osc.toBuffer(packet);
      await new Promise((resolve, reject) => socket.send(bytes, port, '127.0.0.1', (e) => (e ? reject(e) : resolve())));
      sent++;
    }
    await new Promise((r) => setTimeout(r, 33));
  }
  socket.close();
  const status = await exited;
  console.log(err.trim());
  console.log(out.trim());
  check(status === 0, `${name}: the player exits 0 (${status})`);
  check(new RegExp(`${sent} packets, \\d+ frames, dropped 0 malformed, 0 truncated`).test(out), `${name}: all ${sent} datagrams read, none refused`);
  const rows = fs.readFileSync(recorded, 'utf8').split('\n').filter((l) => l && !l.startsWith('#'));
  const header = rows[0].split('\t');
  const last = rows.at(-1).split('\t').map(Number);
  return Object.fromEntries(header.map((h, i) => [h, last[i]]));
}

const near = (a, b) => Math.abs(a - b) < 1e-5;

// A performer through the shipped VRM map: 30 frames, each a bundle holding a bundle of the
// values (as a VMC sender groups them), the head, and the Apply that makes them a frame. Like
// VSeeFace, it sends every VRM 0.x preset every frame, most of them 0.
const presets = ['Blink', 'Blink_R', 'I', 'U', 'E', 'Angry', 'Sorrow', 'Fun', 'LookUp', 'LookDown', 'LookRight'];
const vrm = [];
for (let k = 0; k < 30; k++) {
  vrm.push([
    {
      oscType: 'bundle',
      timetag: new Date(),
      elements: [
        { address: '/VMC/Ext/OK', args: [i32(1)] },
        { address: '/VMC/Ext/T', args: [f32(k / 30)] },
        {
          oscType: 'bundle',
          timetag: null,
          elements: [val('A', f32(0.5)), val('O', f64(0.7)), val('Joy', f32(0.625)), val('LookLeft', f32(0.375)), val('Blink_L', i32(1)),
            ...presets.map((p) => val(p, f32(0)))],
        },
        bone('Head', quaternion('y', 0)),
        { address: '/VMC/Ext/Blend/Apply', args: [] },
      ],
    },
  ]);
}
{
  const v = await play('vrm', path.join(args.repertoire, 'maps/vrm-default.ctmap'), vrm);
  // The map adds to each parameter's neutral (combine add, rest 0): mouth.open is
  // max(A, O, 0.8 E, 0.6 U, 0.5 I), mouth.smile Joy + 0.5 Fun − 0.8 Sorrow − 0.3 Angry, gaze.x
  // LookLeft − LookRight, eye.right.open 1 − max(Blink, Blink_L), eye.left.open 1 − max(Blink, Blink_R).
  check(near(v['mouth.open'], 0.7), `mouth.open is O's 0.7 (a float64): ${v['mouth.open']}`);
  check(near(v['mouth.smile'], 0.625), `mouth.smile is Joy's 0.625: ${v['mouth.smile']}`);
  check(near(v['gaze.x'], 0.375), `gaze.x is LookLeft's 0.375: ${v['gaze.x']}`);
  check(near(v['eye.right.open'], 0), `Blink_L (an int32 1) shuts the screen-right eye: ${v['eye.right.open']}`);
  check(near(v['eye.left.open'], 1), `the other eye stays open: ${v['eye.left.open']}`);
}

// The head's angles, each frame two datagrams of a bare message each, outside any bundle: the
// bone, then Apply. A map of our own reads the angles the player makes of Unity's quaternion.
const headMap = path.join(args.work, 'head.ctmap');
fs.mkdirSync(args.work, { recursive: true });
fs.writeFileSync(headMap, `<chartoon-map format="1" combine="replace" rest="0">
  <parameter id="gaze.x" expr="Head.yaw / 30"/>
  <parameter id="gaze.y" expr="Head.pitch / 30"/>
  <parameter id="mouth.smile" expr="Head.roll / 30"/>
</chartoon-map>
`);
for (const [axis, degrees, parameter] of [['y', 12, 'gaze.x'], ['x', -9, 'gaze.y'], ['z', 6, 'mouth.smile']]) {
  const frames = [];
  for (let k = 0; k < 20; k++) frames.push([bone('Head', quaternion(axis, degrees)), { address: '/VMC/Ext/Blend/Apply', args: [] }]);
  const v = await play(`head-${axis}`, headMap, frames);
  for (const p of ['gaze.x', 'gaze.y', 'mouth.smile']) {
    const want = p === parameter ? degrees / 30 : 0;
    check(Math.abs(v[p] - want) < 1e-4, `a turn of ${degrees}° about Unity's ${axis} gives ${p} ${want}: ${v[p]}`);
  }
}

if (failures) {
  console.log(`${failures} failed`);
  process.exit(1);
}
console.log('all passed');
