// The command line's conventions, shared with pandoc, fig2dev and svgo: -t for --to, the format
// from -o's extension, formats in any case, -v/--version, check over several files, OS errors
// in words, and convert of several inputs into a folder.
import { describe, it, expect, beforeAll } from 'vitest';
import { chmodSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parse } from '../../src/tex/index.js';
import { exportFigure } from '../../src/export/index.js';
import { describeOSError } from '../../src/cli-io.js';
import { ROOT, compileCli, runCli, runCliUnprivileged } from './helpers.js';

const ONE = String.raw`\PSpicture{4\PSunit}{3\PSunit}\spline{0 0 1 2 3 1}\endPSpicture`;
const TWO = String.raw`\PSpicture{4\PSunit}{3\PSunit}\PSline{0 0 1 1}\endPSpicture
\PSpicture{4\PSunit}{3\PSunit}\PScircle{2 1.5 1}\foo\endPSpicture`;
const BAD = String.raw`\PSpicture{4\PSunit}{3\PSunit}
\spline{0 0 1}
\endPSpicture`;

let cli = '';
let work = '';
const pspictures = (args: string[], input?: string) => runCli(cli, work, args, input);
const expected = (tex: string, format: Parameters<typeof exportFigure>[1], k = 0) =>
  exportFigure(parse(tex).figures[k], format);
const read = (file: string) => readFileSync(join(work, file), 'utf8');

beforeAll(() => {
  cli = compileCli();
  work = mkdtempSync(join(tmpdir(), 'pspictures-conventions-'));
  chmodSync(work, 0o777);
  writeFileSync(join(work, 'one.tex'), ONE);
  writeFileSync(join(work, 'two.tex'), TWO);
  writeFileSync(join(work, 'bad.tex'), BAD);
  mkdirSync(join(work, 'a'));
  mkdirSync(join(work, 'b'));
  writeFileSync(join(work, 'a/fig.tex'), ONE);
  writeFileSync(join(work, 'b/fig.tex'), TWO);
}, 120_000);

describe('choosing the format', () => {
  it('-t is --to, in every spelling', () => {
    const svg = expected(ONE, 'svg');
    for (const args of [['-t', 'svg'], ['-tsvg'], ['-t=svg'], ['--to=svg'], ['--to', 'svg']]) {
      const r = pspictures(['convert', 'one.tex', ...args]);
      expect(r.status, args.join(' ')).toBe(0);
      expect(r.stdout).toBe(svg);
    }
  });

  it('formats are case-insensitive: --to SVG, -t Eps', () => {
    expect(pspictures(['convert', 'one.tex', '--to', 'SVG']).stdout).toBe(expected(ONE, 'svg'));
    expect(pspictures(['convert', 'one.tex', '-t', 'Eps']).stdout).toBe(expected(ONE, 'eps'));
    expect(pspictures(['convert', 'one.tex', '-t', 'PDF']).stderr).toMatch(
      /unknown format "PDF" \(use one of ps, eps, svg, tikz, tex\)/,
    );
  });

  it("without --to, -o's extension says, in any case", () => {
    for (const [file, format] of [
      ['x.svg', 'svg'],
      ['x.EPS', 'eps'],
      ['x.ps', 'ps'],
      ['x.tikz', 'tikz'],
      ['x.TeX', 'tex'],
    ] as const) {
      const r = pspictures(['convert', 'one.tex', '-o', file]);
      expect(r.status, `${file}: ${r.stderr}`).toBe(0);
      expect(read(file)).toBe(expected(ONE, format));
    }
  });

  it('--to wins over the extension; an extension that names no format is a usage error', () => {
    expect(pspictures(['convert', 'one.tex', '--to', 'eps', '-o', 'eps.svg']).status).toBe(0);
    expect(read('eps.svg')).toBe(expected(ONE, 'eps'));
    for (const file of ['x.pdf', 'noext']) {
      const r = pspictures(['convert', 'one.tex', '-o', file]);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(`cannot tell the format from "${file}": give --to FORMAT`);
      expect(existsSync(join(work, file))).toBe(false);
    }
    const folder = pspictures(['convert', 'one.tex', 'two.tex', '-o', 'nofmt/']);
    expect(folder.status).toBe(2);
    expect(folder.stderr).toMatch(/convert needs --to FORMAT/);
    expect(existsSync(join(work, 'nofmt'))).toBe(false);
  });
});

