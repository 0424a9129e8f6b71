/**
 * TeX dimensions: reading them (`0.5pt`, `1 true cm`, `3.5\PSunit`), printing them, and
 * converting them to scaled points, points and big points with TeX's own integer arithmetic
 * (The TeXbook, ch. 10; tex.web sections 448-458), so a length here is the length TeX uses.
 */
import { formatNumber } from './number.js';
import type { Dimen, DimenUnit } from './types.js';

/** Numerator and denominator of each physical unit in points (tex.web section 458). */
export const UNIT_RATIOS: Readonly<Record<string, readonly [number, number]>> = {
  pt: [1, 1],
  in: [7227, 100],
  pc: [12, 1],
  cm: [7227, 254],
  mm: [7227, 2540],
  bp: [7227, 7200],
  dd: [1238, 1157],
  cc: [14856, 1157],
  sp: [1, 65536],
};

const PHYSICAL = ['pt', 'bp', 'mm', 'cm', 'in', 'pc', 'dd', 'cc', 'sp'];

/** A dimension that names a register: `2\PSlinewidth`, resolved by whoever knows its value. */
export interface ScannedDimen {
  value: number;
  unit: DimenUnit | 'PSlinewidth' | 'PSmarkradius';
  /** Index just after the dimension (and after one optional space, as TeX reads it). */
  end: number;
}

/** A reading that failed, with the offset where it failed. */
export interface DimenError {
  error: string;
  at: number;
}

/** Whether a string is a DimenUnit. */
export function isDimenUnit(u: unknown): u is DimenUnit {
  if (typeof u !== 'string') return false;
  if (u === 'PSunit') return true;
  const base = u.startsWith('true') ? u.slice(4) : u;
  return PHYSICAL.includes(base);
}

/**
 * Reads a TeX dimension in `s` from `start` (not beyond `end`): optional spaces and signs, a
 * decimal number (`.` or `,` as decimal point), optional spaces, then `true` and a unit keyword
 * (case-insensitive, spaces allowed between) or `\PSunit`, `\PSlinewidth`, `\PSmarkradius`.
 * One space after a keyword unit is consumed, as TeX does. Never throws.
 *
 * @internal the reader and `parseDimen` share it
 */
export function scanDimen(s: string, start: number, end = s.length): ScannedDimen | DimenError {
  let i = start;
  let negative = false;
  for (;;) {
    while (i < end && isSpace(s.charCodeAt(i))) i++;
    const c = s.charCodeAt(i);
    if (i < end && c === 45 /* - */) {
      negative = !negative;
      i++;
    } else if (i < end && c === 43 /* + */) i++;
    else break;
  }
  const numStart = i;
  while (i < end && isDigit(s.charCodeAt(i))) i++;
  let text = s.slice(numStart, i);
  if (i < end && (s.charCodeAt(i) === 46 || s.charCodeAt(i) === 44)) {
    const f0 = ++i;
    while (i < end && isDigit(s.charCodeAt(i))) i++;
    text += '.' + s.slice(f0, i);
  }
  let value: number;
  if (text === '' || text === '.') {
    if (i < end && s.charCodeAt(i) === 92 /* \ */)
      value = 1; // `\PSunit` alone is 1\PSunit
    else return { error: 'expected a number', at: numStart };
  } else {
    value = Number(text.endsWith('.') ? text.slice(0, -1) : text);
  }
  if (negative) value = -value;
  if (value === 0) value = 0; // no -0
  while (i < end && isSpace(s.charCodeAt(i))) i++;
  if (s.charCodeAt(i) === 92 /* \ */) {
    let j = i + 1;
    while (j < end && isLetter(s.charCodeAt(j))) j++;
    const name = s.slice(i + 1, j);
    if (name !== 'PSunit' && name !== 'PSlinewidth' && name !== 'PSmarkradius') {
      return { error: `expected a unit, got \\${name}`, at: i };
    }
    while (j < end && isSpace(s.charCodeAt(j))) j++; // spaces after a control word are skipped
    return { value, unit: name, end: j };
  }
  let t = false;
  if (matchKeyword(s, i, end, 'true')) {
    t = true;
    i += 4;
    while (i < end && isSpace(s.charCodeAt(i))) i++;
  }
  for (const u of PHYSICAL) {
    if (matchKeyword(s, i, end, u)) {
      i += 2;
      if (i < end && isSpace(s.charCodeAt(i))) i++;
      return { value, unit: ((t ? 'true' : '') + u) as DimenUnit, end: i };
    }
  }
  return { error: 'expected a unit (pt, bp, mm, cm, in, pc, dd, cc, sp or \\PSunit)', at: i };
}

