// The element's life in a page, counted in what it draws and asks for: taken out of the page
// it stops (no frames, no timers, its live connection closed) and goes on when put back;
// destroy() ends it, the element's or its player's, and nothing still loading then reports an
// error; out of view or in a hidden tab it pauses and resumes, or, while its sound plays,
// draws nothing but lets the sound and the clock go on; a live page waiting for its performer
// draws nothing; `ready` rejects when the first face fails; every later error reaches the
// element's 'error' listeners.
//   node lifecycle.mjs --chartoon build/bin/chartoon --face F.ctface --motion A.ctanim --work DIR
import path from 'node:path';
import fs from 'node:fs';
import { args, need, freshDir, exportSite, serve, browser, watch, check, main, sleep, countDraws, wsServer, deadPort } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'motion', 'work');

// A quiet tone, as a 16-bit mono WAV of `seconds` at 8 kHz.
function toneWav(seconds) {
  const rate = 8000, n = Math.round(seconds * rate);
  const b = Buffer.alloc(44 + n * 2);
  b.write('RIFF', 0); b.writeUInt32LE(36 + n * 2, 4); b.write('WAVE', 8); b.write('fmt ', 12);
  b.writeUInt32LE(16, 16); b.writeUInt16LE(1, 20); b.writeUInt16LE(1, 22); b.writeUInt32LE(rate, 24);
  b.writeUInt32LE(rate * 2, 28); b.writeUInt16LE(2, 32); b.writeUInt16LE(16, 34); b.write('data', 36); b.writeUInt32LE(n * 2, 40);
  for (let i = 0; i < n; ++i) b.writeInt16LE(Math.round(1500 * Math.sin((2 * Math.PI * 440 * i) / rate)), 44 + i * 2);
  return b;
}

