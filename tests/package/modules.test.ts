// The packed package under every module system a user has: Node's import and require (Node
// >= 20.19), and TypeScript projects under each moduleResolution, ESM and CommonJS, each
// type-checked (its types must be live: an unknown kind is an error) and then run, so
// TypeScript's view of the package is checked against what Node then loads.
import { describe, it, expect, beforeAll } from 'vitest';
import { execFileSync, spawnSync } from 'node:child_process';
import { cpSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, installTarball, packTarball } from './tarball.js';

let project = '';

beforeAll(() => {
  project = installTarball(packTarball());
}, 240_000);

const node = (args: string[], cwd = project) =>
  execFileSync(process.execPath, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

describe('Node', () => {
  it('require() of pspictures and pspictures/spline, from the CommonJS build', () => {
    writeFileSync(
      join(project, 'use.cjs'),
      `const { spline, parse, toSVG, resolve } = require('pspictures');
const solver = require('pspictures/spline');
const p = spline([0, 1, 3, 2, 4, 5]);
const svg = toSVG(resolve(parse('\\\\PSpicture{4\\\\PSunit}{3\\\\PSunit}\\\\spline{0 0 1 2 3 1}\\\\endPSpicture').figures[0]));
console.log(JSON.stringify({
  data: Array.from(p.data), same: solver.spline([0, 1, 3, 2, 4, 5]).data.join() === p.data.join(),
  svg: svg.startsWith('<?xml'), from: require.resolve('pspictures'),
  version: require('pspictures/package.json').version, sty: require.resolve('pspictures/pspictures.sty'),
}));`,
    );
    const r = JSON.parse(node(['use.cjs']));
    expect(r.data).toHaveLength(2 + 2 * 6);
    expect(r.same).toBe(true);
    expect(r.svg).toBe(true);
    expect(r.from).toMatch(/node_modules\/pspictures\/dist\/cjs\/index\.js$/);
    expect(r.version).toBe(JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).version);
    expect(r.sty).toMatch(/node_modules\/pspictures\/public\/pspictures\.sty$/);
  });

  it('import and require give the same names', () => {
    writeFileSync(
      join(project, 'names.mjs'),
      `import { createRequire } from 'node:module';
const require = createRequire(import.meta.url);
const names = (m) => Object.keys(m).filter((k) => k !== 'default').sort().join();
for (const id of ['pspictures', 'pspictures/spline']) {
  const esm = await import(id);
  console.log(id, names(esm) === names(require(id)), Object.keys(esm).length, import.meta.resolve(id));
}`,
    );
    const lines = node(['names.mjs']).trim().split('\n');
    expect(lines[0]).toMatch(/^pspictures true \d+ file:.*\/dist\/lib\/index\.js$/);
    expect(lines[1]).toMatch(/^pspictures\/spline true \d+ file:.*\/dist\/lib\/spline\/index\.js$/);
  });

  it("engines says the Node that is tested: >=20.19, this test's Node", () => {
    const pkg = JSON.parse(readFileSync(join(project, 'node_modules/pspictures/package.json'), 'utf8'));
    expect(pkg.engines).toEqual({ node: '>=20.19' });
    const [major, minor] = process.versions.node.split('.').map(Number);
    expect(major > 20 || (major === 20 && minor >= 19)).toBe(true);
  });
});

// A TypeScript user: imports both entry points, uses a type, and must get an error for an
// unknown kind (so the types are the package's, not \`any\`). The projects have no DOM library
// and check every .d.ts (skipLibCheck off): the package's types must not need the DOM.
const USE = `declare const console: { log(...values: unknown[]): void };
import { spline, type BezierPath } from 'pspictures';
import { spline as solve } from 'pspictures/spline';
const p: BezierPath = spline([0, 0, 1, 1, 2, 0]);
function wrong(): void {
  // @ts-expect-error: an unknown kind is a type error
  solve([0, 0, 1, 1, 2, 0], { kind: 'wobbly' });
}
void wrong;
console.log(p.data.length, solve([0, 0, 1, 1, 2, 0], { kind: 'closed' }).data.length);
`;
// The same through CommonJS's own syntax, for `module: preserve` (a bundler's CommonJS file).
const USE_CTS = USE.replace(
  /import \{ spline, type BezierPath \} from 'pspictures';\nimport \{ spline as solve \} from 'pspictures\/spline';/,
  `import lib = require('pspictures');
import solver = require('pspictures/spline');
const { spline } = lib;
const solve = solver.spline;
type BezierPath = lib.BezierPath;`,
);

