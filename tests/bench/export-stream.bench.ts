/**
 * The writers streaming (`output: sink`) at 10^6 points, against a single-buffer byte
 * formatter that streams too: the same digits (`writeNumber`) into one 64 KiB buffer kept from
 * call to call, each full chunk handed to the same sink (issue 14's target: within 1.2). Both
 * sinks are the same function: `touch` reads one byte of the chunk; `/dev/null` writes it with
 * fs.writeSync (a second column: what a file costs besides). A third column sets the writer
 * against the formatter into one whole buffer kept from call to call, with no chunks and no
 * sink at all (the baseline of writer-buffer.ts's `bytes`). CPU time a call
 * (process.cpuUsage), the cases alternated in a rotating order each round, the median of the
 * per-round ratios, and the page faults a call (streaming takes no fresh memory: about 0).
 * The string and bytes outputs against their baselines: tests/bench/writer-buffer.ts.
 * `npm run bench -- export` runs it (plain process) with export.bench.ts.
 * Run alone: npx tsx tests/bench/export-stream.bench.ts [points] [rounds]
 */
import { closeSync, openSync, writeSync } from 'node:fs';
import { formatPath, wholeBuffer } from './byte-formatter.js';
import { curvePath, sceneOf } from './export-scene.js';
import { cpuRounds, median } from './measure.js';
import { toPostScript } from '../../src/export/postscript.js';
import { svgPathData } from '../../src/export/svg.js';

const n = Number(process.argv[2] ?? 1e6);
const rounds = Number(process.argv[3] ?? 9);
const TARGET = 1.2;

const data = curvePath(n).data;
const scene = sceneOf(data);

/** The streaming buffer's size, as the writers' (STREAM_CHUNK). */
const kept = new Uint8Array(1 << 16);
/** The byte formatter (byte-formatter.ts) streaming its kept 64 KiB buffer to `sink`. */
const formatStream = (sink: (chunk: Uint8Array) => void, ps: boolean) => void formatPath(data, kept, ps, sink);
/** The byte formatter into one buffer as large as the whole text, kept across calls (no sink). */
const whole = wholeBuffer(data);
const formatWhole = (ps: boolean) => formatPath(data, whole, ps);

let sum = 0;
const touch = (chunk: Uint8Array) => void (sum += chunk[0]);
const devNull = openSync('/dev/null', 'w');
const toDevNull = (chunk: Uint8Array) => void writeSync(devNull, chunk);

const cases: Record<string, () => void> = {
  svgPathData: () => svgPathData(scene, { output: touch }),
  svgFormatter: () => formatStream(touch, false),
  svgPathDataDevNull: () => svgPathData(scene, { output: toDevNull }),
  svgFormatterDevNull: () => formatStream(toDevNull, false),
  toPostScript: () => toPostScript(scene, { output: touch }),
  psFormatter: () => formatStream(touch, true),
  toPostScriptDevNull: () => toPostScript(scene, { output: toDevNull }),
  psFormatterDevNull: () => formatStream(toDevNull, true),
  svgWhole: () => void formatWhole(false),
  psWhole: () => void formatWhole(true),
};

// the same text: the streamed path data is the formatter's, chunk for chunk joined
const joined = (f: (sink: (chunk: Uint8Array) => void) => void) => {
  const parts: Buffer[] = [];
  f((c) => parts.push(Buffer.from(c)));
  return Buffer.concat(parts);
};
if (!joined((output) => svgPathData(scene, { output })).equals(joined((s) => formatStream(s, false))))
  throw new Error("svgPathData's stream differs from the byte formatter's");
if (!joined((output) => svgPathData(scene, { output })).equals(Buffer.from(svgPathData(scene), 'latin1')))
  throw new Error("svgPathData's stream differs from its string");

const names = Object.keys(cases);
const { times, faults, ratio } = cpuRounds(cases, names, rounds);
closeSync(devNull);
if (sum < 0) console.log(sum); // keeps the reads

console.log(`${n} points streamed in 64 KiB chunks, ${rounds} rounds, CPU ms and page faults a call, median:`);
for (const name of names)
  console.log(
    `  ${name.padEnd(20)} ${median(times[name]).toFixed(1).padStart(7)} ms ${String(median(faults[name])).padStart(6)} faults`,
  );
console.log(
  `writer / byte formatter (median of per-round CPU ratios; target ${TARGET}): streaming to the same sink,` +
    ' and (last column) against the formatter into one whole buffer kept:',
);
console.log(
  `  ${'writer'.padEnd(14)} ${'touch'.padStart(16)} ${'/dev/null'.padStart(16)} ${'touch / whole'.padStart(16)}`,
);
for (const [label, w, f, all] of [
  ['svgPathData', 'svgPathData', 'svgFormatter', 'svgWhole'],
  ['toPostScript', 'toPostScript', 'psFormatter', 'psWhole'],
]) {
  const cell = (a: string, b: string) => {
    const r = ratio(a, b);
    return `${r.toFixed(2)} (${r <= TARGET ? 'met' : 'NOT met'})`.padStart(16);
  };
  console.log(`  ${label.padEnd(14)} ${cell(w, f)} ${cell(w + 'DevNull', f + 'DevNull')} ${cell(w, all)}`);
}
