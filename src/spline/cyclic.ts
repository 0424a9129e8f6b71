/*
 * The closed spline: equations (C2) of open.ts at every knot, indices modulo n,
 *
 *     h_i d_{i-1} + 2(h_{i-1} + h_i) d_i + h_{i-1} d_{i+1} = h_i u_{i-1} + h_{i-1} u_i,
 *
 * a cyclic tridiagonal system (uniform: the manual's matrix, 4 on the diagonal, 1 beside it and
 * in the corners). It is solved exactly by bordered Gaussian elimination, which is what the
 * manual's CSPLINE does (with f_1 = 1/4; the printed 1/2 is wrong, see NOTES.md), with d_{n-1}
 * as the border unknown:
 *
 * - The forward pass over rows 0 .. n-2 is an open spline's (uniform.ts, knot-rows.ts) with
 *   row 0 wrapping round to a_{n-1}: it leaves d_i + c_i d_{i+1} + g_i d_{n-1} = r_i, where the
 *   border coefficients g_i do not change c_i or r_i. They start from the corner,
 *   g_0 = c_0 h_0 / h_{n-1}, and follow g_i = -g_{i-1} c_i h_i / h_{i-1} (the pivot is
 *   sup_i / c_i, sup and sub as in knot-rows.ts); row n-2's d_{n-1} is its d_{i+1}, so its
 *   border coefficient is c_{n-2} + g_{n-2}.
 * - Row n-1 is eliminated by rows 0 .. n-2 (border, below): scaled to a leading coefficient 1,
 *   its coefficient of d_{i+1} after row i is lambda_{i+1} = -lambda_i c_i, and it collects
 *   M = sum lambda_i g_i and P = sum lambda_i r_i; what is left is mu d_{n-1} = rho.
 * - With d_{n-1} known, r_i - g_i d_{n-1} is each row's right-hand side, and the open spline's
 *   back substitution gives every d_i.
 *
 * g_i and lambda_i decay by about 1/4 a row (c_i h_i / h_{i-1} < 1/2). Once one falls below
 * TINY it is set to zero, and from there on, where both are zero, the rows are exactly an open
 * spline's: the border work is about a hundred rows whatever n.
 */
import type { Parameterization } from './types.js';
import { backUniform, forwardUniform, UNIFORM_TABLES } from './uniform.js';
import { backKnots, eliminateKnots } from './knot-rows.js';

/**
 * Border terms below TINY = 2^-200 (6e-61 relative to their start at about 1; some 105 rows
 * from the seam) are set to zero: what is dropped lies some forty decimal orders of magnitude
 * below the rounding error (2^-53 = 1e-16), and their products never reach the subnormal
 * range, where x86 arithmetic is many times slower.
 */
const TINY = 2 ** -200;

/**
 * Solves the cyclic system for n >= 2 points `coords[0 ..]` and writes the closed Bezier path
 * (2 + 6n numbers, ending at the first point) into `out`. Returns the count written. Two
 * points: both tangents are zero (the right-hand sides cancel), the path runs straight there
 * and back with its control points on the points.
 * @internal
 */
export function solveCyclic(
  coords: Float64Array,
  n: number,
  parameterization: Parameterization,
  out: Float64Array,
): number {
  if (n === 2) {
    for (let k = 0; k < 14; k += 2) {
      const j = k >= 4 && k <= 8 ? 2 : 0;
      out[k] = coords[j];
      out[k + 1] = coords[j + 1];
    }
    return 14;
  }
  const table = UNIFORM_TABLES.closed;
  const uniform = parameterization === 'uniform';
  const L = 2 * (n - 1);
  const kL = 6 * (n - 1);
  if (uniform) {
    forwardUniform(coords, 0, n, table, (coords[2] - coords[L]) * 0.25, (coords[3] - coords[L + 1]) * 0.25, out);
  } else {
    eliminateKnots(coords, 0, n, 'closed', parameterization, out);
  }
  border(coords, n, table, uniform, out);
  // d_{n-1} is in the slot of z_{n-1}, which the back substitution does not touch.
  const hB = uniform ? 1 : out[kL + 5]; // h_{n-1}
  const dx = out[kL + 2];
  const dy = out[kL + 3];
  out[kL + 2] = coords[L] + hB * dx;
  out[kL + 3] = coords[L + 1] + hB * dy;
  if (uniform) backUniform(n, table, dx, dy, out);
  else backKnots(n, dx, dy, out);
  // The seam segment's w_{n-1} = a_0 - h_{n-1} d_0, with d_0 left in the slot of a_0.
  out[kL + 4] = coords[0] - hB * out[0];
  out[kL + 5] = coords[1] - hB * out[1];
  out[0] = out[kL + 6] = coords[0];
  out[1] = out[kL + 7] = coords[1];
  return 2 + 6 * n;
}

