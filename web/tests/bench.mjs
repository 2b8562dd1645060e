// The web player's speed in headless chromium (a benchmark, never a test): frames a second
// as the page plays (requestAnimationFrame, at most the display's rate), and flat out — the
// engine's posing and command list, and the canvas replaying it — per face, median of runs.
//   node bench.mjs --site DIR --faces face/a.ctface:a.ctanim,face/b.ctface:b.ctmovie [--runs 5] [--size 640x480]
import path from 'node:path';
import { args, need, serve, browser, main } from './harness.mjs';

const a = args();
need(a, 'site', 'faces');
const runs = Number(a.runs || 5);
const [W, H] = (a.size || '640x480').split('x').map(Number);
const median = (xs) => [...xs].sort((p, q) => p - q)[Math.floor(xs.length / 2)];

await main(async () => {
  const server = await serve(path.resolve(a.site));
  const chromium = await browser();
  try {
    const page = await chromium.newPage();
    await page.setViewport({ width: W + 20, height: H + 20, deviceScaleFactor: 1 });
    await page.goto(`${server.url}/index.html`);
    console.log(`chromium ${await chromium.version()}, canvas ${W}x${H}, median of ${runs} runs`);
    console.log('| face | playing (fps) | flat out (frames/s) | engine per frame (ms) | canvas per frame (ms) |');
    console.log('|---|---:|---:|---:|---:|');
    for (const pair of a.faces.split(',')) {
      const [face, motion] = pair.split(':');
      const rows = [];
      for (let r = 0; r < runs; ++r) {
        rows.push(await page.evaluate(async (f, m, w, h) => {
          document.querySelector('chartoon-player')?.remove();
          document.getElementById('bench')?.remove();
          const c = document.createElement('canvas');
          c.id = 'bench';
          c.style.cssText = `width:${w}px;height:${h}px`;
          document.body.append(c);
          const { ChartoonPlayer } = await import('./chartoon-player.js');
          const p = await ChartoonPlayer.create(c);
          await p.loadFace(f);
          await p.loadMotion(m);
          p.loop = true;
          p.play();
          await new Promise((res) => setTimeout(res, 2000));
          const playing = p.fps;
          p.pause();
          // Flat out: as many frames as fit in 1.5 s, each at its own time.
          let frames = 0, engine = 0, canvas = 0;
          const ctx = c.getContext('2d');
          const { replay } = await import('./canvas-replay.js');
          const start = performance.now();
          while (performance.now() - start < 1500) {
            const t0 = performance.now();
            p.engine.draw((frames / 60) % Math.max(p.duration, 1e-3), c.width, c.height);
            const t1 = performance.now();
            replay(ctx, p.engine.commandList(), p._images);
            ctx.getImageData(0, 0, 1, 1); // waits for the canvas to finish the frame
            canvas += performance.now() - t1;
            engine += t1 - t0;
            ++frames;
          }
          return { playing, flat: frames / ((performance.now() - start) / 1000), engine: engine / frames, canvas: canvas / frames };
        }, face, motion, W, H));
      }
      console.log(`| ${face} | ${median(rows.map((x) => x.playing))} | ${median(rows.map((x) => x.flat)).toFixed(0)} | ` +
                  `${median(rows.map((x) => x.engine)).toFixed(3)} | ${median(rows.map((x) => x.canvas)).toFixed(3)} |`);
    }
  } finally {
    await chromium.close();
    await server.close();
  }
});
