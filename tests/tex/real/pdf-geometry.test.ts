/**
 * What the PDF back ends compute in TeX where dvips leaves it to PostScript, read back from the
 * content streams of pdfLaTeX: the unit's scale (72/72.27 of \PSunit in pt), line widths and
 * dashes in units, arcs as cubics of at most 45 degrees within 1e-4 of the radius, arrowheads (the
 * Scene's `arrowhead`), marks (circles of \PSmarkradius) and \rotateRTX's matrix; also with
 * coordinates near 32767, where TeX's fixed-point range ends.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { arrowhead } from '../../../src/figure/resolve-shapes.js';
import { compile, pagesDocument } from './engines.js';
import { contentOps, pageContents, type PdfOp } from './pdf-content.js';
import { toolsAvailable, workDir } from './tex-run.js';

const HAVE = toolsAvailable(['pdflatex']);
const PT = 72 / 72.27; // bp per pt
/** A length in pt as TeX holds it: a whole number of sp. */
const sp = (pt: number) => Math.round(pt * 65536) / 65536;
const U = sp(28.45274); // 1cm
const MILLI = sp(0.001 / PT); // 0.001bp

/** Pictures, each on its own page: [name, \PSunit in pt, body]. */
const PICTURES: [string, number, string][] = [
  ['unit and widths', U, '\\setPSlinewidth{2mm}\\PSline{0 0 1 1}\\setdash{3pt}\\PSline{1 0 2 1}\\nodashes'],
  ['arcs', U, '\\PSarc{-60 60}{2 1.5 1}\\PSarc{200 -100}{4 1.5 0.6}\\PSarc{0 400}{5 1.5 0.5}\\PSarc{30 30}{1 1 0.5}'],
  ['circles', U, '\\PScircle{1 1 0.8}\\PScircle{3.3 1.2 1.1}'],
  ['PostScript arcs', U, '\\PS{newpath 2 2 1 10 100 arc 2 2 0.5 100 10 arcn closepath stroke}'],
  ['long sweep', U, '\\PSarc{-10 1000}{2 2 1.5}'],
  [
    'arrows',
    U,
    '\\PSarrow{0 0 2.5 0}\\PSarrow{3 3 1 1.2}\\PSarrow{0.2 2.8 0.21 2.79}\\setPSarrowheadlength{12pt}\\PSarrow{4 0 5 2.5}',
  ],
  ['marks', U, '\\PSmark{1 1 2 1.5}\\PSmarkradius=3pt \\PSmark{3 1}'],
  ['turned labels', U, '\\rotateRTX{30}{a}{1 1}\\rotateRTX{-135}{b}{2 2}\\rotateRTX{90}{c}{3 1}'],
  // TeX's range: coordinates near 32767 units of 0.001bp
  [
    'large coordinates',
    MILLI,
    '\\PScircle{30000 30000 2000}\\PSarc{0 90}{-30000 -30000 2500}\\PSarrow{-32000 -32000 32000 32000}\\PSmark{-32767 32767}',
  ],
];

/** Each page's operators, and those of its picture's literal. */
let all: PdfOp[][] = [];
let ops: PdfOp[][] = [];
const dirs: (() => void)[] = [];

/** The ops of our literal: from its `q` (the unit's `cm` and the width's `w` follow) to its `Q`. */
function picture(all: PdfOp[]): PdfOp[] {
  for (let i = 0; i + 2 < all.length; i++) {
    if (all[i].op === 'q' && all[i + 1].op === 'cm' && all[i + 2].op === 'w') {
      let depth = 0;
      for (let j = i; j < all.length; j++) {
        if (all[j].op === 'q') depth++;
        if (all[j].op === 'Q' && --depth === 0) return all.slice(i, j + 1);
      }
    }
  }
  throw new Error('no picture in the page');
}
const nums = (o: PdfOp) => o.args.filter((a): a is number => typeof a === 'number');

/** The paths of a picture: each an array of [op, numbers] from its m to its painting operator. */
function paths(p: PdfOp[]): { ops: [string, number[]][]; paint: string }[] {
  const out: { ops: [string, number[]][]; paint: string }[] = [];
  let cur: [string, number[]][] = [];
  for (const o of p) {
    if (['m', 'l', 'c', 'h'].includes(o.op)) cur.push([o.op, nums(o)]);
    else if (['S', 'f', 'f*'].includes(o.op)) {
      out.push({ ops: cur, paint: o.op });
      cur = [];
    }
  }
  return out;
}

const bez = (p0: number[], c: number[], t: number): [number, number] => {
  const s = 1 - t;
  const k = [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t];
  return [
    k[0] * p0[0] + k[1] * c[0] + k[2] * c[2] + k[3] * c[4],
    k[0] * p0[1] + k[1] * c[1] + k[2] * c[3] + k[3] * c[5],
  ];
};

