/**
 * `parse(bytes)`: a file's bytes read as TeX reads them: valid UTF-8 as UTF-8, anything else
 * as Latin-1 (with a warning at the first byte that is not UTF-8), or as the document declares
 * (`\usepackage[latin1]{inputenc}`, `\inputencoding`); `encodeTex` writes the text back in the
 * same encoding byte for byte. And a negative `\PSunit`, which TeX draws turned about the
 * corner: a warning, the pictures read with its absolute value.
 */
import { describe, expect, it } from 'vitest';
import { encodeTex, parse, write } from '../../src/tex/index.js';
import type { LabelItem } from '../../src/figure/types.js';

const latin1 = (s: string): Uint8Array => Uint8Array.from(s, (c) => c.charCodeAt(0));
const utf8 = (s: string): Uint8Array => new TextEncoder().encode(s);
const labels = (r: ReturnType<typeof parse>): string[] =>
  r.figures.flatMap((f) => f.items.filter((i): i is LabelItem => i.type === 'label').map((i) => i.text));
const warnings = (r: ReturnType<typeof parse>): string[] =>
  r.diagnostics.filter((d) => d.severity === 'warning').map((d) => d.message);
const errors = (r: ReturnType<typeof parse>) => r.diagnostics.filter((d) => d.severity === 'error');

const DOC = (head: string) =>
  `${head}\n% Kurven gennem søjlerne\n\\PSpicture{4cm}{2cm}\\RTX{Bølge æøå}{1 1}\\spline{0 0 1 1 2 0}\\endPSpicture\n`;

describe('parse(bytes)', () => {
  it('valid UTF-8 is read as UTF-8, silently', () => {
    const r = parse(utf8(DOC('\\documentclass{article}')));
    expect(r.encoding).toBe('utf8');
    expect(r.diagnostics).toEqual([]);
    expect(labels(r)).toEqual(['Bølge æøå']);
  });

  it('bytes that are not UTF-8 are read as Latin-1, with a warning at the first such byte', () => {
    const src = DOC('\\documentclass{article}');
    const r = parse(latin1(src));
    expect(r.encoding).toBe('latin1');
    expect(labels(r)).toEqual(['Bølge æøå']);
    expect(errors(r)).toEqual([]);
    expect(r.diagnostics).toEqual([
      expect.objectContaining({
        severity: 'warning',
        line: 2,
        column: 18,
        message: expect.stringMatching(
          /^the input is not valid UTF-8 \(byte 0xF8\): it is read as Latin-1 \(ISO 8859-1\); declare it with \\usepackage\[latin1\]\{inputenc\}, or choose with --encoding$/,
        ),
      }),
    ]);
    expect(r.diagnostics[0].offset).toBe(src.indexOf('ø'));
  });

  it('a Latin-1 file that declares it is read silently; the writer writes it back byte for byte', () => {
    const src = DOC('\\documentclass{article}\\usepackage[latin1]{inputenc}');
    const bytes = latin1(src);
    const r = parse(bytes);
    expect(r.encoding).toBe('latin1');
    expect(r.diagnostics).toEqual([]);
    const tex = encodeTex(write(r.figures[0]), r.encoding);
    expect(Array.from(tex)).toContain(0xf8);
    expect(Buffer.from(tex).includes(Buffer.from([0xc3, 0xb8]))).toBe(false);
    expect(labels(parse(tex))).toEqual(['Bølge æøå']);
    // the whole text written back is the file again
    expect(Buffer.from(encodeTex(new TextDecoder('latin1').decode(bytes), 'latin1')).equals(Buffer.from(bytes))).toBe(
      true,
    );
  });

  it('a declaration wins over bytes that would also be valid UTF-8, and says so', () => {
    // "Ã¸" in Latin-1 is the two bytes of UTF-8 "ø": declared latin1, they are two characters
    const src =
      '\\usepackage[T1]{fontenc}\\usepackage[latin1]{inputenc}\n\\PSpicture{1cm}{1cm}\\TX{Ã¸}{0 0}\\endPSpicture';
    const r = parse(latin1(src));
    expect(r.encoding).toBe('latin1');
    expect(labels(r)).toEqual(['Ã¸']);
    expect(warnings(r)).toEqual([
      'read as Latin-1, as \\usepackage[latin1]{inputenc} declares (the bytes would also be valid UTF-8)',
    ]);
    for (const decl of [
      '\\inputencoding{latin1}',
      '\\usepackage[utf8,latin9]{inputenc}',
      '\\usepackage[ansinew]{inputenc}',
    ])
      expect(parse(latin1(`${decl}\n\\PSpicture{1cm}{1cm}\\TX{Ã¸}{0 0}\\endPSpicture`)).encoding).toBe('latin1');
  });

  it('a declaration of UTF-8, or one in a comment, does not make the bytes Latin-1', () => {
    const decl = parse(utf8('\\usepackage[utf8]{inputenc}\n\\PSpicture{1cm}{1cm}\\TX{ø}{0 0}\\endPSpicture'));
    expect([decl.encoding, labels(decl), decl.diagnostics]).toEqual(['utf8', ['ø'], []]);
    const commented = parse(utf8('% \\usepackage[latin1]{inputenc}\n\\PSpicture{1cm}{1cm}\\TX{ø}{0 0}\\endPSpicture'));
    expect([commented.encoding, labels(commented)]).toEqual(['utf8', ['ø']]);
    // declared UTF-8 but not UTF-8: Latin-1, and the warning names the declaration
    const wrong = parse(latin1('\\usepackage[utf8]{inputenc}\n\\PSpicture{1cm}{1cm}\\TX{ø}{0 0}\\endPSpicture'));
    expect(wrong.encoding).toBe('latin1');
    expect(warnings(wrong)[0]).toMatch(/not valid UTF-8 \(byte 0xF8\), though the document declares utf8/);
  });

  it('mixed: UTF-8 sequences and Latin-1 bytes in one file are read as Latin-1, every byte kept', () => {
    // a file edited by two editors: "ø" as UTF-8 in the text, "æ" as Latin-1 in the label
    const bytes = Uint8Array.from([
      ...utf8('S\u00f8jle\n\\PSpicture{1cm}{1cm}\\TX{'),
      0xe6,
      ...utf8('ble}{0 0}\\endPSpicture\n'),
    ]);
    const r = parse(bytes);
    expect(r.encoding).toBe('latin1');
    expect(labels(r)).toEqual(['æble']);
    expect(r.diagnostics).toHaveLength(1);
    expect(r.diagnostics[0]).toMatchObject({ severity: 'warning', line: 2, column: 25 });
    expect(r.diagnostics[0].message).toMatch(/byte 0xE6/);
    // read back as Latin-1, the text is the bytes, so writing it again changes none of them
    const text = new TextDecoder('latin1').decode(bytes);
    expect(Buffer.from(encodeTex(text, 'latin1')).equals(Buffer.from(bytes))).toBe(true);
    expect(text).not.toContain('\uFFFD');
  });

  it('the encoding option chooses; a forced UTF-8 that is not falls back to Latin-1 with a warning', () => {
    const bytes = utf8('\\PSpicture{1cm}{1cm}\\TX{ø}{0 0}\\endPSpicture');
    const forced = parse(bytes, { encoding: 'latin1' });
    expect([forced.encoding, labels(forced), forced.diagnostics]).toEqual(['latin1', ['Ã¸'], []]);
    const bad = parse(latin1('\\PSpicture{1cm}{1cm}\\TX{ø}{0 0}\\endPSpicture'), { encoding: 'utf8' });
    expect(bad.encoding).toBe('latin1');
    expect(labels(bad)).toEqual(['ø']);
    expect(warnings(bad)).toEqual(['the input is not valid UTF-8 (byte 0xF8 at offset 24); it is read as Latin-1']);
  });

  it('a byte-order mark is UTF-8 and no character of the first line', () => {
    const r = parse(Uint8Array.from([0xef, 0xbb, 0xbf, ...utf8('\\PSpicture{1cm}{1cm}\\PSline{0 0 x}\\endPSpicture')]));
    expect(r.encoding).toBe('utf8');
    expect(errors(r)[0]).toMatchObject({ line: 1, column: 33 });
    // as in a string that holds the mark
    expect(errors(parse('\uFEFF\\PSpicture{1cm}{1cm}\\PSline{0 0 x}\\endPSpicture'))[0]).toMatchObject({
      line: 1,
      column: 33,
    });
  });

  it('U+FFFD in a string (a file decoded wrongly before) is an error, and no writer gets it', () => {
    const r = parse('\\PSpicture{1cm}{1cm}\\TX{B\uFFFDlge}{0 0}\\PSline{0 0 1 1}\\endPSpicture');
    expect(errors(r).map((d) => d.message)).toEqual([
      expect.stringMatching(/^\\TX: the TeX material holds U\+FFFD, the mark of a character lost/),
    ]);
    expect(r.figures[0].items.map((i) => i.type)).toEqual(['polyline']);
  });

  it('encodeTex names the first character Latin-1 cannot hold', () => {
    expect(() => encodeTex('x \u2212 y', 'latin1')).toThrow(
      new RangeError('encodeTex: \u2212 (U+2212) cannot be written in Latin-1'),
    );
    expect(Array.from(encodeTex('ø', 'utf8'))).toEqual([0xc3, 0xb8]);
  });

  it('anything else is a TypeError', () => {
    expect(() => parse(42 as unknown as string)).toThrow(
      new TypeError('parse: source must be a string or a Uint8Array, got number'),
    );
  });
});

