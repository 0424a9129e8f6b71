/**
 * Traces Scene paths into a Canvas 2D context (or anything with its path methods), in scene
 * coordinates: the caller's transform maps them to the screen.
 */
import { Verb } from '../../figure/scene.js';
import type { ScenePath } from '../../figure/scene.js';

/** The Canvas path methods the tracer uses (a CanvasRenderingContext2D or a Path2D). */
export interface PathSink {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  bezierCurveTo(a: number, b: number, c: number, d: number, e: number, f: number): void;
  closePath(): void;
  arc(x: number, y: number, r: number, a0: number, a1: number, ccw?: boolean): void;
}

const RAD = Math.PI / 180;

/**
 * Adds a Scene path to a sink. The transform flips y (scene y is up), so angles increasing in
 * scene space run counter-clockwise on screen, as PostScript's `arc` does: `arc` is the canvas
 * arc with increasing angles, `arcn` with decreasing ones.
 */
export function traceScenePath(p: ScenePath, ctx: PathSink, pixel = 0): void {
  const v = p.verbs,
    c = p.coords;
  let k = 0;
  // Level of detail: a cubic whose control points all lie within a device pixel of its start
  // is drawn as a line, and lines shorter than half a pixel are merged into the next one
  // (the drawing moves by less than a pixel; a 10,000-point curve costs what its pixels cost).
  const lod = pixel > 0;
  let lx = 0,
    ly = 0,
    px = 0,
    py = 0,
    pending = false;
  const flush = () => {
    if (pending) {
      ctx.lineTo(px, py);
      lx = px;
      ly = py;
      pending = false;
    }
  };
  const lineish = (x: number, y: number) => {
    if (Math.abs(x - lx) < pixel * 0.5 && Math.abs(y - ly) < pixel * 0.5) {
      px = x;
      py = y;
      pending = true;
      return;
    }
    pending = false;
    ctx.lineTo(x, y);
    lx = x;
    ly = y;
  };
  for (let i = 0; i < v.length; i++) {
    switch (v[i]) {
      case Verb.Move:
        flush();
        ctx.moveTo(c[k], c[k + 1]);
        lx = c[k];
        ly = c[k + 1];
        k += 2;
        break;
      case Verb.Line:
        if (lod) lineish(c[k], c[k + 1]);
        else ctx.lineTo(c[k], c[k + 1]);
        k += 2;
        break;
      case Verb.Curve: {
        if (lod) {
          const sx = pending ? px : lx,
            sy = pending ? py : ly;
          const m = Math.max(
            Math.abs(c[k] - sx),
            Math.abs(c[k + 1] - sy),
            Math.abs(c[k + 2] - sx),
            Math.abs(c[k + 3] - sy),
            Math.abs(c[k + 4] - sx),
            Math.abs(c[k + 5] - sy),
          );
          if (m < pixel) {
            lineish(c[k + 4], c[k + 5]);
            k += 6;
            break;
          }
          flush();
          lx = c[k + 4];
          ly = c[k + 5];
        }
        ctx.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]);
        k += 6;
        break;
      }
      case Verb.Close:
        flush();
        ctx.closePath();
        break;
      case Verb.Arc:
      case Verb.ArcN: {
        const ccw = v[i] === Verb.ArcN;
        const a1 = c[k + 3];
        let a2 = c[k + 4];
        if (!ccw) while (a2 < a1) a2 += 360;
        else while (a2 > a1) a2 -= 360;
        // On the flipped canvas a positive sweep is drawn with anticlockwise = false.
        flush();
        ctx.arc(c[k], c[k + 1], c[k + 2], a1 * RAD, a2 * RAD, ccw);
        lx = c[k] + c[k + 2] * Math.cos(a2 * RAD);
        ly = c[k + 1] + c[k + 2] * Math.sin(a2 * RAD);
        k += 5;
        break;
      }
    }
  }
  flush();
}
