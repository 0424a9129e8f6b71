// The npm package as a user gets it: packed by `npm pack`, installed into an empty folder,
// imported from Node and type-checked from TypeScript.
import { describe, it, expect, beforeAll } from 'vitest';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT, installTarball, packTarball, run } from './tarball.js';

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
