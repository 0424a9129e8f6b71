/**
 * How pspictures.sty finds its back end, how a user names one, the spline.sty shim that keeps the
 * original's documents compiling, and the version the package says it is.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { limited } from './engines.js';
import { contentOps, pageContents } from './pdf-content.js';
import {
  dvipdfmx,
  dvips,
  runTex,
  runTexCollectingErrors,
  SPLINE_STY,
  STY,
  toolsAvailable,
  workDir,
  type AnyEngine,
} from './tex-run.js';

const HAVE = toolsAvailable([
  'tex',
  'etex',
  'latex',
  'pdftex',
  'pdflatex',
  'luatex',
  'dvilualatex',
  'xetex',
  'dvips',
  'dvipdfmx',
]);
const dirs: (() => void)[] = [];
afterAll(() => dirs.forEach((r) => r()));

const PICTURE =
  '\\PSunit=1cm \\PSpicture{3\\PSunit}{2\\PSunit}\\spline{0 0 1 1 2 0}\\rotateRTX{30}{x}{1 1}\\endPSpicture';
const plain = (pre: string, pkg = 'pspictures') => `\\input ${pkg}.sty\n${pre}\n${PICTURE}\n\\bye\n`;
const latex = (opts: string, pre = '', pkg = 'pspictures', cls = '') =>
  `\\documentclass${cls}{article}\n\\usepackage${opts}{${pkg}}\n${pre}\n\\begin{document}\n${PICTURE}\n\\end{document}\n`;

interface Drawn {
  log: string;
  /** What the picture became: a dvips special, a pdf:literal special, or PDF content. */
  form: 'dvips' | 'pdf:literal' | 'pdf';
}

/** Compiles and says how the picture was drawn (reading the DVI or the PDF). */
async function drawn(engine: AnyEngine, source: string): Promise<Drawn> {
  const { dir, remove } = workDir();
  dirs.push(remove);
  const r = await runTex(engine, dir, 'b', source);
  if (!r.ok) throw new Error(`${engine} failed:\n${r.errors}`);
  const log = r.log.replace(/\n/g, '');
  let out: Buffer;
  try {
    out = readFileSync(join(dir, 'b.pdf'));
  } catch {
    const dvi = readFileSync(join(dir, 'b.dvi')).toString('latin1');
    const forms = [dvi.includes('" 28.45274 72 mul') && 'dvips', dvi.includes('pdf:literal q') && 'pdf:literal'];
    const found = forms.filter((f): f is Drawn['form'] => Boolean(f));
    if (found.length !== 1) throw new Error(`the DVI holds ${found.length} kinds of picture`);
    return { log, form: found[0] };
  }
  const ops = contentOps(pageContents(out)[0]);
  // the picture: the unit's scale (1cm in bp), then the cubics of the spline
  expect(ops.some((o) => o.op === 'cm' && Math.abs(Number(o.args[0]) - 72 / 2.54) < 1e-4)).toBe(true);
  expect(ops.filter((o) => o.op === 'c')).toHaveLength(2);
  return { log, form: 'pdf' };
}

/** `drawn` for each [engine, source], two at a time. */
const drawnAll = (jobs: [AnyEngine, string][]) =>
  limited(
    2,
    jobs.map(
      ([engine, src]) =>
        () =>
          drawn(engine, src),
    ),
  );

// (tex, pdftex, pdflatex, lualatex, latex [dvipdfmx] and xelatex: engines.test.ts)
const CASES: [string, AnyEngine, string, string, Drawn['form']][] = [
  ['etex (pdfTeX in DVI mode)', 'etex', plain(''), 'dvips', 'dvips'],
  ['latex', 'latex', latex(''), 'dvips', 'dvips'],
  ['luatex', 'luatex', plain(''), 'luatex', 'pdf'],
  ['dvilualatex (LuaTeX in DVI mode)', 'dvilualatex', latex(''), 'dvips', 'dvips'],
  ['xetex', 'xetex', plain(''), 'dvipdfmx', 'pdf'],
  ['latex, the class option [dvipdfmx]', 'latex', latex('', '', 'pspictures', '[dvipdfmx]'), 'dvipdfmx', 'pdf:literal'],
  ['latex, \\PSbackend{dvipdfmx}', 'latex', latex('', '\\PSbackend{dvipdfmx}'), 'dvipdfmx', 'pdf:literal'],
  ['tex, \\PSbackend{dvipdfmx}', 'tex', plain('\\PSbackend{dvipdfmx}'), 'dvipdfmx', 'pdf:literal'],
  ['pdflatex, [dvipdfmx] (PDF output wins)', 'pdflatex', latex('[dvipdfmx]'), 'pdftex', 'pdf'],
  // a LuaTeX format that has \pdfliteral and no \pdfextension (LuaTeX before 0.85)
  [
    'luatex with \\pdfliteral only',
    'luatex',
    `\\let\\ext\\pdfextension \\let\\pdfextension\\undefined
\\protected\\def\\pdfliteral{\\ext literal}\\protected\\def\\pdfsave{\\ext save\\relax}
\\protected\\def\\pdfrestore{\\ext restore\\relax}\\protected\\def\\pdfsetmatrix{\\ext setmatrix}
${plain('')}`,
    'luatex',
    'pdf',
  ],
];

