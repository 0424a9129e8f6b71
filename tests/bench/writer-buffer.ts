/**
 * The writers' output at 10^6 points, against a single-buffer byte formatter: the same digits
 * (`writeNumber`) into one byte buffer kept from call to call, with nothing else (`bytes`), with
 * the bytes copied into an array of their own as any writer hands over its result (`owned`),
 * and with the one string a user gets (`string`; `flat`: read with charCodeAt, which makes V8
 * flatten a rope, as writing it to a file does). Issue 14's target: 1.2. CPU time per call
 * (process.cpuUsage), the cases alternated in a rotating order each round, the median of the
 * per-round ratios, and the page faults of each call (the fresh memory a result takes).
 * Run alone: npx tsx tests/bench/writer-buffer.ts [points] [rounds] [svg, ps or pathData]
 */
import { bytesToString } from '../../src/spline/decimal.js';
import { formatPath, wholeBuffer } from './byte-formatter.js';
import { curvePath, sceneOf } from './export-scene.js';
import { cpuRounds, median } from './measure.js';
import { toPostScript } from '../../src/export/postscript.js';
import { svgPathData } from '../../src/export/svg.js';
import { pathData } from '../../src/spline/path-data.js';

const n = Number(process.argv[2] ?? 1e6);
const rounds = Number(process.argv[3] ?? 9);
/** `svg`, `ps` or `pathData`: one writer and its baselines a run, so that the other's garbage is not counted. */
const group = process.argv[4] ?? 'svg';

const path = curvePath(n);
const data = path.data;
const scene = sceneOf(data);

/** The byte formatter's text, as one string (`ps`: as toPostScript's path prints it). */
function formatString(ps = false): string {
  const len = formatBytes(ps);
  return bytesToString(single, len, true);
}

/** The byte formatter (byte-formatter.ts) into one buffer kept across calls. */
const single = wholeBuffer(data);
const formatBytes = (ps = false) => formatPath(data, single, ps);

const cases: Record<string, () => number> = {
  bytes: () => formatBytes(),
  bytesOwned: () => single.slice(0, formatBytes()).length,
  psBytesOwned: () => single.slice(0, formatBytes(true)).length,
  svgPathDataBytes: () => svgPathData(scene, { output: 'bytes' }).length,
  toPostScriptBytes: () => toPostScript(scene, { output: 'bytes' }).length,
  bytesString: () => formatString().length,
  svgPathData: () => svgPathData(scene).length,
  pathData: () => pathData(path, { precision: 5 }).length,
  pathDataFlat: () => pathData(path, { precision: 5 }).charCodeAt(1),
  toPostScript: () => toPostScript(scene).length,
  psBytes: () => formatBytes(true),
  psString: () => formatString(true).length,
  // charCodeAt makes V8 flatten a rope into one string, as writing it to a file or the DOM does
  bytesStringFlat: () => formatString().charCodeAt(1),
  svgPathDataFlat: () => svgPathData(scene).charCodeAt(1),
  toPostScriptFlat: () => toPostScript(scene).charCodeAt(1),
  psStringFlat: () => formatString(true).charCodeAt(1),
};

// the same text
const want = formatString();
if (svgPathData(scene) !== want || pathData(path, { precision: 5 }) !== want)
  throw new Error('svgPathData or pathData differs from the byte formatter');
if (!Buffer.from(want, 'latin1').equals(svgPathData(scene, { output: 'bytes' })))
  throw new Error("svgPathData's bytes differ from the byte formatter's");

/** Each group's writer and its baselines: [the writer's case, the formatter's case, what is compared]. */
const groups: Record<string, [string, string, string][]> = {
  svg: [
    ['svgPathDataBytes', 'bytes', 'bytes / bytes, the buffer kept'],
    ['svgPathDataBytes', 'bytesOwned', 'bytes / bytes handed over'],
    ['svgPathData', 'bytesString', 'string / string'],
    ['svgPathDataFlat', 'bytesStringFlat', 'string / string, both flattened'],
  ],
  pathData: [
    ['pathData', 'bytesString', 'string / string'],
    ['pathDataFlat', 'bytesStringFlat', 'string / string, both flattened'],
  ],
  ps: [
    ['toPostScriptBytes', 'psBytes', 'bytes / bytes, the buffer kept'],
    ['toPostScriptBytes', 'psBytesOwned', 'bytes / bytes handed over'],
    ['toPostScript', 'psString', 'string / string'],
    ['toPostScriptFlat', 'psStringFlat', 'string / string, both flattened'],
  ],
};
if (!groups[group]) throw new Error(`the group must be svg, ps or pathData, got ${group}`);
const names = [...new Set(groups[group].flat().filter((_, i) => i % 3 !== 2))];
const { times, faults, ratio } = cpuRounds(cases, names, rounds);
console.log(`${n} points, ${rounds} rounds, CPU ms and page faults a call, median:`);
for (const name of names)
  console.log(
    `  ${name.padEnd(18)} ${median(times[name]).toFixed(1).padStart(7)} ms ${String(median(faults[name])).padStart(6)} faults`,
  );
for (const [w, base, what] of groups[group]) {
  const r = ratio(w, base);
  console.log(
    `  ${`${w} / ${base}`.padEnd(38)} ${r.toFixed(2)}  (${what}; target 1.2: ${r <= 1.2 ? 'met' : 'not met'})`,
  );
}