describe('convert is the default command', () => {
  it('pspictures -t svg -o a.svg one.tex converts, as pandoc does; a word that is no file is an unknown command', () => {
    const r = pspictures(['-t', 'svg', '-o', 'default.svg', 'one.tex']);
    expect(r.status, r.stderr).toBe(0);
    expect(read('default.svg')).toBe(expected(ONE, 'svg'));
    expect(pspictures(['one.tex', '-t', 'tikz']).stdout).toBe(expected(ONE, 'tikz'));
    const missing = pspictures(['missing.tex', '-t', 'svg']);
    expect(missing.stderr).toBe('pspictures: cannot read missing.tex: no such file or directory\n');
    const word = pspictures(['draw', '-t', 'svg']);
    expect(word.status).toBe(2);
    expect(word.stderr).toMatch(/unknown command "draw"/);
  });
});

describe('-v, --version', () => {
  it("print package.json's version, one line, exit 0", () => {
    const { version } = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
    for (const flag of ['-v', '--version', '-V']) {
      const r = pspictures([flag]);
      expect(r.status).toBe(0);
      expect(r.stdout).toBe(`pspictures ${version}\n`);
    }
    expect(pspictures(['--help']).stdout).toMatch(/-v \| --version/);
  });
});

describe('check over several files', () => {
  it('a summary for each file and a total; exit 1 when any has errors', () => {
    const r = pspictures(['check', 'one.tex', 'two.tex', 'bad.tex']);
    expect(r.status).toBe(1);
    expect(r.stdout).toBe(
      'one.tex: 1 picture, 0 errors, 0 warnings\n' +
        'two.tex: 2 pictures, 0 errors, 1 warning\n' +
        'bad.tex: 1 picture, 1 error, 0 warnings\n' +
        '3 files checked: 4 pictures, 1 error, 1 warning\n',
    );
    expect(r.stderr).toMatch(/^two\.tex:2:49: warning: unknown command \\foo/m);
    expect(r.stderr).toMatch(/^bad\.tex:2:1: \\spline needs an even number/m);
    expect(pspictures(['check', 'one.tex', 'two.tex']).status).toBe(0);
  });

  it('a file that cannot be read is named, the others are still checked, exit 2', () => {
    const r = pspictures(['check', 'one.tex', 'missing.tex', 'a']);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe(
      'pspictures: cannot read missing.tex: no such file or directory\npspictures: cannot read a: is a directory\n',
    );
    expect(r.stdout).toBe(
      'one.tex: 1 picture, 0 errors, 0 warnings\n1 file checked (2 more could not be read): 1 picture, 0 errors, 0 warnings\n',
    );
  });
});

describe('OS errors in words', () => {
  it('no such file, is a directory, permission denied', () => {
    expect(pspictures(['convert', 'nope.tex', '-t', 'svg']).stderr).toBe(
      'pspictures: cannot read nope.tex: no such file or directory\n',
    );
    expect(pspictures(['convert', 'a', '-t', 'svg']).stderr).toBe('pspictures: cannot read a: is a directory\n');
    writeFileSync(join(work, 'secret.tex'), ONE, { mode: 0o600 });
    chmodSync(join(work, 'secret.tex'), 0o000);
    const denied = runCliUnprivileged(cli, work, ['convert', 'secret.tex', '-t', 'svg']);
    expect(denied.status).toBe(2);
    expect(denied.stderr).toBe('pspictures: cannot read secret.tex: permission denied\n');
  });

  it("describeOSError: the words for a code, else the text of Node's message", () => {
    expect(describeOSError(Object.assign(new Error('EACCES: permission denied, open x'), { code: 'EACCES' }))).toBe(
      'permission denied',
    );
    expect(
      describeOSError(Object.assign(new Error('EISDIR: illegal operation on a directory, read'), { code: 'EISDIR' })),
    ).toBe('is a directory');
    expect(
      describeOSError(
        Object.assign(new Error("EXDEV: cross-device link not permitted, rename 'a' -> 'b'"), { code: 'EXDEV' }),
      ),
    ).toBe('cross-device link not permitted');
  });
});

