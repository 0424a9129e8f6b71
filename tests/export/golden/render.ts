/** What the golden files hold: each manual example in each drawing format (default options). */
import { resolve } from '../../../src/figure/resolve.js';
import { toEPS, toPostScript, toSVG, toTikZ } from '../../../src/export/index.js';
import type { Scene } from '../../../src/figure/scene.js';
import { EXAMPLES } from '../examples.js';

export const GOLDEN_FORMATS: Record<'ps' | 'eps' | 'svg' | 'tikz', (scene: Scene) => string> = {
  ps: toPostScript,
  eps: toEPS,
  svg: toSVG,
  tikz: toTikZ,
};

/** [file name, content] of every golden file. */
export function renderGolden(): [string, string][] {
  const out: [string, string][] = [];
  for (const [name, figure] of Object.entries(EXAMPLES)) {
    const scene = resolve(figure);
    // A golden file of a half-drawn picture is worse than none (only \PS show is expected raw).
    const unexpected = scene.warnings.filter((w) => !w.message.startsWith('\\PS code passed through'));
    if (unexpected.length > 0) throw new Error(`${name}: ${unexpected.map((w) => w.message).join('; ')}`);
    for (const [ext, f] of Object.entries(GOLDEN_FORMATS)) out.push([`${name}.${ext}`, f(scene)]);
  }
  return out;
}
