import type { Parameterization, SplineKind, SplineOptions } from './types.js';
import { KINDS, MIN_POINTS, PARAMETERIZATIONS, describe } from './buffers.js';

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
export function readSplineOptions(options: SplineOptions | undefined): { kind: SplineKind; parameterization: Parameterization } {
  if (options === undefined || options === null) return { kind: 'natural', parameterization: 'uniform' };
  if (typeof options !== 'object') throw new TypeError(`options must be an object, got ${describe(options)}`);
  const { kind = 'natural', parameterization = 'uniform' } = options;
  if (typeof kind !== 'string') throw new TypeError(`options.kind must be a string, got ${describe(kind)}`);
  if (!KINDS.includes(kind)) throw new RangeError(`options.kind must be one of ${KINDS.join(', ')}, got ${describe(kind)}`);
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
 * `SPLINE_COORDINATE_LIMIT`, or fewer points than the kind needs (`MIN_POINTS`).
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
  if (length % 2 !== 0) throw new RangeError(`coords must hold an even number of coordinates (x y pairs), got ${length}`);
  const n = length / 2;
  const min = MIN_POINTS[kind];
  if (n < min) {
    throw new RangeError(
      `coords: a ${kind} spline needs at least ${min} points${kind === 'directed' ? ' (the two guides included)' : ''}, got ${n}`,
    );
  }
  if (coords instanceof Float64Array) {
    // The common case, and the one the editor's hot path takes: one comparison pair per number.
    for (let i = 0; i < length; i++) {
      const v = coords[i];
      if (!(v <= SPLINE_COORDINATE_LIMIT && v >= -SPLINE_COORDINATE_LIMIT)) throw badNumber(v, i);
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

function badNumber(v: number, i: number): RangeError {
  return new RangeError(
    v !== v || v === Infinity || v === -Infinity
      ? `coords[${i}] must be finite, got ${v}`
      : `coords[${i}] must be at most ${SPLINE_COORDINATE_LIMIT} in magnitude, got ${v}`,
  );
}
