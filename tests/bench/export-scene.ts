/** The export benchmarks' curve: a spline of n points and the Scene that draws it. */
import { spline } from '../../src/spline/index.js';
import type { BezierPath } from '../../src/spline/index.js';
import { Verb } from '../../src/figure/scene.js';
import type { Scene } from '../../src/figure/scene.js';

/** A wavy natural spline through n points. */
export function curvePath(n: number): BezierPath {
  const coords = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const t = i / 37;
    coords[2 * i] = t * 3.1 + Math.sin(t * 1.7) * 11.3;
    coords[2 * i + 1] = Math.cos(t * 0.9) * 47.123 + Math.sin(t * 5.3) * 3.7;
  }
  return spline(coords);
}

/** The Bezier data of `curvePath(n)`. */
export function curve(n: number): Float64Array {
  return curvePath(n).data;
}

/** A Scene of one stroked path made of `data`'s curves. */
export function sceneOf(data: Float64Array): Scene {
  const segments = (data.length - 2) / 6;
  const verbs = new Uint8Array(1 + segments).fill(Verb.Curve);
  verbs[0] = Verb.Move;
  return {
    box: { x: 0, y: -60, width: 1000, height: 120 },
    unitBp: 1,
    warnings: [],
    elements: [
      {
        type: 'path',
        verbs,
        coords: data,
        fill: null,
        stroke: { width: 0.5, dash: null, gray: 0 },
        item: 0,
        role: 'curve',
      },
    ],
  };
}
