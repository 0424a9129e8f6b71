// `pspictures format`: pictures rewritten in place, every other byte kept, --check, --picture,
// the refusals, Latin-1 and CRLF files, and a failed write leaving the file whole.
import { describe, it, expect, beforeAll } from 'vitest';
import { chmodSync, copyFileSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { readPictures } from '../../src/tex/index.js';
import { compileCli, runCli, runCliUnprivileged, IS_ROOT } from './helpers.js';

let cli = '';
let work = '';
const PAPER = new URL('../tex/fixtures/paper.tex', import.meta.url);
const original = readFileSync(PAPER);

beforeAll(() => {
  cli = compileCli();
  work = mkdtempSync(join(tmpdir(), 'pspictures-format-'));
  chmodSync(work, 0o777);
}, 120_000);

/** A fresh copy of the paper (Latin-1, LF) in the work folder, as `name`. */
function paper(name: string, transform?: (b: Buffer) => Buffer): string {
  const p = join(work, name);
  writeFileSync(p, transform ? transform(original) : original);
  return p;
}

describe('pspictures format', () => {
  it('--check on the paper lists the two pictures it would rewrite, changes nothing, exits 1', () => {
    const p = paper('check.tex');
    const r = runCli(cli, work, ['format', '--check', 'check.tex']);
    expect(r.status).toBe(1);
    expect(r.stdout).toMatch(/check\.tex: picture 1 \(line \d+\) would change/);
    expect(r.stdout).toMatch(/check\.tex: picture 2 \(line \d+\) would change/);
    // the third picture draws through the author's \myaxes: left alone, and said so
    expect(r.stderr).toMatch(
      /check\.tex:\d+: picture 3 not formatted: it is drawn through your macros and registers \(\\myaxes\); --force rewrites it expanded/,
    );
    expect(readFileSync(p).equals(original)).toBe(true);
  });

  it('formats --picture 2 in place: only that picture differs, Latin-1 bytes kept; then --check finds nothing there', () => {
    const p = paper('two.tex');
    const r = runCli(cli, work, ['format', '--picture', '2', 'two.tex']);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/two\.tex: formatted picture 2 \(line \d+\)/);
    const after = readFileSync(p);
    const span = readPictures(original.toString('latin1'))[1];
    expect(after.subarray(0, span.start).equals(original.subarray(0, span.start))).toBe(true);
    const tail = original.length - span.end;
    expect(after.subarray(after.length - tail).equals(original.subarray(original.length - tail))).toBe(true);
    expect(after.toString('latin1')).toContain('caf\u00e9');
    const again = runCli(cli, work, ['format', '--check', '--picture', '2', 'two.tex']);
    expect(again.status).toBe(0);
    expect(again.stdout).toMatch(/nothing to change/);
  });

  it('formats a whole file (with --force the macro picture too); a second run changes nothing', () => {
    const p = paper('all.tex', (b) => Buffer.from(b.toString('latin1').replace(/\n/g, '\r\n'), 'latin1'));
    const r = runCli(cli, work, ['format', '--force', 'all.tex']);
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/formatted picture 1 .*picture 2 .*picture 3/);
    const once = readFileSync(p);
    expect(once.toString('latin1')).not.toMatch(/[^\r]\n/); // CRLF kept, in the new pictures too
    // the macro picture is written expanded: \myaxes's two lines, without \myaxes (its \def stays)
    const third = readPictures(once.toString('latin1'))[2];
    const written = once.toString('latin1').slice(third.start, third.end);
    expect(written).toMatch(/\\PSline\{0 0 4 0\}\r\n\\PSline\{0 0 0 3\}/);
    expect(written).not.toMatch(/myaxes/);
    expect(once.toString('latin1')).toContain('\\def\\myaxes{');
    expect(runCli(cli, work, ['format', '--check', '--force', 'all.tex']).status).toBe(0);
    expect(runCli(cli, work, ['format', '--force', 'all.tex']).stdout).toMatch(/nothing to change/);
    expect(readFileSync(p).equals(once)).toBe(true);
  });

  it('leaves two pictures drawn by one macro use alone, even with --force, and says why', () => {
    const p = join(work, 'two-in-one.tex');
    const src = '\\def\\two{\\PSpicture{2pt}{2pt}\\endPSpicture\\PSpicture{3pt}{3pt}\\endPSpicture}\n\\two\n';
    writeFileSync(p, src);
    const r = runCli(cli, work, ['format', '--force', 'two-in-one.tex']);
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(
      /two-in-one\.tex:2: picture 1 not formatted: it shares its source with another picture \(one macro use draws both\)/,
    );
    expect(r.stderr).toMatch(/picture 2 not formatted/);
    expect(readFileSync(p, 'utf8')).toBe(src);
  });

  it('- reads standard input and writes the document to standard output', () => {
    const src = 'Text % a comment\n\\PSpicture{4pt}{3pt}  \\PSline{0 0  1 1}\\endPSpicture\nmore text\n';
    const r = runCli(cli, work, ['format', '-'], src);
    expect(r.status).toBe(0);
    expect(r.stdout.startsWith('Text % a comment\n{\\PSunit=1bp\n\\PSpicture{4pt}{3pt}\n')).toBe(true);
    expect(r.stdout.endsWith('\\endPSpicture}\nmore text\n')).toBe(true);
  });

  it('bad usage and bad input: clear messages, the file untouched', () => {
    const p = paper('bad.tex');
    let r = runCli(cli, work, ['format']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/format needs a FILE/);
    r = runCli(cli, work, ['format', '--picture', 'x', 'bad.tex']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/--picture needs a whole number/);
    r = runCli(cli, work, ['format', '--picture', '9', 'bad.tex']);
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/no picture 9: it has 3/);
    r = runCli(cli, work, ['format', 'missing.tex']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/cannot read missing\.tex: no such file or directory/);
    writeFileSync(join(work, 'errors.tex'), '\\PSpicture{4pt}{3pt}\n\\spline{0 0 1}\n\\endPSpicture\n');
    r = runCli(cli, work, ['format', 'errors.tex']);
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/errors\.tex:1: picture 1 not formatted: it has errors \(line 2:/);
    expect(readFileSync(join(work, 'errors.tex'), 'utf8')).toBe(
      '\\PSpicture{4pt}{3pt}\n\\spline{0 0 1}\n\\endPSpicture\n',
    );
    expect(readFileSync(p).equals(original)).toBe(true);
  });

  it.skipIf(IS_ROOT && process.platform !== 'linux')('a folder it may not write to: exit 2, the file whole', () => {
    const dir = mkdtempSync(join(tmpdir(), 'pspictures-format-ro-'));
    chmodSync(dir, 0o777);
    const p = join(dir, 'ro.tex');
    copyFileSync(PAPER, p);
    chmodSync(p, 0o644);
    chmodSync(dir, 0o555);
    const r = runCliUnprivileged(cli, dir, ['format', '--picture', '1', 'ro.tex']);
    chmodSync(dir, 0o755);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/cannot write .*ro\.tex/);
    expect(readFileSync(p).equals(original)).toBe(true);
  });
});
