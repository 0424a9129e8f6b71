/* Open splines with uniform knots: the forward and backward passes (equations in open-system.ts). */
/* Index arithmetic in the hot loops is written (k + 2) | 0: V8 then adds without an overflow check (see open-system.ts, Speed). */
import { END_NATURAL, END_PARABOLIC, TABLES } from './solver-constants.js';

/** @internal Forward elimination for uniform knots: r_i = (b_i - r_{i-1}) c_i, b_i = a_{i+1} - a_{i-1}. */
export function forwardUniform(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): void {
  const table = TABLES[end];
  const T = table.length;
  let rx: number;
  let ry: number;
  if (end === END_NATURAL) {
    rx = (coords[off + 2] - coords[off]) * 0.5;
    ry = (coords[off + 3] - coords[off + 1]) * 0.5;
  } else if (end === END_PARABOLIC) {
    rx = (2 / 3) * (coords[off + 2] - coords[off]);
    ry = (2 / 3) * (coords[off + 3] - coords[off + 1]);
  } else {
    rx = coords[off] - coords[off - 2];
    ry = coords[off + 1] - coords[off - 1];
  }
  out[0] = coords[off];
  out[1] = coords[off + 1];
  out[2] = rx;
  out[3] = ry;
  const last = n - 1;
  let i = 1;
  let j = off + 2;
  let k = 6;
  for (; i < last && i < T; i++, j += 2, k += 6) {
    const c = table[i];
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    out[k] = coords[j];
    out[k + 1] = coords[j + 1];
    out[k + 2] = rx;
    out[k + 3] = ry;
  }
  const c = table[T - 1];
  const c2 = c * c;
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
  for (; i < last; i++, j += 2, k += 6) {
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    out[k] = coords[j];
    out[k + 1] = coords[j + 1];
    out[k + 2] = rx;
    out[k + 3] = ry;
  }
  out[6 * last] = coords[off + 2 * last];
  out[6 * last + 1] = coords[off + 2 * last + 1];
}

/** @internal Back substitution for uniform knots: d_i = r_i - c_i d_{i+1}, z_i = a_i + d_i, w_{i-1} = a_i - d_i. */
export function backUniform(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): void {
  const table = TABLES[end];
  const T = table.length;
  const cs = table[T - 1];
  const L = n - 1;
  const kL = 6 * L;
  const jL = off + 2 * L;
  const x = coords[jL];
  const y = coords[jL + 1];
  const cl = table[Math.min(L - 1, T - 1)];
  const rpx = out[kL - 4];
  const rpy = out[kL - 3];
  const ex = x - coords[jL - 2];
  const ey = y - coords[jL - 1];
  let dx: number;
  let dy: number;
  if (end === END_NATURAL) {
    // d_{n-2} + 2 d_{n-1} = D_{n-2}
    const inv = 1 / (2 - cl);
    dx = (ex - rpx) * inv;
    dy = (ey - rpy) * inv;
  } else if (end === END_PARABOLIC) {
    const inv = 1 / (1 - cl);
    dx = ((2 / 3) * ex - rpx) * inv;
    dy = ((2 / 3) * ey - rpy) * inv;
  } else {
    dx = coords[jL + 2] - x;
    dy = coords[jL + 3] - y;
  }
  out[kL - 2] = x - dx;
  out[kL - 1] = y - dy;
  let i = L - 1;
  let k = 6 * i;
  const cs2 = cs * cs;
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
}
