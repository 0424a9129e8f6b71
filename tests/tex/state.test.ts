/** TeX grouping and the state commands around and inside pictures. */
import { describe, expect, it } from 'vitest';
import { parse, write } from '../../src/tex/index.js';

const P = '\\PSpicture{10pt}{10pt}';

describe('state and grouping', () => {
  it('\\PSunit, \\PSlinewidth and \\PSmarkradius set outside apply to later pictures, within their group', () => {
    const r = parse(`\\PSunit=2mm \\PSlinewidth = 1pt {\\PSmarkradius=3pt ${P}\\PSline{0 0 1 1}\\endPSpicture}
${P}\\PSline{0 0 1 1}\\endPSpicture {\\PSunit 1 true in} ${P}\\endPSpicture`);
    expect(r.diagnostics).toEqual([]);
    const [a, b, c] = r.figures;
    expect(a.unit).toEqual({ value: 2, unit: 'mm' });
    expect(a.items[0].style).toMatchObject({
      lineWidth: { value: 1, unit: 'pt' },
      markRadius: { value: 3, unit: 'pt' },
    });
    expect(b.items[0].style.markRadius).toEqual({ value: 1, unit: 'pt' });
    expect(c.unit).toEqual({ value: 2, unit: 'mm' });
  });

  it('a picture is a group: what it sets ends with it', () => {
    const r = parse(
      `${P}\\setPSlinewidth{3pt}\\putPSmarks\\def\\stroke{\\PS{fill}}\\endPSpicture ${P}\\PSline{0 0 1 1}\\endPSpicture`,
    );
    expect(r.figures[1].items[0].style).toMatchObject({
      lineWidth: { value: 0.5, unit: 'pt' },
      marks: 'none',
      fill: null,
      stroke: true,
    });
  });

  it('braces inside a picture restore the TeX state set in them, not the PostScript state (README: State)', () => {
    // \setPSlinewidth and \setdash emit setlinewidth / setdash into the picture's one special:
    // the } does not undo them. \PSlinewidth (the register), \stroke and the marks are TeX and are restored.
    const r = parse(
      `${P}{\\setPSlinewidth{3pt}\\setdash{2pt}\\putPSmarks\\def\\stroke{\\PS{fill}}\\PSline{0 0 1 1}}\\PSline{0 0 1 1}` +
        `\\setdash{4\\PSlinewidth}\\PSline{0 0 1 1}\\PSarrow{0 0 9 9}\\endPSpicture`,
    );
    expect(r.diagnostics).toEqual([]);
    const [a, b, c, d] = r.figures[0].items;
    expect(a.style).toMatchObject({
      lineWidth: { value: 3, unit: 'pt' },
      dash: { value: 2, unit: 'pt' },
      marks: 'ps',
      fill: 0,
      stroke: false,
    });
    expect(b.style).toMatchObject({
      lineWidth: { value: 3, unit: 'pt' },
      dash: { value: 2, unit: 'pt' },
      marks: 'none',
      fill: null,
      stroke: true,
    });
    // 4\PSlinewidth is 4 times the register, 0.5pt again after the }
    expect(c.style).toMatchObject({ lineWidth: { value: 3, unit: 'pt' }, dash: { value: 2, unit: 'pt' } });
    // the arrowhead's default is 10\PSlinewidth, the register: 5pt, not 10 times the drawn 3pt
    expect(d.style.arrowheadLength).toEqual({ value: 5, unit: 'pt' });
    // and so it writes and reads back
    expect(parse(write(r.figures[0])).figures[0]).toEqual(r.figures[0]);
  });

  it('marks, the arrowhead and the path macros set outside carry into the picture (plain TeX state in the package)', () => {
    const r = parse(
      `\\putPSmarks \\setPSarrowheadlength{4pt} \\let\\newpath=\\relax ${P}\\PSarrow{0 0 1 1}\\endPSpicture`,
    );
    expect(r.diagnostics).toEqual([]);
    expect(r.figures[0].items[0].style).toMatchObject({
      marks: 'ps',
      arrowheadLength: { value: 4, unit: 'pt' },
      newpath: false,
    });
  });

  it('\\PSunit inside a picture is ignored with a warning; \\PSlinewidth= is read as \\setPSlinewidth, with a warning', () => {
    const r = parse(`\\PSunit=1cm ${P}\\PSunit=1mm \\PSlinewidth=2pt \\PSline{0 0 1 1}\\endPSpicture`);
    expect(r.figures[0].unit).toEqual({ value: 1, unit: 'cm' });
    expect(r.figures[0].items[0].style.lineWidth).toEqual({ value: 2, unit: 'pt' });
    expect(r.diagnostics.map((d) => [d.severity, d.column])).toEqual([
      ['warning', 35],
      ['warning', 47],
    ]);
    expect(r.diagnostics[0].message).toMatch(/keeps the unit of its \\PSpicture/);
  });

  it('the first \\llcoords before any item gives the figure its coordinates; later ones mark their items', () => {
    const r = parse(
      `${P}\\llcoords{1 1}\\llcoords{2 2}\\PSline{0 0 1 1}\\llcoords{1 1}\\PSline{0 0 1 1}\\endPSpicture`,
    );
    const f = r.figures[0];
    expect(f.origin).toEqual([1, 1]);
    expect(f.items[0].origin).toEqual([2, 2]);
    expect(f.items[1].origin).toBeUndefined();
  });

  it('\\stroke and \\newpath used directly are their PostScript, as the package expands them', () => {
    const r = parse(
      `${P}\\newpath\\PS{0 0 moveto 1 1 lineto}\\stroke\\def\\stroke{\\PS{gsave 0.5 setgray fill grestore}}\\stroke\\let\\newpath=\\relax\\newpath\\endPSpicture`,
    );
    expect(r.figures[0].items.map((i) => i.type === 'ps' && i.code)).toEqual([
      'newpath',
      '0 0 moveto 1 1 lineto',
      'stroke',
      'gsave 0.5 setgray fill grestore',
    ]);
  });
});
