/**
 * Numbers and dimensions as TeX reads them from expanded tokens (The TeXbook, ch. 10 and 24;
 * tex.web sections 440-458): signs, decimal constants with `.` or `,`, `"hex`, `'octal` and
 * `` `c `` integers, registers, internal dimensions as units (`2\figbredde`, `3\PSunit`),
 * `em` and `ex` (of 10pt Computer Modern), `true` units; and the internal quantities a
 * document can read without setting them (`\hsize`, `\textwidth`, ...), with the value
 * assumed.
 */
import type { Dimen, DimenUnit } from '../figure/types.js';
import { UNIT_RATIOS, dimenToSp } from '../figure/dimen.js';
import type { Expander } from './expander.js';
import { EOF } from './input.js';
import type { Pos } from './reader-state.js';
import { isLetter } from './scanner.js';
import { MAX_COORDINATE } from '../figure/validate.js';
import { CAT_LETTER, CAT_OTHER, CS_BASE, END_OF_ARG, catOf, codeOf, isCs, isOther, isSpaceToken } from './tokens.js';

/** A dimension read: its value as a Dimen (as written where it can be), in sp, and how it was written. */
export interface ScannedDimen {
  dimen: Dimen;
  sp: number;
  raw: { value: number; unit: string } | null;
}

/** A reading that failed: the message and where. */
export interface ScanError {
  error: string;
  at: Pos;
}

/** An internal quantity: the value of a register or parameter. */
export type Internal = { type: 'count'; value: number } | { type: 'dimen'; value: Dimen; sp: number; name: string };

/** `em` and `ex` of cmr10 in sp (plain TeX's and LaTeX's 10pt font: `\the\fontdimen6\tenrm`). */
const EM_SP = 655361;
const EX_SP = 282168;
const FONT_UNITS: ReadonlyArray<readonly [string, number]> = [
  ['em', EM_SP],
  ['ex', EX_SP],
];

/** Values of the layout parameters a document reads without setting them: plain TeX's, LaTeX's article. */
const ASSUMED: Readonly<Record<string, { plain: Dimen; latex: Dimen }>> = {
  hsize: { plain: { value: 6.5, unit: 'in' }, latex: { value: 345, unit: 'pt' } },
  vsize: { plain: { value: 8.9, unit: 'in' }, latex: { value: 550, unit: 'pt' } },
  textwidth: { plain: { value: 6.5, unit: 'in' }, latex: { value: 345, unit: 'pt' } },
  textheight: { plain: { value: 8.9, unit: 'in' }, latex: { value: 550, unit: 'pt' } },
  linewidth: { plain: { value: 6.5, unit: 'in' }, latex: { value: 345, unit: 'pt' } },
  columnwidth: { plain: { value: 6.5, unit: 'in' }, latex: { value: 345, unit: 'pt' } },
};

/** The layout parameters above. */
export const LAYOUT_PARAMETERS: readonly string[] = Object.keys(ASSUMED);

/** Whether `name` is one of the layout parameters above. */
export function isLayoutParameter(name: string): boolean {
  return Object.prototype.hasOwnProperty.call(ASSUMED, name);
}

/** The digit 0-9 of a token of category 12, else -1. */
function digit(t: number): number {
  const d = t - CAT_OTHER * 2 ** 21 - 48;
  return d >= 0 && d <= 9 ? d : -1;
}

/**
 * The value of the internal quantity `t` (a control sequence), or null if it is none: the
 * document's registers, `\count`/`\dimen`/`\skip` n, `\PSunit` and the other package
 * registers, the layout parameters (assumed values, said once each).
 */
export function internal(ex: Expander, t: number, at: Pos): Internal | null {
  if (!isCs(t)) return null;
  const m = ex.meaning(t);
  const name = ex.name(t);
  if (m) {
    if (m.kind !== 'register') return null;
    ex.noteThrough(m.name);
    return registerValue(ex, m.type, m.key, m.name);
  }
  switch (name) {
    case 'count':
    case 'dimen':
    case 'skip': {
      const n = scanInt(ex, at);
      ex.noteThrough(`${name}${n}`);
      return registerValue(ex, name, `${name}${n}`, `${name}${n}`);
    }
  }
  const ps = ex.psDimen(name);
  if (ps) return { type: 'dimen', value: ps, sp: toSp(ps, ex), name };
  if (isLayoutParameter(name)) {
    ex.noteThrough(name);
    const set = ex.scope.value('param:' + name) as Internal | undefined;
    if (set) return set;
    const d = ex.latex ? ASSUMED[name].latex : ASSUMED[name].plain;
    if (!ex.assumed.has(name)) {
      ex.assumed.add(name);
      ex.report.warn(
        `\\${name} is read as ${d.value}${d.unit}, ${ex.latex ? "LaTeX's article class" : "plain TeX's"} value: the document does not set it here, and its real value depends on the layout`,
        at,
      );
    }
    return { type: 'dimen', value: d, sp: dimenToSp(d), name };
  }
  return null;
}

