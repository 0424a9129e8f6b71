/**
 * Dimensions as TeX reads them from expanded tokens (The TeXbook, ch. 10; tex.web 448-458):
 * a factor and a unit, the unit a physical one (`true` or not), `em` and `ex` (of 10pt
 * Computer Modern), or an internal dimension (`2\\figbredde`, `3\\PSunit`); and the same read
 * straight from the characters of a dimension written out in the source.
 */
import type { Dimen, DimenUnit } from '../figure/types.js';
import { dimenToSp, unitSp } from '../figure/dimen.js';
import type { Expander } from './expander.js';
import { isLetter } from './scanner.js';
import { internal, unknownValue, type Internal } from './internals.js';
import {
  charsDecimal,
  decimal,
  integerConstant,
  keyword,
  lastDecimal,
  negativeSigns,
  optionalSpace,
  signs,
  spToPt,
  times,
} from './numbers.js';
import type { Pos } from './reader-state.js';
import { isCs, isOther, isSpaceToken, CS_BASE, codeOf } from './tokens.js';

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

/** `em` and `ex` of cmr10 in sp (plain TeX's and LaTeX's 10pt font: `\the\fontdimen6\tenrm`). */
const EM_SP = 655361;

const EX_SP = 282168;

const FONT_UNITS: ReadonlyArray<readonly [string, number]> = [
  ['em', EM_SP],
  ['ex', EX_SP],
];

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
  const t = signs(ex);
  const negative = negativeSigns;
  const pos = ex.pos();
  const sign = negative ? negate : same;
  let int: number, frac: number, value: number;
  if (isCs(t)) {
    const iv = internal(ex, t, pos);
    if (!iv) {
      ex.back(t);
      return { error: `expected a number, got \\${ex.name(t)}`, at: pos };
    }
    if (iv.type === 'unknown') return { error: unknownValue(iv), at: pos };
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
    if (iv?.type === 'unknown') return { error: unknownValue(iv), at: uPos };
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
  // in the register's unit when that is TeX's value (0.5\hsize = 3.25in), else TeX's value in pt
  // (0.3\textwidth is 0.3 rounded to 2^-16 times 345pt: 103.50105pt, not 103.5pt)
  const scaled = value * iv.value.value;
  const dimen: Dimen = { value: scaled === 0 ? 0 : scaled, unit: iv.value.unit };
  return { dimen: sameSp(dimen, sp) ? dimen : { value: spToPt(sp), unit: 'pt' }, sp, raw };
}

/** Whether `d` is `sp` in TeX's arithmetic. */
function sameSp(d: Dimen, sp: number): boolean {
  try {
    return dimenToSp(d) === sp;
  } catch {
    return false;
  }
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
  k = charsDecimal(s, k);
  if (k < 0) return null;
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
  return unit === 'sp' ? int : unitSp(int, frac, unit);
}
