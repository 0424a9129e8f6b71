/** Malformed sources: each gives its diagnostic at its position, and none throws. */
import { describe, expect, it } from 'vitest';
import { parse } from '../../src/tex/index.js';
import { MAX_DIAGNOSTICS } from '../../src/tex/diagnostics.js';
import { validateFigure } from '../../src/figure/validate.js';
import { mulberry32 } from './random-figure.js';

interface Case {
  name: string;
  src: string;
  severity: 'error' | 'warning';
  message: RegExp;
  line: number;
  column: number;
  /** Items of the first figure still read. */
  items?: number;
  figures?: number;
}

const P = '\\PSpicture{10pt}{10pt}';
const CASES: Case[] = [
  {
    name: 'an unclosed { in a picture',
    src: `${P}\n{\\PSline{0 0 1 1}\n\\endPSpicture`,
    severity: 'error',
    message: /1 group\(s\) opened in the picture are not closed/,
    line: 3,
    column: 1,
    items: 1,
  },
  {
    name: 'a } closing the group around the picture',
    src: `\\centerline{${P}\n\\PSline{0 0 1 1}}`,
    severity: 'error',
    message: /missing \\endPSpicture before this \}/,
    line: 2,
    column: 17,
    items: 1,
  },
  {
    name: 'an odd coordinate count',
    src: `${P}\n  \\spline{0 0 1 1 2}\n\\endPSpicture`,
    severity: 'error',
    message: /\\spline needs an even number of coordinates.*got 5/,
    line: 2,
    column: 3,
    items: 0,
  },
  {
    name: 'a spline of two points',
    src: `${P}\\cspline{0 0 1 1}\\endPSpicture`,
    severity: 'error',
    message: /\\cspline needs at least 3 points/,
    line: 1,
    column: 23,
    items: 0,
  },
  {
    name: 'a line of one point',
    src: `${P}\\PSline{0 0}\\endPSpicture`,
    severity: 'error',
    message: /\\PSline needs at least 2 points/,
    line: 1,
    column: 23,
  },
  {
    name: 'missing \\endPSpicture',
    src: `Text.\n${P}\\PSline{0 0 1 1}\n`,
    severity: 'error',
    message: /never closed: missing \\endPSpicture/,
    line: 2,
    column: 1,
    items: 1,
  },
  {
    name: 'a coordinate of 40000',
    src: `${P}\n\\PSline{0 0\n  40000 1}\\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'error',
    message: /40000 is beyond the largest coordinate 2\^15 - 1 = 32767/,
    line: 3,
    column: 3,
    items: 1,
  },
  {
    name: 'an unknown command',
    src: `${P}\n\\foo{1 2}\\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'warning',
    message: /unknown command \\foo/,
    line: 2,
    column: 1,
    items: 1,
  },
  {
    name: 'an arrow of length zero',
    src: `${P}\\PSarrow{1 1 1 1}\\endPSpicture`,
    severity: 'error',
    message: /\\PSarrow: the two points must differ/,
    line: 1,
    column: 23,
    items: 0,
  },
  {
    name: '\\llcoords with three numbers',
    src: `${P}\n\\llcoords{1 2 3}\\endPSpicture`,
    severity: 'error',
    message: /\\llcoords needs 2 numbers/,
    line: 2,
    column: 1,
  },
  {
    name: 'a point list running into \\endPSpicture',
    src: `${P}\\spline{0 0 1 1 2 2\n\\endPSpicture`,
    severity: 'error',
    message: /\\spline: missing \} at the end of the point list/,
    line: 2,
    column: 1,
    items: 0,
    figures: 1,
  },
  {
    name: 'a runaway label',
    src: `${P}\\TX{abc\n\\endPSpicture\\PSline{0 0 1 1}`,
    severity: 'error',
    message: /\\TX: runaway TeX material: no \} before \\endPSpicture/,
    line: 1,
    column: 26,
    items: 0,
    figures: 1,
  },
  {
    name: 'a word in a point list',
    src: `${P}\\PSline{0 0 x 1}\\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'error',
    message: /expected a number in the point list, got "x"/,
    line: 1,
    column: 35,
    items: 1,
  },
  {
    name: 'a sign apart from its number',
    src: `${P}\\PSline{0 0 - 1 1 1}\\endPSpicture`,
    severity: 'error',
    message: /expected a number/,
    line: 1,
    column: 35,
  },
  {
    name: 'a bad dimension',
    src: '\\PSpicture{10xx}{10pt}\\endPSpicture',
    severity: 'error',
    message: /\\PSpicture: expected a unit/,
    line: 1,
    column: 14,
  },
  {
    name: 'a missing argument',
    src: '\\PSpicture{10pt}\n\\PSline{0 0 1 1}\\endPSpicture',
    severity: 'error',
    message: /\\PSpicture: expected \{ydimen\}/,
    line: 2,
    column: 1,
  },
  {
    name: 'a bad line width',
    src: `${P}\\setPSlinewidth{abc}\\endPSpicture`,
    severity: 'error',
    message: /\\setPSlinewidth: expected a number/,
    line: 1,
    column: 39,
  },
  {
    name: 'an extra } outside pictures',
    src: 'text } more',
    severity: 'warning',
    message: /unbalanced \}/,
    line: 1,
    column: 6,
    figures: 0,
  },
  {
    name: 'an unknown \\stroke definition',
    src: `${P}\\def\\stroke{\\PS{1 0 0 setrgbcolor stroke}}\\endPSpicture`,
    severity: 'warning',
    message: /not one of the fill and stroke idioms/,
    line: 1,
    column: 23,
  },
  {
    name: 'a \\PSunit of zero',
    src: `\\PSunit=2pt\n  \\PSunit=0pt ${P}\\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'error',
    message: /\\PSunit must be positive.*got 0pt; the unit stays 2pt/,
    line: 2,
    column: 3,
    items: 1,
  },
  {
    name: 'a picture command outside a picture',
    src: '\\spline{0 0 1 1 2 2}',
    severity: 'warning',
    message: /\\spline is a picture command; outside \\PSpicture it is ignored/,
    line: 1,
    column: 1,
    figures: 0,
  },
  {
    name: 'a broken precomputed block',
    src: `${P}\n%pspictures-spline kind=natural parameterization=chordal\n%pspictures-points 0 0 1 1\n\\PS{0 0 moveto}\n\\endPSpicture`,
    severity: 'error',
    message: /block with no %pspictures-end/,
    line: 2,
    column: 1,
    items: 1,
  },
  {
    name: 'stray text in a picture',
    src: `${P}\nhello \\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'warning',
    message: /text "hello" in the picture/,
    line: 2,
    column: 1,
    items: 1,
  },
  {
    name: 'a picture too large for TeX',
    src: '\\PSunit=1cm\n\\PSpicture{600\\PSunit}{2\\PSunit}\\PSline{0 0 1 1}\\endPSpicture',
    severity: 'error',
    message: /\\PSpicture: 600\\PSunit \(with \\PSunit=1cm\) is too large for TeX/,
    line: 2,
    column: 12,
    items: 1,
  },
  {
    name: 'a line width too large for TeX',
    src: `${P}\\setPSlinewidth{20000pt}\\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'error',
    message: /\\setPSlinewidth: 20000pt is too large for TeX/,
    line: 1,
    column: 39,
    items: 1,
  },
  {
    name: 'a \\PSunit too large for TeX',
    src: '\\PSunit=16384pt \\PSpicture{6pt}{2pt}\\endPSpicture',
    severity: 'error',
    message: /\\PSunit: 16384pt is too large for TeX/,
    line: 1,
    column: 9,
    figures: 1,
  },
  {
    name: 'a dash of length zero (PostScript rangecheck)',
    src: `${P}\\setdash{0pt}\\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'error',
    message: /\\setdash: the dash length must be positive, got 0pt/,
    line: 1,
    column: 23,
    items: 1,
  },
  {
    name: 'a negative dash length',
    src: `${P}\n\\setdash{-2\\PSlinewidth}\\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'error',
    message: /\\setdash: the dash length must be positive, got -1pt/,
    line: 2,
    column: 1,
    items: 1,
  },
  {
    name: 'a minus sign pasted from a PDF (U+2212)',
    src: `${P}\\PSline{0 0 1 \u22122}\\endPSpicture`,
    severity: 'error',
    message:
      /expected a number in the point list, got "\u22122": \u2212 is U\+2212 MINUS SIGN; write - \(the hyphen-minus\)$/,
    line: 1,
    column: 37,
  },
  {
    name: 'a non-breaking space in a point list',
    src: `${P}\\PSline{0 0 1\u00a01}\\endPSpicture`,
    severity: 'error',
    message: /got "1\u00a01": U\+00A0 is a NO-BREAK SPACE; write a plain space$/,
    line: 1,
    column: 35,
  },
  {
    name: 'a non-breaking space between commands',
    src: `${P}\\PSline{0 0 1 1}\u00a0\\PSline{0 0 1 1}\\endPSpicture`,
    severity: 'warning',
    message:
      /^text "\u00a0" \(U\+00A0 is a NO-BREAK SPACE; write a plain space\) in the picture is not a picture command; ignored$/,
    line: 1,
    column: 39,
    items: 2,
  },
  {
    name: 'a no-break space in a dimension',
    src: '\\PSunit=1cm \\PSpicture{6\\PSunit}{2\u00a0\\PSunit}\\endPSpicture',
    severity: 'error',
    message: /^\\PSpicture: expected a unit \(pt, .*\): U\+00A0 is a NO-BREAK SPACE; write a plain space$/,
    line: 1,
    column: 35,
  },
  {
    name: 'a Unicode minus in a dimension',
    src: `${P}\\setPSlinewidth{\u22121pt}\\endPSpicture`,
    severity: 'error',
    message: /^\\setPSlinewidth: expected a number: \u2212 is U\+2212 MINUS SIGN/,
    line: 1,
    column: 39,
  },
  {
    name: '\\longpath without \\subpaths',
    src: `${P}\\longpath{0 0}\\PSline{1 0 1 1}\\PSline{1 1 2 2}\\endPSpicture`,
    severity: 'warning',
    message:
      /^\\PSline after \\longpath starts with \\newpath, which discards the path \\longpath began: in TeX its lineto has no current point \(a PostScript error\); put \\subpaths or \\let\\newpath=\\relax before \\longpath$/,
    line: 1,
    column: 37,
    items: 3,
  },
  {
    name: 'a nested \\PSpicture',
    src: `${P}\n\\PSpicture{1pt}{1pt}\\endPSpicture`,
    severity: 'error',
    message: /\\PSpicture inside a picture/,
    line: 2,
    column: 1,
    figures: 1,
  },
];

