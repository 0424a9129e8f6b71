import { describe, it, expect } from 'vitest';
import { path as d3path } from 'd3-path';
import {
  derivativeAt,
  nearestPoint,
  pathBounds,
  pointAt,
  secondDerivativeAt,
  segmentBounds,
  segmentCount,
  spline,
  splitPath,
  splitSegment,
  tracePath,
} from '../../src/spline/index.js';
import type { BezierPath } from '../../src/spline/index.js';
import { mulberry32, randomPoints } from './helpers.js';

const path = (closed: boolean, ...data: number[]): BezierPath => ({ closed, data: new Float64Array(data) });
// B(t) = (t, t^3): x control points 0 1/3 2/3 1, y control points 0 0 0 1.
const cubicT3 = path(false, 0, 0, 1 / 3, 0, 2 / 3, 0, 1, 1);

describe('point and derivatives', () => {
  it('evaluate (t, t^3) and its exact derivatives (1, 3t^2) and (0, 6t)', () => {
    for (const t of [0, 0.1, 0.25, 0.5, 0.7, 1]) {
      const p = pointAt(cubicT3, 0, t);
      expect(p.x).toBeCloseTo(t, 15);
      expect(p.y).toBeCloseTo(t ** 3, 15);
      const v = derivativeAt(cubicT3, 0, t);
      expect(v.x).toBeCloseTo(1, 14);
      expect(v.y).toBeCloseTo(3 * t * t, 14);
      const a = secondDerivativeAt(cubicT3, 0, t);
      expect(a.x).toBeCloseTo(0, 14);
      expect(a.y).toBeCloseTo(6 * t, 14);
    }
  });
  it('interpolate the spline points at the segment ends', () => {
    const pts = [0, 1, 3, 2, 4, 5, 8, 2, 10, 0];
    const p = spline(pts);
    expect(segmentCount(p)).toBe(4);
    for (let s = 0; s < 4; s++) {
      expect(pointAt(p, s, 0)).toEqual({ x: pts[2 * s], y: pts[2 * s + 1] });
      const e = pointAt(p, s, 1);
      expect(e.x).toBeCloseTo(pts[2 * s + 2], 14);
      expect(e.y).toBeCloseTo(pts[2 * s + 3], 14);
    }
    // Natural ends: zero second derivative.
    expect(Math.hypot(...Object.values(secondDerivativeAt(p, 0, 0)))).toBeLessThan(1e-12);
    expect(Math.hypot(...Object.values(secondDerivativeAt(p, 3, 1)))).toBeLessThan(1e-12);
  });
  it('reject a bad segment index or parameter', () => {
    expect(() => pointAt(cubicT3, 1, 0.5)).toThrow(RangeError);
    expect(() => pointAt(cubicT3, 0.5, 0.5)).toThrow(/segment/);
    expect(() => derivativeAt(cubicT3, 0, 1.5)).toThrow(/t must/);
    expect(() => derivativeAt(cubicT3, 0, NaN)).toThrow(RangeError);
    expect(() => pointAt({ closed: false, data: new Float64Array(5) }, 0, 0)).toThrow(/path.data/);
    expect(() => pointAt(null as unknown as BezierPath, 0, 0)).toThrow(TypeError);
  });
});

