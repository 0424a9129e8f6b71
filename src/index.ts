/**
 * pspictures: exact natural, closed, directed and parabolic cubic splines through points, the
 * PSpicture document model, its TeX reader and writer, and the PostScript, EPS, SVG and TikZ
 * back ends. The editor (src/editor) is not part of the library.
 *
 * The data flow is Figure -> resolve() -> Scene -> back ends; `spline()` is the solver beneath.
 * This file is the package's public surface, name by name (tests/package/api.test.ts pins it):
 * a name leaves the internal barrels (figure/index.ts, export/index.ts, ...) only from here.
 * @packageDocumentation
 * @module pspictures
 */

// the solver and the Bezier path utilities: everything of pspictures/spline
export * from './spline/index.js';

// the Figure: the document model, its defaults, checks, copies, JSON and dimensions
export { FIGURE_VERSION } from './figure/types.js';
export type {
  ArcItem,
  ArrowItem,
  CircleItem,
  Coords,
  Dimen,
  DimenUnit,
  Figure,
  Item,
  ItemType,
  LabelItem,
  LongpathItem,
  MarkStyle,
  MarksItem,
  PolylineItem,
  PostScriptItem,
  SplineItem,
  Style,
} from './figure/types.js';
export { createFigure, defaultStyle } from './figure/style.js';
export type { CreateFigureOptions } from './figure/style.js';
export { assertFigure, validateFigure, MAX_COORDINATE } from './figure/validate.js';
export type { Problem } from './figure/validate.js';
export { cloneFigure, figuresEqual } from './figure/equal.js';
export { figureFromJSON, figureToJSON } from './figure/json.js';
export { dimenToBp, dimenToPt, dimenToUnits, formatDimen, isDimenUnit, parseDimen } from './figure/dimen.js';

// the Scene: what is drawn, and the one walker over its paths
export { resolve } from './figure/resolve.js';
export { Verb, VERB_ARITY, forEachSegment } from './figure/scene.js';
export type {
  SegmentSink,
  SceneArc,
  Scene,
  SceneElement,
  ScenePath,
  SceneLabel,
  SceneRaw,
  SceneStroke,
  SceneFill,
  SceneWarning,
} from './figure/scene.js';

// PSpicture TeX: the reader and the writer, and a document's pictures replaced in place
export { parse, parseFirst, parseFigure } from './tex/parser.js';
export type { ParseResult, ParseOptions } from './tex/parser.js';
export { decodeTex, encodeTex } from './tex/encoding.js';
export type { Encoding, Decoded } from './tex/encoding.js';
export type { Diagnostic } from './tex/diagnostics.js';
export { write } from './tex/writer.js';
export type { WriteOptions } from './tex/writer.js';
export { readPictures, replacePictures } from './tex/replace-pictures.js';
export type { DocumentPicture, PictureEdit, ReplaceResult } from './tex/replace-pictures.js';

// the back ends
export { exportFigure, exportScene, svgPathData, toEPS, toPostScript, toSVG, toTikZ } from './export/index.js';
export type { ExportOptions, SVGOptions } from './export/index.js';
export { EXPORT_FORMATS, FORMATS, isExportFormat } from './export/formats.js';
export type { ExportFormat, FormatInfo } from './export/formats.js';

// Figures from someone else: raw code, the warnings `pspictures check` prints, what is drawn, the limits.
export { findRawCode, withoutRawCode, SAFE_POSTSCRIPT, UNSAFE_TEX } from './figure/raw-code.js';
export type { RawCode } from './figure/raw-code.js';
export { figureWarnings } from './figure/check.js';
export type { FigureWarning } from './figure/check.js';
export { drawnBounds } from './figure/drawn-bounds.js';
export type { Bounds } from './figure/drawn-bounds.js';
export { FIGURE_LIMITS } from './figure/limits.js';

// Labels as TeX sets them: the layout, its metrics, and real TeX's glyphs
export {
  layoutLabel,
  layoutScene,
  labelOffset,
  labelFrame,
  builtinMetrics,
  builtinCharacters,
} from './figure/label-layout/index.js';
export type {
  LabelLayout,
  PlacedGlyph,
  PlacedRule,
  LayoutOptions,
  FaceId,
  Glyph,
  LabelMetrics,
} from './figure/label-layout/index.js';
export type { LabelBox } from './figure/label-layout/geometry.js';
export { typesetLabels, TypesetError } from './export/typeset-labels.js';
export type { TypesetLabel, TypesetLabels, TypesetOptions } from './export/typeset-labels.js';
