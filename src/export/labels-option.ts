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

/** The SVG with TeX's labels for `labels === 'tex'`, else null (export as usual); throws on a bad choice. */
export async function exportLabels(
  scene: Scene,
  format: ExportFormat,
  labels: string | undefined,
  options: ExportOptions,
): Promise<string | null> {
  if (labels !== undefined && labels !== 'tex' && labels !== 'layout')
    throw new Error(`--labels must be layout or tex, got ${JSON.stringify(labels)}`);
  if (labels === 'tex' && format !== 'svg')
    throw new Error(`--labels tex applies to --to svg only, not --to ${format}`);
  layoutScene(scene);
  if (labels !== 'tex') return null;
  return toSVG(scene, { ...options, labels: await typesetLabels(scene) });
}
