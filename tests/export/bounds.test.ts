import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parse } from '../../src/tex/index.js';
import { resolve } from '../../src/figure/resolve.js';
import { boxBounds, drawnBounds, exportBounds, overhang } from '../../src/figure/drawn-bounds.js';
import { estimateTextWidth, labelExtent } from '../../src/figure/label-extent.js';
import { labelFontSize } from '../../src/figure/scene.js';
import { figureWarnings } from '../../src/figure/check.js';
import { pathBounds, spline } from '../../src/spline/index.js';
import { toEPS, toSVG, toTikZ } from '../../src/export/index.js';
import { EXAMPLES } from './examples.js';
import { hasTool } from './tools.js';

const scene = (tex: string) => resolve(parse(tex).figures[0]);
const pic = (body: string, pre = '\\PSunit=1cm ') => `${pre}\\PSpicture{4\\PSunit}{3\\PSunit}${body}\\endPSpicture`;
/** Half of \PSlinewidth (0.5pt) in units of 1cm, as the Scene has it (a whole number of sp). */
const HALF = 0.25 / 28.452756;
const halfWidth = (s: ReturnType<typeof scene>) => {
  const p = s.elements.find((e) => e.type === 'path' && e.stroke);
  return p && p.type === 'path' ? p.stroke!.width / 2 : NaN;
};

describe('drawn bounds', () => {
  it('a curve counts by its exact extrema (it overshoots its points), widened by half the line width', () => {
    const s = scene(pic('\\spline{0 0 1 3 2 0 3 3}'));
    const exact = pathBounds(spline([0, 0, 1, 3, 2, 0, 3, 3]));
    expect(exact.maxY).toBeGreaterThan(3); // the natural spline rises above its points, past the box
    const b = drawnBounds(s)!;
    const half = halfWidth(s);
    expect(half).toBeCloseTo(HALF, 7);
    expect(b.y1).toBeCloseTo(exact.maxY + half, 12);
    expect(b.y0).toBeCloseTo(exact.minY - half, 12);
    expect(b.x0).toBeCloseTo(-half, 12);
    expect(overhang(s).top).toBeCloseTo(exact.maxY + half - 3, 12);
    expect(overhang(s).left).toBeCloseTo(half, 12);
  });

  it('right-angle corners reach out by half the width, a sharp corner by its miter, a sharper one is bevelled', () => {
    const sq = scene(pic('\\setPSlinewidth{2pt}\\PScline{1 1 2 1 2 2 1 2}'));
    const square = drawnBounds(sq)!;
    const h = halfWidth(sq);
    expect(square).toEqual({ x0: 1 - h, y0: 1 - h, x1: 2 + h, y1: 2 + h });
    // at (3, 0) the line turns back by theta = atan(1/3) = 18.4 degrees: the miter ratio 1/sin(theta/2) is 6.3 < 10
    const sharp = drawnBounds(scene(pic('\\setPSlinewidth{2pt}\\PSline{0 0 3 0 0 1}')))!;
    const theta = Math.atan2(1, 3);
    const reach = h / Math.sin(theta / 2);
    expect(sharp.x1).toBeCloseTo(3 + reach * Math.cos(theta / 2), 9);
    expect(sharp.y0).toBeCloseTo(-h, 9);
    // turning back by less than 11.5 degrees (here 7.6) passes the miter limit: a bevel, within half the width
    const bevel = drawnBounds(scene(pic('\\setPSlinewidth{2pt}\\PSline{0 0 3 0 0 0.4}')))!;
    expect(bevel.x1).toBeLessThanOrEqual(3 + h + 1e-12);
  });

  it('arrowheads, marks, circles and arcs count as what they draw', () => {
    // the head: a triangle of length 10 line widths (5pt) and half-width a third of that
    const arrow = drawnBounds(scene(pic('\\PSarrow{0 1 2 1}')))!;
    const L = 5 / 28.452756;
    expect(arrow.y1).toBeCloseTo(1 + L / 3, 7);
    expect(arrow.x1).toBeCloseTo(2, 9);
    const marks = drawnBounds(scene(pic('\\putPSmarks\\PSmark{1 1 3 2}')))!;
    const r = 1 / 28.452756; // \PSmarkradius = 1pt
    expect(marks.x0).toBeCloseTo(1 - r, 7);
    expect(marks.y1).toBeCloseTo(2 + r, 7);
    const arc = drawnBounds(scene(pic('\\PSarc{0 90}{1 1 1}')))!;
    expect(arc.x0).toBeCloseTo(1 - HALF, 7); // a quarter: from (2, 1) to (1, 2), not the whole circle
    expect(arc.y0).toBeCloseTo(1 - HALF, 7);
    expect(arc.x1).toBeCloseTo(2 + HALF, 7);
    expect(arc.y1).toBeCloseTo(2 + HALF, 7);
    const circle = drawnBounds(scene(pic('\\PScircle{1 1 2}')))!;
    expect(circle.x0).toBeCloseTo(-1 - HALF, 7);
    expect(circle.y1).toBeCloseTo(3 + HALF, 7);
  });

  it('labels count by their estimated extent, placed and turned as the exports set them', () => {
    const s = scene(pic('\\RTX{Long label}{3 1.5}'));
    const em = labelFontSize(s);
    const b = drawnBounds(s)!;
    expect(b.x0).toBeCloseTo(3, 9);
    expect(b.x1).toBeCloseTo(3 + estimateTextWidth('Long label') * em, 9);
    expect(b.x1).toBeGreaterThan(4); // past the box
    const l = s.elements.find((e) => e.type === 'label')!;
    const turned = labelExtent({ ...l, rotate: 90 }, s); // \rotateRTX turns clockwise: the text runs down
    expect(turned.y0).toBeLessThan(l.y - 0.9 * estimateTextWidth('Long label') * em);
    expect(turned.x1 - turned.x0).toBeLessThan(em * 1.01);
    expect(estimateTextWidth('mmm')).toBeGreaterThan(estimateTextWidth('iii'));
  });

  it('raw PostScript does not count; an empty picture draws nothing', () => {
    expect(drawnBounds(scene(pic('\\PS{(x) show}')))).toBeNull();
    const s = scene(pic(''));
    expect(exportBounds(s)).toEqual(boxBounds(s));
  });
});

