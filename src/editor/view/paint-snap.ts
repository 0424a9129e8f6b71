/**
 * The snap marker on the overlay: where a dragged or placed point snapped to another item, a
 * small ring with a cross, and what it is (`end of spline 2`) beside it, in screen pixels.
 */
import type { Camera } from '../coords.js';
import type { SnapTarget } from '../state.js';

/** The marker's colour: apart from the selection's accent, as snapping is apart from selecting. */
const SNAP_COLOR = '#d9480f';

/** Paints the marker of `t` (nothing for null); leaves the context's transform at the screen's. */
export function paintSnapMarker(ctx: CanvasRenderingContext2D, t: SnapTarget | null, cam: Camera, dpr: number): void {
  if (!t) return;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const x = (t.x - cam.x) * cam.zoom,
    y = (cam.y - t.y) * cam.zoom;
  ctx.beginPath();
  ctx.arc(x, y, 5, 0, 2 * Math.PI);
  ctx.moveTo(x - 8, y);
  ctx.lineTo(x + 8, y);
  ctx.moveTo(x, y - 8);
  ctx.lineTo(x, y + 8);
  ctx.strokeStyle = SNAP_COLOR;
  ctx.lineWidth = 1.5;
  ctx.stroke();
  ctx.font = '12px system-ui, sans-serif';
  ctx.textBaseline = 'bottom';
  const tx = x + 9,
    ty = y - 6;
  // a halo so the text reads over the figure
  ctx.lineWidth = 3;
  ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.strokeText(t.what, tx, ty);
  ctx.fillStyle = SNAP_COLOR;
  ctx.fillText(t.what, tx, ty);
}
