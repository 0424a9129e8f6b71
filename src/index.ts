/**
 * pspictures: exact natural, closed, directed and parabolic cubic splines through points, the
 * PSpicture document model, its TeX reader and writer, and the PostScript, EPS, SVG and TikZ
 * back ends. The editor (src/editor) is not part of the library.
 *
 * The data flow is Figure -> resolve() -> Scene -> back ends; `spline()` is the solver beneath.
 * @packageDocumentation
 */
export * from './spline/index.js';
export * from './figure/index.js';
// figure/ and spline/ both name a coordinate bound; the package's 2^15 - 1 is the public one.
export { MAX_COORDINATE } from './figure/index.js';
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
export * from './tex/index.js';
export * from './export/index.js';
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
export { typesetLabels, TypesetError } from './export/typeset-labels.js';
export type { TypesetLabel, TypesetLabels, TypesetOptions } from './export/typeset-labels.js';
