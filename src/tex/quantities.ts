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
import { CAT_LETTER, CAT_OTHER, CAT_SPACE, END_OF_ARG, PARAM_BASE, catOf, codeOf, isCs } from './tokens.js';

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

/** Whether `name` is one of the layout parameters above. */
export function isLayoutParameter(name: string): boolean {
  return Object.prototype.hasOwnProperty.call(ASSUMED, name);
}

function isOther(t: number, c: number): boolean {
  return !isCs(t) && t < PARAM_BASE && codeOf(t) === c && catOf(t) === CAT_OTHER;
}
function isSpaceToken(t: number): boolean {
  return t !== EOF && !isCs(t) && t < PARAM_BASE && catOf(t) === CAT_SPACE;
}
function digit(t: number): number {
  if (isCs(t) || t >= PARAM_BASE || t === EOF) return -1;
  const c = codeOf(t);
  return catOf(t) === CAT_OTHER && c >= 48 && c <= 57 ? c - 48 : -1;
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
    const set = ex.scope.get('param:' + name) as Internal | undefined;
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
  const v = ex.scope.get('reg:' + key) as Internal | undefined;
  if (v) return v;
  return type === 'count'
    ? { type: 'count', value: 0 }
    : { type: 'dimen', value: { value: 0, unit: 'pt' }, sp: 0, name };
}

function toSp(d: Dimen, ex: Expander): number {
  try {
    return dimenToSp(d, ex.psDimen('PSunit') ?? undefined);
  } catch {
    return 0;
  }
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
    if (radix === 16 && d < 0 && !isCs(tok) && tok < PARAM_BASE && tok !== EOF) {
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

/** A decimal constant after its first token `t` (`12`, `1.5`, `1,5`, `.5`), as text, or null. */
function decimalText(ex: Expander, t: number): string | null {
  let text = '';
  let tok = t;
  let point = false;
  for (; ; tok = ex.nextExpanded()) {
    const d = digit(tok);
    if (d >= 0) text += String.fromCharCode(48 + d);
    else if (!point && (isOther(tok, 46) || isOther(tok, 44))) {
      point = true;
      text += '.';
    } else break;
  }
  ex.back(tok);
  return text === '' || text === '.' ? null : text;
}

/** tex.web 102: a decimal fraction rounded to units of 2^-16. */
function roundDecimals(digits: string): number {
  let a = 0;
  for (let k = Math.min(digits.length, 17) - 1; k >= 0; k--)
    a = Math.floor((a + (digits.charCodeAt(k) - 48) * 131072) / 10);
  return Math.floor((a + 1) / 2);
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

/** Reads the keyword `kw` (letters, any case, expanded); on a mismatch every token goes back. */
export function keyword(ex: Expander, kw: string): boolean {
  const read: number[] = [];
  const where: number[] = [];
  const origins: ReturnType<Expander['pos']>[] = [];
  for (let k = 0; k < kw.length; k++) {
    const t = ex.nextExpanded();
    if (t !== EOF && !isCs(t) && t < PARAM_BASE && (codeOf(t) | 32) === kw.charCodeAt(k)) {
      read.push(t);
      where.push(ex.input.at);
      origins.push(ex.pos());
      continue;
    }
    if (k === 0 && isSpaceToken(t)) {
      // spaces before a keyword are skipped (TeX's <optional spaces>)
      k--;
      continue;
    }
    ex.back(t);
    if (read.length) ex.input.push(read, where, ex.input.origin);
    return false;
  }
  return true;
}

const PHYSICAL = ['pt', 'bp', 'mm', 'cm', 'in', 'pc', 'dd', 'cc', 'sp'];

/**
 * TeX's `<dimen>` from the input (expanded): signs, then an internal dimension, or a factor
 * and a unit. Never throws; a fault is returned with its position (tokens read stay read).
 */
export function scanDimen(ex: Expander): ScannedDimen | ScanError {
  const { negative, t } = signs(ex);
  const pos = ex.pos();
  const sign = (d: ScannedDimen): ScannedDimen => {
    if (!negative) return d;
    return { dimen: { value: d.dimen.value === 0 ? 0 : -d.dimen.value, unit: d.dimen.unit }, sp: -d.sp, raw: d.raw };
  };
  let factorText: string | null = null;
  let factorInt: number | null = null;
  if (isCs(t)) {
    const iv = internal(ex, t, pos);
    if (!iv) {
      ex.back(t);
      return { error: 'expected a number', at: pos };
    }
    if (iv.type === 'dimen')
      return sign({ dimen: { ...iv.value }, sp: iv.sp, raw: { value: 1, unit: '\\' + iv.name } });
    factorInt = iv.value;
  } else {
    factorText = decimalText(ex, t);
    if (factorText === null) {
      const v = isOther(t, 34) || isOther(t, 39) || isOther(t, 96) ? integerConstant(ex, t) : null;
      if (v === null) {
        if (!(isOther(t, 34) || isOther(t, 39) || isOther(t, 96))) ex.back(t);
        return { error: 'expected a number', at: pos };
      }
      factorInt = v;
    }
  }
  const text = factorText ?? String(factorInt);
  const dot = text.indexOf('.');
  const int = Number(dot < 0 ? text : text.slice(0, dot) || '0');
  const frac = dot < 0 ? 0 : roundDecimals(text.slice(dot + 1));
  const value = Number(text.endsWith('.') ? text.slice(0, -1) : text);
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
    const sp = times(int, frac, iv.sp);
    const raw = { value, unit: '\\' + iv.name };
    if (iv.name === 'PSunit') return sign({ dimen: { value, unit: 'PSunit' }, sp, raw });
    const scaled = value * iv.value.value;
    return sign({ dimen: { value: scaled === 0 ? 0 : scaled, unit: iv.value.unit }, sp, raw });
  }
  ex.back(unitTok);
  for (const [kw, v] of FONT_UNITS) {
    if (keyword(ex, kw)) {
      const sp = times(int, frac, v);
      optionalSpace(ex);
      return sign({ dimen: { value: spToPt(sp), unit: 'pt' }, sp, raw: { value, unit: kw } });
    }
  }
  const isTrue = keyword(ex, 'true');
  for (const name of PHYSICAL) {
    if (keyword(ex, name)) {
      optionalSpace(ex);
      const unit = ((isTrue ? 'true' : '') + name) as DimenUnit;
      const dimen: Dimen = { value: value === 0 ? 0 : value, unit };
      return sign({ dimen, sp: physicalSp(int, frac, name), raw: { value, unit: name } });
    }
  }
  const bad = ex.nextExpanded();
  const at = ex.pos();
  ex.back(bad);
  return { error: 'expected a unit (pt, bp, mm, cm, in, pc, dd, cc, sp, em, ex or \\PSunit)', at };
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
