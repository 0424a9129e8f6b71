import { describe, it, expect } from 'vitest';
import { resolve } from '../../src/figure/resolve.js';
import { validateFigure } from '../../src/figure/index.js';
import { formatNumber } from '../../src/figure/number.js';
import { spline } from '../../src/spline/index.js';
import type { Scene } from '../../src/figure/scene.js';
import {
  toPostScript,
  toEPS,
  toSVG,
  toTikZ,
  svgPathData,
  escapeXml,
  exportFigure,
  exportScene,
  EXPORT_FORMATS,
} from '../../src/export/index.js';
import { parse } from '../../src/tex/index.js';
import { EXAMPLES } from './examples.js';
import { psString } from '../../src/export/postscript-labels.js';
import { randomFigure } from './random-figures.js';
import { mulberry32 } from './exact-number.js';
import { checkXml } from './xml.js';
import { hasArc, psPathNumbers, scenePathNumbers, svgPathNumbers, tikzPathNumbers } from './numbers.js';

const withoutArcs = (s: Scene): Scene => ({
  ...s,
  elements: s.elements.filter((e) => e.type !== 'path' || !hasArc(e)),
});

describe('back ends agree on geometry to the last digit', () => {
  it('the test figures are valid figures (what a user could make), so the tests exercise real input', () => {
    for (const [name, figure] of Object.entries(EXAMPLES)) expect(validateFigure(figure), name).toEqual([]);
    const rnd = mulberry32(7);
    for (let n = 0; n < 300; n++) expect(validateFigure(randomFigure(rnd)), `random figure ${n}`).toEqual([]);
  });

  it("the manual's examples: PS, EPS, SVG and TikZ print the Scene's control points", () => {
    for (const [name, figure] of Object.entries(EXAMPLES)) {
      const scene = withoutArcs(resolve(figure));
      const want = scenePathNumbers(scene);
      expect(want.length, name).toBeGreaterThan(0);
      expect(psPathNumbers(toPostScript(scene)), name).toEqual(want);
      expect(psPathNumbers(toEPS(scene)), name).toEqual(want);
      expect(svgPathNumbers(toSVG(scene)), name).toEqual(want);
      expect(tikzPathNumbers(toTikZ(scene)), name).toEqual(want);
    }
  });

  it("300 seeded random figures, at precisions 0 to 8, and the numbers are spline()'s", () => {
    const rnd = mulberry32(7);
    for (let n = 0; n < 300; n++) {
      const figure = randomFigure(rnd);
      const precision = n % 9;
      const scene = withoutArcs(resolve(figure));
      const want = scenePathNumbers(scene, precision);
      const o = { precision };
      expect(psPathNumbers(toPostScript(scene, o))).toEqual(want);
      expect(svgPathNumbers(toSVG(scene, o))).toEqual(want);
      expect(tikzPathNumbers(toTikZ(scene, o))).toEqual(want);
      // the first stroked plain spline's printed numbers are spline() of its points
      const i = figure.items.findIndex(
        (it) => it.type === 'spline' && it.kind !== 'directed' && !it.origin && it.style.newpath && !it.style.connect,
      );
      if (i < 0) continue;
      const item = figure.items[i] as Extract<(typeof figure.items)[number], { type: 'spline' }>;
      const data = spline(item.points, { kind: item.kind, parameterization: item.parameterization }).data;
      const printed = svgPathData(
        { ...scene, elements: scene.elements.filter((e) => e.item === i && e.type === 'path' && e.role === 'curve') },
        o,
      );
      expect(printed.match(/-?\d+(?:\.\d+)?/g)).toEqual(Array.from(data, (v) => formatNumber(v, precision)));
    }
  });

  it("arcs: SVG and TikZ start where PostScript's arc starts, and SVG ends where it ends", () => {
    const scene = resolve(EXAMPLES.lines);
    const svg = toSVG(scene);
    const tikz = toTikZ(scene);
    const ps = toPostScript(scene);
    expect(ps).toContain('newpath 2 0 1 -60 60 arc\nstroke');
    const sx = formatNumber(2 + Math.cos(-Math.PI / 3)),
      sy = formatNumber(Math.sin(-Math.PI / 3));
    const ey = formatNumber(Math.sin(Math.PI / 3));
    expect(svg).toContain(`M${sx} ${sy}A1 1 0 0 1 ${sx} ${ey}"`);
    expect(tikz).toContain(`(${sx},${sy}) arc[start angle=-60,end angle=60,radius=1]`);
    // a full circle: two half arcs in SVG, 0 to 360 in TikZ
    expect(svg).toContain('M3.5 0A0.5 0.5 0 0 1 2.5 0A0.5 0.5 0 0 1 3.5 0');
    expect(tikz).toContain('(3.5,0) arc[start angle=0,end angle=360,radius=0.5]');
  });
});

