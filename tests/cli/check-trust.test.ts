// `pspictures check` warns about raw code from someone else and about a drawing past its box;
// `convert --clip` clips EPS and SVG to the box. The CLI runs from its source through tsx.
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { resolve as resolvePath } from 'node:path';

const ROOT = resolvePath(import.meta.dirname, '../..');

function pspictures(args: string[], input: string) {
  return spawnSync(process.execPath, ['--import', 'tsx', resolvePath(ROOT, 'src/cli.ts'), ...args], {
    cwd: ROOT,
    input,
    encoding: 'utf8',
  });
}

const HOSTILE = String.raw`\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}
\PScircle{2 1.5 1}
\PS{(/tmp/x) (w) file}
\CTX{\input /etc/hostname}{2 2.5}
\CTX{\def\a{\a}\a}{2 0.5}
\endPSpicture`;

describe('pspictures check: raw code and the picture box', () => {
  it('reports each item holding raw code as a warning, and exits 0', () => {
    const r = pspictures(['check', '-'], HOSTILE);
    expect(r.status).toBe(0);
    const lines = r.stderr.trim().split('\n');
    expect(lines).toEqual([
      '<stdin>: picture 1, item 2: warning: \\PS code uses a string, file: PostScript beyond drawing paths, which could read, write or delete files when the document is printed; check it',
      "<stdin>: picture 1, item 3: warning: the label's TeX uses \\input (reads or writes files, or runs programs); check it before running TeX",
      "<stdin>: picture 1, item 4: warning: the label's TeX uses \\def (defines or builds commands); check it before running TeX",
    ]);
    expect(r.stdout).toBe('<stdin>: 1 picture, 0 errors, 3 warnings\n');
  });

  it('warns when the drawing reaches past the box; a figure inside it has nothing to say', () => {
    const past = pspictures(
      ['check', '-'],
      String.raw`\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}\spline{0 0 1 3 2 0 3 3}\endPSpicture`,
    );
    expect(past.stderr).toMatch(
      /^<stdin>: picture 1: warning: the drawing reaches past the picture box \(bottom by 0\.0\d\d, top by 0\.0\d\d \\PSunit\)/,
    );
    expect(past.stdout).toBe('<stdin>: 1 picture, 0 errors, 1 warning\n');
    const inside = pspictures(
      ['check', '-'],
      String.raw`\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}\spline{0.5 0.5 1 2 2 1 3 2}\endPSpicture`,
    );
    expect(inside.stderr).toBe('');
    expect(inside.stdout).toBe('<stdin>: 1 picture, 0 errors, 0 warnings\n');
  });

  it('convert --clip keeps the picture box as the bounds and clips; without it the bounds grow', () => {
    const tex = String.raw`\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}\spline{0 0 1 3 2 0 3 3}\endPSpicture`;
    const clipped = pspictures(['convert', '-', '--to', 'svg', '--clip'], tex);
    expect(clipped.status).toBe(0);
    expect(clipped.stdout).toContain('viewBox="0 -3 4 3"');
    expect(clipped.stdout).toContain('<clipPath id="pspictures-box">');
    const grown = pspictures(['convert', '-', '--to', 'svg'], tex);
    expect(grown.stdout).not.toContain('viewBox="0 -3 4 3"');
    expect(pspictures(['convert', '-', '--to', 'eps', '--clip'], tex).stdout).toContain('closepath clip newpath');
    const ps = pspictures(['convert', '-', '--to', 'ps', '--clip'], tex);
    expect(ps.stderr).toBe('pspictures: warning: --clip applies to eps, svg and tikz, not to --to ps; ignored\n');
    expect(pspictures(['convert', '--help'], '').stdout).toMatch(/--clip +clip the drawing to the picture box/);
  });
});
