import type { Parameterization } from './types.js';
import { checkSolverArguments } from './buffers.js';
import { computeKnotIntervals } from './knots.js';
import { solveCyclicSystem } from './cyclic-system.js';

/**
 * The closed spline through the points `coords` (at least 2): n segments, the last from a_n back
 * to a_1, C2 everywhere including the seam, equations (*) modulo n solved exactly (see
 * cyclic-system.ts). Two points give the doubled straight segment a_1 a_2 a_1 (the exact
 * solution of the cyclic system: every tangent is zero, control points on the points). Same
 * buffers and return value as `solveNatural`; allocates nothing.
 *
 * @example
 * const coords = new Float64Array([1, 0, 0, 1, -1, 0, 0, -1]); // four points on the unit circle
 * const out = new Float64Array(26), work = new Float64Array(12);
 * solveClosed(coords, out, work); // out = [1, 0, 1, 0.5, 0.5, 1, 0, 1, ...]
 */
export function solveClosed(
  coords: Float64Array,
  out: Float64Array,
  scratch: Float64Array,
  parameterization: Parameterization = 'uniform',
): number {
  const n = checkSolverArguments('closed', coords, out, scratch, parameterization);
  const uniform = parameterization === 'uniform';
  if (!uniform) computeKnotIntervals(coords, 0, n, true, parameterization, scratch);
  return solveCyclicSystem(coords, n, uniform, out, scratch);
}
