import { describe, it, expect } from 'vitest';
import {
  solveClosed,
  solveDirected,
  solveNatural,
  solveParabolic,
  spline,
  splineDataLength,
} from '../../src/spline/index.js';
import { computeKnotIntervals } from '../../src/spline/knots.js';
import type { Parameterization, SplineKind } from '../../src/spline/index.js';
import { d2, mulberry32, randomPoints, segment } from './helpers.js';

const KINDS: SplineKind[] = ['natural', 'closed', 'directed', 'parabolic'];
const PARAMS: Parameterization[] = ['uniform', 'chordal', 'centripetal'];
const ALL = KINDS.flatMap((kind) => PARAMS.map((parameterization) => ({ kind, parameterization })));
const finite = (a: ArrayLike<number>) => Array.from(a).every(Number.isFinite);

/** The interpolated points of an input list (directed: without the guides). */
const through = (input: number[], kind: SplineKind) => (kind === 'directed' ? input.slice(2, -2) : input);

function passesThrough(data: Float64Array, pts: number[], closed: boolean): boolean {
  const n = pts.length / 2;
  const m = closed ? n : n - 1;
  for (let i = 0; i <= m; i++) {
    if (data[6 * i] !== pts[2 * (i % n)] || data[6 * i + 1] !== pts[2 * (i % n) + 1]) return false;
  }
  return true;
}

describe('bad input is refused with an error naming the argument', () => {
  it('coords: not array-like is a TypeError', () => {
    for (const bad of [5, null, undefined, 'abc', true, {}, { length: 1.5 }, () => 1]) {
      expect(() => spline(bad as never)).toThrow(TypeError);
      expect(() => spline(bad as never)).toThrow(/coords/);
    }
  });
  it('coords: a non-number element is a TypeError naming its index', () => {
    expect(() => spline([0, 0, 1, '2'] as never)).toThrow(TypeError);
    expect(() => spline([0, 0, 1, '2'] as never)).toThrow(/coords\[3\]/);
    expect(() => spline([0, 0, null, 1] as never)).toThrow(/coords\[2\]/);
  });
  it('coords: an odd count is a RangeError', () => {
    expect(() => spline([0, 0, 1, 1, 2])).toThrow(RangeError);
    expect(() => spline([0, 0, 1, 1, 2])).toThrow(/even/);
  });
  it('coords: NaN and infinities are RangeErrors naming the index', () => {
    expect(() => spline([0, 0, NaN, 1])).toThrow(/coords\[2\] must be finite/);
    expect(() => spline([0, 0, 1, Infinity])).toThrow(RangeError);
    expect(() => spline(new Float64Array([0, -Infinity, 1, 1]))).toThrow(/coords\[1\]/);
  });
  it('coords: magnitudes above 1e150 are RangeErrors; 1e150 itself is accepted', () => {
    expect(() => spline([0, 0, 1.1e150, 1])).toThrow(/at most 1e\+150/);
    expect(finite(spline([0, 0, 1e150, 1, -1e150, 5e149]).data)).toBe(true);
  });
  it('coords in a Float64Array: the fast filter accepts and refuses exactly what the limit says, at every position', () => {
    const values = [
      1e150,
      -1e150,
      5.2e148,
      5.1e148,
      1.7e308,
      -1.7e308,
      Number.MAX_VALUE,
      1.0000000000000002e150,
      -1.1e150,
      Infinity,
      -Infinity,
      NaN,
    ];
    for (const v of values) {
      for (const len of [4, 6, 8, 10, 14]) {
        for (let at = 0; at < len; at++) {
          const c = new Float64Array(len).map((_, i) => i * 0.25);
          c[at] = v;
          if (Math.abs(v) <= 1e150) {
            expect(finite(spline(c).data)).toBe(true);
          } else {
            const word = Number.isFinite(v) ? 'must be at most 1e\\+150' : 'must be finite';
            expect(() => spline(c)).toThrow(new RegExp(`coords\\[${at}\\] ${word}`));
          }
        }
      }
    }
    // Many large but valid numbers (the filter's sums overflow): accepted.
    expect(finite(spline(new Float64Array(40).map((_, i) => (i % 2 ? -9e149 : 9e149) + i)).data)).toBe(true);
    // The first bad index is named when there are several.
    expect(() => spline(new Float64Array([0, 0, 1, 2e150, 3, NaN]))).toThrow(/coords\[3\] must be at most/);
  });
  it('coords: more than 350 million points is a RangeError (the solvers index with 32-bit integers), found before any element is read', () => {
    const huge = { length: 2 * 350_000_001 } as ArrayLike<number>;
    expect(() => spline(huge)).toThrow(RangeError);
    expect(() => spline(huge, { kind: 'closed' })).toThrow(/at most 350000000 points, got 350000001/);
  });
  it('coords: empty and too short lists are RangeErrors saying how many points are needed', () => {
    for (const kind of KINDS) {
      expect(() => spline([], { kind })).toThrow(RangeError);
      expect(() => spline([1, 2], { kind })).toThrow(/needs at least/);
    }
    expect(() => spline([0, 0, 1, 1, 2, 2], { kind: 'directed' })).toThrow(/at least 4 points/);
  });
  it('options: unknown strings are RangeErrors, non-strings TypeErrors, non-objects TypeErrors', () => {
    expect(() => spline([0, 0, 1, 1], { kind: 'cubic' as never })).toThrow(RangeError);
    expect(() => spline([0, 0, 1, 1], { kind: 'cubic' as never })).toThrow(/options.kind/);
    expect(() => spline([0, 0, 1, 1], { kind: 3 as never })).toThrow(TypeError);
    expect(() => spline([0, 0, 1, 1], { parameterization: 'arc' as never })).toThrow(/options.parameterization/);
    expect(() => spline([0, 0, 1, 1], { parameterization: null as never })).toThrow(TypeError);
    expect(() => spline([0, 0, 1, 1], 'closed' as never)).toThrow(/options must be an object/);
    // Missing options and undefined fields take the defaults.
    expect(spline([0, 0, 1, 1], { kind: undefined }).closed).toBe(false);
    expect(spline([0, 0, 1, 1], undefined).data.length).toBe(8);
  });
});

