// The CharToon web player: a face and its motion posed by the SDK compiled to WebAssembly
// (chartoon-engine.mjs) and drawn on a canvas. Two ways to use it (docs/web.md):
//
//   import { ChartoonPlayer } from './chartoon-player.js';
//   const player = await ChartoonPlayer.create(canvas);
//   await player.loadFace('face/default.ctface');
//   await player.loadMotion('default.ctanim');
//   player.play();  player.set('mouth.smile', 0.8);  player.fps;
//
//   <chartoon-player face="face/default.ctface" animation="default.ctanim" autoplay loop controls>
//
// Only text is fetched: the face, its pictures and the animation or movie script. Everything
// is posed by the same C++ as the desktop's; this file fetches, times and replays.

import createChartoonModule from './chartoon-engine.mjs';
import { replay } from './canvas-replay.js';

// Files live in the module's file system under this folder, at their URL's path, so that a
// face's relative picture names resolve there as they do beside the file on a desktop.
const SITE = '/site';
// Each site's folder there, and the origin it stands for: messages name files by their URL.
const ORIGINS = new Map();

let modulePromise = null;
function engineModule() {
  if (!modulePromise) modulePromise = createChartoonModule();
  return modulePromise;
}

function mkdirs(FS, dir) {
  let at = '';
  for (const part of dir.split('/').filter(Boolean)) {
    at += '/' + part;
    try { FS.mkdir(at); } catch (e) { /* already there */ }
  }
}

async function fetchBytes(url) {
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new Error(`${url}: cannot be fetched (${e.message})`);
  }
  if (!response.ok) throw new Error(`${url}: the server answered ${response.status} ${response.statusText}`);
  return new Uint8Array(await response.arrayBuffer());
}

