/**
 * Import of PSpicture TeX and the export texts, through the library's parser, writer and back
 * ends. A failed import returns diagnostics and no figure, so the editor keeps its own.
 */
import type { Figure } from '../figure/types.js';
import type { Scene } from '../figure/scene.js';
import { parse, write } from '../tex/index.js';
import type { Diagnostic } from '../tex/index.js';
import { exportScene } from '../export/index.js';
import type { ExportFormat } from './state.js';

export type { Diagnostic };

/** What an import gives: the figure (or null), the reader's diagnostics, the number of pictures. */
export interface ImportResult {
  /** The imported figure, or null when the source had errors or no picture. */
  figure: Figure | null;
  diagnostics: Diagnostic[];
  /** How many pictures the source holds. */
  count: number;
}

/**
 * Reads a TeX source; returns picture number `picture` (0-based) unless the source has errors.
 * Warnings do not stop an import; errors do, and are listed with their line numbers.
 */
export function importTeX(source: string, picture = 0): ImportResult {
  let r: ReturnType<typeof parse>;
  try {
    r = parse(source);
  } catch (e) {
    return { figure: null, diagnostics: [{ severity: 'error', message: (e as Error).message, line: 1, column: 1, offset: 0 }], count: 0 };
  }
  const diagnostics = r.diagnostics;
  const count = r.figures.length;
  if (diagnostics.some((d) => d.severity === 'error')) return { figure: null, diagnostics, count };
  if (!count) {
    return { figure: null, diagnostics: [...diagnostics, { severity: 'error', message: 'no \\PSpicture ... \\endPSpicture found', line: 1, column: 1, offset: 0 }], count };
  }
  return { figure: r.figures[Math.min(Math.max(0, picture), count - 1)], diagnostics, count };
}

let cache: { figure: Figure; format: ExportFormat; precision: number; text: string } | null = null;

/** The export text of a figure (the TeX writer for `tex`, a back end of the Scene otherwise). */
export function exportText(figure: Figure, scene: Scene, format: ExportFormat, precision: number): string {
  if (cache && cache.figure === figure && cache.format === format && cache.precision === precision) return cache.text;
  const text = format === 'tex' ? write(figure, { precision }) : exportScene(scene, format, { precision });
  cache = { figure, format, precision, text };
  return text;
}
