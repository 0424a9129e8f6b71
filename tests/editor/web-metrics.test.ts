/**
 * The web font's metrics table: the committed data is what scripts/web-font-metrics.ts derives
 * from the installed katex fonts, and the metrics answer from it by canvasGlyph()'s font stack,
 * measuring with the canvas what no KaTeX face of the stack draws.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { dataFile, deriveMetrics, OUT, readWebFonts } from '../../scripts/web-font-metrics.js';
import { builtinMetrics, type FaceId } from '../../src/figure/label-layout/metrics.js';
import { canvasMetrics, type TextMeasurer } from '../../src/editor/view/canvas-metrics.js';
import { canvasGlyph } from '../../src/editor/view/label-faces.js';
import { webFontMetrics, webInk } from '../../src/editor/view/web-metrics.js';

/** A measurer that records what it is asked and answers `answer(text, font)` (px at the font's size). */
function recorder(answer: (text: string, font: string) => number[] | null) {
  const asked: string[] = [];
  const m: TextMeasurer = {
    font: '',
    measureText(text) {
      asked.push(`${m.font}|${text}`);
      const a = answer(text, m.font) ?? [0, 0, 0, 0, 0];
      return {
        width: a[0],
        actualBoundingBoxLeft: -a[1],
        actualBoundingBoxDescent: -a[2],
        actualBoundingBoxRight: a[3],
        actualBoundingBoxAscent: a[4],
      };
    },
  };
  return { m, asked };
}

describe('the web font metrics table', () => {
  it('the committed data is what the script derives from the installed katex fonts', async () => {
    const committed = readFileSync(OUT, 'utf8');
    const derived = await dataFile();
    expect(
      committed === derived,
      'src/editor/view/web-font-metrics-data.ts differs from the installed katex fonts: run `npx tsx scripts/web-font-metrics.ts`',
    ).toBe(true);
  });

  it('holds a glyph only where the canvas draws it from a KaTeX face, from the first of its stack with the character', () => {
    const fonts = readWebFonts();
    const table = deriveMetrics(fonts);
    // the math italic x is KaTeX_Math's x; 𝔸 is KaTeX_AMS's A; ≤ is in KaTeX_Main, ≰ only in KaTeX_AMS
    const math = fonts.get('Math-Italic')!;
    const x = math.glyphIndex(0x78);
    expect(table.get('Math-Italic')!.get('x')).toEqual([
      math.advance(x),
      math.box(x)!.xMin,
      math.box(x)!.yMin,
      math.box(x)!.xMax,
      math.box(x)!.yMax,
    ]);
    expect(canvasGlyph('math', '𝔸').web).toEqual(['AMS-Regular']);
    expect(table.get('AMS-Regular')!.has('A')).toBe(true);
    expect(canvasGlyph('math', '≤').web).toEqual(['Main-Regular', 'AMS-Regular']);
    expect(table.get('Main-Regular')!.has('≤')).toBe(true);
    expect(table.get('AMS-Regular')!.has('≤')).toBe(false);
    expect(fonts.get('Main-Regular')!.glyphIndex(0x2270)).toBe(0);
    expect(table.get('AMS-Regular')!.has('≰')).toBe(true);
    // the script and double-struck capitals of Letterlike Symbols: KaTeX's calligraphic and AMS capitals
    expect(canvasGlyph('math', 'ℝ')).toMatchObject({ text: 'R', web: ['AMS-Regular'] });
    expect(canvasGlyph('math', 'ℒ')).toMatchObject({ text: 'L', web: ['Caligraphic-Regular'] });
    expect(table.get('AMS-Regular')!.get('R')).toBeDefined();
    expect(table.get('Caligraphic-Regular')!.get('L')).toBeDefined();
    // no KaTeX face has é: the system stack draws it, so the table has none
    for (const glyphs of table.values()) expect(glyphs.has('é')).toBe(false);
    // every character the table holds, each file's own: the cmap has it
    for (const [file, glyphs] of table)
      for (const ch of glyphs.keys())
        expect(fonts.get(file)!.glyphIndex(ch.codePointAt(0)!), `${file} ${ch}`).not.toBe(0);
  });

  it('answers from the table without the canvas; measures what no KaTeX face of the stack has, and small caps', () => {
    const { m, asked } = recorder(() => [60, 2, -1, 55, 43]);
    const web = webFontMetrics(m);
    const a = web.glyph('rm', 'A')!;
    expect(a).toEqual({ width: 0.75, left: 0.032, bottom: 0, right: 0.717, top: 0.716, italic: 0 });
    expect(web.glyph('math', '𝑥')!.width).toBe(0.572);
    expect(web.glyph('math', '𝑥')!.italic).toBe(builtinMetrics.glyph('math', '𝑥')!.italic);
    expect(web.glyph('math', '≰')!.width).toBe(webInk(canvasGlyph('math', '≰'))!.width);
    expect(asked).toEqual([]);
    // é (no KaTeX face), a small-caps a (synthesised), the math ≠ (neither KaTeX_Main nor KaTeX_AMS has it),
    // the italic capital alpha (drawn as itself, past the BMP: no KaTeX face has it)
    for (const [face, ch] of [
      ['rm', 'é'],
      ['sc', 'a'],
      ['math', '≠'],
      ['math', '𝛢'],
    ] as [FaceId, string][])
      expect(web.glyph(face, ch)).toEqual({ width: 0.6, left: 0.02, bottom: -0.01, right: 0.55, top: 0.43, italic: 0 });
    expect(asked.map((a) => a.split('|')[1])).toEqual(['é', 'a', '≠', '𝛢']);
    expect(asked[1]).toMatch(/^normal small-caps normal 100px KaTeX_Main, /);
    // a character the built-in table lacks stays missing; the radical keeps the table's box; nothing more measured
    expect(web.glyph('rm', '\u4e00')).toBeNull();
    expect(web.glyph('math', '√')).toEqual(builtinMetrics.glyph('math', '√'));
    expect(asked).toHaveLength(4);
  });

  it('the \\sl shear and the italic correction as the canvas metrics compute them', () => {
    // a canvas that measures exactly the table's numbers: both metrics must give the same glyphs
    const { m } = recorder((text, font) => {
      const face = font.startsWith('italic normal normal 100px KaTeX_Main') ? 'it' : 'rm';
      const ink = webInk(canvasGlyph(face, text));
      return ink && [ink.width, ink.left, ink.bottom, ink.right, ink.top].map((v) => v * 100);
    });
    const canvas = canvasMetrics(m),
      web = webFontMetrics(m);
    for (const [face, ch] of [
      ['sl', 'f'],
      ['sl', 'g'],
      ['it', 'f'],
      ['it', 'a'],
      ['rm', 'f'],
    ] as [FaceId, string][]) {
      const w = web.glyph(face, ch)!,
        c = canvas.glyph(face, ch)!;
      for (const k of ['width', 'left', 'bottom', 'right', 'top', 'italic'] as const)
        expect(w[k]).toBeCloseTo(c[k], 12);
    }
    // the sheared f of \sl leans right: its ink and italic correction beyond the roman f's
    const f = webInk(canvasGlyph('rm', 'f'))!;
    const sl = web.glyph('sl', 'f')!;
    expect(sl.right).toBeCloseTo(f.right + f.top / 6, 12);
    expect(sl.italic).toBeCloseTo(Math.max(0, sl.right - sl.width), 12);
    expect(web.glyph('rm', 'f')!.italic).toBe(0);
  });
});
