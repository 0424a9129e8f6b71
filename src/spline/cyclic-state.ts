/** State handed from a closed spline's forward pass to its backward pass (nothing is allocated). @internal */
export const cyclic = {
  /** d_{n-1}, the border unknown. */
  dx: 0,
  dy: 0,
  /** Rows from `head` to n - 3 have no border terms (see TINY). */
  head: 0,
};

/**
 * Rows below `cyclic.head` carry a border coefficient g_i or a leading coefficient lambda of row n-1;
 * both decay geometrically (by about 1/4 a row). Once one falls below TINY = 2^-200 (6e-61,
 * relative to its start at about 1; some 105 rows) it is set to zero, and from there on, where
 * both are zero, the rows are solved as an open spline's. What is dropped lies some forty decimal orders
 * of magnitude below the rounding error (2^-53 = 1e-16), and their products never reach the subnormal
 * range, where x86 arithmetic is many times slower (measured here: the closed solve ran at half
 * speed). It was 2^-400 (210 rows); 2^-200 puts half as many rows on the slower bordered path:
 * closed uniform solve 6.46 -> 6.07 ns/pt at n = 1000.
 */
export const TINY = 2 ** -200;
