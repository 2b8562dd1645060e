// The element keeps to itself: its canvas, controls and error live in its shadow root, so a
// page's own rules for button, canvas, input… change nothing in it, and the page styles it
// through the parts docs/web.md names (::part()). Screenshots of both pages in --work.
//   node element.mjs --chartoon build/bin/chartoon --face F.ctface --motion A.ctanim --work DIR
import fs from 'node:fs';
import path from 'node:path';
import { args, need, freshDir, exportSite, serve, browser, watch, check, main } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'motion', 'work');
const docs = fs.readFileSync(new URL('../../docs/web.md', import.meta.url), 'utf8');

// Every rule a page might have for the elements the player is made of, and a font of its own.
const HOSTILE = 'body { font: 40px serif } button { display: none } canvas { width: 1px } input { display: none } span, pre { visibility: hidden } div { display: none }';
// What a page may restyle, from outside.
const PARTS = 'chartoon-player::part(controls) { background: rgb(1, 2, 3); color: rgb(250, 250, 250) } ' +
              'chartoon-player::part(play-button) { border-color: rgb(200, 0, 0) } chartoon-player::part(canvas) { outline: 3px solid rgb(0, 120, 0) }';

await main(async () => {
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site');
  const { faceFile, motionFile } = exportSite(a.chartoon, a.face, a.motion, site);
  const page = (style) => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>element</title>
<style>body { margin: 0; padding: 8px } ${style}</style>
<script type="module" src="chartoon-player.js"></script></head>
<body><chartoon-player id="p" face="face/${faceFile}" animation="${motionFile}" loop controls style="width:400px;height:540px"></chartoon-player></body></html>`;
  fs.writeFileSync(path.join(site, 'plain.html'), page(''));
  fs.writeFileSync(path.join(site, 'hostile.html'), page(HOSTILE));
  fs.writeFileSync(path.join(site, 'parts.html'), page(HOSTILE + ' ' + PARTS));

  const server = await serve(site);
  const chromium = await browser();
  const errors = [];
  try {
    const tab = await chromium.newPage();
    watch(tab, errors);
    await tab.setViewport({ width: 440, height: 580, deviceScaleFactor: 1 });
    const look = {};
    for (const name of ['plain', 'hostile', 'parts']) {
      await tab.goto(`${server.url}/${name}.html`);
      await tab.waitForFunction(() => ['ready', 'error'].includes(document.getElementById('p').dataset.state), { timeout: 20000 });
      look[name] = await tab.evaluate(() => {
        const el = document.getElementById('p');
        const root = el.shadowRoot;
        const q = (n) => root.querySelector(`[part~="${n}"]`);
        const box = (e) => {
          const r = e.getBoundingClientRect(), s = getComputedStyle(e);
          return { w: Math.round(r.width), h: Math.round(r.height), shown: r.width > 0 && r.height > 0 && s.display !== 'none' && s.visibility !== 'hidden' };
        };
        el.player.seek(1);
        return {
          mode: root.mode, state: el.dataset.state,
          lightChildren: el.children.length, lightCanvases: document.querySelectorAll('canvas').length,
          parts: [...new Set([...root.querySelectorAll('[part]')].flatMap((e) => e.getAttribute('part').split(/\s+/)))],
          canvas: { ...box(q('canvas')), pixels: [q('canvas').width, q('canvas').height], image: q('canvas').toDataURL() },
          play: box(q('play-button')), slider: box(q('slider')), time: box(q('time')), controls: box(q('controls')),
          controlsBackground: getComputedStyle(q('controls')).backgroundColor, controlsColor: getComputedStyle(q('controls')).color,
          playBorder: getComputedStyle(q('play-button')).borderTopColor, canvasOutline: getComputedStyle(q('canvas')).outlineColor,
          font: `${getComputedStyle(q('controls')).fontSize} ${getComputedStyle(q('controls')).fontFamily}`,
        };
      });
      await tab.screenshot({ path: path.join(work, `${name}.png`) });
      const controls = await tab.$('chartoon-player >>> [part~="controls"]');
      if (controls) await controls.screenshot({ path: path.join(work, `${name}-controls.png`) });
    }
    const { plain, hostile, parts } = look;
    check(hostile.mode === 'open', 'the element draws in an open shadow root');
    check(hostile.lightChildren === 0 && hostile.lightCanvases === 0, 'nothing of it is in the page\'s own tree (no light-DOM canvas for the page\'s rules to reach)');
    check(hostile.state === 'ready', `the face loads under the page's hostile rules (${hostile.state})`);
    check(hostile.play.shown && hostile.slider.shown && hostile.time.shown && hostile.controls.shown,
          `with "${HOSTILE}" the play button (${hostile.play.w}x${hostile.play.h}), the slider and the time are still shown`);
    check(hostile.canvas.w === 400 && hostile.canvas.h === plain.canvas.h && hostile.canvas.h > 450,
          `the canvas keeps the element's size (${hostile.canvas.w}x${hostile.canvas.h} CSS px, ${hostile.canvas.pixels.join('x')} pixels), not canvas { width: 1px }`);
    check(hostile.canvas.image === plain.canvas.image, 'the frame at 1 s is drawn the same, pixel for pixel, with and without the page\'s rules');
    check(hostile.font === plain.font && hostile.controlsBackground === plain.controlsBackground && hostile.playBorder === plain.playBorder,
          `the page's own font (40px serif on body) and rules do not reach the controls: ${hostile.font}, as on a page without them`);
    check(parts.controlsBackground === 'rgb(1, 2, 3)' && parts.controlsColor === 'rgb(250, 250, 250)', `::part(controls) styles the bar (${parts.controlsBackground}, ${parts.controlsColor})`);
    check(parts.playBorder === 'rgb(200, 0, 0)', `::part(play-button) styles the play button (border ${parts.playBorder})`);
    check(parts.canvasOutline === 'rgb(0, 120, 0)', `::part(canvas) styles the canvas (outline ${parts.canvasOutline})`);
    // The parts are the element's styling API: each one it has is documented, each documented one it has.
    const documented = [...docs.matchAll(/`::part\(([a-z-]+)\)`/g)].map((m) => m[1]);
    const missing = plain.parts.filter((p) => !documented.includes(p)), stale = documented.filter((p) => !plain.parts.includes(p));
    check(plain.parts.length >= 8 && !missing.length && !stale.length,
          `docs/web.md names every part (${plain.parts.join(', ')})${missing.length ? `; undocumented: ${missing.join(', ')}` : ''}${stale.length ? `; documented but absent: ${stale.join(', ')}` : ''}`);

    // The slider: held, it is the user's; let go (or the press cancelled, wherever the pointer
    // is), it follows the clock again.
    await tab.goto(`${server.url}/plain.html`);
    await tab.waitForFunction(() => document.getElementById('p').dataset.state === 'ready', { timeout: 20000 });
    const slider = await tab.$('#p >>> [part~="slider"]');
    const follows = () => tab.evaluate(async () => {
      const el = document.getElementById('p'), s = el.shadowRoot.querySelector('[part~="slider"]');
      const before = Number(s.value);
      await new Promise((r) => setTimeout(r, 400));
      return { moved: Number(s.value) - before, gap: Math.abs(Number(s.value) - el.player.time) };
    });
    await tab.evaluate(() => { const p = document.getElementById('p').player; p.seek(0); p.play(); });
    const box = await slider.boundingBox();
    await tab.mouse.move(box.x + 10, box.y + box.height / 2);
    await tab.mouse.down();
    const held = await follows();
    check(Math.abs(held.moved) < 0.05, `held, the slider stays where the user has it (${held.moved.toFixed(2)} s in 0.4 s while it plays)`);
    await tab.mouse.move(box.x + 10, box.y + 300); // off the slider and the controls
    await tab.mouse.up();
    const released = await follows();
    check(released.moved > 0.2 && released.gap < 0.1, `let go off the slider, it follows the clock again (${released.moved.toFixed(2)} s in 0.4 s)`);
    await tab.evaluate(() => {
      const s = document.getElementById('p').shadowRoot.querySelector('[part~="slider"]');
      s.dispatchEvent(new PointerEvent('pointerdown', { pointerId: 7, bubbles: true, composed: true }));
      s.dispatchEvent(new PointerEvent('pointercancel', { pointerId: 7, bubbles: true, composed: true }));
    });
    const afterCancel = await follows();
    check(afterCancel.moved > 0.2 && afterCancel.gap < 0.1, `a press cancelled (pointercancel) does not freeze it (${afterCancel.moved.toFixed(2)} s in 0.4 s)`);

    // The properties take null away as the attributes are taken away.
    const nulls = await tab.evaluate(() => {
      const e = document.createElement('chartoon-player');
      const out = {};
      for (const n of ['face', 'animation', 'audio', 'live', 'label']) {
        e[n] = 'x';
        e[n] = null;
        out[n] = e.getAttribute(n);
      }
      return out;
    });
    check(Object.values(nulls).every((v) => v === null), `el.face = null (and animation, audio, live, label) removes the attribute: ${JSON.stringify(nulls)}`);
    check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    await chromium.close();
    await server.close();
  }
});
