// The npm package as a user gets it: packed by `npm pack`, installed into an empty folder,
// imported from Node and type-checked from TypeScript.
import { describe, it, expect, beforeAll } from 'vitest';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';
import { ROOT, installTarball, packTarball, run } from './tarball.js';
import { D3_AREA_PATHS, D3_INPUTS, D3_LINE_PATHS, normalizePath } from '../spline/d3-natural.js';

/** Whether TeX is here; under CI=true its absence fails the test instead of skipping it. */
function texAvailable(): boolean {
  try {
    execFileSync('kpsewhich', ['--version'], { stdio: 'ignore' });
    return true;
  } catch {
    if (process.env.CI === 'true') throw new Error('kpsewhich not found (CI=true: TeX tests must run)');
    return false;
  }
}

let tarball = '';
let project = '';

beforeAll(() => {
  tarball = packTarball();
  project = installTarball(tarball);
}, 240_000);

const node = (code: string) =>
  execFileSync(process.execPath, ['--input-type=module', '-e', code], { cwd: project, encoding: 'utf8' });

describe('the packed npm package', () => {
  it('ships the built library, the macro package and the README, and no sources or tests', () => {
    const files = run('tar', ['tzf', tarball], ROOT).split('\n').filter(Boolean);
    expect(files).toContain('package/dist/lib/index.js');
    expect(files).toContain('package/dist/lib/index.d.ts');
    expect(files).toContain('package/dist/lib/spline/index.js');
    expect(files).toContain('package/dist/lib/cli.js');
    expect(files).toContain('package/dist/cjs/index.js');
    expect(files).toContain('package/dist/cjs/index.d.ts');
    expect(files).toContain('package/dist/cjs/spline/index.d.ts');
    expect(files).toContain('package/dist/cjs/package.json');
    expect(files.some((f) => f.startsWith('package/dist/cjs/cli'))).toBe(false);
    expect(files).toContain('package/public/pspictures.sty');
    expect(files).toContain('package/CHANGELOG.md');
    expect(files).toContain('package/README.md');
    expect(files).toContain('package/LICENSE');
    expect(files).toContain('package/public/pspictures.sty');
    expect(files).toContain('package/public/spline.sty');
    expect(files).toContain('package/package.json');
    expect(files.some((f) => f.startsWith('package/src/') || f.startsWith('package/tests/'))).toBe(false);
    expect(files.some((f) => f.includes('/editor/'))).toBe(false);
  });

  it('has no runtime dependencies', () => {
    const pkg = JSON.parse(readFileSync(join(project, 'node_modules/pspictures/package.json'), 'utf8'));
    expect(pkg.dependencies ?? {}).toEqual({});
    expect(pkg.type).toBe('module');
    expect(pkg.sideEffects).toBe(false);
  });

  it("imports from Node and solves the manual's worked example", () => {
    const out = node(`import { spline } from 'pspictures';
      const p = spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]);
      console.log(JSON.stringify({ closed: p.closed, data: Array.from(p.data) }));`);
    const { closed, data } = JSON.parse(out);
    expect(closed).toBe(false);
    // The manual prints: 0.0 1.0 moveto 1.26195 1.006 2.52391 1.012 3.0 2.0 curveto ...
    const printed = [
      0, 1, 1.26195, 1.006, 2.52391, 1.012, 3, 2, 3.47609, 2.988, 3.16669, 4.95839, 4, 5, 4.83331, 5.04161, 6.80963,
      3.15477, 8, 2, 9.19037, 0.84523, 9.59546, 0.42259, 10, 0,
    ];
    expect(data).toHaveLength(printed.length);
    data.forEach((v: number, i: number) => expect(Math.abs(v - printed[i])).toBeLessThan(3e-4));
  });

  it('resolves the TeX packages through the exports map', () => {
    for (const sty of ['pspictures.sty', 'spline.sty']) {
      const url = node(`console.log(import.meta.resolve('pspictures/${sty}'))`).trim();
      expect(url).toMatch(new RegExp(`/node_modules/pspictures/public/${sty.replace('.', '\\.')}$`));
      expect(readFileSync(new URL(url), 'latin1')).toContain(`\\Provides`);
    }
  });

  it('offers the solver alone as pspictures/spline', () => {
    const out = node(`import { spline } from 'pspictures/spline';
      console.log(spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed' }).data.length);`);
    expect(Number(out)).toBe(2 + 6 * 4);
  });

  it("runs every JavaScript example of the README's library section as it is printed", () => {
    const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
    const library = readme.slice(readme.indexOf('## The library'), readme.indexOf('## The command line'));
    const blocks = [...library.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]);
    expect(blocks.length).toBeGreaterThanOrEqual(5);
    blocks.forEach((code, i) => {
      // Node has no Path2D: a stand-in with the three methods tracePath calls, counting them
      const shim = `globalThis.Path2D = class { constructor() { globalThis.traced = 0; }
        moveTo() { globalThis.traced++; } bezierCurveTo() { globalThis.traced++; } closePath() {} };`;
      const file = join(project, `readme-${i}.mjs`);
      // each example runs as a module of its own, importing the installed package
      const lines = code.trimEnd().split('\n');
      writeFileSync(file, `${shim}\n${code}\nconsole.log('ok ${i}');\n`);
      const out = execFileSync(process.execPath, [file], { cwd: project, encoding: 'utf8' });
      expect(out.trim(), `README example ${i + 1}:\n${lines.slice(0, 3).join('\n')}`).toBe(`ok ${i}`);
    });
  });
});