/**
 * Parses a whole string as one dimension; `\PSlinewidth` and `\PSmarkradius` multiples are
 * resolved with `registers` (in the register's unit).
 *
 * @throws RangeError naming the problem and its offset
 * @example parseDimen('1 true cm')  // { value: 1, unit: 'truecm' }
 * @example parseDimen('3.5\\PSunit') // { value: 3.5, unit: 'PSunit' }
 */
export function parseDimen(s: string, registers: { lineWidth?: Dimen; markRadius?: Dimen } = {}): Dimen {
  if (typeof s !== 'string') throw new TypeError(`parseDimen: s must be a string, got ${typeof s}`);
  const r = scanDimen(s, 0);
  if ('error' in r) throw new RangeError(`parseDimen: ${r.error} at offset ${r.at} in "${s}"`);
  let i = r.end;
  while (i < s.length && isSpace(s.charCodeAt(i))) i++;
  if (i < s.length) throw new RangeError(`parseDimen: unexpected "${s.slice(i)}" after the dimension in "${s}"`);
  const d = resolveRegister(r, registers);
  if (typeof d === 'string') throw new RangeError(`parseDimen: ${d}`);
  return d;
}

/** @internal turns `2\PSlinewidth` into a Dimen, or returns an error message */
export function resolveRegister(
  r: { value: number; unit: ScannedDimen['unit'] },
  registers: { lineWidth?: Dimen; markRadius?: Dimen },
): Dimen | string {
  if (r.unit === 'PSlinewidth' || r.unit === 'PSmarkradius') {
    const base = r.unit === 'PSlinewidth' ? registers.lineWidth : registers.markRadius;
    if (!base) return `\\${r.unit} is not known here`;
    const value = r.value * base.value;
    return { value: value === 0 ? 0 : value, unit: base.unit };
  }
  return { value: r.value, unit: r.unit };
}

/**
 * Whether two dimensions are written the same: equal value and unit (`1cm` and `10mm` are not;
 * see `dimenToSp` for lengths). Either may be null (no dimension), and then both must be.
 *
 * @example dimenEqual({ value: 1, unit: 'pt' }, { value: 1, unit: 'pt' }) === true
 */
export function dimenEqual(a: Dimen | null, b: Dimen | null): boolean {
  if (a === null || b === null) return a === b;
  return a.value === b.value && a.unit === b.unit;
}

/**
 * Prints a dimension as TeX reads it back: `0.5pt`, `1truecm`, `3.5\PSunit`.
 *
 * @example formatDimen({ value: 2, unit: 'mm' }) === '2mm'
 */
export function formatDimen(d: Dimen, precision = 5): string {
  return formatNumber(d.value, precision) + (d.unit === 'PSunit' ? '\\PSunit' : d.unit);
}

/**
 * A dimension in scaled points (1sp = 2^-16pt), computed as TeX computes it: the decimal
 * fraction rounded to 2^-16, then the unit conversion with `xn_over_d` (truncating), `true`
 * units at magnification 1000 (so equal to the plain ones). A multiple of `\PSunit` is
 * `psunit` times the factor as TeX multiplies an internal dimen.
 *
 * @throws RangeError if the dimension is too large for TeX (|d| >= 16384pt) or
 *   `psunit` is missing for a `\PSunit` multiple
 * @example dimenToSp({ value: 1, unit: 'in' }) === 4736286  // 72.27pt
 */