describe('convert of several inputs into a folder', () => {
  it('-o DIR/ names the files from the inputs and picture numbers, creating DIR', () => {
    const r = pspictures(['convert', 'one.tex', 'two.tex', '-t', 'svg', '-o', 'out/']);
    expect(r.status, r.stderr).toBe(0);
    expect(readdirSync(join(work, 'out')).sort()).toEqual(['one.svg', 'two-1.svg', 'two-2.svg']);
    expect(read('out/one.svg')).toBe(expected(ONE, 'svg'));
    expect(read('out/two-2.svg')).toBe(expected(TWO, 'svg', 1));
    expect(r.stderr).toMatch(/wrote out\/one\.svg, out\/two-1\.svg, out\/two-2\.svg\n$/);
  });

  it('an existing folder without the slash is a folder too; --picture K applies to each input', () => {
    mkdirSync(join(work, 'existing'));
    const r = pspictures(['convert', 'one.tex', 'two.tex', '-t', 'eps', '--picture', '1', '-o', 'existing']);
    expect(r.status, r.stderr).toBe(0);
    expect(readdirSync(join(work, 'existing')).sort()).toEqual(['one.eps', 'two.eps']);
    expect(read('existing/two.eps')).toBe(expected(TWO, 'eps', 0));
    const far = pspictures(['convert', 'one.tex', 'two.tex', '-t', 'eps', '--picture', '2', '-o', 'far/']);
    expect(far.status).toBe(2);
    expect(far.stderr).toMatch(/--picture 2: one\.tex holds one picture/);
    expect(existsSync(join(work, 'far'))).toBe(false);
  });

  it('several inputs need a folder; standard input has no name to give', () => {
    const r = pspictures(['convert', 'one.tex', 'two.tex', '-t', 'svg', '-o', 'several.svg']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/2 inputs need a folder to write into: -o DIR\//);
    const stdin = pspictures(['convert', '-', '-t', 'svg', '-o', 'in/'], ONE);
    expect(stdin.status).toBe(2);
    expect(stdin.stderr).toMatch(/standard input \(-\) has no name to write into a folder; give -o FILE/);
    expect(existsSync(join(work, 'several.svg')) || existsSync(join(work, 'in'))).toBe(false);
  });

  it('a name clash (a/fig.tex and b/fig.tex) is refused before anything is written', () => {
    const r = pspictures(['convert', 'a/fig.tex', 'b/fig.tex', '-t', 'svg', '--picture', '1', '-o', 'clash/']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(
      /a\/fig\.tex and b\/fig\.tex both give clash\/fig\.svg; convert them into different folders/,
    );
    expect(existsSync(join(work, 'clash'))).toBe(false);
  });

  it('an output that would replace an input is refused', () => {
    const r = pspictures(['convert', 'a/fig.tex', '-t', 'tex', '-o', 'a/']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/a\/fig\.tex would replace the input a\/fig\.tex; choose another -o/);
    expect(read('a/fig.tex')).toBe(ONE);
    expect(pspictures(['convert', 'one.tex', '-o', 'one.tex']).stderr).toMatch(/would replace the input one\.tex/);
    expect(read('one.tex')).toBe(ONE);
  });

  it('errors in one input: its diagnostics, the others checked too, exit 1 and no file written', () => {
    const r = pspictures(['convert', 'one.tex', 'bad.tex', 'two.tex', '-t', 'svg', '-o', 'halfway/']);
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/^bad\.tex:2:1: /m);
    expect(existsSync(join(work, 'halfway'))).toBe(false);
  });
});
