import { describe, it, expect } from 'vitest';
import { spline } from '../../src/spline/index.js';

// The PostScript the manual prints for its "dirty trick" (the package's fixed-point arithmetic).
const PRINTED_1 = [
  0.0, 1.0,
  1.26195, 1.006, 2.52391, 1.012, 3.0, 2.0,
  3.47609, 2.988, 3.16669, 4.95839, 4.0, 5.0,
  4.83331, 5.04161, 6.80963, 3.15477, 8.0, 2.0,
  9.19037, 0.84523, 9.59546, 0.42259, 10.0, 0.0,
];
const PRINTED_2 = [
  10.0, 3.0,
  9.64455, 2.60002, 9.28911, 2.20006, 8.0, 2.0,
  6.71089, 1.79994, 4.48886, 1.8, 3.0, 2.0,
  1.51114, 2.2, 0.75554, 2.6001, 0.0, 3.0,
];

describe("the manual's worked example", () => {
  it('\\spline{0 1 3 2 4 5 8 2 10 0} agrees with the printed PostScript to 3e-4', () => {
    const { closed, data } = spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]);
    expect(closed).toBe(false);
    expect(data.length).toBe(PRINTED_1.length);
    for (let i = 0; i < data.length; i++) expect(Math.abs(data[i] - PRINTED_1[i])).toBeLessThan(3e-4);
  });
  it('\\spline{10 3 8 2 3 2 0 3} agrees with the printed PostScript to 3e-4', () => {
    const { data } = spline([10, 3, 8, 2, 3, 2, 0, 3]);
    expect(data.length).toBe(PRINTED_2.length);
    for (let i = 0; i < data.length; i++) expect(Math.abs(data[i] - PRINTED_2[i])).toBeLessThan(3e-4);
  });
  it('gives the exact rational control points of the first example', () => {
    const { data } = spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]);
    // Exact arithmetic (NOTES.md): 1.261905 1.005952 2.523810 1.011905 = 53/42, 169/168, 53/21, 85/84.
    expect(data[2]).toBeCloseTo(53 / 42, 14);
    expect(data[3]).toBeCloseTo(169 / 168, 14);
    expect(data[4]).toBeCloseTo(106 / 42, 14);
    expect(data[5]).toBeCloseTo(170 / 168, 14);
  });
  it('draws four points on the unit circle as the closed spline with tangents 1/2', () => {
    const { closed, data } = spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed' });
    expect(closed).toBe(true);
    const expected = [1, 0, 1, 0.5, 0.5, 1, 0, 1, -0.5, 1, -1, 0.5, -1, 0, -1, -0.5, -0.5, -1, 0, -1, 0.5, -1, 1, -0.5, 1, 0];
    expect(data.length).toBe(expected.length);
    for (let i = 0; i < data.length; i++) expect(data[i]).toBeCloseTo(expected[i], 14);
  });
});
