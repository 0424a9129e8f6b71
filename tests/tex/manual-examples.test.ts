/** Every example of the manual, as NOTES.md reads it, parses to the figure it describes. */
import { describe, expect, it } from 'vitest';
import { parse, write } from '../../src/tex/index.js';
import { defaultStyle } from '../../src/figure/style.js';
import type { Style } from '../../src/figure/types.js';

const style = (patch: Partial<Style> = {}): Style => ({ ...defaultStyle(), ...patch });

function only(src: string) {
  const r = parse(src);
  expect(r.diagnostics).toEqual([]);
  expect(r.figures).toHaveLength(1);
  // and each example survives the writer
  const again = parse(write(r.figures[0]));
  expect(again.diagnostics).toEqual([]);
  expect(again.figures[0]).toEqual(r.figures[0]);
  return r.figures[0];
}

describe("the manual's examples", () => {
  it('a closed spline through 4 points on a circle, and through 6 points', () => {
    const f = only(String.raw`
\centerline{\PSunit=1truecm \PSpicture{6\PSunit}{2\PSunit}
\putPSmarks
\llcoords{-1 -1}
\cspline{
1 0
0 1
-1 0
0 -1}
\llcoords{-4 -1}
\putTeXmarks
\cspline{
1
    0
0.5
    0.8660
-0.5 0.8660
-1
    0
-0.5 -0.8660
0.5 -0.8660}
\endPSpicture}`);
    expect(f).toEqual({
      version: 1,
      width: { value: 6, unit: 'PSunit' },
      height: { value: 2, unit: 'PSunit' },
      unit: { value: 1, unit: 'truecm' },
      origin: [-1, -1],
      items: [
        {
          type: 'spline',
          kind: 'closed',
          parameterization: 'uniform',
          points: [1, 0, 0, 1, -1, 0, 0, -1],
          style: style({ marks: 'ps' }),
        },
        {
          type: 'spline',
          kind: 'closed',
          parameterization: 'uniform',
          points: [1, 0, 0.5, 0.866, -0.5, 0.866, -1, 0, -0.5, -0.866, 0.5, -0.866],
          style: style({ marks: 'tex' }),
          origin: [-4, -1],
        },
      ],
    });
  });

  it('the sine function: arrows, PS marks on a natural spline, \\TX labels', () => {
    const f = only(String.raw`\centerline{\PSunit=1truecm
\PSpicture{7.2\PSunit}{2.4\PSunit}
\llcoords{0 -1.2}
\PSarrow{0 0 7 0}
\PSarrow{0 -1 0 1}
\putPSmarks
\spline{
0      0
0.6981 0.6428
1.3963 0.9848
2.0944 0.8660
2.7925 0.3420
3.4907 -0.3420
4.1888 -0.8660
4.8869 -0.9848
5.5851 -0.6428
6.2830 0.0000}
\TX{$x$\hss}{0 1}
\TX{$t$\hss}{7 0}
\endPSpicture}`);
    expect(f.unit).toEqual({ value: 1, unit: 'truecm' });
    expect(f.width).toEqual({ value: 7.2, unit: 'PSunit' });
    expect(f.height).toEqual({ value: 2.4, unit: 'PSunit' });
    expect(f.origin).toEqual([0, -1.2]);
    expect(f.items.map((i) => i.type)).toEqual(['arrow', 'arrow', 'spline', 'label', 'label']);
    expect(f.items[0]).toEqual({ type: 'arrow', points: [0, 0, 7, 0], style: style() });
    expect(f.items[1]).toEqual({ type: 'arrow', points: [0, -1, 0, 1], style: style() });
    const s = f.items[2];
    expect(s.type === 'spline' && s.kind).toBe('natural');
    expect(s.type === 'spline' && s.points.length).toBe(20);
    expect(s.type === 'spline' && s.points.slice(-2)).toEqual([6.283, 0]);
    expect(s.style.marks).toBe('ps');
    expect(f.items[3]).toEqual({
      type: 'label',
      align: 'zero',
      text: '$x$\\hss',
      x: 0,
      y: 1,
      style: style({ marks: 'ps' }),
    });
    expect(f.items[4]).toMatchObject({ type: 'label', align: 'zero', text: '$t$\\hss', x: 7, y: 0 });
  });

  it('the square: \\setPSlinewidth{2mm}, \\PScline and a \\TX label', () => {
    const f = only(String.raw`\centerline{\PSunit=5mm
\PSpicture{4.5\PSunit}{4\PSunit}
   \setPSlinewidth{2mm}
   \PScline{0 0 4 0 4.5 4 0.5 4}
   \TX{\hss \sl Square\hss}{2.25 2}
\endPSpicture}`);
    const wide = style({ lineWidth: { value: 2, unit: 'mm' } });
    expect(f).toEqual({
      version: 1,
      width: { value: 4.5, unit: 'PSunit' },
      height: { value: 4, unit: 'PSunit' },
      unit: { value: 5, unit: 'mm' },
      origin: [0, 0],
      items: [
        { type: 'polyline', closed: true, points: [0, 0, 4, 0, 4.5, 4, 0.5, 4], style: wide },
        { type: 'label', align: 'zero', text: '\\hss \\sl Square\\hss', x: 2.25, y: 2, style: wide },
      ],
    });
  });

  it('a dirty trick: the shaded \\PS path before the two splines, kept verbatim', () => {
    const code = `newpath 3.0 2.0 moveto
3.47609 2.988 3.16669 4.95839 4.0 5.0 curveto
4.83331 5.04161 6.80963 3.15477 8.0 2.0 curveto
6.71089 1.79994 4.48886 1.8 3.0 2.0 curveto
gsave 0.8 setgray fill grestore`;
    const f = only(`\\PSunit=1cm \\PSpicture{10\\PSunit}{5\\PSunit}
\\PS{${code}}
\\spline{0 1 3 2 4 5 8 2 10 0} \\spline{10 3 8 2 3 2 0 3}
\\endPSpicture`);
    expect(f.items).toEqual([
      { type: 'ps', code, style: style() },
      {
        type: 'spline',
        kind: 'natural',
        parameterization: 'uniform',
        points: [0, 1, 3, 2, 4, 5, 8, 2, 10, 0],
        style: style(),
      },
      {
        type: 'spline',
        kind: 'natural',
        parameterization: 'uniform',
        points: [10, 3, 8, 2, 3, 2, 0, 3],
        style: style(),
      },
    ]);
  });

  it('\\def\\stroke{\\PS{gsave 0.8 setgray fill grestore stroke}}: filled gray, then stroked', () => {
    const f = only(String.raw`\PSpicture{2cm}{2cm}
\def\stroke{\PS{gsave 0.8 setgray fill grestore stroke}}
\cspline{0 0 1 0 1 1}
\PScircle{1 1 0.5}
\endPSpicture`);
    expect(f.items.map((i) => [i.style.fill, i.style.stroke])).toEqual([
      [0.8, true],
      [0.8, true],
    ]);
  });

  it('the white disk and rectangle: filled white, not stroked, then \\normalpaths', () => {
    const f = only(String.raw`\PSpicture{2cm}{2cm}
\def\stroke{\PS{gsave 1 setgray fill grestore}}
\PScircle{0 0 1}\PScline{0 0 1 0 1 2 0 2}\normalpaths
\PSline{0 0 2 2}
\endPSpicture`);
    const white = style({ fill: 1, stroke: false });
    expect(f.items).toEqual([
      { type: 'circle', x: 0, y: 0, r: 1, style: white },
      { type: 'polyline', closed: true, points: [0, 0, 1, 0, 1, 2, 0, 2], style: white },
      { type: 'polyline', closed: false, points: [0, 0, 2, 2], style: style() },
    ]);
  });

  it('the smaller examples of "The Macros": bow tie, arc, raw \\PS, paths combined', () => {
    const f = only(String.raw`\PSunit=8pt \PSpicture{1\PSunit}{1\PSunit}
\PSline{1 0 0 1 0 0 1 1}
\PSarc{-60 60}{0 0 1}
\PS{newpath 0 1 moveto 2 3 4 5 6 7 curveto stroke}
\setdash{5\PSlinewidth}
\setPSarrowheadlength{3pt}
\PSmarkradius=2\PSlinewidth
\let\newpath=\relax \let\stroke=\relax
\PScircle{0 0 1}
\subpaths \longpath{0 0} \PSline{1 1 2 0} \shortpaths \PS{0 2 moveto}\PSarc{90 180}{0 2 1}
\PS{fill}\normalpaths
\TeXmark{1 1} \PSmark{0 0 2 2}
\LTX{left}{1 1}\RTX{right}{1 1}\CTX{center}{1 1}\rotateRTX{30}{turned}{1 1}
\endPSpicture`);
    expect(f.unit).toEqual({ value: 8, unit: 'pt' });
    expect(f.items[0]).toEqual({ type: 'polyline', closed: false, points: [1, 0, 0, 1, 0, 0, 1, 1], style: style() });
    expect(f.items[1]).toEqual({ type: 'arc', x: 0, y: 0, r: 1, start: -60, end: 60, style: style() });
    expect(f.items[2]).toEqual({ type: 'ps', code: 'newpath 0 1 moveto 2 3 4 5 6 7 curveto stroke', style: style() });
    const changed = {
      dash: { value: 2.5, unit: 'pt' as const },
      arrowheadLength: { value: 3, unit: 'pt' as const },
      markRadius: { value: 1, unit: 'pt' as const },
    };
    expect(f.items[3]).toEqual({
      type: 'circle',
      x: 0,
      y: 0,
      r: 1,
      style: style({ ...changed, newpath: false, stroke: false }),
    });
    const sub = style({ ...changed, newpath: false, stroke: false });
    expect(f.items[4]).toEqual({ type: 'longpath', x: 0, y: 0, style: sub });
    expect(f.items[5]).toEqual({
      type: 'polyline',
      closed: false,
      points: [1, 1, 2, 0],
      style: { ...sub, connect: true },
    });
    expect(f.items[6]).toEqual({ type: 'ps', code: '0 2 moveto', style: sub });
    expect(f.items[7]).toMatchObject({ type: 'arc', start: 90, end: 180, style: sub });
    expect(f.items[8]).toEqual({ type: 'ps', code: 'fill', style: sub });
    expect(f.items[9]).toEqual({ type: 'marks', mark: 'tex', points: [1, 1], style: style(changed) });
    expect(f.items[10]).toEqual({ type: 'marks', mark: 'ps', points: [0, 0, 2, 2], style: style(changed) });
    expect(f.items.slice(11).map((i) => i.type === 'label' && [i.align, i.text, i.angle])).toEqual([
      ['left', 'left', undefined],
      ['right', 'right', undefined],
      ['center', 'center', undefined],
      ['rotate', 'turned', 30],
    ]);
  });

  it('the directed spline reads a_0 and a_{n+1} as its guides', () => {
    const f = only(String.raw`\PSpicture{1cm}{1cm}\dspline{-1 1 0 1 1 0 2 1 3 1}\endPSpicture`);
    expect(f.items[0]).toEqual({
      type: 'spline',
      kind: 'directed',
      parameterization: 'uniform',
      points: [0, 1, 1, 0, 2, 1],
      guides: [-1, 1, 3, 1],
      style: style(),
    });
  });
});