describe('exported bounds', () => {
  const overshoot = pic('\\setPSlinewidth{2pt}\\spline{0 0 1 3 2 0 3 3}\\RTX{$x$ axis label}{3.5 1}');

  it('SVG: the viewBox covers everything drawn (and the margin); clip: true keeps the box and clips to it', () => {
    const s = scene(overshoot);
    const b = exportBounds(s);
    const svg = toSVG(s, { margin: 0.1 });
    const vb = /viewBox="([-\d.]+) ([-\d.]+) ([-\d.]+) ([-\d.]+)"/.exec(svg)!.slice(1).map(Number);
    expect(vb[0]).toBeCloseTo(b.x0 - 0.1, 4);
    expect(vb[1]).toBeCloseTo(-(b.y1 + 0.1), 4);
    expect(vb[2]).toBeCloseTo(b.x1 - b.x0 + 0.2, 4);
    expect(vb[3]).toBeCloseTo(b.y1 - b.y0 + 0.2, 4);
    expect(svg).not.toContain('clipPath');
    const clipped = toSVG(s, { margin: 0.1, clip: true });
    expect(clipped).toContain('viewBox="-0.1 -3.1 4.2 3.2"');
    expect(clipped).toContain('<clipPath id="pspictures-box"><rect x="0" y="-3" width="4" height="3"/></clipPath>');
    // the paths and then the labels (the layout's glyphs) inside the clip group, which closes last
    const open = clipped.indexOf('<g clip-path="url(#pspictures-box)">\n<g transform="scale(1,-1)"');
    expect(open).toBeGreaterThan(0);
    expect(clipped.lastIndexOf('</text>')).toBeGreaterThan(open);
    expect(clipped.split('<g ').length).toBe(clipped.split('</g>').length);
    expect(clipped.endsWith('</g>\n</g>\n</svg>\n')).toBe(true);
  });

  it('EPS: %%BoundingBox and the translate follow the drawing; clip: true keeps the box and clips', () => {
    const s = scene(overshoot);
    const b = exportBounds(s);
    const eps = toEPS(s);
    const hi = /%%HiResBoundingBox: 0 0 ([\d.]+) ([\d.]+)/.exec(eps)!.slice(1).map(Number);
    expect(hi[0]).toBeCloseTo((b.x1 - b.x0) * s.unitBp, 3);
    expect(hi[1]).toBeCloseTo((b.y1 - b.y0) * s.unitBp, 3);
    expect(eps).toMatch(
      new RegExp(`\\n${-b.x0 === 0 ? 0 : (-b.x0).toFixed(5).replace(/0+$/, '')} [\\d.]+ translate\\n`),
    );
    const clipped = toEPS(s, { clip: true });
    expect(clipped).toContain(`%%BoundingBox: 0 0 ${Math.ceil(4 * s.unitBp)} ${Math.ceil(3 * s.unitBp)}\n`);
    expect(clipped).toContain('newpath 0 0 moveto 4 0 lineto 4 3 lineto 0 3 lineto closepath clip newpath\n');
  });

  it('TikZ: the bounding box is the picture box, as the TeX box is; clip: true clips to it', () => {
    const s = scene(overshoot);
    expect(toTikZ(s)).toContain('\\useasboundingbox (0,0) rectangle (4,3);\n');
    expect(toTikZ(s)).not.toContain('\\clip');
    expect(toTikZ(s, { clip: true })).toContain(
      '\\useasboundingbox (0,0) rectangle (4,3);\n\\clip (0,0) rectangle (4,3);\n',
    );
    expect(() => toTikZ(s, { clip: 'yes' as never })).toThrow(/options.clip must be true or false/);
  });

  it('check warns when the drawing reaches past the box, by how much on which side', () => {
    const w = figureWarnings(parse(overshoot).figures[0]);
    expect(w).toHaveLength(1);
    // (on the left the curve's stroke reaches out by half of 2pt only: within the tolerance of 1bp)
    expect(w[0].message).toMatch(
      /^the drawing reaches past the picture box \(bottom by 0\.0\d\d, right by 1\.\d\d\d, top by 0\.0\d\d \\PSunit\): TeX does not clip it/,
    );
    // a frame on the box edge sticks out by half its line width only: no warning
    expect(figureWarnings(parse(pic('\\PScline{0 0 4 0 4 3 0 3}')).figures[0])).toEqual([]);
  });
});