/**
 * Checks an arc read from the PDF: it starts at angle a1, ends at a1 + sweep, has
 * ceil(|sweep| / 45) cubics of equal angle, and every point of them lies within 1e-4 r of the
 * circle. Returns the largest radial deviation over r.
 */
function checkArc(arc: [string, number[]][], cx: number, cy: number, r: number, a1: number, sweep: number): number {
  const deg = Math.PI / 180;
  const [[first, p0], ...segs] = arc;
  expect(['m', 'l']).toContain(first);
  const at = (a: number) => [cx + r * Math.cos(a * deg), cy + r * Math.sin(a * deg)];
  const eps = 2e-5 * Math.max(1, Math.abs(cx) + r) + 1e-5; // TeX's printing of the coordinates
  expect(Math.hypot(p0[0] - at(a1)[0], p0[1] - at(a1)[1])).toBeLessThan(eps);
  const n = Math.max(0, Math.ceil(Math.abs(sweep) / 45 - 1e-9));
  const cubics = segs.filter(([op]) => op === 'c');
  expect(cubics.length).toBe(n);
  let worst = 0,
    prev = p0;
  cubics.forEach(([, c], i) => {
    const end = at(a1 + ((i + 1) * sweep) / n);
    expect(Math.hypot(c[4] - end[0], c[5] - end[1])).toBeLessThan(eps + 2e-4 * r); // the angle's last bit
    for (let t = 0.05; t < 1; t += 0.05) {
      const [x, y] = bez(prev, c, t);
      worst = Math.max(worst, Math.abs(Math.hypot(x - cx, y - cy) - r) / r);
    }
    prev = [c[4], c[5]];
  });
  expect(worst).toBeLessThan(1e-4 + eps / r);
  return worst;
}

