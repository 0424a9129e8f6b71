/**
 * Options shared by the back ends, and the few numbers they must agree on.
 */
import type { Scene } from '../figure/scene.js';
import { TextBuffer, type ChunkSink } from '../figure/text-buffer.js';
import { checkPrecision, formatNumber, stylePrecision } from '../figure/number.js';

export { stylePrecision };
export { anchorFraction, labelBaselineShift } from '../figure/label-extent.js';
export { arcSweep } from '../figure/drawn-bounds.js';

/**
 * Options of every back end; each field has a default. Every writer also takes `output` (see
 * its signatures): `'string'` (the default); `'bytes'`, its text as UTF-8 bytes, a
 * `Uint8Array` written straight into one buffer and never made into a JavaScript string (its
 * `buffer` may be up to twice as long as the text); or a function, the sink of a streamed
 * output: the writer fills one buffer of 64 KiB and calls the function with each full chunk
 * (and the rest at the end), the chunk a view of that buffer, valid only until the function
 * returns, and returns nothing.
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
 * (the default), `'bytes'`, the text's UTF-8 bytes, written straight into one buffer and never
 * made into a string, or a sink that the text is streamed to. (Written out in each writer's
 * signatures, where TypeDoc shows it.)
 *
 * Why an option and not a second set of functions (`streamSVG`, ...): one option says where
 * the text goes, the same in all seven writers, and `exportScene`, `exportFigure` and the
 * label option pass it on unchanged; each writer's overloads give the return type from it
 * (string, Uint8Array, or void for a sink). Why the chunk is lent, not given: a chunk of its
 * own each time would be fresh memory, which is what streaming avoids (a fresh page costs
 * more than printing the numbers on it, docs/performance.md); a sink that keeps chunks copies
 * them (`chunk.slice()`), as it would with `fs.read` into a buffer of its own. Why a function
 * and not a stream object: the writers are synchronous, and a Node stream's `write` keeps the
 * chunk it is given for later, which a lent chunk cannot be.
 */
export type OutputOption = { output?: OutputTarget };

/** @internal `output`'s values: a string, bytes, or each chunk handed to a sink. */
export type OutputTarget = 'string' | 'bytes' | ChunkSink;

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

/** @internal `options.output`, checked: `'string'` (the default), `'bytes'` or a function */
export function readOutput(options: OutputOption | undefined, who: string): OutputTarget {
  const output: unknown = options?.output === undefined ? 'string' : options.output;
  if (output !== 'string' && output !== 'bytes' && typeof output !== 'function')
    throw new TypeError(
      `${who}: options.output must be 'string', 'bytes' or a function (chunk: Uint8Array) => void, got ${describe(output)}`,
    );
  return output as OutputTarget;
}

/**
 * A value as a message shows it: strings quoted, others as String() prints them; a stream
 * object (something with a `write` method) with the function to give instead.
 */
function describe(v: unknown): string {
  if (typeof v === 'string') return JSON.stringify(v);
  if (typeof (v as { write?: unknown } | null)?.write === 'function')
    return 'an object with a write method (a stream? give (chunk) => stream.write(chunk.slice()))';
  return String(v);
}

/**
 * @internal the writer's buffer for a Scene and the `output` asked for: sized for the paths'
 * numbers, in mode `bytes` when bytes are to be returned, streaming to a sink when one is given
 */
export function outputBuffer(scene: Scene, o: Required<ExportOptions & OutputOption>): TextBuffer {
  const { output } = o;
  return new TextBuffer(o.precision, capacityFor(scene, o.precision), output === 'string' ? 'text' : output);
}

/**
 * @internal what the writer returns: the buffer's text, its bytes for `output: 'bytes'`, or
 * nothing once the rest of a streamed text is handed to the sink
 */
export function finish(b: TextBuffer, o: Required<OutputOption>): string | Uint8Array | undefined {
  if (typeof o.output === 'function') return void b.end();
  return o.output === 'bytes' ? b.toBytes() : b.toString();
}

/**
 * @internal a text made as a string (the TeX writer's) in the form `output` asks for: itself,
 * its UTF-8, or its UTF-8 streamed to the sink in chunks as the writers stream theirs
 */
export function outputText(text: string, output: OutputTarget): string | Uint8Array | undefined {
  if (output === 'string') return text;
  if (output === 'bytes') return encoder.encode(text);
  new TextBuffer(0, 0, output).text(text).end();
  return undefined;
}

const encoder = new TextEncoder();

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
