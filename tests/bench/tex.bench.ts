/**
 * How long TeX takes to solve a spline with our pspictures.sty, against the precomputed form
 * the writer can emit instead (`\newpath\PS{... curveto ...}\stroke`), with an empty picture as
 * the baseline measured in the same run. Each document holds the picture REPEAT times, so the
 * engine's start-up is paid once; the table gives CPU milliseconds per picture above the empty
 * one (medians of interleaved runs).
 * Run alone: `npx tsx tests/bench/tex.bench.ts`.
 */
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Figure } from '../../src/figure/types.js';
import { defaultStyle } from '../../src/figure/style.js';
import { write } from '../../src/tex/index.js';
import { median } from './measure.js';

const REPEAT = 40;
const RUNS = 7;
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

/**
 * Median wall times (ms) of `engine` on documents each holding one of `pictures` REPEAT times,
 * run in interleaved rounds (so drift in the machine's speed hits all of them alike).
 */
function times(dir: string, engine: string, pictures: string[]): number[] {
  pictures.forEach((pic, k) => {
    writeFileSync(join(dir, `b${k}.tex`), `\\input pspictures.sty\n${Array(REPEAT).fill(pic).join('\n')}\n\\bye\n`);
  });
  const t: number[][] = pictures.map(() => []);
  for (let r = 0; r < RUNS + 1; r++) {
    pictures.forEach((_, k) => {
      // CPU time (user + system) of the TeX process, from bash's getrusage: the machine may be
      // busy with other work, which wall time would count
      const p = spawnSync(
        'bash',
        ['-c', `TIMEFORMAT='%3U %3S'; time ${engine} -interaction=batchmode -halt-on-error b${k}.tex >/dev/null`],
        { cwd: dir, encoding: 'utf8' },
      );
      if (p.status !== 0) throw new Error(`${engine} failed (see ${dir}/b${k}.log)`);
      const [u, sys] = p.stderr.trim().split(/\s+/).slice(-2).map(Number);
      const ms = (u + sys) * 1000;
      if (r > 0) t[k].push(ms); // the first round warms the caches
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
const rows: string[][] = [];
for (const engine of ['tex', 'etex']) {
  for (const n of [10, 40, 400]) {
    if (engine === 'tex' && n > 50) continue; // Knuth's tex has room for about 54 points
    const [empty, solved, pre] = times(dir, engine, [
      write(figure(0)),
      write(figure(n), { maxSplinePoints: 1000 }),
      write(figure(n), { maxSplinePoints: 3 }),
    ]);
    const per = (t: number) => ((t - empty) / REPEAT).toFixed(2);
    rows.push([engine, String(n), per(solved), per(pre), (empty / REPEAT).toFixed(2), empty.toFixed(0)]);
  }
}
rmSync(dir, { recursive: true, force: true });
const head = [
  'engine',
  'points',
  '\\spline ms/picture',
  'precomputed ms/picture',
  'empty picture ms',
  `empty document of ${REPEAT} ms (baseline)`,
];
const widths = head.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
const line = (r: string[]) => r.map((c, i) => c.padStart(widths[i])).join('  ');
console.log(`TeX CPU time per picture above an empty picture (median of ${RUNS} runs, ${REPEAT} pictures a document)`);
console.log(line(head));
for (const r of rows) console.log(line(r));
