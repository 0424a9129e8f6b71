/**
 * The `labels` choice of the command line: `layout` (the default: the label layout, what every
 * back end draws) or `tex` (SVG only: the labels typeset by real TeX). Also sets the Scene's
 * label layouts, so their warnings are listed with the Scene's.
 */
import { layoutScene } from '../figure/label-layout/scene-labels.js';
import type { Scene } from '../figure/scene.js';
import type { ExportFormat } from './index.js';
import type { ExportOptions } from './options.js';
import { toSVG } from './svg.js';
import { typesetLabels } from './typeset-labels.js';

/** How labels are set: by the label layout, or by real TeX (SVG only). */
export const LABEL_CHOICES = ['layout', 'tex'] as const;
export type LabelChoice = (typeof LABEL_CHOICES)[number];

/**
 * The SVG with TeX's labels for `labels === 'tex'`, else null (export as usual). Rejects with a
 * TypesetError when TeX is missing or refuses a label, and a RangeError for `tex` with a format
 * other than SVG (the command line refuses that combination before it gets here).
 */
export async function exportLabels(
  scene: Scene,
  format: ExportFormat,
  labels: LabelChoice,
  options: ExportOptions & { output?: 'string' | 'bytes' },
): Promise<string | Uint8Array | null> {
  if (labels === 'tex' && format !== 'svg') throw new RangeError(`labels set by TeX are for svg only, not ${format}`);
  layoutScene(scene);
  if (labels !== 'tex') return null;
  return toSVG(scene, { ...options, labels: await typesetLabels(scene) });
}
