// A page whose files are broken shows what is wrong where the face would be, in the desktop's
// words ("file:line: message"), not a blank canvas: a face that is not XML, a face with an
// unknown component type, an animation that is not one, and a file the server does not have.
//   node broken.mjs --chartoon build/bin/chartoon --face F.ctface --motion A.ctanim --work DIR
import fs from 'node:fs';
import path from 'node:path';
import { args, need, freshDir, chartoon, serve, browser, watch, check, main } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'motion', 'work');

await main(async () => {
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site');
  console.log(chartoon(a.chartoon, 'export-web', a.face, a.motion, '-o', site).trim());
  const faceFile = fs.readdirSync(path.join(site, 'face')).find((f) => f.endsWith('.ctface'));
  const motionFile = fs.readdirSync(site).find((f) => f.endsWith('.ctanim'));
  const good = fs.readFileSync(path.join(site, 'face', faceFile), 'utf8');
  const page = fs.readFileSync(path.join(site, 'index.html'), 'utf8');
  // Each case is a page of its own beside the good one.
  const cases = [
    { name: 'not-xml', face: good.replace(/<\/chartoon-face>\s*$/, ''), want: new RegExp(`${faceFile}:\\d+: `) },
    { name: 'unknown-type', face: good.replace(/type="chartoon\.ellipse"/, 'type="org.example.nothing"'), want: new RegExp(`${faceFile}:\\d+: .*org\\.example\\.nothing`) },
    { name: 'bad-motion', face: good, motion: '<chartoon-animation format="1"><channel param="mouth.open"><knot t="x" v="1"/></channel></chartoon-animation>\n',
      want: new RegExp(`${motionFile}:\\d+: `) },
    { name: 'missing', face: null, want: /404/ },
    // A folder named as the engine's own keeps its name in the message.
    { name: 'site', face: good.replace(/type="chartoon\.ellipse"/, 'type="org.example.nothing"'), want: new RegExp(`/site/face/${faceFile}:\\d+: .*org\\.example\\.nothing`) },
  ];
  for (const c of cases) {
    fs.mkdirSync(path.join(site, c.name, 'face'), { recursive: true });
    if (c.face !== null) fs.writeFileSync(path.join(site, c.name, 'face', faceFile), c.face);
    fs.writeFileSync(path.join(site, c.name, motionFile), c.motion || fs.readFileSync(path.join(site, motionFile)));
    fs.writeFileSync(path.join(site, c.name, 'index.html'), page.replace('src="chartoon-player.js"', 'src="../chartoon-player.js"'));
  }
  const server = await serve(site);
  const chromium = await browser();
  const errors = [];
  try {
    const tab = await chromium.newPage();
    watch(tab, errors);
    for (const c of cases) {
      await tab.goto(`${server.url}/${c.name}/index.html`);
      await tab.waitForFunction(() => ['ready', 'error'].includes(document.querySelector('chartoon-player').dataset.state), { timeout: 20000 });
      const shown = await tab.evaluate(() => {
        const box = document.querySelector('chartoon-player').shadowRoot.querySelector('[part~="error"]');
        return { state: document.querySelector('chartoon-player').dataset.state, text: box.textContent, visible: box.offsetWidth > 0 && box.offsetHeight > 0 };
      });
      await tab.screenshot({ path: path.join(work, `${c.name}.png`) });
      check(shown.state === 'error' && shown.visible && c.want.test(shown.text),
            `${c.name}: the page says ${JSON.stringify(shown.text.split('\n').filter(Boolean).at(-1))}`);
    }
    // The element recovers: after the broken face, a good one takes the error's place, and the
    // animation it was given stays on.
    await tab.goto(`${server.url}/not-xml/index.html`);
    await tab.waitForFunction(() => document.querySelector('chartoon-player').dataset.state === 'error', { timeout: 20000 });
    await tab.evaluate((f) => document.querySelector('chartoon-player').setAttribute('face', `../face/${f}`), faceFile);
    await tab.waitForFunction(() => { const e = document.querySelector('chartoon-player'); return e.dataset.state === 'ready' && e.player.duration > 0; },
                              { timeout: 20000 }).catch(() => {});
    const after = await tab.evaluate(() => ({ hidden: document.querySelector('chartoon-player').shadowRoot.querySelector('[part~="error"]').offsetHeight === 0,
                                               duration: document.querySelector('chartoon-player').player.duration }));
    check(after.hidden && after.duration > 0, `a good face set after the broken one is shown, its error gone, with the animation (${after.duration} s)`);
    // What the player API refuses, in words.
    const refusals = await tab.evaluate(async (f) => {
      const p = document.querySelector('chartoon-player').player;
      const said = async (fn) => { try { await fn(); return ''; } catch (e) { return e.message; } };
      return {
        face: await said(() => p.loadMotion(`../face/${f}`)),
        url: await said(() => p.connect('notaurl')),
        rate: await said(() => { p.rate = -1; }),
        value: await said(() => p.set('mouth.open', 'abc')),
      };
    }, faceFile);
    check(/plays animations \(\.ctanim\) and movie scripts \(\.ctmovie\)/.test(refusals.face), `a face given as the motion: "${refusals.face}"`);
    check(/not a WebSocket address/.test(refusals.url), `a live address that is none: "${refusals.url}"`);
    check(/rate is 0 or more/.test(refusals.rate), `a negative rate: "${refusals.rate}"`);
    check(/takes a number, not "abc"/.test(refusals.value), `a value that is no number: "${refusals.value}"`);

    check(errors.length === 0, `no uncaught page errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    await chromium.close();
    await server.close();
  }
});
