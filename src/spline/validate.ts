import type { Parameterization, SplineKind, SplineOptions, XYPoint } from './types.js';
import { KINDS, MAX_POINTS, MIN_POINTS, PARAMETERIZATIONS, describe } from './buffers.js';

/**
 * Largest coordinate magnitude `spline()` accepts. Beyond it squared distances and the
 * products inside the solve could overflow; 1e150 leaves a wide margin and no drawing needs more.
 * @example spline([0, 0, 2e150, 0]) // RangeError: coords[2] must be at most 1e+150 in magnitude
 */
export const SPLINE_COORDINATE_LIMIT = 1e150;

/**
 * Reads `spline()`'s options, filling the defaults (`natural`, `uniform`). Throws a TypeError
 * for options that are not an object, values that are not strings or an `out` that is not a
 * Float64Array, a RangeError for an unknown kind or parameterization.
 *
 * @example readSplineOptions({ kind: 'closed' }) // { kind: 'closed', parameterization: 'uniform', out: undefined }
 */
export function readSplineOptions(options: SplineOptions | undefined): {
  kind: SplineKind;
  parameterization: Parameterization;
  out: Float64Array | undefined;
} {
  if (options === undefined || options === null)
    return { kind: 'natural', parameterization: 'uniform', out: undefined };
  if (typeof options !== 'object') throw new TypeError(`options must be an object, got ${describe(options)}`);
  const { kind = 'natural', parameterization = 'uniform', out } = options;
  if (typeof kind !== 'string') throw new TypeError(`options.kind must be a string, got ${describe(kind)}`);
  if (!KINDS.includes(kind))
    throw new RangeError(`options.kind must be one of ${KINDS.join(', ')}, got ${describe(kind)}`);
  if (typeof parameterization !== 'string') {
    throw new TypeError(`options.parameterization must be a string, got ${describe(parameterization)}`);
  }
  if (!PARAMETERIZATIONS.includes(parameterization)) {
    throw new RangeError(
      `options.parameterization must be one of ${PARAMETERIZATIONS.join(', ')}, got ${describe(parameterization)}`,
    );
  }
  if (out !== undefined && !(out instanceof Float64Array)) {
    throw new TypeError(`options.out must be a Float64Array, got ${describe(out)}`);
  }
  return { kind, parameterization, out };
}

/** The forms of a point list: flat numbers, [x, y] pairs, {x, y} objects. */
type Form = 'flat' | 'pairs' | 'objects';

/**
 * The form of a point list, told by its first element (a list without one is flat, so that
 * its length is checked before any element is read).
 */
function formOf(coords: ArrayLike<unknown>): Form {
  if (coords.length === 0 || coords instanceof Float64Array) return 'flat';
  const first = coords[0];
  if (typeof first === 'number' || first === undefined) return 'flat';
  if (Array.isArray(first) || ArrayBuffer.isView(first)) return 'pairs';
  if (first !== null && typeof first === 'object') return 'objects';
  throw new TypeError(`coords[0] must be a number, an [x, y] pair or an {x, y} point, got ${describe(first)}`);
}

/**
 * Checks a point list for `kind` and returns its coordinates as a Float64Array `x1 y1 x2 y2
 * ...` (the argument itself when it already is one, else a copy). The list is flat numbers,
 * `[x, y]` pairs or `{x, y}` objects, told by its first element. Throws a TypeError when
 * `coords` is not array-like or holds an element of another form or a non-number, a
 * RangeError for an odd count of flat numbers, a NaN, an infinity, a magnitude above
 * `SPLINE_COORDINATE_LIMIT`, fewer points than the kind needs (`MIN_POINTS`) or more than 350 million.
 *
 * @example
 * checkCoordinates([0, 0, 1, 1], 'natural') // Float64Array [0, 0, 1, 1]
 * checkCoordinates([[0, 0], [1, 1]], 'natural') // the same
 * checkCoordinates([{ x: 0, y: 0 }, { x: 1, y: 1 }], 'natural') // the same
 */
export function checkCoordinates(coords: PointList, kind: SplineKind): Float64Array {
  return readCoordinates(coords, kind, false);
}

/**
 * The copy of a point list that is not a Float64Array, kept by `spline()` from one call to the
 * next (the solve needs the coordinates only while it runs), up to SCRATCH_LIMIT numbers
 * (1 MiB): fresh memory is what a call costs most (docs/performance.md).
 */
let scratch = new Float64Array(0);
let scratchInUse = false;
const SCRATCH_LIMIT = 2 ** 17;

/**
 * `checkCoordinates`, copying into the reused buffer when `reuse` and the buffer is free (a
 * getter of a point list may call `spline()` again); `releaseCoordinates` frees it. @internal
 */
