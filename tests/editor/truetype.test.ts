/**
 * The TrueType reader of scripts/truetype.ts: on the katex package's fonts (format 4 maps) and
 * on small fonts built here (format 12, format 4 through its glyph array, a composite glyph, a
 * glyph index past the font's glyphs), and the errors for what is not a TrueType font.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { readTrueType } from '../../scripts/truetype.js';

const fonts = join(dirname(createRequire(import.meta.url).resolve('katex/package.json')), 'dist/fonts');

/** Big-endian bytes of 16- and 32-bit numbers (`[n, 2]` a 16-bit, `[n, 4]` a 32-bit one). */
function bytes(...fields: [number, 2 | 4][]): number[] {
  const out: number[] = [];
  for (const [n, size] of fields)
    for (let i = size - 1; i >= 0; i--) out.push(Math.floor((n < 0 ? n + 2 ** (8 * size) : n) / 256 ** i) % 256);
  return out;
}

/** A format 12 subtable of `groups` [first, last, glyph of first]. */
function format12(groups: [number, number, number][]): number[] {
  return [
    ...bytes([12, 2], [0, 2], [16 + 12 * groups.length, 4], [0, 4], [groups.length, 4]),
    ...groups.flatMap(([a, b, g]) => bytes([a, 4], [b, 4], [g, 4])),
  ];
}

/** A format 4 subtable of `segs` [start, end, delta, range offset] and the glyph array after them (the 0xFFFF segment added). */
function format4(segs: [number, number, number, number][], glyphs: number[] = []): number[] {
  const all = [...segs, [0xffff, 0xffff, 1, 0] as [number, number, number, number]];
  const n = all.length;
  return [
    ...bytes([4, 2], [16 + 8 * n + 2 * glyphs.length, 2], [0, 2], [2 * n, 2], [0, 2], [0, 2], [0, 2]),
    ...all.flatMap(([, end]) => bytes([end, 2])),
    ...bytes([0, 2]),
    ...all.flatMap(([start]) => bytes([start, 2])),
    ...all.flatMap(([, , delta]) => bytes([delta & 0xffff, 2])),
    ...all.flatMap(([, , , offset]) => bytes([offset, 2])),
    ...glyphs.flatMap((g) => bytes([g, 2])),
  ];
}

/**
 * A font of three glyphs, 2048 units to the em: 0 empty (advance 500), 1 a simple glyph
 * (advance 1200, box 10 -20 1100 1500), 2 a composite (the last long metric's advance, 1200),
 * with the cmap subtables `subtables` ([platform, encoding, bytes]).
 */
function font(subtables: [number, number, number[]][]): Uint8Array {
  const head = new Array<number>(54).fill(0);
  head.splice(18, 2, ...bytes([2048, 2]));
  const cmapHeader = 4 + 8 * subtables.length;
  let at = cmapHeader;
  const records: number[] = [];
  for (const [p, e, b] of subtables) {
    records.push(...bytes([p, 2], [e, 2], [at, 4]));
    at += b.length;
  }
  const tables: [string, number[]][] = [
    ['head', head],
    ['maxp', bytes([0x5000, 4], [3, 2])],
    ['hhea', [...new Array<number>(34).fill(0), ...bytes([2, 2])]],
    ['hmtx', bytes([500, 2], [0, 2], [1200, 2], [10, 2], [0, 2])],
    ['loca', bytes([0, 2], [0, 2], [5, 2], [10, 2])],
    ['glyf', bytes([1, 2], [10, 2], [-20, 2], [1100, 2], [1500, 2], [-1, 2], [0, 2], [0, 2], [900, 2], [700, 2])],
    ['cmap', [...bytes([0, 2], [subtables.length, 2]), ...records, ...subtables.flatMap(([, , b]) => b)]],
  ];
  const out = [...bytes([0x00010000, 4], [tables.length, 2], [0, 2], [0, 2], [0, 2])];
  let offset = 12 + 16 * tables.length;
  const body: number[] = [];
  for (const [tag, data] of tables) {
    out.push(...[...tag].map((c) => c.charCodeAt(0)), ...bytes([0, 4], [offset, 4], [data.length, 4]));
    body.push(...data);
    offset += data.length;
  }
  return new Uint8Array([...out, ...body]);
}

