/**
 * Nothing lost: the figure (and a few settings) saved to local storage after each change and
 * restored on reload, and the figure as a share link: its JSON, deflated where the browser can
 * (CompressionStream), in base64url in the URL's hash.
 *
 * Both come back through here from outside the page's control (another person's link; a save
 * written by an older version, or by hand), so both are read as untrusted: a link is inflated as
 * a stream and read incrementally, stopping at the limits of `FIGURE_LIMITS`, yielding to the
 * page as it goes (with progress, and cancellable); a save's settings are checked one by one by
 * the UI's own rules, and a bad one falls back to its default with a note.
 */
import type { Figure } from '../figure/types.js';
import { decodedSizeProblem, FIGURE_LIMITS, figureSize, sizeProblem } from '../figure/limits.js';
import { figureFromJSON, figureToJSON } from '../figure/json.js';
import { checkSetting, SETTING_NAMES, settingRule } from './settings.js';
import type { Settings } from './settings.js';
import { SLICE_MS, yieldToPage } from './yield-to-page.js';

/** The local storage key of the autosave. */
export const STORAGE_KEY = 'pspictures.editor.v1';

/** What the autosave keeps: the figure and a few settings. */
export interface Saved extends Partial<Settings> {
  figure: Figure;
}

/** The text saved to storage. */
export function serialize(s: Saved): string {
  return JSON.stringify({ ...s, figure: JSON.parse(figureToJSON(s.figure)) });
}

/**
 * Reads saved text back: the figure (validated, within the limits) and each setting the UI
 * would accept; a setting it would not is left out (the default applies) and said in `notes`.
 * Throws (with the reason) if the text holds no valid figure.
 */
export function deserialize(text: string): Saved & { notes: string[] } {
  const data: unknown = JSON.parse(text);
  if (typeof data !== 'object' || data === null || Array.isArray(data))
    throw new TypeError('the save is not an object');
  const own = (k: string) =>
    Object.prototype.hasOwnProperty.call(data, k) ? (data as Record<string, unknown>)[k] : undefined;
  const figureData = own('figure');
  const tooBig = sizeProblem(figureSize(figureData));
  if (tooBig) throw new RangeError(tooBig);
  const out: Saved & { notes: string[] } = { figure: figureFromJSON(figureData), notes: [] };
  for (const name of SETTING_NAMES) {
    const v = own(name);
    if (v === undefined) continue;
    const ok = checkSetting(name, v);
    if (ok === null) out.notes.push(`the saved ${name} (${shown(v)}) is not ${settingRule(name)}; using the default`);
    else (out as unknown as Record<string, unknown>)[name] = ok;
  }
  return out;
}

function shown(v: unknown): string {
  const s = typeof v === 'string' ? JSON.stringify(v) : typeof v === 'object' ? 'an object' : String(v);
  return s.length > 40 ? s.slice(0, 40) + '...' : s;
}

function toBase64Url(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** The 6-bit value of each base64url character (-1: not one). */
const B64 = new Int8Array(128).fill(-1);
'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_'
  .split('')
  .forEach((c, i) => (B64[c.charCodeAt(0)] = i));

/**
 * The bytes of base64url text, decoded in one pass (a link may be a megabyte: `atob` after two
 * regular-expression replaces took Chromium 0.45 s on one of 888 KB).
 */
function fromBase64Url(s: string, from = 0): Uint8Array {
  const n = s.length - from;
  if (n % 4 === 1) throw new LinkError('the link is damaged (its base64 text has a character too many or too few)');
  const out = new Uint8Array(Math.floor((n * 3) / 4));
  let acc = 0,
    bits = 0,
    o = 0;
  for (let i = from; i < s.length; i++) {
    const c = s.charCodeAt(i);
    const v = c < 128 ? B64[c] : -1;
    if (v < 0)
      throw new LinkError(
        'the link is damaged (it holds characters a share link does not use; was it cut or re-typed?)',
      );
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out[o++] = (acc >> bits) & 255;
    }
  }
  return out;
}

async function pipe(bytes: Uint8Array, stream: CompressionStream | DecompressionStream): Promise<Uint8Array> {
  const out = new Blob([bytes as BlobPart]).stream().pipeThrough(stream);
  return new Uint8Array(await new Response(out).arrayBuffer());
}

/** The hash of a share link: `#z=` deflated JSON, or `#j=` plain JSON where deflate is missing. */
export async function encodeShare(figure: Figure): Promise<string> {
  const json = new TextEncoder().encode(figureToJSON(figure));
  if (typeof CompressionStream === 'function') {
    try {
      return `#z=${toBase64Url(await pipe(json, new CompressionStream('deflate-raw')))}`;
    } catch {
      // A browser without deflate-raw: the plain form below.
    }
  }
  return `#j=${toBase64Url(json)}`;
}

/** A share link that cannot be opened, with the reason for the user. */
export class LinkError extends Error {}

