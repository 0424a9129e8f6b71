/**
 * pspictures.sty in real TeX on hand-written input: the manual's worked example to the digit,
 * the manual's examples with tex, etex and latex, the splines TeX solves against our solver,
 * long splines under e-TeX, large coordinates, and the package's error messages.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { spline } from '../../../src/spline/index.js';
import { MANUAL_EXAMPLES, WORKED } from './manual-examples.js';
import { curveData, curves, latexPage, maxDiff, mulberry32, plainPage, specials, texTolerance } from './special.js';
import { dvips, ghostscript, runTex, runTexCollectingErrors, toolsAvailable, workDir, type Engine } from './tex-run.js';

const HAVE = toolsAvailable(['tex', 'etex', 'latex', 'dvips', 'gs']);
const dirs: Array<() => void> = [];
afterAll(() => dirs.forEach((r) => r()));

/** Compiles a body on one page with `engine`, dvips, and returns the specials' PostScript. */
async function compile(engine: Engine, body: string, w = 600, h = 400): Promise<string[]> {
  const { dir, remove } = workDir();
  dirs.push(remove);
  const src = engine === 'latex' ? latexPage(body, w, h) : plainPage(body, w, h);
  const r = await runTex(engine, dir, 'fig', src);
  if (!r.ok) throw new Error(`${engine} failed:\n${r.errors}`);
  return specials(await dvips(dir, 'fig'));
}

const norm = (s: string) => s.replace(/\s+/g, ' ').trim();
const engines: Engine[] = ['tex', 'etex', 'latex'];

