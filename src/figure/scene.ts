/**
 * The Scene: what a Figure draws, resolved for the back ends.
 *
 * All coordinates are in picture units (multiples of `\PSunit`) in the figure's own coordinate
 * system (the one whose box lower-left corner is `figure.origin`); items drawn under another
 * `\llcoords` are translated into it by `resolve()`. y points up, as in the picture.
 * Every back end (canvas, SVG, PostScript, EPS, TikZ) draws a Scene and nothing else, so they
 * agree on geometry to the last printed digit.
 */
import type { LabelLayout } from './label-layout/layout.js';

/**
 * Path verbs, one per entry of `ScenePath.verbs`; each takes `VERB_ARITY[verb]` coords:
 * - `Move` x y; `Line` x y; `Curve` c1x c1y c2x c2y x y; `Close` (none);
 * - `Arc` cx cy r a1 a2: PostScript `arc` (counter-clockwise, degrees; a2 below a1 is raised
 *   by multiples of 360); like PostScript, it draws a line from the current point to the arc's
 *   start when there is a current point, and otherwise starts a subpath there;
 * - `ArcN` cx cy r a1 a2: PostScript `arcn`, the same clockwise (a2 above a1 is lowered by 360s).
 */
export const Verb = { Move: 0, Line: 1, Curve: 2, Close: 3, Arc: 4, ArcN: 5 } as const;
export type Verb = (typeof Verb)[keyof typeof Verb];

/** Number of coordinates each verb consumes. */
export const VERB_ARITY: readonly number[] = [2, 2, 6, 0, 5, 5];

/** How a path is stroked. */
export interface SceneStroke {
  /** Line width in picture units. */
  width: number;
  /** Dash pattern in picture units (PostScript `setdash` array), or null for solid. */
  dash: number[] | null;
  /** The `setdash` offset in picture units (absent means 0). */
  dashOffset?: number;
  /** Gray level, 0 black ... 1 white. */
  gray: number;
}

/** How a path is filled. */
export interface SceneFill {
  /** Gray level, 0 black ... 1 white. */
  gray: number;
  /** PostScript's `fill` (nonzero winding) or `eofill` (even-odd). */
  rule: 'nonzero' | 'evenodd';
}

/** A painted path. Fill (if any) is painted first, then the stroke (if any). */
export interface ScenePath {
  type: 'path';
  verbs: Uint8Array;
  coords: Float64Array;
  fill: SceneFill | null;
  stroke: SceneStroke | null;
  /** The index of the Figure item that made this (the last one, for a combined path). */
  item: number;
  /** What drew it: a curve, an arrowhead, a PS mark (filled circle) or a TeX mark (filled square). */
  role: 'curve' | 'arrowhead' | 'psmark' | 'texmark';
}

/** A text label, positioned as TeX would set it. */
export interface SceneLabel {
  type: 'label';
  x: number;
  y: number;
  /** The TeX material, verbatim. */
  tex: string;
  /** A readable plain-text rendering of it (math symbols as Unicode, commands dropped). */
  text: string;
  /** Where the anchor point lies along the text: its start, middle or end. */
  anchor: 'start' | 'middle' | 'end';
  /** Vertical placement: centred on the point, or baseline through it (`\rotateRTX`). */
  baseline: 'middle' | 'baseline';
  /** Clockwise rotation about the anchor point, in degrees. */
  rotate: number;
  item: number;
  /** The command that placed it (`\LTX` left, `\RTX` right, `\CTX` center, `\TX` zero, `\rotateRTX` rotate). */
  align?: 'left' | 'right' | 'center' | 'zero' | 'rotate';
  /** Its layout (box and glyphs, pt), once `layoutScene` has set it. */
  layout?: LabelLayout;
}

/** PostScript the resolver could not interpret: passed through to PostScript and EPS only. */
export interface SceneRaw {
  type: 'raw';
  code: string;
  /** Translation of the coordinates the code uses into the scene's. */
  dx: number;
  dy: number;
  item: number;
}

/** One element of a Scene, in drawing order: a path, a label or raw PostScript. */
export type SceneElement = ScenePath | SceneLabel | SceneRaw;

/**
 * The size of the labels' font in picture units: TeX sets them in its default 10pt (the
 * back ends and the editor's canvas and hit testing all use this size).
 *
 * @example labelFontSize(resolve(figure)) // 0.3514 for \PSunit=1truecm
 */
export function labelFontSize(scene: Pick<Scene, 'unitBp'>): number {
  return (10 * 72) / 72.27 / scene.unitBp;
}

/** Something of the Figure that `resolve()` could not draw as written, and why. */
export interface SceneWarning {
  /** The index of the item in `figure.items`. */
  item: number;
  /** What was dropped or changed. */
  message: string;
}

/** What is drawn: the result of `resolve(figure)`, the input of every back end. */
export interface Scene {
  /** The picture box: lower-left corner (x, y) and size, in picture units. */
  box: { x: number; y: number; width: number; height: number };
  /** `\PSunit` in PostScript points (bp). */
  unitBp: number;
  elements: SceneElement[];
  warnings: SceneWarning[];
}

/**
 * An arc as `forEachSegment` hands it to a sink: PostScript's `arc` or `arcn`, normalised once
 * here for every back end. The object is reused from one arc to the next: read it during the
 * call, do not keep it.
 */
