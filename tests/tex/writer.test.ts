import { describe, expect, it } from 'vitest';
import { parse, write } from '../../src/tex/index.js';
import { writeItems } from '../../src/tex/writer.js';
import { createFigure, defaultStyle } from '../../src/figure/style.js';
import { formatNumber } from '../../src/figure/number.js';
import { spline } from '../../src/spline/index.js';
import type { Figure, Item, Style } from '../../src/figure/types.js';

const style = (patch: Partial<Style> = {}): Style => ({ ...defaultStyle(), ...patch });
function fig(items: Item[], patch: Partial<Figure> = {}): Figure {
  return {
    ...createFigure({ width: { value: 10, unit: 'PSunit' }, height: { value: 5, unit: 'PSunit' } }),
    items,
    ...patch,
  };
}
const count = (s: string, sub: string) => s.split(sub).length - 1;
const line = (points: number[], s = style()): Item => ({ type: 'polyline', closed: false, points, style: s });

describe('write', () => {
  it('names the macro package and its toolchain in a leading comment, and sets \\PSunit in a group', () => {
    const tex = write(fig([]));
    expect(tex.split('\n')[0]).toMatch(/^% .*pspictures\.sty/);
    expect(tex).toMatch(/dvips/);
    expect(tex.split('\n')[2]).toBe('% and any engine: pdflatex, lualatex, xelatex, or tex/latex then dvips.');
    expect(tex).toContain('{\\PSunit=1bp\n\\PSpicture{10\\PSunit}{5\\PSunit}\n\\endPSpicture}\n');
    expect(write(fig([]), { header: false }).startsWith('{\\PSunit')).toBe(true);
    expect(write(fig([]), { package: 'spline.sty' })).toContain('\\input spline.sty');
  });

  it('writes a state command only where the state changes', () => {
    const wide = style({ lineWidth: { value: 2, unit: 'mm' }, marks: 'ps' });
    const tex = write(fig([line([0, 0, 1, 1], wide), line([1, 1, 2, 2], wide), line([2, 2, 3, 3])]));
    expect(count(tex, '\\setPSlinewidth{2mm}')).toBe(1);
    expect(count(tex, '\\setPSlinewidth{0.5pt}')).toBe(1);
    expect(count(tex, '\\putPSmarks')).toBe(1);
    expect(count(tex, '\\nomarks')).toBe(1);
    expect(tex.indexOf('\\putPSmarks')).toBeLessThan(tex.indexOf('\\PSline{0 0 1 1}'));
    expect(write(fig([line([0, 0, 1, 1])]))).not.toMatch(/setPSlinewidth|marks|setdash|stroke|newpath/);
  });

  it('returns to the default arrowhead with 10\\PSlinewidth, restated after a width change', () => {
    const arrow = (s: Style): Item => ({ type: 'arrow', points: [0, 0, 1, 1], style: s });
    const f = fig([
      arrow(style({ arrowheadLength: { value: 3, unit: 'pt' } })),
      arrow(style()),
      arrow(style({ lineWidth: { value: 1, unit: 'pt' } })),
    ]);
    const tex = write(f);
    expect(count(tex, '\\setPSarrowheadlength{10\\PSlinewidth}')).toBe(2);
    expect(parse(tex).figures[0]).toEqual(f);
  });

  it('breaks long point lists over lines that TeX reads', () => {
    const pts = Array.from({ length: 2000 }, (_, i) => (((i * 7919) % 20000) - 10000) / 100);
    const f = fig([line(pts)]);
    const tex = write(f, { wrap: 60 });
    const lines = tex.split('\n');
    expect(lines.length).toBeGreaterThan(50);
    for (const l of lines) expect(l.length).toBeLessThanOrEqual(78);
    for (const l of lines.slice(3)) expect(l.length).toBeLessThanOrEqual(60);
    expect(parse(tex).figures[0]).toEqual(f);
  });

  it('writes the macros for uniform splines within the limit, precomputed Bezier code otherwise', () => {
    const pts = [0, 1, 3, 2, 4, 5, 8, 2, 10, 0];
    const s = (patch: object): Item =>
      ({ type: 'spline', kind: 'natural', parameterization: 'uniform', points: pts, style: style(), ...patch }) as Item;
    expect(write(fig([s({})]))).toContain('\\spline{0 1 3 2 4 5 8 2 10 0}');
    expect(write(fig([s({ kind: 'closed' })]))).toContain('\\cspline{0 1 3 2 4 5 8 2 10 0}');
    expect(write(fig([s({ kind: 'directed', guides: [-1, 1, 11, 0] })]))).toContain(
      '\\dspline{-1 1 0 1 3 2 4 5 8 2 10 0 11 0}',
    );
    const chordal = write(fig([s({ parameterization: 'chordal', style: style({ marks: 'tex' }) })]));
    expect(chordal).toContain(
      '%pspictures-spline kind=natural parameterization=chordal\n%pspictures-points 0 1 3 2 4 5 8 2 10 0\n\\newpath\\PS{0 1 moveto\n',
    );
    expect(chordal).toContain('}\\stroke\n\\TeXmark{0 1 3 2 4 5 8 2 10 0}\n%pspictures-end\n');
    expect(chordal).not.toContain('\\spline{');
    // the curveto lines are spline()'s control points, formatted as every writer does
    const d = spline(pts, { kind: 'natural', parameterization: 'chordal' }).data;
    const f5 = (x: number) => formatNumber(x, 5);
    expect(chordal).toContain(`${f5(d[2])} ${f5(d[3])} ${f5(d[4])} ${f5(d[5])} ${f5(d[6])} ${f5(d[7])} curveto`);
    expect(count(chordal, 'curveto')).toBe(4);
    // the limit is an option; 48 points by default
    expect(write(fig([s({})]), { maxSplinePoints: 4 })).toContain(
      '%pspictures-spline kind=natural parameterization=uniform',
    );
    const many = Array.from({ length: 98 }, (_, i) => (i % 2 ? Math.sin(i) : i));
    expect(write(fig([s({ points: many.slice(0, 96) })]))).toContain('\\spline{');
    expect(write(fig([s({ points: many })]))).toContain('%pspictures-spline');
    expect(write(fig([s({ points: many })]), { maxSplinePoints: 49 })).toContain('\\spline{');
    // a closed precomputed spline closes its path; parabolic always precomputed
    expect(write(fig([s({ kind: 'closed', parameterization: 'centripetal' })]))).toContain('closepath}\\stroke');
    expect(write(fig([s({ kind: 'parabolic' })]))).toContain('kind=parabolic');
  });

  it('keeps the guides of a spline switched away from directed', () => {
    const f = fig([
      {
        type: 'spline',
        kind: 'natural',
        parameterization: 'uniform',
        points: [0, 0, 1, 1, 2, 0],
        guides: [-1, 0, 3, 0],
        style: style(),
      },
    ]);
    const tex = write(f);
    expect(tex).toContain('%pspictures-guides -1 0 3 0\n\\spline{0 0 1 1 2 0}');
    expect(parse(tex).figures[0]).toEqual(f);
  });

  it('joins a precomputed curve to a \\longpath with lineto', () => {
    const sub = style({ newpath: false, stroke: false });
    const f = fig([
      { type: 'longpath', x: 0, y: 0, style: sub },
      {
        type: 'spline',
        kind: 'parabolic',
        parameterization: 'uniform',
        points: [1, 0, 2, 1, 3, 0],
        style: { ...sub, connect: true },
      },
      { type: 'ps', code: 'fill', style: sub },
    ]);
    const tex = write(f);
    expect(tex).toMatch(
      /\\let\\stroke=\\relax\n\\let\\newpath=\\relax\n\\longpath\{0 0\}\n%pspictures-spline[^]*\\PS\{1 0 lineto/,
    );
    expect(tex).toContain('\\shortpaths\n\\PS{fill}');
    expect(parse(tex).figures[0]).toEqual(f);
  });

  it('writes fills and \\normalpaths from the style', () => {
    const f = fig([
      { type: 'circle', x: 0, y: 0, r: 1, style: style({ fill: 1, stroke: false }) },
      { type: 'circle', x: 0, y: 0, r: 1, style: style({ fill: 0.8 }) },
      { type: 'circle', x: 0, y: 0, r: 1, style: style({ newpath: false, fill: null, stroke: false }) },
      { type: 'circle', x: 0, y: 0, r: 1, style: style() },
    ]);
    const tex = write(f);
    expect(tex).toContain(
      '\\def\\stroke{\\PS{gsave 1 setgray fill grestore}}\n\\PScircle{0 0 1}\n\\def\\stroke{\\PS{gsave 0.8 setgray fill grestore stroke}}',
    );
    expect(tex).toContain(
      '\\let\\stroke=\\relax\n\\let\\newpath=\\relax\n\\PScircle{0 0 1}\n\\normalpaths\n\\PScircle{0 0 1}',
    );
    expect(parse(tex).figures[0]).toEqual(f);
  });

  it('writes every label command and numbers without exponents or -0', () => {
    const lab = (align: 'left' | 'right' | 'center' | 'zero' | 'rotate', extra = {}): Item => ({
      type: 'label',
      align,
      text: '$x$',
      x: 1e-7,
      y: -0.000001,
      style: style(),
      ...extra,
    });
    const tex = write(fig([lab('left'), lab('right'), lab('center'), lab('zero'), lab('rotate', { angle: 45 })]));
    expect(tex).toContain(
      '\\LTX{$x$}{0 0}\n\\RTX{$x$}{0 0}\n\\CTX{$x$}{0 0}\n\\TX{$x$}{0 0}\n\\rotateRTX{45}{$x$}{0 0}',
    );
    expect(tex).not.toMatch(/e-|-0\b/);
  });

  it('is deterministic, and the precision is an option', () => {
    const f = fig([line([0.123456, 1.98765, 2, 3])], { origin: [0.5, 0.25] });
    expect(write(f)).toBe(write(structuredClone(f)));
    expect(write(f, { precision: 2 })).toContain('\\llcoords{0.5 0.25}\n\\PSline{0.12 1.99 2 3}');
    expect(write(f)).toContain('\\PSline{0.12346 1.98765 2 3}');
  });

  it('rejects an invalid figure and bad options', () => {
    expect(() => write({ version: 1 } as unknown as Figure)).toThrow(TypeError);
    expect(() => write(fig([line([0, 0, 40000, 1])]))).toThrow(RangeError);
    expect(() => write(fig([]), { precision: -1 })).toThrow(RangeError);
    expect(() => write(fig([]), { maxSplinePoints: 2 })).toThrow(RangeError);
    expect(() => write(fig([]), { wrap: 10 })).toThrow(RangeError);
  });

  it('a low precision rounds the coordinates, not the dimensions or the fill gray', () => {
    const f = parse(String.raw`\PSunit=1.5cm \PSpicture{7.4\PSunit}{2.4\PSunit}\setPSlinewidth{0.4pt}\setdash{2.5pt}
\def\stroke{\PS{gsave 0.8 setgray fill grestore stroke}}\PScline{0.2 0 7.3 0 7 2.1}\endPSpicture`).figures[0];
    const tex = write(f, { precision: 0 });
    expect(tex).toContain('{\\PSunit=1.5cm\n\\PSpicture{7.4\\PSunit}{2.4\\PSunit}\n');
    expect(tex).toContain(
      '\\setPSlinewidth{0.4pt}\n\\setdash{2.5pt}\n\\def\\stroke{\\PS{gsave 0.8 setgray fill grestore stroke}}\n',
    );
    expect(tex).toContain('\\PScline{0 0 7 0 7 2}'); // the coordinates are rounded
  });
});

describe('writeItems', () => {
  it('writes the items alone: the lines write() gives them, from the initial state, an own \\llcoords included', () => {
    const items: Item[] = [
      line([0, 0, 1, 1], style({ dash: { value: 2, unit: 'pt' } })),
      { ...line([2, 2, 3, 3]), origin: [1, 1] },
    ];
    const f = fig(items, { origin: [0, 0] });
    const body = writeItems(f);
    expect(body).toBe('\\setdash{2pt}\n\\PSline{0 0 1 1}\n\\llcoords{1 1}\n\\nodashes\n\\PSline{2 2 3 3}');
    expect(write(f, { header: false })).toContain(`\n${body}\n\\endPSpicture}`);
  });

  it('checks its options and figure as write() does', () => {
    expect(() => writeItems(fig([]), { precision: -1 })).toThrow(/^write: options.precision/);
    expect(() => writeItems({ ...fig([]), items: [line([0, 0, Number.NaN, 1])] })).toThrow();
  });
});