describe.skipIf(!HAVE)('pspictures.sty in real TeX', () => {
  it.each(engines)("the manual's worked example gives the printed digits (%s)", async (engine) => {
    const [code] = await compile(
      engine,
      `{\\PSoriginalarithmetic\\PSunit=1cm \\PSpicture{10\\PSunit}{5\\PSunit}${WORKED.tex}\\endPSpicture}`,
    );
    expect(norm(code)).toContain(WORKED.printed);
    // one special per picture: the unit, the line width, then the paths
    expect(norm(code).startsWith('28.45274 72 mul 72.27 div dup scale 0.5 28.45274 div setlinewidth newpath')).toBe(
      true,
    );
  });

  it('by default computes the worked example more precisely: within 6e-5 of the exact spline', async () => {
    const [code] = await compile('tex', `{\\PSunit=1cm \\PSpicture{10\\PSunit}{5\\PSunit}${WORKED.tex}\\endPSpicture}`);
    const [a, b] = curves(code);
    expect(maxDiff(curveData(a), spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]).data)).toBeLessThan(6e-5);
    expect(maxDiff(curveData(b), spline([10, 3, 8, 2, 3, 2, 0, 3]).data)).toBeLessThan(6e-5);
    // and within 2.3e-4 of the manual's digits (the exact values are up to 2.22e-4 from them)
    const printed = curves(WORKED.printed);
    expect(maxDiff(curveData(a), curveData(printed[0]))).toBeLessThan(2.3e-4);
    expect(maxDiff(curveData(b), curveData(printed[1]))).toBeLessThan(2.3e-4);
  });

  it.each(engines)("compiles every example of the manual; TeX's splines are the solver's (%s)", async (engine) => {
    const body = MANUAL_EXAMPLES.map((e) => e.tex).join('\n\\vfill\\eject\n');
    const codes = await compile(engine, body);
    expect(codes.length).toBe(MANUAL_EXAMPLES.length);
    // closed splines: the two \cspline
    const closed = curves(codes[0]);
    expect(closed.length).toBe(2);
    const c1 = spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed' }).data;
    expect(maxDiff(curveData(closed[0]), c1)).toBeLessThan(3e-4);
    const hex = [1, 0, 0.5, 0.866, -0.5, 0.866, -1, 0, -0.5, -0.866, 0.5, -0.866];
    expect(maxDiff(curveData(closed[1]), spline(hex, { kind: 'closed' }).data)).toBeLessThan(3e-4);
    // sine and cosine
    const sine = Array.from({ length: 10 }, (_, k) =>
      [(k * 2 * Math.PI) / 9, Math.sin((k * 2 * Math.PI) / 9)].map((v) => Number(v.toFixed(4))),
    ).flat();
    expect(maxDiff(curveData(curves(codes[1])[0]), spline(sine).data)).toBeLessThan(3e-4);
    const cos = Array.from({ length: 10 }, (_, k) =>
      [(k * 2 * Math.PI) / 9, Math.cos((k * 2 * Math.PI) / 9)].map((v) => Number(v.toFixed(4))),
    ).flat();
    const [nat, dir] = curves(codes[2]);
    expect(maxDiff(curveData(nat), spline(cos).data)).toBeLessThan(3e-4);
    const dcoords = [-1, 1, ...cos.slice(0, 8), ...cos.slice(-2), 7.2832, 1];
    expect(maxDiff(curveData(dir), spline(dcoords, { kind: 'directed' }).data)).toBeLessThan(3e-4);
    expect(codes[2]).toContain('setdash');
    // the square: a 2mm line in 5mm units
    expect(norm(codes[3])).toContain('5.69054 14.22636 div setlinewidth');
    // dirty trick: the \PS code verbatim, then the two splines
    expect(norm(codes[4])).toContain('gsave 0.8 setgray fill grestore');
    expect(curves(codes[4]).length).toBe(3);
    // lines and arcs, the white cover
    expect(norm(codes[5])).toContain('2.0 0.0 1.0 -60.0 60.0 arc');
    expect(norm(codes[5])).toContain('6.0 0.0 1.0 0 360 arc closepath gsave 1 setgray fill grestore');
  });

  it('random natural, closed and directed splines agree with the solver (tex and etex)', async () => {
    const rnd = mulberry32(20261213);
    const cases: { kind: 'natural' | 'closed' | 'directed'; coords: number[] }[] = [];
    for (let i = 0; i < 60; i++) {
      const kind = (['natural', 'closed', 'directed'] as const)[i % 3];
      const n = 3 + Math.floor(rnd() * 30) + (kind === 'directed' ? 2 : 0);
      const scale = [1, 10, 100, 1000, 30000][Math.floor(rnd() * 5)];
      const coords = Array.from({ length: 2 * n }, () => Number(((rnd() - 0.3) * scale).toFixed(4)));
      cases.push({ kind, coords });
    }
    const cmd = { natural: '\\spline', closed: '\\cspline', directed: '\\dspline' } as const;
    const body = `{\\PSpicture{100bp}{100bp}\n${cases.map((c) => `${cmd[c.kind]}{${c.coords.join(' ')}}`).join('\n')}\n\\endPSpicture}`;
    let worst = 0,
      worstAbs = 0,
      worstRel = 0;
    for (const engine of ['tex', 'etex'] as const) {
      const got = curves((await compile(engine, body))[0]);
      expect(got.length).toBe(cases.length);
      cases.forEach((c, i) => {
        const want = spline(c.coords, { kind: c.kind }).data;
        const err = maxDiff(curveData(got[i]), want);
        worst = Math.max(worst, err / texTolerance(c.coords));
        const big = Math.max(...c.coords.map(Math.abs));
        if (big <= 10) worstAbs = Math.max(worstAbs, err);
        else worstRel = Math.max(worstRel, err / big);
      });
    }
    console.log(
      `random splines: worst error / tolerance = ${worst.toFixed(3)}; largest error ${worstAbs.toExponential(2)} (coordinates up to 10), ${worstRel.toExponential(2)} of the largest coordinate (beyond)`,
    );
    expect(worst).toBeLessThan(1);
    // the original's one-digit factors: within about 4 times the tolerance (documented)
    const orig = curves((await compile('tex', body.replace('{\\PSpicture', '{\\PSoriginalarithmetic\\PSpicture')))[0]);
    let worstOrig = 0;
    cases.forEach((c, i) => {
      worstOrig = Math.max(
        worstOrig,
        maxDiff(curveData(orig[i]), spline(c.coords, { kind: c.kind }).data) / texTolerance(c.coords),
      );
    });
    console.log(`random splines, \\PSoriginalarithmetic: worst error / tolerance = ${worstOrig.toFixed(3)}`);
    expect(worstOrig).toBeGreaterThan(worst);
    expect(worstOrig).toBeLessThan(6);
  });

  it("e-TeX solves a spline of 400 points (etex and latex); Knuth's tex says it has no room", async () => {
    const pts = Array.from({ length: 400 }, (_, i) => [i / 10, Math.sin(i / 15) * 5])
      .flat()
      .map((v) => Number(v.toFixed(4)));
    const lines: string[] = [];
    for (let i = 0; i < pts.length; i += 16) lines.push(pts.slice(i, i + 16).join(' '));
    for (const [cmd, kind] of [
      ['\\spline', 'natural'],
      ['\\cspline', 'closed'],
    ] as const) {
      const body = `{\\PSpicture{100bp}{100bp}\n${cmd}{${lines.join('\n')}}\n\\endPSpicture}`;
      for (const engine of ['etex', 'latex'] as const) {
        const [c] = curves((await compile(engine, body))[0]);
        expect(c.segs.length / 6).toBe(kind === 'closed' ? 400 : 399);
        expect(maxDiff(curveData(c), spline(pts, { kind }).data)).toBeLessThan(texTolerance(pts));
      }
      const { dir, remove } = workDir();
      dirs.push(remove);
      const r = await runTexCollectingErrors('tex', dir, 'big', plainPage(body, 100, 100));
      expect(r.errors).toMatch(/PSpictures: \\c?spline with 400 points: this TeX has room for \d+/);
    }
  });

  it("Knuth's tex handles the original's limit of about 50 points", async () => {
    const pts = Array.from({ length: 50 }, (_, i) => [i, (i * 7) % 5]).flat();
    const [c] = curves(
      (
        await compile(
          'tex',
          `{\\PSpicture{100bp}{100bp}\\spline{${pts.join(' ')}}\\cspline{${pts.join(' ')}}\\endPSpicture}`,
        )
      )[0],
    );
    expect(maxDiff(curveData(c), spline(pts).data)).toBeLessThan(texTolerance(pts));
  });

  it.each(['tex', 'latex'] as const)('gives clear errors (%s)', async (engine) => {
    const body = [
      '\\spline{0 0 1 1 2}',
      '{\\PSpicture{10bp}{10bp}\\spline{0 0 1 1 2}\\endPSpicture}',
      '{\\PSpicture{10bp}{10bp}\\cspline{0 0 1 1}\\endPSpicture}',
      '{\\PSpicture{10bp}{10bp}\\PSline{0 0}\\endPSpicture}',
      '{\\PSpicture{10bp}{10bp}\\PSarrow{1 2 1 2}\\endPSpicture}',
      '{\\PSpicture{10bp}{10bp}\\spline{0 0 1 1 2 40000}\\endPSpicture}',
      '{\\PSpicture{10bp}{10bp}\\dspline{0 0 1 1 2 2}\\endPSpicture}',
    ].join('\n');
    const { dir, remove } = workDir();
    dirs.push(remove);
    const r = await runTexCollectingErrors(
      engine,
      dir,
      'err',
      engine === 'latex' ? latexPage(body, 100, 100) : plainPage(body, 100, 100),
    );
    const msgs = r.errors.split('\n').filter((l) => l.startsWith('! PSpictures:'));
    expect(msgs).toEqual([
      '! PSpictures: \\spline used outside \\PSpicture.',
      '! PSpictures: \\spline needs an even number of coordinates (got 5).',
      '! PSpictures: \\cspline needs at least 3 points (got 4 coordinates).',
      '! PSpictures: \\PSline needs at least 2 points (got 2 coordinates).',
      '! PSpictures: \\PSarrow of length zero.',
      '! PSpictures: a coordinate beyond 32767 (2^15-1).',
      '! PSpictures: \\dspline needs at least 4 points (got 6 coordinates).',
    ]);
  });

  it('accepts coordinates up to 32767 and keeps them within 3e-5 of the largest', async () => {
    const pts = [0, 0, 32767, 100, -32767, 20000, 12345.678, -32000, 30000, 30000];
    const [code] = await compile(
      'tex',
      `{\\PSunit=0.001bp \\PSpicture{100bp}{100bp}\\spline{${pts.join(' ')}}\\PSline{${pts.join(' ')}}\\endPSpicture}`,
    );
    const [c] = curves(code);
    expect(maxDiff(curveData(c), spline(pts).data)).toBeLessThan(texTolerance(pts));
    expect(norm(code)).toContain(
      '0.0 0.0 moveto 32767.0 100.0 lineto -32767.0 20000.0 lineto 12345.67798 -32000.0 lineto 30000.0 30000.0 lineto stroke',
    );
  });

  it.each(['tex', 'latex'] as const)('the picture is a box of exactly its size, labels or not (%s)', async (engine) => {
    const pic = `\\PSunit=1cm \\PSpicture{3\\PSunit}{2\\PSunit}\\llcoords{-1 -1}\\LTX{left}{-2 5}\\RTX{right}{0 0}\\CTX{$\\sum$}{1 1}
\\TX{\\hss x\\hss}{0 -3}\\rotateRTX{30}{turned}{0 0}\\putTeXmarks\\PSline{0 0 1 1}\\TeXmark{-1 -1}\\endPSpicture`;
    const env =
      engine === 'latex'
        ? `\\setbox2=\\hbox{\\begin{PSpicture}{1cm}{1cm}\\PSline{0 0 1 1}\\end{PSpicture}}\\message{[env \\the\\wd2,\\the\\ht2,\\the\\dp2]}`
        : '';
    const body = `\\setbox0=\\hbox{${pic}}\\message{[box \\the\\wd0,\\the\\ht0,\\the\\dp0]}${env}\\box0`;
    const { dir, remove } = workDir();
    dirs.push(remove);
    const r = await runTex(
      engine,
      dir,
      'box',
      engine === 'latex' ? latexPage(body, 200, 200) : plainPage(body, 200, 200),
    );
    if (!r.ok) throw new Error(r.errors);
    expect(r.log.replace(/\n/g, '')).toContain('[box 85.35823pt,56.90549pt,0.0pt]');
    if (engine === 'latex') expect(r.log.replace(/\n/g, '')).toContain('[env 28.45274pt,28.45274pt,0.0pt]');
    // the special sits at the box's lower-left corner: the \\llcoords translate comes first
    const [code] = specials(await dvips(dir, 'box'));
    expect(norm(code)).toMatch(/setlinewidth 1\.0 1\.0 translate newpath 0\.0 0\.0 moveto 1\.0 1\.0 lineto stroke$/);
  });

  it('\\llcoords in a group: the translation is PostScript state, so the next \\llcoords moves from it', async () => {
    // {\llcoords{1 1}}\llcoords{2 2}: translate by -1 -1, then by -1 -1 more (to 2 2), not -2 -2
    const [code] = await compile(
      'tex',
      '{\\PSpicture{4bp}{3bp}{\\llcoords{1 1}\\PSline{1 1 2 2}}\\llcoords{2 2}\\PSline{2 2 3 3}\\RTX{\\vrule}{2 2}\\endPSpicture}',
    );
    const translates = [...norm(code).matchAll(/(-?[\d.]+) (-?[\d.]+) translate/g)].map((m) => [
      Number(m[1]),
      Number(m[2]),
    ]);
    expect(translates).toEqual([
      [-1, -1],
      [-1, -1],
    ]);
  });

  it('subpaths: \\longpath joins the curves with lineto into one path', async () => {
    const [code] = await compile(
      'tex',
      `{\\PSpicture{4bp}{3bp}\\subpaths\\PS{newpath}\\longpath{0.5 0.5}\\PSline{1 0.5 3.5 0.5}
\\spline{3.5 1 2 2.5 0.5 1}\\PScline{1 2 2 2 2 3}\\shortpaths\\PScline{1.5 1 2.5 1 2 1.8}
\\PS{gsave 0.5 setgray eofill grestore stroke}\\normalpaths\\PSline{0 0 1 1}\\endPSpicture}`,
    );
    const c = norm(code);
    expect(c).toContain('newpath 0.5 0.5 moveto 1.0 0.5 lineto 3.5 0.5 lineto 3.5 1.0 lineto');
    expect(c).toContain('1.0 2.0 lineto 2.0 2.0 lineto 2.0 3.0 lineto 1.0 2.0 lineto 1.5 1.0 moveto');
    expect(c).toContain(
      '2.0 1.8 lineto closepath gsave 0.5 setgray eofill grestore stroke newpath 0.0 0.0 moveto 1.0 1.0 lineto stroke',
    );
  });

  it('places \\LTX, \\RTX, \\CTX, \\TX and \\rotateRTX where the manual says (rules as labels, rendered)', async () => {
    const cm = 72 / 2.54,
      pt = 72 / 72.27;
    const rule = '\\vrule width 20pt height 3pt depth 5pt';
    const p = 2 * cm; // the point (1, 1) after \\llcoords{-1 -1}
    // expected [x0, x1, y0, y1] in bp from the picture's lower-left corner
    const cases: [string, number[]][] = [
      [`\\RTX{${rule}}{1 1}`, [p, p + 20 * pt, p - 4 * pt, p + 4 * pt]],
      [`\\LTX{${rule}}{1 1}`, [p - 20 * pt, p, p - 4 * pt, p + 4 * pt]],
      [`\\CTX{${rule}}{1 1}`, [p - 10 * pt, p + 10 * pt, p - 4 * pt, p + 4 * pt]],
      [`\\TX{${rule}\\hss}{1 1}`, [p, p + 20 * pt, p - 4 * pt, p + 4 * pt]],
      // turned 90 degrees clockwise about its baseline's left end: up becomes right
      [`\\rotateRTX{90}{${rule}}{1 1}`, [p - 5 * pt, p + 3 * pt, p - 20 * pt, p]],
    ];
    const W = 4 * cm,
      H = 3 * cm,
      dpi = 300,
      s = dpi / 72;
    await Promise.all(
      cases.map(async ([label, [x0, x1, y0, y1]]) => {
        const { dir, remove } = workDir();
        dirs.push(remove);
        const body = `{\\PSunit=1cm \\PSpicture{4\\PSunit}{3\\PSunit}\\llcoords{-1 -1}${label}\\endPSpicture}`;
        const r = await runTex('tex', dir, 'lab', plainPage(body, W, H));
        if (!r.ok) throw new Error(r.errors);
        await dvips(dir, 'lab');
        const g = await ghostscript(dir, 'lab.ps', dpi);
        let minX = Infinity,
          maxX = -Infinity,
          minY = Infinity,
          maxY = -Infinity;
        for (let y = 0; y < g.height; y++) {
          for (let x = 0; x < g.width; x++) {
            if (g.data[y * g.width + x] < 128) {
              minX = Math.min(minX, x);
              maxX = Math.max(maxX, x + 1);
              minY = Math.min(minY, y);
              maxY = Math.max(maxY, y + 1);
            }
          }
        }
        const got = [minX, maxX, g.height - maxY, g.height - minY].map((v) => v / s);
        // the page may be a fraction of a pixel taller than the picture: rows count from the top
        const top = g.height / s - H;
        const want = [x0, x1, y0 + top, y1 + top];
        got.forEach((v, k) => expect(Math.abs(v - want[k]), `${label}: ${got} vs ${want}`).toBeLessThan(1.5 / s));
      }),
    );
  });
});
