/**
 * d3-shape's own test cases for curveNatural (test/curve/natural-test.js): the lines and areas
 * it draws, and the paths it expects, compared as d3's tests compare them (numbers to 6 decimals).
 */
export type Pt = [number, number];

/** The inputs, from no point to four. */
export const D3_INPUTS: Pt[][] = [
  [],
  [[0, 1]],
  [
    [0, 1],
    [1, 3],
  ],
  [
    [0, 1],
    [1, 3],
    [2, 1],
  ],
  [
    [0, 1],
    [1, 3],
    [2, 1],
    [3, 3],
  ],
];

/** What d3's tests expect of `line().curve(curveNatural)` for each input (null for none). */
export const D3_LINE_PATHS: (string | null)[] = [
  null,
  'M0,1Z',
  'M0,1L1,3',
  'M0,1C0.333333,2,0.666667,3,1,3C1.333333,3,1.666667,2,2,1',
  'M0,1C0.333333,2.111111,0.666667,3.222222,1,3C1.333333,2.777778,1.666667,1.222222,2,1C2.333333,0.777778,2.666667,1.888889,3,3',
];

/** What d3's tests expect of `area().curve(curveNatural)` (the base line at y = 0). */
export const D3_AREA_PATHS: (string | null)[] = [
  null,
  'M0,1L0,0Z',
  'M0,1L1,3L1,0L0,0Z',
  'M0,1C0.333333,2,0.666667,3,1,3C1.333333,3,1.666667,2,2,1L2,0C1.666667,0,1.333333,0,1,0C0.666667,0,0.333333,0,0,0Z',
  'M0,1C0.333333,2.111111,0.666667,3.222222,1,3C1.333333,2.777778,1.666667,1.222222,2,1C2.333333,0.777778,2.666667,1.888889,3,3L3,0C2.666667,0,2.333333,0,2,0C1.666667,0,1.333333,0,1,0C0.666667,0,0.333333,0,0,0Z',
];

/** A path with its numbers rounded to 6 decimals, as d3's assertPathEqual reads paths. */
export function normalizePath(d: string | null): string | null {
  return d === null ? null : d.replace(/-?\d+\.\d+(e-?\d+)?/g, (x) => String(Math.round(Number(x) * 1e6) / 1e6));
}
