/**
 * The architecture of DESIGN.md, checked on the import graph of src/ (TypeScript's own reading
 * of each file's imports: `import`, `import type`, `export ... from` and `import()` alike):
 * no cycles, and imports point down the layers spline <- figure <- tex <- export <- editor, cli,
 * with the library's face (src/index.ts) never reaching the editor.
 */
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';

const SRC = resolve(dirname(fileURLToPath(import.meta.url)), '../src');

type Graph = Map<string, string[]>;

/** Every .ts file under src/, as a path relative to src/ with forward slashes. */
function sourceFiles(dir = SRC): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return sourceFiles(p);
    return e.name.endsWith('.ts') ? [relative(SRC, p).split('\\').join('/')] : [];
  });
}

/** Each file's imports of other files of src/ (packages, Node built-ins and assets left out). */
function importGraph(): Graph {
  const files = new Set(sourceFiles());
  const graph: Graph = new Map();
  for (const file of files) {
    const info = ts.preProcessFile(readFileSync(join(SRC, file), 'utf8'), true, true);
    const deps = new Set<string>();
    for (const { fileName } of info.importedFiles) {
      if (!fileName.startsWith('.')) continue;
      const target = relative(SRC, resolve(SRC, dirname(file), fileName.replace(/\?.*$/, '')))
        .split('\\')
        .join('/')
        .replace(/\.js$/, '.ts');
      if (files.has(target)) deps.add(target);
    }
    graph.set(file, [...deps]);
  }
  return graph;
}

/** The cycles of a graph: its strongly connected components of more than one file, or a file importing itself. */
function cycles(graph: Graph): string[][] {
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const out: string[][] = [];
  const visit = (v: string) => {
    index.set(v, index.size);
    low.set(v, index.get(v)!);
    stack.push(v);
    onStack.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!index.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (onStack.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
    }
    if (low.get(v) !== index.get(v)) return;
    const component: string[] = [];
    let w: string;
    do {
      w = stack.pop()!;
      onStack.delete(w);
      component.push(w);
    } while (w !== v);
    if (component.length > 1 || (graph.get(v) ?? []).includes(v)) out.push(component.sort());
  };
  for (const v of graph.keys()) if (!index.has(v)) visit(v);
  return out;
}

/** Every file reachable from `start`. */
function reachable(graph: Graph, start: string): Set<string> {
  const seen = new Set([start]);
  const todo = [start];
  while (todo.length) for (const w of graph.get(todo.pop()!) ?? []) if (!seen.has(w) && seen.add(w)) todo.push(w);
  return seen;
}

/** The layer of a file: its folder, or the file itself at the top of src/ (the command line's
 * files, cli.ts and its cli-*.ts parts, are one layer). */
const layer = (file: string) =>
  file.includes('/') ? file.slice(0, file.indexOf('/')) : file.replace(/\.ts$/, '').replace(/^cli-.*/, 'cli');

/** What each layer may import besides itself (DESIGN.md: imports point down, type imports too). */
const ALLOWED: Record<string, readonly string[]> = {
  spline: [],
  figure: ['spline'],
  tex: ['figure', 'spline'],
  export: ['tex', 'figure', 'spline'],
  editor: ['export', 'tex', 'figure', 'spline'],
  cli: ['export', 'tex', 'figure', 'spline'],
  index: ['export', 'tex', 'figure', 'spline'],
};

describe('architecture', () => {
  const graph = importGraph();

  it('reads the imports of src/, type imports and export-from included', () => {
    expect(graph.size).toBeGreaterThan(50);
    // a type-only import and an export-from each make an edge
    expect(graph.get('editor/tools/tool.ts')).toContain('editor/state.ts');
    expect(graph.get('index.ts')).toContain('export/index.ts');
    // a dynamic import() too (the editor's lazy back ends)
    expect(graph.get('editor/io.ts')).toContain('export/postscript.ts');
  });

  it('finds a cycle where there is one, and none in a tree', () => {
    const g: Graph = new Map([
      ['a', ['b']],
      ['b', ['c']],
      ['c', ['a', 'd']],
      ['d', []],
      ['e', ['e']],
    ]);
    expect(cycles(g)).toEqual([['a', 'b', 'c'], ['e']]);
    expect(
      cycles(
        new Map([
          ['a', ['b']],
          ['b', []],
        ]),
      ),
    ).toEqual([]);
  });

  it('has no import cycle among the files of src/', () => {
    expect(cycles(graph)).toEqual([]);
  });

  it('imports point down the layers: spline <- figure <- tex <- export <- editor, cli', () => {
    const wrong: string[] = [];
    for (const [file, deps] of graph) {
      const from = layer(file);
      const allowed = ALLOWED[from];
      if (!allowed) {
        wrong.push(`${file}: not in a layer`);
        continue;
      }
      for (const dep of deps) {
        const to = layer(dep);
        if (to !== from && !allowed.includes(to)) wrong.push(`${file} imports ${dep}`);
      }
    }
    expect(wrong).toEqual([]);
  });

  it('the library (src/index.ts) and the command line never reach the editor', () => {
    for (const face of ['index.ts', 'cli.ts']) {
      const editor = [...reachable(graph, face)].filter((f) => layer(f) === 'editor');
      expect(editor, face).toEqual([]);
    }
  });
});
