/**
 * The document model: a PSpicture as plain, JSON-serialisable data.
 *
 * A Figure holds what the user means (a spline is its kind and its points), never
 * what is drawn (control points): `resolve()` turns it into a Scene for the back ends.
 * Every item carries the state that was in force when it was drawn (its `style` and, when it
 * differs from the picture's, its `origin`), so items can be reordered, copied and deleted
 * without changing how the others look.
 */

/** The version of the Figure format written by this library. */
export const FIGURE_VERSION = 1;

/** TeX units, with and without `true`, plus multiples of `\PSunit`. */
export type DimenUnit =
  | 'pt'
  | 'bp'
  | 'mm'
  | 'cm'
  | 'in'
  | 'pc'
  | 'dd'
  | 'cc'
  | 'sp'
  | 'truept'
  | 'truebp'
  | 'truemm'
  | 'truecm'
  | 'truein'
  | 'truepc'
  | 'truedd'
  | 'truecc'
  | 'truesp'
  | 'PSunit';

/** A TeX dimension such as `0.5pt`, `1truecm` or `3.5\PSunit`. */
export interface Dimen {
  value: number;
  unit: DimenUnit;
}

/** A point list in the order of a PSpicture point list: `x1 y1 x2 y2 ...`. */
export type Coords = number[];

export type { SplineKind, Parameterization } from '../spline/types.js';
import type { SplineKind, Parameterization } from '../spline/types.js';
/** How the points of an item are marked: `\putPSmarks` (PostScript dots), `\putTeXmarks` (TeX characters) or `\nomarks`. */
export type MarkStyle = 'none' | 'ps' | 'tex';

/**
 * The drawing state in force for an item (resolved: no defaults left to look up).
 *
 * `fill`, `stroke`, `newpath` and `connect` express the manual's path idioms:
 * - `\def\stroke{\PS{gsave G setgray fill grestore stroke}}` is `fill: G, stroke: true`;
 *   without the final `stroke` it is `stroke: false`;
 * - `\let\newpath=\relax` (and `\subpaths`) is `newpath: false`: the item adds to the current path;
 * - `\let\stroke=\relax` (and `\subpaths`) is `stroke: false, fill: null`: nothing is painted yet;
 * - after `\longpath{x y}` the item is `connect: true`: it starts with a `lineto` from the end of
 *   the previous curve instead of a `moveto` (`\shortpaths` and `\normalpaths` end that).
 */
export interface Style {
  /** `\PSlinewidth`, default `0.5pt`. */
  lineWidth: Dimen;
  /** `\setdash{dimen}`: the dash length, or null after `\nodashes` (the default). */
  dash: Dimen | null;
  /** `\putPSmarks`, `\putTeXmarks`, `\nomarks` (the default). */
  marks: MarkStyle;
  /** `\PSmarkradius`, default `2\PSlinewidth` = `1pt`. */
  markRadius: Dimen;
  /** `\setPSarrowheadlength{dimen}`; null means the default, 10 times the line width. */
  arrowheadLength: Dimen | null;
  /** Fill gray level (0 black, 1 white) before stroking, or null for no fill. */
  fill: number | null;
  /** Whether the path is stroked. */
  stroke: boolean;
  /** Whether the item starts a new path (false: adds a subpath to the current one). */
  newpath: boolean;
  /** Whether the item joins the previous curve with a line (after `\longpath`). */
  connect: boolean;
}

interface ItemBase {
  style: Style;
  /**
   * The `\llcoords` in force for this item when it differs from the figure's `origin`:
   * the coordinates of the picture box's lower-left corner in this item's coordinates.
   */
  origin?: [number, number];
}

/** `\spline`, `\cspline`, `\dspline`, or a spline the package cannot compute (chordal, parabolic...). */
export interface SplineItem extends ItemBase {
  type: 'spline';
  kind: SplineKind;
  parameterization: Parameterization;
  /** The points the curve passes through, a_1 ... a_n. */
  points: Coords;
  /**
   * The guide points a_0 and a_{n+1} of a directed spline, `[x0, y0, xn1, yn1]`: the first
   * control point is 2a_1 - a_0 and the last is 2a_n - a_{n+1} (equations (***)).
   * Kept (and ignored) when the kind is switched away from `directed`, so switching back is lossless.
   */
  guides?: [number, number, number, number];
}

/** `\PSline` (open) and `\PScline` (closed polygon). */
export interface PolylineItem extends ItemBase {
  type: 'polyline';
  closed: boolean;
  points: Coords;
}

/** `\PScircle{x y r}`. */
export interface CircleItem extends ItemBase {
  type: 'circle';
  x: number;
  y: number;
  r: number;
}

/** `\PSarc{a1 a2}{x y r}`: counter-clockwise from angle `start` to `end`, in degrees. */
export interface ArcItem extends ItemBase {
  type: 'arc';
  x: number;
  y: number;
  r: number;
  start: number;
  end: number;
}

/** `\PSarrow{x1 y1 x2 y2}`: the tip is at (x2, y2). */
export interface ArrowItem extends ItemBase {
  type: 'arrow';
  points: [number, number, number, number];
}

/**
 * A text label. `align` is the command: `left` is `\LTX` (the text ends at the point),
 * `right` is `\RTX` (it starts there), `center` is `\CTX`, `zero` is `\TX` (a box of width zero:
 * the TeX decides with `\hss`), `rotate` is `\rotateRTX` (the box's lower-left point at the
 * point, turned clockwise by `angle` degrees).
 */
export interface LabelItem extends ItemBase {
  type: 'label';
  align: 'left' | 'right' | 'center' | 'zero' | 'rotate';
  /** The TeX material, verbatim. */
  text: string;
  x: number;
  y: number;
  /** Degrees, clockwise; only for `align: 'rotate'`. */
  angle?: number;
}

/** `\PSmark{point-list}` and `\TeXmark{point-list}`. */
export interface MarksItem extends ItemBase {
  type: 'marks';
  mark: 'ps' | 'tex';
  points: Coords;
}

/** `\PS{...}`: raw PostScript, kept verbatim. */
export interface PostScriptItem extends ItemBase {
  type: 'ps';
  code: string;
}

/** `\longpath{x y}`: starts a subpath at (x, y) that the following curves append to. */
export interface LongpathItem extends ItemBase {
  type: 'longpath';
  x: number;
  y: number;
}

/** One drawn thing of a Figure, told apart by its `type`. */
export type Item =
  SplineItem | PolylineItem | CircleItem | ArcItem | ArrowItem | LabelItem | MarksItem | PostScriptItem | LongpathItem;

/** The `type` of an Item: `spline`, `polyline`, `circle`, `arc`, `arrow`, `label`, `marks`, `postscript`, `longpath`. */
export type ItemType = Item['type'];

/** A PSpicture. */
export interface Figure {
  version: typeof FIGURE_VERSION;
  /** `\PSpicture{xdimen}{ydimen}`; usually multiples of `\PSunit`. */
  width: Dimen;
  height: Dimen;
  /** `\PSunit`, default `1bp`. */
  unit: Dimen;
  /** `\llcoords{x y}` in force from the start: the coordinates of the box's lower-left corner. */
  origin: [number, number];
  /** Items in drawing order. */
  items: Item[];
}
