/**
 * The manual's path idioms: what a `\def\stroke{...}` or `\def\newpath{...}` body means
 * as Style fields, and the TeX the writer uses for each Style.
 */
import { formatNumber } from '../figure/number.js';

/** The fill and stroke a `\stroke` body means. */
export interface StrokeMeaning {
  fill: number | null;
  stroke: boolean;
}

/**
 * Reads the body of `\def\stroke{...}`: `\PS{stroke}` (the default),
 * `\PS{gsave G setgray fill grestore stroke}` (filled with gray G, then stroked),
 * the same without `stroke` (filled only), `\PS{fill}` (filled black), `\PS{gsave fill grestore
 * stroke}`, or an empty body / `\relax` (nothing painted). Anything else: null.
 */
export function readStrokeBody(body: string): StrokeMeaning | null {
  const ps = psWords(body);
  if (ps === null) return null;
  const w = ps.join(' ');
  if (w === 'stroke') return { fill: null, stroke: true };
  if (w === '') return { fill: null, stroke: false };
  if (w === 'fill') return { fill: 0, stroke: false };
  if (w === 'gsave fill grestore stroke') return { fill: 0, stroke: true };
  if (w === 'gsave fill grestore') return { fill: 0, stroke: false };
  if (ps.length === 5 || ps.length === 6) {
    const [a, g, b, c, d, e] = ps;
    const gray = Number(g);
    if (
      a === 'gsave' &&
      b === 'setgray' &&
      c === 'fill' &&
      d === 'grestore' &&
      /^[-+]?(\d+\.?\d*|\.\d+)$/.test(g) &&
      gray >= 0 &&
      gray <= 1 &&
      (e === undefined || e === 'stroke')
    ) {
      return { fill: gray, stroke: e === 'stroke' };
    }
  }
  return null;
}

/** Reads the body of `\def\newpath{...}`: `\PS{newpath}` is true, an empty body false. */
export function readNewpathBody(body: string): boolean | null {
  const ps = psWords(body);
  if (ps === null) return null;
  const w = ps.join(' ');
  if (w === 'newpath') return true;
  if (w === '') return false;
  return null;
}

/** The PostScript words of a body `\PS{...}` (or of an empty body or `\relax`), else null. */
function psWords(body: string): string[] | null {
  const t = body.trim();
  if (t === '' || t === '\\relax') return [];
  const m = /^\\PS\s*\{([^{}]*)\}\s*$/.exec(t);
  if (!m) return null;
  return m[1].split(/\s+/).filter((x) => x !== '');
}

/** The PostScript that `\stroke` expands to for a fill and stroke ('' for nothing). */
export function strokeCode(fill: number | null, stroke: boolean, precision = 5): string {
  if (fill === null) return stroke ? 'stroke' : '';
  const f = `gsave ${formatNumber(fill, precision)} setgray fill grestore`;
  return stroke ? `${f} stroke` : f;
}

/** The TeX that makes `\stroke` mean a fill and stroke. */
export function strokeDefinition(fill: number | null, stroke: boolean, precision = 5): string {
  if (fill === null && !stroke) return '\\let\\stroke=\\relax';
  return `\\def\\stroke{\\PS{${strokeCode(fill, stroke, precision)}}}`;
}

/** The TeX that makes `\newpath` start a new path or not. */
export function newpathDefinition(newpath: boolean): string {
  return newpath ? '\\def\\newpath{\\PS{newpath}}' : '\\let\\newpath=\\relax';
}
