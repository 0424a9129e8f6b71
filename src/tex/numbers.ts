/**
 * TeX's numbers read from expanded tokens (The TeXbook, ch. 24; tex.web 440-448, 102-103):
 * optional signs, decimal constants with `.` or `,`, `"hex`, `'octal` and `` `c `` integers,
 * keywords (`by`, `pt`, `true`, ...), and the printing of a dimension in points. Everything
 * is read without allocating: digits go to one reused buffer.
 */
import type { Expander } from './expander.js';
import { EOF } from './input.js';
import { MAX_COORDINATE } from '../figure/validate.js';
import { CAT_LETTER, CAT_OTHER, CS_BASE, END_OF_ARG, catOf, codeOf, isCs, isOther, isSpaceToken } from './tokens.js';

/** The digit 0-9 of a token of category 12, else -1. */
function digit(t: number): number {
  const d = t - CAT_OTHER * 2 ** 21 - 48;
  return d >= 0 && d <= 9 ? d : -1;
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

/**
 * A decimal constant in the characters of `s` at `k` (`12`, `1.5`, `1,5`, `.5`): its value to
 * `lastDecimal`, as `decimal` reads it from the same characters as tokens; returns the offset
 * after it, or -1 when there is none.
 */
export function charsDecimal(s: string, k: number): number {
  let n = 0;
  let point = -1;
  for (let c = s.charCodeAt(k); ; c = s.charCodeAt(++k)) {
    if (c >= 48 && c <= 57) digitBuf[n++] = c - 48;
    else if (point < 0 && (c === 46 || c === 44)) point = n;
    else break;
  }
  if (n === 0) return -1;
  decimalValue(n, point);
  return k;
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

/** Whether the signs `signs` read last make a minus. */
export let negativeSigns = false;

/** Optional signs and spaces (expanded): the token after them; `negativeSigns` says their sign. */
export function signs(ex: Expander): number {
  let negative = false;
  for (;;) {
    const t = ex.nextExpanded();
    if (isSpaceToken(t)) continue;
    if (isOther(t, 45)) negative = !negative;
    else if (!isOther(t, 43)) {
      negativeSigns = negative;
      return t;
    }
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

/** One optional space (expanded), as after a number or a unit. */
export function optionalSpace(ex: Expander): void {
  const t = ex.nextExpanded();
  if (!isSpaceToken(t)) ex.back(t);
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

/** TeX's product of a factor (integer part and 2^-16 fraction) with a dimension in sp (tex.web 455). */
export function times(int: number, frac: number, sp: number): number {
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
