/**
 * Validation of untrusted data (JSON files, pasted documents) as a Figure, with one problem
 * per fault, each naming where it is (`items[3].points`) and what is wrong.
 */
import { FIGURE_VERSION } from './types.js';
import type { Figure } from './types.js';
import { dimenToSp, isDimenUnit } from './dimen.js';

/** One fault of a would-be Figure. `path` is like `items[3].style.lineWidth`. */
export interface Problem {
  path: string;
  message: string;
}

/** The largest coordinate the package accepts: 2^15 - 1. */
export const MAX_COORDINATE = 32767;

const KINDS = ['natural', 'closed', 'directed', 'parabolic'];
const PARAMS = ['uniform', 'chordal', 'centripetal'];
const ALIGNS = ['left', 'right', 'center', 'zero', 'rotate'];
const ITEM_KEYS: Record<string, string[]> = {
  spline: ['kind', 'parameterization', 'points', 'guides'],
  polyline: ['closed', 'points'],
  circle: ['x', 'y', 'r'],
  arc: ['x', 'y', 'r', 'start', 'end'],
  arrow: ['points'],
  label: ['align', 'text', 'x', 'y', 'angle'],
  marks: ['mark', 'points'],
  ps: ['code'],
  longpath: ['x', 'y'],
};

/**
 * Every problem that keeps `x` from being a valid Figure; an empty list means it is one.
 *
 * @example validateFigure({ version: 1 })[0]  // { path: 'width', message: 'must be a dimension ...' }
 */
export function validateFigure(x: unknown): Problem[] {
  const out: Problem[] = [];
  const add = (path: string, message: string) => out.push({ path, message });
  if (!isObject(x)) {
    add('', `must be an object, got ${describe(x)}`);
    return out;
  }
  if (x.version !== FIGURE_VERSION) add('version', `must be ${FIGURE_VERSION}, got ${describe(x.version)}`);
  checkDimen(x.unit, 'unit', add, false);
  if (isDimenLike(x.unit) && Number.isFinite(x.unit.value) && !(x.unit.value > 0))
    add('unit.value', `must be positive (the picture's scale), got ${x.unit.value}`);
  const unit = isDimenLike(x.unit) && x.unit.unit !== 'PSunit' ? x.unit : undefined;
  checkDimen(x.width, 'width', add, true, unit);
  checkDimen(x.height, 'height', add, true, unit);
  checkPair(x.origin, 'origin', add);
  if (!Array.isArray(x.items)) {
    add('items', `must be an array, got ${describe(x.items)}`);
    return out;
  }
  let connectable = false; // a \longpath has started a subpath the next curve may join
  x.items.forEach((item: unknown, i: number) => {
    const p = `items[${i}]`;
    if (!isObject(item)) return add(p, `must be an object, got ${describe(item)}`);
    const keys = ITEM_KEYS[item.type as string];
    if (!keys)
      return add(`${p}.type`, `must be one of ${Object.keys(ITEM_KEYS).join(', ')}, got ${describe(item.type)}`);
    checkStyle(item.style, `${p}.style`, add, unit);
    if (item.origin !== undefined) checkPair(item.origin, `${p}.origin`, add);
    const style = isObject(item.style) ? item.style : {};
    if (style.connect === true && !connectable) {
      add(`${p}.style.connect`, 'is true but no \\longpath item starts the subpath it joins');
    }
    if (item.type === 'longpath') connectable = true;
    else if (style.connect !== true) connectable = false;
    checkItem(item, p, add);
  });
  return out;
}

/**
 * Throws unless `x` is a valid Figure: TypeError for a wrong type, RangeError for a value out
 * of range; the message lists every problem.
 */
export function assertFigure(x: unknown): asserts x is Figure {
  const problems = validateFigure(x);
  if (problems.length === 0) return;
  const text = problems.map((q) => `${q.path || '(figure)'}: ${q.message}`).join('; ');
  // a value of the wrong type (a string for a number, nothing for an object) is a TypeError;
  // a value of the right type out of range (NaN, 40000, an unknown kind) a RangeError
  const typeFault = problems.some(
    (q) =>
      /must be (an object|an array|a string|a pair|a style object|a dimension|true or false|a number or null)/.test(
        q.message,
      ) ||
      (/must be a finite number, got /.test(q.message) && !/got (NaN|-?Infinity)$/.test(q.message)),
  );
  throw new (typeFault ? TypeError : RangeError)(`assertFigure: not a valid Figure: ${text}`);
}