export function dimenToSp(d: Dimen, psunit?: Dimen): number {
  const { value } = d;
  if (!Number.isFinite(value)) throw new RangeError(`dimenToSp: value must be finite, got ${value}`);
  const neg = value < 0;
  const [intText, fracText = ''] = decimalDigits(Math.abs(value));
  const cur = Number(intText);
  const f = roundDecimals(fracText);
  const unit = d.unit.startsWith('true') ? d.unit.slice(4) : d.unit;
  let sp: number;
  if (unit === 'PSunit') {
    if (!psunit || psunit.unit === 'PSunit')
      throw new RangeError('dimenToSp: a \\PSunit multiple needs the value of \\PSunit');
    const v = dimenToSp(psunit);
    // tex.web 455: nx_plus_y(cur, v, xn_over_d(v, f, 2^16))
    sp = cur * v + truncDiv(v * f, 65536);
  } else if (unit === 'sp') {
    sp = cur; // TeX drops the fraction of sp
  } else {
    if (!UNIT_RATIOS[unit]) throw new RangeError(`dimenToSp: unknown unit ${d.unit}`);
    sp = unitSp(cur, f, unit);
  }
  if (Math.abs(sp) >= 2 ** 30)
    throw new RangeError(`dimenToSp: ${formatDimen(d)} is too large for TeX (max 16383.99998pt)`);
  return neg && sp !== 0 ? -sp : sp;
}

/**
 * A factor `int + frac / 2^16` times a physical unit (`pt`, `cm`, ...; not `sp`), in sp, rounded
 * as tex.web 458 rounds it: the integer part times the unit's ratio to pt first, then the
 * fraction with the remainder. 2^30 and more is too large for TeX.
 */
export function unitSp(int: number, frac: number, unit: string): number {
  const [num, den] = UNIT_RATIOS[unit];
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

/** A dimension in TeX points (its scaled points / 65536). @example dimenToPt({ value: 1, unit: 'in' }) // 72.26999 */
export function dimenToPt(d: Dimen, psunit?: Dimen): number {
  return dimenToSp(d, psunit) / 65536;
}

/** A dimension in PostScript big points (1in = 72bp = 72.27pt), as dvips converts TeX points. */
export function dimenToBp(d: Dimen, psunit?: Dimen): number {
  return (dimenToSp(d, psunit) / 65536) * (7200 / 7227);
}

/**
 * A dimension in multiples of `\PSunit` (picture units), the way the package turns line
 * widths into picture units (`<linewidth> <unit> div`).
 */
export function dimenToUnits(d: Dimen, psunit: Dimen): number {
  if (d.unit === 'PSunit') return d.value;
  return dimenToSp(d, psunit) / dimenToSp(psunit);
}

/** @internal the decimal digits of a non-negative double, shortest form, never exponent notation */
function decimalDigits(x: number): [string, string?] {
  let s = String(x);
  if (s.includes('e')) s = x.toFixed(20);
  const [a, b] = s.split('.');
  return [a, b];
}

/** @internal tex.web 102: a decimal fraction (up to 17 digits) rounded to units of 2^-16 */
function roundDecimals(digits: string): number {
  let a = 0;
  for (let k = Math.min(digits.length, 17) - 1; k >= 0; k--) {
    a = Math.floor((a + (digits.charCodeAt(k) - 48) * 131072) / 10);
  }
  return Math.floor((a + 1) / 2);
}

function truncDiv(a: number, b: number): number {
  return Math.trunc(a / b);
}

function isSpace(c: number): boolean {
  return c === 32 || c === 9 || c === 10 || c === 13;
}
function isDigit(c: number): boolean {
  return c >= 48 && c <= 57;
}
function isLetter(c: number): boolean {
  return (c >= 65 && c <= 90) || (c >= 97 && c <= 122);
}
function matchKeyword(s: string, i: number, end: number, kw: string): boolean {
  if (i + kw.length > end) return false;
  for (let k = 0; k < kw.length; k++) {
    if ((s.charCodeAt(i + k) | 32) !== kw.charCodeAt(k)) return false;
  }
  return true;
}