// A picture's straight RGBA pixels, decoded by the browser.
async function decodePicture(bytes) {
  const bitmap = await createImageBitmap(new Blob([bytes]), { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = canvas.getContext('2d');
  ctx.drawImage(bitmap, 0, 0);
  const data = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
  return { width: bitmap.width, height: bitmap.height, data };
}

export class ChartoonPlayer extends EventTarget {
  // `canvas`: the HTML canvas to draw on; its CSS size is the player's, drawn at the screen's
  // pixel density.
  static async create(canvas) {
    const M = await engineModule();
    return new ChartoonPlayer(canvas, M);
  }

  constructor(canvas, M) {
    super();
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.M = M;
    this.engine = new M.Engine();
    this.loop = false;
    this._rate = 1;
    this._time = 0;         // seconds into the motion, where the clock stands
    this._playing = false;
    this._startWall = 0;    // performance.now() when play() last started the clock
    this._startTime = 0;
    this._frames = [];      // times of the frames drawn in the last second
    this._images = [];      // bitmaps of the engine's images, by index
    this._imagesFor = null; // the face they belong to
    this._raf = 0;
    this._socket = null;
    this._faceUrl = null;
    this._audio = null;
    this._soundStarting = 0;
    this.audioBlocked = false;
    this.lastError = '';
    this._resize = new ResizeObserver(() => this._fitCanvas() && this._drawNow());
    this._resize.observe(canvas);
    // Dragged to a screen of another density, the canvas is drawn again at that density.
    const watchDensity = () => matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`)
      .addEventListener('change', () => { this._drawNow(); watchDensity(); }, { once: true });
    watchDensity();
    this._fitCanvas();
  }

  // --- loading -------------------------------------------------------------------------

  // A face by URL (its pictures are fetched beside it), or {text, name} for a face made in
  // the page (pictures, if any, are looked for beside `name`, relative to the page).
  async loadFace(source) {
    const { url, bytes } = await this._read(source, 'face.ctface');
    const path = this._write(url, bytes);
    // The pictures it names, before the face is read: the engine has no decoder of its own.
    const text = new TextDecoder().decode(bytes);
    for (const src of pictureNames(text)) {
      const pictureUrl = new URL(src, url).href;
      try {
        const picture = await fetchBytes(pictureUrl);
        const picturePath = this._write(pictureUrl, picture);
        const { width, height, data } = await decodePicture(picture);
        const problem = this.M.provideImage(picturePath, width, height, data);
        if (problem) throw new Error(problem);
      } catch (e) {
        // Left out, the engine draws its placeholder and warns, as the desktop does.
        console.warn(`CharToon: ${e.message}`);
      }
    }
    const problem = this.engine.loadFace(path);
    if (problem) return this._fail(siteless(problem));
    this._faceUrl = url;
    this._images = [];
    this._time = 0;
    this._warn();
    this._drawNow();
    this.dispatchEvent(new CustomEvent('load', { detail: { what: 'face', url } }));
    return this;
  }

  // An animation (.ctanim) or a movie script (.ctmovie) by URL, or {text, name}.
  async loadMotion(source) {
    const { url, bytes } = await this._read(source, 'motion.ctanim');
    const problem = this.engine.loadMotion(this._write(url, bytes));
    if (problem) return this._fail(siteless(problem));
    this._warn();
    this.seek(0);
    this.dispatchEvent(new CustomEvent('load', { detail: { what: 'motion', url } }));
    return this;
  }

  clearMotion() {
    this.engine.clearMotion();
    this.seek(0);
  }

  // A sound played along (any the browser plays: WAV, OGG, MP3…). While it plays, the clock
  // follows it, so what is seen belongs to what is heard, as in the desktop player.
  async loadAudio(url) {
    const href = new URL(url, document.baseURI).href;
    const sound = new Audio();
    sound.preload = 'auto';
    try {
      // Held whole in the page: a browser seeks in a sound only where the server answers
      // range requests, which simple static servers (python3 -m http.server) do not.
      const bytes = await fetchBytes(href);
      sound.src = URL.createObjectURL(new Blob([bytes]));
      // Ready to play through (it is all in memory), so that the first play starts at once.
      await new Promise((resolve, reject) => {
        sound.addEventListener('canplaythrough', resolve, { once: true });
        sound.addEventListener('loadedmetadata', () => setTimeout(resolve, 3000), { once: true });
        sound.addEventListener('error', () => reject(new Error(`${href}: the browser cannot play this sound`)), { once: true });
      });
    } catch (e) {
      if (sound.src) URL.revokeObjectURL(sound.src);
      // No 'error' event: without its sound the face still plays.
      this.lastError = e.message;
      throw e;
    }
    this.clearAudio();
    this._audio = sound;
    // At the sound's end the wall clock goes on from there (a motion may be longer).
    sound.addEventListener('ended', () => { this._startTime = sound.duration; this._startWall = performance.now(); });
    if (this._playing) this._startAudio();
    this.dispatchEvent(new CustomEvent('load', { detail: { what: 'audio', url: href } }));
    return this;
  }

  clearAudio() {
    if (this._audio) {
      this._audio.pause();
      URL.revokeObjectURL(this._audio.src);
    }
    this._audio = null;
    this.audioBlocked = false;
  }

  get audio() { return this._audio || null; }

  // Browsers let a page make sound only after a click or a key: until then the motion plays
  // silently and audioBlocked is true; call this from a click to start the sound.
  enableSound() { this._startAudio(); }

  _startAudio() {
    const sound = this._audio;
    if (!sound || !this._playing) return;
    const t = this.time;
    if (this._rate === 0 || !(t < sound.duration)) { sound.pause(); return; }
    sound.playbackRate = this._rate;
    if (Math.abs(sound.currentTime - t) > 0.05) sound.currentTime = t;
    this._lastHeard = sound.currentTime;
    if (sound.paused) {
      // Until it is heard, the picture waits for it.
      this._soundStarting = performance.now();
      sound.onplaying = () => {
        if (!this._soundStarting) return;
        this._soundStarting = 0;
        this._startTime = sound.currentTime;
        this._startWall = performance.now();
      };
    }
    sound.play().then(() => { this.audioBlocked = false; }, () => {
      this._soundStarting = 0;
      this.audioBlocked = true;
      this.dispatchEvent(new Event('audioblocked'));
    });
  }

  // --- the clock -------------------------------------------------------------------------

  // The motion's length, or the sound's when that is longer (as `chartoon render` makes it).
  get duration() {
    const sound = this._audio && Number.isFinite(this._audio.duration) ? this._audio.duration : 0;
    return Math.max(this.engine.duration(), sound);
  }

  // Seconds of motion per second of wall time: 1 normal, 0.5 slow, 0 frozen; never backwards.
  get rate() { return this._rate; }
  set rate(r) {
    r = Number(r);
    if (!Number.isFinite(r) || r < 0) throw new RangeError(`rate is 0 or more (1 plays at normal speed), not ${r}`);
    // The clock goes on from where it is now, at the new rate.
    this._time = this.time;
    this._startWall = performance.now();
    this._startTime = this._time;
    this._rate = r;
    this._startAudio();
  }
  get playing() { return this._playing; }
  get time() { return this._playing ? this._clock() : this._time; }

  play() {
    if (this._playing) return;
    if (!this.loop && this.duration > 0 && this._time >= this.duration) this._time = 0;
    this._playing = true;
    this._startWall = performance.now();
    this._startTime = this._time;
    this._startAudio();
    this._schedule();
    this.dispatchEvent(new Event('play'));
  }

  pause() {
    if (!this._playing) return;
    this._time = this._clock();
    this._playing = false;
    this._soundStarting = 0;
    if (this._audio) this._audio.pause();
    cancelAnimationFrame(this._raf);
    this._drawNow();
    this.dispatchEvent(new Event('pause'));
  }

  // Jumps to t seconds (clamped to the motion) and draws that frame at once.
  seek(t) {
    const d = this.duration;
    t = Number(t);
    if (!Number.isFinite(t)) throw new TypeError('seek() takes a time in seconds');
    this._time = Math.max(0, d > 0 ? Math.min(t, d) : 0);
    this._startWall = performance.now();
    this._startTime = this._time;
    if (this._audio) {
      if (this._time < this._audio.duration) this._audio.currentTime = this._time;
      this._startAudio();
    }
    this._drawNow();
  }

  // Frames drawn in the last second.
  get fps() {
    const now = performance.now();
    while (this._frames.length && now - this._frames[0] > 1000) this._frames.shift();
    return this._frames.length;
  }

  _clock() {
    const d = this.duration;
    if (d <= 0) return 0; // nothing to play through: a face held, set or live
    const now = performance.now();
    // Waiting for the sound to start (after play, a seek or a loop): the picture holds, so
    // that the first syllable is seen with its sound. At most a second.
    if (this._soundStarting) {
      if (now - this._soundStarting < 1000) {
        this._startWall = now;
        return this._startTime;
      }
      this._soundStarting = 0;
    }
    let t = this._startTime + ((now - this._startWall) / 1000) * this._rate;
    if (t > d) {
      t = this.loop ? t % d : d;
      // Counted from the start again, so that the sound's time compares with it.
      this._startTime = t;
      this._startWall = now;
    }
    // The sound keeps the time while it really plays (its time moves). Stalled — seeking,
    // waiting for data — it stands still and the wall clock goes on; a sound left behind that
    // way is moved to the picture (in _schedule), never the picture back to it.
    const sound = this._audio;
    if (sound && this._playing && !sound.paused && !sound.ended && !sound.seeking && !this.audioBlocked) {
      const heard = sound.currentTime;
      if (heard !== this._lastHeard) {
        this._lastHeard = heard;
        if (Math.abs(heard - t) < 0.2) {
          t = heard;
          this._startTime = heard;
          this._startWall = now;
        } else if (t < sound.duration) {
          this._resyncSound = true;
        }
      }
    }
    return t;
  }

  _schedule() {
    this._raf = requestAnimationFrame(() => {
      if (!this._playing) return;
      const t = this._clock();
      // Looped back to the start: the sound starts again with the motion.
      const wrapped = t < this._time - 1e-6;
      this._time = t;
      if (wrapped) this._startAudio();
      if (this._resyncSound && this._audio) {
        this._resyncSound = false;
        this._audio.currentTime = t;
      }
      this._drawNow();
      const d = this.duration;
      if (!this.loop && d > 0 && t >= d && !this._socket) {
        this._playing = false;
        this.dispatchEvent(new Event('ended'));
        return;
      }
      this._schedule();
    });
  }

  // --- parameters ------------------------------------------------------------------------

  // The face's parameters: [{id, min, max, neutral}].
  get parameters() {
    const out = [];
    for (let i = 0; i < this.engine.parameterCount(); ++i)
      out.push({ id: this.engine.parameterId(i), min: this.engine.parameterMin(i), max: this.engine.parameterMax(i),
                 neutral: this.engine.parameterNeutral(i) });
    return out;
  }

  // Holds a parameter at a value, over the animation and live data, until unset().
  set(id, value) {
    const v = typeof value === 'number' ? value : typeof value === 'string' && value.trim() !== '' ? Number(value) : NaN;
    if (!Number.isFinite(v)) throw new TypeError(`set('${id}', …) takes a number, not ${typeof value === 'number' ? value : JSON.stringify(value)}`);
    const problem = this.engine.set(String(id), v);
    if (problem) throw new Error(problem);
    const p = this.parameters.find((x) => x.id === String(id));
    if (v < p.min || v > p.max) console.warn(`CharToon: ${id} = ${v} is outside its range, ${p.min} to ${p.max}: it is drawn at the nearest end`);
    if (!this._playing) this._drawNow();
  }

  unset(id) {
    if (id === undefined) this.engine.unsetAll();
    else this.engine.unset(String(id));
    if (!this._playing) this._drawNow();
  }

  // The value the last frame drew (clamped to its range); NaN for an id the face does not have.
  value(id) { return this.engine.value(String(id)); }

  // --- live ------------------------------------------------------------------------------

  // Plays what a desktop sends: the ascii protocol (docs/live-protocol.md) over a WebSocket,
  // as `chartoon play … --serve-ws PORT` serves it. Resolves once connected. With
  // {reconnect: true} a stream that ends or is not there yet is waited for, tried again every
  // two seconds, and the face holds its last values meanwhile.
  connect(url, { reconnect = false } = {}) {
    if (!/^wss?:\/\/[^/\s]+/.test(String(url))) {
      const e = new Error(`${url}: not a WebSocket address (ws://HOST:PORT/, as \`chartoon play … --serve-ws PORT\` prints it)`);
      this._fail(e.message, false);
      return Promise.reject(e);
    }
    this.disconnect();
    this.engine.liveStart();
    this.live = { url, frames: 0, refused: 0, lastProblem: '', open: false, waiting: false };
    this._liveWanted = true;
    return new Promise((resolve, reject) => this._open(url, reconnect, resolve, reject));
  }

  _open(url, reconnect, resolve, reject) {
    const socket = new WebSocket(url);
    this._socket = socket;
    const retry = () => {
      if (!this._liveWanted || this._socket !== socket) return;
      this.live.waiting = true;
      setTimeout(() => { if (this._liveWanted && this._socket === socket) this._open(url, reconnect, resolve, reject); }, 2000);
    };
    socket.onopen = () => {
      this.live.open = true;
      this.live.waiting = false;
      if (!this._playing) this.play();
      this.dispatchEvent(new Event('connect'));
      if (resolve) resolve(this);
      resolve = reject = null;
    };
    socket.onmessage = (m) => {
      if (typeof m.data !== 'string') return;
      const r = this.engine.liveReceive(m.data);
      this.live.frames = this.engine.liveFrames();
      this.live.refused = this.engine.liveRefused();
      if (r >= 2) this.live.lastProblem = this.engine.lastProblem();
    };
    socket.onerror = () => {
      if (this.live.open || reconnect || !reject) return;
      const e = new Error(`${url}: cannot connect (is \`chartoon play … --serve-ws\` running?)`);
      this._fail(e.message, false);
      reject(e);
      resolve = reject = null;
    };
    socket.onclose = () => {
      const was = this.live.open;
      this.live.open = false;
      if (was) this.dispatchEvent(new Event('disconnect'));
      if (reconnect) retry();
      else if (this._socket === socket) this._socket = null;
    };
  }

  disconnect() {
    this._liveWanted = false;
    if (this.live) Object.assign(this.live, { open: false, waiting: false });
    if (this._socket) {
      const s = this._socket;
      this._socket = null;
      s.close();
    }
    this.engine.liveStop();
  }

  // --- drawing ---------------------------------------------------------------------------

  // The canvas's pixels follow its CSS size times the screen's density: crisp on high-DPI
  // screens. Returns whether they changed.
  _fitCanvas() {
    const ratio = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.canvas.clientWidth * ratio));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * ratio));
    if (this.canvas.clientWidth === 0 || (this.canvas.width === w && this.canvas.height === h)) return false;
    this.canvas.width = w;
    this.canvas.height = h;
    return true;
  }

  _drawNow() {
    if (!this.engine.hasFace()) return;
    this._fitCanvas();
    this.engine.draw(this.time, this.canvas.width, this.canvas.height);
    // Bitmaps of the frame's pictures, made once per face.
    const n = this.engine.imageCount();
    for (let i = this._images.length; i < n; ++i) {
      const w = this.engine.imageWidth(i), h = this.engine.imageHeight(i);
      const c = new OffscreenCanvas(w, h);
      c.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(this.engine.imageRgba(i)), w, h), 0, 0);
      this._images.push(c);
    }
    replay(this.ctx, this.engine.commandList(), this._images);
    this._frames.push(performance.now());
    if (this._frames.length > 600) this._frames.splice(0, this._frames.length - 600);
  }

  // --- files -----------------------------------------------------------------------------

  // The file's URL and bytes; a file that cannot be fetched fails as the engine's errors do.
  async _read(source, defaultName) {
    if (typeof source === 'string' || source instanceof URL) {
      const url = new URL(source, document.baseURI).href;
      try {
        return { url, bytes: await fetchBytes(url) };
      } catch (e) {
        return this._fail(e.message);
      }
    }
    if (source && typeof source.text === 'string') {
      const url = new URL(source.name || defaultName, document.baseURI).href;
      return { url, bytes: new TextEncoder().encode(source.text) };
    }
    throw new TypeError('give a URL, or {text, name}');
  }

  _write(url, bytes) {
    const { FS } = this.M;
    const u = new URL(url);
    const folder = SITE + '/' + u.host.replace(/[^A-Za-z0-9._-]/g, '_');
    ORIGINS.set(folder, u.origin);
    const path = folder + decodeURIComponent(u.pathname);
    mkdirs(FS, path.slice(0, path.lastIndexOf('/')));
    FS.writeFile(path, bytes);
    return path;
  }

  _warn() {
    const w = this.engine.warnings();
    if (w) for (const line of w.trim().split('\n')) console.warn(`CharToon: ${siteless(line)}`);
  }

  _fail(message, doThrow = true) {
    this.lastError = message;
    this.dispatchEvent(new CustomEvent('error', { detail: { message } }));
    if (doThrow) throw new Error(message);
  }
}

