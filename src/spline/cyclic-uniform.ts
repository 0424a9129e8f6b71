/* Closed splines with uniform knots: forward and backward passes (the method is in cyclic-system.ts). */
/* Index arithmetic in the hot loops is written (k + 2) | 0: V8 then adds without an overflow check (see open-system.ts, Speed). */
import { settleTable } from './solver-constants.js';
import { cyclic, TINY } from './cyclic-state.js';

/** c_i of the closed system, c_0 = 1/4 (the row 4 d_0 + d_1 + d_{n-1}). */
const CLOSED_TABLE = settleTable(0.25);

/** @internal Uniform knots: c_i from the table, a_i written into place, r_i and g_i kept in the z, w slots. */
export function forwardUniform(coords: Float64Array, n: number, out: Float64Array): void {
  const table = CLOSED_TABLE;
  const T = table.length;
  const cs = table[T - 1];
  const L2 = 2 * (n - 1);
  // Row 0: d_{n-1} + 4 d_0 + d_1 = a_1 - a_{n-1}.
  let c = 0.25;
  let g = 0.25;
  let rx = (coords[2] - coords[L2]) * 0.25;
  let ry = (coords[3] - coords[L2 + 1]) * 0.25;
  out[0] = coords[0];
  out[1] = coords[1];
  out[2] = rx;
  out[3] = ry;
  out[5] = g;
  // Row n-1 (d_0 + d_{n-2} + 4 d_{n-1} = a_0 - a_{n-2}), eliminated as we go.
  let mu = 4 - g;
  let rhox = coords[0] - coords[L2 - 2] - rx;
  let rhoy = coords[1] - coords[L2 - 1] - ry;
  let lam = -c;
  let i = 1;
  let j = 2;
  let k = 6;
  for (; i < n - 2 && (g !== 0 || lam !== 0); i++, j += 2, k += 6) {
    c = i < T ? table[i] : cs;
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    g = -g * c;
    if (g < TINY && g > -TINY) g = 0;
    out[k] = coords[j];
    out[k + 1] = coords[j + 1];
    out[k + 2] = rx;
    out[k + 3] = ry;
    out[k + 5] = g;
    mu -= lam * g;
    rhox -= lam * rx;
    rhoy -= lam * ry;
    lam = -lam * c;
    if (lam < TINY && lam > -TINY) lam = 0;
  }
  cyclic.head = i;
  // The body: g = lam = 0, an open spline's rows (two at a time once c is constant).
  for (; i < n - 2 && i < T; i++, j += 2, k += 6) {
    c = table[i];
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    out[k] = coords[j];
    out[k + 1] = coords[j + 1];
    out[k + 2] = rx;
    out[k + 3] = ry;
  }
  if (i >= T) c = cs;
  const c2 = c * c;
  // a_{i-1}, a_i carried from one step to the next: four loads a step, not eight.
  let x0 = coords[j - 2],
    y0 = coords[j - 1];
  let x1 = coords[j],
    y1 = coords[j + 1];
  for (; i + 1 < n - 2; i += 2, j = (j + 4) | 0, k = (k + 12) | 0) {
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
  for (; i < n - 2; i++, j += 2, k += 6) {
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    out[k] = coords[j];
    out[k + 1] = coords[j + 1];
    out[k + 2] = rx;
    out[k + 3] = ry;
  }
  // Row n-2 carries the border coefficient 1; row n-1's d_{n-2} coefficient joins lambda.
  lam += 1;
  k = 6 * (n - 2);
  j = L2 - 2;
  const inv = 1 / (4 - c);
  rx = (coords[j + 2] - coords[j - 2] - rx) * inv;
  ry = (coords[j + 3] - coords[j - 1] - ry) * inv;
  g = (1 - g) * inv;
  out[k] = coords[j];
  out[k + 1] = coords[j + 1];
  out[k + 2] = rx;
  out[k + 3] = ry;
  out[k + 5] = g;
  out[k + 6] = coords[L2];
  out[k + 7] = coords[L2 + 1];
  mu -= lam * g;
  cyclic.dx = (rhox - lam * rx) / mu;
  cyclic.dy = (rhoy - lam * ry) / mu;
}

/** @internal Back substitution for uniform knots: d_i = r_i - c_i d_{i+1} - g_i d_{n-1}; z_i = a_i + d_i, w_{i-1} = a_i - d_i. */
export function backUniform(n: number, out: Float64Array): void {
  const table = CLOSED_TABLE;
  const T = table.length;
  const cs = table[T - 1];
  const cs2 = cs * cs;
  const dlx = cyclic.dx;
  const dly = cyclic.dy;
  const kL = 6 * (n - 1);
  const xl = out[kL];
  const yl = out[kL + 1];
  const x0 = out[0];
  const y0 = out[1];
  out[kL + 2] = xl + dlx;
  out[kL + 3] = yl + dly;
  let k = kL - 6;
  let dx = out[k + 2] - out[k + 5] * dlx;
  let dy = out[k + 3] - out[k + 5] * dly;
  out[kL - 2] = xl - dlx;
  out[kL - 1] = yl - dly;
  let i = n - 2;
  // Body rows (no border term, constant c), two at a time: d_{i-2} = r_{i-2} - c r_{i-1} + c^2 d_i.
  const head = cyclic.head;
  const low = Math.max(head, T - 1);
  for (; i - 2 >= low; i -= 2, k = (k - 12) | 0) {
    const r1x = out[(k - 4) | 0],
      r1y = out[(k - 3) | 0];
    const r0x = out[(k - 10) | 0],
      r0y = out[(k - 9) | 0];
    const ax = out[k],
      ay = out[(k + 1) | 0];
    const bx = out[(k - 6) | 0],
      by = out[(k - 5) | 0];
    const ux = r1x - cs * dx;
    const uy = r1y - cs * dy;
    out[(k + 2) | 0] = ax + dx;
    out[(k + 3) | 0] = ay + dy;
    out[(k - 2) | 0] = ax - dx;
    out[(k - 1) | 0] = ay - dy;
    out[(k - 4) | 0] = bx + ux;
    out[(k - 3) | 0] = by + uy;
    out[(k - 8) | 0] = bx - ux;
    out[(k - 7) | 0] = by - uy;
    dx = r0x - cs * r1x + cs2 * dx;
    dy = r0y - cs * r1y + cs2 * dy;
  }
  for (; i > 0; i--, k -= 6) {
    // d = d_i; read g_{i-1} before w_{i-1} overwrites it.
    const g = i - 1 < head ? out[k - 1] : 0;
    const c = i - 1 < T ? table[i - 1] : cs;
    const x = out[k];
    const y = out[k + 1];
    out[k + 2] = x + dx;
    out[k + 3] = y + dy;
    out[k - 2] = x - dx;
    out[k - 1] = y - dy;
    dx = out[k - 4] - c * dx - g * dlx;
    dy = out[k - 3] - c * dy - g * dly;
  }
  out[2] = x0 + dx;
  out[3] = y0 + dy;
  out[kL + 4] = x0 - dx;
  out[kL + 5] = y0 - dy;
  out[kL + 6] = x0;
  out[kL + 7] = y0;
}
