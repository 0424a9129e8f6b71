/*
 * Uniform knots (every h_i = 1): the forward and backward passes shared by open and closed
 * splines (the equations are in open.ts). The rows 1 .. n-2 are the same in both systems,
 * d_{i-1} + 4 d_i + d_{i+1} = a_{i+1} - a_{i-1}; only row 0 (set by the caller) and the last
 * unknown d_{n-1} (the open end condition, or the closed system's border, cyclic.ts) differ.
 *
 * The elimination factors c_i = 1/(4 - c_{i-1}) depend on the first row only and reach their
 * floating-point fixed point 2 - sqrt 3 within about 20 rows, so they are tabled once: the
 * uniform solve divides only at the ends. (Measured in a plain process, a uniform solve through
 * the chordal passes of knot-rows.ts with every h_i = 1 takes 1.9 to 2.2 times as long at
 * n = 10^3 .. 10^6.) Where c is constant the recurrences are stepped two rows at a time,
 * r_{i+1} = c b_{i+1} - c^2 b_i + c^2 r_{i-1}, which halves their dependency chains (one row a
 * step: 16 to 19% slower at n = 10^3 .. 10^6). Index arithmetic in the loops is written
 * (k + 2) | 0: V8 then adds 32-bit integers without an overflow check (hence MAX_POINTS).
 *
 * Slots of out for point i while solving: a_i at 6i, 6i+1 (final), r_i at 6i+2, 6i+3.
 */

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

/**
 * The factors for each first row: natural 2d_0 + d_1, parabolic d_0 + d_1, directed d_0 (all
 * divided by their diagonal), closed 4d_0 + d_1 + d_{n-1}. @internal
 */
export const UNIFORM_TABLES = {
  natural: settleTable(0.5),
  parabolic: settleTable(1),
  directed: settleTable(0),
  closed: settleTable(0.25),
} as const;

/**
 * Forward elimination r_i = (a_{i+1} - a_{i-1} - r_{i-1}) c_i for rows 1 .. n-2 of the n points
 * `coords[off ..]`, from r_0 = (rx, ry); writes a_i and r_i for i <= n-2, and a_{n-1}. @internal
 */
export function forwardUniform(
  coords: Float64Array,
  off: number,
  n: number,
  table: Float64Array,
  rx0: number,
  ry0: number,
  out: Float64Array,
): void {
  // The unary plus tells V8 that a parameter is a number: a loop variable started from a bare
  // parameter stays boxed and allocates a heap number at every row (twice as slow).
  let rx = +rx0;
  let ry = +ry0;
  const T = table.length;
  out[0] = coords[off];
  out[1] = coords[off + 1];
  out[2] = rx;
  out[3] = ry;
  const last = n - 1;
  const c = table[T - 1];
  const c2 = c * c;
  let i = 1;
  let j = off + 2;
  let k = 6;
  for (;;) {
    // One row a step while the factor comes from the table, and for the last row when an odd
    // number of rows is left after the two-row steps.
    for (; i < last && (i < T || i === last - 1); i++, j += 2, k += 6) {
      const ci = i < T ? table[i] : c;
      rx = (coords[j + 2] - coords[j - 2] - rx) * ci;
      ry = (coords[j + 3] - coords[j - 1] - ry) * ci;
      out[k] = coords[j];
      out[k + 1] = coords[j + 1];
      out[k + 2] = rx;
      out[k + 3] = ry;
    }
    if (i + 1 >= last) break;
    // The points a_{i-1}, a_i carried from one step to the next: four loads a step, not eight.
    let x0 = coords[j - 2],
      y0 = coords[j - 1];
    let x1 = coords[j],
      y1 = coords[j + 1];
    for (; i + 1 < last; i += 2, j = (j + 4) | 0, k = (k + 12) | 0) {
      const x2 = coords[(j + 2) | 0],
        y2 = coords[(j + 3) | 0];
      const x3 = coords[(j + 4) | 0],
        y3 = coords[(j + 5) | 0];
      const tx = c * (x2 - x0);
      const ty = c * (y2 - y0);
      const sx = tx - c * rx;
      const sy = ty - c * ry;
      rx = c * (x3 - x1) - c * tx + c2 * rx;
      ry = c * (y3 - y1) - c * ty + c2 * ry;
      out[k] = x1;
      out[(k + 1) | 0] = y1;
      out[(k + 2) | 0] = sx;
      out[(k + 3) | 0] = sy;
      out[(k + 6) | 0] = x2;
      out[(k + 7) | 0] = y2;
      out[(k + 8) | 0] = rx;
      out[(k + 9) | 0] = ry;
      x0 = x2;
      y0 = y2;
      x1 = x3;
      y1 = y3;
    }
  }
  out[6 * last] = coords[off + 2 * last];
  out[6 * last + 1] = coords[off + 2 * last + 1];
}

/**
 * Back substitution d_i = r_i - c_i d_{i+1} from d_{n-1} = (dx, dy) down to d_0, writing
 * z_i = a_i + d_i and w_{i-1} = a_i - d_i over the r slots. It leaves d_0 in the slot of a_0,
 * for the caller to finish the path. @internal
 */
export function backUniform(n: number, table: Float64Array, dx0: number, dy0: number, out: Float64Array): void {
  let dx = +dx0; // a number, not a boxed parameter (see forwardUniform)
  let dy = +dy0;
  const T = table.length;
  const cs = table[T - 1];
  const cs2 = cs * cs;
  const L = n - 1;
  const kL = 6 * L;
  out[kL - 2] = out[kL] - dx;
  out[kL - 1] = out[kL + 1] - dy;
  let i = L - 1;
  let k = 6 * i;
  // Two rows at a time where c is constant: d_{i-1} = r_{i-1} - c r_i + c^2 d_{i+1}.
  for (; i - 1 >= T && i - 1 >= 1; i -= 2, k = (k - 12) | 0) {
    const r1x = out[(k + 2) | 0],
      r1y = out[(k + 3) | 0];
    const r0x = out[(k - 4) | 0],
      r0y = out[(k - 3) | 0];
    const ax = out[k],
      ay = out[(k + 1) | 0];
    const bx = out[(k - 6) | 0],
      by = out[(k - 5) | 0];
    const ux = r1x - cs * dx;
    const uy = r1y - cs * dy;
    dx = r0x - cs * r1x + cs2 * dx;
    dy = r0y - cs * r1y + cs2 * dy;
    out[(k + 2) | 0] = ax + ux;
    out[(k + 3) | 0] = ay + uy;
    out[(k - 2) | 0] = ax - ux;
    out[(k - 1) | 0] = ay - uy;
    out[(k - 4) | 0] = bx + dx;
    out[(k - 3) | 0] = by + dy;
    out[(k - 8) | 0] = bx - dx;
    out[(k - 7) | 0] = by - dy;
  }
  for (; i > 0; i--, k = (k - 6) | 0) {
    const c = i < T ? table[i] : cs;
    dx = out[(k + 2) | 0] - c * dx;
    dy = out[(k + 3) | 0] - c * dy;
    const ax = out[k],
      ay = out[(k + 1) | 0];
    out[(k + 2) | 0] = ax + dx;
    out[(k + 3) | 0] = ay + dy;
    out[(k - 2) | 0] = ax - dx;
    out[(k - 1) | 0] = ay - dy;
  }
  dx = out[2] - table[0] * dx;
  dy = out[3] - table[0] * dy;
  out[2] = out[0] + dx;
  out[3] = out[1] + dy;
  out[0] = dx;
  out[1] = dy;
}