const gs = process.env.CI === 'true' || hasTool('gs');

describe.skipIf(!gs)('exported bounds in Ghostscript (the bbox device measures what is drawn)', () => {
  const dir = mkdtempSync(join(tmpdir(), 'pspictures-bounds-'));
  const drawn = (eps: string, name: string) => {
    const file = join(dir, `${name}.eps`);
    writeFileSync(file, eps);
    const r = spawnSync('gs', ['-q', '-dSAFER', '-dBATCH', '-dNOPAUSE', '-sDEVICE=bbox', file], { encoding: 'utf8' });
    expect(r.status, r.stderr).toBe(0);
    return /%%HiResBoundingBox: ([-\d.]+) ([-\d.]+) ([-\d.]+) ([-\d.]+)/.exec(r.stderr)!.slice(1).map(Number);
  };

  it('every example, and curves past their box: what is drawn lies within %%BoundingBox, which fits it closely', () => {
    const figures = {
      ...EXAMPLES,
      overshoot: parse(pic('\\setPSlinewidth{3pt}\\spline{0 0 1 2.9 2 0 3 2.9}\\PSline{0 0 4 0.3 0 0.6}')).figures[0],
    };
    for (const [name, figure] of Object.entries(figures)) {
      const eps = toEPS(resolve(figure), { margin: 0 });
      const declared = /%%HiResBoundingBox: 0 0 ([\d.]+) ([\d.]+)/.exec(eps)!.slice(1).map(Number);
      const [x0, y0, x1, y1] = drawn(eps, name);
      expect(x0, name).toBeGreaterThanOrEqual(-0.6);
      expect(y0, name).toBeGreaterThanOrEqual(-0.6);
      expect(x1, name).toBeLessThanOrEqual(declared[0] + 0.6);
      expect(y1, name).toBeLessThanOrEqual(declared[1] + 0.6);
      if (name === 'overshoot') {
        // no labels: the declared box is what is drawn, to the bbox device's resolution
        expect(x0).toBeLessThan(1.5);
        expect(y0).toBeLessThan(1.5);
        expect(x1).toBeGreaterThan(declared[0] - 1.5);
        expect(y1).toBeGreaterThan(declared[1] - 1.5);
      }
    }
  }, 120_000);

  it('clipped, nothing is drawn outside the picture box', () => {
    const s = scene(pic('\\setPSlinewidth{3pt}\\spline{0 0 1 2.9 2 0 3 2.9}\\RTX{far right}{3.9 1}'));
    const eps = toEPS(s, { clip: true });
    const [x0, y0, x1, y1] = drawn(eps, 'clipped');
    expect(x0).toBeGreaterThanOrEqual(-0.01);
    expect(y0).toBeGreaterThanOrEqual(-0.01);
    expect(x1).toBeLessThanOrEqual(4 * s.unitBp + 0.6);
    expect(y1).toBeLessThanOrEqual(3 * s.unitBp + 0.6);
  }, 60_000);
});
