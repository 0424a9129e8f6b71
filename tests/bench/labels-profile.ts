/**
 * Where the cold page's label layout time goes: the first rounds of labels.bench.ts (1,000
 * fresh labels per round, measureText of the same strings before each) in fresh Chromium pages,
 * recorded twice per page set:
 * - a trace (V8's compile, GC and tier-up events, Blink's font events): the main thread's wall
 *   and CPU time in each layout round split into parse and compile, tier-up work on the main
 *   thread (baseline batches, Maglev and TurboFan jobs prepared and installed, deopts), GC,
 *   font lookups, and the rest (running JS, and the natives it calls); beside it the CPU the
 *   background compiler and GC threads spent meanwhile, and the count of Maglev and TurboFan
 *   jobs;
 * - a CPU profile (sampled every 100 us), its samples named through the site's source maps:
 *   the JS's self time by file and function, the canvas glyph measurement (canvas-metrics.ts,
 *   with the measureText and font setting it calls), GC, and V8's own work;
 * - the fixed cost of a fresh page: the 50 different labels alone first (each case once: every
 *   function compiled and run once, nearly every glyph measured), then the other 950 of round
 *   1, wall and CPU; no layout can be faster in a fresh page than its first 50.
 * Run alone (not one of `npm run bench`'s): npx tsx tests/bench/labels-profile.ts [pages] [rounds]
 */
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { buildAndServe, LABELS, openLabelsPage, round, type LabelsPage } from './labels-page.js';
import { fmt, median, printTable } from './measure.js';
import { SourceMap } from './source-map.js';

const PAGES = Number(process.argv[2] ?? 3);
const ROUNDS = Number(process.argv[3] ?? 9);

interface TraceEvent {
  name: string;
  ph: string;
  ts: number;
  dur?: number;
  tdur?: number;
  pid: number;
  tid: number;
  args?: { name?: string };
}

/** The group of a main-thread trace event, or null for one whose time stays with its parent's group. */
function group(name: string): string | null {
  if (/^V8\.(Parse|PreParse|Compile(Code|Ignition|Lazy|Script|Eval|$)|CompileIgnitionFinalization)/.test(name))
    return 'parse and compile (lazy functions, the round\u2019s script)';
  if (/^(MinorGC|MajorGC|V8\.GC|V8\.GCScavenger|V8\.GCIncremental|V8\.GCFinalize)/.test(name)) return 'GC';
  if (
    /^(V8\.(BytecodeBudgetInterrupt|StackGuard|HandleInterrupts|Maglev|Finalize|Optimize|InstallOptimized|Deoptimize|MarkCandidates|Turbofan)|FlushInstructionCache)/.test(
      name,
    )
  )
    return 'tier-up on the main thread (baseline batches, Maglev/TurboFan prepare and install, deopts)';
  if (/^(FontCache|WebSandboxSupport|Document::updateActiveStyle|ScopedBlockingCall)/.test(name))
    return 'font lookups and style (Blink)';
  return null;
}
const REST = 'the rest: running the JS (all tiers) and the natives it calls (measureText)';

async function trace(p: LabelsPage): Promise<TraceEvent[]> {
  const events: TraceEvent[] = [];
  p.cdp.on('Tracing.dataCollected', (e) => events.push(...(e.value as unknown as TraceEvent[])));
  const done = new Promise((resolve) => p.cdp.once('Tracing.tracingComplete', resolve));
  await p.cdp.send('Tracing.start', {
    traceConfig: {
      includedCategories: [
        'v8',
        'v8.execute',
        'disabled-by-default-v8.compile',
        'disabled-by-default-v8.gc',
        'devtools',
        'devtools.timeline',
        'blink',
        'fonts',
        'base',
      ],
    },
    transferMode: 'ReportEvents',
  });
  for (let r = 0; r < ROUNDS; r++) {
    await round(p.page, r, 'plain');
    await round(p.page, r, 'layout');
  }
  await p.cdp.send('Tracing.end');
  await done;
  return events;
}

