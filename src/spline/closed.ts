import type { Parameterization } from './types.js';
import { checkSolverArguments } from './buffers.js';
import { solveCyclic } from './cyclic.js';

/**
 * The closed spline through the points `coords` (at least 2): n segments, the last from a_n
 * back to a_1, C2 everywhere including the seam; equations (*) modulo n solved exactly (see
 * cyclic-system.ts). Two points give the doubled straight segment a_1 a_2 a_1 (the exact
 * solution of the cyclic system: both tangents are zero, control points on the points). Same
 * buffer and return value as `solveNatural`; allocates nothing.
 *
 * @example
 * const coords = new Float64Array([1, 0, 0, 1, -1, 0, 0, -1]); // four points on the unit circle
 * const out = new Float64Array(splineDataLength('closed', 4)); // 26 numbers, 4 segments
 * solveClosed(coords, out); // out = [1, 0, 1, 0.5, 0.5, 1, 0, 1, ..., 1, -0.5, 1, 0]
 */
export function solveClosed(
  coords: Float64Array,
  out: Float64Array,
  parameterization: Parameterization = 'uniform',
): number {
  checkSolverArguments('closed', coords, out, parameterization);
  return solveCyclic(coords, coords.length >> 1, parameterization, out);
}
