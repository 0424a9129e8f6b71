/**
 * How long TeX takes to draw a spline with our pspictures.sty: solved by TeX (`\spline`) or in
 * the precomputed form the writer can emit instead (`\newpath\PS{... curveto ...}\stroke`), under
 * tex and etex (dvips) and under pdflatex and lualatex (PDF), there beside the same figure's TikZ
 * export compiled by the same engine in the same run. Each document holds the picture REPEAT
 * times, so the engine's start-up is paid once; the tables give CPU milliseconds per picture above
 * an empty picture of the same package (medians of interleaved runs), and the time to load each
 * package into an empty document.
 * Run alone: `npm run bench -- tex` (or `npx tsx tests/bench/tex.bench.ts`).
 */
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { exportFigure } from '../../src/export/index.js';
import type { Figure } from '../../src/figure/types.js';
import { defaultStyle } from '../../src/figure/style.js';
import { write } from '../../src/tex/index.js';
import { median, printTable } from './measure.js';

const sty = fileURLToPath(new URL('../../public/pspictures.sty', import.meta.url));

function figure(n: number): Figure {
  const points = Array.from({ length: n }, (_, i) => [(10 * i) / n, 2 + Math.sin(i / 3)])
    .flat()
    .map((v) => Number(v.toFixed(4)));
  return {
    version: 1,
    width: { value: 10, unit: 'PSunit' },
    height: { value: 4, unit: 'PSunit' },
    unit: { value: 1, unit: 'cm' },
    origin: [0, 0],
    items: n ? [{ type: 'spline', kind: 'natural', parameterization: 'uniform', points, style: defaultStyle() }] : [],
  };
}
const solved = (n: number) => write(figure(n), { maxSplinePoints: 1000 });
const precomputed = (n: number) => write(figure(n), { maxSplinePoints: 3 });
const tikz = (n: number) => exportFigure(figure(n), 'tikz');

/**
 * Median CPU times (ms) of `engine` on each document, run in interleaved rounds (so drift in the
 * machine's speed hits all of them alike); the first round warms the caches and is not counted.
 */
function times(dir: string, engine: string, docs: string[], runs: number): number[] {
  docs.forEach((doc, k) => writeFileSync(join(dir, `b${k}.tex`), doc));
  const t: number[][] = docs.map(() => []);
  for (let r = 0; r < runs + 1; r++) {
    docs.forEach((_, k) => {
      // CPU time (user + system) of the TeX process, from bash's getrusage: the machine may be
      // busy with other work, which wall time would count
      const p = spawnSync(
        'bash',
        ['-c', `TIMEFORMAT='%3U %3S'; time ${engine} -interaction=batchmode -halt-on-error b${k}.tex >/dev/null`],
        { cwd: dir, encoding: 'utf8' },
      );
      if (p.status !== 0) throw new Error(`${engine} failed (see ${dir}/b${k}.log)`);
      const [u, sys] = p.stderr.trim().split(/\s+/).slice(-2).map(Number);
      if (r > 0) t[k].push((u + sys) * 1000);
    });
  }
  return t.map(median);
}

const have = (cmd: string) => spawnSync('sh', ['-c', `command -v ${cmd}`]).status === 0;
if (!have('tex') || !have('etex')) {
  console.log('tex.bench: tex/etex not installed, skipped');
  process.exit(0);
}
const dir = mkdtempSync(join(tmpdir(), 'pspictures-bench-'));
copyFileSync(sty, join(dir, 'pspictures.sty'));
const ms = (t: number) => t.toFixed(2);

// plain TeX, dvips's form: \spline and precomputed above an empty picture
{
  const REPEAT = 40,
    RUNS = 7;
  const plain = (pic: string) => `\\input pspictures.sty\n${Array(REPEAT).fill(pic).join('\n')}\n\\bye\n`;
  const rows: string[][] = [['engine', 'points', '\\spline ms/picture', 'precomputed ms/picture']];
  for (const engine of ['tex', 'etex']) {
    for (const n of [10, 40, 400]) {
      if (engine === 'tex' && n > 50) continue; // Knuth's tex has room for about 53 points
      const [empty, s, p] = times(dir, engine, [plain(solved(0)), plain(solved(n)), plain(precomputed(n))], RUNS);
      rows.push([engine, String(n), ms((s - empty) / REPEAT), ms((p - empty) / REPEAT)]);
    }
  }
  printTable(
    `TeX CPU time per picture above an empty picture (dvips; median of ${RUNS} runs, ${REPEAT} pictures a document)`,
    rows,
  );
}

// LaTeX to PDF: ours beside TikZ, same engine, same run
const latexEngines = ['pdflatex', 'lualatex'].filter(have);
if (!latexEngines.length || spawnSync('kpsewhich', ['tikz.sty']).status !== 0) {
  console.log('tex.bench: pdflatex/lualatex or TikZ not installed, the PDF comparison skipped');
} else {
  // pictures a document: enough that the pictures' time stands well above the engine's start-up
  // and its noise (lualatex's start-up alone is about a second of CPU)
  const REPEAT: Record<number, number> = { 10: 200, 40: 100, 400: 20 },
    RUNS = 7;
  const doc = (pkg: string, pic: string, repeat: number) =>
    `\\documentclass{article}\n${pkg ? `\\usepackage{${pkg}}\n` : ''}\\begin{document}\n` +
    `${Array(repeat).fill(`${pic}\n\\par`).join('\n')}\n\\end{document}\n`;
  const rows: string[][] = [
    ['engine', 'points', '\\spline ms', 'precomputed ms', 'TikZ ms', 'TikZ / \\spline', 'TikZ / precomputed'],
  ];
  const loads: string[][] = [['engine', 'pspictures.sty ms', 'tikz.sty ms', 'TikZ / pspictures']];
  const ns = [10, 40, 400];
  for (const engine of latexEngines) {
    const docs = [doc('', '', 0), doc('pspictures', '', 0), doc('tikz', '', 0)];
    for (const n of ns) {
      const r = REPEAT[n];
      docs.push(doc('pspictures', solved(0), r), doc('tikz', tikz(0), r));
      docs.push(doc('pspictures', solved(n), r), doc('pspictures', precomputed(n), r), doc('tikz', tikz(n), r));
    }
    const t = times(dir, engine, docs, RUNS);
    const [bare, loadOurs, loadTikz] = t;
    loads.push([engine, ms(loadOurs - bare), ms(loadTikz - bare), ((loadTikz - bare) / (loadOurs - bare)).toFixed(1)]);
    ns.forEach((n, i) => {
      const [emptyOurs, emptyTikz, s, p, z] = t.slice(3 + 5 * i, 8 + 5 * i);
      const r = REPEAT[n];
      const per = [(s - emptyOurs) / r, (p - emptyOurs) / r, (z - emptyTikz) / r];
      rows.push([
        engine,
        String(n),
        ms(per[0]),
        ms(per[1]),
        ms(per[2]),
        (per[2] / per[0]).toFixed(1),
        (per[2] / per[1]).toFixed(1),
      ]);
    });
  }
  printTable(
    `LaTeX to PDF: CPU time per picture above an empty picture of the same package, ours beside TikZ (median of ${RUNS} runs; ${ns.map((n) => `${REPEAT[n]} pictures of ${n} points`).join(', ')} a document)`,
    rows,
  );
  printTable(
    `Loading the package into an empty document (median of ${RUNS} runs, above the document without it)`,
    loads,
  );
}
rmSync(dir, { recursive: true, force: true });
