import { describe, it, expect } from 'vitest';
import { resolve } from '../../src/figure/resolve.js';
import { Verb, VERB_ARITY } from '../../src/figure/scene.js';
import type { Scene, ScenePath, SceneLabel } from '../../src/figure/scene.js';
import { spline } from '../../src/spline/index.js';
import { ARROWHEAD_HALF_WIDTH, TEX_MARK_SIDE } from '../../src/figure/resolve-shapes.js';
import { labelBody } from '../../src/figure/resolve-labels.js';
import type { Figure, Item } from '../../src/figure/types.js';
import { EXAMPLES, style } from '../export/examples.js';
import { randomFigure } from '../export/random-figures.js';
import { mulberry32 } from '../export/exact-number.js';

const paths = (s: Scene) => s.elements.filter((e): e is ScenePath => e.type === 'path');
const labels = (s: Scene) => s.elements.filter((e): e is SceneLabel => e.type === 'label');
const one = (items: Item[], unit = { value: 1, unit: 'bp' as const }): Figure => ({
  version: 1,
  width: { value: 10, unit: 'PSunit' },
  height: { value: 10, unit: 'PSunit' },
  unit,
  origin: [0, 0],
  items,
});

describe('resolve: the manual', () => {
  it('the dirty trick: a gray region from \\PS code, then two splines as the manual printed them', () => {
    const s = resolve(EXAMPLES.dirtyTrick);
    const [region, a, b] = paths(s);
    expect(paths(s)).toHaveLength(3);
    expect(region.fill).toEqual({ gray: 0.8, rule: 'nonzero' });
    expect(region.stroke).toBeNull();
    expect(Array.from(region.verbs)).toEqual([Verb.Move, Verb.Curve, Verb.Curve, Verb.Curve]);
    expect(Array.from(region.coords.slice(0, 8))).toEqual([3, 2, 3.47609, 2.988, 3.16669, 4.95839, 4, 5]);
    expect(a.fill).toBeNull();
    expect(a.stroke?.gray).toBe(0); // the gray did not leak out of gsave ... grestore
    expect(Array.from(a.coords)).toEqual(Array.from(spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]).data));
    // the manual's listing, within the package's fixed-point error
    const manual = [0, 1, 1.26195, 1.006, 2.52391, 1.012, 3, 2, 3.47609, 2.988, 3.16669, 4.95839, 4, 5];
    manual.forEach((v, i) => expect(Math.abs(a.coords[i] - v)).toBeLessThan(2e-4));
    expect(Array.from(b.coords)).toEqual(Array.from(spline([10, 3, 8, 2, 3, 2, 0, 3]).data));
    expect(s.warnings).toEqual([]);
  });

  it('\\def\\stroke{\\PS{gsave 1 setgray fill grestore}}: a white disk and a white rectangle, not stroked', () => {
    const s = resolve(EXAMPLES.whiteCover);
    const [, disk, rect, ring] = paths(s);
    expect(disk.fill).toEqual({ gray: 1, rule: 'nonzero' });
    expect(disk.stroke).toBeNull();
    expect(Array.from(disk.verbs)).toEqual([Verb.Arc, Verb.Close]);
    expect(Array.from(disk.coords)).toEqual([0, 0, 1, 0, 360]);
    expect(rect.fill?.gray).toBe(1);
    expect(rect.stroke).toBeNull();
    // fill then stroke of the same path is one ScenePath with both
    expect(ring.fill?.gray).toBe(0.8);
    expect(ring.stroke?.gray).toBe(0);
  });

  it("\\llcoords: a second coordinate system is translated into the figure's", () => {
    const s = resolve(EXAMPLES.closedSplines);
    const curves = paths(s).filter((p) => p.role === 'curve');
    expect(curves).toHaveLength(2);
    const hex = [1, 0, 0.5, 0.866, -0.5, 0.866, -1, 0, -0.5, -0.866, 0.5, -0.866].map((v, i) =>
      i % 2 === 0 ? v + 3 : v,
    );
    expect(Array.from(curves[1].coords)).toEqual(Array.from(spline(hex, { kind: 'closed' }).data));
    expect(curves[1].verbs[curves[1].verbs.length - 1]).toBe(Verb.Close);
    expect(s.box).toEqual({ x: -1, y: -1, width: 6, height: 2 });
    expect(s.unitBp).toBeCloseTo(72 / 2.54, 3);
    // marks: 4 PS marks at the points of the first, 6 TeX marks at the (translated) second
    const ps = paths(s).filter((p) => p.role === 'psmark');
    const tex = paths(s).filter((p) => p.role === 'texmark');
    expect(ps.map((p) => [p.coords[0], p.coords[1]])).toEqual([
      [1, 0],
      [0, 1],
      [-1, 0],
      [0, -1],
    ]);
    expect(tex).toHaveLength(6);
    expect(tex[0].coords[0] + tex[0].coords[2]).toBeCloseTo(2 * 4, 12); // centred on x = 1 + 3
  });

  it('\\putPSmarks on a \\dspline marks every point of its list, the two guides included', () => {
    const s = resolve(
      one([
        {
          type: 'spline',
          kind: 'directed',
          parameterization: 'uniform',
          points: [1, 1, 2, 3, 4, 1],
          guides: [0, -1, 5, 0],
          style: style({ marks: 'ps' }),
        },
      ]),
    );
    const ps = paths(s).filter((p) => p.role === 'psmark');
    // list order, as \\dspline{0 -1 1 1 2 3 4 1 5 0} reads it and as pspictures.sty marks it
    expect(ps.map((p) => [p.coords[0], p.coords[1]])).toEqual([
      [0, -1],
      [1, 1],
      [2, 3],
      [4, 1],
      [5, 0],
    ]);
  });

  it('line widths, mark radius and TeX mark size are TeX dimensions in picture units', () => {
    const s = resolve(EXAMPLES.closedSplines);
    const unitPt = 72.27 / 2.54;
    const curve = paths(s)[0];
    expect(curve.stroke?.width).toBeCloseTo(0.5 / unitPt, 5);
    const mark = paths(s).find((p) => p.role === 'psmark')!;
    expect(mark.coords[2]).toBeCloseTo(1 / unitPt, 5);
    expect(Array.from(mark.verbs)).toEqual([Verb.Arc, Verb.Close]);
    const tex = paths(s).find((p) => p.role === 'texmark')!;
    expect(tex.coords[2] - tex.coords[0]).toBeCloseTo((TEX_MARK_SIDE * 0.5) / unitPt, 5);
    expect(tex.fill?.gray).toBe(0);
    const sq = resolve(EXAMPLES.square);
    expect(paths(sq)[0].stroke?.width).toBeCloseTo(2 / 5, 4); // 2mm in units of 5mm
  });

  it('\\PSarrow: shaft to the base of a filled triangle of the arrowhead length, half-width a third', () => {
    const s = resolve(EXAMPLES.sine);
    const [shaft, head] = paths(s);
    const lw = paths(s)[0].stroke!.width;
    const L = 10 * lw;
    expect(lw).toBeCloseTo(0.5 / (72.27 / 2.54), 6);
    expect(head.role).toBe('arrowhead');
    expect(head.fill?.gray).toBe(0);
    expect(head.stroke).toBeNull();
    expect(Array.from(head.verbs)).toEqual([Verb.Move, Verb.Line, Verb.Line, Verb.Close]);
    const c = head.coords;
    expect([c[0], c[1]]).toEqual([7, 0]);
    expect(c[2]).toBeCloseTo(7 - L, 12);
    expect(c[3]).toBeCloseTo(L * ARROWHEAD_HALF_WIDTH, 12);
    expect(c[5]).toBeCloseTo(-L * ARROWHEAD_HALF_WIDTH, 12);
    expect(shaft.stroke).not.toBeNull();
    expect(shaft.coords[2]).toBeCloseTo(7 - L, 12);
    // an explicit head length, on a slanted arrow
    const t = resolve(EXAMPLES.labels);
    const h = paths(t).find((p) => p.role === 'arrowhead')!;
    const L2 = 8 / (72.27 / 2.54); // TeX's sp arithmetic: within 1e-6
    const bx = (h.coords[2] + h.coords[4]) / 2;
    const by = (h.coords[3] + h.coords[5]) / 2;
    expect(Math.hypot(5 - bx, 3.5 - by)).toBeCloseTo(L2, 6);
    expect(Math.hypot(h.coords[2] - h.coords[4], h.coords[3] - h.coords[5])).toBeCloseTo((2 * L2) / 3, 6);
  });

  it('labels: anchors from \\LTX \\RTX \\CTX \\TX glue, \\rotateRTX on its baseline', () => {
    const l = labels(resolve(EXAMPLES.labels));
    expect(l.map((x) => [x.anchor, x.baseline, x.rotate])).toEqual([
      ['end', 'middle', 0],
      ['start', 'middle', 0],
      ['middle', 'middle', 0],
      ['start', 'baseline', 30],
    ]);
    expect(l[1].text).toBe('α²');
    const z = labels(resolve(EXAMPLES.sine));
    expect(z[0].anchor).toBe('start');
    expect(z[0].text).toBe('x');
    const sq = labels(resolve(EXAMPLES.square))[0];
    expect(sq.anchor).toBe('middle');
    expect(labelBody(sq.tex)).toBe('\\sl Square');
    const t = (text: string) =>
      labels(resolve(one([{ type: 'label', align: 'zero', text, x: 1, y: 2, style: style() }])))[0];
    expect(t('\\hss x').anchor).toBe('end');
    expect(t('x').anchor).toBe('start');
  });
});

