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
export function traceScenePath(p: ScenePath, ctx: PathSink): void {
  const v = p.verbs, c = p.coords;
  let k = 0;
  for (let i = 0; i < v.length; i++) {
    switch (v[i]) {
      case Verb.Move: ctx.moveTo(c[k], c[k + 1]); k += 2; break;
      case Verb.Line: ctx.lineTo(c[k], c[k + 1]); k += 2; break;
      case Verb.Curve: ctx.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]); k += 6; break;
      case Verb.Close: ctx.closePath(); break;
      case Verb.Arc: case Verb.ArcN: {
        const ccw = v[i] === Verb.ArcN;
        const a1 = c[k + 3];
        let a2 = c[k + 4];
        if (!ccw) while (a2 < a1) a2 += 360;
        else while (a2 > a1) a2 -= 360;
        // On the flipped canvas a positive sweep is drawn with anticlockwise = false.
        ctx.arc(c[k], c[k + 1], c[k + 2], a1 * RAD, a2 * RAD, ccw);
        k += 5;
        break;
      }
    }
  }
}
