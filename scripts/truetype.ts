/**
 * A small TrueType reader: what the label metrics need of a font file, no more. The units per
 * em (`head`), the character map (`cmap` subtables of format 4, the Basic Multilingual Plane,
 * and 12, all of Unicode), the advances (`hhea`, `hmtx`) and each glyph's bounding box as its
 * `glyf` header gives it (for a composite glyph the header's box is that of its parts placed).
 * Multi-byte numbers in TrueType are big-endian; DataView reads them so by default.
 */

/** A glyph's ink box in font units: x to the right of the origin, y up from the baseline. */
export interface GlyphBox {
  xMin: number;
  yMin: number;
  xMax: number;
  yMax: number;
}

export interface TrueTypeFont {
  unitsPerEm: number;
  numGlyphs: number;
  /** The glyph index of code point `cp`, 0 (the missing glyph) when the cmap has none. */
  glyphIndex(cp: number): number;
  /** The advance width of glyph `gid`, font units. */
  advance(gid: number): number;
  /** The header box of glyph `gid`, null for a glyph without outlines (a space). */
  box(gid: number): GlyphBox | null;
  /** Whether glyph `gid` is made of other glyphs (a negative contour count). */
  composite(gid: number): boolean;
}

/** Reads `bytes`, a TrueType font (sfnt version 0x00010000 or 'true'); throws with the reason when it is not one. */
export function readTrueType(bytes: Uint8Array): TrueTypeFont {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.byteLength < 12) throw new Error('not a TrueType font: shorter than its header');
  const version = view.getUint32(0);
  if (version !== 0x00010000 && version !== 0x74727565)
    throw new Error(`not a TrueType font: sfnt version 0x${version.toString(16)}`);
  const tables = new Map<string, { offset: number; length: number }>();
  const numTables = view.getUint16(4);
  for (let i = 0; i < numTables; i++) {
    const at = 12 + 16 * i;
    const tag = String.fromCharCode(...bytes.subarray(at, at + 4));
    tables.set(tag, { offset: view.getUint32(at + 8), length: view.getUint32(at + 12) });
  }
  const table = (tag: string): number => {
    const t = tables.get(tag);
    if (!t) throw new Error(`not a TrueType font with outlines: no '${tag}' table`);
    if (t.offset + t.length > bytes.byteLength) throw new Error(`the '${tag}' table runs past the end of the file`);
    return t.offset;
  };
  const head = table('head');
  const unitsPerEm = view.getUint16(head + 18);
  const longLoca = view.getInt16(head + 50) === 1;
  const numGlyphs = view.getUint16(table('maxp') + 4);
  const numberOfHMetrics = view.getUint16(table('hhea') + 34);
  const hmtx = table('hmtx');
  const loca = table('loca');
  const glyf = table('glyf');
  const lookup = cmapLookup(view, table('cmap'));
  const locaAt = (gid: number) => (longLoca ? view.getUint32(loca + 4 * gid) : 2 * view.getUint16(loca + 2 * gid));
  const check = (gid: number) => {
    if (!(gid >= 0 && gid < numGlyphs)) throw new Error(`no glyph ${gid}: the font has ${numGlyphs}`);
  };
  return {
    unitsPerEm,
    numGlyphs,
    glyphIndex: (cp) => {
      const g = lookup(cp);
      return g < numGlyphs ? g : 0;
    },
    advance: (gid) => {
      check(gid);
      // glyphs past the last long metric share its advance
      return view.getUint16(hmtx + 4 * Math.min(gid, numberOfHMetrics - 1));
    },
    box: (gid) => {
      check(gid);
      const at = locaAt(gid);
      if (locaAt(gid + 1) === at) return null;
      const g = glyf + at;
      return {
        xMin: view.getInt16(g + 2),
        yMin: view.getInt16(g + 4),
        xMax: view.getInt16(g + 6),
        yMax: view.getInt16(g + 8),
      };
    },
    composite: (gid) => {
      check(gid);
      const at = locaAt(gid);
      return locaAt(gid + 1) !== at && view.getInt16(glyf + at) < 0;
    },
  };
}

/**
 * The code point to glyph lookup of the best Unicode subtable: format 12 (Windows UCS-4 or
 * Unicode full repertoire) before format 4 (Windows BMP or Unicode BMP).
 */
function cmapLookup(view: DataView, cmap: number): (cp: number) => number {
  const n = view.getUint16(cmap + 2);
  let best: { rank: number; at: number } | null = null;
  for (let i = 0; i < n; i++) {
    const platform = view.getUint16(cmap + 4 + 8 * i),
      encoding = view.getUint16(cmap + 6 + 8 * i);
    const at = cmap + view.getUint32(cmap + 8 + 8 * i);
    const format = view.getUint16(at);
    const unicode = platform === 0 || (platform === 3 && (encoding === 1 || encoding === 10));
    const rank = !unicode ? 0 : format === 12 ? 2 : format === 4 ? 1 : 0;
    if (rank > 0 && (!best || rank > best.rank)) best = { rank, at };
  }
  if (!best) throw new Error('the font has no Unicode character map of format 4 or 12');
  return best.rank === 2 ? format12(view, best.at) : format4(view, best.at);
}

/** Format 12: groups of consecutive code points mapped to consecutive glyphs, sorted. */
function format12(view: DataView, at: number): (cp: number) => number {
  const groups = view.getUint32(at + 12);
  return (cp) => {
    let lo = 0,
      hi = groups - 1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      const g = at + 16 + 12 * mid;
      if (cp < view.getUint32(g)) hi = mid - 1;
      else if (cp > view.getUint32(g + 4)) lo = mid + 1;
      else return view.getUint32(g + 8) + cp - view.getUint32(g);
    }
    return 0;
  };
}

/**
 * Format 4: segments of the BMP, each [start, end] with a delta added to the code point
 * (modulo 65536), or, when its range offset is not 0, an index into the glyph array that
 * follows the offsets (the offset counted from the offset's own place).
 */
function format4(view: DataView, at: number): (cp: number) => number {
  const segs = view.getUint16(at + 6) / 2;
  const ends = at + 14,
    starts = ends + 2 * segs + 2,
    deltas = starts + 2 * segs,
    offsets = deltas + 2 * segs;
  return (cp) => {
    if (cp > 0xffff) return 0;
    for (let i = 0; i < segs; i++) {
      if (view.getUint16(ends + 2 * i) < cp) continue;
      const start = view.getUint16(starts + 2 * i);
      if (cp < start) return 0;
      const delta = view.getUint16(deltas + 2 * i),
        offset = view.getUint16(offsets + 2 * i);
      if (offset === 0) return (cp + delta) & 0xffff;
      const g = view.getUint16(offsets + 2 * i + offset + 2 * (cp - start));
      return g === 0 ? 0 : (g + delta) & 0xffff;
    }
    return 0;
  };
}