describe('SVG', () => {
  it('is well-formed XML for every example and random figure; clipped, its viewBox is the picture box', () => {
    const rnd = mulberry32(99);
    const figures = [...Object.values(EXAMPLES), ...Array.from({ length: 100 }, () => randomFigure(rnd))];
    for (const f of figures) {
      const svg = toSVG(resolve(f));
      const { problems, elements } = checkXml(svg);
      expect(problems).toEqual([]);
      expect(elements[0]).toBe('svg');
    }
    const scene = resolve(EXAMPLES.closedSplines);
    const s = toSVG(scene, { clip: true });
    expect(s).toMatch(/viewBox="-1 -1 6 2"/); // box (-1,-1) 6x2, flipped: y from -(-1+2) = -1
    expect(s).toContain(`width="${formatNumber(6 * scene.unitBp)}pt" height="${formatNumber(2 * scene.unitBp)}pt"`);
    expect(s).toContain('transform="scale(1,-1)"');
  });

  it('escapes all text, and sets labels with their anchor and rotation', () => {
    const svg = toSVG(resolve(EXAMPLES.labels));
    // each glyph of the layout is a <text>, escaped: `left \& <b>` ends at (2, 3)
    expect(svg).toMatch(/<g transform="translate\(2 -3\) scale\(0\.03514\d*\) translate\(-\d+\.\d+ /);
    for (const ch of ['&amp;', '&lt;', '&gt;', '&quot;']) expect(svg).toContain(`>${ch}</text>`);
    expect(svg).toContain('<g transform="translate(4 -3) rotate(30) scale(');
    for (const raw of ['>&</text>', '><</text>', '>"</text>']) expect(svg).not.toContain(raw);
    expect(escapeXml('a<b>&"\'\u0001')).toBe('a&lt;b&gt;&amp;&quot;&apos;');
  });

  it('draws strokes, dashes and fills with their widths and grays', () => {
    const svg = toSVG(resolve(EXAMPLES.subpaths));
    expect(svg).toContain(
      'fill="#808080" fill-rule="evenodd" stroke="#000000" stroke-width="2" stroke-dasharray="0.1 0.05"',
    );
    const w = toSVG(resolve(EXAMPLES.whiteCover));
    expect(w).toContain('fill="#ffffff"/>');
    expect(w).toContain('fill="#cccccc" stroke="#000000"');
  });

  it('bare: only the path elements; margin and scale grow the document', () => {
    const scene = resolve(EXAMPLES.dirtyTrick);
    const bare = toSVG(scene, { bare: true });
    expect(bare.startsWith('<path d="M3 2C3.47609')).toBe(true);
    expect(bare).not.toContain('<svg');
    expect(bare.split('\n').filter(Boolean)).toHaveLength(3);
    const m = toSVG(scene, { margin: 1, scale: 2, clip: true });
    expect(m).toContain('viewBox="-1 -6 12 7"');
    expect(m).toContain(`width="${formatNumber(12 * scene.unitBp * 2)}pt"`);
  });
});

describe('PostScript and EPS', () => {
  it("PostScript reads like the manual's listing", () => {
    const ps = toPostScript(resolve(EXAMPLES.dirtyTrick));
    expect(ps).toContain('newpath 3 2 moveto\n3.47609 2.988 3.16669 4.95839 4 5 curveto\n');
    expect(ps).toContain('newpath 0 1 moveto\n1.2619 1.00595 2.52381 1.0119 3 2 curveto\n');
    expect(ps).toMatch(/\n14\.17\d* 14\.17\d* scale\n/);
    expect(ps).toMatch(/0\.03515 setlinewidth/);
    expect(ps.match(/stroke\n/g)).toHaveLength(2);
    const sub = toPostScript(resolve(EXAMPLES.subpaths));
    expect(sub).toContain('gsave 0.5 setgray eofill grestore stroke\n0.2 0.2 moveto (hello) show\n');
    expect(sub).toContain('[0.1 0.05] 0 setdash');
    const sine = toPostScript(resolve(EXAMPLES.sine));
    expect(sine).toContain('0 1.2 translate');
    expect(sine).toContain('% label at 0 1: $x$\\hss');
  });

  it('EPS has a complete DSC header; clipped, the bounding box of the picture (and margin)', () => {
    const scene = resolve(EXAMPLES.closedSplines);
    const eps = toEPS(scene, { margin: 0.5, clip: true });
    const lines = eps.split('\n');
    expect(lines[0]).toBe('%!PS-Adobe-3.0 EPSF-3.0');
    const w = 7 * scene.unitBp,
      h = 3 * scene.unitBp;
    expect(eps).toContain(`%%BoundingBox: 0 0 ${Math.ceil(w)} ${Math.ceil(h)}\n`);
    expect(eps).toContain(`%%HiResBoundingBox: 0 0 ${formatNumber(w)} ${formatNumber(h)}\n`);
    for (const c of ['%%Creator: pspictures', '%%EndComments', '%%EOF', 'showpage']) expect(eps).toContain(c);
    expect(eps).toContain('1.5 1.5 translate'); // margin - box corner
    const labels = toEPS(resolve(EXAMPLES.labels));
    expect(labels).toContain('the label layout drawn in the standard fonts');
    expect(labels).toMatch(/gsave 2 3 translate 0\.03514\d* dup scale -\d+\.\d+ -\d+\.\d+ translate\n/);
    expect(labels).toMatch(/ \/pl-R \(&\) pg\n/);
    expect(labels).toContain('gsave 4 3 translate -30 rotate ');
    // math italic α: Symbol, slanted, its ink fitted to the layout's ink box (pf)
    expect(labels).toMatch(/ 0\.2 10( -?[\d.]+){4} \/pl-S \(a\) pf\n/);
    expect(labels).toMatch(/ 7 \/pl-R \(2\) pg\n/); // the superscript at 7pt
    expect(psString('a(b)\\é✓')).toBe('(a\\(b\\)\\\\\\351?)');
  });
});

describe('TikZ', () => {
  it('sets x and y to the unit, and labels as anchored nodes with their TeX', () => {
    const t = toTikZ(resolve(EXAMPLES.labels));
    expect(t).toMatch(/^\\begin\{tikzpicture\}\[x=28\.34644bp,y=28\.34644bp,/m);
    expect(t).toContain('\\node[anchor=east,inner sep=0pt,outer sep=0pt] at (2,3) {left \\& <b>};');
    expect(t).toContain('\\node[anchor=base west,inner sep=0pt,outer sep=0pt,rotate=-30] at (4,3) {turned};');
    expect(t).toContain('dash pattern=on 2.98879bp off 2.98879bp');
    const sq = toTikZ(resolve(EXAMPLES.square));
    expect(sq).toContain('{\\sl Square};');
    expect(sq).toContain('\\useasboundingbox (0,0) rectangle (4.5,4);');
    const w = toTikZ(resolve(EXAMPLES.whiteCover));
    expect(w).toContain('\\definecolor{pspgray1}{gray}{1}');
    expect(w).toContain('\\path[fill=pspgray1]');
  });
});

describe('dispatch and options', () => {
  it('exportFigure knows every format, tex through the writer that parse() reads back', () => {
    for (const format of EXPORT_FORMATS) expect(exportFigure(EXAMPLES.square, format).length).toBeGreaterThan(50);
    const tex = exportFigure(EXAMPLES.square, 'tex');
    const back = parse(tex);
    expect(back.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    expect(back.figures[0].items[0]).toMatchObject({ type: 'polyline', points: [0, 0, 4, 0, 4.5, 4, 0.5, 4] });
    expect(() => exportFigure(EXAMPLES.square, 'pdf' as never)).toThrow(RangeError);
    expect(() => exportScene(resolve(EXAMPLES.square), 'tex' as never)).toThrow(/format/);
  });

  it('bad options are answered with a RangeError naming them', () => {
    const scene = resolve(EXAMPLES.square);
    expect(() => toSVG(scene, { precision: 21 })).toThrow(
      /^toSVG: options\.precision must be an integer from 0 to 20, got 21$/,
    );
    expect(() => toTikZ(scene, { precision: 1.5 })).toThrow(/^toTikZ: options\.precision must be/);
    expect(() => toEPS(scene, { scale: 0 })).toThrow(/scale/);
    expect(() => toTikZ(scene, { margin: -1 })).toThrow(/margin/);
    expect(() => toPostScript({} as Scene)).toThrow(TypeError);
  });

  it("the manual's examples through parse() give the same Scene as the Figures built by hand", () => {
    const src = String.raw`\PSunit=1truecm \PSpicture{6\PSunit}{2\PSunit} \putPSmarks \llcoords{-1 -1}
      \cspline{1 0 0 1 -1 0 0 -1} \llcoords{-4 -1} \putTeXmarks
      \cspline{1 0 0.5 0.8660 -0.5 0.8660 -1 0 -0.5 -0.8660 0.5 -0.8660} \endPSpicture`;
    const { figures } = parse(src);
    expect(toSVG(resolve(figures[0]))).toBe(toSVG(resolve(EXAMPLES.closedSplines)));
  });
});

describe("a low precision rounds the coordinates, not the picture's scale, size, line widths or grays", () => {
  const figure = parse(String.raw`\PSunit=1cm \PSpicture{7.4\PSunit}{2.4\PSunit}
\def\stroke{\PS{gsave 0.8 setgray fill grestore stroke}}\setdash{3pt}\PScline{0 0 7 0 7 2}\endPSpicture`).figures[0];
  const scene = resolve(figure);
  const U = formatNumber(scene.unitBp, 5); // 1cm in bp: 28.34646
  it('EPS and PostScript: the scale, the bounding box, the line width, the dash and the gray', () => {
    for (const text of [toEPS(scene, { precision: 0 }), toPostScript(scene, { precision: 0 })]) {
      expect(text).toContain(`${U} ${U} scale\n`);
      expect(text).toMatch(/\n0\.0\d+ setlinewidth\n/);
      expect(text).toMatch(/\[0\.1\d+ 0\.1\d+\] 0 setdash/);
      expect(text).toContain('gsave 0.8 setgray fill grestore stroke');
      expect(text).toContain('newpath 0 0 moveto\n7 0 lineto\n7 2 lineto\nclosepath\n'); // coordinates rounded
    }
    expect(toEPS(scene, { precision: 0, clip: true })).toContain(
      `%%HiResBoundingBox: 0 0 ${formatNumber(7.4 * scene.unitBp, 5)} ${formatNumber(2.4 * scene.unitBp, 5)}\n`,
    );
  });
  it("SVG: the size and viewBox are the picture's (clipped), the stroke is not of width 0", () => {
    const svg = toSVG(scene, { precision: 0, clip: true });
    expect(svg).toContain(`viewBox="0 -2.4 7.4 2.4"`);
    expect(svg).toContain(`width="${formatNumber(7.4 * scene.unitBp, 5)}pt"`);
    expect(svg).toMatch(/stroke-width="0\.0\d+"/);
    expect(svg).toMatch(/stroke-dasharray="0\.1\d+ 0\.1\d+"/);
  });
  it('TikZ: x and y are \\PSunit, the bounding box and the line width are kept', () => {
    const tikz = toTikZ(scene, { precision: 0 });
    expect(tikz).toContain(`[x=${U}bp,y=${U}bp,`);
    expect(tikz).toContain('\\useasboundingbox (0,0) rectangle (7.4,2.4);');
    expect(tikz).toContain('\\definecolor{pspgray1}{gray}{0.8}');
    expect(tikz).toMatch(/line width=0\.\d+bp,dash pattern=on 2\.\d+bp off 2\.\d+bp/);
  });
});
