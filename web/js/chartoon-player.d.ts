// Declarations of the CharToon web player's public API (chartoon-player.js), written by hand
// with it: docs/web.md says what each does. Times are in seconds unless a name says frames.

/** A face's parameter, as the face declares it. */
export interface ChartoonParameter {
  id: string;
  min: number;
  max: number;
  neutral: number;
}

/** A label of one of the animation's label tracks, as a marker. */
export interface ChartoonMarker {
  /** The label's text. */
  name: string;
  /** Where it starts, in seconds. */
  time: number;
  /** How long it lasts, in seconds (0 for a point label). */
  duration: number;
  /** The name of its label track. */
  track: string;
}

/** What `player.live` counts while a live stream is wanted. */
export interface ChartoonLiveState {
  url: string;
  frames: number;
  refused: number;
  lastProblem: string;
  open: boolean;
  waiting: boolean;
}

export interface ChartoonPlayerOptions {
  /** Pause while the canvas is out of view or the tab hidden (default true). */
  pauseWhenHidden?: boolean;
}

export interface ChartoonConnectOptions {
  /** Wait for a stream that is not there yet or ends, trying again every two seconds. */
  reconnect?: boolean;
  /** Start the clock once connected (default true). */
  autoplay?: boolean;
}

/** A face made in the page rather than fetched: its text, and the URL it stands for. */
export interface ChartoonSource {
  text: string;
  name?: string;
}

export interface ChartoonLoadDetail { what: 'face' | 'motion' | 'audio'; url: string; }
export interface ChartoonMessageDetail { message: string; }
export interface ChartoonFrameDetail {
  /** Seconds into the motion. */
  time: number;
  /** Frames into the segment playing, or into the whole motion without one (lottie-web's);
   *  with its part of a frame. */
  currentTime: number;
  /** Frames of the segment playing, or of the whole motion without one: a whole number. */
  totalTime: number;
  direction: 1 | -1;
}
export interface ChartoonLoopDetail { currentLoop: number; direction: 1 | -1; }
export interface ChartoonCompleteDetail { direction: 1 | -1; }
export interface ChartoonSegmentDetail {
  firstFrame: number;
  /** A whole number of frames. */
  totalFrames: number;
  direction: 1 | -1;
}

export interface ChartoonPlayerEventMap {
  load: CustomEvent<ChartoonLoadDetail>;
  play: Event;
  pause: Event;
  ended: Event;
  complete: CustomEvent<ChartoonCompleteDetail>;
  loopComplete: CustomEvent<ChartoonLoopDetail>;
  segmentStart: CustomEvent<ChartoonSegmentDetail>;
  enterFrame: CustomEvent<ChartoonFrameDetail>;
  drawnFrame: CustomEvent<ChartoonFrameDetail>;
  connect: Event;
  disconnect: Event;
  audioblocked: Event;
  warning: CustomEvent<ChartoonMessageDetail>;
  error: CustomEvent<ChartoonMessageDetail>;
  destroy: Event;
}

/** A frame as numbers for lottie-web's [first, last] segments. */
export type ChartoonSegment = [number, number];

export declare class ChartoonPlayer extends EventTarget {
  /** Loads the engine once per page and draws on `canvas` at its CSS size. */
  static create(canvas: HTMLCanvasElement, options?: ChartoonPlayerOptions): Promise<ChartoonPlayer>;
  private constructor();

  readonly canvas: HTMLCanvasElement;
  /** The WebAssembly engine: the player's own business, not an API. */
  readonly engine: object;
  /** True while the browser holds the sound back until a click. */
  readonly audioBlocked: boolean;
  /** The last error's message. */
  readonly lastError: string;
  readonly live: ChartoonLiveState | null;

  loadFace(source: string | URL | ChartoonSource): Promise<this>;
  loadMotion(source: string | URL | ChartoonSource): Promise<this>;
  clearMotion(): void;
  loadAudio(url: string | URL): Promise<this>;
  clearAudio(): void;
  readonly audio: HTMLAudioElement | null;
  enableSound(): void;

