/**
 * The comment block the writer puts around a spline the macros cannot compute (a chordal,
 * centripetal or parabolic one, or one with more points than the package holds):
 *
 * ```
 * %pspictures-spline kind=natural parameterization=chordal
 * %pspictures-points 0 1 3 2 4 5
 * %pspictures-points 8 2 10 0
 * %pspictures-guides -1 0 11 0          (only when the spline keeps guide points)
 * \newpath\PS{0 1 moveto
 * 1.2619 1.006 2.5238 1.0119 3 2 curveto
 * ...}\stroke
 * \PSmark{0 1 3 2 4 5 8 2 10 0}         (only under \putPSmarks / \putTeXmarks)
 * %pspictures-end
 * ```
 *
 * TeX ignores the comments and draws the computed Bezier curve with the current style; the
 * reader takes the comments back as one spline item and skips the code. A lone
 * `%pspictures-guides` line before `\spline` or `\cspline` keeps the guide points of a spline
 * switched away from `directed`.
 */
import type { Parameterization, SplineKind } from '../figure/types.js';

export const BLOCK_START = '%pspictures-spline';
export const BLOCK_POINTS = '%pspictures-points';
export const BLOCK_GUIDES = '%pspictures-guides';
export const BLOCK_END = '%pspictures-end';

const KINDS: readonly string[] = ['natural', 'closed', 'directed', 'parabolic'];
const PARAMS: readonly string[] = ['uniform', 'chordal', 'centripetal'];

/** Reads `kind=... parameterization=...` of a block's first line, or an error message. */
export function readBlockHeader(rest: string): { kind: SplineKind; parameterization: Parameterization } | string {
  let kind: string | undefined;
  let parameterization: string | undefined;
  for (const word of rest.trim().split(/\s+/)) {
    if (word === '') continue;
    const eq = word.indexOf('=');
    const key = word.slice(0, eq);
    const value = word.slice(eq + 1);
    if (key === 'kind') kind = value;
    else if (key === 'parameterization') parameterization = value;
    else return `unknown field "${word}"`;
  }
  if (!kind || !KINDS.includes(kind)) return `kind must be one of ${KINDS.join(', ')}, got ${kind ?? 'nothing'}`;
  if (!parameterization || !PARAMS.includes(parameterization)) {
    return `parameterization must be one of ${PARAMS.join(', ')}, got ${parameterization ?? 'nothing'}`;
  }
  return { kind: kind as SplineKind, parameterization: parameterization as Parameterization };
}

/**
 * Reads the numbers of a `%pspictures-points` or `-guides` line (from `start` to `end` of `s`)
 * into `into`; false if a word is not a decimal number.
 */
export function readCommentNumbers(s: string, start: number, end: number, into: number[]): boolean {
  let i = start;
  while (i < end) {
    let c = s.charCodeAt(i);
    if (c === 32 || c === 9 || c === 13) {
      i++;
      continue;
    }
    const j = i;
    let negative = false;
    if (c === 45 || c === 43) {
      negative = c === 45;
      c = s.charCodeAt(++i);
    }
    let digits = 0;
    let decimals = 0;
    let mantissa = 0;
    while (c >= 48 && c <= 57) {
      mantissa = mantissa * 10 + (c - 48);
      digits++;
      c = s.charCodeAt(++i);
    }
    if (c === 46) {
      c = s.charCodeAt(++i);
      while (c >= 48 && c <= 57) {
        mantissa = mantissa * 10 + (c - 48);
        digits++;
        decimals++;
        c = s.charCodeAt(++i);
      }
    }
    if (digits === 0 || (i < end && c !== 32 && c !== 9 && c !== 13)) return false;
    // mantissa / 10^decimals is one correctly rounded division: it equals Number(text)
    let v = digits <= 15 ? mantissa / POW10[decimals] : Number(s.slice(j, i));
    if (negative && digits <= 15) v = -v;
    into.push(v === 0 ? 0 : v);
  }
  return true;
}

const POW10: readonly number[] = Array.from({ length: 23 }, (_, i) => Number('1e' + i));
