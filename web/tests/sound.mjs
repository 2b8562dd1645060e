// An animation made to a sound plays with it in the page, on the sound's clock, as on the
// desktop: export-web carries the sound along; paused, sought and played again, the motion and
// the sound stay together. A browser that holds sound back until a click plays the motion
// silently and offers the click.
// (Headless chromium never holds sound back: the test makes its play() refuse as a browser's does.)
//   node sound.mjs --chartoon build/bin/chartoon --face F.ctface --labels L.pgo --audio S.wav --work DIR
import fs from 'node:fs';
import path from 'node:path';
import { args, need, freshDir, chartoon, serve, browser, watch, check, main } from './harness.mjs';

const a = args();
need(a, 'chartoon', 'face', 'labels', 'audio', 'work');

await main(async () => {
  for (const f of [a.labels, a.audio]) if (!fs.existsSync(f)) throw new Error(`${f} is not there (the real data beside the project)`);
  const work = freshDir(path.resolve(a.work));
  const site = path.join(work, 'site'), anim = path.join(work, 'speech.ctanim');
  // A face that speaks the sentence: its mouth from the labels, the sound kept in the .ctanim.
  chartoon(a.chartoon, 'lipsync', a.face, a.labels, '--audio', a.audio, '-o', anim);
  const said = chartoon(a.chartoon, 'export-web', a.face, anim, '-o', site);
  const soundName = path.basename(a.audio).replace(/[^A-Za-z0-9._-]/g, '-');
  check(fs.existsSync(path.join(site, soundName)) && said.includes(`with its sound, ${soundName}`), `export-web carries the sound along: ${said.split('\n')[0]}`);
  check(fs.readFileSync(path.join(site, 'index.html'), 'utf8').includes(`audio="${soundName}"`), 'the page plays it');

  // Exported again into the same folder (the sound copied from read-only shared data): fine.
  chartoon(a.chartoon, 'export-web', a.face, anim, '-o', site);
  check((fs.statSync(path.join(site, soundName)).mode & 0o200) !== 0, 'a second export into the folder replaces the first, whose sound copy is writable');

  const server = await serve(site);
  const errors = [];
  // A browser that lets the page play sound at once.
  let chromium = await browser(['--autoplay-policy=no-user-gesture-required']);
  try {
    const page = await chromium.newPage();
    watch(page, errors);
    await page.goto(`${server.url}/index.html`);
    await page.waitForFunction(() => document.querySelector('chartoon-player').dataset.state === 'ready', { timeout: 20000 });
    await page.waitForFunction(() => { const p = document.querySelector('chartoon-player').player; return p.audio && p.audio.currentTime > 1; }, { timeout: 10000 });
    const playing = await page.evaluate(() => { const p = document.querySelector('chartoon-player').player;
      const played = p.audio.played;
      return { t: p.time, heard: p.audio.currentTime, d: p.duration, sound: p.audio.duration, blocked: p.audioBlocked,
               ranges: Array.from({ length: played.length }, (_, i) => [played.start(i), played.end(i)]) }; });
    // Heard from its first syllable, in one piece: the picture waited for the sound to start.
    check(playing.ranges.length === 1 && playing.ranges[0][0] < 0.05, `the sound is heard from its start (played: ${JSON.stringify(playing.ranges)})`);
    check(!playing.blocked && Math.abs(playing.t - playing.heard) < 0.05, `the clock follows the sound: ${playing.t.toFixed(3)} s shown, ${playing.heard.toFixed(3)} s heard`);
    check(playing.d >= playing.sound - 1e-6, `the page lasts as long as the sound (${playing.d.toFixed(2)} s, the sound ${playing.sound.toFixed(2)} s)`);
    const paused = await page.evaluate(async () => {
      const p = document.querySelector('chartoon-player').player;
      p.pause();
      const at = p.audio.currentTime;
      await new Promise((r) => setTimeout(r, 300));
      const still = p.audio.currentTime;
      p.seek(0.5);
      const sought = p.audio.currentTime;
      p.play();
      await new Promise((r) => setTimeout(r, 1000));
      return { paused: p.audio.paused, at, still, sought, t: p.time, heard: p.audio.currentTime };
    });
    check(paused.at === paused.still, `paused, the sound stops too (${paused.at.toFixed(3)} s, and 0.3 s later ${paused.still.toFixed(3)} s)`);
    // Across the loop, again and again: the sound starts with the motion each time.
    const looped = await page.evaluate(async () => {
      const p = document.querySelector('chartoon-player').player;
      p.seek(p.duration - 0.3);
      await new Promise((r) => setTimeout(r, 3500)); // round the loop once, a pass more
      // The sound's currentTime moves in steps of some tens of milliseconds: the picture is
      // ahead of it by up to a step between them. A lag that stays (what a loop once left)
      // shows as the median.
      const gaps = [];
      for (let i = 0; i < 40; ++i) {
        await new Promise((r) => setTimeout(r, 23));
        if (!p.audio.paused && p.time < p.audio.duration - 0.05) gaps.push(Math.abs(p.time - p.audio.currentTime));
      }
      gaps.sort((x, y) => x - y);
      return { median: gaps[Math.floor(gaps.length / 2)], worst: gaps.at(-1), n: gaps.length };
    });
    check(looped.n >= 20 && looped.median < 0.03 && looped.worst < 0.1,
          `after a loop the motion and the sound are ${looped.median.toFixed(3)} s apart (median of ${looped.n}), ${looped.worst.toFixed(3)} s at most`);
    check(Math.abs(paused.sought - 0.5) < 0.01 && !paused.paused && Math.abs(paused.t - paused.heard) < 0.05 && paused.heard > 1.3,
          `sought to 0.5 s and played, they go on together (${paused.t.toFixed(3)} s shown, ${paused.heard.toFixed(3)} s heard)`);
    await chromium.close();

    // A browser that waits for a click: the motion plays, silently, and the controls offer sound.
    // Headless chromium lets every page play sound whatever its --autoplay-policy, so the page
    // is given a play() that refuses, as a browser's does, until the page has been clicked.
    chromium = await browser();
    const quiet = await chromium.newPage();
    watch(quiet, errors);
    await quiet.evaluateOnNewDocument(() => {
      const play = HTMLMediaElement.prototype.play;
      let clicked = false;
      addEventListener('pointerdown', () => { clicked = true; }, true);
      HTMLMediaElement.prototype.play = function () {
        return clicked ? play.call(this) : Promise.reject(new DOMException('play() failed because the user did not interact', 'NotAllowedError'));
      };
    });
    await quiet.goto(`${server.url}/index.html`);
    await quiet.waitForFunction(() => document.querySelector('chartoon-player').dataset.state === 'ready', { timeout: 20000 });
    await quiet.waitForFunction(() => document.querySelector('chartoon-player').player.audioBlocked, { timeout: 5000 });
    await new Promise((r) => setTimeout(r, 700));
    const silent = await quiet.evaluate(() => {
      const p = document.querySelector('chartoon-player').player;
      const button = [...document.querySelector('chartoon-player').shadowRoot.querySelectorAll('[part~="controls"] button')].find((b) => /sound/i.test(b.textContent));
      return { t: p.time, offered: !!button && button.offsetWidth > 0 };
    });
    check(silent.t > 0.4 && silent.offered, `without a click it plays silently (${silent.t.toFixed(2)} s) and offers the sound`);
    // The controls are in the element's shadow root: puppeteer's >>> reaches into it.
    await quiet.click('chartoon-player >>> [part~="sound-button"]');
    await quiet.waitForFunction(() => { const p = document.querySelector('chartoon-player').player; return !p.audioBlocked && !p.audio.paused; }, { timeout: 5000 });
    await new Promise((r) => setTimeout(r, 400)); // the sound has taken the clock
    const clicked = await quiet.evaluate(() => { const p = document.querySelector('chartoon-player').player; return { t: p.time, heard: p.audio.currentTime }; });
    check(Math.abs(clicked.t - clicked.heard) < 0.05, `a click starts the sound where the motion is, and they go on together (${clicked.t.toFixed(3)} s, ${clicked.heard.toFixed(3)} s)`);
    // A sound that is not there: a warning, and the face goes on playing.
    await quiet.evaluate(() => document.querySelector('chartoon-player').setAttribute('audio', 'no-such-sound.wav'));
    await new Promise((r) => setTimeout(r, 800));
    const after = await quiet.evaluate(() => ({ state: document.querySelector('chartoon-player').dataset.state,
                                                 shown: document.querySelector('chartoon-player').shadowRoot.querySelector('[part~="error"]').offsetHeight > 0,
                                                 playing: document.querySelector('chartoon-player').player.playing }));
    check(after.state === 'ready' && !after.shown && after.playing, 'a sound that is not there leaves the face playing, with a warning');
    check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  } finally {
    await chromium.close();
    await server.close();
  }
});
