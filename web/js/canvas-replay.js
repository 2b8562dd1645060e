// Replays a frame's command list (web/src/canvas_commands.hpp) on a Canvas2D context: the
// numbers the engine wrote, read in order. Kept apart from the player so that a page can draw
// CharToon frames on a canvas of its own.

const CLEAR = 1, SAVE = 2, RESTORE = 3, TRANSFORM = 4, FILL = 5, STROKE = 6, STROKE_FILLED = 7, IMAGE = 8;
const MOVE = 0, LINE = 1, CUBIC = 2, CLOSE = 3;

function rgba(list, k) {
  return `rgba(${list[k]},${list[k + 1]},${list[k + 2]},${list[k + 3]})`;
}

// Builds the path that starts at list[k] (its command count); returns the index after it.
function path(ctx, list, k) {
  const n = list[k++];
  ctx.beginPath();
  for (let i = 0; i < n; ++i) {
    switch (list[k++]) {
      case MOVE: ctx.moveTo(list[k], list[k + 1]); k += 2; break;
      case LINE: ctx.lineTo(list[k], list[k + 1]); k += 2; break;
      case CUBIC: ctx.bezierCurveTo(list[k], list[k + 1], list[k + 2], list[k + 3], list[k + 4], list[k + 5]); k += 6; break;
      case CLOSE: ctx.closePath(); break;
      default: throw new Error(`CharToon: unknown path command ${list[k - 1]}`);
    }
  }
  return k;
}

// `images[i]` is what ctx.drawImage takes for the engine's image i (see ChartoonPlayer).
export function replay(ctx, list, images) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  // Cairo's CAIRO_FILTER_GOOD, as the desktop draws pictures.
  ctx.imageSmoothingEnabled = true;
  ctx.imageSmoothingQuality = 'medium';
  let k = 0;
  const end = list.length;
  while (k < end) {
    const op = list[k++];
    switch (op) {
      case CLEAR:
        ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
        if (list[k + 3] > 0) {
          ctx.fillStyle = rgba(list, k);
          ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
        }
        k += 4;
        break;
      case SAVE: ctx.save(); break;
      case RESTORE: ctx.restore(); break;
      case TRANSFORM:
        ctx.transform(list[k], list[k + 1], list[k + 2], list[k + 3], list[k + 4], list[k + 5]);
        k += 6;
        break;
      case FILL:
        ctx.fillStyle = rgba(list, k);
        k = path(ctx, list, k + 4);
        ctx.fill('evenodd');
        break;
      case STROKE:
      case STROKE_FILLED: {
        ctx.strokeStyle = rgba(list, k);
        ctx.lineWidth = list[k + 4];
        k += 5;
        if (op === STROKE) k = path(ctx, list, k);
        ctx.stroke();
        break;
      }
      case IMAGE: {
        const img = images[list[k]];
        if (img) {
          ctx.save();
          ctx.transform(list[k + 1], list[k + 2], list[k + 3], list[k + 4], list[k + 5], list[k + 6]);
          ctx.globalAlpha = list[k + 7];
          ctx.beginPath();
          ctx.rect(0, 0, img.width, img.height);
          ctx.clip();
          ctx.drawImage(img, 0, 0);
          ctx.restore();
        }
        k += 8;
        break;
      }
      default:
        throw new Error(`CharToon: unknown drawing command ${op} at ${k - 1}`);
    }
  }
}