describe('resolve: the path machine', () => {
  it('\\subpaths and \\longpath build one path; \\PS paints it with eofill and a dashed stroke', () => {
    const s = resolve(EXAMPLES.subpaths);
    const [p] = paths(s);
    expect(paths(s)).toHaveLength(1);
    expect(Array.from(p.verbs)).toEqual([
      Verb.Move,
      Verb.Line,
      Verb.Line,
      Verb.Line,
      Verb.Curve,
      Verb.Curve,
      Verb.Move,
      Verb.Line,
      Verb.Line,
      Verb.Close,
    ]);
    expect(p.fill).toEqual({ gray: 0.5, rule: 'evenodd' });
    expect(p.stroke).toEqual({ width: 2, dash: [0.1, 0.05], gray: 0 });
    expect(p.item).toBe(4);
    const raw = s.elements.find((e) => e.type === 'raw');
    expect(raw).toMatchObject({ type: 'raw', code: '0.2 0.2 moveto (hello) show', item: 5 });
    expect(s.warnings).toHaveLength(1);
    expect(s.warnings[0].message).toMatch(/PostScript and EPS only/);
  });

  it('\\PS code that fails (no current point, stack underflow) is raw, and leaves the machine as it was', () => {
    for (const code of ['newpath 1 2 lineto stroke', 'moveto', '0 0 moveto 1 1 lineto 5', '[1 2] setgray']) {
      const s = resolve(
        one([
          { type: 'polyline', closed: false, points: [0, 0, 1, 1], style: style({ stroke: false }) },
          { type: 'ps', code, style: style() },
          { type: 'ps', code: 'stroke', style: style() },
        ]),
      );
      expect(s.elements.map((e) => e.type)).toEqual(['raw', 'path']);
      expect(Array.from((s.elements[1] as ScenePath).coords)).toEqual([0, 0, 1, 1]);
    }
  });

  it('\\PS code with a number beyond a double (1e400) is raw, so every back end can still print the Scene', () => {
    for (const code of [
      'newpath 0 0 moveto 1e400 0 lineto stroke',
      '1e999 setlinewidth',
      'newpath 0 0 -1e400 0 360 arc fill',
    ]) {
      const s = resolve(
        one([
          { type: 'ps', code, style: style() },
          { type: 'polyline', closed: false, points: [0, 0, 1, 1], style: style() },
        ]),
      );
      expect(
        s.elements.map((e) => e.type),
        code,
      ).toEqual(['raw', 'path']);
      expect(s.warnings[0].message).toMatch(/PostScript and EPS only/);
      for (const p of paths(s)) {
        expect(p.coords.every(Number.isFinite)).toBe(true);
        expect(Number.isFinite(p.stroke!.width)).toBe(true);
      }
    }
  });

  it('arc, arcn, rlineto, rcurveto, closepath and setlinewidth run on the machine', () => {
    const s = resolve(
      one([
        {
          type: 'ps',
          code: '% a comment\nnewpath 1 1 moveto 1 0 rlineto 0 1 1 1 1 0 rcurveto closepath 3 setlinewidth stroke',
          style: style(),
        },
        { type: 'ps', code: 'newpath 5 5 2 90 0 arcn 0.25 setgray fill', style: style() },
        { type: 'polyline', closed: false, points: [0, 0, 1, 0], style: style() },
        {
          type: 'polyline',
          closed: false,
          points: [0, 0, 2, 0],
          style: style({ lineWidth: { value: 2, unit: 'bp' } }),
        },
      ]),
    );
    const [a, b, c, d] = paths(s);
    expect(Array.from(a.coords)).toEqual([1, 1, 2, 1, 2, 2, 3, 2, 3, 1]);
    expect(a.verbs[a.verbs.length - 1]).toBe(Verb.Close);
    expect(a.stroke?.width).toBe(3);
    expect(Array.from(b.verbs)).toEqual([Verb.ArcN]);
    expect(b.fill?.gray).toBe(0.25);
    expect(c.stroke?.width).toBe(3); // \PS's setlinewidth stays until the style changes
    expect(c.stroke?.gray).toBe(0.25); // and so does its setgray
    expect(d.stroke?.width).toBeCloseTo(2, 4); // 2bp, through TeX's scaled points
  });

  it('a bad item becomes a warning, not an exception', () => {
    const s = resolve(
      one([
        { type: 'arrow', points: [1, 1, 1, 1], style: style() },
        { type: 'spline', kind: 'natural', parameterization: 'uniform', points: [1], style: style() },
        { type: 'spline', kind: 'directed', parameterization: 'uniform', points: [0, 0, 1, 1, 2, 0], style: style() },
        { type: 'polyline', closed: false, points: [0, 0, 1, 1], style: style() },
      ]),
    );
    expect(s.warnings.map((w) => w.item)).toEqual([0, 1, 2]);
    expect(paths(s)).toHaveLength(1);
    expect(() => resolve({} as Figure)).toThrow(TypeError);
  });
});

