/**
 * SVG path data of a ScenePath, numbers exactly as the other back ends print them.
 * @internal
 */
import { Verb } from '../figure/scene.js';
import type { ScenePath } from '../figure/scene.js';
import type { TextBuffer } from '../figure/text-buffer.js';
import { arcSweep } from './options.js';

const DEG = Math.PI / 180;

/**
 * Writes `M x y L x y C c1x c1y c2x c2y x y Z`; a PostScript arc becomes `L` (or `M`, with no
 * current point) to its start, then `A` pieces of at most 180 degrees (a sweep over 360 is
 * drawn as the full circle).
 */
export function writeSvgPathData(p: ScenePath, b: TextBuffer): void {
  const { verbs, coords } = p;
  let k = 0;
  let current = false;
  for (let i = 0; i < verbs.length; i++) {
    switch (verbs[i]) {
      case Verb.Move:
        b.char(77)
          .num(coords[k], 32)
          .num(coords[k + 1]);
        k += 2;
        current = true;
        break;
      case Verb.Line:
        b.char(76)
          .num(coords[k], 32)
          .num(coords[k + 1]);
        k += 2;
        break;
      case Verb.Curve:
        b.char(67)
          .num(coords[k], 32)
          .num(coords[k + 1], 32)
          .num(coords[k + 2], 32)
          .num(coords[k + 3], 32)
          .num(coords[k + 4], 32)
          .num(coords[k + 5]);
        k += 6;
        break;
      case Verb.Close:
        b.char(90);
        break;
      case Verb.Arc:
      case Verb.ArcN: {
        const [cx, cy, r, a1, a2] = [coords[k], coords[k + 1], coords[k + 2], coords[k + 3], coords[k + 4]];
        k += 5;
        const ccw = verbs[i] === Verb.Arc;
        b.char(current ? 76 : 77)
          .num(cx + r * Math.cos(a1 * DEG), 32)
          .num(cy + r * Math.sin(a1 * DEG));
        current = true;
        let sweep = arcSweep(a1, a2, !ccw);
        if (Math.abs(sweep) > 360) sweep = ccw ? 360 : -360;
        const n = Math.ceil(Math.abs(sweep) / 180 - 1e-9);
        for (let j = 1; j <= n; j++) {
          const a = (a1 + (sweep * j) / n) * DEG;
          b.char(65)
            .num(r, 32)
            .num(r)
            .ascii(ccw ? ' 0 0 1 ' : ' 0 0 0 ')
            .num(cx + r * Math.cos(a), 32)
            .num(cy + r * Math.sin(a));
        }
        break;
      }
      default:
        throw new RangeError(`writeSvgPathData: unknown verb ${verbs[i]}`);
    }
  }
}