await main(async () => {
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site');
  const { faceFile, motionFile } = exportSite(a.chartoon, a.face, a.motion, site);
  const el = (attrs) => `<chartoon-player face="face/${faceFile}" ${attrs} style="width:300px;height:380px"></chartoon-player>`;
  const page = (body) => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>life</title>
<script type="module" src="chartoon-player.js"></script></head><body style="margin:0">${body}</body></html>`;
  fs.writeFileSync(path.join(site, 'play.html'), page(el(`id="p" animation="${motionFile}" autoplay loop controls`)));
  fs.writeFileSync(path.join(site, 'tall.html'), page(`<div style="height:3000px"></div>${el(`id="p" animation="${motionFile}" autoplay loop`)}<div style="height:3000px"></div>`));
  fs.writeFileSync(path.join(site, 'tone.wav'), toneWav(30));
  fs.writeFileSync(path.join(site, 'tall-sound.html'), page(`<div style="height:3000px"></div>${el(`id="p" animation="${motionFile}" audio="tone.wav" autoplay loop`)}<div style="height:3000px"></div>`));
  fs.writeFileSync(path.join(site, 'missing.html'), page(el('id="p" face="face/no-such-face.ctface" animation="x.ctanim"').replace(`face="face/${faceFile}" `, '')));
  const ws = await wsServer();
  const dead = await deadPort();
  fs.writeFileSync(path.join(site, 'live.html'), page(el(`id="p" live="${ws.url}" controls`)));
  fs.writeFileSync(path.join(site, 'waiting.html'), page(el(`id="p" live="ws://127.0.0.1:${dead}/" controls`)));

  const server = await serve(site);
  // Sound without a click (puppeteer's calls count as the user's gestures anyway).
  const chromium = await browser(['--autoplay-policy=no-user-gesture-required']);
  const errors = [];
  // What the page did over `ms`: frames drawn on the element's canvas, animation frames and
  // timers asked for, and where its clock went.
  const over = async (tab, ms) => {
    const count = () => tab.evaluate(() => {
      const e = document.getElementById('p');
      const canvas = window.canvasOf(e);
      return { draws: window.draws(canvas), rafs: window.rafs, timers: window.timers, time: e.player ? e.player.time : NaN, playing: e.player && e.player.playing };
    });
    const before = await count();
    await sleep(ms);
    const after = await count();
    return { draws: after.draws - before.draws, rafs: after.rafs - before.rafs, timers: after.timers - before.timers, from: before.time, to: after.time, playing: after.playing };
  };
  const open = async (name) => {
    const tab = await chromium.newPage();
    watch(tab, errors);
    await countDraws(tab);
    await tab.setViewport({ width: 800, height: 600, deviceScaleFactor: 1 });
    await tab.goto(`${server.url}/${name}.html`);
    await tab.waitForFunction(() => { const e = document.getElementById('p'); return e && ['ready', 'error'].includes(e.dataset.state); }, { timeout: 20000 });
    return tab;
  };
  try {
    // Taken out of the page: nothing more is drawn or asked for. Put back: it goes on.
    let tab = await open('play');
    const playing = await over(tab, 1000);
    check(playing.draws >= 20, `playing, it draws (${playing.draws} frames in 1 s)`);
    await tab.evaluate(() => { window.kept = document.getElementById('p'); window.kept.remove(); });
    await sleep(200);
    const out = await tab.evaluate(async () => {
      const canvas = window.canvasOf(window.kept);
      const d = window.draws(canvas), r = window.rafs, t = window.timers, time = window.kept.player.time;
      await new Promise((res) => setTimeout(res, 1000));
      return { draws: window.draws(canvas) - d, rafs: window.rafs - r, timers: window.timers - t - 1, time, later: window.kept.player.time, suspended: window.kept.player.suspended };
    });
    check(out.draws === 0 && out.rafs === 0 && out.timers === 0 && out.later === out.time && out.suspended,
          `taken out of the page, it stops: ${out.draws} frames, ${out.rafs} animation frames, ${out.timers} timers in 1 s; the clock held at ${out.time.toFixed(2)} s`);
    await tab.evaluate(() => document.body.append(window.kept));
    const back = await over(tab, 800);
    check(back.draws >= 15 && back.from >= out.time - 0.05 && back.to > back.from, `put back, it goes on from there (${back.from.toFixed(2)} → ${back.to.toFixed(2)} s, ${back.draws} frames)`);
    // Moved within the page, it does not stop at all.
    const moved = await tab.evaluate(async () => {
      const e = document.getElementById('p');
      const wrapper = document.createElement('div');
      document.body.append(wrapper);
      wrapper.append(e);
      await new Promise((r) => setTimeout(r, 50));
      return { suspended: e.player.suspended, playing: e.player.playing };
    });
    check(!moved.suspended && moved.playing, 'moved elsewhere in the page, it plays on');

    // destroy(): for good; its player refuses calls, and the element shows nothing more. A new
    // face still loading then reports nothing: no 'error', no message, the state stays.
    const destroyed = await tab.evaluate(async (f) => {
      const e = document.getElementById('p');
      let events = 0, errors = 0;
      e.addEventListener('destroy', () => ++events);
      e.addEventListener('error', () => ++errors);
      const canvas = window.canvasOf(e);
      e.face = `face/${f}?again`;
      e.animation = 'another.ctanim';
      e.destroy();
      const d = window.draws(canvas), r = window.rafs;
      await new Promise((res) => setTimeout(res, 600));
      const p = e.player;
      const refused = {};
      for (const [name, call] of Object.entries({
        play: () => p.play(), rate: () => { p.rate = 2; }, loop: () => { p.loop = true; }, frameRate: () => { p.frameRate = 30; },
        clearAudio: () => p.clearAudio(), enableSound: () => p.enableSound(), disconnect: () => p.disconnect(),
        value: () => p.value('mouth.open'), getDuration: () => p.getDuration(), seek: () => p.seek(1), set: () => p.set('mouth.open', 1),
      })) {
        try { call(); refused[name] = ''; } catch (err) { refused[name] = err.message; }
      }
      p.destroy(); // again: nothing
      return { events, errors, state: e.dataset.state, draws: window.draws(canvas) - d, rafs: window.rafs - r, refused,
               answers: { destroyed: p.destroyed, playing: p.playing, duration: p.duration, fps: p.fps, parameters: p.parameters.length },
               left: e.shadowRoot.childElementCount };
    }, faceFile);
    check(destroyed.events === 1 && destroyed.state === 'destroyed' && destroyed.draws === 0 && destroyed.rafs === 0 && destroyed.left === 0,
          `destroy() ends it: one 'destroy' event, state ${destroyed.state}, ${destroyed.draws} frames and ${destroyed.rafs} animation frames after, its shadow root emptied`);
    check(destroyed.errors === 0, `the face and animation still loading when it was destroyed report no error (${destroyed.errors} 'error' events, state still ${destroyed.state})`);
    const unrefused = Object.entries(destroyed.refused).filter(([, m]) => !/destroyed/.test(m)).map(([n]) => n);
    check(!unrefused.length, `after it every method and setter of its player throws ("${destroyed.refused.play}")${unrefused.length ? `; not: ${unrefused.join(', ')}` : ''}`);
    const ans = destroyed.answers;
    check(ans.destroyed && !ans.playing && ans.duration === 0 && ans.fps === 0 && ans.parameters === 0, `and its getters answer: ${JSON.stringify(ans)}`);
    await tab.close();

    // Live: removed, its connection is closed and not tried again; put back, it connects again.
    tab = await open('live');
    const waitFor = async (what, test, ms = 5000) => {
      const end = Date.now() + ms;
      while (!test()) {
        if (Date.now() > end) throw new Error(`${what}: not within ${ms} ms (${JSON.stringify(ws.stats)}, ${ws.open()} open)`);
        await sleep(50);
      }
      console.log(`ok: ${what}`);
    };
    await waitFor('the page connects', () => ws.open() === 1);
    // The stream's frames are drawn as they arrive, once each at most.
    await tab.waitForFunction(() => document.getElementById('p').player.live.open, { timeout: 5000 });
    const sent = await (async () => {
      const before = await tab.evaluate(() => window.draws(window.canvasOf(document.getElementById('p'))));
      for (let i = 0; i < 10; ++i) {
        ws.send(`mouth.open=${(i + 1) / 10}\n`);
        await sleep(60);
      }
      await sleep(200);
      return (await tab.evaluate(() => window.draws(window.canvasOf(document.getElementById('p'))))) - before;
    })();
    check(sent >= 5 && sent <= 10, `live, each of 10 messages is drawn once at most, nothing in between (${sent} frames)`);
    const idle = await over(tab, 1000);
    check(idle.draws === 0, `connected but sent nothing, it draws nothing (${idle.draws} frames in 1 s)`);
    await tab.evaluate(() => { window.kept = document.getElementById('p'); window.kept.remove(); });
    await waitFor('the page closes its connection once taken out', () => ws.open() === 0, 2000);
    const connections = ws.stats.connections;
    await sleep(2600);
    check(ws.stats.connections === connections && ws.open() === 0, `taken out, its live connection is closed and not tried again (${ws.stats.connections} connections in all after 2.6 s)`);
    await tab.evaluate(() => document.body.append(window.kept));
    await waitFor('the page connects again once put back', () => ws.open() === 1);
    // A performer who leaves: the page waits, and meanwhile draws nothing. Measured over less
    // than the 2 s before it tries again (the server is still there), and still waiting at the end.
    ws.drop();
    await tab.waitForFunction(() => { const l = document.getElementById('p').player.live; return !l.open && l.waiting; }, { timeout: 5000 });
    const reconnecting = await over(tab, 1500);
    const stillWaiting = await tab.evaluate(() => { const l = document.getElementById('p').player.live; return !l.open && l.waiting; });
    check(stillWaiting && reconnecting.draws <= 1 && reconnecting.rafs <= 2,
          `waiting to reconnect (still waiting after 1.5 s: ${stillWaiting}), it draws ${reconnecting.draws} frames and asks for ${reconnecting.rafs} animation frames`);
    await tab.evaluate(() => document.getElementById('p').destroy());
    await waitFor('destroy() closes the connection', () => ws.open() === 0, 2000);
    await tab.close();

    // The player destroyed by itself (el.player.destroy()) takes the element with it: taken
    // out and put back, a live element neither throws nor connects again.
    tab = await open('live');
    await waitFor('a second live page connects', () => ws.open() === 1);
    await tab.waitForFunction(() => document.getElementById('p').player.live.open, { timeout: 5000 });
    const direct = await tab.evaluate(async () => {
      const e = document.getElementById('p');
      let events = 0;
      e.addEventListener('destroy', () => ++events);
      e.player.destroy();
      e.remove();
      await new Promise((r) => setTimeout(r, 50));
      document.body.append(e);
      await new Promise((r) => setTimeout(r, 100));
      return { events, state: e.dataset.state, left: e.shadowRoot.childElementCount };
    });
    await waitFor('its player\'s destroy() closes the connection', () => ws.open() === 0, 2000);
    const connectionsThen = ws.stats.connections;
    await sleep(2300);
    check(direct.events === 1 && direct.state === 'destroyed' && direct.left === 0 && ws.stats.connections === connectionsThen && !errors.length,
          `el.player.destroy() destroys the element too (state ${direct.state}, its shadow root emptied, one 'destroy'); taken out and put back it stays so, connects no more, throws nothing${errors.length ? ': ' + errors.join('; ') : ''}`);
    await tab.close();

    // A live page whose server is not there yet: no 60 frames a second while it waits.
    tab = await open('waiting');
    await tab.waitForFunction(() => document.getElementById('p').player.live.waiting, { timeout: 5000 });
    const waiting = await over(tab, 2000);
    const said = await tab.evaluate(() => document.getElementById('p').shadowRoot.querySelector('[part~="time"]').textContent);
    check(waiting.draws === 0 && waiting.rafs <= 2, `waiting for its server ("${said}"), it draws ${waiting.draws} frames and asks for ${waiting.rafs} animation frames in 2 s`);
    await tab.close();

    // Out of view: paused where it was, and on from there once scrolled back.
    tab = await open('tall');
    await tab.evaluate(() => document.getElementById('p').scrollIntoView());
    const seen = await over(tab, 600);
    check(seen.draws >= 10, `in view, it draws (${seen.draws} frames in 0.6 s)`);
    await tab.evaluate(() => window.scrollTo(0, 0));
    await sleep(300);
    const away = await over(tab, 1000);
    const suspended = await tab.evaluate(() => document.getElementById('p').player.suspended);
    check(suspended && away.playing && away.draws === 0 && away.to === away.from,
          `scrolled out of view, it pauses: ${away.draws} frames in 1 s, the clock held at ${away.from.toFixed(2)} s (still playing: ${away.playing})`);
    await tab.evaluate(() => document.getElementById('p').scrollIntoView());
    await sleep(300);
    const again = await over(tab, 600);
    check(again.draws >= 10 && again.from >= away.to - 0.01 && again.from < away.to + 0.5, `scrolled back, it goes on from ${again.from.toFixed(2)} s (${again.draws} frames in 0.6 s)`);

    // A hidden tab: another tab in front hides this one; without a sound, it pauses, and goes on when shown.
    const other = await chromium.newPage();
    await other.bringToFront();
    await sleep(300);
    const hidden = await over(tab, 1000);
    const state = await tab.evaluate(() => ({ visibility: document.visibilityState, suspended: document.getElementById('p').player.suspended }));
    check(state.visibility === 'hidden' && state.suspended && hidden.draws === 0 && hidden.to === hidden.from,
          `in a hidden tab (${state.visibility}) it pauses: ${hidden.draws} frames, the clock held at ${hidden.from.toFixed(2)} s`);
    await tab.bringToFront();
    await sleep(300);
    const shown = await over(tab, 600);
    check(shown.draws >= 10 && shown.to > shown.from, `shown again, it plays on (${shown.from.toFixed(2)} → ${shown.to.toFixed(2)} s)`);
    await other.close();

    // Every later error reaches the element's listeners, in the desktop's words.
    const told = await tab.evaluate(async (f) => {
      const e = document.getElementById('p');
      const heard = [];
      e.addEventListener('error', (ev) => heard.push(ev.detail.message));
      const wait = (n) => new Promise((r) => { const t0 = Date.now(); (function poll() { if (heard.length >= n || Date.now() - t0 > 5000) r(); else setTimeout(poll, 20); })(); });
      e.face = 'face/no-such-face.ctface';
      await wait(1);
      e.face = `face/${f}`;
      await new Promise((r) => setTimeout(r, 500));
      e.animation = `face/${f}`; // a face is no animation
      await wait(2);
      e.live = 'not-a-websocket';
      await wait(3);
      return heard;
    }, faceFile);
    check(told.length === 3 && /404/.test(told[0]) && /plays animations/.test(told[1]) && /not a WebSocket address/.test(told[2]),
          `later errors reach 'error' listeners, once each: ${told.map((m) => JSON.stringify(m.split('\n').at(-1))).join(', ')}`);
    await tab.close();

    // While its sound plays, out of view and in a hidden tab it draws nothing, but the sound and
    // the clock go on (round the loop too); seen again, it is drawn where they are.
    tab = await open('tall-sound');
    await tab.evaluate(() => document.getElementById('p').scrollIntoView());
    await tab.waitForFunction(() => { const p = document.getElementById('p').player; return p.audio && !p.audio.paused && p.audio.currentTime > 0.3; }, { timeout: 10000 });
    const listen = () => tab.evaluate(() => {
      const p = document.getElementById('p').player;
      return { sound: p.audio.currentTime, paused: p.audio.paused, time: p.time, suspended: p.suspended, playing: p.playing };
    });
    await tab.evaluate(() => window.scrollTo(0, 0));
    await sleep(300);
    let h0 = await listen();
    const unseen = await over(tab, 1000);
    let h1 = await listen();
    check(h0.suspended && h1.suspended && unseen.draws === 0 && unseen.rafs === 0 && !h1.paused && h1.sound - h0.sound > 0.7 && unseen.to - unseen.from > 0.7 && Math.abs(h1.time - h1.sound) < 0.1,
          `with its sound playing, scrolled out of view it draws ${unseen.draws} frames, and the sound (${h0.sound.toFixed(2)} → ${h1.sound.toFixed(2)} s) and the clock (${unseen.from.toFixed(2)} → ${unseen.to.toFixed(2)} s) go on`);
    const round = await tab.evaluate(async () => {
      const e = document.getElementById('p'), p = e.player, canvas = window.canvasOf(e);
      let loops = 0;
      p.addEventListener('loopComplete', () => ++loops);
      const d = window.draws(canvas);
      p.seek(p.duration - 0.4);
      await new Promise((r) => setTimeout(r, 1500));
      return { loops, draws: window.draws(canvas) - d, sound: p.audio.currentTime, paused: p.audio.paused, time: p.time };
    });
    check(round.loops === 1 && round.draws === 0 && !round.paused && round.sound < 1.5 && Math.abs(round.time - round.sound) < 0.1,
          `out of view, it goes round the loop with its sound (${round.loops} loopComplete; the sound at ${round.sound.toFixed(2)} s, the clock at ${round.time.toFixed(2)} s), drawing nothing`);
    await tab.evaluate(() => document.getElementById('p').scrollIntoView());
    await sleep(300);
    h0 = await listen();
    const seenAgain = await over(tab, 600);
    check(seenAgain.draws >= 10 && !h0.suspended && Math.abs(h0.time - h0.sound) < 0.1 && seenAgain.to > seenAgain.from,
          `seen again, it is drawn where the sound is (${h0.time.toFixed(2)} s; heard ${h0.sound.toFixed(2)} s; ${seenAgain.draws} frames in 0.6 s)`);
    const front = await chromium.newPage();
    await front.bringToFront();
    await sleep(300);
    h0 = await listen();
    const behind = await over(tab, 1000);
    h1 = await listen();
    const vis = await tab.evaluate(() => document.visibilityState);
    check(vis === 'hidden' && h1.suspended && behind.draws === 0 && !h1.paused && h1.sound - h0.sound > 0.7 && behind.to - behind.from > 0.7,
          `in a hidden tab (${vis}) with its sound playing, it draws ${behind.draws} frames; the sound (${h0.sound.toFixed(2)} → ${h1.sound.toFixed(2)} s) and the clock go on`);
    await tab.bringToFront();
    await front.close();
    await sleep(300);
    const shownAgain = await over(tab, 600);
    h1 = await listen();
    check(shownAgain.draws >= 10 && Math.abs(h1.time - h1.sound) < 0.1, `shown again, it plays on with its sound (${h1.time.toFixed(2)} s, heard ${h1.sound.toFixed(2)} s)`);
    // Taken out of the page, sound or not, it stops.
    const outOfPage = await tab.evaluate(async () => {
      const e = document.getElementById('p');
      e.remove();
      await new Promise((r) => setTimeout(r, 100));
      const at = e.player.audio.currentTime;
      await new Promise((r) => setTimeout(r, 500));
      return { paused: e.player.audio.paused, at, later: e.player.audio.currentTime };
    });
    check(outOfPage.paused && outOfPage.at === outOfPage.later, `taken out of the page, its sound stops too (${outOfPage.at.toFixed(2)} s)`);
    await tab.close();

    // `ready` rejects when the first face cannot be loaded, and 'error' is told once.
    tab = await chromium.newPage();
    watch(tab, errors);
    await tab.evaluateOnNewDocument(() => {
      window.heard = [];
      document.addEventListener('error', (e) => { if (e.target.localName === 'chartoon-player') window.heard.push(e.detail.message); }, true);
    });
    await tab.goto(`${server.url}/missing.html`);
    const ready = await tab.evaluate(() => customElements.whenDefined('chartoon-player').then(() => document.getElementById('p').ready)
      .then(() => 'resolved', (e) => `rejected: ${e.message}`));
    const heard = await tab.evaluate(() => window.heard);
    check(/^rejected: .*no-such-face\.ctface: the server answered 404/.test(ready) && heard.length === 1,
          `with a face that is not there, ready ${ready}; 'error' heard ${heard.length} time(s)`);
    // After a broken first face, an animation and a good face set in the same tick, in either
    // order, are applied face first: the animation waits for it, and no error is told.
    for (const order of [['animation', 'face'], ['face', 'animation']]) {
      if (order[0] === 'face') {
        await tab.goto(`${server.url}/missing.html`);
        await tab.evaluate(() => customElements.whenDefined('chartoon-player').then(() => document.getElementById('p').ready).catch(() => {}));
      }
      const mended = await tab.evaluate(async (f, m, order) => {
        const e = document.getElementById('p');
        const before = window.heard.length;
        const ready = new Promise((res) => e.addEventListener('ready', () => res(true), { once: true }));
        const value = { animation: m, face: `face/${f}` };
        for (const name of order) e[name] = value[name];
        const heardReady = await Promise.race([ready, new Promise((r) => setTimeout(() => r(false), 10000))]);
        const duration = e.player.duration;
        await new Promise((r) => setTimeout(r, 500));
        return { ready: heardReady, duration, errors: window.heard.slice(before), state: e.dataset.state };
      }, faceFile, motionFile, order);
      check(mended.ready && mended.duration === 6 && mended.state === 'ready' && mended.errors.length === 0,
            `after a broken first face, el.${order[0]} = … then el.${order[1]} = … in one tick: ready with the animation (${mended.duration} s), state ${mended.state}, ` +
            `${mended.errors.length} errors${mended.errors.length ? ` (${mended.errors.map((x) => JSON.stringify(x)).join(', ')})` : ''}`);
    }
    check(errors.length === 0, `no page errors (no unhandled rejection either)${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    await chromium.close();
    await server.close();
    await ws.close();
  }
});
