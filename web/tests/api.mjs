// The player's API as lottie-web's users know it: frames and milliseconds (goToAndStop,
// goToAndPlay), segments, markers from the animation's label tracks, backwards play, the
// enterFrame / loopComplete / complete events; set() refuses what is not a number; a missing
// engine file is named; and the package (web/package.json, the hand-written declarations in
// web/js/*.d.ts) declares what the classes have, compiled with TypeScript.
//   node api.mjs --chartoon build/bin/chartoon --face F.ctface --motion A.ctanim --work DIR
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { args, need, freshDir, exportSite, serve, browser, watch, check, main, openProbe } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'motion', 'work');
const web = new URL('../', import.meta.url).pathname;
const root = new URL('../../', import.meta.url).pathname;
const docs = fs.readFileSync(path.join(root, 'docs/web.md'), 'utf8');

const LABELS = `  <labels name="words">
    <label start="0.5" end="1.5" text="hello"/>
    <label start="2" end="2" text="beat"/>
  </labels>
  <labels name="phonemes">
    <label start="0.6" end="0.8" text="HH"/>
  </labels>
`;

// The members a class block of a .d.ts declares (its own, by name).
function declared(dts, cls) {
  const start = dts.indexOf(`export declare class ${cls} `);
  if (start < 0) return null;
  let depth = 0, i = dts.indexOf('{', start), end = i;
  for (; end < dts.length; ++end) {
    if (dts[end] === '{') ++depth;
    else if (dts[end] === '}' && --depth === 0) break;
  }
  const body = dts.slice(i + 1, end).replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
  const names = new Set();
  for (const line of body.split('\n')) {
    const m = /^\s*(?:private\s+|static\s+|readonly\s+)*(?:get\s+|set\s+)?([A-Za-z_$][\w$]*)\s*[(<:?]/.exec(line);
    if (m) names.add(m[1]);
  }
  return names;
}

await main(async () => {
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site');
  const { faceFile, motionFile } = exportSite(a.chartoon, a.face, a.motion, site);
  const motion = fs.readFileSync(path.join(site, motionFile), 'utf8');
  fs.writeFileSync(path.join(site, 'marked.ctanim'), motion.replace(/format="1"/, 'format="2"').replace('</chartoon-animation>', LABELS + '</chartoon-animation>'));
  // A site whose engine lost its WebAssembly file.
  fs.mkdirSync(path.join(site, 'nowasm'));
  for (const f of ['chartoon-player.js', 'canvas-replay.js', 'chartoon-engine.mjs']) fs.copyFileSync(path.join(site, f), path.join(site, 'nowasm', f));
  fs.writeFileSync(path.join(site, 'nowasm', 'index.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>no wasm</title>
<script type="module" src="chartoon-player.js"></script></head><body>
<chartoon-player id="p" face="../face/${faceFile}" animation="../${motionFile}" controls style="width:300px;height:400px"></chartoon-player></body></html>`);

  const server = await serve(site);
  const chromium = await browser();
  const errors = [];
  try {
    const page = await chromium.newPage();
    watch(page, errors);
    await page.setViewport({ width: 600, height: 600, deviceScaleFactor: 1 });
    await page.goto(`${server.url}/index.html`);
    await openProbe(page, 200, 250, `face/${faceFile}`, 'marked.ctanim');
    const r = await page.evaluate(async () => {
      const p = window.probe;
      const wait = (ms) => new Promise((res) => setTimeout(res, ms));
      const said = (fn) => { try { fn(); return ''; } catch (e) { return `${e.name}: ${e.message}`; } };
      const heard = { enterFrame: [], loopComplete: 0, loops: [], complete: 0, ended: 0, segmentStart: [], order: [] };
      p.addEventListener('enterFrame', (e) => { heard.enterFrame.push(e.detail); heard.order.push(e.detail.time); });
      p.addEventListener('loopComplete', (e) => { ++heard.loopComplete; heard.loops.push(e.detail.currentLoop); });
      p.addEventListener('complete', () => ++heard.complete);
      p.addEventListener('ended', () => ++heard.ended);
      p.addEventListener('segmentStart', (e) => { heard.segmentStart.push(e.detail); heard.order.push('segmentStart'); });
      const reset = () => { heard.enterFrame = []; heard.loopComplete = heard.complete = heard.ended = 0; heard.loops = []; heard.segmentStart = []; heard.order = []; };
      const out = { frames: { rate: p.frameRate, total: p.totalFrames, inFrames: p.getDuration(true), seconds: p.getDuration() } };
      p.goToAndStop(50, true);
      out.frame50 = { time: p.time, frame: p.currentFrame, playing: p.playing };
      p.goToAndStop(1500);
      out.ms1500 = p.time;
      p.goToAndStop(1500, false);
      out.ms1500b = p.time;
      out.markers = p.markers;
      p.goToAndStop('beat');
      out.beat = p.time;
      out.noMarker = said(() => p.goToAndStop('nothing'));
      // As lottie-web: a string that is a number is that number.
      p.goToAndStop('12', true);
      out.frame12 = p.time;
      p.goToAndStop('750');
      out.ms750 = p.time;
      // Frames from times come back whole where they are (0.56 s * 25 is 14.000000000000002).
      p.goToAndStop(14, true);
      out.frame14 = p.currentFrame;
      p.goToAndPlay('25', true);
      out.playedString = { time: p.time, playing: p.playing };
      p.pause();
      p.goToAndPlay(25, true);
      await wait(300);
      out.played = { time: p.time, playing: p.playing };
      p.pause();
      // A marker with a length plays as a segment, and completes at its end.
      p.loop = false;
      reset();
      p.goToAndPlay('hello');
      await wait(1500);
      out.hello = { time: p.time, playing: p.playing, complete: heard.complete, segments: heard.segmentStart.length,
                    first: heard.enterFrame[0] && heard.enterFrame[0].time, last: heard.enterFrame.at(-1) && heard.enterFrame.at(-1).time };
      // Segments in frames, the second backwards.
      reset();
      p.playSegments([[10, 20], [40, 30]], true);
      await wait(1300);
      const times = heard.enterFrame.map((d) => d.time);
      const split = times.findIndex((t) => t > 1.0);
      // lottie-web's enterFrame: frames into, and of, the segment playing.
      const inSegment = (d) => { const lo = d.time > 1.0 ? 1.2 : 0.4; return Math.abs(d.currentTime - (d.time - lo) * 25) < 1e-6 && d.totalTime === 10; };
      // The second segment starts in the frame loop: told after its first frame, as loopComplete is.
      const second = heard.order.lastIndexOf('segmentStart');
      out.segments = { time: p.time, playing: p.playing, starts: heard.segmentStart, complete: heard.complete,
                       forward: times.slice(0, split), backward: times.slice(split),
                       relative: heard.enterFrame.every(inSegment), sample: heard.enterFrame[split],
                       before: heard.order[second - 1], firstEvent: heard.order[0] };
      // Backwards.
      reset();
      p.setDirection(-1);
      p.seek(2);
      p.play();
      await wait(400);
      out.reverse = { time: p.time, direction: p.direction };
      p.seek(0.3);
      await wait(600);
      out.reverseEnd = { time: p.time, playing: p.playing, complete: heard.complete };
      reset();
      p.loop = true;
      p.seek(0.2);
      p.play();
      await wait(500);
      out.reverseLoop = { time: p.time, loops: heard.loopComplete };
      p.pause();
      // At 0 s backwards, looping: play starts from the end, and no loop is complete before one
      // has been played.
      p.seek(0);
      reset();
      p.play();
      await wait(300);
      out.reverseFromStart = { time: p.time, loops: heard.loopComplete };
      p.pause();
      p.setDirection(1);
      // At the end forwards, looping: from the start.
      p.seek(6);
      reset();
      p.play();
      await wait(300);
      out.fromEnd = { time: p.time, loops: heard.loopComplete };
      p.pause();
      // Round the loop forwards, and to the end without it.
      reset();
      p.seek(5.8);
      p.play();
      await wait(600);
      out.loop = { time: p.time, loops: heard.loopComplete, complete: heard.complete, playing: p.playing, currentLoop: heard.loops[0] };
      // stop() counts the loops from the start again.
      p.stop();
      reset();
      p.seek(5.8);
      p.play();
      await wait(600);
      out.afterStop = heard.loops;
      p.loop = false;
      reset();
      p.seek(5.8);
      await wait(600);
      out.end = { time: p.time, complete: heard.complete, ended: heard.ended, playing: p.playing };
      reset();
      p.play();
      await wait(300);
      out.enterFrame = heard.enterFrame.slice(-1)[0];
      out.enterFrames = heard.enterFrame.length;
      p.pause();
      out.refusals = {
        string: said(() => p.set('mouth.open', '0.5')),
        nan: said(() => p.set('mouth.open', NaN)),
        unknown: said(() => p.set('no.such', 0.5)),
        number: said(() => p.set('mouth.open', 0.5)),
        speed: said(() => p.setSpeed(-1)),
        direction: said(() => p.setDirection(0)),
        segment: said(() => p.playSegments([1, 'x'])),
        frame: said(() => p.goToAndStop('twelve', true)),
      };
      p.setSpeed(2);
      out.speed = p.rate;
      p.setSpeed(1);
      // The parameters are read from the engine once per face, not at each set().
      const e = p.engine;
      let calls = 0;
      for (const m of ['parameterCount', 'parameterId', 'parameterMin', 'parameterMax', 'parameterNeutral']) {
        const f = e[m];
        e[m] = (...x) => { ++calls; return f.apply(e, x); };
      }
      for (let i = 0; i < 20; ++i) p.set('mouth.open', i / 40);
      out.params = { sets: calls };
      await p.loadFace(p._faceUrl);
      p.set('mouth.open', 0.3);
      out.params.reloaded = calls;
      for (let i = 0; i < 20; ++i) p.set('mouth.open', i / 40);
      out.params.again = calls - out.params.reloaded;
      out.params.warned = said(() => p.set('mouth.open', 7));
      out.params.list = p.parameters.length;
      // A motion whose length is no whole number of frames (2.3 s is 57.5 frames, and
      // 2.3 * 25 is 57.49999999999999) is counted in whole frames.
      await p.loadMotion({ name: 'short.ctanim', text: '<?xml version="1.0" encoding="utf-8"?>\n<chartoon-animation format="1" name="short">\n' +
        '  <channel param="mouth.open">\n    <knot t="0" v="0"/>\n    <knot t="2.3" v="1"/>\n  </channel>\n</chartoon-animation>\n' });
      const drawn = new Promise((res) => p.addEventListener('drawnFrame', (e) => res(e.detail), { once: true }));
      p.seek(1);
      const frame = await drawn;
      out.short = { duration: p.duration, total: p.totalFrames, inFrames: p.getDuration(true), totalTime: frame.totalTime, currentTime: frame.currentTime };
      return out;
    });

    check(r.frames.rate === 25 && r.frames.total === 150 && r.frames.inFrames === 150 && r.frames.seconds === 6,
          `an animation is counted in frames at ${r.frames.rate} fps: ${r.frames.total} frames, getDuration(true) ${r.frames.inFrames}, getDuration() ${r.frames.seconds} s`);
    check(Math.abs(r.frame50.time - 2) < 1e-9 && Math.abs(r.frame50.frame - 50) < 1e-6 && !r.frame50.playing, `goToAndStop(50, true) stops at frame 50, ${r.frame50.time} s`);
    check(r.ms1500 === 1.5 && r.ms1500b === 1.5, `goToAndStop(1500) is in milliseconds: ${r.ms1500} s`);
    const want = [['hello', 0.5, 1, 'words'], ['HH', 0.6, 0.2, 'phonemes'], ['beat', 2, 0, 'words']];
    check(r.markers.length === 3 && want.every(([n, t, d, tr], i) => r.markers[i].name === n && r.markers[i].time === t && Math.abs(r.markers[i].duration - d) < 1e-9 && r.markers[i].track === tr),
          `markers come from the label tracks, in time order: ${r.markers.map((m) => `${m.track}:${m.name}@${m.time}+${m.duration.toFixed(2)}`).join(', ')}`);
    check(r.beat === 2 && /no marker "nothing".*"hello"/.test(r.noMarker), `goToAndStop('beat') goes to the marker (${r.beat} s); an unknown one is refused: "${r.noMarker}"`);
    check(r.played.playing && r.played.time > 1.1 && r.played.time < 1.7, `goToAndPlay(25, true) plays from 1 s (${r.played.time.toFixed(2)} s after 0.3 s)`);
    check(Math.abs(r.frame12 - 0.48) < 1e-9 && r.ms750 === 0.75 && r.playedString.playing && Math.abs(r.playedString.time - 1) < 0.05,
          `as in lottie-web, a string that is a number is that number: goToAndStop('12', true) is frame 12 (${r.frame12} s), goToAndStop('750') ${r.ms750} s, goToAndPlay('25', true) plays from ${r.playedString.time.toFixed(2)} s`);
    check(!r.hello.playing && r.hello.time === 1.5 && r.hello.complete === 1 && r.hello.segments === 1 && r.hello.first >= 0.5 && r.hello.first < 0.8,
          `goToAndPlay('hello') plays the marker's span, ${r.hello.first.toFixed(2)}–${r.hello.last.toFixed(2)} s, and completes at its end (${r.hello.time} s)`);
    const s = r.segments;
    const up = s.forward.every((t, i) => i === 0 || t >= s.forward[i - 1]), down = s.backward.every((t, i) => i === 0 || t <= s.backward[i - 1]);
    check(s.starts.length === 2 && s.complete === 1 && !s.playing && Math.abs(s.time - 1.2) < 1e-9 && s.forward.length > 3 && s.backward.length > 3 && up && down &&
          s.forward[0] >= 0.4 && s.forward.at(-1) <= 0.8 && s.backward[0] <= 1.6 && s.backward.at(-1) >= 1.2,
          `playSegments([[10, 20], [40, 30]], true): ${s.forward[0].toFixed(2)}→${s.forward.at(-1).toFixed(2)} s, then backwards ${s.backward[0].toFixed(2)}→${s.backward.at(-1).toFixed(2)} s, complete at frame 30`);
    check(s.starts.length === 2 && s.starts.every((st) => st.totalFrames === 10) && s.starts[0].firstFrame === 10 && s.starts[1].firstFrame === 40 &&
          s.starts[0].direction === 1 && s.starts[1].direction === -1,
          `segmentStart counts whole frames: ${JSON.stringify(s.starts)}`);
    check(r.frame14 === 14, `goToAndStop(14, true): currentFrame is ${r.frame14}`);
    check(r.short.duration === 2.3 && r.short.total === 58 && r.short.inFrames === 58 && r.short.totalTime === 58 && r.short.currentTime === 25,
          `a 2.3 s motion is 58 whole frames (57.5 rounded): totalFrames ${r.short.total}, getDuration(true) ${r.short.inFrames}, drawnFrame at 1 s ${r.short.currentTime} of ${r.short.totalTime}`);
    check(s.relative, `enterFrame's currentTime and totalTime are frames into and of the segment, as lottie-web's (${JSON.stringify(s.sample)})`);
    check(s.firstEvent === 'segmentStart' && typeof s.before === 'number' && s.before >= 1.2,
          `the first segment (forced) starts at once; the next is told after its first frame is drawn (at ${s.before} s), not inside the frame loop`);
    check(r.reverse.direction === -1 && r.reverse.time < 1.9 && r.reverse.time > 1.3, `setDirection(-1) plays backwards: from 2 s to ${r.reverse.time.toFixed(2)} s in 0.4 s`);
    check(r.reverseEnd.time === 0 && !r.reverseEnd.playing && r.reverseEnd.complete === 1, `backwards without loop it completes at 0 s (${r.reverseEnd.time} s)`);
    check(r.reverseLoop.loops === 1 && r.reverseLoop.time > 5.4 && r.reverseLoop.time < 6, `backwards with loop it goes round from the start to the end (${r.reverseLoop.time.toFixed(2)} s, ${r.reverseLoop.loops} loopComplete)`);
    check(r.reverseFromStart.loops === 0 && r.reverseFromStart.time > 5.5 && r.reverseFromStart.time < 6,
          `backwards and looping, played at 0 s it starts from the end with no loopComplete (${r.reverseFromStart.time.toFixed(2)} s after 0.3 s, ${r.reverseFromStart.loops})`);
    check(r.fromEnd.loops === 0 && r.fromEnd.time > 0.1 && r.fromEnd.time < 0.5,
          `looping, played at the end it starts from the start with no loopComplete (${r.fromEnd.time.toFixed(2)} s after 0.3 s, ${r.fromEnd.loops})`);
    check(r.loop.loops === 1 && r.loop.complete === 0 && r.loop.playing && r.loop.time > 0.1 && r.loop.time < 0.9, `round the loop: one loopComplete, no complete (${r.loop.time.toFixed(2)} s)`);
    check(r.loop.currentLoop > 1 && r.afterStop.length === 1 && r.afterStop[0] === 1,
          `stop() counts the loops again from the start: the loop before it was loop ${r.loop.currentLoop}, the next one after it loop ${r.afterStop[0]}`);
    check(r.end.complete === 1 && r.end.ended === 1 && !r.end.playing && r.end.time === 6, `without loop: complete (and ended) once, at ${r.end.time} s`);
    check(r.enterFrames >= 5 && Math.abs(r.enterFrame.currentTime - r.enterFrame.time * 25) < 1e-6 && r.enterFrame.totalTime === 150 && r.enterFrame.direction === 1,
          `enterFrame, each frame played (${r.enterFrames} in 0.3 s): ${JSON.stringify(r.enterFrame)}`);
    const f = r.refusals;
    check(/^TypeError: .*takes a number, not "0.5"/.test(f.string) && /^TypeError/.test(f.nan) && /^Error: .*no parameter/.test(f.unknown) && f.number === '',
          `set() takes numbers only: "${f.string}"; NaN: "${f.nan}"; an unknown id: "${f.unknown}"`);
    check(/^RangeError: rate is 0 or more.*setDirection\(-1\)/.test(f.speed) && /^RangeError/.test(f.direction) && /^TypeError/.test(f.segment) && /^RangeError: .*no marker "twelve"/.test(f.frame) && r.speed === 2,
          `setSpeed(2) is rate 2; refused: "${f.speed}", "${f.direction}", "${f.segment}"; any other string is a marker's name: "${f.frame}"`);
    check(r.params.sets === 0 && r.params.reloaded > 0 && r.params.again === 0 && r.params.warned === '' && r.params.list > 0,
          `set() reads no parameter list from the engine (${r.params.sets} calls for 20 sets); a new face's is read once (${r.params.reloaded} calls), then none (${r.params.again})`);
    const setRow = docs.split('\n').find((l) => l.startsWith('| `set(id, value)`')) || '';
    check(/string/.test(setRow) && /TypeError/.test(setRow), 'docs/web.md says set() refuses a string with a TypeError');

    // The engine's WebAssembly file missing: the element says which file, rejects ready, tells 'error'.
    const lost = await chromium.newPage();
    watch(lost, errors);
    await lost.evaluateOnNewDocument(() => {
      window.heard = [];
      document.addEventListener('error', (e) => { if (e.target.localName === 'chartoon-player') window.heard.push(e.detail.message); }, true);
    });
    await lost.goto(`${server.url}/nowasm/index.html`);
    const nowasm = await lost.evaluate(async () => {
      await customElements.whenDefined('chartoon-player');
      const el = document.getElementById('p');
      const ready = await el.ready.then(() => 'resolved', (e) => e.message);
      const box = el.shadowRoot.querySelector('[part~="error"]');
      return { ready, shown: box.textContent, visible: box.offsetHeight > 0, heard: window.heard, state: el.dataset.state };
    });
    await lost.screenshot({ path: path.join(work, 'no-wasm.png') });
    check(/nowasm\/chartoon-engine\.wasm: the server answered 404/.test(nowasm.ready) && nowasm.visible && nowasm.shown.includes(nowasm.ready) &&
          nowasm.heard.length === 1 && nowasm.state === 'error',
          `without its .wasm the element says "${nowasm.ready}", in its place and to 'error' listeners; ready rejects`);

    // The declarations declare every public member of both classes, and nothing they lack.
    const members = await page.evaluate(async () => {
      const { ChartoonPlayer, ChartoonPlayerElement } = await import('./chartoon-player.js');
      const own = (o) => Object.getOwnPropertyNames(o).filter((n) => n !== 'constructor' && !n.startsWith('_'));
      const statics = (c) => Object.getOwnPropertyNames(c).filter((n) => !['length', 'name', 'prototype'].includes(n));
      const element = document.createElement('chartoon-player');
      return {
        ChartoonPlayer: [...new Set([...own(ChartoonPlayer.prototype), ...own(window.probe), ...statics(ChartoonPlayer)])],
        ChartoonPlayerElement: [...new Set([...own(ChartoonPlayerElement.prototype), ...own(element), ...statics(ChartoonPlayerElement)])],
      };
    });
    const dts = fs.readFileSync(path.join(web, 'js/chartoon-player.d.ts'), 'utf8');
    const inherited = new Set(['constructor', 'addEventListener', 'removeEventListener']);
    for (const [cls, names] of Object.entries(members)) {
      const decl = declared(dts, cls);
      if (!decl) throw new Error(`web/js/chartoon-player.d.ts declares no class ${cls}`);
      const undeclared = names.filter((n) => !decl.has(n)), absent = [...decl].filter((n) => !inherited.has(n) && !names.includes(n));
      check(!undeclared.length && !absent.length, `chartoon-player.d.ts declares all ${names.length} public members of ${cls}` +
            `${undeclared.length ? `; undeclared: ${undeclared.join(', ')}` : ''}${absent.length ? `; declared but not there: ${absent.join(', ')}` : ''}`);
    }
    // And docs/web.md's table of members (its first column) names each of the player's, and no other.
    const tableAt = docs.indexOf('| member | what it does |');
    if (tableAt < 0) throw new Error('docs/web.md has no "| member | what it does |" table');
    const rows = docs.slice(tableAt).split('\n\n')[0].split('\n').slice(2);
    const named = new Set(rows.flatMap((row) => [...row.split(/(?<!\\)\|/)[1].matchAll(/`(?:ChartoonPlayer\.)?([A-Za-z_$][\w$]*)/g)].map((m) => m[1])));
    const undocumented = members.ChartoonPlayer.filter((n) => !named.has(n)), unknown = [...named].filter((n) => !members.ChartoonPlayer.includes(n));
    check(!undocumented.length && !unknown.length, `docs/web.md's table of members names every public member of ChartoonPlayer (${named.size})` +
          `${undocumented.length ? `; not: ${undocumented.join(', ')}` : ''}${unknown.length ? `; names what it lacks: ${unknown.join(', ')}` : ''}`);

    // The package: what npm would publish.
    const pkg = JSON.parse(fs.readFileSync(path.join(web, 'package.json'), 'utf8'));
    const version = /project\(CharToon VERSION ([\d.]+)/.exec(fs.readFileSync(path.join(root, 'CMakeLists.txt'), 'utf8'))[1];
    const dist = process.env.CHARTOON_WEB_DIR;
    const there = (f) => fs.existsSync(path.join(web, f)) || (/chartoon-engine\./.test(f) && dist && fs.existsSync(path.join(dist, path.basename(f))));
    const targets = Object.values(pkg.exports).flatMap((e) => (typeof e === 'string' ? [e] : Object.values(e))).map((t) => t.replace(/^\.\//, ''));
    check(pkg.name && pkg.version === version && pkg.type === 'module' && pkg.types === pkg.exports['.'].types && pkg.exports['.'].default === './js/chartoon-player.js' &&
          Array.isArray(pkg.files) && pkg.files.every(there) && targets.every((t) => pkg.files.includes(t)),
          `web/package.json: ${pkg.name} ${pkg.version} (the project's ${version}), an ES module with exports, types and files, each there (the engine's from the web build)`);
    // What the player imports is published, whether exported or not.
    const code = fs.readFileSync(path.join(web, 'js/chartoon-player.js'), 'utf8').replace(/^\s*\/\/.*$/gm, '');
    const imported = [...new Set([...code.matchAll(/'\.\/([\w.-]+\.(?:js|mjs|wasm))'/g)].map((m) => `js/${m[1]}`))];
    check(imported.length >= 2 && imported.every((f) => pkg.files.includes(f)), `the files the player imports are in the package: ${imported.join(', ')}`);
    // Its README: what it is, how to install it from the tarball, both ways to use it, where the rest is.
    const readme = fs.existsSync(path.join(web, 'README.md')) ? fs.readFileSync(path.join(web, 'README.md'), 'utf8') : '';
    check(pkg.files.includes('README.md') && /npm (install|i) [^\n]*chartoon-player-[^\n]*\.tgz/.test(readme) && readme.includes('<chartoon-player') &&
          readme.includes('ChartoonPlayer.create') && /docs\/web\.md/.test(readme),
          `web/README.md is in the package's files, and says how to install the tarball, both ways to use it and where docs/web.md is`);
    // TypeScript (Debian's node-typescript, which scripts/setup.sh installs): the declarations
    // compile strictly, and a page's use of every typed export of the package, by the package's
    // name, type-checks under both ways TypeScript resolves packages: `node` (package.json's
    // types, no exports) and `node16` (its exports), and without --skipLibCheck.
    let tsc = null;
    try { tsc = execFileSync('sh', ['-c', 'command -v tsc'], { encoding: 'utf8' }).trim(); } catch (e) { /* not installed */ }
    if (!tsc) throw new Error('tsc is not installed (apt-get install node-typescript; scripts/setup.sh does): the declarations cannot be compiled');
    {
      const ts = freshDir(path.join(work, 'ts'));
      fs.mkdirSync(path.join(ts, 'node_modules'));
      fs.symlinkSync(web, path.join(ts, 'node_modules', pkg.name));
      fs.writeFileSync(path.join(ts, 'package.json'), JSON.stringify({ name: 'a-page', private: true, type: 'module' }));
      const typed = Object.entries(pkg.exports).filter(([, e]) => typeof e === 'object' && e.types).map(([k]) => pkg.name + k.slice(1));
      const others = typed.filter((n) => n !== pkg.name).map((n, i) => `import * as other${i} from '${n}';\nvoid other${i};\n`).join('');
      const use = path.join(ts, 'use.ts');
      fs.writeFileSync(use, `import { ChartoonPlayer, ChartoonPlayerElement, ChartoonMarker } from '${pkg.name}';
${others}async function page(canvas: HTMLCanvasElement): Promise<void> {
  const p: ChartoonPlayer = await ChartoonPlayer.create(canvas, { pauseWhenHidden: false });
  await p.loadFace('face.ctface');
  p.goToAndStop(30, true); p.goToAndPlay('hello'); p.playSegments([[0, 10], [20, 5]], true); p.setDirection(-1);
  p.set('mouth.open', 0.5);
  const m: ChartoonMarker[] = p.markers;
  p.addEventListener('enterFrame', (e) => console.log(e.detail.currentTime, e.detail.totalTime, m.length));
  p.addEventListener('segmentStart', (e) => console.log(e.detail.firstFrame, e.detail.totalFrames));
  const el: ChartoonPlayerElement = document.createElement('chartoon-player');
  el.addEventListener('error', (e) => console.log(e.detail.message));
  (await el.ready).play();
}
void page;
`);
      for (const [resolution, module] of [['node', 'es2022'], ['node16', 'node16']]) {
        try {
          execFileSync(tsc, ['--noEmit', '--strict', '--target', 'es2022', '--module', module, '--moduleResolution', resolution, '--lib', 'es2022,dom', use],
                       { encoding: 'utf8', cwd: ts });
          check(true, `${tsc} --moduleResolution ${resolution}: the declarations compile strictly, and a page's use of ${typed.join(', ')} type-checks`);
        } catch (e) {
          throw new Error(`tsc --moduleResolution ${resolution} found fault with the package's declarations:\n${e.stdout}${e.stderr}`);
        }
      }
    }
    check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    await chromium.close();
    await server.close();
  }
});
