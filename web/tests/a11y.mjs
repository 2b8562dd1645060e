// The element as assistive technology meets it, read from chromium's accessibility tree: a
// role and a name (label="…", else the face's own name), a text alternative for the canvas,
// controls named in words with their state (aria-pressed), targets of at least 24 CSS px,
// the space bar; and "prefers-reduced-motion: reduce" keeps autoplay from starting.
//   node a11y.mjs --chartoon build/bin/chartoon --face F.ctface --motion A.ctanim --work DIR
import fs from 'node:fs';
import path from 'node:path';
import { args, need, freshDir, exportSite, serve, browser, watch, check, main, sleep, countDraws } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'motion', 'work');

// The nodes of an accessibility snapshot, flattened.
function nodes(tree, out = []) {
  if (!tree) return out;
  out.push(tree);
  for (const c of tree.children || []) nodes(c, out);
  return out;
}

await main(async () => {
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site');
  const { faceFile, motionFile } = exportSite(a.chartoon, a.face, a.motion, site);
  const faceName = /<chartoon-face[^>]*\sname="([^"]*)"/.exec(fs.readFileSync(path.join(site, 'face', faceFile), 'utf8'))[1];
  fs.writeFileSync(path.join(site, 'a11y.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>a11y</title>
<script type="module" src="chartoon-player.js"></script></head><body>
<chartoon-player id="controlled" face="face/${faceFile}" animation="${motionFile}" autoplay loop controls style="width:400px;height:540px"></chartoon-player>
<chartoon-player id="labelled" face="face/${faceFile}" label="A face that smiles and looks around" style="width:200px;height:250px"></chartoon-player>
<chartoon-player id="authored" face="face/${faceFile}" aria-label="The page's own name" style="width:200px;height:250px"></chartoon-player>
</body></html>`);

  const server = await serve(site);
  const chromium = await browser();
  const errors = [];
  try {
    const tab = await chromium.newPage();
    watch(tab, errors);
    await countDraws(tab);
    await tab.setViewport({ width: 900, height: 700, deviceScaleFactor: 1 });
    await tab.goto(`${server.url}/a11y.html`);
    await tab.waitForFunction(() => [...document.querySelectorAll('chartoon-player')].every((e) => ['ready', 'error'].includes(e.dataset.state)), { timeout: 20000 });
    await sleep(300);
    const tree = async (id) => tab.accessibility.snapshot({ root: await tab.$(`#${id}`), interestingOnly: false });

    const controlled = await tree('controlled');
    check(controlled && controlled.role === 'group' && controlled.name === faceName,
          `with controls the element is a group named for the face: ${controlled && controlled.role} "${controlled && controlled.name}"`);
    const inside = nodes(controlled);
    const image = inside.find((n) => n.role === 'image');
    check(image && image.name === faceName, `its canvas is an image with a text alternative: "${image && image.name}"`);
    const play = inside.find((n) => n.role === 'button' && n.name === 'Play');
    check(play && play.pressed === true, `the play button is named "Play" in words and is a toggle, pressed while it plays (${JSON.stringify(play && { name: play.name, pressed: play.pressed })})`);
    const slider = inside.find((n) => n.role === 'slider');
    // Chromium reads a native slider's number, not its aria-valuetext; other browsers read it.
    const valuetext = await tab.evaluate(() => document.getElementById('controlled').shadowRoot.querySelector('[part~="slider"]').getAttribute('aria-valuetext'));
    check(slider && slider.name === 'Time' && /^[\d.]+ of [\d.]+ seconds$/.test(valuetext || ''),
          `the time slider is named "Time" and says where it is in words (aria-valuetext "${valuetext}")`);
    const unnamed = inside.filter((n) => ['button', 'slider'].includes(n.role) && !n.name);
    check(unnamed.length === 0, 'no control goes without a name');

    const labelled = await tree('labelled');
    check(labelled && labelled.role === 'image' && labelled.name === 'A face that smiles and looks around',
          `without controls it is an image, named by label="…": ${labelled && labelled.role} "${labelled && labelled.name}"`);
    const authored = await tree('authored');
    check(authored && authored.name === "The page's own name", `the page's own aria-label takes precedence: "${authored && authored.name}"`);
    await tab.evaluate(() => { document.getElementById('labelled').label = 'Renamed'; });
    const renamed = await tree('labelled');
    check(renamed.name === 'Renamed', `a new label renames it: "${renamed.name}"`);

    // Clicked, the button pauses and says so.
    await tab.click('#controlled >>> [part~="play-button"]');
    const afterClick = nodes(await tree('controlled')).find((n) => n.role === 'button' && n.name === 'Play');
    const paused = await tab.evaluate(() => document.getElementById('controlled').player.playing);
    check(!paused && afterClick && !afterClick.pressed, `clicked, it pauses and is no longer pressed (${JSON.stringify({ playing: paused, pressed: afterClick && afterClick.pressed })})`);
    // The space bar on the element plays and pauses.
    await tab.focus('#controlled');
    await tab.keyboard.press('Space');
    const spaced = await tab.evaluate(() => document.getElementById('controlled').player.playing);
    await tab.keyboard.press('Space');
    const spacedAgain = await tab.evaluate(() => document.getElementById('controlled').player.playing);
    check(spaced && !spacedAgain, 'the space bar plays and pauses it');

    // Hit targets: WCAG 2.2's 24 by 24 CSS pixels at least, the slider's thumb too.
    const sizes = await tab.evaluate(() => {
      const root = document.getElementById('controlled').shadowRoot;
      const out = [...root.querySelectorAll('button, input')].filter((e) => !e.hidden).map((e) => {
        const r = e.getBoundingClientRect();
        return { part: e.getAttribute('part'), w: r.width, h: r.height };
      });
      return out;
    });
    // The thumb is in the slider's user-agent shadow root, out of the page's reach: its laid-out
    // box is read through the DevTools protocol (the slider's own #thumb).
    {
      const cdp = await tab.createCDPSession();
      const { root } = await cdp.send('DOM.getDocument', { depth: -1, pierce: true });
      const attr = (n, k) => { const at = n.attributes || []; for (let i = 0; i < at.length; i += 2) if (at[i] === k) return at[i + 1]; return null; };
      const find = (n, test) => {
        if (test(n)) return n;
        for (const c of [...(n.children || []), ...(n.shadowRoots || [])]) { const f = find(c, test); if (f) return f; }
        return null;
      };
      const host = find(root, (n) => attr(n, 'id') === 'controlled');
      const slider = host && find(host, (n) => n.nodeName === 'INPUT' && /\bslider\b/.test(attr(n, 'part') || ''));
      const thumb = slider && find(slider, (n) => attr(n, 'id') === 'thumb');
      if (!thumb) throw new Error('the slider\'s thumb is not in its user-agent shadow root as chromium lays it out');
      const { model } = await cdp.send('DOM.getBoxModel', { nodeId: thumb.nodeId });
      sizes.push({ part: 'slider thumb', w: model.width, h: model.height });
      await cdp.detach();
    }
    const small = sizes.filter((s) => !(s.w >= 24 && s.h >= 24));
    check(sizes.length >= 3 && small.length === 0, `every target is 24x24 CSS px or more: ${sizes.map((s) => `${s.part} ${Math.round(s.w)}x${Math.round(s.h)}`).join(', ')}`);
    const controls = await tab.$('#controlled >>> [part~="controls"]');
    await controls.screenshot({ path: path.join(work, 'controls.png') });

    // Reduced motion: autoplay does not start by itself; the face is still drawn, and Play plays.
    const calm = await chromium.newPage();
    watch(calm, errors);
    await countDraws(calm);
    await calm.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
    await calm.goto(`${server.url}/a11y.html`);
    await calm.waitForFunction(() => document.getElementById('controlled').dataset.state === 'ready', { timeout: 20000 });
    await sleep(600);
    const still = await calm.evaluate(() => { const el = document.getElementById('controlled'); return { playing: el.player.playing, time: el.player.time, drawn: window.draws(el.shadowRoot.querySelector('canvas')) }; });
    check(!still.playing && still.time === 0 && still.drawn >= 1, `with prefers-reduced-motion: reduce, autoplay does not start (playing ${still.playing}, ${still.time} s), the first frame is shown (${still.drawn} drawn)`);
    await calm.screenshot({ path: path.join(work, 'reduced-motion.png') });
    await calm.click('#controlled >>> [part~="play-button"]');
    await sleep(400);
    const played = await calm.evaluate(() => document.getElementById('controlled').player.time);
    check(played > 0.2, `Play still plays it (${played.toFixed(2)} s after 0.4 s)`);
    // Asked for while an autoplayed face plays, it pauses.
    await tab.bringToFront();
    await tab.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'no-preference' }]);
    await tab.reload();
    await tab.waitForFunction(() => document.getElementById('controlled').dataset.state === 'ready', { timeout: 20000 });
    await sleep(300);
    const before = await tab.evaluate(() => document.getElementById('controlled').player.playing);
    await tab.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
    await sleep(300);
    const after = await tab.evaluate(() => document.getElementById('controlled').player.playing);
    check(before && !after, `turned on while it autoplays, reduced motion pauses it (playing ${before}, then ${after})`);
    check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    await chromium.close();
    await server.close();
  }
});
