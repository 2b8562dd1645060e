// The CharToon web player: a face and its motion posed by the SDK compiled to WebAssembly
// (chartoon-engine.mjs) and drawn on a canvas. Two ways to use it (docs/web.md):
//
//   import { ChartoonPlayer } from './chartoon-player.js';
//   const player = await ChartoonPlayer.create(canvas);
//   await player.loadFace('face/default.ctface');
//   await player.loadMotion('default.ctanim');
//   player.play();  player.set('mouth.smile', 0.8);  player.goToAndStop(30, true);
//
//   <chartoon-player face="face/default.ctface" animation="default.ctanim" autoplay loop controls>
//
// Only text is fetched: the face, its pictures and the animation or movie script. Everything
// is posed by the same C++ as the desktop's; this file fetches, times and replays.

import { replay } from './canvas-replay.js';

// Files live in the module's file system under this folder, at their URL's path, so that a
// face's relative picture names resolve there as they do beside the file on a desktop.
const SITE = '/site';
// Each site's folder there, and the origin it stands for: messages name files by their URL.
const ORIGINS = new Map();
// Marks an error the player has already dispatched as an 'error' event, so that the element
// does not tell its listeners twice.
const REPORTED = Symbol('chartoon.reported');
// An animation has no frames of its own: it is sampled as `chartoon render` samples it.
const DEFAULT_FRAME_RATE = 25;

// A player forgotten without destroy() (its element taken out of the page and dropped) gives
// its engine's memory back when it is collected: the module's heap is not the page's to free.
const finalizer = typeof FinalizationRegistry === 'function'
  ? new FinalizationRegistry((engine) => { try { engine.delete(); } catch (e) { /* already freed */ } })
  : null;

let modulePromise = null;
function engineModule() {
  if (!modulePromise) {
    modulePromise = loadEngine();
    // Not kept when it fails: a later player tries again (the server may have been down).
    modulePromise.catch(() => { modulePromise = null; });
  }
  return modulePromise;
}

async function loadEngine() {
  const scriptUrl = new URL('./chartoon-engine.mjs', import.meta.url).href;
  const wasmUrl = new URL('./chartoon-engine.wasm', import.meta.url).href;
  let create;
  try {
    // Imported when the first player is made, so that a page whose engine is missing still
    // defines the element and shows what is wrong in its place.
    ({ default: create } = await import('./chartoon-engine.mjs'));
  } catch (e) {
    throw new Error(`${scriptUrl}: the engine cannot be loaded (${e.message})`);
  }
  // Instantiated here, not by emscripten's loader: its failures ("both async and sync fetching
  // of the wasm failed") name no file, and on some of them its promise never settles.
  let failed;
  const failure = new Promise((resolve, reject) => { failed = reject; });
  const ready = create({
    instantiateWasm(imports, receive) {
      instantiateWasm(wasmUrl, imports).then(({ instance, module }) => receive(instance, module), failed);
      return {};
    },
  });
  return Promise.race([ready, failure]);
}