type Add = (path: string, message: string) => void;

function checkItem(it: Record<string, unknown>, p: string, add: Add): void {
  switch (it.type) {
    case 'spline': {
      if (!KINDS.includes(it.kind as string))
        add(`${p}.kind`, `must be one of ${KINDS.join(', ')}, got ${describe(it.kind)}`);
      if (!PARAMS.includes(it.parameterization as string))
        add(`${p}.parameterization`, `must be one of ${PARAMS.join(', ')}, got ${describe(it.parameterization)}`);
      const min = it.kind === 'directed' ? 2 : 3;
      checkCoords(it.points, `${p}.points`, add, min);
      if (it.guides !== undefined) checkCoords(it.guides, `${p}.guides`, add, 2, 4);
      else if (it.kind === 'directed')
        add(`${p}.guides`, 'must be given for a directed spline (the points a_0 and a_{n+1})');
      break;
    }
    case 'polyline':
      if (typeof it.closed !== 'boolean') add(`${p}.closed`, `must be true or false, got ${describe(it.closed)}`);
      checkCoords(it.points, `${p}.points`, add, 2);
      break;
    case 'circle':
    case 'arc':
      checkNumber(it.x, `${p}.x`, add);
      checkNumber(it.y, `${p}.y`, add);
      checkNumber(it.r, `${p}.r`, add);
      if (typeof it.r === 'number' && it.r < 0) add(`${p}.r`, `must not be negative, got ${it.r}`);
      if (it.type === 'arc') {
        checkNumber(it.start, `${p}.start`, add);
        checkNumber(it.end, `${p}.end`, add);
      }
      break;
    case 'arrow':
      if (checkCoords(it.points, `${p}.points`, add, 2, 4)) {
        const a = it.points as number[];
        if (a[0] === a[2] && a[1] === a[3])
          add(`${p}.points`, 'must be two different points (the arrowhead has no direction)');
      }
      break;
    case 'label':
      if (!ALIGNS.includes(it.align as string))
        add(`${p}.align`, `must be one of ${ALIGNS.join(', ')}, got ${describe(it.align)}`);
      checkTeXMaterial(it.text, `${p}.text`, add);
      checkNumber(it.x, `${p}.x`, add);
      checkNumber(it.y, `${p}.y`, add);
      if (it.align === 'rotate') checkNumber(it.angle, `${p}.angle`, add);
      else if (it.angle !== undefined) add(`${p}.angle`, 'is only for align: rotate');
      break;
    case 'marks':
      if (it.mark !== 'ps' && it.mark !== 'tex') add(`${p}.mark`, `must be one of ps, tex, got ${describe(it.mark)}`);
      checkCoords(it.points, `${p}.points`, add, 1);
      break;
    case 'ps':
      checkTeXMaterial(it.code, `${p}.code`, add);
      break;
    case 'longpath':
      checkNumber(it.x, `${p}.x`, add);
      checkNumber(it.y, `${p}.y`, add);
      break;
  }
}

/** A label's text or `\\PS` code: TeX the writer can put in a macro argument, and read back. */
function checkTeXMaterial(v: unknown, p: string, add: Add): void {
  if (typeof v !== 'string') return add(p, `must be a string, got ${describe(v)}`);
  const control = controlCharacter(v);
  if (control) add(p, control.message);
  else if (!bracesBalanced(v)) add(p, 'has unbalanced braces');
  else if (v.includes(REPLACEMENT)) add(p, LOST_CHARACTER);
  else if (commentAtEnd(v)) add(p, COMMENT_AT_END);
}

/**
 * The problems of a Style alone (paths start with `style`), as `validateFigure` finds them in an
 * item of a figure whose `\PSunit` is `unit`: for the style of items not drawn yet. @internal
 */
