import type { Parameterization, SplineKind, SplineOptions } from './types.js';
import { KINDS, MAX_POINTS, MIN_POINTS, PARAMETERIZATIONS, describe } from './buffers.js';

/**
 * Largest coordinate magnitude `spline()` accepts. Beyond it squared distances and the
 * products inside the solve could overflow; 1e150 leaves a wide margin and no drawing needs more.
 * @example spline([0, 0, 2e150, 0]) // RangeError: coords[2] must be at most 1e+150 in magnitude
 */
export const SPLINE_COORDINATE_LIMIT = 1e150;

/**
 * Reads `spline()`'s options, filling the defaults (`natural`, `uniform`). Throws a TypeError
 * for options that are not an object or values that are not strings, a RangeError for an
 * unknown kind or parameterization.
 *
 * @example readSplineOptions({ kind: 'closed' }) // { kind: 'closed', parameterization: 'uniform' }
 */
export function readSplineOptions(options: SplineOptions | undefined): {
  kind: SplineKind;
  parameterization: Parameterization;
} {
  if (options === undefined || options === null) return { kind: 'natural', parameterization: 'uniform' };
  if (typeof options !== 'object') throw new TypeError(`options must be an object, got ${describe(options)}`);
  const { kind = 'natural', parameterization = 'uniform' } = options;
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
  return { kind, parameterization };
}

/**
 * Checks a coordinate list for `kind` and returns it as a Float64Array (the argument itself
 * when it already is one, else a copy). Throws a TypeError when `coords` is not array-like or
 * holds a non-number, a RangeError for an odd count, a NaN, an infinity, a magnitude above
 * `SPLINE_COORDINATE_LIMIT`, fewer points than the kind needs (`MIN_POINTS`) or more than 350 million.
 *
 * @example checkCoordinates([0, 0, 1, 1], 'natural') // Float64Array [0, 0, 1, 1]
 */
export function checkCoordinates(coords: ArrayLike<number>, kind: SplineKind): Float64Array {
  if (coords === null || typeof coords !== 'object') {
    throw new TypeError(`coords must be an array-like of numbers, got ${describe(coords)}`);
  }
  const length = coords.length;
  if (typeof length !== 'number' || !Number.isInteger(length) || length < 0) {
    throw new TypeError(`coords must be an array-like of numbers (with an integer length), got ${describe(coords)}`);
  }
  if (length % 2 !== 0)
    throw new RangeError(`coords must hold an even number of coordinates (x y pairs), got ${length}`);
  const n = length / 2;
  const min = MIN_POINTS[kind];
  if (n < min) {
    throw new RangeError(
      `coords: a ${kind} spline needs at least ${min} points${kind === 'directed' ? ' (the two guides included)' : ''}, got ${n}`,
    );
  }
  if (n > MAX_POINTS) throw new RangeError(`coords: at most ${MAX_POINTS} points, got ${n}`);
  if (coords instanceof Float64Array) {
    // The common case, and the one the editor's hot path takes: a branch-free filter, exact below.
    if (!withinLimit(coords)) {
      for (let i = 0; i < length; i++) {
        const v = coords[i];
        if (!(v <= SPLINE_COORDINATE_LIMIT && v >= -SPLINE_COORDINATE_LIMIT)) throw badNumber(v, i);
      }
    }
    return coords;
  }
  const result = new Float64Array(length);
  for (let i = 0; i < length; i++) {
    const v = coords[i];
    if (typeof v !== 'number') throw new TypeError(`coords[${i}] must be a number, got ${describe(v)}`);
    if (!(v <= SPLINE_COORDINATE_LIMIT && v >= -SPLINE_COORDINATE_LIMIT)) throw badNumber(v, i);
    result[i] = v;
  }
  return result;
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

function badNumber(v: number, i: number): RangeError {
  return new RangeError(
    v !== v || v === Infinity || v === -Infinity
      ? `coords[${i}] must be finite, got ${v}`
      : `coords[${i}] must be at most ${SPLINE_COORDINATE_LIMIT} in magnitude, got ${v}`,
  );
}
