/**
 * Point lists read through the tokens: the items of an argument split at spaces, as the
 * package's `\PS@scan#1 ` splits them, each expanded and read as one number (signs, then a
 * decimal constant, an integer constant or a register). The reader takes this path when the
 * list is not plain decimals in the source (arguments.ts reads those from the characters).
 */
import { MAX_COORDINATE } from '../figure/validate.js';
import type { Expander } from './expander.js';
import { EOF } from './input.js';
import { internal, unknownValue } from './internals.js';
import { decimal, integerConstant, lastDecimal, literalNumber } from './numbers.js';
import type { NumberList, Pos } from './reader-state.js';
import { lookalike } from './scanner.js';
import { CAT_BEGIN, CAT_END, END_OF_ARG, isCat, isCs, isOther, isSpaceToken, showTokens } from './tokens.js';
import type { Argument } from './unexpanded.js';

/** What reading a point list needs of the reader. */
export interface PointListHost {
  readonly ex: Expander;
  error(message: string, at: Pos): void;
  /** Whether a control sequence means something to the reader or the document. */
  known(t: number): boolean;
  /** Scratch room for the numbers read (see `takePoints`). */
  points: number[];
}

/** A list up to this long is copied out of the scratch; a longer one takes the scratch itself. */
const SHORT_LIST = 1024;

/**
 * The first `count` numbers of `host.points` as a list of their own. A short list is an exact
 * copy: a list grown by appending keeps spare room (17 slots for a 2-number mark, up to half
 * its length again) for as long as the figure lives. A long list takes the scratch array
 * itself, cut to its length, where a copy would cost more than the room it saves.
 */
export function takePoints(host: { points: number[] }, count: number): number[] {
  const list = host.points;
  if (count <= SHORT_LIST) return list.slice(0, count);
  list.length = count;
  host.points = [];
  return list;
}

/** The items of the point list `a` of `cmd` (split at spaces), each a number; faults reported. */
export function pointItems(host: PointListHost, a: Argument, cmd: string, what: string): NumberList {
  const nums = host.points;
  let count = 0;
  let ok = true;
  const t = a.t;
  let k = a.from;
  // (an item's expansion reads no point list, so nothing else writes to `nums` meanwhile)
  // the items after the one being read stay where they are while it expands
  host.ex.input.holds++;
  while (k < a.to) {
    while (k < a.to && isSpaceToken(t[k])) k++;
    if (k >= a.to) break;
    let e = k;
    let depth = 0;
    while (e < a.to && !(depth === 0 && isSpaceToken(t[e]))) {
      if (isCat(t[e], CAT_BEGIN)) depth++;
      else if (isCat(t[e], CAT_END)) depth--;
      e++;
    }
    // an item of characters only expands to itself: its number is read from the tokens as they are
    const v = literalNumber(t, k, e) ?? expandedItem(host, a, k, e, cmd, what);
    if (v === null) ok = false;
    else nums[count++] = v;
    k = e;
  }
  host.ex.input.holds--;
  return { nums: takePoints(host, count), ok };
}

/**
 * One item of a point list, `a.t[from..to)`, expanded: optional signs, then a decimal constant
 * or an integer, nothing after; null when it is not one (reported).
 */
function expandedItem(host: PointListHost, a: Argument, from: number, to: number, cmd: string, what: string) {
  const ex = host.ex;
  const inp = ex.input;
  const list = a.t;
  let f = from,
    e = to;
  // `{1.5}` as a whole item loses its braces, as a delimited argument does
  if (e - f >= 2 && isCat(list[f], CAT_BEGIN) && isCat(list[e - 1], CAT_END)) {
    f++;
    e--;
  }
  inp.pushEnd(a.at[to - 1], inp.origin);
  inp.push(list, a.at, inp.origin, f, e);
  let negative = false;
  let t = ex.nextExpanded();
  const pos = ex.pos();
  for (; ; t = ex.nextExpanded()) {
    if (isOther(t, 45)) negative = !negative;
    else if (!isOther(t, 43) && !isSpaceToken(t)) break;
  }
  let value: number | null = null;
  let fault = '';
  if (isCs(t)) {
    const iv = internal(ex, t, pos);
    if (iv?.type === 'count') value = iv.value;
    else if (iv?.type === 'unknown') fault = unknownValue(iv);
    else if (iv) fault = `\\${iv.name} is a dimension, not a number`;
    else if (!host.known(t)) fault = `undefined control sequence \\${ex.name(t)}`;
  } else if (isOther(t, 34) || isOther(t, 39) || isOther(t, 96)) {
    // "hex, 'octal, `c: TeX's integer constants are factors too
    value = integerConstant(ex, t);
  } else if (decimal(ex, t)) value = lastDecimal.value;
  // after the number only spaces (TeX reads the package's unit next)
  let rest = ex.nextExpanded();
  while (isSpaceToken(rest)) rest = ex.nextExpanded();
  if (rest !== END_OF_ARG) {
    if (value !== null) value = null;
    while (rest !== END_OF_ARG && rest !== EOF) rest = inp.next();
  }
  if (value === null) {
    const quote = showTokens(list, inp.names, from, to);
    const note = fault ? '' : lookalike(quote);
    host.error(
      fault
        ? `\\${cmd}: ${fault} in the ${what}`
        : `\\${cmd}: expected a number in the ${what}, got "${quote}"${note ? ': ' + note : ''}`,
      pos,
    );
    return null;
  }
  if (negative) value = -value;
  if (!(Math.abs(value) <= MAX_COORDINATE)) {
    host.error(
      `\\${cmd}: ${showTokens(list, inp.names, from, to)} is beyond the largest coordinate 2^15 - 1 = ${MAX_COORDINATE}`,
      pos,
    );
    return null;
  }
  return value === 0 ? 0 : value;
}