// The module's folder names are the player's business: messages name files by their URL.
function siteless(message) {
  for (const [folder, origin] of ORIGINS) message = message.split(folder + '/').join(origin + '/');
  return message;
}
// The pictures a face names (each `src` of its image components), before the engine reads it.
function pictureNames(text) {
  const names = new Set();
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  if (doc.getElementsByTagName('parsererror').length) return names; // the engine says what is wrong
  for (const el of doc.querySelectorAll('[src]')) names.add(el.getAttribute('src'));
  return names;
}


// <chartoon-player face="…" animation="…" autoplay loop controls live="ws://…">: a canvas that
// fills the element, an optional bar of controls, and any error written where the face would
// be. The player's events are dispatched on the element too; `ready` once it first plays.
const FORWARDED = ['load', 'play', 'pause', 'ended', 'connect', 'disconnect'];

class ChartoonPlayerElement extends HTMLElement {
  static get observedAttributes() { return ['face', 'animation', 'audio', 'live', 'loop']; }

  connectedCallback() {
    if (this._built) return;
    this._built = true;
    // An unknown element is inline; a stylesheet's own display is kept.
    if (getComputedStyle(this).display === 'inline') this.style.display = 'block';
    this.innerHTML = '';
    this.canvasElement = document.createElement('canvas');
    this.canvasElement.style.cssText = 'display:block;width:100%;height:100%';
    this.stage = document.createElement('div');
    this.stage.style.cssText = 'position:relative;width:100%;height:' + (this.hasAttribute('controls') ? 'calc(100% - 2.2em)' : '100%');
    this.errorBox = document.createElement('pre');
    this.errorBox.className = 'chartoon-error';
    this.errorBox.setAttribute('role', 'alert');
    this.errorBox.style.cssText = 'display:none;position:absolute;inset:0;margin:0;padding:1em;overflow:auto;white-space:pre-wrap;' +
      'overflow-wrap:anywhere;font:14px/1.4 sans-serif;background:#fff4f4;color:#8a1010;border:2px solid #d33';
    this.stage.append(this.canvasElement, this.errorBox);
    this.append(this.stage);
    if (this.hasAttribute('controls')) this._buildControls();
    this.dataset.state = 'loading';
    this.ready = this._start();
  }

