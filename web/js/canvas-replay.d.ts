// Declarations of canvas-replay.js: a frame's command list (the engine's numbers) replayed on
// a Canvas2D context, for a page drawing CharToon frames on a canvas of its own.

/**
 * Replays one frame's command list (web/src/canvas_commands.hpp) on `ctx`; `images[i]` is
 * what drawImage takes for the engine's image i.
 */
export declare function replay(
  ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D,
  list: ArrayLike<number>,
  images: ArrayLike<CanvasImageSource>,
): void;