export interface SceneArc {
  /** The centre and the radius. */
  cx: number;
  cy: number;
  r: number;
  /** The angles as the path holds them (PostScript's operands), in degrees. */
  a1: number;
  a2: number;
  /** `arcn` (clockwise) rather than `arc`. */
  clockwise: boolean;
  /** The end angle PostScript reaches: a2 moved by whole turns to lie at or after a1 (clockwise: at or before). */
  end: number;
  /** The angle swept, `end - a1` (negative clockwise), at most one turn: what a stroke or fill shows. */
  sweep: number;
  /** The start point (at a1) and the end point (at `end`). */
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  /**
   * Whether a current point comes before the arc: PostScript then draws a line from it to the
   * arc's start; otherwise the arc starts a subpath there.
   */
  connected: boolean;
}

/** What `forEachSegment` draws into: the Canvas path methods (d3's context), with PostScript arcs. */
export interface SegmentSink {
  /** Starts a subpath at (x, y). */
  moveTo(x: number, y: number): void;
  /** A straight line from the current point to (x, y). */
  lineTo(x: number, y: number): void;
  /** A cubic Bezier segment from the current point, with control points c1 and c2, to (x, y). */
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void;
  /**
   * Optional: a run of consecutive Bezier segments in one call, `coords[from ... to)` holding
   * c1x c1y c2x c2y x y for each (a spline's path is one run). With it, `forEachSegment` calls
   * this once per run instead of `bezierCurveTo` per segment. It is for speed only: a sink's own
   * loop calling its own `bezierCurveTo` is inlined, while the walker's one call site, once it has
   * met more than four kinds of sink (an editor session does), makes a slow generic call for
   * each segment, with six numbers to box.
   */
  bezierCurves?(coords: Float64Array, from: number, to: number): void;
  /** An arc, with its line from the current point to its start when `arc.connected` (not drawn before it). */
  arc(arc: SceneArc): void;
  /** Closes the subpath with a line back to its start. */
  closePath(): void;
}

const DEG = Math.PI / 180;

/**
 * Fills `a` with an arc's geometry: PostScript's `arc` raises an end angle below the start by
 * whole turns (`arcn` lowers one above it), so `end - a1` is the sweep it draws.
 * @internal `resolve()`'s path machine and `forEachSegment` share it
 */
export function normalizeArc(
  a: SceneArc,
  cx: number,
  cy: number,
  r: number,
  a1: number,
  a2: number,
  clockwise: boolean,
  connected: boolean,
): SceneArc {
  let end = a2;
  if (!clockwise && end < a1) end += 360 * Math.ceil((a1 - end) / 360);
  else if (clockwise && end > a1) end -= 360 * Math.ceil((end - a1) / 360);
  const sweep = end - a1;
  a.cx = cx;
  a.cy = cy;
  a.r = r;
  a.a1 = a1;
  a.a2 = a2;
  a.clockwise = clockwise;
  a.end = end;
  a.sweep = sweep > 360 ? 360 : sweep < -360 ? -360 : sweep;
  a.x0 = cx + r * Math.cos(a1 * DEG);
  a.y0 = cy + r * Math.sin(a1 * DEG);
  a.x1 = cx + r * Math.cos(end * DEG);
  a.y1 = cy + r * Math.sin(end * DEG);
  a.connected = connected;
  return a;
}

/** A SceneArc to be filled by `normalizeArc` (a machine or a walk keeps one and reuses it). @internal */
export function sceneArc(): SceneArc {
  return normalizeArc({} as SceneArc, 0, 0, 0, 0, 0, false, false);
}

const scratchArc = sceneArc();

/**
 * Walks a path's verbs into a sink, segment by segment, as d3's curves draw into a context:
 * every back end, the canvas and hit testing are sinks, so a path's verbs are decoded here only.
 *
 * @throws RangeError for a verb that is not a `Verb`
 * @example forEachSegment(path, { moveTo, lineTo, bezierCurveTo, arc: (a) => lineTo(a.x1, a.y1), closePath })
 */
export function forEachSegment(path: ScenePath, sink: SegmentSink): void {
  const verbs = path.verbs,
    c = path.coords;
  let k = 0;
  let current = false;
  for (let i = 0; i < verbs.length; i++) {
    switch (verbs[i]) {
      case Verb.Move:
        sink.moveTo(c[k], c[k + 1]);
        k += 2;
        current = true;
        break;
      case Verb.Line:
        sink.lineTo(c[k], c[k + 1]);
        k += 2;
        break;
      case Verb.Curve:
        if (sink.bezierCurves) {
          let j = i + 1;
          while (j < verbs.length && verbs[j] === Verb.Curve) j++;
          sink.bezierCurves(c, k, k + 6 * (j - i));
          k += 6 * (j - i);
          i = j - 1;
        } else {
          sink.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]);
          k += 6;
        }
        break;
      case Verb.Close:
        sink.closePath();
        break;
      case Verb.Arc:
      case Verb.ArcN:
        sink.arc(
          normalizeArc(scratchArc, c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], verbs[i] === Verb.ArcN, current),
        );
        k += 5;
        current = true;
        break;
      default:
        throw new RangeError(`a ScenePath holds an unknown verb ${verbs[i]} (verbs[${i}])`);
    }
  }
}
