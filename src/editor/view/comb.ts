/**
 * The curvature comb of a spline: at samples along each Bezier segment, a tooth along the
 * normal of length proportional to the signed curvature k = (x'y'' - y'x'') / |v|^3, from the
 * library's exact derivatives.
 */
import type { BezierPath } from '../../spline/index.js';
import { derivativeAt, pointAt, secondDerivativeAt } from '../../spline/index.js';

/**
 * Teeth as flat [x, y, tipX, tipY, ...] in the path's coordinates minus (ox, oy); the longest
 * tooth is `maxLength` long.
 */
export function combTeeth(path: BezierPath, samples: number, maxLength: number, ox = 0, oy = 0): number[] {
  const segs = (path.data.length - 2) / 6;
  const raw: number[] = []; // x y nx ny k
  let kmax = 0;
  for (let s = 0; s < segs; s++) {
    for (let i = 0; i <= samples; i++) {
      const t = i / samples;
      const p = pointAt(path, s, t),
        d = derivativeAt(path, s, t),
        dd = secondDerivativeAt(path, s, t);
      const sp = Math.hypot(d.x, d.y);
      if (sp < 1e-12) continue;
      const k = (d.x * dd.y - d.y * dd.x) / (sp * sp * sp);
      if (Math.abs(k) > kmax) kmax = Math.abs(k);
      raw.push(p.x - ox, p.y - oy, -d.y / sp, d.x / sp, k);
    }
  }
  const len = kmax > 0 ? maxLength / kmax : 0;
  const out: number[] = [];
  for (let i = 0; i < raw.length; i += 5) {
    // Teeth point away from the centre of curvature, as combs are usually drawn.
    const s = -raw[i + 4] * len;
    out.push(raw[i], raw[i + 1], raw[i] + raw[i + 2] * s, raw[i + 1] + raw[i + 3] * s);
  }
  return out;
}
