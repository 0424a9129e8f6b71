/** `\def` and `\let`: the manual's path idioms for `\stroke` and `\newpath`; other definitions skipped. */
import { readNewpathBody, readStrokeBody } from './idioms.js';
import { isLetter } from './scanner.js';
import type { Reader } from './parser.js';

// character codes as local constants: hot loops read them (imported bindings can be getters)
const BACKSLASH = 92,
  LBRACE = 123,
  RBRACE = 125;

/** `\def\cs<parameters>{body}`: `\stroke` and `\newpath` are understood, others skipped. */
export function readDefinition(r: Reader, i: number, kind: string, j: number): number {
  const s = r.src;
  if (s.charCodeAt(j) !== BACKSLASH) {
    r.warn(`\\${kind} without a control sequence to define`, i);
    return j;
  }
  const e = r.nameEnd(j);
  const name = s.slice(j + 1, e);
  let k = e;
  // parameter text (#1#2...) is short; a bounded scan keeps a run of bad \defs linear
  const limit = Math.min(r.n, e + 256);
  while (k < limit && s.charCodeAt(k) !== LBRACE && s.charCodeAt(k) !== RBRACE) k++;
  if (k >= limit && k < r.n) {
    r.warn(`\\${kind}\\${name}: no {definition} follows`, i);
    return e;
  }
  const params = s.slice(e, k).trim();
  const g = r.readGroup(k, `${kind}\\${name}`, 'definition');
  if (typeof g === 'number') return g;
  const body = s.slice(g.start, g.end);
  if ((name === 'stroke' || name === 'newpath') && params === '') {
    if (name === 'stroke') {
      const m = readStrokeBody(body);
      if (m) r.state = { ...r.state, fill: m.fill, stroke: m.stroke };
      else
        r.warn(
          `\\${kind}\\stroke{${body.trim()}} is not one of the fill and stroke idioms; the curves are drawn as before`,
          i,
        );
    } else {
      const m = readNewpathBody(body);
      if (m !== null) r.state = { ...r.state, newpath: m };
      else r.warn(`\\${kind}\\newpath{${body.trim()}} is not understood; ignored`, i);
    }
  } else if (r.pic) {
    r.warn(
      `the definition of \\${name} inside the picture is ignored${name === 'markbox' ? ' (TeX marks keep their default shape)' : ''}`,
      i,
    );
  }
  return g.next;
}

/** `\let\newpath=\relax`, `\let\stroke=\relax`. */
export function readLet(r: Reader, i: number, j: number): number {
  const s = r.src;
  if (s.charCodeAt(j) !== BACKSLASH) return j;
  const e = r.nameEnd(j);
  const name = s.slice(j + 1, e);
  let k = r.skipSpaces(e);
  if (s.charCodeAt(k) === 61) k = r.skipSpaces(k + 1);
  if (s.charCodeAt(k) !== BACKSLASH) {
    if (name === 'stroke' || name === 'newpath')
      r.warn(`\\let\\${name} to something other than \\relax is not understood; ignored`, i);
    return k;
  }
  const e2 = r.nameEnd(k);
  const target = s.slice(k + 1, e2);
  const next = isLetter(s.charCodeAt(k + 1)) ? r.skipSpaces(e2) : e2;
  if (name === 'stroke' || name === 'newpath') {
    if (target === 'relax') {
      r.state = name === 'stroke' ? { ...r.state, fill: null, stroke: false } : { ...r.state, newpath: false };
    } else {
      r.warn(`\\let\\${name}=\\${target} is not understood (only \\relax is); ignored`, i);
    }
  }
  return next;
}
