/** Constants and tables shared by the solvers (the equations are in open-system.ts). */

/** End conditions of an open spline. @internal */
export const END_NATURAL = 0;
/** @internal */
export const END_PARABOLIC = 1;
/** @internal */
export const END_DIRECTED = 2;
/** Parameterizations as numbers inside the solvers. @internal */
export const UNIFORM = 0;
/** @internal */
export const CHORDAL = 1;
/** @internal */
export const CENTRIPETAL = 2;

/** Raw knot intervals outside [H_LO, H_HI] send the solve to the normalised path; continuants stay in [Q_LO, Q_HI]. @internal */
export const H_LO = 1e-30;
/** @internal */
export const H_HI = 1e30;
/** @internal */
export const Q_LO = 1e-100;
/** @internal */
export const Q_HI = 1e100;

/**
 * c_0, c_1, ... for uniform knots, c_i = 1/(4 - c_{i-1}), up to the first repeated value (its
 * floating-point fixed point): c_i = table[min(i, length - 1)]. @internal
 */
export function settleTable(c0: number): Float64Array {
  const v = [c0];
  let c = c0;
  for (;;) {
    const next = 1 / (4 - c);
    if (next === c) break;
    v.push(next);
    c = next;
    if (v.length > 500) throw new Error('settleTable: no fixed point'); // cannot happen: a contraction by 0.07
  }
  return Float64Array.from(v);
}

/** @internal The tables for the first-row factor c_0 of each end condition (natural 2d_0 + d_1, parabolic d_0 + d_1, directed d_0). */
export const TABLES = [settleTable(0.5), settleTable(1), settleTable(0)];
