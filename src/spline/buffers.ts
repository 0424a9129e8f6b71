import type { Parameterization, SplineKind } from './types.js';

/**
 * Fewest points in the coordinate list each kind accepts (directed: the two guides included).
 * @example MIN_POINTS.directed // 4: a_0, a_1, a_2, a_3 give one guided cubic
 */
export const MIN_POINTS: Readonly<Record<SplineKind, number>> = { natural: 2, closed: 2, directed: 4, parabolic: 2 };

/**
 * Most points a spline may have: the solvers index their buffers with 32-bit integers (V8 then
 * adds without overflow checks), and 2 + 6n numbers must stay below 2^31. 350 million points
 * make a 16.8 GB result; no drawing comes near.
 * @example spline({ length: 2 * (MAX_POINTS + 1) } as ArrayLike<number>) // RangeError: coords: at most 350000000 points ...
 * @internal
 */
export const MAX_POINTS = 350_000_000;

/** @internal */
export const KINDS: readonly SplineKind[] = ['natural', 'closed', 'directed', 'parabolic'];
/** @internal */
export const PARAMETERIZATIONS: readonly Parameterization[] = ['uniform', 'chordal', 'centripetal'];

/**
 * Length of the Bezier path data of a spline of `kind` through a list of `pointCount` points
 * (for `directed` the two guide points included): 2 + 6 x segments, the size of the `out`
 * buffer a low-level solver needs. 0 when the list is too short for the kind.
 *
 * @example
 * const out = new Float64Array(splineDataLength('natural', 5)); // 26 numbers: 4 segments
 * splineDataLength('closed', 4); // 26: 4 segments, back to the start
 */
export function splineDataLength(kind: SplineKind, pointCount: number): number {
  if (typeof pointCount !== 'number' || !Number.isInteger(pointCount) || pointCount < 0) {
    throw new RangeError(`pointCount must be a non-negative integer, got ${describe(pointCount)}`);
  }
  const min = MIN_POINTS[kind];
  if (min === undefined || !Object.hasOwn(MIN_POINTS, kind)) {
    throw new RangeError(`kind must be one of ${KINDS.join(', ')}, got ${describe(kind)}`);
  }
  if (pointCount < min) return 0;
  const segments = kind === 'closed' ? pointCount : kind === 'directed' ? pointCount - 3 : pointCount - 1;
  return 2 + 6 * segments;
}

/** @internal A short description of a bad value for an error message. */
export function describe(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(value);
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'object') return 'an object';
  if (typeof value === 'function') return 'a function';
  return String(value);
}

/**
 * Checks what a low-level solver can check in O(1): types, point count, parameterization and
 * buffer size. @internal
 */
export function checkSolverArguments(
  kind: SplineKind,
  coords: Float64Array,
  out: Float64Array,
  parameterization: Parameterization,
): void {
  if (!(coords instanceof Float64Array)) throw new TypeError(`coords must be a Float64Array, got ${describe(coords)}`);
  if (!(out instanceof Float64Array)) throw new TypeError(`out must be a Float64Array, got ${describe(out)}`);
  if (coords.length % 2 !== 0)
    throw new RangeError(`coords must hold an even number of coordinates, got ${coords.length}`);
  if (!PARAMETERIZATIONS.includes(parameterization)) {
    throw new RangeError(
      `parameterization must be one of ${PARAMETERIZATIONS.join(', ')}, got ${describe(parameterization)}`,
    );
  }
  const n = coords.length / 2;
  const min = MIN_POINTS[kind];
  if (n < min) throw new RangeError(`coords: a ${kind} spline needs at least ${min} points, got ${n}`);
  if (n > MAX_POINTS) throw new RangeError(`coords: at most ${MAX_POINTS} points, got ${n}`);
  const size = splineDataLength(kind, n);
  if (out.length < size) throw new RangeError(`out must hold at least ${size} numbers, got ${out.length}`);
}