export function validateStyle(style: unknown, unit: { value: number; unit: string }): Problem[] {
  const out: Problem[] = [];
  checkStyle(style, 'style', (path, message) => out.push({ path, message }), unit.unit !== 'PSunit' ? unit : undefined);
  return out;
}

function checkStyle(s: unknown, p: string, add: Add, unit?: { value: number; unit: string }): void {
  if (!isObject(s)) return add(p, `must be a style object, got ${describe(s)}`);
  checkDimen(s.lineWidth, `${p}.lineWidth`, add, true, unit);
  if (s.dash !== null) checkDimen(s.dash, `${p}.dash`, add, true, unit);
  if (!['none', 'ps', 'tex'].includes(s.marks as string))
    add(`${p}.marks`, `must be one of none, ps, tex, got ${describe(s.marks)}`);
  checkDimen(s.markRadius, `${p}.markRadius`, add, true, unit);
  if (s.arrowheadLength !== null) checkDimen(s.arrowheadLength, `${p}.arrowheadLength`, add, true, unit);
  if (s.fill !== null) {
    if (typeof s.fill !== 'number' || !Number.isFinite(s.fill))
      add(`${p}.fill`, `must be a number or null, got ${describe(s.fill)}`);
    else if (s.fill < 0 || s.fill > 1) add(`${p}.fill`, `is a gray level from 0 (black) to 1 (white), got ${s.fill}`);
  }
  for (const k of ['stroke', 'newpath', 'connect']) {
    if (typeof s[k] !== 'boolean') add(`${p}.${k}`, `must be true or false, got ${describe(s[k])}`);
  }
}

function checkDimen(
  d: unknown,
  p: string,
  add: Add,
  allowPSunit: boolean,
  unit?: { value: number; unit: string },
): void {
  if (!isDimenLike(d)) return add(p, `must be a dimension { value, unit }, got ${describe(d)}`);
  if (!Number.isFinite(d.value)) return add(`${p}.value`, `must be a finite number, got ${describe(d.value)}`);
  if (!isDimenUnit(d.unit))
    return add(
      `${p}.unit`,
      `must be one of pt, bp, mm, cm, in, pc, dd, cc, sp (optionally true...) or PSunit, got ${describe(d.unit)}`,
    );
  if (d.unit === 'PSunit' && !allowPSunit) return add(`${p}.unit`, 'must be a physical unit, not PSunit');
  if (d.unit === 'PSunit' && !unit) return;
  try {
    dimenToSp(d as never, unit as never);
  } catch {
    add(p, `is too large for TeX (at most 16383.99998pt), got ${d.value}${d.unit}`);
  }
}

function checkCoords(a: unknown, p: string, add: Add, minPoints: number, exact?: number): boolean {
  if (!Array.isArray(a)) {
    add(p, `must be an array of numbers, got ${describe(a)}`);
    return false;
  }
  if (exact !== undefined && a.length !== exact) {
    add(p, `must hold exactly ${exact} numbers, got ${a.length}`);
    return false;
  }
  if (a.length % 2 !== 0) {
    add(p, `must hold an even number of coordinates, got ${a.length}`);
    return false;
  }
  if (a.length < 2 * minPoints) {
    add(p, `must hold at least ${minPoints} point${minPoints > 1 ? 's' : ''}, got ${a.length / 2}`);
    return false;
  }
  for (let i = 0; i < a.length; i++) {
    const v = a[i];
    // the path string is built only for a fault: this loop runs over every coordinate
    if (!(typeof v === 'number' && Math.abs(v) <= MAX_COORDINATE) && !checkNumber(v, `${p}[${i}]`, add)) return false;
  }
  return true;
}

function checkNumber(v: unknown, p: string, add: Add): boolean {
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    add(p, `must be a finite number, got ${describe(v)}`);
    return false;
  }
  if (Math.abs(v) > MAX_COORDINATE) {
    add(p, `must be at most 2^15 - 1 = ${MAX_COORDINATE} in size, got ${v}`);
    return false;
  }
  return true;
}

function checkPair(v: unknown, p: string, add: Add): void {
  if (!Array.isArray(v) || v.length !== 2) return add(p, `must be a pair [x, y], got ${describe(v)}`);
  checkNumber(v[0], `${p}[0]`, add);
  checkNumber(v[1], `${p}[1]`, add);
}

