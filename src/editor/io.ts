/**
 * Import of PSpicture TeX and the export texts, through the library's parser, writer and back
 * ends. A failed import returns diagnostics and no figure, so the editor keeps its own.
 */
import type { Figure } from '../figure/types.js';
import type { Scene } from '../figure/scene.js';
import { write } from '../tex/writer.js';
import type { Diagnostic, parse as Parse } from '../tex/index.js';
import type { ExportOptions } from '../export/options.js';
import type { ExportFormat } from './state.js';

type Backend = (scene: Scene, options: ExportOptions) => string;

/**
 * The SVG, PostScript, EPS and TikZ back ends are chunks of their own, not in the page's first
 * download (SVG and EPS draw labels with the label layout and its metrics table, which come
 * with them): the page starts loading them once it has painted (main.ts), so they are there
 * long before anyone opens those tabs. TeX is always at hand.
 */
const lazy: Partial<Record<'svg' | 'ps' | 'eps' | 'tikz', Backend>> = {};
let loading: Promise<void> | null = null;

/** Loads the SVG, PostScript, EPS and TikZ back ends (once; later calls share the first load). */
export function loadBackends(): Promise<void> {
  loading ??= Promise.all([
    import('../export/svg.js'),
    import('../export/postscript.js'),
    import('../export/tikz.js'),
  ]).then(
    ([svg, ps, tikz]) => {
      lazy.svg = svg.toSVG;
      lazy.ps = ps.toPostScript;
      lazy.eps = ps.toEPS;
      lazy.tikz = tikz.toTikZ;
    },
    (e: unknown) => {
      loading = null; // a failed fetch (offline) may be tried again
      throw e;
    },
  );
  return loading;
}

/** Thrown by `exportText` while the back end of its format is still being fetched. */
export class BackendLoading extends Error {
  constructor(readonly done: Promise<void>) {
    super('the exporter is still loading; try again in a moment');
  }
}

export type { Diagnostic };

/**
 * The TeX reader (macros, registers, encodings: about 15 KB gzipped) is a chunk of its own too:
 * a first paint draws the autosave or the built-in example, never TeX. It loads with the back
 * ends after the first paint; whatever imports TeX awaits `loadReader()` first.
 */
let reader: typeof Parse | null = null;
let readerLoading: Promise<void> | null = null;

/** Loads the TeX reader (once; later calls share the first load). */
export function loadReader(): Promise<void> {
  readerLoading ??= import('../tex/index.js').then(
    (tex) => {
      reader = tex.parse;
    },
    (e: unknown) => {
      readerLoading = null;
      throw e;
    },
  );
  return readerLoading;
}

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
  if (!reader) {
    void loadReader();
    return {
      figure: null,
      diagnostics: [
        {
          severity: 'error',
          message: 'the TeX reader is still loading; try again in a moment',
          line: 1,
          column: 1,
          offset: 0,
        },
      ],
      count: 0,
    };
  }
  let r: ReturnType<typeof Parse>;
  try {
    r = reader(source);
  } catch (e) {
    return {
      figure: null,
      diagnostics: [{ severity: 'error', message: (e as Error).message, line: 1, column: 1, offset: 0 }],
      count: 0,
    };
  }
  const diagnostics = r.diagnostics;
  const count = r.figures.length;
  if (diagnostics.some((d) => d.severity === 'error')) return { figure: null, diagnostics, count };
  if (!count) {
    return {
      figure: null,
      diagnostics: [
        ...diagnostics,
        { severity: 'error', message: 'no \\PSpicture ... \\endPSpicture found', line: 1, column: 1, offset: 0 },
      ],
      count,
    };
  }
  return { figure: r.figures[Math.min(Math.max(0, picture), count - 1)], diagnostics, count };
}

let cache: { figure: Figure; format: ExportFormat; precision: number; text: string } | null = null;

/** The export text of a figure (the TeX writer for `tex`, a back end of the Scene otherwise). */
export function exportText(figure: Figure, scene: Scene, format: ExportFormat, precision: number): string {
  if (cache && cache.figure === figure && cache.format === format && cache.precision === precision) return cache.text;
  let text: string;
  if (format === 'tex') text = write(figure, { precision });
  else {
    const backend = lazy[format];
    if (!backend) throw new BackendLoading(loadBackends());
    text = backend(scene, { precision });
  }
  cache = { figure, format, precision, text };
  return text;
}
