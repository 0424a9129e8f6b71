import { describe, it, expect } from 'vitest';
import { pathRound } from 'd3-path';
import { pathData, spline, tracePath } from '../../src/spline/index.js';
import type { BezierPath } from '../../src/spline/index.js';
import { formatNumber } from '../../src/figure/number.js';
import { mulberry32, randomPoints } from './helpers.js';

/** A `d` string as its commands, each a letter and its numbers (spaces or commas between). */
function commands(d: string): { letter: string; numbers: number[] }[] {
  return [...d.matchAll(/([MCZ])([^MCZ]*)/g)].map((m) => ({
    letter: m[1],
    numbers: m[2].trim() === '' ? [] : m[2].trim().split(/[ ,]/).map(Number),
  }));
}

const manual = spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]);
const circle = spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed' });

describe('pathData: SVG path data of a BezierPath', () => {
  it('prints M, one C per segment and Z for a closed path, numbers as every writer prints them', () => {
    expect(pathData(spline([0, 0, 1, 1, 2, 0]), { precision: 2 })).toBe('M0 0C0.33 0.5 0.67 1 1 1C1.33 1 1.67 0.5 2 0');
    expect(pathData(manual)).toBe(
      'M0 1C1.262 1.006 2.524 1.012 3 2C3.476 2.988 3.167 4.958 4 5C4.833 5.042 6.81 3.155 8 2C9.19 0.845 9.595 0.423 10 0',
    );
    const d = pathData(circle);
    expect(d.startsWith('M1 0C')).toBe(true);
    expect(d.endsWith('1 0Z')).toBe(true);
    expect(commands(d).map((c) => c.letter)).toEqual(['M', 'C', 'C', 'C', 'C', 'Z']);
    // a path of no segment is its start point
    expect(pathData({ closed: false, data: new Float64Array([1.5, -2]) })).toBe('M1.5 -2');
  });

  it('is the numbers of the path correctly rounded, at every precision, digit for digit with formatNumber', () => {
    const rand = mulberry32(14);
    for (const precision of [0, 1, 3, 5, 8, 12, 20]) {
      for (const kind of ['natural', 'closed', 'parabolic'] as const) {
        const path = spline(randomPoints(rand, 3 + Math.floor(rand() * 50), 10 ** (rand() * 8 - 2)), { kind });
        const d = pathData(path, { precision });
        const printed = commands(d).flatMap((c) => c.numbers);
        const strings = d.replace(/[MCZ]/g, ' ').trim().split(' ');
        expect(printed).toHaveLength(path.data.length);
        path.data.forEach((x, i) => {
          expect(strings[i]).toBe(formatNumber(x, precision));
          expect(Math.abs(printed[i] - x)).toBeLessThanOrEqual(
            0.5 * 10 ** -precision * (1 + 1e-9) + Math.abs(x) * 1e-15,
          );
        });
      }
    }
  });

  it("draws what d3-path's pathRound draws for the same path, within the precision", () => {
    const rand = mulberry32(3);
    for (const precision of [0, 2, 3, 6]) {
      const path = spline(randomPoints(rand, 2000, 500), { parameterization: 'centripetal' });
      const ours = commands(pathData(path, { precision }));
      const theirs = commands(tracePath(path, pathRound(precision)).toString());
      expect(ours.map((c) => c.letter)).toEqual(theirs.map((c) => c.letter));
      let same = 0;
      let all = 0;
      let worst = 0;
      ours.forEach((c, i) =>
        c.numbers.forEach((x, k) => {
          const y = theirs[i].numbers[k];
          all++;
          if (x === y) same++;
          worst = Math.max(worst, Math.abs(x - y));
        }),
      );
      expect(all).toBe(path.data.length);
      // both round to the precision; they differ only on ties (d3 rounds them up, we away from 0)
      expect(worst).toBeLessThanOrEqual(10 ** -precision * (1 + 1e-9));
      expect(same / all).toBeGreaterThan(0.99);
    }
    // a closed path too
    expect(commands(pathData(circle)).map((c) => c.letter)).toEqual(
      commands(tracePath(circle, pathRound(3)).toString()).map((c) => c.letter),
    );
  });

  it('prints large, tiny and tie values exactly: no exponent, no -0', () => {
    const data = new Float64Array([1e20, -3e15, 1e-9, -1e-9, 0.0005, -0.0005, 2.5e-3, 123456789.123456]);
    const path: BezierPath = { closed: false, data: new Float64Array([...data, 0, 0, 0, 0, 0, 0].slice(0, 8)) };
    expect(pathData(path, { precision: 3 })).toBe(
      'M100000000000000000000 -3000000000000000C0 0 0.001 -0.001 0.003 123456789.123',
    );
    expect(pathData(path, { precision: 0 })).toBe('M100000000000000000000 -3000000000000000C0 0 0 0 0 123456789');
  });

  it('keeps no state from one call to the next: a long path, then a short one', () => {
    const long = spline(randomPoints(mulberry32(9), 50_000, 1000));
    const d = pathData(long, { precision: 4 });
    expect(d.split('C')).toHaveLength(50_000);
    expect(pathData(manual)).toBe(pathData(manual));
    expect(pathData(long, { precision: 4 })).toBe(d);
  });

  it('refuses what is not a path, a NaN or infinity, and a bad precision, naming them', () => {
    expect(() => pathData(null as unknown as BezierPath)).toThrow(/path must be a BezierPath, got null/);
    expect(() => pathData({ closed: false, data: new Float64Array(5) })).toThrow(RangeError);
    expect(() => pathData({ closed: false, data: new Float64Array(5) })).toThrow(/2 \+ 6m numbers/);
    expect(() => pathData({ closed: false, data: new Float64Array([0, 0, 1, 1, 2, NaN, 3, 3]) })).toThrow(
      'pathData: path.data[5] must be finite, got NaN',
    );
    expect(() => pathData({ closed: false, data: new Float64Array([Infinity, 0]) })).toThrow(
      'pathData: path.data[0] must be finite, got Infinity',
    );
    for (const precision of [-1, 21, 1.5, NaN]) {
      expect(() => pathData(manual, { precision })).toThrow(
        `pathData: precision must be an integer from 0 to 20, got ${precision}`,
      );
    }
  });
});