describe('the TrueType reader', () => {
  it("reads katex's roman face: units, a format 4 lookup, advances and boxes", () => {
    const f = readTrueType(readFileSync(join(fonts, 'KaTeX_Main-Regular.ttf')));
    expect(f.unitsPerEm).toBe(1000);
    const a = f.glyphIndex(0x41);
    expect(a).toBeGreaterThan(0);
    expect(f.advance(a)).toBe(750);
    expect(f.box(a)).toEqual({ xMin: 32, yMin: 0, xMax: 717, yMax: 716 });
    // the space has an advance and no outline
    const space = f.glyphIndex(0x20);
    expect(space).toBeGreaterThan(0);
    expect(f.box(space)).toBeNull();
    // KaTeX_Main has no accented letters (KaTeX builds them) and no CJK: the missing glyph
    expect(f.glyphIndex(0xe9)).toBe(0);
    expect(f.glyphIndex(0x4e00)).toBe(0);
    expect(f.glyphIndex(0x1d465)).toBe(0);
  });

  it('a format 12 map, preferred to format 4; a glyph index past the font is missing', () => {
    const f = readTrueType(
      font([
        [3, 1, format4([[0x41, 0x41, 2 - 0x41, 0]])],
        [
          3,
          10,
          format12([
            [0x41, 0x41, 1],
            [0x1d465, 0x1d466, 2],
          ]),
        ],
      ]),
    );
    expect(f.unitsPerEm).toBe(2048);
    expect(f.numGlyphs).toBe(3);
    expect(f.glyphIndex(0x41)).toBe(1);
    expect(f.glyphIndex(0x1d465)).toBe(2);
    expect(f.glyphIndex(0x1d466)).toBe(0); // glyph 3 of a font of 3
    expect(f.glyphIndex(0x42)).toBe(0);
    expect(f.glyphIndex(0x1d464)).toBe(0);
    expect(f.advance(0)).toBe(500);
    expect(f.advance(1)).toBe(1200);
    expect(f.advance(2)).toBe(1200); // past the long metrics: the last one's advance
    expect(f.box(0)).toBeNull();
    expect(f.box(1)).toEqual({ xMin: 10, yMin: -20, xMax: 1100, yMax: 1500 });
    expect(f.composite(1)).toBe(false);
    expect(f.composite(2)).toBe(true);
    expect(f.box(2)).toEqual({ xMin: 0, yMin: 0, xMax: 900, yMax: 700 });
    expect(() => f.advance(3)).toThrow('no glyph 3: the font has 3');
  });

  it('a format 4 map alone: delta segments and a glyph array (0 there: missing)', () => {
    const f = readTrueType(
      font([
        [
          0,
          3,
          format4(
            [
              [0x30, 0x31, 1 - 0x30, 0],
              [0x61, 0x62, 0, 4],
            ],
            [2, 0],
          ),
        ],
      ]),
    );
    expect([0x30, 0x31, 0x32, 0x61, 0x62, 0x63, 0x1d465].map((c) => f.glyphIndex(c))).toEqual([1, 2, 0, 2, 0, 0, 0]);
  });

  it('says what is wrong with a file that is not a TrueType font with a Unicode map', () => {
    expect(() => readTrueType(readFileSync(join(fonts, 'KaTeX_Main-Regular.woff2')))).toThrow(
      'not a TrueType font: sfnt version 0x774f4632',
    );
    expect(() => readTrueType(new Uint8Array(4))).toThrow('not a TrueType font: shorter than its header');
    expect(() => readTrueType(font([[1, 0, format4([])]]))).toThrow(
      'the font has no Unicode character map of format 4 or 12',
    );
    const cut = font([[3, 1, format4([])]]).subarray(0, 200);
    expect(() => readTrueType(cut)).toThrow(/table runs past the end of the file/);
  });
});