function registerValue(ex: Expander, type: string, key: string, name: string): Internal {
  const v = ex.scope.value('reg:' + key) as Internal | undefined;
  if (v) return v;
  return type === 'count'
    ? { type: 'count', value: 0 }
    : { type: 'dimen', value: { value: 0, unit: 'pt' }, sp: 0, name };
}

/** The last dimension `toSp` converted, and its value: the state's `\PSunit` is read again and again. */
let lastDimen: Dimen | null = null;
let lastSp = 0;

function toSp(d: Dimen, ex: Expander): number {
  if (d === lastDimen) return lastSp;
  let sp: number;
  try {
    sp = dimenToSp(d, ex.psDimen('PSunit') ?? undefined);
  } catch {
    sp = 0;
  }
  // the state's dimensions are replaced, never changed, so the same object has the same value
  if (d.unit !== 'PSunit') {
    lastDimen = d;
    lastSp = sp;
  }
  return sp;
}

/** Optional signs and spaces (expanded): whether the sign is negative, and the token after. */
function signs(ex: Expander): { negative: boolean; t: number } {
  let negative = false;
  for (;;) {
    const t = ex.nextExpanded();
    if (isSpaceToken(t)) continue;
    if (isOther(t, 45)) negative = !negative;
    else if (!isOther(t, 43)) return { negative, t };
  }
}

/**
 * An integer constant after its first token `t`: decimal digits, `"hex`, `'octal`, `` `c ``;
 * one optional space after it is read. Null when `t` begins none.
 */
export function integerConstant(ex: Expander, t: number): number | null {
  let radix = 10;
  if (isOther(t, 96)) {
    const c = ex.input.next();
    if (c === EOF || c === END_OF_ARG) return null;
    const v = isCs(c) ? (ex.name(c).length === 1 ? ex.name(c).charCodeAt(0) : 0) : codeOf(c);
    optionalSpace(ex);
    return v;
  }
  if (isOther(t, 34)) radix = 16;
  else if (isOther(t, 39)) radix = 8;
  let v = 0;
  let n = 0;
  let tok = radix === 10 ? t : ex.nextExpanded();
  for (; ; tok = ex.nextExpanded()) {
    let d = digit(tok);
    if (radix === 16 && d < 0 && tok >= 0 && tok < CS_BASE) {
      const c = codeOf(tok);
      if (c >= 65 && c <= 70 && (catOf(tok) === CAT_LETTER || catOf(tok) === CAT_OTHER)) d = c - 55;
    }
    if (d < 0 || d >= radix) break;
    v = Math.min(v * radix + d, 2 ** 31);
    n++;
  }
  if (n === 0) {
    ex.back(tok);
    return null;
  }
  if (!isSpaceToken(tok)) ex.back(tok);
  return v;
}

function optionalSpace(ex: Expander): void {
  const t = ex.nextExpanded();
  if (!isSpaceToken(t)) ex.back(t);
}

/** TeX's `<number>`: an integer, 0 with an error when there is none. */
export function scanInt(ex: Expander, at: Pos): number {
  const { negative, t } = signs(ex);
  const pos = ex.pos();
  let v: number | null = null;
  const iv = isCs(t) ? internal(ex, t, pos) : null;
  if (iv) v = iv.type === 'count' ? iv.value : iv.sp;
  else if (!isCs(t)) v = integerConstant(ex, t);
  if (v === null) {
    ex.back(t);
    ex.report.error('expected a number', at);
    return 0;
  }
  return negative ? -v : v;
}

/** The decimal constant `decimal` read last: its value, and its integer part and fraction (units of 2^-16) as TeX keeps them. */
export const lastDecimal = { value: 0, int: 0, frac: 0 };
/** The digits of the constant being read (reused: reading one expands nothing that reads another). */
const digitBuf: number[] = [];
const POW10: readonly number[] = Array.from({ length: 23 }, (_, i) => Number('1e' + i));

/**
 * A decimal constant after its first token `t` (`12`, `1.5`, `1,5`, `.5`, `2.`), expanded as
 * TeX reads it; its value goes to `lastDecimal`. The token after it is put back; false (and
 * `t` put back) when `t` begins none.
 */
