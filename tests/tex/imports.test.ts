/**
 * The TeX reader's and writer's files import in one direction: no cycle among src/tex/ (type
 * imports and re-exports count too, as the project's rule says), and nothing above tex/ in
 * the layers (tex/ -> figure/ -> spline/).
 */
import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const TEX = fileURLToPath(new URL('../../src/tex/', import.meta.url));
const FILES = readdirSync(TEX).filter((f) => f.endsWith('.ts'));

/** The module specifiers a file imports or re-exports (`import type` included). */
function specifiers(source: string): string[] {
  const out: string[] = [];
  const re = /^\s*(?:import|export)\s[^;]*?\sfrom\s+'([^']+)'|^\s*import\s+'([^']+)'/gms;
  for (let m = re.exec(source); m; m = re.exec(source)) out.push(m[1] ?? m[2]);
  return out;
}

/** The src/tex/ files each file imports, by file name. */
function graph(): Map<string, string[]> {
  const g = new Map<string, string[]>();
  for (const f of FILES) {
    const deps = specifiers(readFileSync(TEX + f, 'utf8'))
      .filter((s) => s.startsWith('./'))
      .map((s) => s.slice(2).replace(/\.js$/, '.ts'));
    g.set(f, deps);
  }
  return g;
}

/** A cycle in the graph as a list of files (the first repeated at the end), or null. */
function findCycle(g: Map<string, string[]>): string[] | null {
  const state = new Map<string, 'open' | 'done'>();
  const path: string[] = [];
  const visit = (f: string): string[] | null => {
    if (state.get(f) === 'done') return null;
    if (state.get(f) === 'open') return [...path.slice(path.indexOf(f)), f];
    state.set(f, 'open');
    path.push(f);
    for (const d of g.get(f) ?? []) {
      const c = visit(d);
      if (c) return c;
    }
    path.pop();
    state.set(f, 'done');
    return null;
  };
  for (const f of g.keys()) {
    const c = visit(f);
    if (c) return c;
  }
  return null;
}

describe('imports of src/tex', () => {
  it('reads every import form, type imports and re-exports too', () => {
    const src = [
      "import type { A } from './a.js';",
      "import { b, type C } from './b.js';",
      "import {\n  d,\n  e,\n} from './d.js';",
      "export { f } from './f.js';",
      "export type { G } from './g.js';",
      "import './side.js';",
    ].join('\n');
    expect(specifiers(src)).toEqual(['./a.js', './b.js', './d.js', './f.js', './g.js', './side.js']);
    expect(
      findCycle(
        new Map([
          ['a.ts', ['b.ts']],
          ['b.ts', ['a.ts']],
        ]),
      ),
    ).toEqual(['a.ts', 'b.ts', 'a.ts']);
  });

  it('has no cycle', () => {
    const g = graph();
    expect(g.size).toBeGreaterThan(10);
    for (const deps of g.values()) for (const d of deps) expect(FILES, `import of ${d}`).toContain(d);
    expect(findCycle(g)).toBeNull();
  });

  it('imports nothing above tex/ (figure/ and spline/ only, besides itself)', () => {
    for (const f of FILES) {
      for (const s of specifiers(readFileSync(TEX + f, 'utf8'))) {
        expect(s, `${f} imports ${s}`).toMatch(/^\.\/[\w-]+\.js$|^\.\.\/(figure|spline)\/[\w/-]+\.js$/);
      }
    }
  });
});