/** Per layout round of one trace: wall and CPU ms by group on the main thread, and the background threads' work. */
function splitTrace(events: TraceEvent[]): Map<string, { wall: number; cpu: number }>[] {
  const thread = new Map<string, string>();
  for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') thread.set(`${e.pid}:${e.tid}`, e.args!.name!);
  const complete = events.filter((e) => e.ph === 'X' && e.dur !== undefined);
  const main = complete.filter((e) => thread.get(`${e.pid}:${e.tid}`) === 'CrRendererMain');
  // each page.evaluate is one protocol call that runs JS; the rounds alternate measureText, layout
  const calls = main.filter((e) => e.name === 'api_call' && e.dur! > 300).sort((a, b) => a.ts - b.ts);
  if (calls.length !== 2 * ROUNDS)
    throw new Error(`expected ${2 * ROUNDS} evaluate calls in the trace, found ${calls.length}`);
  const pid = calls[0].pid;
  const workers = complete.filter(
    (e) =>
      e.pid === pid && (thread.get(`${e.pid}:${e.tid}`) ?? '').startsWith('ThreadPool') && e.name.startsWith('V8.'),
  );
  return calls
    .filter((_, i) => i % 2 === 1)
    .map((call) => {
      const t0 = call.ts,
        t1 = call.ts + call.dur!;
      const out = new Map<string, { wall: number; cpu: number }>();
      const add = (k: string, wall: number, cpu: number) => {
        const v = out.get(k) ?? { wall: 0, cpu: 0 };
        v.wall += wall / 1000;
        v.cpu += cpu / 1000;
        out.set(k, v);
      };
      add('round (main thread)', call.dur!, call.tdur ?? 0);
      // the outermost event of a group inside the call counts once, its children with it
      const inside = main
        .filter((e) => e !== call && e.ts >= t0 && e.ts + e.dur! <= t1)
        .sort((a, b) => a.ts - b.ts || b.dur! - a.dur!);
      let grouped = 0,
        groupedCpu = 0,
        until = -1;
      for (const e of inside) {
        if (e.ts < until) continue;
        const g = group(e.name);
        if (!g) continue;
        add(g, e.dur!, e.tdur ?? 0);
        grouped += e.dur!;
        groupedCpu += e.tdur ?? 0;
        until = e.ts + e.dur!;
      }
      add(REST, call.dur! - grouped, (call.tdur ?? 0) - groupedCpu);
      // background work that ran during the round, outermost V8 events only
      let bgUntil = new Map<number, number>();
      for (const e of workers.filter((w) => w.ts >= t0 && w.ts < t1).sort((a, b) => a.ts - b.ts || b.dur! - a.dur!)) {
        if (e.ts < (bgUntil.get(e.tid) ?? -1)) continue;
        bgUntil = bgUntil.set(e.tid, e.ts + e.dur!);
        const kind = /Turbofan/.test(e.name)
          ? 'TurboFan'
          : /Maglev/.test(e.name)
            ? 'Maglev'
            : /GC/.test(e.name)
              ? 'GC'
              : /Baseline|Sparkplug/.test(e.name)
                ? 'baseline'
                : 'other V8';
        add(`background: ${kind} (CPU, jobs)`, 1000, e.tdur ?? 0);
      }
      return out;
    });
}

/** What this file reads of a CDP CPU profile. */
interface Profile {
  nodes: {
    id: number;
    callFrame: { functionName: string; url: string; lineNumber: number; columnNumber: number };
    children?: number[];
  }[];
  samples?: number[];
  timeDeltas?: number[];
}

/** Self time (ms) of the CPU profile's samples in the layout rounds, by name, and the glyph measurement's total. */
function splitProfile(profile: Profile, maps: Map<string, SourceMap>): Map<string, number> {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map<number, number>();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const named = new Map<number, string>();
  const nameOf = (id: number): string => {
    let s = named.get(id);
    if (s !== undefined) return s;
    const f = byId.get(id)!.callFrame;
    const file = f.url.split('/').pop() ?? '';
    const o = maps.get(file)?.origin(f.lineNumber, f.columnNumber);
    s = o
      ? `${o.source.replace(/^.*\/src\//, 'src/')}: ${o.name ?? f.functionName}`
      : f.url
        ? `(other script) ${f.functionName}`
        : f.functionName || '(native)';
    named.set(id, s);
    return s;
  };
  const out = new Map<string, number>();
  const add = (k: string, ms: number) => out.set(k, (out.get(k) ?? 0) + ms);
  const deltas = profile.timeDeltas ?? [];
  for (let i = 0; i < profile.samples!.length; i++) {
    const id = profile.samples![i],
      ms = (deltas[i + 1] ?? 0) / 1000;
    const name = nameOf(id);
    if (name === '(idle)' || name === '(root)') continue;
    add(name, ms);
    // the glyph measurement: anything under canvas-metrics.ts's measure
    for (let a: number | undefined = id; a !== undefined; a = parent.get(a))
      if (nameOf(a).includes('canvas-metrics.ts')) {
        add('= canvas glyph measurement (canvas-metrics.ts and what it calls)', ms);
        break;
      }
  }
  return out;
}

