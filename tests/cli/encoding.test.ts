/**
 * The command line and the file's encoding: a Latin-1 document is read as Latin-1 (said once),
 * `--to tex` writes the picture back in Latin-1, so put back in place of the old picture it
 * leaves every other byte of the file as it was and holds no U+FFFD; `--encoding` chooses, and
 * a bad value is a usage error. (The CLI runs from its source through tsx: no build needed.)
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve as resolvePath } from 'node:path';
import { pathToFileURL } from 'node:url';
import { parse } from '../../src/tex/index.js';

const ROOT = resolvePath(import.meta.dirname, '../..');
/** tsx's loader by its path, so the CLI can run in a folder of its own. */
const TSX = pathToFileURL(join(ROOT, 'node_modules/tsx/dist/loader.mjs')).href;
let work = '';

const latin1 = (s: string): Buffer => Buffer.from(s, 'latin1');
/** The bytes of U+FFFD in UTF-8 (EF BF BD), the mark a wrong decoding leaves. */
const FFFD_UTF8 = Buffer.from('\uFFFD', 'utf8');

/** A Danish lecture note in Latin-1: letters outside ASCII before, inside and after the picture. */
const NOTE = [
  '% Forelæsningsnoter, gemt i Latin-1',
  '\\input pspictures.sty',
  'Her er grafen for en bølge gennem fem punkter på søjlen.',
  '',
  '\\PSunit=1cm',
  '\\PSpicture{6\\PSunit}{3\\PSunit}',
  '  \\spline{0 1,5 1,5 2,5 3 1,5 4,5 0,5 6 1,5}',
  '  \\RTX{Bølge æøå}{1,5 1,5}',
  '\\endPSpicture',
  '',
  'Efter figuren: Ærø og Åbenrå.',
  '\\bye',
  '',
].join('\n');

beforeAll(() => {
  work = mkdtempSync(join(tmpdir(), 'pspictures-cli-encoding-'));
  writeFileSync(join(work, 'note.tex'), latin1(NOTE));
  writeFileSync(join(work, 'note-utf8.tex'), NOTE);
});
afterAll(() => rmSync(work, { recursive: true, force: true }));

/** Runs the CLI on `args`; stdout as bytes. */
function pspictures(args: string[]) {
  const r = spawnSync(process.execPath, ['--import', TSX, join(ROOT, 'src/cli.ts'), ...args], {
    cwd: work,
    encoding: 'buffer',
  });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr.toString('utf8') };
}

/** `bytes` with the picture (from `\PSunit=` to the end of `\endPSpicture`) replaced by `tex`. */
function replacePicture(bytes: Buffer, tex: Buffer): { before: Buffer; after: Buffer; file: Buffer } {
  const start = bytes.indexOf('\\PSunit=');
  const end = bytes.indexOf('\\endPSpicture') + '\\endPSpicture'.length;
  const before = bytes.subarray(0, start);
  const after = bytes.subarray(end);
  return { before, after, file: Buffer.concat([before, tex, after]) };
}