  async _start() {
    try {
      this.player = await ChartoonPlayer.create(this.canvasElement);
      this.player.loop = this.hasAttribute('loop');
      this.player.addEventListener('error', (e) => this._showError(e.detail.message));
      // Whatever loads well takes an error's place.
      this.player.addEventListener('load', () => this._clearError());
      for (const type of FORWARDED) this.player.addEventListener(type, (e) => this.dispatchEvent(new CustomEvent(type, { detail: e.detail })));
      const face = this.getAttribute('face');
      if (!face) throw new Error('<chartoon-player> needs a face="…" attribute');
      await this.player.loadFace(face);
      // Live, the stream plays instead of the animation and its sound; the page waits for its
      // performer, and for them again after a break.
      const live = this.getAttribute('live');
      if (!live) await this._loadMotionAndSound();
      if (live) this.player.connect(live, { reconnect: true }).catch((e) => this._showError(e.message, 'live'));
      if (this.hasAttribute('autoplay') || live) this.player.play();
      this.dataset.state = 'ready';
      this.dispatchEvent(new Event('ready'));
    } catch (e) {
      this._showError(e.message);
      this.dispatchEvent(new CustomEvent('error', { detail: { message: e.message } }));
    }
    return this.player;
  }

  attributeChangedCallback(name, before, after) {
    if (!this.player || before === after) return;
    const shown = (from) => (e) => this._showError(e.message, from);
    // An attribute taken away takes its error with it.
    if (after === null && this._errorFrom === name) this._clearError();
    const live = this.getAttribute('live');
    if (name === 'loop') this.player.loop = after !== null;
    // A face that replaces a broken one also gets the animation the broken one never reached.
    else if (name === 'face' && after) this.player.loadFace(after).then(() => !live && this._loadMotionAndSound()).then(() => {
      if ((this.hasAttribute('autoplay') || live) && !this.player.playing) this.player.play();
    }).catch(shown('face'));
    else if (name === 'animation' && after && !live) this.player.loadMotion(after).then(() => { this._motionLoaded = after; }).catch(shown('animation'));
    else if (name === 'animation' && !after) { this.player.clearMotion(); this._motionLoaded = null; }
    else if (name === 'audio' && after && !live) this.player.loadAudio(after).then(() => { this._audioLoaded = after; }, (e) => console.warn(`CharToon: ${e.message}`));
    else if (name === 'audio' && !after) { this.player.clearAudio(); this._audioLoaded = null; }
    else if (name === 'live' && after) {
      this.player.clearAudio();
      this._audioLoaded = null;
      this.player.connect(after, { reconnect: true }).catch(shown('live'));
    } else if (name === 'live') {
      // Back from live: the animation and its sound again.
      this.player.disconnect();
      this._loadMotionAndSound().catch(shown('animation'));
    }
  }

