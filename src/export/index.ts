/**
 * pspictures export: one Scene, every back end. `exportFigure` dispatches by format name:
 * `ps`, `eps`, `svg`, `tikz` draw `resolve(figure)`; `tex` is the PSpicture TeX writer.
 */
import type { Figure } from '../figure/types.js';
import type { Scene } from '../figure/scene.js';
import { resolve } from '../figure/resolve.js';
import { write } from '../tex/index.js';
import { toEPS, toPostScript } from './postscript.js';
import { toSVG, svgPathData, grayColor, escapeXml } from './svg.js';
import { toTikZ } from './tikz.js';
import { outputText, readOutput } from './options.js';
import type { ExportOptions, OutputTarget } from './options.js';
import type { SVGOptions } from './svg.js';
import { EXPORT_FORMATS, isExportFormat } from './formats.js';
import type { ExportFormat } from './formats.js';

export { toPostScript, toEPS, toSVG, svgPathData, grayColor, escapeXml, toTikZ };
export { TextBuffer } from '../figure/text-buffer.js';
export { labelBaselineShift } from './options.js';
export { labelFontSize } from '../figure/scene.js';
export type { ExportOptions, SVGOptions };

export { EXPORT_FORMATS, FORMAT_EXTENSIONS, FORMATS, isExportFormat } from './formats.js';
export type { ExportFormat, FormatInfo } from './formats.js';

/**
 * A Scene in one of the drawing formats (`ps`, `eps`, `svg`, `tikz`).
 *
 * @throws RangeError for an unknown format (or `tex`, which needs the Figure)
 * @example exportScene(resolve(figure), 'svg', { precision: 3 })
 */
export function exportScene(
  scene: Scene,
  format: Exclude<ExportFormat, 'tex'>,
  options?: ExportOptions & { output?: 'string' },
): string;
/**
 * A Scene in one of the drawing formats as UTF-8 bytes, never made into a string (as each
 * writer's `output: 'bytes'` gives them).
 *
 * @example writeFileSync('fig.svg', exportScene(resolve(figure), 'svg', { output: 'bytes' }))
 */
export function exportScene(
  scene: Scene,
  format: Exclude<ExportFormat, 'tex'>,
  options: ExportOptions & { output: 'bytes' },
): Uint8Array;
/**
 * A Scene in one of the drawing formats streamed to `output` in chunks of UTF-8 of at most
 * 64 KiB, each a view of one reused buffer valid only until `output` returns (as each writer
 * streams it, see `toSVG`); returns nothing.
 *
 * @example exportScene(resolve(figure), 'eps', { output: (chunk) => writeSync(fd, chunk) })
 */
export function exportScene(
  scene: Scene,
  format: Exclude<ExportFormat, 'tex'>,
  options: ExportOptions & { output: (chunk: Uint8Array) => void },
): void;
/** A Scene in one of the drawing formats, as a string, as bytes or streamed, as `options.output` says. */
export function exportScene(
  scene: Scene,
  format: Exclude<ExportFormat, 'tex'>,
  options?: ExportOptions & { output?: 'string' | 'bytes' | ((chunk: Uint8Array) => void) },
): string | Uint8Array | void;
export function exportScene(
  scene: Scene,
  format: Exclude<ExportFormat, 'tex'>,
  options?: ExportOptions & { output?: OutputTarget },
): string | Uint8Array | void {
  switch (format) {
    case 'ps':
      return toPostScript(scene, options);
    case 'eps':
      return toEPS(scene, options);
    case 'svg':
      return toSVG(scene, options);
    case 'tikz':
      return toTikZ(scene, options);
    default:
      throw new RangeError(`exportScene: format must be one of ps, eps, svg, tikz, got ${JSON.stringify(format)}`);
  }
}

/**
 * A Figure in any format: `tex` through the TeX writer (with `precision`), the others through
 * `resolve()` and their back end.
 *
 * @example exportFigure(figure, 'tikz')
 */
export function exportFigure(
  figure: Figure,
  format: ExportFormat,
  options?: ExportOptions & { output?: 'string' },
): string;
/**
 * A Figure in any format as UTF-8 bytes: the drawing formats written straight into bytes, `tex`
 * the TeX writer's text encoded.
 *
 * @example writeFileSync('fig.eps', exportFigure(figure, 'eps', { output: 'bytes' }))
 */
export function exportFigure(
  figure: Figure,
  format: ExportFormat,
  options: ExportOptions & { output: 'bytes' },
): Uint8Array;
/**
 * A Figure in any format streamed to `output` in chunks of UTF-8 of at most 64 KiB, each a view
 * of one reused buffer valid only until `output` returns (see `toSVG`; `tex`: the TeX writer's
 * text cut into chunks); returns nothing.
 *
 * @example exportFigure(figure, 'svg', { output: (chunk) => writeSync(fd, chunk) })
 */
export function exportFigure(
  figure: Figure,
  format: ExportFormat,
  options: ExportOptions & { output: (chunk: Uint8Array) => void },
): void;
/** A Figure in any format, as a string, as bytes or streamed, as `options.output` says. */
export function exportFigure(
  figure: Figure,
  format: ExportFormat,
  options?: ExportOptions & { output?: 'string' | 'bytes' | ((chunk: Uint8Array) => void) },
): string | Uint8Array | void;
export function exportFigure(
  figure: Figure,
  format: ExportFormat,
  options?: ExportOptions & { output?: OutputTarget },
): string | Uint8Array | void {
  if (format === 'tex') {
    const output = readOutput(options, 'exportFigure');
    return outputText(write(figure, { precision: options?.precision ?? 5 }), output);
  }
  if (!isExportFormat(format)) {
    throw new RangeError(
      `exportFigure: format must be one of ${EXPORT_FORMATS.join(', ')}, got ${JSON.stringify(format)}`,
    );
  }
  return exportScene(resolve(figure), format, options);
}