  readonly duration: number;
  /** Seconds of motion a second: 0 or more. */
  rate: number;
  setSpeed(speed: number): void;
  readonly direction: 1 | -1;
  setDirection(direction: 1 | -1): void;
  loop: boolean;
  readonly playing: boolean;
  readonly isPaused: boolean;
  /** Playing, but held: out of view, in a hidden tab or out of the page. */
  readonly suspended: boolean;
  readonly time: number;
  /** A movie script's own rate, else the rate animations are sampled at (25 unless set). */
  frameRate: number;
  /** The motion's length in whole frames, to the nearest. */
  readonly totalFrames: number;
  /** Where the clock is, in frames (with its part of a frame). */
  readonly currentFrame: number;
  getDuration(inFrames?: boolean): number;
  /** Frames drawn in the last second. */
  readonly fps: number;

  play(): void;
  pause(): void;
  stop(): void;
  seek(seconds: number): void;
  /** `value` in frames of the whole motion when `isFrame`, else in milliseconds; a string that
   *  is a number is that number, any other string a marker's name. */
  goToAndStop(value: number | string, isFrame?: boolean): void;
  goToAndPlay(value: number | string, isFrame?: boolean): void;
  playSegments(segments: ChartoonSegment | ChartoonSegment[], force?: boolean): void;
  resetSegments(force?: boolean): void;
  readonly markers: ChartoonMarker[];

  readonly parameters: ChartoonParameter[];
  readonly faceName: string;
  /** A number only: a string throws a TypeError, an unknown id an Error. */
  set(id: string, value: number): void;
  unset(id?: string): void;
  value(id: string): number;

  connect(url: string, options?: ChartoonConnectOptions): Promise<this>;
  disconnect(): void;

  /** For good: its methods and setters throw after it; its getters still answer. */
  destroy(): void;
  readonly destroyed: boolean;

  addEventListener<K extends keyof ChartoonPlayerEventMap>(type: K, listener: (this: ChartoonPlayer, ev: ChartoonPlayerEventMap[K]) => any, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject | null, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof ChartoonPlayerEventMap>(type: K, listener: (this: ChartoonPlayer, ev: ChartoonPlayerEventMap[K]) => any, options?: boolean | EventListenerOptions): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject | null, options?: boolean | EventListenerOptions): void;
}

// The player's events in place of the HTML ones of the same names (load, play, error…).
export interface ChartoonPlayerElementEventMap extends Omit<HTMLElementEventMap, keyof ChartoonPlayerEventMap>, ChartoonPlayerEventMap {
  ready: Event;
}

/** `<chartoon-player face="…" animation="…" audio="…" live="ws://…" label="…" autoplay loop controls>` */
export declare class ChartoonPlayerElement extends HTMLElement {
  static readonly observedAttributes: string[];
  /** The element's player, once made (null before, and when the engine could not load). */
  readonly player: ChartoonPlayer | null;
  /** Resolves once the face (and its animation) first play; rejects if they cannot. */
  readonly ready: Promise<ChartoonPlayer>;
  face: string | null;
  animation: string | null;
  audio: string | null;
  live: string | null;
  loop: boolean;
  controls: boolean;
  /** The accessible name (else the face's own name). */
  label: string | null;
  destroy(): void;
  connectedCallback(): void;
  disconnectedCallback(): void;
  attributeChangedCallback(name: string, before: string | null, after: string | null): void;

  addEventListener<K extends keyof ChartoonPlayerElementEventMap>(type: K, listener: (this: ChartoonPlayerElement, ev: ChartoonPlayerElementEventMap[K]) => any, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof ChartoonPlayerElementEventMap>(type: K, listener: (this: ChartoonPlayerElement, ev: ChartoonPlayerElementEventMap[K]) => any, options?: boolean | EventListenerOptions): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'chartoon-player': ChartoonPlayerElement;
  }
}