describe('resolve: seeded random figures', () => {
  it('every path is well formed, finite, in the order of its items', () => {
    const rnd = mulberry32(42);
    for (let n = 0; n < 300; n++) {
      const f = randomFigure(rnd);
      const s = resolve(f);
      let last = -1;
      for (const e of s.elements) {
        expect(e.item).toBeGreaterThanOrEqual(last);
        last = e.item;
        if (e.type !== 'path') continue;
        let need = 0;
        for (const v of e.verbs) need += VERB_ARITY[v];
        expect(need).toBe(e.coords.length);
        for (const v of e.coords) expect(Number.isFinite(v)).toBe(true);
        expect(e.fill !== null || e.stroke !== null).toBe(true);
      }
      // every spline item's curve is spline() of its (translated) points
      f.items.forEach((item, i) => {
        if (item.type !== 'spline' || !item.style.stroke || !item.style.newpath || item.style.connect) return;
        const p = paths(s).find((q) => q.item === i && q.role === 'curve')!;
        const dx = item.origin ? f.origin[0] - item.origin[0] : 0;
        const dy = item.origin ? f.origin[1] - item.origin[1] : 0;
        const pts =
          item.kind === 'directed'
            ? [...item.guides!.slice(0, 2), ...item.points, ...item.guides!.slice(2)]
            : item.points;
        const want = spline(
          pts.map((v, k) => v + (k % 2 === 0 ? dx : dy)),
          { kind: item.kind, parameterization: item.parameterization },
        ).data;
        expect(Array.from(p.coords)).toEqual(Array.from(want));
      });
    }
  });
});