describe.skipIf(!HAVE)('the back end', () => {
  it('is found from the engine and its output, or named by the user', async () => {
    const got = await drawnAll(CASES.map(([, engine, src]) => [engine, src]));
    CASES.forEach(([name, , , backend, form], k) => {
      expect(got[k].log, name).toMatch(new RegExp(`(Package pspictures Info|PSpictures): drawing for ${backend}\\b`));
      expect(got[k].form, name).toBe(form);
      expect(got[k].log, name).not.toMatch(/Warning/);
    });
  }, 240_000);

  it('dvipdfmx makes a PDF of the DVI of a picture drawn for it', async () => {
    const { dir, remove } = workDir();
    dirs.push(remove);
    const r = await runTex('latex', dir, 'x', latex('[dvipdfmx]', '\\special{dvipdfmx:config z 0}'));
    expect(r.ok).toBe(true);
    await dvipdfmx(dir, 'x');
    const ops = contentOps(pageContents(readFileSync(join(dir, 'x.pdf')))[0]);
    expect(ops.filter((o) => o.op === 'c')).toHaveLength(2);
  });

  it('\\PSbackend refuses an unknown name, and \\PSunit must be positive', async () => {
    const { dir, remove } = workDir();
    dirs.push(remove);
    const src = `\\input pspictures.sty\n\\PSbackend{dvipdfm}\n{\\PSunit=0pt ${PICTURE.replace('\\PSunit=1cm ', '')}}\n\\bye\n`;
    const r = await runTexCollectingErrors('pdftex', dir, 'e', src);
    expect(r.errors).toContain("! PSpictures: unknown back end `dvipdfm'.");
    expect(r.errors).toContain('! PSpictures: \\PSunit is not positive.');
    // the PDF back ends' own limit: a mark radius beyond the 32767 units TeX holds
    const big = `\\input pspictures.sty\n{\\PSunit=0.001bp \\PSmarkradius=40bp \\PSpicture{1bp}{1bp}\\PSmark{0 0}\\endPSpicture}\n\\bye\n`;
    const r2 = await runTexCollectingErrors('pdftex', dir, 'e2', big);
    expect(r2.errors).toContain('! PSpictures: \\PSmarkradius beyond 32767 picture units.');
  });
});

describe.skipIf(!HAVE)('spline.sty, the original package name', () => {
  const shim: [string, AnyEngine, string, Drawn['form']][] = [
    ['\\input spline.sty, tex', 'tex', plain('', 'spline'), 'dvips'],
    ['\\input spline.sty, pdftex', 'pdftex', plain('', 'spline'), 'pdf'],
    ['\\usepackage{spline}, latex', 'latex', latex('', '', 'spline'), 'dvips'],
    ['\\usepackage{spline}, pdflatex', 'pdflatex', latex('', '', 'spline'), 'pdf'],
    ['\\usepackage[dvipdfmx]{spline}, latex', 'latex', latex('[dvipdfmx]', '', 'spline'), 'pdf:literal'],
    [
      '\\input spline.sty in the preamble, pdflatex',
      'pdflatex',
      `\\documentclass{article}\n\\input spline.sty\n\\begin{document}\n${PICTURE}\n\\end{document}\n`,
      'pdf',
    ],
    [
      '\\input spline.sty in the document, latex',
      'latex',
      `\\documentclass{article}\n\\begin{document}\n\\input spline.sty\n${PICTURE}\n\\end{document}\n`,
      'dvips',
    ],
  ];
  it('loads pspictures.sty: the documents compile unchanged, with no warning', async () => {
    const got = await drawnAll(shim.map(([, engine, src]) => [engine, src]));
    shim.forEach(([name, , , form], k) => {
      expect(got[k].form, name).toBe(form);
      expect(got[k].log, name).not.toMatch(/Warning/);
    });
  }, 120_000);

  it('draws the same as pspictures.sty under dvips', async () => {
    const { dir, remove } = workDir();
    dirs.push(remove);
    await runTex('tex', dir, 'a', plain('', 'spline'));
    await runTex('tex', dir, 'b', plain(''));
    const special = (ps: string) => ps.slice(ps.indexOf('@beginspecial'), ps.indexOf('@endspecial'));
    expect(special(await dvips(dir, 'a'))).toBe(special(await dvips(dir, 'b')));
  });
});

describe('the version', () => {
  const version = JSON.parse(readFileSync(new URL('../../../package.json', import.meta.url), 'utf8')).version;
  it.each([
    ['pspictures.sty', STY, 'pspictures'],
    ['spline.sty', SPLINE_STY, 'spline'],
  ])(
    "%s says package.json's version in its header and \\ProvidesPackage, with a copyright and the licence",
    (_, file, name) => {
      const sty = readFileSync(file, 'latin1');
      const header = sty.split('\n').slice(0, 6).join('\n');
      expect(header).toContain(`Version ${version}.`);
      expect(header).toMatch(/Copyright \(c\) \d{4} the pspictures authors\./);
      expect(header).toContain('MIT licence');
      const provides = [...sty.matchAll(/\\Provides(Package|File)\{([\w.]+)\}\[(\d{4}\/\d\d\/\d\d) v([\d.]+) /g)];
      expect(provides.map((m) => [m[2], m[4]])).toEqual([
        [name, version],
        [`${name}.sty`, version],
      ]);
      expect(new Set(provides.map((m) => m[3])).size).toBe(1); // one date
    },
  );

  it.skipIf(!HAVE)('LaTeX logs the same version', async () => {
    const { dir, remove } = workDir();
    dirs.push(remove);
    const r = await runTex('latex', dir, 'v', latex('', '', 'spline'));
    expect(r.log).toMatch(new RegExp(`Package: pspictures \\d{4}/\\d\\d/\\d\\d v${version.replace(/\./g, '\\.')} `));
    expect(r.log).toMatch(new RegExp(`Package: spline \\d{4}/\\d\\d/\\d\\d v${version.replace(/\./g, '\\.')} `));
  });
});
