/**
 * The `labels` choice of the command line: `layout` (the default: the label layout, what every
 * back end draws) or `tex` (SVG only: the labels typeset by real TeX). Also sets the Scene's
 * label layouts, so their warnings are listed with the Scene's.
 */
import { layoutScene } from '../figure/label-layout/scene-labels.js';
import type { Scene } from '../figure/scene.js';
import type { ExportFormat } from './index.js';
import { exportScene } from './index.js';
import type { ExportOptions } from './options.js';
import { toSVG } from './svg.js';
import { typesetLabels, type TypesetLabels } from './typeset-labels.js';

/** How labels are set: by the label layout, or by real TeX (SVG only). */
export const LABEL_CHOICES = ['layout', 'tex'] as const;
export type LabelChoice = (typeof LABEL_CHOICES)[number];

/**
 * Sets the Scene's labels as `labels` says: the label layout always (its warnings join the
 * Scene's), and for `tex` TeX's typeset labels too, which `exportLabelled` then draws. Rejects
 * with a TypesetError when TeX is missing or refuses a label, and a RangeError for `tex` with a
 * format other than SVG (the command line refuses that combination before it gets here).
 */
export async function setLabels(
  scene: Scene,
  format: ExportFormat,
  labels: LabelChoice,
): Promise<TypesetLabels | undefined> {
  if (labels === 'tex' && format !== 'svg') throw new RangeError(`labels set by TeX are for svg only, not ${format}`);
  layoutScene(scene);
  return labels === 'tex' ? await typesetLabels(scene) : undefined;
}

/**
 * The Scene in a drawing format streamed to `output`, with TeX's labels when `setLabels` gave
 * them (SVG), else as `exportScene` draws it.
 */
export function exportLabelled(
  scene: Scene,
  format: Exclude<ExportFormat, 'tex'>,
  typeset: TypesetLabels | undefined,
  options: ExportOptions & { output: (chunk: Uint8Array) => void },
): void {
  if (typeset) toSVG(scene, { ...options, labels: typeset });
  else exportScene(scene, format, options);
}
