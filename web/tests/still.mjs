// A frame already on the canvas is not drawn again: paused, or playing a face that does not
// move (no animation, rate 0), the page draws nothing until something changes — a set() of
// a new value, a seek to another time, a new size — and then draws once.
//   node still.mjs --chartoon build/bin/chartoon --face F.ctface --motion A.ctanim --work DIR
import fs from 'node:fs';
import path from 'node:path';
import { args, need, freshDir, exportSite, serve, browser, watch, check, main, countDraws } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'motion', 'work');

await main(async () => {
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site');
  const { faceFile, motionFile } = exportSite(a.chartoon, a.face, a.motion, site);
  fs.writeFileSync(path.join(site, 'still.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>still</title>
<script type="module" src="chartoon-player.js"></script></head><body style="margin:0">
<chartoon-player id="moving" face="face/${faceFile}" animation="${motionFile}" controls style="width:300px;height:400px"></chartoon-player>
<chartoon-player id="held" face="face/${faceFile}" autoplay loop controls style="width:300px;height:400px"></chartoon-player>
</body></html>`);

  const server = await serve(site);
  const chromium = await browser();
  const errors = [];
  try {
    const tab = await chromium.newPage();
    watch(tab, errors);
    await countDraws(tab);
    // Tall enough for both elements, one above the other, to be wholly in view: #held is
    // drawn, not held for being out of view.
    await tab.setViewport({ width: 700, height: 860, deviceScaleFactor: 1 });
    await tab.goto(`${server.url}/still.html`);
    await tab.waitForFunction(() => [...document.querySelectorAll('chartoon-player')].every((e) => e.dataset.state === 'ready'), { timeout: 20000 });
    // Each step: what it does in the page, and the frames drawn on that element's canvas over
    // the 700 ms after it.
    const step = (id, what) => tab.evaluate(async (i, w) => {
      const el = document.getElementById(i), p = el.player, canvas = window.canvasOf(el);
      const before = window.draws(canvas);
      new Function('p', 'el', w)(p, el);
      await new Promise((r) => setTimeout(r, 700));
      return { draws: window.draws(canvas) - before, fps: p.fps, time: p.time, playing: p.playing };
    }, id, what);

    await new Promise((r) => setTimeout(r, 300));
    let s = await step('moving', '');
    check(s.draws === 0 && !s.playing, `paused, nothing changing: ${s.draws} frames drawn in 0.7 s`);
    s = await step('moving', 'p.seek(1.5)');
    check(s.draws === 1, `a seek draws its frame once (${s.draws})`);
    s = await step('moving', 'p.seek(1.5)');
    check(s.draws === 0, `a seek to where it is already draws nothing (${s.draws})`);
    s = await step('moving', "p.set('mouth.smile', 0.7)");
    check(s.draws === 1, `a set() of a new value draws once (${s.draws})`);
    s = await step('moving', "p.set('mouth.smile', 0.7)");
    check(s.draws === 0, `the same value again draws nothing (${s.draws})`);
    s = await step('moving', "p.unset('mouth.smile')");
    check(s.draws === 1, `unset() draws once (${s.draws})`);
    s = await step('moving', "p.unset('mouth.smile')");
    check(s.draws === 0, `unset() of what is not set draws nothing (${s.draws})`);
    s = await step('moving', "el.style.width = '280px'");
    check(s.draws >= 1 && s.draws <= 2, `a new size draws again (${s.draws})`);
    s = await step('moving', 'p.loop = true; p.rate = 0.5; p.setDirection(-1); p.setDirection(1)');
    check(s.draws === 0, `loop, rate and direction changed while paused draw nothing (${s.draws})`);
    s = await step('moving', 'p.play()');
    check(s.draws >= 10 && s.playing, `playing, it draws (${s.draws} frames)`);
    s = await step('moving', 'p.rate = 0');
    check(s.draws <= 1, `playing at rate 0 the picture holds: ${s.draws} frames drawn`);
    s = await step('moving', 'p.pause()');
    check(s.draws <= 1 && !s.playing, `paused again: ${s.draws} frames`);

    // Playing, but a face without an animation does not move: it is not drawn sixty times a second.
    const seen = await tab.evaluate(() => {
      const r = document.getElementById('held').getBoundingClientRect();
      return { suspended: document.getElementById('held').player.suspended, whole: r.top >= 0 && r.bottom <= innerHeight };
    });
    check(seen.whole && !seen.suspended, '#held is wholly in view, and not held');
    s = await step('held', '');
    check(s.playing && s.draws === 0 && s.fps === 0, `a face playing without an animation draws ${s.draws} frames in 0.7 s (${s.fps} fps)`);
    s = await step('held', "p.set('mouth.open', 0.5)");
    check(s.draws === 1, `and a set() draws it once (${s.draws})`);
    const counted = await tab.evaluate(() => {
      const el = document.getElementById('held');
      let n = 0;
      el.addEventListener('drawnFrame', () => ++n);
      el.player.set('mouth.open', 0.25);
      return { n };
    });
    check(counted.n === 1, `each frame drawn is a 'drawnFrame' event (${counted.n} for one set())`);
    await tab.screenshot({ path: path.join(work, 'still.png') });
    check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    await chromium.close();
    await server.close();
  }
});