export function decimal(ex: Expander, t: number): boolean {
  let tok = t;
  let n = 0;
  let point = -1;
  for (; ; tok = ex.nextExpanded()) {
    const d = digit(tok);
    if (d >= 0) digitBuf[n++] = d;
    else if (point < 0 && (isOther(tok, 46) || isOther(tok, 44))) point = n;
    else break;
  }
  ex.back(tok);
  if (n === 0) return false;
  decimalValue(n, point);
  return true;
}

/** The value of the `n` digits in `digitBuf` with the point before digit `point` (-1: none), into `lastDecimal`. */
function decimalValue(n: number, point: number): void {
  const ints = point < 0 ? n : point;
  let int = 0;
  for (let k = 0; k < ints; k++) int = int * 10 + digitBuf[k];
  // tex.web 102: the fraction's first 17 digits, rounded to units of 2^-16
  let a = 0;
  for (let k = Math.min(n, ints + 17) - 1; k >= ints; k--) a = Math.floor((a + digitBuf[k] * 131072) / 10);
  lastDecimal.int = int;
  lastDecimal.frac = Math.floor((a + 1) / 2);
  if (n <= 15) {
    // mantissa / 10^decimals: one correctly rounded division of exact doubles, equal to Number(text)
    let mantissa = 0;
    for (let k = 0; k < n; k++) mantissa = mantissa * 10 + digitBuf[k];
    lastDecimal.value = mantissa / POW10[n - ints];
  } else {
    let text = '';
    for (let k = 0; k < n; k++) text += (k === ints ? '.' : '') + digitBuf[k];
    lastDecimal.value = Number(text);
  }
}

/** TeX's product of a factor (integer part and 2^-16 fraction) with a dimension in sp (tex.web 455). */
function times(int: number, frac: number, sp: number): number {
  return int * sp + Math.trunc((sp * frac) / 65536);
}

/** The value, in TeX points, whose TeX printing reads back as `sp` (tex.web 103, print_scaled). */
export function spToPt(sp: number): number {
  const neg = sp < 0;
  let s = Math.abs(sp);
  const int = Math.floor(s / 65536);
  s = 10 * (s % 65536) + 5;
  let delta = 10;
  let digits = '';
  do {
    if (delta > 65536) s = s + 0x8000 - 50000;
    digits += String(Math.floor(s / 65536));
    s = 10 * (s % 65536);
    delta *= 10;
  } while (s > delta);
  const v = Number(`${int}.${digits}`);
  return neg && v !== 0 ? -v : v;
}

/** The tokens a keyword matched so far, given back on a mismatch (reused: a keyword reads no other). */
const kwT: number[] = [];
const kwAt: number[] = [];

/**
 * Reads the keyword `kw` (lower-case letters; a character token of either case matches,
 * expanded), skipping spaces before it; on a mismatch the tokens after the spaces go back.
 */
export function keyword(ex: Expander, kw: string): boolean {
  const inp = ex.input;
  let n = 0;
  for (let k = 0; k < kw.length; k++) {
    const t = ex.nextExpanded();
    if (t >= 0 && t < CS_BASE && (codeOf(t) | 32) === kw.charCodeAt(k)) {
      kwT[n] = t;
      kwAt[n++] = inp.at;
      continue;
    }
    if (k === 0 && isSpaceToken(t)) {
      // spaces before a keyword are skipped (TeX's <optional spaces>)
      k--;
      continue;
    }
    ex.back(t);
    if (n > 0) {
      const from = inp.arenaTop;
      inp.appendAll(kwT, kwAt, 0, n);
      inp.pushArena(from, inp.arenaTop, inp.origin);
    }
    return false;
  }
  return true;
}

/** The first letter (lower case) of the next non-space token, expanded, put back; -1 if it is no letter. */
function peekLetter(ex: Expander): number {
  let t = ex.nextExpanded();
  while (isSpaceToken(t)) t = ex.nextExpanded();
  ex.back(t);
  const c = t >= 0 && t < CS_BASE ? codeOf(t) | 32 : -1;
  return c >= 97 && c <= 122 ? c : -1;
}

function same(d: ScannedDimen): ScannedDimen {
  return d;
}
function negate(d: ScannedDimen): ScannedDimen {
  return { dimen: { value: d.dimen.value === 0 ? 0 : -d.dimen.value, unit: d.dimen.unit }, sp: -d.sp, raw: d.raw };
}

