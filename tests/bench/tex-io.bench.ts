/**
 * PSpicture TeX reading and writing of a figure of 10^5 points, in ms, against JSON.parse /
 * JSON.stringify of the same figure in the same process (the ratio is TeX time / JSON time).
 * Two figures: a \PSline of 10^5 points (written and read through the macros), and a natural
 * spline of 10^5 points (above the package's limit, so written precomputed: the Bezier curve is
 * solved and printed, and the reader takes back the points from the comment block).
 * Then a 1 MB LaTeX document with macros (\newcommand axes, a \graf list through
 * \expandafter, a length register, a label macro) against the same document with the macros
 * written out, parsed in the same process (the ratio is the cost of expansion).
 * Run alone: `npx tsx tests/bench/tex-io.bench.ts [points]`.
 */
import { parse, write } from '../../src/tex/index.js';
import { defaultStyle } from '../../src/figure/style.js';
import type { Figure, Item } from '../../src/figure/types.js';
import { compare, consume, fmt, printTable } from './measure.js';

const n = Number(process.argv[2] ?? 100_000);

function figureOf(item: Omit<Item, 'style'>): Figure {
  let seed = 12345;
  const rand = () => (seed = (seed * 1103515245 + 12345) >>> 0) / 4294967296;
  const points = Array.from({ length: 2 * n }, () => Math.round((rand() * 2 - 1) * 1e6) / 1e3);
  return {
    version: 1,
    width: { value: 2000, unit: 'PSunit' },
    height: { value: 2000, unit: 'PSunit' },
    unit: { value: 1, unit: 'bp' },
    origin: [0, 0],
    items: [{ ...item, points, style: defaultStyle() } as Item],
  };
}

const opts = { samples: 9, rounds: 3, minSampleMs: 0, warmupMs: 300 };
const rows: (string | number)[][] = [['figure', 'op', 'TeX ms', 'JSON ms', 'TeX / JSON', 'chars']];
for (const [name, item] of [
  [`\\PSline, ${n} points`, { type: 'polyline', closed: false }],
  [`natural spline, ${n} points`, { type: 'spline', kind: 'natural', parameterization: 'uniform' }],
] as const) {
  const f = figureOf(item as unknown as Omit<Item, 'style'>);
  const tex = write(f);
  const json = JSON.stringify(f);
  const check = parse(tex);
  if (check.diagnostics.length || JSON.stringify(check.figures[0]) !== JSON.stringify(parse(tex).figures[0])) {
    throw new Error('benchmark figure did not read back cleanly');
  }
  // interleaved rounds (compare): a noisy neighbour slows TeX and JSON alike
  const w = compare(() => consume(JSON.stringify(f).length), { tex: () => consume(write(f).length) }, opts);
  const p = compare(
    () => consume((JSON.parse(json) as Figure).items.length),
    { tex: () => consume(parse(tex).figures.length) },
    opts,
  );
  for (const [op, m] of [
    ['write / stringify', w],
    ['parse / JSON.parse', p],
  ] as const) {
    const t = m.results.tex;
    rows.push([
      name,
      op,
      fmt(t.medianNs / 1e6),
      fmt(m.baseline.medianNs / 1e6),
      fmt(1 / t.speedup, 2),
      op.startsWith('write') ? tex.length : json.length,
    ]);
  }
}
/** A LaTeX document of about `size` characters: one picture per "exercise", through macros or not. */
function document(size: number, macros: boolean): string {
  const head = String.raw`\documentclass{article}
\newcommand{\akser}[4]{\PSarrow{#1 0 #2 0}\PSarrow{0 #3 0 #4}}
\def\graf{0 0 1 0.8 2 1.2 3 0.9 4 1.5}
\newdimen\figbredde \figbredde=8cm
\def\punkt#1#2{\PSmark{#1 #2}\TX{$P_{#1}$}{#1 #2}}
\begin{document}
`;
  const pic = macros
    ? String.raw`\PSpicture{\figbredde}{3\PSunit}\akser{-1}{5}{-1}{2}\expandafter\spline\expandafter{\graf}
\punkt{1}{0.8}\punkt{3}{0.9}\PSline{0 0 4 1.5}`
    : String.raw`\PSpicture{8cm}{3\PSunit}\PSarrow{-1 0 5 0}\PSarrow{0 -1 0 2}\spline{0 0 1 0.8 2 1.2 3 0.9 4 1.5}
\PSmark{1 0.8}\TX{$P_{1}$}{1 0.8}\PSmark{3 0.9}\TX{$P_{3}$}{3 0.9}\PSline{0 0 4 1.5}`;
  let body = '';
  for (let k = 1; body.length < size; k++) {
    body += String.raw`\section{Opgave ${k}} Lad $f(x) = x^2$ og betragt grafen nedenfor.
\begin{center}\PSunit=1cm
${pic}
\endPSpicture\end{center}
`;
  }
  return head + body + '\\end{document}\n';
}
const withMacros = document(1_000_000, true);
const written = document(1_000_000, false);
if (parse(withMacros).diagnostics.some((d) => d.severity === 'error')) throw new Error('the macro document has errors');
const d = compare(
  () => consume(parse(written).figures.length),
  { macros: () => consume(parse(withMacros).figures.length) },
  opts,
);
rows.push([
  `1 MB LaTeX, ${parse(withMacros).figures.length} pictures`,
  'parse (with macros / written out)',
  fmt(d.results.macros.medianNs / 1e6),
  fmt(d.baseline.medianNs / 1e6),
  fmt(1 / d.results.macros.speedup, 2),
  withMacros.length,
]);

printTable(
  `PSpicture TeX I/O, medians of ${opts.samples} runs in ${opts.rounds} interleaved rounds (node ${process.version})`,
  rows,
);
