/**
 * The shapes the package draws besides the curves: arrowheads and marks.
 *
 * Geometry (the macro package `public/pspictures.sty` draws exactly the same):
 * - **Arrowhead** of `\PSarrow{x1 y1 x2 y2}`: a filled triangle (current gray, nonzero fill, not
 *   stroked) with its tip T at (x2, y2), length L = the arrowhead length (default 10 times
 *   `\PSlinewidth`) along the arrow and half-width L/3 at its base: with u the unit vector from
 *   (x1, y1) to T and n = (-u_y, u_x), the corners are T, T - L u + (L/3) n, T - L u - (L/3) n.
 *   PostScript: `newpath Tx Ty moveto c1x c1y lineto c2x c2y lineto closepath fill`.
 *   The shaft is the line from (x1, y1) to the base centre T - L u (none if the arrow is not
 *   longer than L), stroked like any curve.
 * - **PS mark** (`\putPSmarks`, `\PSmark`): a filled circle of radius `\PSmarkradius` in the
 *   current gray: `newpath x y r 0 360 arc closepath fill`.
 * - **TeX mark** (`\putTeXmarks`, `\TeXmark`): the `\markbox`, a black filled square of side
 *   4 `\PSlinewidth` (the PS mark's diameter at the defaults: 2pt for 0.5pt lines) centred on
 *   the point: `newpath x-h y-h moveto x+h y-h lineto x+h y+h lineto x-h y+h lineto closepath fill`
 *   with h = 2 `\PSlinewidth`. TeX rules are black whatever the PostScript gray.
 * @internal
 */
import { Verb } from './scene.js';
import type { ScenePath } from './scene.js';

/** The half-width of an arrowhead as a fraction of its length. */
export const ARROWHEAD_HALF_WIDTH = 1 / 3;

/** The side of the TeX mark square in multiples of `\PSlinewidth`. */
export const TEX_MARK_SIDE = 4;

/** The arrowhead triangle [tip, corner, corner] and the base centre where the shaft ends. */
export function arrowhead(
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  length: number,
): { corners: number[]; base: [number, number]; shaft: boolean } {
  const dx = x2 - x1;
  const dy = y2 - y1;
  const d = Math.hypot(dx, dy);
  const ux = dx / d;
  const uy = dy / d;
  const bx = x2 - length * ux;
  const by = y2 - length * uy;
  const w = length * ARROWHEAD_HALF_WIDTH;
  return {
    corners: [x2, y2, bx - w * uy, by + w * ux, bx + w * uy, by - w * ux],
    base: [bx, by],
    shaft: d > length,
  };
}

/** A filled polygon path (Move, Lines, Close). */
export function filledPolygon(coords: number[], gray: number, item: number, role: ScenePath['role']): ScenePath {
  const verbs: number[] = [Verb.Move];
  for (let i = 2; i < coords.length; i += 2) verbs.push(Verb.Line);
  verbs.push(Verb.Close);
  return {
    type: 'path',
    verbs: Uint8Array.from(verbs),
    coords: Float64Array.from(coords),
    fill: { gray, rule: 'nonzero' },
    stroke: null,
    item,
    role,
  };
}

/** A PS mark: a filled circle of radius r. */
export function psMark(x: number, y: number, r: number, gray: number, item: number): ScenePath {
  return {
    type: 'path',
    verbs: Uint8Array.of(Verb.Arc, Verb.Close),
    coords: Float64Array.of(x, y, r, 0, 360),
    fill: { gray, rule: 'nonzero' },
    stroke: null,
    item,
    role: 'psmark',
  };
}

/** A TeX mark: a black square of side `side` centred on the point. */
export function texMark(x: number, y: number, side: number, item: number): ScenePath {
  const h = side / 2;
  return filledPolygon([x - h, y - h, x + h, y - h, x + h, y + h, x - h, y + h], 0, item, 'texmark');
}