/**
 * Eliminates row n-1 after the forward pass, with the factors c_i from `table` for uniform
 * knots, else from their slots with the intervals h_i (both are read, then one is chosen, as
 * in knot-rows.ts); writes d_{n-1} into the slot of z_{n-1} and subtracts g_i d_{n-1} from each
 * r_i that has a border coefficient.
 */
function border(coords: Float64Array, n: number, table: Float64Array, uniform: boolean, out: Float64Array): void {
  const hB = uniform ? 1 : out[6 * n - 1]; // h_{n-1}
  let c = factor(table, uniform, out, 0);
  let h = interval(uniform, out, 0);
  let g = c * (h / hB);
  let M = g;
  let Px = out[2];
  let Py = out[3];
  let lam = -c;
  let head = 1; // rows 0 .. head-1 have a border coefficient
  for (let i = 1; i < n - 2 && (g !== 0 || lam !== 0); i++) {
    const hi = interval(uniform, out, i);
    c = factor(table, uniform, out, i);
    g = nextBorder(g, c, hi / h);
    h = hi;
    M += lam * g;
    Px += lam * out[6 * i + 2];
    Py += lam * out[6 * i + 3];
    lam = -lam * c;
    if (lam < TINY && lam > -TINY) lam = 0;
    head = i + 1;
  }
  // Row n-2, whose d_{i+1} is d_{n-1}, and row n-1 itself, times h_{n-2} h_{n-1}.
  const kN = 6 * (n - 2);
  const hN = interval(uniform, out, n - 2);
  const cN = factor(table, uniform, out, n - 2);
  const gN = head === n - 2 ? -g * cN * (hN / h) : 0;
  const sN = hN * hN;
  const sB = hB * hB;
  const supL = sN * hB;
  const l = supL * lam + sB * hN;
  const mu = 2 * (hN + hB) * hN * hB - supL * M - l * (cN + gN);
  const L = 2 * (n - 1);
  const dx = (sB * (coords[L] - coords[L - 2]) + sN * (coords[0] - coords[L]) - supL * Px - l * out[kN + 2]) / mu;
  const dy =
    (sB * (coords[L + 1] - coords[L - 1]) + sN * (coords[1] - coords[L + 1]) - supL * Py - l * out[kN + 3]) / mu;
  out[6 * n - 4] = dx;
  out[6 * n - 3] = dy;
  out[kN + 2] -= gN * dx;
  out[kN + 3] -= gN * dy;
  // The same g_i again, now that d_{n-1} is known.
  h = interval(uniform, out, 0);
  g = factor(table, uniform, out, 0) * (h / hB);
  for (let i = 0; i < head; i++) {
    if (i > 0) {
      const hi = interval(uniform, out, i);
      g = nextBorder(g, factor(table, uniform, out, i), hi / h);
      h = hi;
    }
    out[6 * i + 2] -= g * dx;
    out[6 * i + 3] -= g * dy;
  }
}

/** The factor c_i of row i: from the table, or from its slot (both read, then one chosen). */
function factor(table: Float64Array, uniform: boolean, out: Float64Array, i: number): number {
  const tabled = table[Math.min(i, table.length - 1)];
  const stored = out[6 * i + 4];
  return uniform ? tabled : stored;
}

/** The interval h_i: 1, or from its slot (read either way). */
function interval(uniform: boolean, out: Float64Array, i: number): number {
  const stored = out[6 * i + 5];
  return uniform ? 1 : stored;
}

/** g_i = -g_{i-1} c_i h_i / h_{i-1}, set to zero below TINY. */
function nextBorder(g: number, c: number, ratio: number): number {
  const next = -g * c * ratio;
  return next < TINY && next > -TINY ? 0 : next;
}