const PROJECTS: { name: string; type: 'module' | 'commonjs'; module: string; resolution: string; file: string }[] = [
  { name: 'node10-cjs', type: 'commonjs', module: 'CommonJS', resolution: 'Node10', file: 'use.ts' },
  { name: 'node10-esm', type: 'module', module: 'ES2022', resolution: 'Node10', file: 'use.ts' },
  { name: 'node16-esm', type: 'module', module: 'Node16', resolution: 'Node16', file: 'use.ts' },
  { name: 'node16-cjs', type: 'commonjs', module: 'Node16', resolution: 'Node16', file: 'use.ts' },
  { name: 'nodenext-esm', type: 'module', module: 'NodeNext', resolution: 'NodeNext', file: 'use.ts' },
  { name: 'nodenext-cjs', type: 'commonjs', module: 'NodeNext', resolution: 'NodeNext', file: 'use.ts' },
  { name: 'bundler-esm', type: 'module', module: 'ESNext', resolution: 'Bundler', file: 'use.ts' },
  { name: 'bundler-cjs', type: 'commonjs', module: 'Preserve', resolution: 'Bundler', file: 'use.cts' },
];

describe('TypeScript projects', () => {
  for (const p of PROJECTS) {
    it(`${p.name}: moduleResolution ${p.resolution}, module ${p.module}, a ${p.type} project type-checks and runs`, () => {
      const dir = join(project, p.name);
      mkdirSync(dir, { recursive: true });
      writeFileSync(join(dir, 'package.json'), JSON.stringify({ private: true, type: p.type }));
      writeFileSync(join(dir, p.file), p.file === 'use.cts' ? USE_CTS : USE);
      const compilerOptions = {
        strict: true,
        module: p.module,
        moduleResolution: p.resolution,
        target: 'ES2022',
        lib: ['ES2022'],
        outDir: 'out',
        types: [],
        skipLibCheck: false,
      };
      writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify({ compilerOptions, files: [p.file] }));
      const tsc = spawnSync(
        process.execPath,
        [join(ROOT, 'node_modules/typescript/bin/tsc'), '-p', dir, '--listFiles'],
        {
          encoding: 'utf8',
        },
      );
      expect(
        tsc.stdout
          .split('\n')
          .filter((l) => /error TS\d+/.test(l))
          .join('\n') + tsc.stderr,
      ).toBe('');
      expect(tsc.status).toBe(0);
      // TypeScript read the types of the build Node loads for this module system (node10 knows
      // no conditions: it reads main's neighbour, the CommonJS types, of the same declarations)
      const build = p.type === 'module' && p.resolution !== 'Node10' ? 'lib' : 'cjs';
      const types = tsc.stdout
        .split('\n')
        .filter((l) => l.includes('node_modules/pspictures/'))
        .map((l) => l.replace(/.*node_modules\/pspictures\//, ''));
      expect(types).toContain(`dist/${build}/index.d.ts`);
      expect(types).toContain(`dist/${build}/spline/index.d.ts`);
      expect(types.filter((f) => !f.startsWith(`dist/${build}/`))).toEqual([]);
      const js = join('out', p.file.replace(/ts$/, 'js'));
      // TypeScript wrote the module system of the project: require() for CommonJS, import for ESM
      expect(readFileSync(join(dir, js), 'utf8')).toMatch(
        p.type === 'commonjs' ? /require\("pspictures"\)/ : /from 'pspictures'/,
      );
      expect(node([js], dir)).toBe('14 20\n');
    }, 120_000);
  }
});

describe('why the CommonJS build', () => {
  it('TypeScript refuses a CommonJS project (module node16) the ES build alone under a default condition', () => {
    // a copy of the installed package whose exports offer only the ES build, as a default
    const alt = join(project, 'esm-only');
    cpSync(join(project, 'node_modules/pspictures'), join(alt, 'node_modules/pspictures'), { recursive: true });
    const pkgFile = join(alt, 'node_modules/pspictures/package.json');
    const pkg = JSON.parse(readFileSync(pkgFile, 'utf8'));
    pkg.exports = {
      '.': { types: './dist/lib/index.d.ts', default: './dist/lib/index.js' },
      './spline': { types: './dist/lib/spline/index.d.ts', default: './dist/lib/spline/index.js' },
    };
    writeFileSync(pkgFile, JSON.stringify(pkg));
    writeFileSync(join(alt, 'package.json'), JSON.stringify({ private: true, type: 'commonjs' }));
    writeFileSync(join(alt, 'use.ts'), USE);
    const compilerOptions = {
      strict: true,
      module: 'Node16',
      moduleResolution: 'Node16',
      target: 'ES2022',
      lib: ['ES2022'],
      noEmit: true,
      types: [],
    };
    writeFileSync(join(alt, 'tsconfig.json'), JSON.stringify({ compilerOptions, files: ['use.ts'] }));
    const tsc = spawnSync(process.execPath, [join(ROOT, 'node_modules/typescript/bin/tsc'), '-p', alt], {
      encoding: 'utf8',
    });
    expect(tsc.status).not.toBe(0);
    expect(tsc.stdout).toMatch(
      /error TS1479: The current file is a CommonJS module whose imports will produce 'require' calls; however, the referenced file is an ECMAScript module/,
    );
  }, 120_000);
});