/** Options of `decodeShare`. */
export interface DecodeOptions {
  /** Cancels the reading: the promise rejects with an `AbortError` DOMException. */
  signal?: AbortSignal;
  /**
   * Called as the reading goes, with the fraction read (0 to 1; NaN for a deflated link, whose
   * unpacked size is known only at its end: the inflater takes its input well ahead of the
   * reading) and the bytes of the figure's JSON read so far.
   */
  onProgress?: (fraction: number, read: number) => void;
}

/** Compressed bytes handed to the inflater at a time, and text handed to the reader. */
const INPUT_PIECE = 16 * 1024;
const TEXT_PIECE = 128 * 1024;

/**
 * The figure of a share link's hash, or null if the hash holds no share link. Throws a
 * `LinkError` saying why a link cannot be opened: damaged, not a figure, or past a limit of
 * `FIGURE_LIMITS` (found while inflating: a link that would unpack to 200 MiB stops at 32 MiB).
 */
export async function decodeShare(hash: string, options: DecodeOptions = {}): Promise<Figure | null> {
  const { signal, onProgress } = options;
  const at = hash.startsWith('#') ? 1 : 0;
  const form = hash.slice(at, at + 2);
  if (form !== 'z=' && form !== 'j=') return null;
  const plain = form === 'j=';
  if (plain && (hash.length - at - 2) * 0.75 > FIGURE_LIMITS.decodedBytes)
    throw new LinkError(decodedSizeProblem((hash.length - at - 2) * 0.75)!);
  const bytes = fromBase64Url(hash, at + 2);
  // the incremental reader is a chunk of its own: only a share link needs it
  const { FigureLimitError, JsonReader } = await import('./json-reader.js');
  const reader = new JsonReader();
  const text = new TextDecoder();
  let decoded = 0;
  let last = performance.now();
  const pause = async (fraction: number) => {
    if (signal?.aborted) throw signal.reason ?? new DOMException('cancelled', 'AbortError');
    if (performance.now() - last < SLICE_MS) return;
    onProgress?.(fraction, decoded);
    await yieldToPage();
    if (signal?.aborted) throw signal.reason ?? new DOMException('cancelled', 'AbortError');
    last = performance.now();
  };
  const feed = async (chunk: Uint8Array, fraction: number) => {
    decoded += chunk.length;
    const tooBig = decodedSizeProblem(decoded);
    if (tooBig) throw new LinkError(tooBig);
    const s = text.decode(chunk, { stream: true });
    for (let i = 0; i < s.length; i += TEXT_PIECE) {
      reader.push(s.slice(i, i + TEXT_PIECE));
      await pause(fraction);
    }
  };
  let value: unknown;
  try {
    if (plain) {
      for (let i = 0; i < bytes.length; i += INPUT_PIECE)
        await feed(bytes.subarray(i, i + INPUT_PIECE), Math.min(1, (i + INPUT_PIECE) / bytes.length));
    } else await inflate(bytes, (chunk) => feed(chunk, NaN)); // its unpacked size is unknown
    reader.push(text.decode());
    value = reader.end();
  } catch (e) {
    if (e instanceof LinkError || (e instanceof DOMException && e.name === 'AbortError') || e === signal?.reason)
      throw e;
    if (e instanceof FigureLimitError) throw new LinkError(e.message);
    if (e instanceof SyntaxError) throw new LinkError(`the link's figure is not valid JSON (${e.message})`);
    // what the inflater throws for data that is not deflate, or is cut short
    throw new LinkError(`the link is damaged (its compressed data does not inflate: ${(e as Error).message})`);
  }
  onProgress?.(1, decoded);
  try {
    return figureFromJSON(value);
  } catch (e) {
    throw new LinkError(
      `the link's figure is not valid: ${(e as Error).message.replace(/^(assertFigure: not a valid Figure|figureFromJSON): /, '')}`,
    );
  }
}

/**
 * Inflates deflate-raw bytes as a stream, handing each piece of output to `feed`; stops (and
 * cancels the inflater) when `feed` throws.
 */
async function inflate(bytes: Uint8Array, feed: (chunk: Uint8Array) => Promise<void>): Promise<void> {
  let taken = 0;
  const input = new ReadableStream<Uint8Array>({
    pull(c) {
      if (taken >= bytes.length) return c.close();
      c.enqueue(bytes.slice(taken, taken + INPUT_PIECE));
      taken += INPUT_PIECE;
    },
  });
  const out = input
    .pipeThrough<Uint8Array>(new DecompressionStream('deflate-raw') as ReadableWritablePair<Uint8Array, Uint8Array>)
    .getReader();
  try {
    for (;;) {
      const { done, value } = await out.read();
      if (done) return;
      await feed(value);
    }
  } catch (e) {
    out.cancel().catch(() => undefined);
    throw e;
  }
}
