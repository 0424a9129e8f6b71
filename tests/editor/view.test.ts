import { describe, it, expect } from 'vitest';
import { traceScenePath } from '../../src/editor/view/trace.js';
import { combTeeth } from '../../src/editor/view/comb.js';
import { Verb } from '../../src/figure/scene.js';
import type { ScenePath } from '../../src/figure/scene.js';
import { spline } from '../../src/spline/index.js';
import { flattenPath, pathDistance } from '../../src/editor/hit.js';
import { sceneBounds } from '../../src/editor/view/paint-figure.js';
import { psMark } from '../../src/figure/resolve-shapes.js';
import {
  fitCamera,
  toDoc,
  toScreen,
  zoomAbout,
  panBy,
  screenPoint,
  docPoint,
  snapTo,
} from '../../src/editor/coords.js';
import { defaultGridStep } from '../../src/editor/coords.js';
import { mulberry32 } from './helpers.js';

/** A sink that records the polyline it is given (curves sampled finely). */
function recorder() {
  const pts: number[] = [];
  let x = 0,
    y = 0;
  return {
    pts,
    moveTo(a: number, b: number) {
      pts.push(NaN, NaN, a, b);
      x = a;
      y = b;
    },
    lineTo(a: number, b: number) {
      pts.push(a, b);
      x = a;
      y = b;
    },
    bezierCurveTo(a: number, b: number, c: number, d: number, e: number, f: number) {
      for (let i = 1; i <= 16; i++) {
        const t = i / 16,
          u = 1 - t;
        pts.push(
          u * u * u * x + 3 * u * u * t * a + 3 * u * t * t * c + t * t * t * e,
          u * u * u * y + 3 * u * u * t * b + 3 * u * t * t * d + t * t * t * f,
        );
      }
      x = e;
      y = f;
    },
    closePath() {},
    arc() {},
  };
}

function curvePath(coords: number[]): ScenePath {
  const d = spline(coords).data;
  const n = (d.length - 2) / 6;
  return {
    type: 'path',
    verbs: Uint8Array.from([Verb.Move, ...Array(n).fill(Verb.Curve)]),
    coords: Float64Array.from(d),
    fill: null,
    stroke: { width: 0.01, dash: null, gray: 0 },
    item: 0,
    role: 'curve',
  };
}

