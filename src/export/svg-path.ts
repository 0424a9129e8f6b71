/**
 * SVG path data of a ScenePath, numbers exactly as the other back ends print them.
 * @internal
 */
import type { SceneArc, SegmentSink } from '../figure/scene.js';
import type { TextBuffer } from '../figure/text-buffer.js';

const DEG = Math.PI / 180;

/**
 * Writes `M x y L x y C c1x c1y c2x c2y x y Z` into a buffer; a PostScript arc becomes `L` (or
 * `M`, with no current point) to its start, then `A` pieces of at most 180 degrees (a sweep of
 * more than a turn is drawn as the full circle).
 */
export class SvgPathSink implements SegmentSink {
  constructor(private readonly b: TextBuffer) {}

  moveTo(x: number, y: number): void {
    this.b.char(77).num(x, 32).num(y);
  }
  lineTo(x: number, y: number): void {
    this.b.char(76).num(x, 32).num(y);
  }
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void {
    this.b.char(67).num(c1x, 32).num(c1y, 32).num(c2x, 32).num(c2y, 32).num(x, 32).num(y);
  }
  bezierCurves(c: Float64Array, from: number, to: number): void {
    for (let k = from; k < to; k += 6) this.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]);
  }
  closePath(): void {
    this.b.char(90);
  }
  arc(a: SceneArc): void {
    const b = this.b;
    b.char(a.connected ? 76 : 77)
      .num(a.x0, 32)
      .num(a.y0);
    const n = Math.ceil(Math.abs(a.sweep) / 180 - 1e-9);
    for (let j = 1; j <= n; j++) {
      const t = (a.a1 + (a.sweep * j) / n) * DEG;
      b.char(65)
        .num(a.r, 32)
        .num(a.r)
        .ascii(a.clockwise ? ' 0 0 0 ' : ' 0 0 1 ')
        .num(a.cx + a.r * Math.cos(t), 32)
        .num(a.cy + a.r * Math.sin(t));
    }
  }
}
