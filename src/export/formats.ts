/**
 * The formats pspictures writes, one table for the command line, `exportFigure` and the editor's
 * tabs and downloads: name, label, file extension and MIME type.
 */

/** A format's name, as `exportFigure` and `pspictures convert --to` take it. */
export type ExportFormat = 'ps' | 'eps' | 'svg' | 'tikz' | 'tex';

/** What a user sees of a format: its label, the extension of its files and their MIME type. */
export interface FormatInfo {
  readonly label: string;
  readonly extension: string;
  readonly mime: string;
}

/**
 * Every format. A TikZ picture is a fragment to `\input` in a LaTeX document, so its files are
 * `.tikz`, apart from the PSpicture TeX's `.tex`.
 */
export const FORMATS: Readonly<Record<ExportFormat, FormatInfo>> = {
  ps: { label: 'PostScript', extension: '.ps', mime: 'application/postscript' },
  eps: { label: 'EPS', extension: '.eps', mime: 'application/postscript' },
  svg: { label: 'SVG', extension: '.svg', mime: 'image/svg+xml' },
  tikz: { label: 'TikZ', extension: '.tikz', mime: 'application/x-tex' },
  tex: { label: 'PSpicture TeX', extension: '.tex', mime: 'application/x-tex' },
};

/** The format names `exportFigure` knows. */
export const EXPORT_FORMATS = /* @__PURE__ */ Object.keys(FORMATS) as readonly ExportFormat[];

/** Whether a value names a format. */
export function isExportFormat(name: unknown): name is ExportFormat {
  return typeof name === 'string' && Object.prototype.hasOwnProperty.call(FORMATS, name);
}

/** The usual file extension of each format. */
export const FORMAT_EXTENSIONS = /* @__PURE__ */ Object.fromEntries(
  EXPORT_FORMATS.map((f) => [f, FORMATS[f].extension]),
) as Readonly<Record<ExportFormat, string>>;
