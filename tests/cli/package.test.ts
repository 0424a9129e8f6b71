// The CLI as a user gets it: the package packed by `npm pack` (the lead's helper compiles it
// into a private staging folder, never the shared dist/), installed into an empty folder, and
// run there with `npx pspictures`.
import { describe, it, expect, beforeAll } from 'vitest';
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { installTarball, packTarball } from '../package/tarball.js';

let project = '';

beforeAll(() => {
  project = installTarball(packTarball());
  writeFileSync(
    join(project, 'fig.tex'),
    String.raw`\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}
\spline{0 1 3 2 4 5} \PSarrow{0 0 3 0} \CTX{$x$}{2 2.5}
\endPSpicture
`,
  );
}, 240_000);

const npx = (args: string[]) =>
  spawnSync('npx', ['--no-install', 'pspictures', ...args], { cwd: project, encoding: 'utf8' });

describe('npx pspictures from the packed tarball', () => {
  it('--help and --version', () => {
    const help = npx(['--help']);
    expect(help.status, help.stderr).toBe(0);
    expect(help.stdout).toMatch(/pspictures convert FILE\.\.\. \[-t FORMAT\] \[-o OUT\]/);
    const v = npx(['--version']);
    const pkg = JSON.parse(readFileSync(join(project, 'node_modules/pspictures/package.json'), 'utf8'));
    expect(v.stdout.trim()).toBe(`pspictures ${pkg.version}`);
  });

  it('converts a file to SVG and to EPS, and checks it', () => {
    const svg = npx(['convert', 'fig.tex', '--to', 'svg']);
    expect(svg.status, svg.stderr).toBe(0);
    expect(svg.stdout).toMatch(/^<\?xml[^]*<path d="M0 1C[^]*<\/svg>\n$/);
    const eps = npx(['convert', 'fig.tex', '--to', 'eps', '-o', 'fig.eps']);
    expect(eps.status, eps.stderr).toBe(0);
    expect(readFileSync(join(project, 'fig.eps'), 'utf8')).toMatch(
      // the spline rises to y = 5 over a 3-unit box: the bounds cover it (issue 10)
      /^%!PS-Adobe-3\.0 EPSF-3\.0\n%%BoundingBox: 0 0 114 144\n/,
    );
    const check = npx(['check', 'fig.tex']);
    expect(check.status).toBe(0);
    expect(check.stdout).toBe('fig.tex: 1 picture, 0 errors, 1 warning\n');
    expect(check.stderr).toMatch(/^fig\.tex: picture 1: warning: the drawing reaches past the picture box/);
    const bad = npx(['convert', 'fig.tex']);
    expect(bad.status).toBe(2);
    // the issue's own words: the format from -o, convert as the default command
    const short = npx(['-t', 'svg', '-o', 'a.svg', 'fig.tex']);
    expect(short.status, short.stderr).toBe(0);
    expect(readFileSync(join(project, 'a.svg'), 'utf8')).toBe(svg.stdout);
  });
});