async function instantiateWasm(url, imports) {
  let response;
  try {
    response = await fetch(url, { credentials: 'same-origin' });
  } catch (e) {
    throw new Error(`${url}: cannot be fetched (${e.message})`);
  }
  if (!response.ok) throw new Error(`${url}: the server answered ${response.status} ${response.statusText}`);
  try {
    // Compiled as it arrives where the server says what it is; a server that does not
    // (python3 -m http.server on some systems) still works, read whole first.
    if (typeof WebAssembly.instantiateStreaming === 'function' && /^application\/wasm\b/i.test(response.headers.get('Content-Type') || ''))
      return await WebAssembly.instantiateStreaming(response, imports);
    return await WebAssembly.instantiate(await response.arrayBuffer(), imports);
  } catch (e) {
    throw new Error(`${url}: not this player's WebAssembly engine (${e.message})`);
  }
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

function describe(value) {
  if (typeof value === 'string') return JSON.stringify(value);
  if (Array.isArray(value)) return `[${value.map(describe).join(', ')}]`;
  if (typeof value === 'number' || typeof value === 'boolean' || value == null) return String(value);
  return `a${/^[aeiou]/.test(typeof value) ? 'n' : ''} ${typeof value}`;
}

export class ChartoonPlayer extends EventTarget {
  // `canvas`: the HTML canvas to draw on; its CSS size is the player's, drawn at the screen's
  // pixel density. {pauseWhenHidden: false} keeps it playing out of view and in hidden tabs.
  static async create(canvas, options = {}) {
    if (!canvas || typeof canvas.getContext !== 'function' || !('clientWidth' in canvas))
      throw new TypeError('ChartoonPlayer.create() takes a <canvas> element');
    const M = await engineModule();
    return new ChartoonPlayer(canvas, M, options);
  }

  constructor(canvas, M, { pauseWhenHidden = true } = {}) {
    super();
    this.canvas = canvas;
    this._ctx = canvas.getContext('2d');
    this._M = M;
    this.engine = new M.Engine();
    if (finalizer) finalizer.register(this, this.engine, this);
    this._loop = false;
    this._rate = 1;
    this._direction = 1;
    this._frameRate = DEFAULT_FRAME_RATE;
    this._time = 0;         // seconds into the motion, where the clock stands
    this._playing = false;
    this._startWall = 0;    // performance.now() when the clock last started from _startTime
    this._startTime = 0;
    this._segment = null;   // {lo, hi, dir} in seconds: what playSegments() plays; null: the whole motion
    this._queue = [];       // the segments after it (null in it: the whole motion again)
    this._loops = 0;
    // Why it is not drawing though it may be playing: 'offscreen', 'hidden' (the tab), 'detached'.
    this._holds = new Set();
    // Whether the holds also stop the clock (and the sound). Out of view or in a hidden tab
    // while its sound plays, only the drawing stops: the clock and the sound go on.
    this._clockHeld = false;
    this._unseenTimer = 0;  // while held but running: the clock moved on without frames
    this._params = null;    // the face's parameters, read once per face
    this._stale = false;    // something changed while held: drawn when it is seen again
    this._version = 0;      // counts what changes the picture besides the time and the size
    this._drawnKey = '';    // what the canvas shows: a frame already there is not drawn again
    this._held = new Map(); // the values set(), to tell a change from the same value again
    this._frames = [];      // times of the frames drawn in the last second
    this._images = [];      // bitmaps of the engine's images, by index
    this._raf = 0;
    this._socket = null;
    this._retry = 0;
    this._liveWanted = false;
    this._liveDirty = false;
    this._liveStarted = false;
    this._faceUrl = null;
    this._faceName = '';
    this._markers = [];
    this._audio = null;
    this._soundStarting = 0;
    this._destroyed = false;
    this._attached = false;
    this._density = null;
    this.audioBlocked = false;
    this.lastError = '';
    this.live = null;
    this._resize = new ResizeObserver(() => { if (this._fitCanvas()) this._drawNow(); });
    this._resize.observe(canvas);
    // A canvas whose pixels the browser dropped (memory pressure, a GPU reset) is drawn again.
    this._onRestored = () => { this._drawnKey = ''; this._drawNow(); };
    canvas.addEventListener('contextrestored', this._onRestored);
    this._pauseWhenHidden = !!pauseWhenHidden;
    if (this._pauseWhenHidden) {
      this._view = new IntersectionObserver((entries) => this._hold('offscreen', !entries[entries.length - 1].isIntersecting));
      this._view.observe(canvas);
    }
    this._onVisibility = () => this._hold('hidden', document.visibilityState === 'hidden');
    this._setDetached(false);
    this._fitCanvas();
  }

  // --- loading -------------------------------------------------------------------------

  // A face by URL (its pictures are fetched beside it), or {text, name} for a face made in
  // the page (pictures, if any, are looked for beside `name`, relative to the page).
  async loadFace(source) {
    this._alive();
    const { url, bytes } = await this._read(source, 'face.ctface');
    const path = this._write(url, bytes);
    // The pictures it names, before the face is read: the engine has no decoder of its own.
    const { pictures, name } = readFace(new TextDecoder().decode(bytes));
    for (const src of pictures) {
      const pictureUrl = new URL(src, url).href;
      try {
        const picture = await fetchBytes(pictureUrl);
        const picturePath = this._write(pictureUrl, picture);
        const { width, height, data } = await decodePicture(picture);
        const problem = this._M.provideImage(picturePath, width, height, data);
        if (problem) throw new Error(problem);
      } catch (e) {
        if (this._destroyed) break;
        // Left out, the engine draws its placeholder and warns, as the desktop does.
        this._warning(e.message);
      }
    }
    this._alive();
    const problem = this.engine.loadFace(path);
    if (problem) return this._fail(siteless(problem));
    this._faceUrl = url;
    this._faceName = name;
    this._images = [];
    this._params = null;
    this._held.clear(); // the engine lets go of what was set for the face before
    this._version++;
    this._time = 0;
    this._startTime = 0;
    this._startWall = performance.now();
    this._warnEngine();
    this._drawNow();
    this._emit('load', { what: 'face', url });
    this._schedule();
    return this;
  }

  // An animation (.ctanim) or a movie script (.ctmovie) by URL, or {text, name}.
  async loadMotion(source) {
    this._alive();
    const { url, bytes } = await this._read(source, 'motion.ctanim');
    this._alive();
    const problem = this.engine.loadMotion(this._write(url, bytes));
    if (problem) return this._fail(siteless(problem));
    this._markers = labelMarkers(new TextDecoder().decode(bytes));
    this._version++;
    this._warnEngine();
    this.seek(0);
    this._emit('load', { what: 'motion', url });
    return this;
  }

  clearMotion() {
    this._alive();
    this.engine.clearMotion();
    this._markers = [];
    this._version++;
    this.seek(0);
  }

  // A sound played along (any the browser plays: WAV, OGG, MP3…). While it plays, the clock
  // follows it, so what is seen belongs to what is heard, as in the desktop player.
  async loadAudio(url) {
    this._alive();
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
      this._alive();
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
    this._emit('load', { what: 'audio', url: href });
    return this;
  }

  clearAudio() {
    this._alive();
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
  enableSound() {
    this._alive();
    this._startAudio();
  }

  _startAudio() {
    const sound = this._audio;
    if (!sound || !this._playing || this._clockHeld) return;
    const t = this.time;
    // A sound plays forwards only: backwards, the motion goes on the wall clock, silent.
    if (this._rate === 0 || this._span().dir < 0 || !(t < sound.duration)) { sound.pause(); return; }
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
    sound.play().then(() => { this.audioBlocked = false; this._notify(); }, () => {
      this._soundStarting = 0;
      if (this._destroyed || this._audio !== sound) return;
      this.audioBlocked = true;
      this._emit('audioblocked');
      this._notify();
    });
  }

  // --- the clock -------------------------------------------------------------------------

  // The motion's length, or the sound's when that is longer (as `chartoon render` makes it).
  get duration() {
    if (this._destroyed) return 0;
    const sound = this._audio && Number.isFinite(this._audio.duration) ? this._audio.duration : 0;
    return Math.max(this.engine.duration(), sound);
  }

  // Seconds of motion per second of wall time: 1 normal, 0.5 slow, 0 frozen; backwards is
  // setDirection(-1), not a negative rate.
  get rate() { return this._rate; }
  set rate(r) {
    this._alive();
    r = Number(r);
    if (!Number.isFinite(r) || r < 0) throw new RangeError(`rate is 0 or more (1 plays at normal speed), not ${r}; setDirection(-1) plays backwards`);
    // The clock goes on from where it is now, at the new rate.
    this._anchor(this.time);
    this._rate = r;
    this._startAudio();
    this._schedule();
  }
  setSpeed(speed) { this.rate = speed; }

  // 1 forwards, -1 backwards (lottie-web's setDirection). Segments given backwards
  // ([50, 10]) play backwards, and backwards again under -1 they play forwards.
  get direction() { return this._direction; }
  setDirection(direction) {
    this._alive();
    if (direction !== 1 && direction !== -1) throw new RangeError(`setDirection() takes 1 (forwards) or -1 (backwards), not ${describe(direction)}`);
    if (direction === this._direction) return;
    this._anchor(this.time);
    this._direction = direction;
    this._startAudio();
    this._schedule();
  }

  get loop() { return this._loop; }
  set loop(v) {
    this._alive();
    this._loop = !!v;
    this._schedule();
  }

  get playing() { return this._playing; }
  get isPaused() { return !this._playing; }
  // Playing, but not drawing because it cannot be seen: out of view, in a hidden tab or out
  // of the page. Its clock waits (see _hold: not while its sound plays and it is only out of
  // view); it goes on when it is seen again.
  get suspended() { return this._holds.size > 0; }
  get time() { return this._playing && !this._clockHeld ? this._fold(this._clock()) : this._time; }

  // Frames: a movie script's own, else the rate an animation is sampled at (25 unless set).
  get frameRate() { return (!this._destroyed && this.engine.motionFps()) || this._frameRate; }
  set frameRate(fps) {
    this._alive();
    fps = Number(fps);
    if (!Number.isFinite(fps) || fps <= 0) throw new RangeError(`frameRate is a number of frames a second above 0, not ${fps}`);
    this._frameRate = fps;
  }
  get totalFrames() { return frameCount(this.duration * this.frameRate); }
  get currentFrame() { return framePosition(this.time * this.frameRate); }
  getDuration(inFrames = false) {
    this._alive();
    return inFrames ? this.totalFrames : this.duration;
  }

  play() {
    this._alive();
    if (this._playing) return;
    // At the end it is going to, play starts the pass again from the other end (backwards:
    // from the end), looping or not: a loop is complete only once it has been played.
    const { lo, hi, dir } = this._span();
    if (!this._queue.length && this.duration > 0) {
      if (dir > 0 && this._time >= hi) this._time = lo;
      else if (dir < 0 && this._time <= lo) this._time = hi;
    }
    this._playing = true;
    this._anchor(this._time);
    this._startAudio();
    this._schedule();
    this._emit('play');
    this._notify();
  }

  pause() {
    this._alive();
    if (!this._playing) return;
    this._halt();
    this._drawNow();
    this._emit('pause');
    this._notify();
  }

  // Paused at the start, the segments let go (lottie-web's stop).
  stop() {
    this._alive();
    const was = this._playing;
    this._halt();
    this._segment = null;
    this._queue = [];
    this._loops = 0;
    this._seekTo(0);
    if (was) this._emit('pause');
    this._notify();
  }

  // Jumps to t seconds (clamped to the motion) and draws that frame at once. Segments are let
  // go: the whole motion plays on from there.
  seek(t) {
    this._alive();
    t = Number(t);
    if (!Number.isFinite(t)) throw new TypeError('seek() takes a time in seconds');
    this._segment = null;
    this._queue = [];
    this._seekTo(t);
  }

  // lottie-web's: `value` in frames when isFrame, else in milliseconds; or a marker's name.
  goToAndStop(value, isFrame = false) {
    this._alive();
    const t = this._timeOf(value, isFrame, 'goToAndStop');
    const was = this._playing;
    this._halt();
    this.seek(t);
    if (was) this._emit('pause');
    this._notify();
  }

  goToAndPlay(value, isFrame = false) {
    this._alive();
    // A marker with a length plays as a segment, as lottie-web plays one.
    if (typeof value === 'string' && !numeric(value)) {
      const m = this._marker(value, 'goToAndPlay');
      if (m.duration > 0) {
        const fps = this.frameRate;
        this.playSegments([framePosition(m.time * fps), framePosition((m.time + m.duration) * fps)], true);
        return;
      }
    }
    this.seek(this._timeOf(value, isFrame, 'goToAndPlay'));
    this.play();
  }

  // Plays [first, last] frames (backwards when last < first), or a list of them one after
  // the other. With `force` at once; without, once the segment or pass under way ends.
  playSegments(segments, force = false) {
    this._alive();
    const list = Array.isArray(segments) && segments.length && segments.every(Array.isArray) ? segments : [segments];
    const fps = this.frameRate;
    const spans = list.map((s) => {
      if (!Array.isArray(s) || s.length !== 2 || !s.every((f) => typeof f === 'number' && Number.isFinite(f)))
        throw new TypeError(`playSegments() takes [first, last] in frames, or a list of them ([[0, 25], [50, 75]]), not ${describe(s)}`);
      const [a, b] = s;
      return { lo: Math.max(0, Math.min(a, b) / fps), hi: Math.max(0, Math.max(a, b) / fps), dir: b >= a ? 1 : -1 };
    });
    if (force) {
      this._queue = spans.slice(1);
      this._startSegment(spans[0]);
      this._drawNow();
    } else {
      this._queue.push(...spans);
    }
    this.play();
    this._schedule();
  }

  // Back to the whole motion: at once (from its start) with `force`, else after the segment.
  resetSegments(force = false) {
    this._alive();
    if (force) {
      this._queue = [];
      this._startSegment(null);
      this._drawNow();
      this._schedule();
    } else {
      this._queue = [null];
    }
  }

  // The label tracks of the animation: [{name, time, duration, track}], in seconds, in time
  // order (a movie script has none).
  get markers() { return this._markers.map((m) => ({ ...m })); }

  // Frames drawn in the last second.
  get fps() {
    if (this._destroyed) return 0;
    const now = performance.now();
    while (this._frames.length && now - this._frames[0] > 1000) this._frames.shift();
    return this._frames.length;
  }

  _timeOf(value, isFrame, what) {
    // As lottie-web: a string that is a number is that number ('12' with isFrame is frame 12).
    if (typeof value === 'string') {
      if (!numeric(value)) return this._marker(value, what).time;
      value = Number(value);
    }
    if (typeof value !== 'number' || !Number.isFinite(value))
      throw new TypeError(`${what}() takes a number (frames, or milliseconds) or a marker's name, not ${describe(value)}`);
    return isFrame ? value / this.frameRate : value / 1000;
  }

  _marker(name, what) {
    const m = this._markers.find((x) => x.name === name);
    if (!m) {
      const names = [...new Set(this._markers.map((x) => x.name).filter(Boolean))];
      throw new RangeError(`${what}(): no marker "${name}" (${names.length ? 'the animation has ' + names.map((n) => `"${n}"`).join(', ') : 'the animation has no labels'})`);
    }
    return m;
  }

  _anchor(t) {
    this._time = t;
    this._startTime = t;
    this._startWall = performance.now();
  }

  _seekTo(t) {
    const d = this.duration;
    this._anchor(Math.max(0, d > 0 ? Math.min(t, d) : 0));
    if (this._audio) {
      if (this._time < this._audio.duration) this._audio.currentTime = this._time;
      this._startAudio();
    }
    this._drawNow();
    this._schedule();
    this._notify();
  }

  _halt() {
    this._time = this.time;
    this._playing = false;
    this._stopRunning();
    // Paused while held, it stays paused there: played again, it waits to be seen.
    if (this._holds.size) this._clockHeld = true;
  }

  // Stops what runs while it plays: the sound, the next animation frame, the unseen clock.
  _stopRunning() {
    this._soundStarting = 0;
    if (this._audio) this._audio.pause();
    cancelAnimationFrame(this._raf);
    this._raf = 0;
    clearTimeout(this._unseenTimer);
    this._unseenTimer = 0;
  }

  // The span the clock runs through, and which way.
  _span() {
    const d = this.duration;
    const s = this._segment;
    if (!s) return { lo: 0, hi: d, dir: this._direction };
    return { lo: Math.min(s.lo, d), hi: Math.min(s.hi, d), dir: s.dir * this._direction };
  }

  // `events`: where the frame loop queues what it dispatches after the frame; else at once.
  _startSegment(segment, events = null) {
    this._segment = segment;
    this._loops = 0; // lottie-web counts the loops of each segment
    const s = this._span();
    this._anchor(s.dir > 0 ? s.lo : s.hi);
    if (this._audio && this._time < this._audio.duration) this._audio.currentTime = this._time;
    this._startAudio();
    const fps = this.frameRate;
    const event = ['segmentStart', { firstFrame: framePosition((s.dir > 0 ? s.lo : s.hi) * fps), totalFrames: frameCount((s.hi - s.lo) * fps), direction: s.dir }];
    if (events) events.push(event);
    else this._emit(...event);
  }

  // Where the clock's unbounded time falls in the span: wrapped round when it loops, else held
  // at the end. No side effects: the frame loop (_advance) is what moves on.
  _fold(t) {
    const { lo, hi, dir } = this._span();
    if (!(hi > lo)) return lo;
    if (t >= lo && t <= hi) return t;
    if (this._loop && !this._queue.length) {
      const len = hi - lo;
      const mod = (x) => ((x % len) + len) % len;
      return dir > 0 ? lo + mod(t - lo) : hi - mod(hi - t);
    }
    return Math.min(hi, Math.max(lo, t));
  }

  _clock() {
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
    const dir = this._span().dir;
    let t = this._startTime + ((now - this._startWall) / 1000) * this._rate * dir;
    // The sound keeps the time while it really plays (its time moves). Stalled — seeking,
    // waiting for data — it stands still and the wall clock goes on; a sound left behind that
    // way is moved to the picture (in _frame), never the picture back to it.
    const sound = this._audio;
    if (dir > 0 && sound && this._playing && !sound.paused && !sound.ended && !sound.seeking && !this.audioBlocked) {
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

  // Whether the picture moves by itself: a motion whose clock runs and has not come to its end.
  _moving() {
    const d = this.duration;
    if (!(d > 0) || this._rate === 0) return false;
    const { lo, hi, dir } = this._span();
    if (!this._loop && !this._queue.length && (dir > 0 ? this._time >= hi : this._time <= lo)) return false;
    return true;
  }

  // Frames are asked for only while something will change: a still face, a live page waiting
  // for its performer or a paused one costs nothing.
  _schedule() {
    if (this._destroyed || !this._playing) return;
    if (this._holds.size) {
      // Unseen, but its sound plays: the clock is moved on (round the loop, to the end) a few
      // times a second, and nothing is drawn.
      if (!this._clockHeld && !this._unseenTimer && this._moving()) this._unseenTimer = setTimeout(() => this._unseen(), 250);
      return;
    }
    if (this._raf) return;
    if (!this._moving() && !this._liveDirty) return;
    this._raf = requestAnimationFrame(() => this._frame());
  }

  _unseen() {
    this._unseenTimer = 0;
    if (this._destroyed || !this._playing || this._clockHeld || !this._holds.size) return;
    const events = this._step();
    this._stale = true;
    for (const [type, detail] of events) this._emit(type, detail);
    if (events.length) this._notify();
    // At its end, or its sound over (and not about to start again round the loop): it waits
    // to be seen, as it would have without a sound.
    const sound = this._audio;
    if (!this._playing || (!this._audible() && !(this._loop && sound && sound.ended))) this._freeze();
    this._schedule();
  }

  // Whether its sound is playing (or starting).
  _audible() {
    const sound = this._audio;
    return !!sound && this._playing && !sound.paused && !sound.ended && !this.audioBlocked;
  }

  // The clock stops where it is, with the sound, until the holds are let go.
  _freeze() {
    this._time = this.time;
    this._clockHeld = true;
    this._stopRunning();
  }

  _frame() {
    this._raf = 0;
    if (this._destroyed || !this._playing || this._holds.size) return;
    const events = this._step();
    this._liveDirty = false;
    if (this._drawNow(this._time)) this._emit('enterFrame', this._frameDetail());
    for (const [type, detail] of events) this._emit(type, detail);
    if (events.length) this._notify();
    this._schedule();
  }

  // The clock moved on (below), and a sound left behind by it moved to it.
  _step() {
    const events = this._advance();
    if (this._resyncSound && this._audio) {
      this._resyncSound = false;
      this._audio.currentTime = this._time;
    }
    return events;
  }

  // Moves the clock on to now: into the next segment, round the loop, or to the end.
  _advance() {
    const events = [];
    if (!(this.duration > 0)) {
      this._time = 0;
      return events;
    }
    let t = this._clock();
    const { lo, hi, dir } = this._span();
    const reached = dir > 0 ? t >= hi : t <= lo;
    if (!reached) {
      this._time = t;
      return events;
    }
    const beyond = dir > 0 ? t > hi : t < lo;
    if (this._queue.length) {
      this._startSegment(this._queue.shift(), events);
    } else if (this._loop && hi > lo) {
      if (!beyond) {
        this._time = t;
        return events;
      }
      this._anchor(this._fold(t));
      ++this._loops;
      // Round the loop, the sound starts again with the motion.
      this._startAudio();
      events.push(['loopComplete', { currentLoop: this._loops, direction: dir }]);
    } else {
      this._time = dir > 0 ? hi : lo;
      // Live, the stream goes on over the motion's last frame: still playing, drawn as the
      // frames arrive.
      if (!this._socket) {
        this._playing = false;
        this._stopRunning();
        events.push(['complete', { direction: dir }], ['ended', undefined]);
      }
    }
    return events;
  }

  // As lottie-web's: currentTime and totalTime in frames of the segment playing (of the whole
  // motion without one); time in seconds of the motion.
  _frameDetail() {
    const fps = this.frameRate;
    const { lo, hi, dir } = this._span();
    return { time: this._time, currentTime: framePosition((this._time - lo) * fps), totalTime: frameCount((hi - lo) * fps), direction: dir };
  }

  // --- parameters ------------------------------------------------------------------------

  // The face's parameters: [{id, min, max, neutral}].
  get parameters() {
    if (this._destroyed) return [];
    return [...this._parameterMap().values()].map((p) => ({ ...p }));
  }

  // By id, read from the engine once per face.
  _parameterMap() {
    if (!this._params) {
      this._params = new Map();
      for (let i = 0; i < this.engine.parameterCount(); ++i) {
        const id = this.engine.parameterId(i);
        this._params.set(id, { id, min: this.engine.parameterMin(i), max: this.engine.parameterMax(i), neutral: this.engine.parameterNeutral(i) });
      }
    }
    return this._params;
  }

  // The face's name (its file's name="…"), for what the page says it shows.
  get faceName() { return this._faceName; }

  // Holds a parameter at a value, over the animation and live data, until unset(). A number
  // only: a string (even "0.8", as an input's value is) is refused, not guessed at.
  set(id, value) {
    this._alive();
    if (typeof value !== 'number' || !Number.isFinite(value))
      throw new TypeError(`set('${id}', …) takes a number, not ${describe(value)}${typeof value === 'string' ? ' (a string: Number() it first)' : ''}`);
    const key = String(id);
    const problem = this.engine.set(key, value);
    if (problem) throw new Error(problem);
    const p = this._parameterMap().get(key);
    if (p && (value < p.min || value > p.max)) this._warning(`${key} = ${value} is outside its range, ${p.min} to ${p.max}: it is drawn at the nearest end`);
    if (this._held.get(key) === value) return;
    this._held.set(key, value);
    this._changed();
  }

  unset(id) {
    this._alive();
    if (id === undefined) {
      this.engine.unsetAll();
      if (!this._held.size) return;
      this._held.clear();
    } else {
      this.engine.unset(String(id));
      if (!this._held.delete(String(id))) return;
    }
    this._changed();
  }

  // The value the last frame drew (clamped to its range); NaN for an id the face does not have.
  value(id) {
    this._alive();
    return this.engine.value(String(id));
  }

  // --- live ------------------------------------------------------------------------------

  // Plays what a desktop sends: the ascii protocol (docs/live-protocol.md) over a WebSocket,
  // as `chartoon play … --serve-ws PORT` serves it. Resolves once connected. With
  // {reconnect: true} a stream that ends or is not there yet is waited for, tried again every
  // two seconds, and the face holds its last values meanwhile. {autoplay: false}: connecting
  // does not start the clock.
  connect(url, { reconnect = false, autoplay = true } = {}) {
    this._alive();
    if (!/^wss?:\/\/[^/\s]+/.test(String(url))) {
      const e = this._fail(`${url}: not a WebSocket address (ws://HOST:PORT/, as \`chartoon play … --serve-ws PORT\` prints it)`, false);
      return Promise.reject(e);
    }
    this.disconnect();
    this.engine.liveStart();
    this._liveStarted = true;
    this._version++;
    this.live = { url, frames: 0, refused: 0, lastProblem: '', open: false, waiting: false };
    this._liveWanted = true;
    return new Promise((resolve, reject) => this._open(url, reconnect, autoplay, resolve, reject));
  }

  _open(url, reconnect, autoplay, resolve, reject) {
    const socket = new WebSocket(url);
    this._socket = socket;
    const retry = () => {
      if (!this._liveWanted || this._socket !== socket) return;
      this.live.waiting = true;
      this._notify();
      this._retry = setTimeout(() => {
        this._retry = 0;
        if (this._liveWanted && this._socket === socket) this._open(url, reconnect, autoplay, resolve, reject);
      }, 2000);
    };
    socket.onopen = () => {
      this.live.open = true;
      this.live.waiting = false;
      if (autoplay && !this._playing) this.play();
      this._emit('connect');
      this._notify();
      if (resolve) resolve(this);
      resolve = reject = null;
    };
    socket.onmessage = (m) => {
      if (typeof m.data !== 'string' || this._socket !== socket) return;
      const r = this.engine.liveReceive(m.data);
      this.live.frames = this.engine.liveFrames();
      this.live.refused = this.engine.liveRefused();
      if (r >= 2) this.live.lastProblem = this.engine.lastProblem();
      this._version++;
      // Drawn at the next frame, once however many arrive before it. Paused, the picture holds.
      this._liveDirty = true;
      if (this._playing) this._schedule();
      else this._notify();
    };
    socket.onerror = () => {
      if (this.live.open || reconnect || !reject) return;
      const e = this._fail(`${url}: cannot connect (is \`chartoon play … --serve-ws\` running?)`, false);
      reject(e);
      resolve = reject = null;
    };
    socket.onclose = () => {
      const was = this.live.open;
      this.live.open = false;
      if (was) this._emit('disconnect');
      this._notify();
      if (reconnect) retry();
      else if (this._socket === socket) this._socket = null;
    };
  }

  disconnect() {
    this._alive();
    this._liveWanted = false;
    clearTimeout(this._retry);
    this._retry = 0;
    const wasOpen = !!(this.live && this.live.open);
    if (this.live) Object.assign(this.live, { open: false, waiting: false });
    if (this._socket) {
      const s = this._socket;
      this._socket = null;
      s.onopen = s.onmessage = s.onerror = s.onclose = null;
      s.close();
    }
    if (wasOpen) this._emit('disconnect');
    if (!this._liveStarted || this._destroyed) return;
    // The live values go with the connection: the face is the motion's (or at rest) again.
    this._liveStarted = false;
    this.engine.liveStop();
    this._changed();
  }

  // --- life ------------------------------------------------------------------------------

  // Stops it for good: the clock, the sound, the live connection, the observers, and the
  // engine's memory. Its methods and setters throw after it (destroy() again does nothing);
  // its getters answer (destroyed, not playing, no duration). A new player takes its place.
  destroy() {
    if (this._destroyed) return;
    this._setDetached(true);
    this._playing = false;
    this._stopRunning();
    this.disconnect();
    this.clearAudio();
    this._resize.disconnect();
    if (this._view) this._view.disconnect();
    this.canvas.removeEventListener('contextrestored', this._onRestored);
    this._destroyed = true;
    if (finalizer) finalizer.unregister(this);
    this.engine.delete();
    this._images = [];
    this._emit('destroy');
    this._notify();
  }

  get destroyed() { return this._destroyed; }

  _alive() {
    if (this._destroyed) throw new Error('this CharToon player was destroyed: make a new one');
  }

  // Why it may not draw: taken on and off as the canvas leaves and comes back into view, the
  // tab is hidden and shown, the element leaves and comes back into the page. Out of view or
  // hidden while its sound plays, it only stops drawing: the clock and the sound go on, and it
  // is drawn where they are when it is seen again. Otherwise (and always out of the page) its
  // clock and sound wait where they were.
  _hold(reason, on) {
    if (on === this._holds.has(reason) || this._destroyed) return;
    const wasHeld = this._holds.size > 0;
    if (on) this._holds.add(reason);
    else this._holds.delete(reason);
    const held = this._holds.size > 0;
    if (held) {
      cancelAnimationFrame(this._raf);
      this._raf = 0;
      if (!this._clockHeld && (this._holds.has('detached') || !this._audible())) this._freeze();
    } else {
      if (this._clockHeld) {
        this._clockHeld = false;
        this._anchor(this._time);
        this._startAudio();
      }
      clearTimeout(this._unseenTimer);
      this._unseenTimer = 0;
      // What changed meanwhile, or where the clock went: drawn now, if it is not there already.
      this._drawNow();
    }
    this._schedule();
    if (wasHeld !== held) this._notify();
  }

  // Out of the page, the player lets go of the document's listeners, so that a player nobody
  // holds any more can be collected.
  _setDetached(detached) {
    if (this._destroyed) return;
    this._hold('detached', detached);
    if (detached === !this._attached) return;
    this._attached = !detached;
    if (this._attached) {
      if (this._pauseWhenHidden) {
        document.addEventListener('visibilitychange', this._onVisibility);
        this._onVisibility();
      }
      this._watchDensity();
    } else {
      document.removeEventListener('visibilitychange', this._onVisibility);
      if (this._density) this._density.query.removeEventListener('change', this._density.handler);
      this._density = null;
    }
  }

  // Dragged to a screen of another density, the canvas is drawn again at that density.
  _watchDensity() {
    const query = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    const handler = () => {
      this._density = null;
      this._drawNow();
      if (this._attached) this._watchDensity();
    };
    query.addEventListener('change', handler, { once: true });
    this._density = { query, handler };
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

  // Something the picture depends on changed: drawn now, unless a frame is on its way.
  _changed() {
    this._version++;
    if (!this._raf) this._drawNow();
  }

  // Draws the frame of time t, unless the canvas shows it already. Returns whether it drew.
  _drawNow(t = this.time) {
    if (this._destroyed || !this.engine.hasFace()) return false;
    if (this._holds.size) {
      this._stale = true;
      return false;
    }
    this._stale = false;
    this._fitCanvas();
    const { width, height } = this.canvas;
    const key = `${t} ${width}x${height} ${this._version}`;
    if (key === this._drawnKey) return false;
    try {
      this.engine.draw(t, width, height);
      // Bitmaps of the frame's pictures, made once per face.
      const n = this.engine.imageCount();
      for (let i = this._images.length; i < n; ++i) {
        const w = this.engine.imageWidth(i), h = this.engine.imageHeight(i);
        const c = new OffscreenCanvas(w, h);
        c.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(this.engine.imageRgba(i)), w, h), 0, 0);
        this._images.push(c);
      }
      replay(this._ctx, this.engine.commandList(), this._images);
    } catch (e) {
      // Stopped, not failing again sixty times a second.
      this._drawnKey = '';
      if (this._playing) this._halt();
      this._fail(`the frame at ${t} s cannot be drawn: ${e.message}`, false);
      return false;
    }
    this._drawnKey = key;
    this._frames.push(performance.now());
    if (this._frames.length > 600) this._frames.splice(0, this._frames.length - 600);
    this._emit('drawnFrame', this._frameDetail());
    this._notify();
    return true;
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
    const { FS } = this._M;
    const u = new URL(url);
    const folder = SITE + '/' + u.host.replace(/[^A-Za-z0-9._-]/g, '_');
    ORIGINS.set(folder, u.origin);
    const path = folder + decodeURIComponent(u.pathname);
    mkdirs(FS, path.slice(0, path.lastIndexOf('/')));
    FS.writeFile(path, bytes);
    return path;
  }

  _warnEngine() {
    const w = this.engine.warnings();
    if (w) for (const line of w.trim().split('\n')) this._warning(siteless(line));
  }

  // What is wrong but leaves the face playing: the console, and a 'warning' event.
  _warning(message) { warn(this, message); }

  // An error, told to 'error' listeners; after destroy() (a load that was under way) only the
  // "destroyed" error, told to no one.
  _fail(message, doThrow = true) {
    this._alive();
    this.lastError = message;
    this._emit('error', { message });
    const e = new Error(message);
    e[REPORTED] = true;
    if (doThrow) throw e;
    return e;
  }

  _emit(type, detail) {
    this.dispatchEvent(detail === undefined ? new Event(type) : new CustomEvent(type, { detail }));
  }

  // For the element's controls: something they show changed.
  _notify() {
    if (this._onChange) this._onChange();
  }
}

// What is wrong but leaves the face playing, for the player and the element alike: the
// console, and a 'warning' event on `target`.
function warn(target, message) {
  console.warn(`CharToon: ${message}`);
  target.dispatchEvent(new CustomEvent('warning', { detail: { message } }));
}

// Frames from times (seconds times the rate), without the float's noise: 0.56 s at 25 fps is
// frame 14, not 14.000000000000002. A position keeps its part of a frame (the clock runs between
// frames); a count (of the motion's or a segment's frames) is whole, to the nearest frame.
function framePosition(frames) {
  return Math.round(frames * 1e6) / 1e6;
}
function frameCount(frames) {
  return Math.round(framePosition(frames));
}

// Whether a string given for a time is a number (lottie-web's Number(value)), else a marker's name.
function numeric(value) {
  return /\S/.test(value) && !Number.isNaN(Number(value));
}

// The module's folder names are the player's business: messages name files by their URL.
function siteless(message) {
  for (const [folder, origin] of ORIGINS) message = message.split(folder + '/').join(origin + '/');
  return message;
}

function parseXml(text) {
  if (!/^\s*(\ufeff\s*)?</.test(text)) return null;
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  return doc.getElementsByTagName('parsererror').length ? null : doc; // the engine says what is wrong
}

// The pictures a face names (each `src` of its image components) and its name, before the
// engine reads it.
function readFace(text) {
  const pictures = new Set();
  const doc = parseXml(text);
  if (!doc) return { pictures, name: '' };
  for (const el of doc.querySelectorAll('[src]')) pictures.add(el.getAttribute('src'));
  return { pictures, name: doc.documentElement.getAttribute('name') || '' };
}

// An animation's label tracks (format 2: <labels name><label start end text/>), as markers.
function labelMarkers(text) {
  const doc = parseXml(text);
  if (!doc || doc.documentElement.localName !== 'chartoon-animation') return [];
  const out = [];
  for (const track of doc.documentElement.children) {
    if (track.localName !== 'labels') continue;
    for (const label of track.children) {
      if (label.localName !== 'label') continue;
      const start = Number(label.getAttribute('start')), end = Number(label.getAttribute('end'));
      if (!Number.isFinite(start) || !Number.isFinite(end)) continue;
      out.push({ name: label.getAttribute('text') || '', time: start, duration: Math.max(0, end - start), track: track.getAttribute('name') || '' });
    }
  }
  return out.sort((a, b) => a.time - b.time);
}


// <chartoon-player face="…" animation="…" autoplay loop controls live="ws://…" label="…">: a
// canvas that fills the element, an optional bar of controls, and any error written where the
// face would be, all in its shadow root (styled from the page through ::part()). The player's
// events are dispatched on the element too; `ready` once it first plays.
const FORWARDED = ['load', 'play', 'pause', 'ended', 'complete', 'loopComplete', 'segmentStart', 'enterFrame', 'drawnFrame',
                   'connect', 'disconnect', 'audioblocked', 'warning', 'error', 'destroy'];

const TEMPLATE = `<style>
:host { display: block; position: relative; box-sizing: border-box; }
:host([hidden]) { display: none; }
[hidden] { display: none !important; }
.frame { display: flex; flex-direction: column; width: 100%; height: 100%; }
[part~="stage"] { position: relative; flex: 1 1 auto; min-height: 0; }
[part~="canvas"] { position: absolute; inset: 0; display: block; width: 100%; height: 100%; }
[part~="error"] { display: none; position: absolute; inset: 0; margin: 0; padding: 1em; overflow: auto; box-sizing: border-box;
  white-space: pre-wrap; overflow-wrap: anywhere; font: 14px/1.4 sans-serif; background: #fff4f4; color: #8a1010; border: 2px solid #d33; }
:host([data-state="error"]) [part~="error"] { display: block; }
[part~="controls"] { display: none; flex: none; align-items: center; gap: 6px; min-height: 36px; padding: 2px 4px; box-sizing: border-box;
  font: 13px/1.2 system-ui, sans-serif; color: #222; white-space: nowrap; overflow: hidden; }
:host([controls]) [part~="controls"] { display: flex; }
:host([data-state="error"]) [part~="controls"] { visibility: hidden; }
[part~="button"] { display: inline-flex; align-items: center; justify-content: center; flex: none; box-sizing: border-box;
  min-width: 32px; min-height: 32px; margin: 0; padding: 0 8px; font: inherit; color: #222; background: #fff;
  border: 1px solid #767676; border-radius: 4px; cursor: pointer; }
[part~="button"]:hover { background: #f0f0f0; }
[part~="play-button"] { width: 32px; padding: 0; }
[part~="slider"] { flex: 1 1 auto; min-width: 3em; height: 28px; margin: 0; background: transparent; cursor: pointer; -webkit-appearance: none; appearance: none; }
[part~="slider"]:disabled { cursor: default; opacity: .5; }
[part~="slider"]::-webkit-slider-runnable-track { height: 4px; border-radius: 2px; background: #767676; }
[part~="slider"]::-webkit-slider-thumb { -webkit-appearance: none; width: 24px; height: 24px; margin-top: -10px; border-radius: 50%;
  background: #1a5fb4; border: 2px solid #fff; box-sizing: border-box; }
[part~="slider"]::-moz-range-track { height: 4px; border-radius: 2px; background: #767676; }
[part~="slider"]::-moz-range-thumb { width: 24px; height: 24px; border-radius: 50%; background: #1a5fb4; border: 2px solid #fff; box-sizing: border-box; }
[part~="time"] { font-variant-numeric: tabular-nums; overflow: hidden; text-overflow: ellipsis; }
[part~="fps"] { color: #595959; }
:focus-visible { outline: 2px solid #1a5fb4; outline-offset: 1px; }
@media (forced-colors: active) {
  [part~="slider"]::-webkit-slider-runnable-track { background: CanvasText; }
  [part~="slider"]::-webkit-slider-thumb { background: ButtonText; border-color: Canvas; }
}
</style><style id="size"></style>
<div class="frame">
  <div part="stage">
    <canvas part="canvas" role="img" aria-label="CharToon face"></canvas>
    <pre part="error" role="alert"></pre>
  </div>
  <div part="controls">
    <button part="button play-button" type="button" aria-label="Play" aria-pressed="false" title="Play or pause (space bar)"><span aria-hidden="true">▶</span></button>
    <input part="slider" type="range" min="0" max="0" step="0.01" value="0" aria-label="Time" disabled>
    <span part="time"></span>
    <span part="fps"></span>
    <button part="button sound-button" type="button" title="The browser waits for a click before it plays sound" hidden>Sound</button>
  </div>
</div>`;

// Undefined outside a browser (a server rendering the page imports this module too).
const ElementBase = typeof HTMLElement === 'undefined' ? class {} : HTMLElement;

export class ChartoonPlayerElement extends ElementBase {
  static get observedAttributes() { return ['face', 'animation', 'audio', 'live', 'loop', 'controls', 'label', 'aria-label']; }

  constructor() {
    super();
    this.player = null;
    this._facesLoading = 0;
    let resolve, reject;
    this._ready = new Promise((res, rej) => { resolve = res; reject = rej; });
    this._readyDone = { resolve, reject };
    // A page that does not wait on `ready` has not left a rejection unhandled: the 'error'
    // event and the element's own message tell it.
    this._ready.catch(() => {});
    this._internals = typeof this.attachInternals === 'function' ? this.attachInternals() : null;
    const root = this.attachShadow({ mode: 'open' });
    root.innerHTML = TEMPLATE;
    const part = (name) => root.querySelector(`[part~="${name}"]`);
    this._canvas = part('canvas');
    this._errorBox = part('error');
    this._sizeStyle = root.getElementById('size');
    this._controls = {
      bar: part('controls'), play: part('play-button'), slider: part('slider'), time: part('time'), fps: part('fps'), sound: part('sound-button'),
    };
    this._wireControls();
  }

  get ready() { return this._ready; }

  connectedCallback() {
    if (this._destroyed) return;
    this._updateA11y();
    this._watchMotionPreference(true);
    if (!this._started) {
      this._started = true;
      this._setState('loading');
      this._start();
    } else if (this._detached) {
      this._detached = false;
      if (this.player && !this.player.destroyed) {
        this.player._setDetached(false);
        const live = this.getAttribute('live');
        if (live) this._connectLive(live);
      }
    }
  }

  disconnectedCallback() {
    // Moved within the page (out and back in by the same script, before the microtask this
    // queues runs), it goes on as it was.
    queueMicrotask(() => { if (!this.isConnected && !this._destroyed && !this._detached) this._detach(); });
  }

  // Out of the page it stops: no frames, no timers, no live connection (opened again if it
  // comes back).
  _detach() {
    this._detached = true;
    this._watchMotionPreference(false);
    clearTimeout(this._fpsTimer);
    this._fpsTimer = 0;
    if (!this.player || this.player.destroyed) return;
    this.player._setDetached(true);
    if (this.player._liveWanted) this.player.disconnect();
  }

  // For good, as lottie-web's destroy(): the player, its memory and what the element shows.
  // Also when the player is destroyed by itself (el.player.destroy()).
  destroy() {
    if (this._destroyed) return;
    this._destroyed = true;
    this._watchMotionPreference(false);
    clearTimeout(this._fpsTimer);
    this._fpsTimer = 0;
    if (this.player) this.player.destroy();
    else this.dispatchEvent(new Event('destroy'));
    this.shadowRoot.replaceChildren();
    this._setState('destroyed');
    this._readyDone.reject(new Error('the <chartoon-player> was destroyed'));
  }

  async _start() {
    try {
      const player = await ChartoonPlayer.create(this._canvas);
      if (this._destroyed) {
        player.destroy();
        return;
      }
      this.player = player;
      this._wirePlayer(player);
      if (!this.isConnected) {
        this._detached = true;
        player._setDetached(true);
      }
      player.loop = this.hasAttribute('loop');
      const face = this.getAttribute('face');
      if (!face) throw new Error('<chartoon-player> needs a face="…" attribute');
      await this._loadFace(face);
      this._updateA11y();
      // Live, the stream plays instead of the animation and its sound; the page waits for its
      // performer, and for them again after a break.
      const live = this.getAttribute('live');
      if (!live) await this._loadMotionAndSound();
      if (this._destroyed) return;
      if (live && !this._detached) this._connectLive(live);
      if (this.hasAttribute('autoplay') || live) this._autoplay();
      this._becomeReady();
      this._readyDone.resolve(player);
    } catch (e) {
      if (this._destroyed) return;
      this._report(e);
      this._readyDone.reject(e);
    }
  }

  _wirePlayer(player) {
    player.addEventListener('error', (e) => this._showError(e.detail.message));
    // Whatever loads well takes an error's place.
    player.addEventListener('load', () => { this._clearError(); this._updateA11y(); this._fitShape(); });
    for (const type of FORWARDED)
      player.addEventListener(type, (e) => (!this._destroyed || type === 'destroy') && this.dispatchEvent(e.detail === undefined || e.detail === null ? new Event(type) : new CustomEvent(type, { detail: e.detail })));
    // A player destroyed by itself (el.player.destroy()) takes the element with it: its
    // 'destroy' was forwarded just above, so the element's does not dispatch another.
    player.addEventListener('destroy', () => this.destroy());
    player._onChange = () => this._refresh();
  }

  // The page's "prefers-reduced-motion: reduce" keeps autoplay (and a live stream) from
  // starting by itself; Play still plays. Turned on while an autoplayed face plays, it pauses.
  _reducedMotion() { return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches; }

  _autoplay() {
    if (this._reducedMotion() || this.player.playing) return;
    this.player.play();
    this._autoplayed = true;
  }

  _watchMotionPreference(on) {
    if (typeof matchMedia !== 'function') return;
    if (on && !this._motionQuery) {
      this._motionQuery = matchMedia('(prefers-reduced-motion: reduce)');
      this._onMotionPreference = () => {
        if (this._motionQuery.matches && this._autoplayed && this.player && this.player.playing) this.player.pause();
      };
      this._motionQuery.addEventListener('change', this._onMotionPreference);
    } else if (!on && this._motionQuery) {
      this._motionQuery.removeEventListener('change', this._onMotionPreference);
      this._motionQuery = null;
    }
  }

  _connectLive(url) {
    if (this._destroyed || this.player.destroyed) return;
    this.player.connect(url, { reconnect: true, autoplay: !this._reducedMotion() }).catch((e) => this._report(e, 'live'));
  }

  attributeChangedCallback(name, before, after) {
    if (before === after) return;
    if (name === 'controls' || name === 'label' || name === 'aria-label') {
      this._updateA11y();
      if (name === 'controls') this._refresh();
      return;
    }
    if (!this.player || this._destroyed) return;
    const shown = (from) => (e) => this._report(e, from);
    // An attribute taken away takes its error with it.
    if (after === null && this._errorFrom === name) this._clearError();
    const live = this.getAttribute('live');
    if (name === 'loop') this.player.loop = after !== null;
    // A face that replaces a broken one also gets the animation the broken one never reached.
    else if (name === 'face' && after) this._loadFace(after).then(() => !live && this._loadMotionAndSound()).then(() => {
      if (this.hasAttribute('autoplay') || live) this._autoplay();
      if (!this._errorFrom) this._becomeReady();
    }).catch(shown('face'));
    else if (name === 'animation' && after && !live) this._motionChanged();
    else if (name === 'animation' && !after) { this.player.clearMotion(); this._motionLoaded = null; }
    else if (name === 'audio' && after && !live) this.player.loadAudio(after).then(() => { this._audioLoaded = after; }, (e) => this._warn(e.message));
    else if (name === 'audio' && !after) { this.player.clearAudio(); this._audioLoaded = null; }
    else if (name === 'live' && after) {
      this.player.clearAudio();
      this._audioLoaded = null;
      if (!this._detached) this._connectLive(after);
    } else if (name === 'live') {
      // Back from live: the animation and its sound again.
      this.player.disconnect();
      this._loadMotionAndSound().catch(shown('animation'));
    }
  }

  // The attributes as properties: el.face = 'x.ctface', el.loop = true, …
  get face() { return this.getAttribute('face'); }
  set face(v) { v == null ? this.removeAttribute('face') : this.setAttribute('face', v); }
  get animation() { return this.getAttribute('animation'); }
  set animation(v) { v == null ? this.removeAttribute('animation') : this.setAttribute('animation', v); }
  get audio() { return this.getAttribute('audio'); }
  set audio(v) { v == null ? this.removeAttribute('audio') : this.setAttribute('audio', v); }
  get live() { return this.getAttribute('live'); }
  set live(v) { v == null ? this.removeAttribute('live') : this.setAttribute('live', v); }
  get loop() { return this.hasAttribute('loop'); }
  set loop(v) { this.toggleAttribute('loop', !!v); }
  get controls() { return this.hasAttribute('controls'); }
  set controls(v) { this.toggleAttribute('controls', !!v); }
  get label() { return this.getAttribute('label'); }
  set label(v) { v == null ? this.removeAttribute('label') : this.setAttribute('label', v); }

  // The face, counted while it loads: an animation set meanwhile waits for it (below).
  async _loadFace(url) {
    ++this._facesLoading;
    try {
      await this.player.loadFace(url);
    } finally {
      --this._facesLoading;
    }
  }

  // A new animation is loaded after what else the page's script changed before it yielded: a
  // face set just after it (el.animation = …; el.face = …) comes first, as in the other order. While a
  // face loads, or before any has, the animation is left to the face, which loads it once it
  // is there: an animation cannot be read without its face.
  _motionChanged() {
    if (this._motionQueued) return;
    this._motionQueued = true;
    queueMicrotask(() => {
      this._motionQueued = false;
      const p = this.player;
      const motion = this.getAttribute('animation');
      if (this._destroyed || !p || p.destroyed || !motion || this.getAttribute('live')) return;
      if (this._facesLoading || !p.engine.hasFace()) return;
      p.loadMotion(motion).then(() => { this._motionLoaded = motion; }).catch((e) => this._report(e, 'animation'));
    });
  }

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
      await this.player.loadAudio(audio).then(() => { this._audioLoaded = audio; }, (e) => this._warn(e.message));
  }

  // As the player warns (its 'warning' is forwarded to the element's listeners).
  _warn(message) {
    if (this._destroyed) return;
    if (this.player && !this.player.destroyed) this.player._warning(message);
    else warn(this, message);
  }

  // Shown in the element's place, and told to the element's 'error' listeners (once: the
  // player's own errors have been forwarded already). Nothing, once it is destroyed: what was
  // still loading then fails with "destroyed", which is no error of the page's.
  _report(e, from) {
    if (this._destroyed) return;
    this._showError(e.message, from);
    if (!e[REPORTED]) this.dispatchEvent(new CustomEvent('error', { detail: { message: e.message } }));
  }

  _showError(message, from = this._errorFrom || 'face') {
    if (this._destroyed) return;
    this._errorFrom = from;
    this._errorBox.textContent = 'CharToon could not play this.\n\n' + message;
    this._setState('error');
  }

  _clearError() {
    this._errorFrom = null;
    if (this.dataset.state !== 'error') return;
    this._setState('ready');
  }

  // 'ready' once, the first time it is (a page whose first face failed gets it when a good
  // one takes its place; the `ready` promise has been rejected then, for good).
  _becomeReady() {
    this._setState('ready');
    if (this._wasReady) return;
    this._wasReady = true;
    this.dispatchEvent(new Event('ready'));
  }

  _setState(state) {
    if (this._destroyed && state !== 'destroyed') return;
    this.dataset.state = state;
    this._updateA11y();
  }

  // The element's role and name: an image of the face, or a group (the picture and its
  // controls, or its error). The name: label="…", else the face's own name.
  _updateA11y() {
    if (!this.isConnected || this._destroyed) return;
    const faceName = (this.player && this.player.faceName) || '';
    const label = this.getAttribute('label') || '';
    const name = label || this.getAttribute('aria-label') || faceName || 'CharToon face';
    const state = this.dataset.state;
    const role = this.hasAttribute('controls') || state === 'error' ? 'group' : 'img';
    this._canvas.setAttribute('aria-label', name);
    const internals = this._internals;
    if (internals && 'role' in internals) {
      // Defaults the page's own role="…" and aria-label="…" attributes take precedence over.
      internals.role = role;
      internals.ariaLabel = label || faceName || 'CharToon face';
      internals.ariaBusy = state === 'loading' ? 'true' : 'false';
    } else {
      // Without ElementInternals' ARIA, the element's own attributes, unless the page set them.
      if (!this.hasAttribute('role') || this._ownRole) { this.setAttribute('role', role); this._ownRole = true; }
      if (!this.hasAttribute('aria-label') || this._ownName) { this.setAttribute('aria-label', label || faceName || 'CharToon face'); this._ownName = true; }
    }
    // With controls the element takes the keyboard's focus (space plays and pauses), unless
    // the page chose otherwise.
    const controls = this.hasAttribute('controls');
    if (controls && !this.hasAttribute('tabindex')) { this.setAttribute('tabindex', '0'); this._ownTabindex = true; }
    else if (!controls && this._ownTabindex) { this.removeAttribute('tabindex'); this._ownTabindex = false; }
  }

  // Without a size from the page, the element takes the face's shape: any rule of the page's
  // (a height, an aspect-ratio) takes precedence over the shadow root's :host.
  _fitShape() {
    const p = this.player;
    if (!p || p.destroyed || !p.engine.hasFace()) return;
    const w = p.engine.faceWidth(), h = p.engine.faceHeight();
    const rule = w > 0 && h > 0 ? `:host { aspect-ratio: ${w} / ${h}; }` : '';
    if (this._sizeStyle.textContent !== rule) this._sizeStyle.textContent = rule;
  }

  _wireControls() {
    const { play, slider, sound } = this._controls;
    const toggle = () => {
      if (!this.player || this.player.destroyed) return;
      this._autoplayed = false;
      this.player.playing ? this.player.pause() : this.player.play();
    };
    play.addEventListener('click', toggle);
    sound.addEventListener('click', () => this.player && !this.player.destroyed && this.player.enableSound());
    this.addEventListener('keydown', (e) => {
      if (e.key !== ' ' || !this.hasAttribute('controls')) return;
      // A button takes the space bar itself; anywhere else in the element it plays and pauses.
      const origin = e.composedPath()[0];
      if (origin && origin.localName === 'button') return;
      e.preventDefault();
      toggle();
    });
    // While the thumb is held it is the user's; otherwise it follows the clock. The slider
    // captures the pointer, so that it hears the press end wherever it ends, or is cancelled.
    this._dragging = false;
    slider.addEventListener('pointerdown', (e) => {
      this._dragging = true;
      try { slider.setPointerCapture(e.pointerId); } catch (err) { /* not an active pointer */ }
    });
    const release = () => {
      if (!this._dragging) return;
      this._dragging = false;
      this._refresh();
    };
    for (const type of ['pointerup', 'pointercancel', 'lostpointercapture']) slider.addEventListener(type, release);
    slider.addEventListener('input', () => this.player && !this.player.destroyed && this.player.seek(Number(slider.value)));
  }

  // What the controls show, when it changes (the player says when): no timer of its own.
  _refresh() {
    const p = this.player;
    if (!p || this._destroyed || !this.hasAttribute('controls')) return;
    const { play, slider, time, fps, sound } = this._controls;
    const set = (el, text) => { if (el.textContent !== text) el.textContent = text; };
    const attr = (el, name, value) => { if (el.getAttribute(name) !== value) el.setAttribute(name, value); };
    const d = p.duration;
    const live = p.live && p._liveWanted ? p.live : null;
    const t = p.time;
    attr(slider, 'max', String(d));
    slider.disabled = !(d > 0) || !!live;
    if (!this._dragging) slider.value = String(t);
    attr(slider, 'aria-valuetext', d > 0 ? `${t.toFixed(1)} of ${d.toFixed(1)} seconds` : 'no animation');
    // A toggle keeps its name ("Play"); its state is aria-pressed (WAI-ARIA's button pattern).
    attr(play, 'aria-pressed', String(p.playing));
    set(play.firstChild, p.playing ? '❚❚' : '▶');
    if (live) set(time, live.open ? `live: ${live.frames} frames` : `waiting for ${live.url}`);
    else set(time, d > 0 ? `${t.toFixed(2)} / ${d.toFixed(2)} s` : '');
    const rate = p.playing && !p.suspended ? p.fps : 0;
    set(fps, rate ? `${rate} fps` : '');
    sound.hidden = !p.audioBlocked;
    // Looked at again a second later, so that the rate shown falls once frames stop coming.
    if (rate && !this._fpsTimer && !this._detached) this._fpsTimer = setTimeout(() => { this._fpsTimer = 0; this._refresh(); }, 1100);
  }
}

if (typeof customElements !== 'undefined' && !customElements.get('chartoon-player'))
  customElements.define('chartoon-player', ChartoonPlayerElement);
