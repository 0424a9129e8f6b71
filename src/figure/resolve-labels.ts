/**
 * Labels: where the text sits relative to its point, as the package's boxes set it.
 * @internal
 */
import type { LabelItem } from './types.js';
import type { SceneLabel } from './scene.js';

const GLUE = /\\(hss|hfil|hfill|hfilneg)(?![A-Za-z])\s*/g;
const LEADING = /^\s*\\(hss|hfil|hfill)(?![A-Za-z])/;
const TRAILING = /\\(hss|hfil|hfill)\s*$/;

/**
 * The label's TeX without the `\hss` (and `\hfil`) glue that places it in a `\TX` box, for the
 * back ends that set the text themselves (TikZ nodes, SVG and EPS text).
 *
 * @example labelBody('\\hss \\sl Square\\hss') === '\\sl Square'
 */
export function labelBody(tex: string): string {
  return tex.replace(GLUE, '').trim();
}

/**
 * Anchor and baseline of a label: `\RTX` starts at the point, `\LTX` ends there, `\CTX` is
 * centred on it, all centred vertically; `\TX` (a box of width zero) follows its glue: text
 * then `\hss` starts at the point, `\hss` then text ends there, `\hss` on both sides is centred
 * (no glue: it starts there, as the zero-width box overflows to the right);
 * `\rotateRTX` puts the baseline's left end on the point.
 */
export function labelPlacement(item: LabelItem): Pick<SceneLabel, 'anchor' | 'baseline' | 'rotate'> {
  switch (item.align) {
    case 'left':
      return { anchor: 'end', baseline: 'middle', rotate: 0 };
    case 'right':
      return { anchor: 'start', baseline: 'middle', rotate: 0 };
    case 'center':
      return { anchor: 'middle', baseline: 'middle', rotate: 0 };
    case 'rotate':
      return { anchor: 'start', baseline: 'baseline', rotate: item.angle ?? 0 };
    case 'zero': {
      const lead = LEADING.test(item.text);
      const trail = TRAILING.test(item.text);
      const anchor = lead && trail ? 'middle' : lead ? 'end' : 'start';
      return { anchor, baseline: 'middle', rotate: 0 };
    }
  }
}