  // The attributes as properties: el.face = 'x.ctface', el.loop = true, …
  get face() { return this.getAttribute('face'); }
  set face(v) { this.setAttribute('face', v); }
  get animation() { return this.getAttribute('animation'); }
  set animation(v) { v == null ? this.removeAttribute('animation') : this.setAttribute('animation', v); }
  get audio() { return this.getAttribute('audio'); }
  set audio(v) { v == null ? this.removeAttribute('audio') : this.setAttribute('audio', v); }
  get live() { return this.getAttribute('live'); }
  set live(v) { v == null ? this.removeAttribute('live') : this.setAttribute('live', v); }
  get loop() { return this.hasAttribute('loop'); }
  set loop(v) { this.toggleAttribute('loop', !!v); }

  async _loadMotionOnce() {
    const motion = this.getAttribute('animation');
    if (!motion || this._motionLoaded === motion) return;
    try {
      await this.player.loadMotion(motion);
    } catch (e) {
      this._errorFrom = 'animation';
      throw e;
    }
    this._motionLoaded = motion;
  }

  async _loadMotionAndSound() {
    await this._loadMotionOnce();
    // A sound that cannot be played is warned about; the face plays silently.
    const audio = this.getAttribute('audio');
    if (audio && this._audioLoaded !== audio)
      await this.player.loadAudio(audio).then(() => { this._audioLoaded = audio; }, (e) => console.warn(`CharToon: ${e.message}`));
  }

