/**
 * Import of PSpicture TeX and the export texts, through the library's parser, writer and back
 * ends. A failed import returns diagnostics and no figure, so the editor keeps its own.
 */
import type { Figure } from '../figure/types.js';
import type { Scene } from '../figure/scene.js';
import type { ExportFormat } from './state.js';

export interface Diagnostic {
  line: number;
  column: number;
  message: string;
  severity: 'error' | 'warning';
}

export interface ImportResult {
  /** The imported figure, or null when the source had errors or no picture. */
  figure: Figure | null;
  diagnostics: Diagnostic[];
  /** How many pictures the source holds. */
  count: number;
}

export function importTeX(_source: string, _picture = 0): ImportResult {
  // TEMPORARY until src/tex lands.
  return { figure: null, diagnostics: [{ line: 1, column: 1, message: 'the TeX reader is not available yet', severity: 'error' }], count: 0 };
}

export function exportText(_figure: Figure, _scene: Scene, format: ExportFormat, _precision: number): string {
  // TEMPORARY until src/tex and src/export land.
  return `% ${format} export not available yet\n`;
}
