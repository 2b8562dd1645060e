// The exported page loads and plays, and its canvas at chosen times matches `chartoon render`
// of the same frames, at 1 and 2 device pixels per CSS pixel.
//   node frames.mjs --chartoon build/bin/chartoon --face F.ctface --motion A.ctanim --work DIR
//                   [--times 0.5,1.7,3.1] [--set ID=V,…] [--mean 1] [--far 0.001]
import fs from 'node:fs';
import path from 'node:path';
import { args, need, freshDir, chartoon, serve, browser, watch, compareCanvas, saveCanvas, check, main, faceSize, openProbe } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'motion', 'work');
const times = (a.times || '0.5,1.7,3.1').split(',').map(Number);
// Skia (the browser) and Cairo smooth edges differently: a pixel on an edge may differ a lot,
// the picture as a whole very little. Measured on the default face: see docs/web.md.
const meanLimit = Number(a.mean || 1);
const farLimit = Number(a.far || 0.001);

await main(async () => {
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site');
  console.log(chartoon(a.chartoon, 'export-web', a.face, a.motion, '-o', site).trim());
  const [W, H] = faceSize(a.face);
  const faceFile = fs.readdirSync(path.join(site, 'face')).find((f) => f.endsWith('.ctface'));
  const motionFile = fs.readdirSync(site).find((f) => f.endsWith('.ctanim') || f.endsWith('.ctmovie'));
  // The desktop's frames, at the face's size and at twice it.
  for (const scale of [1, 2])
    times.forEach((t, i) => chartoon(a.chartoon, 'render', a.face, '-a', a.motion, '--from', String(t), '--to', String(t),
      '--size', `${W * scale}x${H * scale}`, '-o', path.join(site, 'native', `x${scale}-${i}`, 'frame_%04d.png')));

  // Parameters set by hand, without the motion (as `player.set("mouth.smile", 0.8)`).
  const sets = (a.set || 'mouth.smile=0.8,mouth.open=0.6').split(',');
  chartoon(a.chartoon, 'render', a.face, ...sets.flatMap((s) => ['--set', s]), '-o', path.join(site, 'native', 'set.png'));

  const server = await serve(site);
  const chromium = await browser();
  const errors = [];
  try {
    const page = await chromium.newPage();
    watch(page, errors);
    await page.setViewport({ width: 900, height: 1200, deviceScaleFactor: 1 });
    await page.goto(`${server.url}/index.html`);
    await page.waitForFunction(() => ['ready', 'error'].includes(document.querySelector('chartoon-player').dataset.state), { timeout: 30000 });
    const state = await page.evaluate(() => document.querySelector('chartoon-player').dataset.state);
    const shown = await page.evaluate(() => document.querySelector('chartoon-player').shadowRoot.querySelector('[part~="error"]').textContent);
    check(state === 'ready', `the exported page loads the face and its motion (${state}${shown ? ': ' + shown : ''})`);
    await new Promise((r) => setTimeout(r, 1500));
    const playing = await page.evaluate(() => { const p = document.querySelector('chartoon-player').player; return { t: p.time, fps: p.fps, playing: p.playing, d: p.duration }; });
    check(playing.playing && playing.t > 0.8, `it plays: ${playing.t.toFixed(2)} s of ${playing.d.toFixed(2)} s after 1.5 s`);
    check(playing.fps >= 20, `it draws ${playing.fps} frames a second`);
    await page.screenshot({ path: path.join(work, 'page.png') });

    for (const scale of [1, 2]) {
      await page.setViewport({ width: 900, height: 1200, deviceScaleFactor: scale });
      // A canvas of exactly the face's size beside the page's own player, with the same files.
      await openProbe(page, W, H, `face/${faceFile}`, motionFile);
      const size = await page.evaluate(() => [document.getElementById('probe').width, document.getElementById('probe').height]);
      check(size[0] === W * scale && size[1] === H * scale, `at ${scale} device pixels per CSS pixel the canvas has ${size.join('x')} pixels`);
      for (const [i, t] of times.entries()) {
        await page.evaluate((time) => window.probe.seek(time), t);
        const r = await compareCanvas(page, '#probe', `native/x${scale}-${i}/frame_0000.png`);
        if (r.error) throw new Error(r.error);
        const name = `x${scale}-t${t}`;
        await saveCanvas(page, '#probe', path.join(work, `web-${name}.png`));
        fs.copyFileSync(path.join(site, 'native', `x${scale}-${i}`, 'frame_0000.png'), path.join(work, `native-${name}.png`));
        fs.writeFileSync(path.join(work, `diff-${name}.png`), Buffer.from(r.diffPng, 'base64'));
        console.log(`measured: x${scale} t=${t} s: largest difference ${r.max}/255, mean ${r.mean.toFixed(3)}/255, ` +
                    `${(100 * r.farShare).toFixed(3)} % of pixels off by more than 48`);
        check(r.mean <= meanLimit && r.farShare <= farLimit,
              `at ${t} s (x${scale}) the canvas matches chartoon render: mean ${r.mean.toFixed(3)} ≤ ${meanLimit}, ` +
              `${(100 * r.farShare).toFixed(3)} % ≤ ${100 * farLimit} % far off (diff: ${path.join(work, `diff-${name}.png`)})`);
      }
    }
    // The comparison tells frames apart: the last frame is not the first.
    const apart = await compareCanvas(page, '#probe', `native/x2-0/frame_0000.png`);
    check(apart.mean > meanLimit || apart.farShare > farLimit,
          `the frame at ${times.at(-1)} s does not pass for the one at ${times[0]} s (mean ${apart.mean.toFixed(3)}, ${(100 * apart.farShare).toFixed(3)} % far off)`);

    await page.setViewport({ width: 900, height: 1200, deviceScaleFactor: 1 });
    const held = await page.evaluate((list) => {
      window.probe.clearMotion();
      for (const s of list) { const [id, v] = s.split('='); window.probe.set(id, Number(v)); }
      return list.map((s) => window.probe.value(s.split('=')[0]));
    }, sets);
    const back = await page.evaluate(() => document.getElementById('probe').width);
    check(back === W, `back at 1 device pixel per CSS pixel, the next frame is drawn at ${back} pixels wide`);
    check(held.every((v, i) => Math.abs(v - Number(sets[i].split('=')[1])) < 1e-12), `set() holds ${sets.join(', ')} (the engine drew ${held.join(', ')})`);
    const r = await compareCanvas(page, '#probe', 'native/set.png');
    if (r.error) throw new Error(r.error);
    fs.writeFileSync(path.join(work, 'diff-set.png'), Buffer.from(r.diffPng, 'base64'));
    check(r.mean <= meanLimit && r.farShare <= farLimit, `the face as set matches chartoon render --set (mean ${r.mean.toFixed(3)}, ${(100 * r.farShare).toFixed(3)} % far off)`);
    const refused = await page.evaluate(() => { try { window.probe.set('no.such.parameter', 1); return ''; } catch (e) { return e.message; } });
    check(/no parameter 'no.such.parameter'/.test(refused), `set() of an unknown parameter is refused: "${refused}"`);

    // A new rate goes on from where the clock is, and 0 holds it.
    const clock = await page.evaluate(async (m) => {
      const p = window.probe;
      await p.loadMotion(m);
      p.unset();
      p.seek(1);
      p.play();
      await new Promise((r) => setTimeout(r, 400));
      const before = p.time;
      p.rate = 0;
      const at = p.time;
      await new Promise((r) => setTimeout(r, 300));
      const held = p.time;
      p.rate = 2;
      await new Promise((r) => setTimeout(r, 300));
      const fast = p.time;
      p.pause();
      return { before, at, held, fast };
    }, motionFile);
    check(Math.abs(clock.at - clock.before) < 0.05 && clock.held === clock.at && clock.fast - clock.held > 0.45,
          `rate: ${clock.before.toFixed(2)} s, held at ${clock.at.toFixed(2)} s by rate 0, then ${clock.fast.toFixed(2)} s after 0.3 s at rate 2`);

    check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    await chromium.close();
    await server.close();
  }
});
