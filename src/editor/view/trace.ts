/**
 * Traces Scene paths into a Canvas 2D context (or anything with its path methods), in scene
 * coordinates: the caller's transform maps them to the screen.
 */
import { forEachSegment } from '../../figure/scene.js';
import type { SceneArc, ScenePath, SegmentSink } from '../../figure/scene.js';

/** The Canvas path methods the tracer uses (a CanvasRenderingContext2D or a Path2D). */
export interface CanvasPath {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  bezierCurveTo(a: number, b: number, c: number, d: number, e: number, f: number): void;
  closePath(): void;
  arc(x: number, y: number, r: number, a0: number, a1: number, ccw?: boolean): void;
}

const RAD = Math.PI / 180;

/**
 * The sink that forwards to a canvas path. Level of detail (with `pixel` > 0, a device pixel in
 * scene units): a cubic whose control points all lie within a pixel of its start is drawn as a
 * line, and lines shorter than half a pixel are merged into the next one (the drawing moves by
 * less than a pixel; a 10,000-point curve costs what its pixels cost).
 */
class CanvasTracer implements SegmentSink {
  ctx: CanvasPath | null = null;
  pixel = 0;
  /** The last point drawn, and a merged line's end not drawn yet. */
  private lx = 0;
  private ly = 0;
  private px = 0;
  private py = 0;
  private pending = false;

  start(ctx: CanvasPath, pixel: number): void {
    this.ctx = ctx;
    this.pixel = pixel;
    this.pending = false;
    this.lx = this.ly = 0;
  }

  /** Draws the merged line still pending, if any. */
  flush(): void {
    if (this.pending) {
      this.ctx!.lineTo(this.px, this.py);
      this.lx = this.px;
      this.ly = this.py;
      this.pending = false;
    }
  }

  moveTo(x: number, y: number): void {
    this.flush();
    this.ctx!.moveTo(x, y);
    this.lx = x;
    this.ly = y;
  }

  lineTo(x: number, y: number): void {
    const half = this.pixel * 0.5;
    if (Math.abs(x - this.lx) < half && Math.abs(y - this.ly) < half) {
      this.px = x;
      this.py = y;
      this.pending = true;
      return;
    }
    this.pending = false;
    this.ctx!.lineTo(x, y);
    this.lx = x;
    this.ly = y;
  }

  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void {
    const pixel = this.pixel;
    if (pixel > 0) {
      const sx = this.pending ? this.px : this.lx,
        sy = this.pending ? this.py : this.ly;
      const m = Math.max(
        Math.abs(c1x - sx),
        Math.abs(c1y - sy),
        Math.abs(c2x - sx),
        Math.abs(c2y - sy),
        Math.abs(x - sx),
        Math.abs(y - sy),
      );
      if (m < pixel) {
        this.lineTo(x, y);
        return;
      }
      this.flush();
      this.lx = x;
      this.ly = y;
    }
    this.ctx!.bezierCurveTo(c1x, c1y, c2x, c2y, x, y);
  }
  bezierCurves(c: Float64Array, from: number, to: number): void {
    for (let k = from; k < to; k += 6) this.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]);
  }

  closePath(): void {
    this.flush();
    this.ctx!.closePath();
  }

  /**
   * The transform flips y (scene y is up), so angles increasing in scene space run
   * counter-clockwise on screen, as PostScript's `arc` does: `arc` is the canvas arc with
   * increasing angles (anticlockwise = false), `arcn` with decreasing ones. The canvas draws
   * the line from the current point to the start itself, as PostScript does.
   */
  arc(a: SceneArc): void {
    this.flush();
    this.ctx!.arc(a.cx, a.cy, a.r, a.a1 * RAD, a.end * RAD, a.clockwise);
    this.lx = a.x1;
    this.ly = a.y1;
  }
}

const tracer = new CanvasTracer();

/**
 * Adds a Scene path to a canvas path, with level of detail when `pixel` (a device pixel in scene
 * units) is given.
 */
export function traceScenePath(p: ScenePath, ctx: CanvasPath, pixel = 0): void {
  tracer.start(ctx, pixel);
  forEachSegment(p, tracer);
  tracer.flush();
  tracer.ctx = null;
}