describe('pspictures and Latin-1 files', () => {
  it('check reads a Latin-1 file as Latin-1 and says so once, at the first byte that is not UTF-8', () => {
    const r = pspictures(['check', 'note.tex']);
    expect(r.status).toBe(0);
    expect(r.stderr).toBe(
      'note.tex:1:8: warning: the input is not valid UTF-8 (byte 0xE6): it is read as Latin-1 (ISO 8859-1); declare it with \\usepackage[latin1]{inputenc}, or choose with --encoding\n',
    );
    expect(r.stdout.toString()).toBe('note.tex: 1 picture, 0 errors, 1 warning\n');
  });

  it('--to tex writes the picture in Latin-1: put back in its place, every other byte is as it was', () => {
    const bytes = latin1(NOTE);
    const r = pspictures(['convert', 'note.tex', '--to', 'tex']);
    expect(r.status).toBe(0);
    const tex = r.stdout;
    // the label's letters are Latin-1 bytes, not UTF-8 ones, and nothing was lost on the way
    expect(tex.includes(latin1('\\RTX{Bølge æøå}'))).toBe(true);
    expect(tex.includes(Buffer.from('ø', 'utf8'))).toBe(false);
    expect(tex.includes(FFFD_UTF8)).toBe(false);
    const { before, after, file } = replacePicture(bytes, tex);
    expect(file.subarray(0, before.length).equals(latin1(NOTE.slice(0, NOTE.indexOf('\\PSunit='))))).toBe(true);
    expect(
      file.subarray(file.length - after.length).equals(latin1(NOTE.slice(NOTE.indexOf('\\endPSpicture') + 13))),
    ).toBe(true);
    // the file as the author now has it: still all Latin-1, read back to the same drawing
    writeFileSync(join(work, 'note-new.tex'), file);
    const again = parse(new Uint8Array(file));
    expect(again.encoding).toBe('latin1');
    expect(again.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    const old = parse(new Uint8Array(bytes));
    expect(again.figures.map((f) => f.items)).toEqual(old.figures.map((f) => f.items));
    // and converting it again writes the very same bytes
    expect(pspictures(['convert', 'note-new.tex', '--to', 'tex']).stdout.equals(tex)).toBe(true);
  });

  it('-o FILE gets the same Latin-1 bytes as standard output, and so does each file of a folder', () => {
    const tex = pspictures(['convert', 'note.tex', '--to', 'tex']).stdout;
    expect(pspictures(['convert', 'note.tex', '--to', 'tex', '-o', 'out.tex']).status).toBe(0);
    expect(readFileSync(join(work, 'out.tex')).equals(tex)).toBe(true);
    expect(pspictures(['convert', 'note.tex', 'note-utf8.tex', '--to', 'tex', '-o', 'texdir/']).status).toBe(0);
    expect(readFileSync(join(work, 'texdir', 'note.tex')).equals(tex)).toBe(true);
    // the UTF-8 file's picture stays UTF-8
    const utf8 = readFileSync(join(work, 'texdir', 'note-utf8.tex'));
    expect(utf8.includes(Buffer.from('\\RTX{Bølge æøå}', 'utf8'))).toBe(true);
    expect(utf8.includes(FFFD_UTF8)).toBe(false);
  });

  it('the other formats get the letters right (SVG is UTF-8), never U+FFFD', () => {
    const svg = pspictures(['convert', 'note.tex', '--to', 'svg']);
    expect(svg.status).toBe(0);
    // the SVG sets the label glyph by glyph: its text, without the markup, has every letter
    const text = svg.stdout.toString('utf8').replace(/<[^>]*>/g, '');
    for (const c of 'Bølgeæøå') expect(text).toContain(c);
    expect(svg.stdout.includes(FFFD_UTF8)).toBe(false);
  });

  it('--encoding latin1 on a UTF-8 file: each byte one character, so --to tex gives back the same bytes', () => {
    const r = pspictures(['convert', 'note-utf8.tex', '--to', 'tex', '--encoding', 'latin1']);
    expect(r.status).toBe(0);
    expect(r.stderr).toBe('');
    expect(r.stdout.includes(Buffer.from('\\RTX{Bølge æøå}', 'utf8'))).toBe(true);
    expect(r.stdout.includes(FFFD_UTF8)).toBe(false);
    // read as it is, the UTF-8 file is UTF-8, and so is its TeX
    const plain = pspictures(['convert', 'note-utf8.tex', '--to', 'tex']);
    expect([plain.status, plain.stderr]).toEqual([0, '']);
    expect(plain.stdout.equals(r.stdout)).toBe(true);
  });

  it('--encoding utf8 on a Latin-1 file cannot hold: it is read as Latin-1, with a warning naming the byte', () => {
    const r = pspictures(['check', 'note.tex', '--encoding', 'utf8']);
    expect(r.status).toBe(0);
    expect(r.stderr).toBe(
      'note.tex:1:8: warning: the input is not valid UTF-8 (byte 0xE6 at offset 7); it is read as Latin-1\n',
    );
    const tex = pspictures(['convert', 'note.tex', '--to', 'tex', '--encoding=utf8']);
    expect(tex.stdout.includes(latin1('Bølge'))).toBe(true);
  });

  it('--encoding takes utf-8, latin-1 and iso-8859-1 too; anything else is bad usage (exit 2)', () => {
    expect(pspictures(['check', 'note.tex', '--encoding', 'ISO-8859-1']).stderr).toBe('');
    expect(pspictures(['check', 'note-utf8.tex', '--encoding', 'utf-8']).status).toBe(0);
    const bad = pspictures(['convert', 'note.tex', '--to', 'tex', '--encoding', 'cp437']);
    expect(bad.status).toBe(2);
    expect(bad.stdout.length).toBe(0);
    expect(bad.stderr.split('\n')[0]).toBe('pspictures: --encoding needs utf8 or latin1, got "cp437"');
    expect(pspictures(['check', 'note.tex', '--encoding']).status).toBe(2);
  });
});