const REPLACEMENT = '\uFFFD';
/** No writer writes U+FFFD: it marks a character already lost, which the TeX would carry on. */
const LOST_CHARACTER =
  'holds U+FFFD, the mark of a character lost when a file was decoded with the wrong encoding (read the file as Latin-1)';

/**
 * Whether TeX material can be written as a macro argument: its braces balance (`\{`, `\}` and
 * `%` comments do not count), it does not end in a backslash and holds no `\endPSpicture`
 * (nor `\end{PSpicture}`).
 */
export function bracesBalanced(s: string): boolean {
  let depth = 0;
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (c === 92 /* \ */) {
      if (++i >= s.length) return false; // a final backslash would escape the closing brace
      // \endPSpicture (not \endPSpicturex) would end the picture
      if (s.startsWith('endPSpicture', i) && !/[A-Za-z]/.test(s.charAt(i + 12))) return false;
      // and so would LaTeX's \end{PSpicture}
      if (/^end *\{PSpicture\}/.test(s.slice(i, i + 30))) return false;
    } else if (c === 37 /* % */) {
      while (i < s.length && s.charCodeAt(i) !== 10) i++;
    } else if (c === 123) depth++;
    else if (c === 125 && --depth < 0) return false;
  }
  return depth === 0;
}

/** Control characters TeX material may hold: tab and the line breaks (LF, CR). */
// eslint-disable-next-line no-control-regex
const CONTROL = /[\u0000-\u0008\u000b\u000c\u000e-\u001f\u007f-\u009f]/;
const CONTROL_NAMES: Record<number, string> = {
  0: 'a null character',
  7: 'a bell character',
  8: 'a backspace',
  11: 'a vertical tab',
  12: 'a form feed',
  27: 'an escape character',
  127: 'a delete character',
};

/**
 * The first control character of TeX material (a label's text, `\PS` code) other than a tab or
 * a line break, with the message that refuses it, or null. TeX reads most of them as invalid
 * characters (plain TeX makes the form feed an `\outer` \par, which stops a macro argument),
 * and a form feed or a vertical tab would end the PostScript comment a label is written into.
 *
 * @example controlCharacter('a\fb')  // { index: 1, message: 'holds a form feed (U+000C) at character 2: ...' }
 */
export function controlCharacter(s: string): { index: number; message: string } | null {
  const m = CONTROL.exec(s);
  if (!m) return null;
  const c = m[0].charCodeAt(0);
  const hex = `U+${c.toString(16).toUpperCase().padStart(4, '0')}`;
  const name = CONTROL_NAMES[c] ? `${CONTROL_NAMES[c]} (${hex})` : `the control character ${hex}`;
  return {
    index: m.index,
    message: `holds ${name} at character ${m.index + 1}: TeX material may hold tabs and line breaks, no other control characters`,
  };
}

/** TeX material with every control character `controlCharacter` refuses made a space (for writers given unchecked text). */
export function withoutControlCharacters(s: string): string {
  return CONTROL.test(s) ? s.replace(new RegExp(CONTROL.source, 'g'), ' ') : s;
}

const COMMENT_AT_END =
  'has a % comment that runs to its end, which would comment out the } that closes it (write \\% for a percent sign, or end the comment with a line break)';

/** Whether a `%` comment (not `\%`) reaches the end of the TeX material, with no line break after it. */
function commentAtEnd(s: string): boolean {
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (c === 92 /* \ */) i++;
    else if (c === 37 /* % */) {
      const e = s.indexOf('\n', i);
      if (e < 0) return true;
      i = e;
    }
  }
  return false;
}

function isObject(x: unknown): x is Record<string, unknown> {
  return typeof x === 'object' && x !== null && !Array.isArray(x);
}
function isDimenLike(d: unknown): d is { value: number; unit: string } {
  return isObject(d) && typeof d.value === 'number' && typeof d.unit === 'string';
}
function describe(v: unknown): string {
  if (v === undefined) return 'nothing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return `an array of ${v.length}`;
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? v.slice(0, 40) + '...' : v);
  if (typeof v === 'object') return 'an object';
  return String(v);
}
