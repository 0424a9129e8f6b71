import { describe, expect, it } from 'vitest';
import { STREAM_CHUNK, TextBuffer } from '../../src/figure/text-buffer.js';
import { formatNumber } from '../../src/figure/number.js';
import { mulberry32 } from '../seeded-random.js';

describe('TextBuffer', () => {
  it('num prints exactly what formatNumber prints, at every precision, ties and huge values included', () => {
    const rand = mulberry32(11);
    for (const p of [0, 1, 2, 3, 5, 8, 12, 20]) {
      const b = new TextBuffer(p, 64); // a small buffer: many chunks are turned into text on the way
      const want: string[] = [];
      for (let k = 0; k < 20000; k++) {
        let x = (rand() * 2 - 1) * 10 ** (Math.floor(rand() * 34) - 12);
        if (k % 4 === 0) x = Math.round(x * 10 ** p) / 10 ** p; // representable
        if (k % 8 === 0) x += 0.5 / 10 ** p; // a tie, or near one
        if (k % 97 === 0) x = -0;
        b.num(x, 32);
        want.push(formatNumber(x, p));
      }
      expect(b.toString()).toBe(want.join(' ') + ' ');
      expect(b.length).toBe(want.join(' ').length + 1);
    }
    expect(() => new TextBuffer(5).num(NaN)).toThrow(RangeError);
  });

  it('replaceAt turns one byte into a string and moves what follows', () => {
    const b = new TextBuffer(5);
    b.ascii('ab cd');
    b.replaceAt(2, '\n  ');
    expect(b.toString()).toBe('ab\n  cd');
    expect(b.length).toBe(7);
    b.ascii(' e').replaceAt(7, '_');
    expect(b.toString()).toBe('ab\n  cd_e');
    expect(() => b.replaceAt(9, 'x')).toThrow(/outside the text/);
    expect(() => b.replaceAt(-1, 'x')).toThrow(RangeError);
  });

  it('replaceAt reaches text already turned into a string (after room, and past it)', () => {
    const b = new TextBuffer(2, 64);
    const parts: string[] = [];
    for (let i = 0; i < 200; i++) {
      b.room(8);
      const at = b.length;
      b.char(32).num(i / 4);
      parts.push(' ' + formatNumber(i / 4, 2));
      if (i % 10 === 9) {
        b.replaceAt(at, '\n');
        parts[parts.length - 1] = '\n' + formatNumber(i / 4, 2);
      }
    }
    b.replaceAt(0, '[').replaceAt(b.length - 1, ']'); // the first byte is long flushed
    const want = parts.join('');
    expect(b.toString()).toBe('[' + want.slice(1, -1) + ']');
    expect(b.length).toBe(want.length);
  });

  /** More than 3 MB of numbers, UTF-8 and replaceAt into `b`; returns the text written. */
  function writeLong(b: TextBuffer): string {
    const rand = mulberry32(5);
    const parts: string[] = [];
    let total = 0;
    for (let k = 0; total < 3.5e6; k++) {
      const x = (rand() * 2 - 1) * 10 ** (Math.floor(rand() * 10) - 3);
      let piece = formatNumber(x, 5);
      if (k % 1000 === 7) {
        b.num(x).text(' é→ ');
        piece += ' é→ ';
      } else if (k % 1000 === 500) {
        b.room(16);
        const at = b.length;
        b.char(32).num(x);
        b.replaceAt(at, '\n');
        piece = '\n' + piece;
      } else {
        b.num(x, 32);
        piece += ' ';
      }
      parts.push(piece);
      total += piece.length;
    }
    return parts.join('');
  }

  it('keeps every number, UTF-8 character and replaceAt whole across the large chunks of a long output', () => {
    // More than 3 MB from the default capacity: the buffer grows to its largest size and is
    // turned into text several times, numbers and multi-byte characters falling on the edges.
    const b = new TextBuffer(5);
    const want = writeLong(b);
    const got = b.toString();
    expect(got.length).toBe(want.length);
    expect(got === want).toBe(true); // (not toBe: a diff of 3 MB strings is unreadable)
    expect(b.length).toBe(new TextEncoder().encode(want).length);
    expect(Buffer.from(want, 'utf8').equals(b.toBytes())).toBe(true); // mode text: the string encoded
  });

  it('mode bytes: one buffer grown from 64 bytes to megabytes, the same UTF-8, and the same text back', () => {
    const b = new TextBuffer(5, 64, 'bytes');
    const want = writeLong(b);
    const bytes = b.toBytes();
    expect(bytes.length).toBe(b.length);
    expect(Buffer.from(want, 'utf8').equals(bytes)).toBe(true);
    expect(bytes.buffer.byteLength).toBeLessThanOrEqual(2 * bytes.length); // grown by doubling: a view
    expect(b.toString() === want).toBe(true);
    // replaceAt reaches the first byte however long the text (nothing was turned into text)
    const c = new TextBuffer(2, 64, 'bytes').ascii('x').ascii(' '.repeat(5000)).replaceAt(0, '[[');
    expect(c.toString()).toBe('[[' + ' '.repeat(5000));
    expect(() => c.replaceAt(5002, 'y')).toThrow(/outside the text/);
  });

  it('mode bytes: a result filling less than half its buffer is an exact copy; an empty one is empty', () => {
    const big = new TextBuffer(3, 1 << 16, 'bytes').ascii('M0 0').num(1.5);
    const bytes = big.toBytes();
    expect(new TextDecoder().decode(bytes)).toBe('M0 01.5');
    expect(bytes.buffer.byteLength).toBe(bytes.length);
    const full = new TextBuffer(0, 64, 'bytes').ascii('a'.repeat(40)).toBytes();
    expect(full.length).toBe(40);
    expect(full.buffer.byteLength).toBe(64); // a view: no copy
    expect(new TextBuffer(5, 100, 'bytes').toBytes().length).toBe(0);
    expect(new TextBuffer(5).toBytes().length).toBe(0);
  });

  /** A sink keeping copies of its chunks (a chunk is lent, valid only during the call). */
  function recorder() {
    const chunks: Buffer[] = [];
    return { chunks, sink: (c: Uint8Array) => void chunks.push(Buffer.from(c)) };
  }

  it('streaming: full chunks of STREAM_CHUNK bytes to the sink, each whole UTF-8, together the text', () => {
    const rand = mulberry32(9);
    const r = recorder();
    const b = new TextBuffer(3, 0, r.sink);
    const CHARS = ['a', 'é', '€', '𝛼', ' ']; // 1, 2, 3 and 4 bytes of UTF-8
    const parts: string[] = [];
    for (let k = 0; k < 60000; k++) {
      const kind = Math.floor(rand() * 4);
      if (kind === 0) {
        const x = (rand() - 0.5) * 1000;
        b.num(x, 32);
        parts.push(formatNumber(x, 3) + ' ');
      } else if (kind === 1) {
        b.char(59);
        parts.push(';');
      } else {
        // text of random length and width, so chunk ends fall at every place of every character
        const s = Array.from({ length: 1 + Math.floor(rand() * 9) }, () => CHARS[Math.floor(rand() * 5)]).join('');
        if (/^[a ]*$/.test(s) && kind === 2) b.ascii(s);
        else b.text(s);
        parts.push(s);
      }
    }
    const want = parts.join('');
    expect(b.length).toBe(Buffer.byteLength(want));
    b.end();
    const strict = new TextDecoder('utf-8', { fatal: true });
    expect(r.chunks.length).toBeGreaterThan(5);
    for (const c of r.chunks.slice(0, -1)) {
      expect(c.length).toBeLessThanOrEqual(STREAM_CHUNK);
      expect(c.length).toBeGreaterThan(STREAM_CHUNK - 48); // full but for less than one write
    }
    for (const c of r.chunks) expect(() => strict.decode(c)).not.toThrow();
    expect(Buffer.concat(r.chunks).toString('utf8')).toBe(want);
  });

  it('streaming: a string longer than the buffer goes out in pieces, never cutting a surrogate pair', () => {
    for (const [s, how] of [
      ['𝛼'.repeat(50000) + 'z', 'text'],
      ['x' + '𝛼'.repeat(50000), 'text'],
      ['€'.repeat(70000), 'text'],
      ['q'.repeat(200000), 'ascii'],
    ] as const) {
      const r = recorder();
      const b = new TextBuffer(5, 0, r.sink).char(40);
      if (how === 'text') b.text(s);
      else b.ascii(s);
      b.char(41).end();
      expect(r.chunks.length).toBeGreaterThan(1);
      for (const c of r.chunks) expect(c.length).toBeLessThanOrEqual(STREAM_CHUNK);
      for (const c of r.chunks) expect(c.toString('utf8')).not.toContain('\uFFFD'); // no lone surrogate encoded
      expect(Buffer.concat(r.chunks).toString('utf8')).toBe(`(${s})`);
    }
  });

  it('streaming: what went to the sink cannot be replaced, read back, or written after end()', () => {
    const r = recorder();
    const b = new TextBuffer(2, 0, r.sink).ascii('a b');
    b.replaceAt(1, '_'); // still in the buffer
    b.ascii('c'.repeat(STREAM_CHUNK)); // hands 'a_b' over
    expect(() => b.replaceAt(1, 'x')).toThrow(/position 1 was handed to the sink already/);
    expect(() => b.toString()).toThrow(TypeError);
    expect(() => b.toBytes()).toThrow(/streaming buffer/);
    b.end();
    expect(() => b.num(1)).toThrow(/written after end/);
    expect(() => b.ascii('x'.repeat(STREAM_CHUNK + 1))).toThrow(/written after end/);
    expect(Buffer.concat(r.chunks).toString()).toBe('a_b' + 'c'.repeat(STREAM_CHUNK));
    // nothing written: the sink is never called
    const quiet = recorder();
    new TextBuffer(2, 0, quiet.sink).end();
    expect(quiet.chunks).toEqual([]);
  });
});
