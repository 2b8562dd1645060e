// Live mode on loopback: `chartoon play FACE MOVIE --headless --serve-ws` streams a movie
// script; the exported page (?live=ws://…) and a second player in it receive it over a
// WebSocket, and once the stream ends they show the movie's last frame as `chartoon render`
// draws it. Malformed lines are refused and counted, never drawn.
//   node live.mjs --chartoon build/bin/chartoon --face F.ctface --motion A.ctanim --work DIR [--to 5]
import fs from 'node:fs';
import path from 'node:path';
import { args, need, freshDir, chartoon, startChartoon, serve, browser, watch, compareCanvas, check, main, faceSize, openProbe } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'motion', 'work');

await main(async () => {
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site');
  console.log(chartoon(a.chartoon, 'export-web', a.face, '-o', site).trim());
  const movie = path.join(work, 'stream.ctmovie');
  // Cut where the face is away from rest, so that its last frame tells the stream's end.
  chartoon(a.chartoon, 'sample', a.motion, '--fps', '25', '--to', a.to || '5', '--face', a.face, '-o', movie);
  const rows = fs.readFileSync(movie, 'utf8').split('\n').filter((l) => l && !l.startsWith('#'));
  const header = rows[0].split('\t'), last = rows.at(-1).split('\t').map(Number);
  const end = last[header.indexOf('time')];
  chartoon(a.chartoon, 'render', a.face, '-a', movie, '--from', String(end), '--to', String(end), '-o', path.join(site, 'native', 'end', 'frame_%04d.png'));
  chartoon(a.chartoon, 'render', a.face, '-o', path.join(site, 'native', 'rest.png'));
  const [W, H] = faceSize(a.face);
  const faceFile = fs.readdirSync(path.join(site, 'face')).find((f) => f.endsWith('.ctface'));

  const server = await serve(site);
  const chromium = await browser();
  const errors = [];
  let player;
  try {
    const page = await chromium.newPage();
    watch(page, errors);
    await page.setViewport({ width: 900, height: 1200, deviceScaleFactor: 1 });
    // The second player first, on a canvas of the face's size, ready before the stream starts.
    await page.goto(`${server.url}/index.html`);
    await openProbe(page, W, H, `face/${faceFile}`);
    await page.evaluate(() => {
      // The protocol's refusals, straight to the engine: a row before any header.
      window.probe.engine.liveStart();
      window.refusal = [window.probe.engine.liveReceive('0.5 1\n'), window.probe.engine.lastProblem()];
      window.probe.engine.liveStop();
    });
    const refusal = await page.evaluate(() => window.refusal);
    check(refusal[0] === 2 && refusal[1].length > 0, `a row before any header is refused as malformed: "${refusal[1]}"`);

    const serving = /web pages on ws:\/\/127\.0\.0\.1:(\d+)\//;
    player = startChartoon(a.chartoon, ['play', a.face, movie, '--headless', '--serve-ws', '127.0.0.1:0'], serving);
    await player.started;
    const port = serving.exec(player.stderr())[1];
    const url = `ws://127.0.0.1:${port}/`;
    const connected = Date.now();
    await page.evaluate((u) => {
      window.ended = new Promise((r) => window.probe.addEventListener('disconnect', r, { once: true }));
      return window.probe.connect(u).then(() => true);
    }, url);
    // The page's own element, as a visitor opens it: index.html?live=ws://…
    const visitor = await chromium.newPage();
    watch(visitor, errors);
    await visitor.goto(`${server.url}/index.html?live=${encodeURIComponent(url)}`);
    await visitor.waitForFunction(() => document.querySelector('chartoon-player').dataset.state === 'ready', { timeout: 20000 });
    await page.evaluate(() => window.ended);
    console.log(`the stream of ${end} s ended ${((Date.now() - connected) / 1000).toFixed(1)} s after the page connected`);
    const live = await page.evaluate(() => ({ frames: window.probe.live.frames, refused: window.probe.live.refused }));
    // The player sends a message a frame, at its own rate (at least the movie's).
    check(live.frames >= 0.8 * (rows.length - 1) && live.refused === 0,
          `the page received ${live.frames} frames over the ${end} s stream (the movie has ${rows.length - 1}), refused ${live.refused}`);
    const seen = await visitor.evaluate(() => { const p = document.querySelector('chartoon-player').player; return p.live.frames; });
    check(seen > 0, `the page opened with ?live= received ${seen} frames too`);

    // The last frame, as the desktop draws it. The visitor's tab hid this one, and a player in
    // a hidden tab draws nothing (docs/web.md, "Life cycle"): in front again, it shows the latest.
    await page.bringToFront();
    await page.waitForFunction(() => !window.probe.suspended, { timeout: 5000 });
    await page.evaluate(() => window.probe.pause());
    const values = await page.evaluate((ids) => ids.map((id) => window.probe.value(id)), header.slice(2));
    const want = last.slice(2);
    check(values.every((v, i) => Math.abs(v - want[i]) < 1e-9), `the page holds the movie's last values (${header.slice(2).map((h, i) => `${h}=${values[i]}`).join(', ')})`);
    const r = await compareCanvas(page, '#probe', 'native/end/frame_0000.png');
    if (r.error) throw new Error(r.error);
    fs.writeFileSync(path.join(work, 'diff-live-end.png'), Buffer.from(r.diffPng, 'base64'));
    console.log(`measured: live end frame: largest difference ${r.max}/255, mean ${r.mean.toFixed(3)}/255`);
    check(r.mean <= 1 && r.farShare <= 0.001, `the streamed pose matches chartoon render of the movie's last frame (mean ${r.mean.toFixed(3)})`);
    const rest = await compareCanvas(page, '#probe', 'native/rest.png');
    check(rest.mean > 1 || rest.farShare > 0.001, `and it is not the face at rest (mean ${rest.mean.toFixed(3)}, ${(100 * rest.farShare).toFixed(2)} % far off)`);
    const code = await new Promise((r) => (player.child.exitCode !== null ? r(player.child.exitCode) : player.child.on('exit', r)));
    check(code === 0, `chartoon play ended cleanly (${code}): ${player.stderr().trim().split('\n').at(-2)}`);

    // The visitor's page waits for the performer to come back, and plays them when they do.
    await visitor.bringToFront();
    await visitor.waitForFunction(() => document.querySelector('chartoon-player').player.live.waiting, { timeout: 5000 });
    const waiting = await visitor.evaluate(() => document.querySelector('chartoon-player').shadowRoot.querySelector('[part~="controls"]').textContent);
    check(/waiting for ws:/.test(waiting), `with the stream over, the page says "${waiting.replace(/\s+/g, ' ').trim()}"`);
    const before = await visitor.evaluate(() => document.querySelector('chartoon-player').player.live.frames);
    player = startChartoon(a.chartoon, ['play', a.face, movie, '--headless', '--serve-ws', `127.0.0.1:${port}`, '--duration', '3'], serving);
    await player.started;
    await visitor.waitForFunction((n) => { const l = document.querySelector('chartoon-player').player.live; return l.open && l.frames > n + 30; },
                                  { timeout: 10000 }, before);
    check(true, 'a second stream on the same port reaches the waiting page without reloading it');
    check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    if (player && player.child.exitCode === null) player.child.kill();
    await chromium.close();
    await server.close();
  }
});