/** What a bundler makes of `entry` (an ES module in the user's project): minified, one chunk. */
async function bundle(name: string, entry: string): Promise<string> {
  const file = join(project, `${name}.js`);
  writeFileSync(file, entry);
  const result = await build({
    root: project,
    configFile: false,
    logLevel: 'silent',
    build: { write: false, minify: true, lib: { entry: file, formats: ['es'], fileName: name } },
  });
  const outputs = (Array.isArray(result) ? result : [result]).flatMap((r) => ('output' in r ? r.output : []));
  const chunks = outputs.filter((o) => o.type === 'chunk');
  expect(chunks).toHaveLength(1);
  return (chunks[0] as { code: string }).code;
}

describe('in a bundle and with d3, from the tarball', () => {
  for (const from of ['pspictures', 'pspictures/spline']) {
    it(`a Vite bundle of { spline } from '${from}' is under 7 KB gzipped, and solves`, async () => {
      const code = await bundle(`spline-${from.replace('/', '-')}`, `export { spline } from '${from}';`);
      const gzipped = gzipSync(code).length;
      expect(gzipped).toBeLessThan(7 * 1024);
      expect(gzipped).toBeGreaterThan(1024); // the solver is in it
      // none of the rest of the library: the figure, the TeX reader, the back ends, pathData
      expect(code).not.toMatch(/PSpicture|<svg|curveto|latin1Slice|TextDecoder/);
      const out = join(project, `bundled-${from.replace('/', '-')}.mjs`);
      writeFileSync(out, code);
      const printed = execFileSync(
        process.execPath,
        [
          '--input-type=module',
          '-e',
          `import { spline } from ${JSON.stringify(pathToFileURL(out).href)};
          console.log(spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]).data.length);`,
        ],
        { cwd: project, encoding: 'utf8' },
      );
      expect(Number(printed)).toBe(26);
    }, 120_000);
  }

  it("d3.line().curve(curveSpline()) and d3.area() draw curveNatural's paths for d3's own test inputs", () => {
    // d3-shape from this repository's dev dependencies, the package from the installed tarball
    const d3 = pathToFileURL(join(ROOT, 'node_modules/d3-shape/dist/d3-shape.mjs')).href;
    const out = node(`import { line, area, curveNatural } from ${JSON.stringify(d3)};
      import { curveSpline } from 'pspictures/spline';
      import { curveSpline as fromRoot } from 'pspictures';
      const inputs = ${JSON.stringify(D3_INPUTS)};
      const draw = (shape, curve, digits) => inputs.map((d) => shape().curve(curve).digits(digits)(d));
      console.log(JSON.stringify({
        ours: [draw(line, curveSpline(), 3), draw(area, curveSpline(), 3)],
        theirs: [draw(line, curveNatural, 3), draw(area, curveNatural, 3)],
        full: [draw(line, fromRoot(), null), draw(area, fromRoot(), null)],
      }));`);
    const { ours, theirs, full } = JSON.parse(out);
    expect(ours).toEqual(theirs);
    expect(ours[0][3]).toBe('M0,1C0.333,2,0.667,3,1,3C1.333,3,1.667,2,2,1');
    // at full precision, the paths d3's own tests expect of curveNatural
    expect(full[0].map(normalizePath)).toEqual(D3_LINE_PATHS);
    expect(full[1].map(normalizePath)).toEqual(D3_AREA_PATHS);
  });
});

