/**
 * A document's bytes as text and back, byte for byte: UTF-8 when the bytes are valid UTF-8 (a
 * byte-order mark kept as a character), else Latin-1, which maps every byte to one character.
 * No Node API: the editor and the command line share it.
 */

/** How a document's bytes were read. */
export type DocumentEncoding = 'utf8' | 'latin1';

/** The text of a document's bytes, and how they were read. */
export function decodeDocument(bytes: Uint8Array): { text: string; encoding: DocumentEncoding } {
  try {
    return { text: new TextDecoder('utf-8', { fatal: true, ignoreBOM: true }).decode(bytes), encoding: 'utf8' };
  } catch {
    // (TextDecoder's 'latin1' is windows-1252, which maps 0x80-0x9f elsewhere: decode by hand)
    let text = '';
    for (let i = 0; i < bytes.length; i += 0x8000)
      text += String.fromCharCode(...bytes.subarray(i, Math.min(bytes.length, i + 0x8000)));
    return { text, encoding: 'latin1' };
  }
}

/** The text as bytes in `encoding`, or null when a character has no Latin-1 byte. */
export function encodeDocument(text: string, encoding: DocumentEncoding): Uint8Array | null {
  if (encoding === 'utf8') return new TextEncoder().encode(text);
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c > 0xff) return null;
    out[i] = c;
  }
  return out;
}
