/**
 * The `.woff2` files the editor loads are the same fonts as the `.ttf` files the web font's
 * metrics table is derived from: for each face of WEB_FACES, the WOFF2 file's tables (Brotli,
 * WOFF2 2.0's table directory) that the table depends on and that WOFF2 stores untransformed
 * (cmap, hhea, hmtx, maxp) are byte for byte the TrueType file's, and head's units per em and
 * font revision agree. (glyf and loca are stored transformed; the boxes are checked against
 * what Chromium draws in tests/e2e/labels-web-metrics.test.ts.)
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { brotliDecompressSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { WEB_FACES } from '../../src/editor/view/label-faces.js';

const fonts = join(dirname(createRequire(import.meta.url).resolve('katex/package.json')), 'dist/fonts');

/** WOFF2's known-table indices (of its 63) that katex's fonts use. */
const KNOWN: Record<number, string> = {
  0: 'cmap',
  1: 'head',
  2: 'hhea',
  3: 'hmtx',
  4: 'maxp',
  5: 'name',
  6: 'OS/2',
  7: 'post',
  8: 'cvt ',
  9: 'fpgm',
  10: 'glyf',
  11: 'loca',
  12: 'prep',
  17: 'gasp',
};

/** The tables of a WOFF2 file as stored (transformed ones marked), by tag. */
function woff2Tables(d: Buffer): Map<string, { data: Buffer; transformed: boolean }> {
  const v = new DataView(d.buffer, d.byteOffset, d.byteLength);
  expect(v.getUint32(0)).toBe(0x774f4632); // 'wOF2'
  let at = 48;
  const base128 = () => {
    let r = 0;
    for (let i = 0; i < 5; i++) {
      const x = d[at++];
      r = r * 128 + (x & 127);
      if (!(x & 128)) return r;
    }
    throw new Error('a UIntBase128 longer than 5 bytes');
  };
  const entries: { tag: string; length: number; transformed: boolean }[] = [];
  for (let i = v.getUint16(12); i > 0; i--) {
    const flags = d[at++];
    let tag = KNOWN[flags & 63];
    if ((flags & 63) === 63) {
      tag = d.toString('latin1', at, at + 4);
      at += 4;
    }
    if (!tag) throw new Error(`a WOFF2 known table ${flags & 63} this test does not name`);
    const version = flags >> 6;
    const original = base128();
    // glyf and loca: version 0 is their transform, 3 none; any other table: 0 is none
    const transformed = tag === 'glyf' || tag === 'loca' ? version !== 3 : version !== 0;
    entries.push({ tag, length: transformed ? base128() : original, transformed });
  }
  const stream = brotliDecompressSync(d.subarray(at, at + v.getUint32(20)));
  const out = new Map<string, { data: Buffer; transformed: boolean }>();
  let offset = 0;
  for (const e of entries) {
    out.set(e.tag, { data: stream.subarray(offset, offset + e.length), transformed: e.transformed });
    offset += e.length;
  }
  expect(offset).toBe(stream.length);
  return out;
}

/** The tables of a TrueType file by tag. */
function ttfTables(d: Buffer): Map<string, Buffer> {
  const out = new Map<string, Buffer>();
  for (let i = 0; i < d.readUInt16BE(4); i++) {
    const at = 12 + 16 * i;
    out.set(
      d.toString('latin1', at, at + 4),
      d.subarray(d.readUInt32BE(at + 8), d.readUInt32BE(at + 8) + d.readUInt32BE(at + 12)),
    );
  }
  return out;
}

describe("the web font's woff2 files", () => {
  it.each(WEB_FACES.map((f) => f.file))(
    'KaTeX_%s.woff2 holds the TrueType file’s cmap, hhea, hmtx and maxp',
    (file) => {
      const woff2 = woff2Tables(readFileSync(join(fonts, `KaTeX_${file}.woff2`)));
      const ttf = ttfTables(readFileSync(join(fonts, `KaTeX_${file}.ttf`)));
      for (const tag of ['cmap', 'hhea', 'hmtx', 'maxp']) {
        const w = woff2.get(tag);
        expect(w?.transformed, tag).toBe(false);
        expect(w!.data.equals(ttf.get(tag)!), `${file} ${tag}`).toBe(true);
      }
      const wHead = woff2.get('head')!.data,
        tHead = ttf.get('head')!;
      expect(wHead.readUInt16BE(18)).toBe(tHead.readUInt16BE(18)); // units per em
      expect(wHead.readUInt32BE(4)).toBe(tHead.readUInt32BE(4)); // font revision
    },
  );
});