export function readCoordinates(coords: PointList, kind: SplineKind, reuse: boolean): Float64Array {
  if (coords === null || typeof coords !== 'object') {
    throw new TypeError(
      `coords must be an array-like of numbers, [x, y] pairs or {x, y} points, got ${describe(coords)}`,
    );
  }
  const length = coords.length;
  if (typeof length !== 'number' || !Number.isInteger(length) || length < 0) {
    throw new TypeError(`coords must be an array-like of numbers (with an integer length), got ${describe(coords)}`);
  }
  const form = formOf(coords);
  if (form === 'flat' && length % 2 !== 0)
    throw new RangeError(`coords must hold an even number of coordinates (x y pairs), got ${length}`);
  const n = form === 'flat' ? length / 2 : length;
  const name = form === 'flat' ? 'coords' : 'points';
  const min = MIN_POINTS[kind];
  if (n < min) {
    throw new RangeError(
      `${name}: a ${kind} spline needs at least ${min} points${kind === 'directed' ? ' (the two guides included)' : ''}, got ${n}`,
    );
  }
  if (n > MAX_POINTS) throw new RangeError(`${name}: at most ${MAX_POINTS} points, got ${n}`);
  if (coords instanceof Float64Array) {
    // The common case, and the one the editor's hot path takes: a branch-free filter, exact below.
    if (!withinLimit(coords)) {
      for (let i = 0; i < length; i++) {
        const v = coords[i];
        if (!(v <= SPLINE_COORDINATE_LIMIT && v >= -SPLINE_COORDINATE_LIMIT)) throw badNumber(v, `coords[${i}]`);
      }
    }
    return coords;
  }
  const size = 2 * n;
  let result: Float64Array;
  if (reuse && !scratchInUse && size <= SCRATCH_LIMIT) {
    if (scratch.length < size) scratch = new Float64Array(Math.min(SCRATCH_LIMIT, Math.max(size, 2 * scratch.length)));
    result = scratch.subarray(0, size);
    scratchInUse = true;
    try {
      copyCoordinates(coords, form, n, result);
    } catch (error) {
      scratchInUse = false;
      throw error;
    }
  } else {
    result = new Float64Array(size);
    copyCoordinates(coords, form, n, result);
  }
  return result;
}

/** Gives the reused buffer back after a solve that read `points`. @internal */
export function releaseCoordinates(points: Float64Array): void {
  if (points.buffer === scratch.buffer) scratchInUse = false;
}

/** Copies the n points of a list of the given form into `result`, checking each coordinate. */
function copyCoordinates(coords: PointList, form: Form, n: number, result: Float64Array): void {
  const length = coords.length;
  if (form === 'flat') {
    const list = coords as ArrayLike<unknown>;
    for (let i = 0; i < length; i++) result[i] = coordinate(list[i], 'coords', i, '');
  } else if (form === 'pairs') {
    const list = coords as ArrayLike<unknown>;
    for (let i = 0; i < n; i++) {
      const p = list[i] as ArrayLike<unknown>;
      if (!(Array.isArray(p) || ArrayBuffer.isView(p))) throw wrongForm(p, i, 'an [x, y] pair');
      if (p.length !== 2) throw new RangeError(`points[${i}] must be an [x, y] pair, got ${p.length} numbers`);
      result[2 * i] = coordinate(p[0], 'points', i, '[0]');
      result[2 * i + 1] = coordinate(p[1], 'points', i, '[1]');
    }
  } else {
    const list = coords as ArrayLike<unknown>;
    for (let i = 0; i < n; i++) {
      const p = list[i] as Partial<XYPoint> | null;
      if (p === null || typeof p !== 'object' || Array.isArray(p)) throw wrongForm(p, i, 'an {x, y} point');
      result[2 * i] = coordinate(p.x, 'points', i, '.x');
      result[2 * i + 1] = coordinate(p.y, 'points', i, '.y');
    }
  }
}

/** A point list in any of the forms `spline()` reads. */
export type PointList = ArrayLike<number> | ArrayLike<readonly [number, number]> | ArrayLike<XYPoint>;

/** One checked coordinate, named `${list}[${i}]${part}` in an error. */
function coordinate(v: unknown, list: string, i: number, part: string): number {
  if (typeof v !== 'number') {
    const what = list === 'coords' && v !== null && typeof v === 'object' ? ' (coords[0] is a number)' : '';
    throw new TypeError(`${list}[${i}]${part} must be a number${what}, got ${describe(v)}`);
  }
  if (!(v <= SPLINE_COORDINATE_LIMIT && v >= -SPLINE_COORDINATE_LIMIT)) throw badNumber(v, `${list}[${i}]${part}`);
  return v;
}

function wrongForm(p: unknown, i: number, form: string): TypeError {
  return new TypeError(`points[${i}] must be ${form} like points[0], got ${describe(p)}`);
}

/** 2^530: v * FILTER_SCALE overflows to an infinity for every |v| above 5.1e148 (below the limit). */
const FILTER_SCALE = 2 ** 530;

/**
 * True when every number of `coords` is finite and at most 5.1e148 in magnitude (then all are
 * within SPLINE_COORDINATE_LIMIT); false when one may not be, which the exact check then decides.
 * Each v * 2^530 is finite exactly when |v| < 1.797e308 / 2^530 = 5.1e148, and times 0 it is 0,
 * or NaN for an infinity or a NaN, which the sum keeps. One multiply-add per number and no
 * branch (docs/performance.md has its measure).
 */
function withinLimit(coords: Float64Array): boolean {
  const s = FILTER_SCALE;
  const length = coords.length;
  let acc = 0;
  let i = 0;
  // Four at a time: a sum that overflows only sends the list to the exact check.
  for (; i + 3 < length; i += 4) acc += (coords[i] * s + coords[i + 1] * s + coords[i + 2] * s + coords[i + 3] * s) * 0;
  for (; i < length; i++) acc += coords[i] * s * 0;
  return acc === 0;
}

function badNumber(v: number, name: string): RangeError {
  return new RangeError(
    v !== v || v === Infinity || v === -Infinity
      ? `${name} must be finite, got ${v}`
      : `${name} must be at most ${SPLINE_COORDINATE_LIMIT} in magnitude, got ${v}`,
  );
}