const PHYSICAL = ['pt', 'bp', 'mm', 'cm', 'in', 'pc', 'dd', 'cc', 'sp'];

/**
 * TeX's `<dimen>` from the input (expanded): signs, then an internal dimension, or a factor
 * and a unit. Never throws; a fault is returned with its position (tokens read stay read).
 */
export function scanDimen(ex: Expander): ScannedDimen | ScanError {
  const { negative, t } = signs(ex);
  const pos = ex.pos();
  const sign = negative ? negate : same;
  let int: number, frac: number, value: number;
  if (isCs(t)) {
    const iv = internal(ex, t, pos);
    if (!iv) {
      ex.back(t);
      return { error: 'expected a number', at: pos };
    }
    if (iv.type === 'dimen')
      return sign({ dimen: { ...iv.value }, sp: iv.sp, raw: { value: 1, unit: '\\' + iv.name } });
    int = value = iv.value;
    frac = 0;
  } else if (isOther(t, 34) || isOther(t, 39) || isOther(t, 96)) {
    const v = integerConstant(ex, t);
    if (v === null) return { error: 'expected a number', at: pos };
    int = value = v;
    frac = 0;
  } else if (decimal(ex, t)) {
    ({ int, frac, value } = lastDecimal);
  } else return { error: 'expected a number', at: pos };
  // the unit: an internal dimension, or a keyword
  const u = ex.nextExpanded();
  let unitTok = u;
  while (isSpaceToken(unitTok)) unitTok = ex.nextExpanded();
  const uPos = ex.pos();
  if (isCs(unitTok)) {
    const iv = internal(ex, unitTok, uPos);
    if (!iv || iv.type !== 'dimen') {
      ex.back(unitTok);
      return { error: `expected a unit, got \\${ex.name(unitTok)}`, at: uPos };
    }
    return sign(timesInternal(int, frac, value, iv));
  }
  ex.back(unitTok);
  // each keyword is tried only when the next letter can begin it (tex.web 453-458 tries them in turn)
  const first = peekLetter(ex);
  if (first === 101 /* e */) {
    for (const [kw, v] of FONT_UNITS) {
      if (keyword(ex, kw)) {
        optionalSpace(ex);
        return sign(fontDimen(int, frac, value, kw, v));
      }
    }
  }
  const isTrue = first === 116 /* t */ && keyword(ex, 'true');
  const letter = isTrue ? peekLetter(ex) : first;
  for (const name of PHYSICAL) {
    if (name.charCodeAt(0) === letter && keyword(ex, name)) {
      optionalSpace(ex);
      return sign(physicalDimen(int, frac, value, name, isTrue));
    }
  }
  const bad = ex.nextExpanded();
  const at = ex.pos();
  ex.back(bad);
  return { error: 'expected a unit (pt, bp, mm, cm, in, pc, dd, cc, sp, em, ex or \\PSunit)', at };
}

/** A factor (`int` + `frac` / 2^16, written `value`) times a physical unit, `true` or not. */
function physicalDimen(int: number, frac: number, value: number, name: string, isTrue: boolean): ScannedDimen {
  const unit = ((isTrue ? 'true' : '') + name) as DimenUnit;
  return {
    dimen: { value: value === 0 ? 0 : value, unit },
    sp: physicalSp(int, frac, name),
    raw: { value, unit: name },
  };
}

/** A factor times `em` or `ex` (`unitSp` in sp). */
function fontDimen(int: number, frac: number, value: number, kw: string, unitSp: number): ScannedDimen {
  const sp = times(int, frac, unitSp);
  return { dimen: { value: spToPt(sp), unit: 'pt' }, sp, raw: { value, unit: kw } };
}

/** A factor times an internal dimension (`3\PSunit` stays a multiple of `\PSunit`). */
function timesInternal(int: number, frac: number, value: number, iv: Internal & { type: 'dimen' }): ScannedDimen {
  const sp = times(int, frac, iv.sp);
  const raw = { value, unit: '\\' + iv.name };
  if (iv.name === 'PSunit') return { dimen: { value, unit: 'PSunit' }, sp, raw };
  const scaled = value * iv.value.value;
  return { dimen: { value: scaled === 0 ? 0 : scaled, unit: iv.value.unit }, sp, raw };
}

/**
 * The number an item of a point list holds when it is made of character tokens only (the
 * arena's `t[from..to)`: signs, digits, one `.` or `,`), as reading it through the expander
 * would give it; null for anything else (a macro, a register, a fault, too large).
 */