describe('a negative \\PSunit', () => {
  it('is a warning saying what TeX does; the pictures are read with its absolute value', () => {
    const r = parse('\\PSunit=-1cm\n\\PSpicture{3\\PSunit}{2\\PSunit}\\PSline{0 0 1 1}\\endPSpicture');
    expect(errors(r)).toEqual([]);
    expect(r.diagnostics).toEqual([
      expect.objectContaining({
        severity: 'warning',
        line: 1,
        column: 1,
        message:
          '\\PSunit=-1cm is negative: TeX turns the pictures by 180 degrees about their lower-left corner (a scale by -1cm), outside their boxes, which it makes empty; they are read here with \\PSunit=1cm',
      }),
    ]);
    expect(r.figures[0].unit).toEqual({ value: 1, unit: 'cm' });
    expect(r.figures[0].width).toEqual({ value: 3, unit: 'PSunit' });
  });

  it('zero is an error and the unit stays; a negative one inside a picture is ignored there', () => {
    const zero = parse('\\PSunit=0pt \\PSpicture{1\\PSunit}{1\\PSunit}\\endPSpicture');
    expect(errors(zero).map((d) => d.message)).toEqual([
      "\\PSunit must be positive (it is the picture's scale), got 0pt; the unit stays 1bp",
    ]);
    expect(zero.figures[0].unit).toEqual({ value: 1, unit: 'bp' });
    const inside = parse('\\PSpicture{1cm}{1cm}\\PSunit=-2cm \\endPSpicture');
    expect(inside.figures[0].unit).toEqual({ value: 1, unit: 'bp' });
    expect(inside.diagnostics.map((d) => d.severity)).toEqual(['error']);
  });
});