describe('split', () => {
  it('gives two halves that trace the same curve', () => {
    const rand = mulberry32(5);
    for (let c = 0; c < 50; c++) {
      const p = spline(randomPoints(rand, 5), { kind: c % 2 ? 'closed' : 'natural' });
      const s = Math.floor(rand() * segmentCount(p));
      const t = rand();
      const [a, b] = splitSegment(p, s, t);
      const A = path(false, ...a);
      const B = path(false, ...b);
      for (const u of [0, 0.3, 0.6, 1]) {
        const pa = pointAt(A, 0, u);
        const qa = pointAt(p, s, t * u);
        expect(Math.abs(pa.x - qa.x) + Math.abs(pa.y - qa.y)).toBeLessThan(1e-13);
        const pb = pointAt(B, 0, u);
        const qb = pointAt(p, s, t + (1 - t) * u);
        expect(Math.abs(pb.x - qb.x) + Math.abs(pb.y - qb.y)).toBeLessThan(1e-13);
      }
      const q = splitPath(p, s, t);
      expect(q.closed).toBe(p.closed);
      expect(segmentCount(q)).toBe(segmentCount(p) + 1);
      const mid = pointAt(q, s, 1);
      const ref = pointAt(p, s, t);
      expect(Math.abs(mid.x - ref.x) + Math.abs(mid.y - ref.y)).toBeLessThan(1e-13);
      expect(q.data[q.data.length - 1]).toBe(p.data[p.data.length - 1]);
    }
  });
});

describe('exact bounds', () => {
  it('of the arch (0,0) (0,1) (1,1) (1,0): y peaks at 3/4', () => {
    const b = segmentBounds(path(false, 0, 0, 0, 1, 1, 1, 1, 0), 0);
    expect(b.minX).toBe(0);
    expect(b.maxX).toBe(1);
    expect(b.minY).toBe(0);
    expect(b.maxY).toBeCloseTo(0.75, 15);
  });
  it('of (0,0) (1,2) (2,-2) (3,0): y = 6t(1-t)(1-2t), extrema at t = (3 -+ sqrt 3)/6', () => {
    const b = pathBounds(path(false, 0, 0, 1, 2, 2, -2, 3, 0));
    const y = (t: number) => 6 * t * (1 - t) * (1 - 2 * t);
    const t1 = (3 - Math.sqrt(3)) / 6;
    expect(b.maxY).toBeCloseTo(y(t1), 14);
    expect(b.minY).toBeCloseTo(-y(t1), 14);
    expect(b.minX).toBe(0);
    expect(b.maxX).toBe(3);
  });
  it('contain every point of random splines and are reached by them', () => {
    const rand = mulberry32(11);
    for (let c = 0; c < 40; c++) {
      const p = spline(randomPoints(rand, 6, 10), { kind: c % 2 ? 'closed' : 'natural', parameterization: 'chordal' });
      const b = pathBounds(p);
      let minX = Infinity,
        maxX = -Infinity,
        minY = Infinity,
        maxY = -Infinity;
      for (let s = 0; s < segmentCount(p); s++) {
        for (let i = 0; i <= 400; i++) {
          const q = pointAt(p, s, i / 400);
          minX = Math.min(minX, q.x);
          maxX = Math.max(maxX, q.x);
          minY = Math.min(minY, q.y);
          maxY = Math.max(maxY, q.y);
        }
      }
      expect(b.minX).toBeLessThanOrEqual(minX + 1e-12);
      expect(b.maxX).toBeGreaterThanOrEqual(maxX - 1e-12);
      expect(b.minY).toBeLessThanOrEqual(minY + 1e-12);
      expect(b.maxY).toBeGreaterThanOrEqual(maxY - 1e-12);
      // Dense sampling comes within (1/400)^2 x curvature of the true extremes.
      expect(minX - b.minX + b.maxX - maxX + minY - b.minY + b.maxY - maxY).toBeLessThan(1e-2);
    }
  });
  it('of a path of no segments is its start point', () => {
    expect(pathBounds(path(false, 2, 3))).toEqual({ minX: 2, minY: 3, maxX: 2, maxY: 3 });
  });
});