const site = await buildAndServe({ sourcemap: true });
const maps = new Map<string, SourceMap>();
for (const f of readdirSync(join(site.dir, 'assets')))
  if (f.endsWith('.js.map'))
    maps.set(f.slice(0, -4), new SourceMap(JSON.parse(readFileSync(join(site.dir, 'assets', f), 'utf8'))));

const rounds: Map<string, { wall: number; cpu: number }>[][] = [];
const samples: Map<string, number>[] = [];
for (let k = 0; k < PAGES; k++) {
  let p = await openLabelsPage(site.url);
  rounds.push(splitTrace(await trace(p)));
  await p.close();
  p = await openLabelsPage(site.url);
  await p.cdp.send('Profiler.enable');
  await p.cdp.send('Profiler.setSamplingInterval', { interval: 100 });
  // only the layout rounds are profiled; measureText's rounds run between them unrecorded
  const parts: Map<string, number>[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    await round(p.page, r, 'plain');
    await p.cdp.send('Profiler.start');
    await round(p.page, r, 'layout');
    parts.push(splitProfile((await p.cdp.send('Profiler.stop')).profile as Profile, maps));
  }
  const all = new Map<string, number>();
  for (const m of parts) for (const [k, v] of m) all.set(k, (all.get(k) ?? 0) + v / ROUNDS);
  samples.push(all);
  await p.close();
}
const fixed: { first: number[]; firstCpu: number[]; rest: number[]; restCpu: number[] } = {
  first: [],
  firstCpu: [],
  rest: [],
  restCpu: [],
};
for (let k = 0; k < PAGES; k++) {
  const p = await openLabelsPage(site.url);
  await round(p.page, 0, 'plain');
  let c0 = await p.threadMs();
  fixed.first.push(await round(p.page, 0, 'layout', LABELS.slice(0, 50)));
  fixed.firstCpu.push((await p.threadMs()) - c0);
  c0 = await p.threadMs();
  fixed.rest.push(await round(p.page, 0, 'layout', LABELS.slice(50)));
  fixed.restCpu.push((await p.threadMs()) - c0);
  await p.close();
}
await site.close();

type Round = Map<string, { wall: number; cpu: number }>;
const keys = [...new Set(rounds.flat().flatMap((m) => [...m.keys()]))];
const cell = (sel: (page: Round[]) => Round[], k: string, f: 'wall' | 'cpu') =>
  fmt(median(rounds.map((page) => median(sel(page).map((m) => m.get(k)?.[f] ?? 0)))), 2);
const first = (page: Round[]) => [page[0]];
const cold = (page: Round[]) => page;
printTable(
  `The layout rounds in a fresh page, by what the main thread did (ms; median over ${PAGES} pages of round 1 alone and of rounds 1-${ROUNDS}; background rows: CPU ms meanwhile, and the count of outermost jobs)`,
  [
    ['', 'round 1 wall', 'round 1 CPU', `rounds 1-${ROUNDS} wall`, `rounds 1-${ROUNDS} CPU`],
    ...keys.map((k) =>
      k.startsWith('background')
        ? [k, cell(first, k, 'wall'), cell(first, k, 'cpu'), cell(cold, k, 'wall'), cell(cold, k, 'cpu')].map((c, i) =>
            i === 1 || i === 3 ? fmt(Number(c), 0) : c,
          )
        : [k, cell(first, k, 'wall'), cell(first, k, 'cpu'), cell(cold, k, 'wall'), cell(cold, k, 'cpu')],
    ),
  ],
);
const names = [...new Set(samples.flatMap((m) => [...m.keys()]))];
const mean = names
  .map((n) => [n, median(samples.map((m) => m.get(n) ?? 0))] as const)
  .sort((a, b) => b[1] - a[1])
  .slice(0, 30);
printTable(
  `CPU profile of the layout rounds 1-${ROUNDS}: self time per round (ms, sampled every 100 us; median over ${PAGES} pages of the mean round)`,
  [['', 'ms per round'], ...mean.map(([n, v]) => [n, fmt(v, 2)])],
);
printTable(`Round 1 in two parts, fresh pages (ms; medians over ${PAGES} pages)`, [
  ['', 'wall', 'CPU'],
  ['the 50 different labels (each case once)', fmt(median(fixed.first), 2), fmt(median(fixed.firstCpu), 2)],
  ['the other 950 of round 1, just after', fmt(median(fixed.rest), 2), fmt(median(fixed.restCpu), 2)],
]);
