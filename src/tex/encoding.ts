/**
 * The bytes of a TeX file as text: UTF-8 when they are valid UTF-8, Latin-1 (ISO 8859-1, one
 * character per byte, so it writes back byte for byte) when they are not, or what the document
 * declares with `\usepackage[...]{inputenc}` or `\inputencoding{...}`.
 */

/** The encodings the reader and the CLI know. */
export type Encoding = 'utf8' | 'latin1';

/** Bytes read as text, with how, and a note when the choice needs saying. */
export interface Decoded {
  text: string;
  encoding: Encoding;
  /** A warning to report, at `offset` of `text`. */
  note: { message: string; offset: number } | null;
}

const LATIN1_NAMES = new Set(['latin1', 'latin9', 'ansinew', 'cp1252', 'cp819', 'isolatin1']);
const UTF8_NAMES = new Set(['utf8', 'utf8x']);

/** Latin-1: each byte is the character of the same code. */
export function latin1ToString(bytes: Uint8Array): string {
  let out = '';
  for (let k = 0; k < bytes.length; k += 8192) {
    out += String.fromCharCode.apply(null, Array.from(bytes.subarray(k, k + 8192)));
  }
  return out;
}

/** The encoding a document declares (`[latin1]{inputenc}`, `\inputencoding{utf8}`), if any. */
export function declaredEncoding(head: string): { encoding: Encoding; name: string; offset: number } | null {
  const re = /\\usepackage\s*\[([^\]]*)\]\s*\{inputenc\}|\\inputencoding\s*\{([^}]*)\}/g;
  for (let m = re.exec(head); m; m = re.exec(head)) {
    // a declaration in a comment does not count
    const lineStart = head.lastIndexOf('\n', m.index) + 1;
    if (/(^|[^\\])%/.test(head.slice(lineStart, m.index))) continue;
    const names = (m[1] ?? m[2]).split(',').map((x) => x.trim().toLowerCase());
    for (const name of names.reverse()) {
      if (LATIN1_NAMES.has(name)) return { encoding: 'latin1', name, offset: m.index };
      if (UTF8_NAMES.has(name)) return { encoding: 'utf8', name, offset: m.index };
    }
  }
  return null;
}

/** The offset of the first byte that is not valid UTF-8, or -1. */
function firstInvalidUtf8(b: Uint8Array): number {
  const n = b.length;
  let k = 0;
  while (k < n) {
    const c = b[k];
    if (c < 0x80) {
      k++;
      continue;
    }
    // the length of the sequence a lead byte starts, and the least code point it may hold
    const need = c >= 0xc2 && c <= 0xdf ? 1 : c >= 0xe0 && c <= 0xef ? 2 : c >= 0xf0 && c <= 0xf4 ? 3 : 0;
    if (need === 0) return k;
    const min = need === 1 ? 0x80 : need === 2 ? 0x800 : 0x10000;
    if (k + need >= n) return k;
    let v = c & (0x3f >> need);
    for (let q = 1; q <= need; q++) {
      const d = b[k + q];
      if (d === undefined || (d & 0xc0) !== 0x80) return k;
      v = (v << 6) | (d & 0x3f);
    }
    if (v < min || v > 0x10ffff || (v >= 0xd800 && v <= 0xdfff)) return k;
    k += need + 1;
  }
  return -1;
}

/**
 * Reads a file's bytes as text. `forced` (the CLI's `--encoding`) wins; then the document's
 * declaration; then UTF-8 if the bytes are valid UTF-8, else Latin-1, with a warning.
 */
export function decodeTex(bytes: Uint8Array, forced?: Encoding): Decoded {
  const bom = bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf;
  const bad = firstInvalidUtf8(bytes);
  // a byte-order mark stays a character of the text (diagnostics.ts counts no column for it),
  // so a document written back from the text keeps it
  const utf8 = () => new TextDecoder('utf-8', { ignoreBOM: true }).decode(bytes);
  if (forced === 'latin1') return { text: latin1ToString(bytes), encoding: 'latin1', note: null };
  if (forced === 'utf8') {
    if (bad < 0) return { text: utf8(), encoding: 'utf8', note: null };
    const text = latin1ToString(bytes);
    return {
      text,
      encoding: 'latin1',
      note: {
        message: `the input is not valid UTF-8 (byte 0x${hex(bytes[bad])} at offset ${bad}); it is read as Latin-1`,
        offset: bad,
      },
    };
  }
  // the declaration is ASCII: look for it in the first 64 KB read as Latin-1
  const head = latin1ToString(bytes.subarray(0, 65536));
  const declared = declaredEncoding(head);
  if (declared?.encoding === 'latin1' && !bom) {
    return {
      text: latin1ToString(bytes),
      encoding: 'latin1',
      note:
        bad < 0 && hasHighBytes(bytes)
          ? {
              message: `read as Latin-1, as \\usepackage[${declared.name}]{inputenc} declares (the bytes would also be valid UTF-8)`,
              offset: declared.offset,
            }
          : null,
    };
  }
  if (bad < 0) return { text: utf8(), encoding: 'utf8', note: null };
  const text = latin1ToString(bytes);
  const what = declared ? `, though the document declares ${declared.name}` : '';
  return {
    text,
    encoding: 'latin1',
    note: {
      message: `the input is not valid UTF-8 (byte 0x${hex(bytes[bad])})${what}: it is read as Latin-1 (ISO 8859-1); declare it with \\usepackage[latin1]{inputenc}, or choose with --encoding`,
      offset: bad,
    },
  };
}

function hasHighBytes(b: Uint8Array): boolean {
  for (let k = 0; k < b.length; k++) if (b[k] >= 0x80) return true;
  return false;
}

function hex(b: number): string {
  return b.toString(16).toUpperCase().padStart(2, '0');
}

/**
 * Text as the bytes of `encoding`; for Latin-1 the first character it cannot hold is named.
 * @throws RangeError for a character beyond U+00FF in Latin-1
 */
export function encodeTex(text: string, encoding: Encoding): Uint8Array {
  if (encoding === 'utf8') return new TextEncoder().encode(text);
  const out = new Uint8Array(text.length);
  for (let k = 0; k < text.length; k++) {
    const c = text.charCodeAt(k);
    if (c > 0xff) {
      const cp = text.codePointAt(k)!;
      throw new RangeError(
        `encodeTex: ${String.fromCodePoint(cp)} (U+${cp.toString(16).toUpperCase().padStart(4, '0')}) cannot be written in Latin-1`,
      );
    }
    out[k] = c;
  }
  return out;
}