describe.skipIf(!HAVE)('the PDF back ends compute in TeX what PostScript computes when it prints', () => {
  beforeAll(async () => {
    const { dir, remove } = workDir();
    dirs.push(remove);
    const pages = PICTURES.map(([, unit, body]) => ({
      body: `{\\PSunit=${unit}pt \\PSpicture{6\\PSunit}{3\\PSunit}${body}\\endPSpicture}`,
      w: 200,
      h: 100,
    }));
    const c = await compile('pdflatex', dir, 'geo', pagesDocument('pdflatex', pages));
    all = pageContents(c.pdf!).map(contentOps);
    ops = all.map(picture);
  }, 120_000);
  afterAll(() => dirs.forEach((r) => r()));
  const page = (name: string) => ops[PICTURES.findIndex(([n]) => n === name)];

  it('scales by \\PSunit in bp (72/72.27 of its pt), and sets widths and dashes in units', () => {
    const p = page('unit and widths');
    expect(nums(p[1])[0] / (U * PT)).toBeCloseTo(1, 7);
    expect(nums(p[1])).toEqual([nums(p[1])[0], 0, 0, nums(p[1])[0], 0, 0]);
    expect(nums(p[2])[0]).toBeCloseTo(0.5 / U, 8); // the default 0.5pt
    const w = p.filter((o) => o.op === 'w').map((o) => nums(o)[0]);
    expect(w[1]).toBeCloseTo(0.2, 6); // 2mm in cm
    const d = p.find((o) => o.op === 'd')!;
    expect(d.args.slice(1, 3)).toEqual([Number((3 / U).toFixed(8)), Number((3 / U).toFixed(8))]);
    expect(p.filter((o) => o.op === 'd').pop()!.args).toEqual(['[', ']', 0]); // \nodashes
  });

  it('draws \\PSarc as at most 45-degree cubics within 1e-4 of the radius, as PostScript sweeps', () => {
    const [a, b, c, d] = paths(page('arcs'));
    let worst = 0;
    worst = Math.max(worst, checkArc(a.ops, 2, 1.5, 1, -60, 120));
    worst = Math.max(worst, checkArc(b.ops, 4, 1.5, 0.6, 200, 60)); // -100 goes to 260
    worst = Math.max(worst, checkArc(c.ops, 5, 1.5, 0.5, 0, 400)); // beyond a turn: 9 cubics
    checkArc(d.ops, 1, 1, 0.5, 30, 0); // a1 = a2: the start point only
    expect(d.ops).toHaveLength(1);
    console.log(`arcs: largest radial deviation ${worst.toExponential(2)} of the radius`);
  });

  it('draws \\PScircle as 8 cubics, closed; long sweeps as many cubics', () => {
    const [a, b] = paths(page('circles'));
    checkArc(a.ops, 1, 1, 0.8, 0, 360);
    expect(a.ops.at(-1)![0]).toBe('h');
    checkArc(b.ops, 3.3, 1.2, 1.1, 0, 360);
    const [long] = paths(page('long sweep'));
    checkArc(long.ops, 2, 2, 1.5, -10, 1010); // 23 cubics
  });

  it("draws \\PS's arc and arcn (clockwise), a line joining them", () => {
    const [p] = paths(page('PostScript arcs'));
    const arcn = p.ops.findIndex(([op], i) => i > 0 && op === 'l');
    checkArc(p.ops.slice(0, arcn), 2, 2, 1, 10, 90);
    checkArc(p.ops.slice(arcn, -1), 2, 2, 0.5, 100, -90);
    expect(p.ops.at(-1)![0]).toBe('h');
  });

  it("computes each arrowhead as the Scene's arrowhead, the shaft ending at its base", () => {
    const ps = paths(page('arrows'));
    const arrows: [number, number, number, number, number][] = [
      [0, 0, 2.5, 0, 5 / U],
      [3, 3, 1, 1.2, 5 / U],
      [0.2, 2.8, 0.21, 2.79, 5 / U],
      [4, 0, 5, 2.5, 12 / U],
    ];
    arrows.forEach(([x1, y1, x2, y2, L], i) => {
      const shaft = ps[2 * i],
        head = ps[2 * i + 1];
      const want = arrowhead(x1, y1, x2, y2, L);
      expect(shaft.paint).toBe('S');
      expect(head.paint).toBe('f');
      const corners = head.ops.filter(([op]) => op !== 'h').flatMap(([, n]) => n);
      expect(corners).toHaveLength(6);
      // TeX's fixed point: the tip's 2^-16 and the head's length times the unit vector
      corners.forEach((v, k) => expect(Math.abs(v - want.corners[k]), `arrow ${i}`).toBeLessThan(5e-5));
      expect(shaft.ops[0][1]).toEqual([x1, y1]);
      if (want.shaft) {
        expect(shaft.ops).toHaveLength(2);
        shaft.ops[1][1].forEach((v, k) => expect(Math.abs(v - want.base[k])).toBeLessThan(5e-5));
      } else expect(shaft.ops).toHaveLength(1); // shorter than its head: no shaft
    });
  });

  it('fills each mark as a circle of \\PSmarkradius, the marks of a list in one path', () => {
    const [two, one] = paths(page('marks'));
    expect(two.paint).toBe('f');
    const r = (2 * 0.5) / U; // 2 \PSlinewidth
    const first = two.ops.slice(0, 9),
      second = two.ops.slice(9);
    expect(second[0][0]).toBe('m');
    checkArc(first, 1, 1, r, 0, 360);
    checkArc(second, 2, 1.5, r, 0, 360);
    checkArc(one.ops, 3, 1, 3 / U, 0, 360);
  });

  it("turns \\rotateRTX's box clockwise with [cos -sin sin cos]", () => {
    // the rotations among the page's matrices (not the translations pdfTeX adds)
    const m = all[PICTURES.findIndex(([n]) => n === 'turned labels')]
      .filter((o) => o.op === 'cm')
      .map(nums)
      .filter((n) => Math.abs(n[0] * n[0] + n[1] * n[1] - 1) < 1e-6 && n[1] !== 0);
    const want = [30, -135, 90].map((a) => {
      const t = (a * Math.PI) / 180;
      return [Math.cos(t), -Math.sin(t), Math.sin(t), Math.cos(t), 0, 0];
    });
    expect(m).toHaveLength(3);
    want.forEach((w, i) => w.forEach((v, k) => expect(Math.abs(m[i][k] - v)).toBeLessThan(2e-8)));
    expect(m[2]).toEqual([0, -1, 1, 0, 0, 0]); // 90 degrees exactly
  });

  it("stays within TeX's range with coordinates near 32767", () => {
    const [circle, arc, shaft, head, mark] = paths(page('large coordinates'));
    const rel = (worst: number) => expect(worst).toBeLessThan(1e-4);
    rel(checkArc(circle.ops, 30000, 30000, 2000, 0, 360));
    rel(checkArc(arc.ops, -30000, -30000, 2500, 0, 90));
    const L = 5 / MILLI; // 10 \PSlinewidth = 5pt, in units of 0.001bp
    const want = arrowhead(-32000, -32000, 32000, 32000, L);
    head.ops
      .filter(([op]) => op !== 'h')
      .flatMap(([, n]) => n)
      .forEach((v, k) => expect(Math.abs(v - want.corners[k])).toBeLessThan(0.02));
    expect(shaft.ops).toHaveLength(2);
    checkArc(mark.ops, -32767, 32767, 1 / MILLI, 0, 360);
  });
});