describe('degenerate but valid input', () => {
  it('two points give the straight segment with control points at its thirds (natural, parabolic)', () => {
    for (const kind of ['natural', 'parabolic'] as const) {
      for (const parameterization of PARAMS) {
        const { data, closed } = spline([1, 2, 4, 8], { kind, parameterization });
        expect(closed).toBe(false);
        const want = [1, 2, 2, 4, 3, 6, 4, 8];
        want.forEach((v, i) => expect(data[i]).toBeCloseTo(v, 14));
      }
    }
  });
  it('a closed spline of two points is the segment there and back, control points on the points', () => {
    for (const parameterization of PARAMS) {
      const { data, closed } = spline([1, 2, 4, 8], { kind: 'closed', parameterization });
      expect(closed).toBe(true);
      expect(Array.from(data)).toEqual([1, 2, 1, 2, 4, 8, 4, 8, 4, 8, 1, 2, 1, 2]);
    }
  });
  it('a directed spline of four points is the one cubic with the guided control points', () => {
    for (const parameterization of PARAMS) {
      const { data } = spline([-1, 0, 0, 0, 3, 1, 3, 3], { kind: 'directed', parameterization });
      expect(Array.from(data)).toEqual([0, 0, 1, 0, 3, -1, 3, 1]);
    }
  });
  it('a closed spline of three points is C2 at all three knots', () => {
    for (const parameterization of PARAMS) {
      const { data } = spline([0, 0, 4, 0, 1, 3], { kind: 'closed', parameterization });
      expect(data.length).toBe(20);
      expect(passesThrough(data, [0, 0, 4, 0, 1, 3], true)).toBe(true);
      if (parameterization === 'uniform') {
        for (let j = 0; j < 3; j++) {
          const a = d2(segment(data, (j + 2) % 3), 1);
          const b = d2(segment(data, j), 0);
          expect(Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1])).toBeLessThan(1e-12);
        }
      }
    }
  });
  it('all points equal give segments of length zero on that point, never NaN', () => {
    for (const o of ALL) {
      const { data } = spline([3, -2, 3, -2, 3, -2, 3, -2, 3, -2], o);
      for (let i = 0; i < data.length; i += 2) {
        expect(data[i]).toBe(3);
        expect(data[i + 1]).toBe(-2);
      }
    }
  });
  it('coincident consecutive points never give NaN and the curve still passes through every point', () => {
    const rand = mulberry32(17);
    for (const o of ALL) {
      for (let c = 0; c < 40; c++) {
        const pts = randomPoints(rand, 3 + Math.floor(rand() * 8));
        // Repeat some points (several times in a row, at the ends, wrapping around).
        const input: number[] = [];
        for (let i = 0; i < pts.length; i += 2) {
          const times = rand() < 0.4 ? 2 + Math.floor(rand() * 2) : 1;
          for (let r = 0; r < times; r++) input.push(pts[i], pts[i + 1]);
        }
        if (c % 3 === 0) input.push(input[0], input[1]);
        const { data, closed } = spline(input, o);
        expect(finite(data)).toBe(true);
        expect(passesThrough(data, through(input, o.kind), closed)).toBe(true);
      }
    }
  });
  it('a repeated point under chordal knots becomes a stop: the control points next to it sit on it', () => {
    const { data } = spline([0, 0, 1, 1, 1, 1, 2, 0], { parameterization: 'chordal' });
    // Segment 1 runs from (1, 1) to (1, 1); its neighbours arrive and leave with (almost) zero speed.
    expect(Math.hypot(data[10] - 1, data[11] - 1)).toBeLessThan(1e-9);
    expect(Math.hypot(data[14] - 1, data[15] - 1)).toBeLessThan(1e-9);
  });
  it('collinear points give control points on the same line (every kind and parameterization)', () => {
    const rand = mulberry32(23);
    for (const o of ALL) {
      const input: number[] = [];
      for (let i = 0; i < 8; i++) {
        const s = 10 * rand() - 5;
        input.push(1 + 2 * s, -3 + s);
      }
      const { data } = spline(input, o);
      for (let i = 0; i < data.length; i += 2) {
        // On x - 1 = 2(y + 3).
        expect(Math.abs(data[i] - 1 - 2 * (data[i + 1] + 3))).toBeLessThan(1e-12 * 50);
      }
    }
  });
  it('coordinates near 1e12 (unit spacing) give the shifted curve to a few ulps of 1e12', () => {
    const rand = mulberry32(29);
    for (const o of ALL) {
      const pts = randomPoints(rand, 9, 3);
      const base = spline(pts, o).data;
      const shifted = spline(
        pts.map((v) => v + 1e12),
        o,
      ).data;
      for (let i = 0; i < base.length; i++) expect(Math.abs(shifted[i] - 1e12 - base[i])).toBeLessThan(1e-3);
    }
  });
  it('coordinates scaled to 1e12 and 1e-12 give the scaled curve (relative 1e-13)', () => {
    const rand = mulberry32(31);
    for (const o of ALL) {
      const pts = randomPoints(rand, 9, 3);
      const base = spline(pts, o).data;
      const scale = Math.max(...Array.from(base, Math.abs));
      for (const k of [1e12, 1e-12, 1e-300, 1e150 / 4]) {
        const big = spline(
          pts.map((v) => v * k),
          o,
        ).data;
        expect(finite(big)).toBe(true);
        for (let i = 0; i < base.length; i++) expect(Math.abs(big[i] / k - base[i])).toBeLessThan(1e-12 * scale);
      }
    }
  });
  it('a million points: finite, through every point, C2 at sampled knots', () => {
    const rand = mulberry32(37);
    const n = 1_000_000;
    const pts = new Float64Array(2 * n);
    let x = 0;
    for (let i = 0; i < n; i++) {
      x += 0.1 + rand();
      pts[2 * i] = x;
      pts[2 * i + 1] = 100 * rand();
    }
    for (const o of [
      { kind: 'natural', parameterization: 'chordal' },
      { kind: 'closed', parameterization: 'uniform' },
    ] as const) {
      const { data, closed } = spline(pts, o);
      expect(data.length).toBe(2 + 6 * (closed ? n : n - 1));
      let ok = true;
      for (let i = 0; i < data.length; i++) if (!Number.isFinite(data[i])) ok = false;
      for (let i = 0; i < n; i += 997) if (data[6 * i] !== pts[2 * i] || data[6 * i + 1] !== pts[2 * i + 1]) ok = false;
      expect(ok).toBe(true);
      if (o.parameterization === 'uniform') {
        for (let j = 1; j < n; j += 9973) {
          const a = d2(segment(data, j - 1), 1);
          const b = d2(segment(data, j), 0);
          expect(Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1])).toBeLessThan(1e-6);
        }
      }
    }
  });
  it('valid random input never yields NaN (wild scales, repeats, collinear runs)', () => {
    const rand = mulberry32(41);
    for (let c = 0; c < 600; c++) {
      const o = ALL[c % ALL.length];
      const n = (o.kind === 'directed' ? 4 : 2) + Math.floor(rand() * 10);
      const scale = 10 ** (Math.floor(rand() * 40) - 20);
      const input: number[] = [];
      for (let i = 0; i < n; i++) {
        const r = rand();
        if (r < 0.2 && i > 0) input.push(input[input.length - 2], input[input.length - 1]);
        else if (r < 0.3 && i > 0) input.push(input[input.length - 2] * (1 + 1e-15), input[input.length - 1]);
        else input.push(scale * (2 * rand() - 1), scale * (2 * rand() - 1));
      }
      const { data } = spline(input, o);
      expect(finite(data)).toBe(true);
      expect(passesThrough(data, through(input, o.kind), o.kind === 'closed')).toBe(true);
    }
  });
});

