/**
 * Nothing lost: the figure (and a few view settings) saved to local storage after each change
 * and restored on reload, and the figure as a share link: its JSON, deflated where the browser
 * can (CompressionStream), in base64url in the URL's hash.
 */
import type { Figure } from '../figure/types.js';
import { figureFromJSON, figureToJSON } from '../figure/json.js';
import type { ExportFormat } from './state.js';

/** The local storage key of the autosave. */
export const STORAGE_KEY = 'pspictures.editor.v1';

/** What the autosave keeps: the figure and a few settings. */
export interface Saved {
  figure: Figure;
  exportFormat?: ExportFormat;
  precision?: number;
  gridStep?: number;
  snap?: boolean;
}

/** The text saved to storage. */
export function serialize(s: Saved): string {
  return JSON.stringify({ ...s, figure: JSON.parse(figureToJSON(s.figure)) });
}

/** Reads saved text back; throws if it is not a valid save. */
export function deserialize(text: string): Saved {
  const data = JSON.parse(text) as Saved;
  return { ...data, figure: figureFromJSON(data.figure) };
}

function toBase64Url(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(s: string): Uint8Array {
  const b = atob(s.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (s.length % 4)) % 4));
  const out = new Uint8Array(b.length);
  for (let i = 0; i < b.length; i++) out[i] = b.charCodeAt(i);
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

/** The figure of a share link's hash, or null if the hash holds none; throws if it is damaged. */
export async function decodeShare(hash: string): Promise<Figure | null> {
  const m = /^#?([zj])=([A-Za-z0-9_-]+)$/.exec(hash);
  if (!m) return null;
  let bytes = fromBase64Url(m[2]);
  if (m[1] === 'z') bytes = await pipe(bytes, new DecompressionStream('deflate-raw'));
  return figureFromJSON(new TextDecoder().decode(bytes));
}
