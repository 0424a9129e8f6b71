import type { Parameterization, SplineKind } from './types.js';

/** Fewest points in the coordinate list each kind accepts (directed: the two guides included). */
export const MIN_POINTS: Readonly<Record<SplineKind, number>> = { natural: 2, closed: 2, directed: 4, parabolic: 2 };

/**
 * Sizes of the buffers a low-level solver needs for a list of `pointCount` points (for
 * `directed` the two guide points included): `output` numbers of Bezier path data
 * (2 + 6 x segments) and `scratch` numbers of working space.
 *
 * @example
 * const { output, scratch } = splineBufferSizes('natural', 5); // { output: 26, scratch: 15 }
 * const out = new Float64Array(output), work = new Float64Array(scratch);
 */
export function splineBufferSizes(kind: SplineKind, pointCount: number): { output: number; scratch: number } {
  if (!Number.isInteger(pointCount) || pointCount < 0) {
    throw new RangeError(`pointCount must be a non-negative integer, got ${String(pointCount)}`);
  }
  const min = MIN_POINTS[kind];
  if (min === undefined) throw new RangeError(`kind must be one of ${KINDS.join(', ')}, got ${describe(kind)}`);
  if (pointCount < min) return { output: 0, scratch: 0 };
  const interpolated = kind === 'directed' ? pointCount - 2 : pointCount;
  const segments = kind === 'closed' ? pointCount : interpolated - 1;
  return { output: 2 + 6 * segments, scratch: 3 * interpolated };
}

/** @internal */
export const KINDS: readonly SplineKind[] = ['natural', 'closed', 'directed', 'parabolic'];
/** @internal */
export const PARAMETERIZATIONS: readonly Parameterization[] = ['uniform', 'chordal', 'centripetal'];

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
 * Checks what a low-level solver can check in O(1): point count, parameterization and buffer
 * sizes. Returns the number of points. @internal
 */
export function checkSolverArguments(
  kind: SplineKind,
  coords: Float64Array,
  out: Float64Array,
  scratch: Float64Array,
  parameterization: Parameterization,
): number {
  if (!(coords instanceof Float64Array)) throw new TypeError(`coords must be a Float64Array, got ${describe(coords)}`);
  if (!(out instanceof Float64Array)) throw new TypeError(`out must be a Float64Array, got ${describe(out)}`);
  if (!(scratch instanceof Float64Array)) throw new TypeError(`scratch must be a Float64Array, got ${describe(scratch)}`);
  if (coords.length % 2 !== 0) throw new RangeError(`coords must hold an even number of coordinates, got ${coords.length}`);
  if (parameterization !== 'uniform' && parameterization !== 'chordal' && parameterization !== 'centripetal') {
    throw new RangeError(`parameterization must be one of ${PARAMETERIZATIONS.join(', ')}, got ${describe(parameterization)}`);
  }
  const n = coords.length / 2;
  const min = MIN_POINTS[kind];
  if (n < min) throw new RangeError(`coords: a ${kind} spline needs at least ${min} points, got ${n}`);
  const size = splineBufferSizes(kind, n);
  if (out.length < size.output) throw new RangeError(`out must hold at least ${size.output} numbers, got ${out.length}`);
  if (scratch.length < size.scratch) throw new RangeError(`scratch must hold at least ${size.scratch} numbers, got ${scratch.length}`);
  return n;
}
