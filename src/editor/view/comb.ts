/**
 * The curvature comb of a curve's Bezier segments: at samples along each segment, a tooth along
 * the normal of length proportional to the signed curvature k = (x'y'' - y'x'') / |v|^3.
 */
import { Verb } from '../../figure/scene.js';
import type { ScenePath } from '../../figure/scene.js';

/** Teeth as flat [x, y, tx, ty, ...] pairs (curve point, tooth tip) in scene units. */
export function combTeeth(p: ScenePath, samples: number, lengthFor: (kmax: number) => number): number[] {
  const raw: number[] = []; // x y nx ny k
  const v = p.verbs, c = p.coords;
  let k = 0, x = 0, y = 0;
  let kmax = 0;
  for (let i = 0; i < v.length; i++) {
    const verb = v[i];
    if (verb === Verb.Move || verb === Verb.Line) { x = c[k]; y = c[k + 1]; k += 2; continue; }
    if (verb === Verb.Arc || verb === Verb.ArcN) { k += 5; continue; }
    if (verb !== Verb.Curve) continue;
    const x1 = c[k], y1 = c[k + 1], x2 = c[k + 2], y2 = c[k + 3], x3 = c[k + 4], y3 = c[k + 5];
    k += 6;
    for (let s = 0; s <= samples; s++) {
      const t = s / samples, u = 1 - t;
      const px = u * u * u * x + 3 * u * u * t * x1 + 3 * u * t * t * x2 + t * t * t * x3;
      const py = u * u * u * y + 3 * u * u * t * y1 + 3 * u * t * t * y2 + t * t * t * y3;
      const dx = 3 * (u * u * (x1 - x) + 2 * u * t * (x2 - x1) + t * t * (x3 - x2));
      const dy = 3 * (u * u * (y1 - y) + 2 * u * t * (y2 - y1) + t * t * (y3 - y2));
      const ddx = 6 * (u * (x2 - 2 * x1 + x) + t * (x3 - 2 * x2 + x1));
      const ddy = 6 * (u * (y2 - 2 * y1 + y) + t * (y3 - 2 * y2 + y1));
      const sp = Math.hypot(dx, dy);
      if (sp < 1e-12) continue;
      const kap = (dx * ddy - dy * ddx) / (sp * sp * sp);
      if (Math.abs(kap) > kmax) kmax = Math.abs(kap);
      raw.push(px, py, -dy / sp, dx / sp, kap);
    }
    x = x3; y = y3;
  }
  const len = kmax > 0 ? lengthFor(kmax) / kmax : 0;
  const out: number[] = [];
  for (let i = 0; i < raw.length; i += 5) {
    // Teeth point away from the centre of curvature, as combs are usually drawn.
    const s = -raw[i + 4] * len;
    out.push(raw[i], raw[i + 1], raw[i] + raw[i + 2] * s, raw[i + 1] + raw[i + 3] * s);
  }
  return out;
}
