/**
 * Paths that would take the canvas seconds to paint. Chromium's software rasterizer strokes and
 * fills in time that grows faster than linearly with how much a path overlaps itself: a zigzag
 * of 8,000 long segments 1.7 device pixels wide took 2.5 s, one of 30,000 took 47 s, and filling
 * a 150,000-vertex zigzag 95 s; the same 150,000 segments drawn one device pixel wide (its
 * hairline path) take well under a second. A figure from someone else can be such a zigzag, so
 * the canvas draws a path whose device length is past `HEAVY_LENGTH` viewports as a hairline
 * outline (the exports are unaffected). A real curve, even of a million points, is a few
 * viewports long.
 */
import type { ScenePath } from '../../figure/scene.js';
import { Verb, VERB_ARITY } from '../../figure/scene.js';

/** How many times the viewport's width plus height a path may run before it is heavy. */
export const HEAVY_LENGTH = 50;

const lengths = new WeakMap<ScenePath, number>();

/** The length of a path's polygon through all its coordinates (control points too), in scene units. */
function polygonLength(p: ScenePath): number {
  let L = lengths.get(p);
  if (L !== undefined) return L;
  L = 0;
  const { verbs, coords: c } = p;
  let k = 0,
    x = NaN,
    y = NaN;
  for (let i = 0; i < verbs.length; i++) {
    const v = verbs[i];
    if (v === Verb.Arc || v === Verb.ArcN) {
      L += Math.abs(c[k + 2]) * (Math.abs(c[k + 4] - c[k + 3]) * (Math.PI / 180) + 2);
    } else {
      for (let j = 0; j < VERB_ARITY[v]; j += 2) {
        const nx = c[k + j],
          ny = c[k + j + 1];
        if (v !== Verb.Move && x === x) L += Math.hypot(nx - x, ny - y);
        x = nx;
        y = ny;
      }
    }
    k += VERB_ARITY[v];
  }
  lengths.set(p, L);
  return L;
}

/** Whether the canvas should draw `p` as a hairline outline at `pxPerUnit` device pixels per unit. */
export function isHeavyPath(p: ScenePath, pxPerUnit: number, viewportPx: number): boolean {
  return p.verbs.length > 1000 && polygonLength(p) * pxPerUnit > HEAVY_LENGTH * viewportPx;
}