describe('view', () => {
  it('level-of-detail tracing stays within a pixel of the exact curve, with fewer commands', () => {
    const rnd = mulberry32(3);
    const pts: number[] = [];
    for (let k = 0; k < 2000; k++) pts.push(k * 0.0025, Math.sin(k * 0.025) + (rnd() - 0.5) * 0.0005);
    const path = curvePath(pts);
    const pixel = 0.05;
    const lod = recorder();
    traceScenePath(path, lod, pixel);
    const exact = { ...path };
    // Every traced point lies within one pixel of the exact path.
    for (let i = 0; i < lod.pts.length; i += 6) {
      if (Number.isNaN(lod.pts[i])) continue;
      expect(pathDistance(exact, lod.pts[i], lod.pts[i + 1])).toBeLessThan(pixel);
    }
    const full = recorder();
    traceScenePath(path, full);
    expect(lod.pts.length).toBeLessThan(full.pts.length / 10);
    // It ends where the curve ends.
    expect(lod.pts.at(-2)).toBeCloseTo(path.coords.at(-2)!, 12);
    expect(lod.pts.at(-1)).toBeCloseTo(path.coords.at(-1)!, 12);
  });

  it('the curvature comb of a closed spline through a circle has teeth of nearly equal length', () => {
    const c: number[] = [];
    for (let k = 0; k < 24; k++) c.push(Math.cos((k * Math.PI) / 12), Math.sin((k * Math.PI) / 12));
    const teeth = combTeeth(spline(c, { kind: 'closed' }), 4, 1);
    const lens: number[] = [];
    for (let k = 0; k < teeth.length; k += 4)
      lens.push(Math.hypot(teeth[k + 2] - teeth[k], teeth[k + 3] - teeth[k + 1]));
    expect(Math.max(...lens)).toBeCloseTo(1, 9);
    expect(Math.min(...lens)).toBeGreaterThan(0.99);
    // Teeth point outwards, away from the centre of curvature.
    expect(Math.hypot(teeth[2], teeth[3])).toBeGreaterThan(Math.hypot(teeth[0], teeth[1]));
  });

  it('flattening a mark (an arc without a current point) closes on itself', () => {
    const p: ScenePath = {
      type: 'path',
      verbs: Uint8Array.of(Verb.Arc, Verb.Close),
      coords: Float64Array.of(5, 5, 1, 0, 360),
      fill: { gray: 0, rule: 'nonzero' },
      stroke: null,
      item: 0,
      role: 'psmark',
    };
    const [poly] = flattenPath(p);
    for (let i = 0; i < poly.length; i += 2) expect(Math.hypot(poly[i] - 5, poly[i + 1] - 5)).toBeCloseTo(1, 9);
    expect(pathDistance(p, 5, 5)).toBe(0);
    expect(pathDistance(p, 0, 0)).toBeGreaterThan(5);
  });

  it("flattening: a segment after a closepath starts at the closed subpath's start (the current point)", () => {
    const p: ScenePath = {
      type: 'path',
      verbs: Uint8Array.of(Verb.Move, Verb.Line, Verb.Line, Verb.Close, Verb.Line, Verb.Arc),
      coords: Float64Array.of(0, 0, 1, 0, 1, 1, 5, 5, 8, 5, 1, 0, 90),
      fill: null,
      stroke: { width: 0.01, dash: null, gray: 0 },
      item: 0,
      role: 'curve',
    };
    const [tri, tail] = flattenPath(p);
    expect([...tri]).toEqual([0, 0, 1, 0, 1, 1, 0, 0]);
    expect([...tail.slice(0, 6)]).toEqual([0, 0, 5, 5, 9, 5]);
    expect(pathDistance(p, 2.5, 2.5)).toBeLessThan(1e-9); // on the line from (0, 0) to (5, 5)
  });

  it("the paper's bounds take an arc's circle, not its radius and angles for a point", () => {
    const p = psMark(50, 50, 2, 0, 0); // verbs Arc, Close; coords 50 50 2 0 360
    const b = sceneBounds({ box: { x: 40, y: 40, width: 5, height: 5 }, unitBp: 1, elements: [p], warnings: [] });
    expect(b).toEqual({ x0: 40, y0: 40, x1: 52, y1: 52 });
  });

  it('camera: screen and document round-trip; zoom keeps the point under the cursor; fit centres the box', () => {
    const cam = fitCamera({ x: 0, y: -1.2, width: 7.2, height: 2.4 }, { width: 900, height: 700 }, 40);
    const p = toScreen(cam, docPoint(3.6, 0));
    expect(p.x).toBeCloseTo(450, 9);
    expect(p.y).toBeCloseTo(350, 9);
    const q = toDoc(cam, screenPoint(123, 456));
    expect(toScreen(cam, q).x).toBeCloseTo(123, 9);
    const z = zoomAbout(cam, screenPoint(100, 100), 3);
    expect(toDoc(z, screenPoint(100, 100)).x).toBeCloseTo(toDoc(cam, screenPoint(100, 100)).x, 9);
    const moved = panBy(cam, 10, 0);
    expect(toScreen(moved, q).x).toBeCloseTo(133, 9);
  });

  it('grid steps follow the 1-2-5 scale and snapping leaves no float dust', () => {
    expect(defaultGridStep((72 / 2.54) * 1.00375)).toBe(0.2); // 1truecm
    expect(defaultGridStep(1)).toBe(5); // 1bp
    expect(defaultGridStep(72)).toBe(0.05); // 1in
    expect(snapTo(0.7, 0.1)).toBe(0.7);
    expect(snapTo(0.30000001, 0.1)).toBe(0.3);
    expect(Object.is(snapTo(-0.01, 0.1), -0)).toBe(false);
  });
});