describe('versions and the TeX install', () => {
  it('package.json, the installed package, --version and the CHANGELOG name one version', () => {
    const { version } = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
    expect(version).toMatch(/^\d+\.\d+\.\d+(-[\w.]+)?$/);
    expect(JSON.parse(readFileSync(join(project, 'node_modules/pspictures/package.json'), 'utf8')).version).toBe(
      version,
    );
    const cli = execFileSync(
      process.execPath,
      [join(project, 'node_modules/pspictures/dist/lib/cli.js'), '--version'],
      {
        encoding: 'utf8',
      },
    );
    expect(cli).toBe(`pspictures ${version}\n`);
    // Keep a Changelog: Unreleased first, then the newest release, which is package.json's
    const changelog = readFileSync(join(project, 'node_modules/pspictures/CHANGELOG.md'), 'utf8');
    const sections = [...changelog.matchAll(/^## \[([^\]]+)\](?: - (\d{4}-\d{2}-\d{2}))?$/gm)];
    expect(sections[0][1]).toBe('Unreleased');
    expect(sections[1][1]).toBe(version);
    expect(sections[1][2]).toMatch(/^\d{4}-\d{2}-\d{2}$/);
  });

  it('the README is ordered for the package page: install and the library first, then the CLI, TeX, the editor, the design', () => {
    const readme = readFileSync(join(project, 'node_modules/pspictures/README.md'), 'utf8');
    const sections = [...readme.matchAll(/^## (.+)$/gm)].map((m) => m[1]);
    expect(sections).toEqual([
      'The library',
      'The command line',
      'The TeX package',
      'The editor',
      'Development',
      'Design',
      'License',
    ]);
    const library = readme.slice(readme.indexOf('## The library'));
    expect(library.indexOf('npm install pspictures')).toBeLessThan(library.indexOf('```js'));
  });

  it("the README's pictures are in the package, at the paths the README gives", () => {
    const readme = readFileSync(join(project, 'node_modules/pspictures/README.md'), 'utf8');
    const images = [...readme.matchAll(/!\[[^\]]*\]\(([^)]+)\)/g)].map((m) => m[1]);
    expect(images.length).toBeGreaterThanOrEqual(3);
    for (const image of images) {
      expect(image).not.toMatch(/^[a-z]+:/); // no repository URL in package.json: relative paths
      expect(existsSync(join(project, 'node_modules/pspictures', image)), image).toBe(true);
    }
  });

  it.skipIf(!texAvailable())("the README's one-line TeX install puts pspictures.sty where kpsewhich finds it", () => {
    const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
    const line = /```sh\n(.*kpsewhich -var-value TEXMFHOME.*)\n```/.exec(readme)?.[1];
    expect(line).toBeDefined();
    const texmfhome = mkdtempSync(join(tmpdir(), 'pspictures-texmfhome-'));
    const env = { ...process.env, TEXMFHOME: texmfhome };
    execFileSync('bash', ['-c', line!], { cwd: project, env, encoding: 'utf8' });
    const found = execFileSync('kpsewhich', ['pspictures.sty'], { cwd: tmpdir(), env, encoding: 'utf8' }).trim();
    expect(found).toBe(join(texmfhome, 'tex/generic/pspictures/pspictures.sty'));
    // and plain TeX and LaTeX load it from there, in a folder that has no copy of its own
    const doc = mkdtempSync(join(tmpdir(), 'pspictures-texdoc-'));
    for (const [engine, source] of [
      ['tex', String.raw`\input pspictures.sty \PSunit=1cm \PSpicture{1\PSunit}{1\PSunit}\endPSpicture \bye`],
      ['latex', String.raw`\documentclass{article}\usepackage{pspictures}\begin{document}x\end{document}`],
    ]) {
      writeFileSync(join(doc, `${engine}.tex`), source);
      execFileSync(engine, ['-interaction=nonstopmode', `${engine}.tex`], { cwd: doc, env, stdio: 'pipe' });
      expect(readFileSync(join(doc, `${engine}.log`), 'utf8')).toContain(found);
    }
  });
});
