/**
 * Export speed: a spline of 10^5 and 10^6 points to SVG and to PostScript, as strings and as
 * bytes (`output: 'bytes'`), in ns per point, beside d3-path building the same curve's SVG path
 * string in the same run (the baseline), and a plain `toFixed` string builder. The writers
 * against a single-buffer byte formatter (issue 14's target, 1.2): streaming,
 * export-stream.bench.ts (also run by `npm run bench -- export`); strings and bytes,
 * tests/bench/writer-buffer.ts.
 * Run alone: npx tsx tests/bench/export.bench.ts
 */
import { path, pathRound } from 'd3-path';
import { curve, sceneOf } from './export-scene.js';
import { toPostScript } from '../../src/export/postscript.js';
import { svgPathData, toSVG } from '../../src/export/svg.js';
import { compare, consume, fmt, printTable } from './measure.js';

function d3String(data: Float64Array, digits: number | null): string {
  const p = digits === null ? path() : pathRound(digits);
  p.moveTo(data[0], data[1]);
  for (let i = 2; i < data.length; i += 6)
    p.bezierCurveTo(data[i], data[i + 1], data[i + 2], data[i + 3], data[i + 4], data[i + 5]);
  return p.toString();
}

function toFixedString(data: Float64Array): string {
  const f = (x: number) => {
    let s = x.toFixed(5);
    s = s.replace(/\.?0+$/, '');
    return s === '-0' ? '0' : s;
  };
  let s = 'M' + f(data[0]) + ' ' + f(data[1]);
  for (let i = 2; i < data.length; i += 6) {
    s +=
      'C' +
      f(data[i]) +
      ' ' +
      f(data[i + 1]) +
      ' ' +
      f(data[i + 2]) +
      ' ' +
      f(data[i + 3]) +
      ' ' +
      f(data[i + 4]) +
      ' ' +
      f(data[i + 5]);
  }
  return s;
}

const rows: (string | number)[][] = [
  [
    'points',
    'd3-path pathRound(5) (baseline)',
    'd3-path path()',
    'toFixed builder',
    'ours: svgPathData',
    'ours: toSVG',
    'ours: toPostScript',
    'ours: toSVG bytes',
    'ours: toPostScript bytes',
    'speed-up SVG / PS',
  ],
];
for (const n of [1e5, 1e6]) {
  const data = curve(n);
  const scene = sceneOf(data);
  // Same curve, same numbers: our path data equals formatNumber of every coordinate.
  const ours = svgPathData(scene);
  const want = toFixedString(data);
  if (ours !== want) throw new Error('svgPathData differs from the toFixed reference');
  const d3 = d3String(data, 5);
  const d3Numbers = d3.split(/[MC ,]/);
  const differ = ours.split(/[MC ]/).filter((v, i) => v !== d3Numbers[i]).length;
  const big = n >= 1e6;
  const options = { samples: big ? 6 : 9, minSampleMs: big ? 0 : 20, warmupMs: big ? 0 : 150, rounds: 3 };
  const r = compare(
    () => consume(d3String(data, 5).length),
    {
      d3plain: () => consume(d3String(data, null).length),
      toFixed: () => consume(toFixedString(data).length),
      path: () => consume(svgPathData(scene).length),
      svg: () => consume(toSVG(scene).length),
      ps: () => consume(toPostScript(scene).length),
      svgBytes: () => consume(toSVG(scene, { output: 'bytes' }).length),
      psBytes: () => consume(toPostScript(scene, { output: 'bytes' }).length),
    },
    options,
  );
  const per = (ns: number) => fmt(ns / n) + ' ns';
  const x = r.results;
  rows.push([
    n.toExponential(0),
    per(r.baseline.medianNs),
    per(x.d3plain.medianNs),
    per(x.toFixed.medianNs),
    per(x.path.medianNs),
    per(x.svg.medianNs),
    per(x.ps.medianNs),
    per(x.svgBytes.medianNs),
    per(x.psBytes.medianNs),
    `${fmt(x.svg.speedup)}x / ${fmt(x.ps.speedup)}x`,
  ]);
  console.log(
    `${n} points: ${differ} of ${6 * (n - 1) + 2} numbers print differently in d3-path pathRound(5) (it rounds with Math.round(x * 1e5) / 1e5)`,
  );
}
printTable('Export of one spline, ns per point (median; one point = one Bezier segment, 6 numbers)', rows);
