import { describe, it, expect } from 'vitest';
import { area, curveNatural, line } from 'd3-shape';
import { path as d3path } from 'd3-path';
import { curveSpline, spline, splineDataLength, tracePath } from '../../src/spline/index.js';
import type { CurveContext, Parameterization, SplineKind } from '../../src/spline/index.js';
import { mulberry32, randomPoints } from './helpers.js';
import { D3_INPUTS } from './d3-natural.js';

type Pt = [number, number];

/** A context recording every call, to compare drawings number by number. */
function recorder(): CurveContext & { calls: (string | number)[][] } {
  const calls: (string | number)[][] = [];
  return {
    calls,
    moveTo: (...a: number[]) => void calls.push(['M', ...a]),
    lineTo: (...a: number[]) => void calls.push(['L', ...a]),
    bezierCurveTo: (...a: number[]) => void calls.push(['C', ...a]),
    closePath: () => void calls.push(['Z']),
  };
}

const pairs = (flat: number[]): Pt[] =>
  Array.from({ length: flat.length / 2 }, (_, i) => [flat[2 * i], flat[2 * i + 1]]);

describe('curveSpline: the d3 curve', () => {
  it("draws d3's curveNatural paths for d3's own line inputs, digit for digit", () => {
    const ours = line().curve(curveSpline());
    const theirs = line().curve(curveNatural);
    for (const data of D3_INPUTS) expect(ours(data)).toBe(theirs(data));
    expect(ours([])).toBeNull();
    expect(ours([[0, 1]])).toBe('M0,1Z');
    expect(ours(D3_INPUTS[3])).toBe('M0,1C0.333,2,0.667,3,1,3C1.333,3,1.667,2,2,1');
  });

  it("draws d3's curveNatural areas for d3's own area inputs, digit for digit", () => {
    const ours = area().curve(curveSpline({ kind: 'natural', parameterization: 'uniform' }));
    const theirs = area().curve(curveNatural);
    for (const data of D3_INPUTS) expect(ours(data)).toBe(theirs(data));
    expect(ours([[0, 1]])).toBe('M0,1L0,0Z');
    expect(ours(D3_INPUTS[2])).toBe('M0,1L1,3L1,0L0,0Z');
  });

  it('agrees with curveNatural to 1e-12 on random lines and areas, unrounded', () => {
    const rand = mulberry32(61);
    for (let c = 0; c < 50; c++) {
      const data = pairs(randomPoints(rand, 1 + Math.floor(rand() * 40), 100));
      for (const draw of [line, area] as const) {
        const a = recorder();
        const b = recorder();
        draw()
          .context(a as unknown as CanvasRenderingContext2D)
          .curve(curveSpline())(data);
        draw()
          .context(b as unknown as CanvasRenderingContext2D)
          .curve(curveNatural)(data);
        expect(a.calls.length).toBe(b.calls.length);
        a.calls.forEach((call, i) => {
          expect(call[0]).toBe(b.calls[i][0]);
          for (let k = 1; k < call.length; k++)
            expect(Math.abs((call[k] as number) - (b.calls[i][k] as number))).toBeLessThan(1e-12);
        });
      }
    }
  });

  it("draws spline()'s control points exactly, for every kind and parameterization", () => {
    const rand = mulberry32(67);
    for (const kind of ['natural', 'closed', 'directed', 'parabolic'] as SplineKind[]) {
      for (const parameterization of ['uniform', 'chordal', 'centripetal'] as Parameterization[]) {
        const flat = randomPoints(rand, 9, 10);
        const ctx = recorder();
        line()
          .context(ctx as unknown as CanvasRenderingContext2D)
          .curve(curveSpline({ kind, parameterization }))(pairs(flat));
        const { data, closed } = spline(flat, { kind, parameterization });
        const want: (string | number)[][] = [['M', data[0], data[1]]];
        for (let k = 2; k < data.length; k += 6) want.push(['C', ...data.subarray(k, k + 6)]);
        if (closed) want.push(['Z']);
        expect(ctx.calls).toEqual(want);
      }
    }
  });

  it('closed: each line closes on itself, also the two lines of an area; short lines as d3 closes them', () => {
    const closed = line().curve(curveSpline({ kind: 'closed' }));
    expect(closed([[0, 1]])).toBe('M0,1Z');
    expect(closed(D3_INPUTS[2])).toBe('M0,1L1,3Z');
    const d = closed(D3_INPUTS[4])!;
    expect(d.startsWith('M0,1C')).toBe(true);
    expect(d.endsWith(',0,1Z')).toBe(true);
    expect(d.match(/C/g)!.length).toBe(4);
    const a = area().curve(curveSpline({ kind: 'closed' }))(D3_INPUTS[4])!;
    expect(a.match(/M/g)!.length).toBe(2);
    expect(a.match(/Z/g)!.length).toBe(2);
  });

  it('directed: the first and last points are the guides; fewer than four points are drawn as natural', () => {
    const data: Pt[] = [
      [-1, 0],
      [0, 0],
      [1, 1],
      [2, 0],
      [3, 0],
    ];
    const ctx = recorder();
    line()
      .context(ctx as unknown as CanvasRenderingContext2D)
      .curve(curveSpline({ kind: 'directed' }))(data);
    // Horizontal tangents at both ends of the hump through (0, 0), (1, 1), (2, 0).
    expect(ctx.calls).toEqual([
      ['M', 0, 0],
      ['C', 1, 0, 1, 1, 1, 1],
      ['C', 1, 1, 1, 0, 2, 0],
    ]);
    const directed = line().curve(curveSpline({ kind: 'directed' }));
    const natural = line().curve(curveSpline());
    for (const short of D3_INPUTS.slice(0, 4)) expect(directed(short)).toBe(natural(short));
  });

  it('reuses its buffers across lines of different lengths (a growing, then shrinking line)', () => {
    const factory = curveSpline({ parameterization: 'chordal' });
    const ctx = recorder();
    const curve = factory(ctx);
    const rand = mulberry32(71);
    for (const n of [5, 200, 3, 1000, 7]) {
      const flat = randomPoints(rand, n, 5);
      ctx.calls.length = 0;
      curve.lineStart();
      for (let i = 0; i < flat.length; i += 2) curve.point(flat[i], flat[i + 1]);
      curve.lineEnd();
      const { data } = spline(flat, { parameterization: 'chordal' });
      expect(ctx.calls.length).toBe(1 + (n - 1));
      expect(ctx.calls[ctx.calls.length - 1]).toEqual(['C', ...data.subarray(data.length - 6)]);
      expect(splineDataLength('natural', n)).toBe(data.length);
    }
  });

  it('draws into d3-path as well as through line()', () => {
    const p = d3path();
    const curve = curveSpline()(p);
    curve.lineStart();
    curve.point(0, 1);
    curve.point(1, 3);
    curve.point(2, 1);
    curve.lineEnd();
    expect(p.toString()).toBe(tracePath(spline([0, 1, 1, 3, 2, 1]), d3path()).toString());
  });

  it('refuses bad options and bad points with errors naming them', () => {
    expect(() => curveSpline({ kind: 'cubic' as never })).toThrow(/options.kind/);
    expect(() => curveSpline({ parameterization: 'arc' as never })).toThrow(RangeError);
    expect(() => curveSpline('closed' as never)).toThrow(TypeError);
    expect(() => curveSpline({ out: new Float64Array(8) } as never)).toThrow(/out is not an option/);
    const draw = line().curve(curveSpline());
    expect(() => draw([[0, 0], [1, NaN] as Pt, [2, 0]])).toThrow(/point 1 must be finite/);
    expect(() => draw([[0, 0], [Infinity, 1] as Pt])).toThrow(RangeError);
    expect(() => draw([[0, 0], [2e150, 1] as Pt])).toThrow(/at most 1e\+150/);
    // line().defined() is d3's way to skip missing points: each run is its own curve.
    const gaps = line<Pt>()
      .defined((p) => !Number.isNaN(p[1]))
      .curve(curveSpline());
    expect(gaps([[0, 0], [1, 1], [2, NaN] as Pt, [3, 0], [4, 1]])).toBe('M0,0L1,1M3,0L4,1');
  });
});
