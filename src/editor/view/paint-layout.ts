/**
 * A label drawn from its layout on the canvas: the same box, glyphs and rules as the SVG and
 * EPS back ends, placed by the same geometry (`\LTX \RTX \CTX \TX`, `\rotateRTX`), each glyph
 * in device pixels at its font size, in the faces of label-faces.ts.
 */
import { UNKNOWN_COLOR } from '../../figure/label-layout/faces.js';
import { labelFrame } from '../../figure/label-layout/geometry.js';
import type { LabelLayout } from '../../figure/label-layout/layout.js';
import type { Scene, SceneLabel } from '../../figure/scene.js';
import type { Camera } from '../coords.js';
import { builtinMetrics } from '../../figure/label-layout/metrics.js';
import { canvasGlyph, FITTED } from './label-faces.js';

/**
 * Paints `layout` of label `el`; the context's transform puts the label's point at the origin
 * in device pixels (turned with the label), `px` device pixels to a scene unit.
 */
export function paintLayout(
  ctx: CanvasRenderingContext2D,
  scene: Scene,
  el: SceneLabel,
  layout: LabelLayout,
  px: number,
): void {
  const { k, dx, dy } = labelFrame(el, layout, scene.unitBp);
  const s = k * px; // device pixels per pt
  let font = '',
    color = '';
  for (const g of layout.glyphs) {
    const c = canvasGlyph(g.face, g.ch);
    const f = `${c.before}${g.size * s}${c.after}`;
    if (f !== font) ctx.font = font = f;
    const fill = g.unknown ? UNKNOWN_COLOR : '#000';
    if (fill !== color) ctx.fillStyle = color = fill;
    const x = (g.x + dx) * s,
      y = -(g.y + dy) * s;
    const sx = g.sx ?? 1,
      sy = g.sy ?? 1;
    const ink = g.face === 'math' && FITTED.has(g.ch) ? builtinMetrics.glyph('math', g.ch) : null;
    if (ink) {
      // the drawn ink stretched onto the layout's ink box (device pixels, y down)
      const m = ctx.measureText(c.text);
      const w = m.actualBoundingBoxLeft + m.actualBoundingBoxRight,
        h = m.actualBoundingBoxAscent + m.actualBoundingBoxDescent;
      const px = g.size * s;
      const kx = ((ink.right - ink.left) * px * sx) / (w || 1),
        ky = ((ink.top - ink.bottom) * px * sy) / (h || 1);
      ctx.save();
      ctx.transform(
        kx,
        0,
        0,
        ky,
        x + ink.left * px * sx + kx * m.actualBoundingBoxLeft,
        y - ink.top * px * sy + ky * m.actualBoundingBoxAscent,
      );
      ctx.fillText(c.text, 0, 0);
      ctx.restore();
    } else if (sx === 1 && sy === 1 && c.slant === 0) ctx.fillText(c.text, x, y);
    else {
      ctx.save();
      ctx.transform(sx, 0, -c.slant * sx, sy, x, y);
      ctx.fillText(c.text, 0, 0);
      ctx.restore();
    }
  }
  if (color !== '#000') ctx.fillStyle = '#000';
  for (const r of layout.rules) {
    // a rule never thinner than most of a device pixel, so a fraction bar stays when zoomed out
    const h = Math.max(r.height * s, 0.75);
    ctx.fillRect((r.x + dx) * s, -(r.y + r.height + dy) * s, r.width * s, h);
  }
}

/**
 * Whether label `el`'s `layout` can put ink on a canvas of CSS size `w` x `h`: its box (turned with
 * it) on the screen, with a margin of an em (`em` scene units) for ink beyond the box (an italic's
 * overhang, an accent). A zoomed-in view of a figure of many labels paints only those it shows.
 */
export function layoutOnCanvas(
  scene: Scene,
  el: SceneLabel,
  layout: LabelLayout,
  cam: Camera,
  w: number,
  h: number,
  em: number,
): boolean {
  const q = labelFrame(el, layout, scene.unitBp).extent;
  let x0 = Infinity,
    x1 = -Infinity,
    y0 = Infinity,
    y1 = -Infinity;
  for (let i = 0; i < 4; i++) {
    const [x, y] = q[i];
    x0 = Math.min(x0, x);
    x1 = Math.max(x1, x);
    y0 = Math.min(y0, y);
    y1 = Math.max(y1, y);
  }
  // screen x = (x - cam.x) * zoom, screen y = (cam.y - y) * zoom
  return (
    (x1 + em - cam.x) * cam.zoom >= 0 &&
    (x0 - em - cam.x) * cam.zoom <= w &&
    (cam.y - y0 + em) * cam.zoom >= 0 &&
    (cam.y - y1 - em) * cam.zoom <= h
  );
}