describe('low-level solvers', () => {
  const solvers = { natural: solveNatural, closed: solveClosed, directed: solveDirected, parabolic: solveParabolic };
  it('write the same data as spline() into a reused, dirty, longer buffer and return the count', () => {
    const rand = mulberry32(43);
    const out = new Float64Array(1000).fill(NaN);
    for (const o of ALL) {
      for (let c = 0; c < 10; c++) {
        const n = 4 + Math.floor(rand() * 20);
        const coords = new Float64Array(randomPoints(rand, n));
        const want = spline(coords, o).data;
        out.fill(NaN);
        const count = solvers[o.kind](coords, out, o.parameterization);
        expect(count).toBe(want.length);
        expect(count).toBe(splineDataLength(o.kind, n));
        expect(Array.from(out.subarray(0, count))).toEqual(Array.from(want));
        expect(Number.isNaN(out[count])).toBe(true); // nothing written past the path
      }
    }
  });
  it('check their buffers, coordinate type and parameterization', () => {
    const coords = new Float64Array([0, 0, 1, 1, 2, 0]);
    expect(() => solveNatural(coords, new Float64Array(13))).toThrow(/out must hold at least 14/);
    expect(() => solveNatural([0, 0, 1, 1] as never, new Float64Array(14))).toThrow(TypeError);
    expect(() => solveClosed(coords, new Float64Array(20), 'arc' as never)).toThrow(/parameterization/);
    expect(() => solveDirected(coords, new Float64Array(20))).toThrow(/at least 4 points/);
    expect(() => splineDataLength('natural', -1)).toThrow(RangeError);
    expect(() => splineDataLength('cubic' as never, 3)).toThrow(/kind/);
    expect(splineDataLength('natural', 1)).toBe(0);
    expect(splineDataLength('directed', 5)).toBe(14);
    expect(splineDataLength('closed', 3)).toBe(20);
  });
  it('computeKnotIntervals gives chords (normalised to mean 1), floors zeros, and is uniform for equal points', () => {
    const h = new Float64Array(3);
    computeKnotIntervals(new Float64Array([0, 0, 3, 4, 3, 5]), 0, 3, false, 'chordal', h);
    expect(h[0]).toBeCloseTo(5 / 3, 15);
    expect(h[1]).toBeCloseTo(1 / 3, 15);
    computeKnotIntervals(new Float64Array([0, 0, 3, 4, 3, 4]), 0, 3, true, 'centripetal', h);
    expect(h[1]).toBe(1e-12);
    computeKnotIntervals(new Float64Array([1, 1, 1, 1, 1, 1]), 0, 3, true, 'chordal', h);
    expect(Array.from(h)).toEqual([1, 1, 1]);
  });
});