describe('nearest point', () => {
  it('on a straight segment is the clamped orthogonal projection', () => {
    const rand = mulberry32(3);
    for (let c = 0; c < 200; c++) {
      const [ax, ay, bx, by] = randomPoints(rand, 2, 5);
      const p = spline([ax, ay, bx, by]); // control points at the thirds: B(t) = a + t(b - a)
      const x = 10 * rand() - 5;
      const y = 10 * rand() - 5;
      const vx = bx - ax,
        vy = by - ay;
      const t = Math.min(1, Math.max(0, ((x - ax) * vx + (y - ay) * vy) / (vx * vx + vy * vy)));
      const r = nearestPoint(p, x, y);
      expect(r.segment).toBe(0);
      expect(r.t).toBeCloseTo(t, 9);
      expect(r.x).toBeCloseTo(ax + t * vx, 9);
      expect(r.y).toBeCloseTo(ay + t * vy, 9);
      expect(r.distance).toBeCloseTo(Math.hypot(ax + t * vx - x, ay + t * vy - y), 9);
    }
  });
  it('on the four-arc circle approximation lies on the ray, at distance |R - 1| within 3e-4', () => {
    const k = (4 / 3) * (Math.SQRT2 - 1);
    const circle = path(true, 1, 0, 1, k, k, 1, 0, 1, -k, 1, -1, k, -1, 0, -1, -k, -k, -1, 0, -1, k, -1, 1, -k, 1, 0);
    const rand = mulberry32(9);
    for (let c = 0; c < 100; c++) {
      const th = 2 * Math.PI * rand();
      const R = c % 2 ? 0.3 + 0.5 * rand() : 1.5 + 3 * rand();
      const r = nearestPoint(circle, R * Math.cos(th), R * Math.sin(th));
      expect(Math.abs(r.distance - Math.abs(R - 1))).toBeLessThan(3e-4);
      expect(Math.abs(Math.atan2(r.y, r.x) - Math.atan2(Math.sin(th), Math.cos(th))) % (2 * Math.PI)).toBeLessThan(
        5e-3,
      ); // the normal of the approximation leans by up to ~1e-3
      expect(r.segment).toBe(
        Math.min(3, Math.floor((((th % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI)) / (Math.PI / 2))),
      );
    }
  });
  it('is never farther than any sampled point of random splines, and checks x and y', () => {
    const rand = mulberry32(21);
    for (let c = 0; c < 40; c++) {
      const p = spline(randomPoints(rand, 7, 3), { kind: 'closed', parameterization: 'centripetal' });
      const x = 6 * rand() - 3,
        y = 6 * rand() - 3;
      const r = nearestPoint(p, x, y);
      const q = pointAt(p, r.segment, r.t);
      expect(Math.hypot(q.x - r.x, q.y - r.y)).toBeLessThan(1e-12);
      for (let s = 0; s < segmentCount(p); s++) {
        for (let i = 0; i <= 200; i++) {
          const z = pointAt(p, s, i / 200);
          expect(r.distance).toBeLessThanOrEqual(Math.hypot(z.x - x, z.y - y) + 1e-12);
        }
      }
    }
    expect(() => nearestPoint(spline([0, 0, 1, 1]), NaN, 0)).toThrow(/x must/);
  });
});

describe('tracePath', () => {
  it('issues moveTo, one bezierCurveTo per segment and closePath for a closed path', () => {
    const calls: string[] = [];
    const ctx = {
      moveTo: (x: number, y: number) => calls.push(`M${x},${y}`),
      bezierCurveTo: (...a: number[]) => calls.push(`C${a.join(',')}`),
      closePath: () => calls.push('Z'),
    };
    const p = spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed' });
    expect(tracePath(p, ctx)).toBe(ctx);
    expect(calls.length).toBe(6);
    expect(calls[0]).toBe('M1,0');
    expect(calls[1]).toBe('C1,0.5,0.5,1,0,1');
    expect(calls[5]).toBe('Z');
    calls.length = 0;
    tracePath(spline([0, 0, 3, 0]), ctx);
    expect(calls).toEqual(['M0,0', 'C1,0,2,0,3,0']);
  });
  it("draws into d3-path's path(), giving SVG path data", () => {
    const s = tracePath(spline([0, 0, 3, 0]), d3path()).toString();
    expect(s).toBe('M0,0C1,0,2,0,3,0');
  });
  it('rejects a context without the methods', () => {
    expect(() => tracePath(spline([0, 0, 1, 1]), {} as never)).toThrow(TypeError);
  });
});