export function literalNumber(t: readonly number[], from: number, to: number): number | null {
  let k = from;
  let negative = false;
  for (; k < to && (isOther(t[k], 45) || isOther(t[k], 43)); k++) if (isOther(t[k], 45)) negative = !negative;
  let n = 0;
  let point = -1;
  for (; k < to; k++) {
    const d = digit(t[k]);
    if (d >= 0) digitBuf[n++] = d;
    else if (point < 0 && (isOther(t[k], 46) || isOther(t[k], 44))) point = n;
    else return null;
  }
  if (n === 0) return null;
  decimalValue(n, point);
  const v = lastDecimal.value;
  if (!(v <= MAX_COORDINATE)) return null;
  return negative && v !== 0 ? -v : v;
}

/** The offset after the `}` of the dimension `literalDimen` read last. */
export let literalEnd = 0;

/**
 * A dimension written out in a group at `i` of the source, `{8cm}`, `{-1,5 true in}`,
 * `{3\PSunit}`: what `scanDimen` reads from its tokens (the same value, in the same form),
 * without making them; `literalEnd` is where the group ends. Null for anything else (a
 * macro, a register, a line break, a comment), which the tokens then read.
 */
export function literalDimen(ex: Expander, s: string, i: number): ScannedDimen | null {
  if (s.charCodeAt(i) !== 123) return null;
  let k = i + 1;
  let negative = false;
  for (let c = s.charCodeAt(k); c === 32 || c === 45 || c === 43; c = s.charCodeAt(++k))
    if (c === 45) negative = !negative;
  let n = 0;
  let point = -1;
  for (let c = s.charCodeAt(k); ; c = s.charCodeAt(++k)) {
    if (c >= 48 && c <= 57) digitBuf[n++] = c - 48;
    else if (point < 0 && (c === 46 || c === 44)) point = n;
    else break;
  }
  if (n === 0) return null;
  decimalValue(n, point);
  const { int, frac, value } = lastDecimal;
  while (s.charCodeAt(k) === 32) k++;
  let d: ScannedDimen;
  if (s.startsWith('\\PSunit', k) && !isLetter(s.charCodeAt(k + 7))) {
    const iv = internal(ex, ex.input.names.token('PSunit'), k);
    if (iv?.type !== 'dimen') return null;
    d = timesInternal(int, frac, value, iv);
    k += 7;
  } else {
    const isTrue = (s.charCodeAt(k) | 32) === 116 && s.slice(k, k + 4).toLowerCase() === 'true';
    if (isTrue) for (k += 4; s.charCodeAt(k) === 32; k++);
    const unit = s.slice(k, k + 2).toLowerCase();
    if (isLetter(s.charCodeAt(k + 2))) return null;
    const font = isTrue ? undefined : FONT_UNITS.find(([kw]) => kw === unit);
    if (font) d = fontDimen(int, frac, value, unit, font[1]);
    else if (PHYSICAL.includes(unit)) d = physicalDimen(int, frac, value, unit, isTrue);
    else return null;
    k += 2;
  }
  while (s.charCodeAt(k) === 32) k++;
  if (s.charCodeAt(k) !== 125) return null;
  literalEnd = k + 1;
  return negative ? negate(d) : d;
}

/** A factor times a physical unit in sp, as tex.web 458 converts it (infinite values capped). */
function physicalSp(int: number, frac: number, unit: string): number {
  const [num, den] = UNIT_RATIOS[unit];
  if (unit === 'sp') return int;
  let cur = int;
  let f = frac;
  if (num !== 1 || den !== 1) {
    const x = cur * num;
    const q = Math.floor(x / den);
    const rem = x - q * den;
    cur = q;
    f = Math.floor((num * f + 65536 * rem) / den);
    cur += Math.floor(f / 65536);
    f %= 65536;
  }
  return cur * 65536 + f;
}

/** The text `\the` makes of the quantity after it (a count's digits, a dimension in pt). */
export function theText(ex: Expander, at: Pos): string {
  const t = ex.input.next();
  const iv = internal(ex, t, ex.pos());
  if (!iv) {
    if (t !== EOF) ex.back(t);
    ex.report.error('\\the: expected a register or a dimension parameter', at);
    return '';
  }
  if (iv.type === 'count') return String(iv.value);
  return `${formatPt(spToPt(iv.sp))}pt`;
}

/** A value in pt as TeX prints it: at least one decimal (`3.0`, `28.45274`). */
function formatPt(v: number): string {
  const s = String(v);
  return s.includes('.') ? s : s + '.0';
}