describe('bad input: a diagnostic at its position, and the rest still read', () => {
  for (const c of CASES) {
    it(c.name, () => {
      const r = parse(c.src);
      const d = r.diagnostics.find((x) => c.message.test(x.message));
      expect(d, JSON.stringify(r.diagnostics)).toBeDefined();
      expect(d).toMatchObject({ severity: c.severity, line: c.line, column: c.column });
      // the offset agrees with line and column
      const lines = c.src.split('\n');
      expect(d!.offset).toBe(lines.slice(0, c.line - 1).reduce((n, l) => n + l.length + 1, 0) + c.column - 1);
      if (c.figures !== undefined) expect(r.figures).toHaveLength(c.figures);
      if (c.items !== undefined) expect(r.figures[0].items).toHaveLength(c.items);
      // whatever was read is a valid Figure (the writer and the back ends take it)
      for (const f of r.figures) expect(validateFigure(f)).toEqual([]);
    });
  }

  it('a byte-order mark does not count as a column; CRLF and tabs are one column each', () => {
    const plain = parse(`${P}\\spline{0 0 1}\\endPSpicture`).diagnostics[0];
    const bom = parse(`\uFEFF${P}\\spline{0 0 1}\\endPSpicture`).diagnostics[0];
    expect(plain).toMatchObject({ line: 1, column: 23, offset: 22 });
    expect(bom).toMatchObject({ line: 1, column: 23, offset: 23 });
    const crlf = parse(`\uFEFF${P}\r\n\t\\spline{0 0 1}\r\n\\endPSpicture\r\n`).diagnostics[0];
    expect(crlf).toMatchObject({ line: 2, column: 2 });
  });

  it('\\longpath: one warning until the next \\longpath, none after \\subpaths or \\let\\newpath=\\relax', () => {
    const warned = (src: string) =>
      parse(`${P}${src}\\endPSpicture`).diagnostics.filter((d) => /after \\longpath/.test(d.message)).length;
    expect(warned('\\longpath{0 0}\\spline{1 0 1 1 2 2}\\PSarrow{0 0 1 1}\\longpath{0 0}\\PScline{1 0 1 1}')).toBe(2);
    expect(warned('\\subpaths\\longpath{0 0}\\PSline{1 0 1 1}\\spline{1 1 2 2 3 3}\\PS{stroke}')).toBe(0);
    expect(warned('\\let\\newpath=\\relax\\longpath{0 0}\\PSline{1 0 1 1}')).toBe(0);
    expect(warned('\\longpath{0 0}\\PScircle{1 1 1}\\shortpaths\\PSline{1 0 1 1}')).toBe(0); // arc starts on its own; \\shortpaths ends it
  });

  it('a refused \\setdash leaves the dashes as they were', () => {
    const r = parse(
      `${P}\\setdash{2pt}\\setdash{0pt}\\PSline{0 0 1 1}\\nodashes\\setdash{-1pt}\\PSline{0 0 1 1}\\endPSpicture`,
    );
    expect(r.figures[0].items.map((it) => it.style.dash)).toEqual([{ value: 2, unit: 'pt' }, null]);
  });

  it('10 MB of random bytes: no throw, bounded diagnostics', () => {
    const rand = mulberry32(42);
    const n = 10 * 1024 * 1024;
    const codes = new Uint16Array(n);
    for (let i = 0; i < n; i++) codes[i] = Math.floor(rand() * 256);
    let src = '';
    for (let i = 0; i < n; i += 65536) src += String.fromCharCode(...codes.subarray(i, i + 65536));
    const r = parse(src);
    expect(r.diagnostics.length).toBeLessThanOrEqual(MAX_DIAGNOSTICS + 1);
    for (const d of r.diagnostics) expect(d.line).toBeGreaterThanOrEqual(1);
  });

  it('10 MB of random picture-like tokens: no throw', () => {
    const rand = mulberry32(7);
    const tokens = [
      '\\PSpicture',
      '\\endPSpicture',
      '{',
      '}',
      '{10pt}',
      '\\spline',
      '{0 0 1 1 2 2}',
      '\\TX',
      '%',
      '\n',
      ' 3 ',
      '\\PS{',
      '\\def\\stroke',
      '\\let\\newpath=\\relax',
      '\\llcoords{1 2}',
      'x',
      '\\putPSmarks',
    ];
    const parts: string[] = [];
    let len = 0;
    while (len < 10 * 1024 * 1024) {
      const t = tokens[Math.floor(rand() * tokens.length)];
      parts.push(t);
      len += t.length;
    }
    const r = parse(parts.join(''));
    expect(r.figures.length).toBeGreaterThan(0);
    expect(r.diagnostics.length).toBeLessThanOrEqual(MAX_DIAGNOSTICS + 1);
  });

  it('100,000 nested braces around and inside a picture', () => {
    const deep = 100_000;
    const label = '{'.repeat(deep) + 'x' + '}'.repeat(deep);
    const src = '{'.repeat(deep) + `\\PSunit=2pt ${P}\\TX{${label}}{0 0}\\endPSpicture` + '}'.repeat(deep);
    const r = parse(src);
    expect(r.diagnostics).toEqual([]);
    expect(r.figures[0].unit).toEqual({ value: 2, unit: 'pt' });
    const item = r.figures[0].items[0];
    expect(item.type === 'label' && item.text.length).toBe(2 * deep + 1);
  });

  it('100,000 unclosed braces inside a picture', () => {
    const r = parse(`${P}${'{'.repeat(100_000)}\\PSline{0 0 1 1}\\endPSpicture`);
    expect(r.diagnostics[0].message).toMatch(/100000 group\(s\) opened in the picture are not closed/);
    expect(r.figures[0].items).toHaveLength(1);
  });

  it('repeated broken constructs stay linear (each is read once)', () => {
    const header = '%pspictures-spline kind=natural parameterization=chordal\n';
    const r = parse(`${P}\n${header.repeat(50_000)}\\endPSpicture`);
    expect(r.diagnostics[0]).toMatchObject({ severity: 'error', line: 2, column: 1 });
    expect(r.diagnostics[0].message).toMatch(/no %pspictures-end before the end of the picture/);
    expect(parse('\\def\\a'.repeat(200_000)).diagnostics[0].message).toMatch(/no \{definition\} follows/);
    expect(parse(`${P}${'\\TX{'.repeat(100_000)}`).diagnostics[0].message).toMatch(/runaway/);
  });

  it('a non-string source is a TypeError, not a crash inside', () => {
    expect(() => parse(42 as unknown as string)).toThrow(TypeError);
  });
});
