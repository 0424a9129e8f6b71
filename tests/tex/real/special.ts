/**
 * Reading back what TeX computed: the PostScript of each PSpicture's `\special{" ...}` in the
 * .ps that dvips wrote, and the curves in it (`x y moveto` then `... curveto`), so the control
 * points can be compared with the solver's. Also the page wrappers and a seeded PRNG.
 */
import { dimenToBp } from '../../../src/figure/dimen.js';
import type { Figure } from '../../../src/figure/types.js';
import { spline } from '../../../src/spline/index.js';

/** The text of every `"` special in a dvips .ps file, in page order. */
export function specials(ps: string): string[] {
  const out: string[] = [];
  const re = /@beginspecial @setspecial\n?([\s\S]*?)@endspecial/g;
  for (let m = re.exec(ps); m; m = re.exec(ps)) out.push(m[1]);
  return out;
}

/** A curve read from PostScript: its start point and 6 numbers per `curveto`. */
export interface PsCurve {
  start: [number, number];
  segs: number[];
}

/**
 * The curves of a PostScript text: every `moveto` (or `lineto`, after `\longpath`) followed by
 * at least one `curveto`. Only literal numbers count; anything else clears the stack.
 */
export function curves(code: string): PsCurve[] {
  const out: PsCurve[] = [];
  const stack: number[] = [];
  let cur: PsCurve | null = null;
  let start: [number, number] | null = null;
  for (const tok of code.split(/\s+/)) {
    if (tok === '') continue;
    if (/^[-+]?(\d+\.?\d*|\.\d+)$/.test(tok)) {
      stack.push(Number(tok));
      continue;
    }
    if ((tok === 'moveto' || tok === 'lineto') && stack.length >= 2) {
      start = [stack[stack.length - 2], stack[stack.length - 1]];
      cur = null;
    } else if (tok === 'curveto' && stack.length >= 6) {
      if (!cur) {
        if (!start) throw new Error('curves: curveto without a current point');
        cur = { start, segs: [] };
        out.push(cur);
      }
      const six = stack.slice(-6);
      cur.segs.push(...six);
      start = [six[4], six[5]];
    } else {
      cur = null;
      start = null;
    }
    stack.length = 0;
  }
  return out;
}

/** A curve as the solver's flat `x0 y0 c1x c1y c2x c2y x y ...`. */
export function curveData(c: PsCurve): number[] {
  return [...c.start, ...c.segs];
}

/** Largest |a_i - b_i| (Infinity when the lengths differ). */
export function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Infinity;
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/** The brief's tolerance of TeX's fixed-point result: 3e-4, or 3e-5 of the largest coordinate. */
export function texTolerance(coords: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < coords.length; i++) m = Math.max(m, Math.abs(coords[i]));
  return Math.max(3e-4, 3e-5 * m);
}

/** Picture size in bp. */
export function figureSizeBp(f: Figure): { w: number; h: number } {
  return { w: dimenToBp(f.width, f.unit), h: dimenToBp(f.height, f.unit) };
}

/**
 * A plain TeX (or e-TeX) document of one page exactly the picture's size, the picture's
 * lower-left corner at the page's (`\hoffset=-1in \voffset=-1in` and a papersize special).
 */
export function plainPage(body: string, wBp: number, hBp: number): string {
  return [
    '\\input pspictures.sty',
    '\\hoffset=-1in \\voffset=-1in',
    `\\special{papersize=${wBp.toFixed(4)}bp,${hBp.toFixed(4)}bp}`,
    `\\nopagenumbers \\parindent=0pt \\topskip=0pt \\hsize=${wBp.toFixed(4)}bp \\vsize=${(hBp + 10).toFixed(4)}bp`,
    '\\maxdepth=0pt \\parskip=0pt',
    body,
    '\\bye',
    '',
  ].join('\n');
}

/** The same page in LaTeX (`\usepackage{pspictures}`). */
export function latexPage(body: string, wBp: number, hBp: number): string {
  return [
    '\\documentclass{article}',
    '\\usepackage{pspictures}',
    '\\hoffset=-1in \\voffset=-1in \\oddsidemargin=0pt \\evensidemargin=0pt \\topmargin=0pt',
    '\\headheight=0pt \\headsep=0pt \\footskip=0pt \\parindent=0pt \\parskip=0pt',
    `\\textwidth=${wBp.toFixed(4)}bp \\textheight=${(hBp + 10).toFixed(4)}bp \\pagestyle{empty}`,
    '\\begin{document}',
    `\\special{papersize=${wBp.toFixed(4)}bp,${hBp.toFixed(4)}bp}\\topskip=0pt`,
    body,
    '\\end{document}',
    '',
  ].join('\n');
}

/** A curve a figure must draw: the solver's, within `tol`. */
export interface Expected {
  data: Float64Array | number[];
  tol: number;
  what: string;
}

/** The curves a figure's special must hold, in order, with the tolerance of each. */
export function expectedCurves(f: Figure, maxSplinePoints = 48): Expected[] {
  const out: Expected[] = [];
  f.items.forEach((it, i) => {
    if (it.type === 'spline') {
      const coords =
        it.kind === 'directed' && it.guides
          ? [it.guides[0], it.guides[1], ...it.points, it.guides[2], it.guides[3]]
          : it.points;
      const byMacro =
        it.parameterization === 'uniform' && it.kind !== 'parabolic' && coords.length / 2 <= maxSplinePoints;
      // precomputed: printed with 5 decimals
      out.push({
        data: spline(coords, { kind: it.kind, parameterization: it.parameterization }).data,
        tol: byMacro ? texTolerance(coords) : 6e-6,
        what: `item ${i}: ${byMacro ? '' : 'precomputed '}${it.kind} ${it.parameterization} spline of ${coords.length / 2} points`,
      });
    } else if (it.type === 'ps') {
      for (const c of curves(it.code)) out.push({ data: curveData(c), tol: 1e-9, what: `item ${i}: \\PS code` });
    }
  });
  return out;
}

export { mulberry32 } from '../../seeded-random.js';