  _showError(message, from = this._errorFrom || 'face') {
    this._errorFrom = from;
    this.errorBox.textContent = 'CharToon could not play this.\n\n' + message;
    this.errorBox.style.display = 'block';
    if (this.controlBar) this.controlBar.style.visibility = 'hidden';
    this.dataset.state = 'error';
  }

  _clearError() {
    this._errorFrom = null;
    if (this.dataset.state !== 'error') return;
    this.errorBox.style.display = 'none';
    if (this.controlBar) this.controlBar.style.visibility = '';
    this.dataset.state = 'ready';
  }

  _buildControls() {
    const bar = document.createElement('div');
    bar.className = 'chartoon-controls';
    bar.style.cssText = 'display:flex;gap:.5em;align-items:center;height:2.2em;font:13px sans-serif;white-space:nowrap;overflow:hidden';
    this.controlBar = bar;
    const button = document.createElement('button');
    button.textContent = '▶';
    button.title = 'Play / pause (space)';
    const slider = document.createElement('input');
    slider.type = 'range';
    slider.min = 0;
    slider.step = 0.01;
    slider.style.cssText = 'flex:1;min-width:3em';
    slider.setAttribute('aria-label', 'time');
    const clock = document.createElement('span');
    clock.style.cssText = 'font-variant-numeric:tabular-nums;overflow:hidden;text-overflow:ellipsis';
    const fps = document.createElement('span');
    fps.style.cssText = 'color:#777;text-align:right';
    // Shown while the browser holds the sound back until a click.
    const sound = document.createElement('button');
    sound.textContent = 'Sound';
    sound.title = 'The browser waits for a click before it plays sound';
    sound.style.display = 'none';
    sound.onclick = () => this.player && this.player.enableSound();
    bar.append(button, slider, clock, fps, sound);
    this.append(bar);
    const toggle = () => { if (!this.player) return; this.player.playing ? this.player.pause() : this.player.play(); };
    button.onclick = toggle;
    this.tabIndex = 0;
    this.addEventListener('keydown', (e) => { if (e.key === ' ' && e.target !== button) { e.preventDefault(); toggle(); } });
    // While the thumb is held it is the user's; otherwise it follows the clock (focused or not).
    let dragging = false;
    slider.addEventListener('pointerdown', () => { dragging = true; });
    window.addEventListener('pointerup', () => { dragging = false; });
    slider.oninput = () => this.player && this.player.seek(Number(slider.value));
    const tick = () => {
      if (this.player) {
        const d = this.player.duration;
        const live = this.player.live && this.player._liveWanted ? this.player.live : null;
        slider.max = d;
        slider.disabled = !(d > 0) || !!live;
        if (!dragging) slider.value = this.player.time;
        button.textContent = this.player.playing ? '❚❚' : '▶';
        if (live) clock.textContent = live.open ? `live: ${live.frames} frames` : `waiting for ${live.url}`;
        else clock.textContent = d > 0 ? `${this.player.time.toFixed(2)} / ${d.toFixed(2)} s` : '';
        fps.textContent = this.player.playing ? `${this.player.fps} fps` : '';
        sound.style.display = this.player.audioBlocked ? '' : 'none';
      }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }
}

if (typeof customElements !== 'undefined' && !customElements.get('chartoon-player'))
  customElements.define('chartoon-player', ChartoonPlayerElement);
