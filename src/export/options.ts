/**
 * Options shared by the back ends, and the few numbers they must agree on.
 */
import type { Scene } from '../figure/scene.js';
import { TextBuffer } from '../figure/text-buffer.js';
import { checkPrecision, formatNumber, stylePrecision } from '../figure/number.js';

export { stylePrecision };
export { anchorFraction, labelBaselineShift } from '../figure/label-extent.js';
export { arcSweep } from '../figure/drawn-bounds.js';

/**
 * Options of every back end; each field has a default. Every writer also takes `output:
 * 'bytes'` (see its signatures): its text as UTF-8 bytes, a `Uint8Array`, for a file or a
 * stream, written straight into one buffer and never made into a JavaScript string (its
 * `buffer` may be up to twice as long as the text).
 */
export interface ExportOptions {
  /** Decimals of every printed number (0 to 20); default 5. */
  precision?: number;
  /** Size factor of the output (EPS, SVG, TikZ); default 1: one picture unit is `\PSunit`. */
  scale?: number;
  /** Space added around the picture box, in picture units (EPS, SVG, TikZ); default 0. */
  margin?: number;
  /**
   * Clip the drawing to the picture box (EPS, SVG, TikZ), as a box of the picture's size in a
   * document shows it; default false: the SVG viewBox and the EPS %%BoundingBox grow to cover
   * everything drawn (TeX does not clip, so what overshoots the box shows in the document too).
   */
  clip?: boolean;
}

/**
 * @internal What a writer returns, the option every writer takes beside its own: `'string'`
 * (the default) or `'bytes'`, the text's UTF-8 bytes, written straight into one buffer and never
 * made into a string. (Written out in each writer's signatures, where TypeDoc shows it.)
 */
export type OutputOption = { output?: 'string' | 'bytes' };

/** `formatNumber` at the `stylePrecision` of `precision`, for the numbers that are not coordinates. @internal */
export function styleFormat(precision: number): (x: number) => string {
  const p = stylePrecision(precision);
  return (x) => formatNumber(x, p);
}

/** @internal the options with defaults, checked */
export function resolveOptions(
  options: (ExportOptions & OutputOption) | undefined,
  who: string,
): Required<ExportOptions & OutputOption> {
  const { precision = 5, scale = 1, margin = 0, clip = false } = options ?? {};
  checkPrecision(precision, `${who}: options.precision`);
  if (!(Number.isFinite(scale) && scale > 0))
    throw new RangeError(`${who}: options.scale must be a positive number, got ${scale}`);
  if (!(Number.isFinite(margin) && margin >= 0))
    throw new RangeError(`${who}: options.margin must be a number >= 0, got ${margin}`);
  if (typeof clip !== 'boolean') throw new TypeError(`${who}: options.clip must be true or false, got ${String(clip)}`);
  return { precision, scale, margin, clip, output: readOutput(options, who) };
}

/** @internal `options.output`, checked: `'string'` (the default) or `'bytes'` */
export function readOutput(options: OutputOption | undefined, who: string): 'string' | 'bytes' {
  const output: unknown = options?.output === undefined ? 'string' : options.output;
  if (output !== 'string' && output !== 'bytes')
    throw new TypeError(`${who}: options.output must be 'string' or 'bytes', got ${describe(output)}`);
  return output;
}

/** A value as a message shows it: strings quoted, others as String() prints them. */
const describe = (v: unknown): string => (typeof v === 'string' ? JSON.stringify(v) : String(v));

/**
 * @internal the writer's buffer for a Scene and the `output` asked for: sized for the paths'
 * numbers, and in mode `bytes` when bytes are to be returned
 */
export function outputBuffer(scene: Scene, o: Required<ExportOptions & OutputOption>): TextBuffer {
  return new TextBuffer(o.precision, capacityFor(scene, o.precision), o.output === 'bytes' ? 'bytes' : 'text');
}

/** @internal what the writer returns: the buffer's text, or its bytes for `output: 'bytes'` */
export function finish(b: TextBuffer, o: Required<OutputOption>): string | Uint8Array {
  return o.output === 'bytes' ? b.toBytes() : b.toString();
}

/** @internal throws a TypeError unless `scene` looks like a Scene */
export function checkScene(scene: Scene, who: string): void {
  if (!scene || !Array.isArray(scene.elements) || !scene.box || !(scene.unitBp > 0)) {
    throw new TypeError(`${who}: scene must be a Scene (from resolve())`);
  }
}

/** @internal a first size for the output buffer: enough for the paths' numbers, so it rarely grows */
export function capacityFor(scene: Scene, precision: number): number {
  let n = 0;
  for (const e of scene.elements) n += e.type === 'path' ? e.coords.length : e.type === 'raw' ? e.code.length : 20;
  return Math.min(2 ** 30, 4096 + n * (precision + 10));
}
