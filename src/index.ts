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
// Figures from someone else: raw code, the warnings `pspictures check` prints, what is drawn, the limits.
export { findRawCode, withoutRawCode, SAFE_POSTSCRIPT, UNSAFE_TEX } from './figure/raw-code.js';
export type { RawCode } from './figure/raw-code.js';
export { figureWarnings } from './figure/check.js';
export type { FigureWarning } from './figure/check.js';
export { drawnBounds } from './figure/drawn-bounds.js';
export type { Bounds } from './figure/drawn-bounds.js';
export { FIGURE_LIMITS } from './figure/limits.js';
export * from './tex/index.js';
export * from './export/index.js';
