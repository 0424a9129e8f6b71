// The command line streams each output as the writer makes it (issue 14): one 64 KiB buffer
// written chunk by chunk into a temporary file or standard output, never the whole text in
// memory. The files are what the library gives; a failure part way changes no file, and on
// standard output says how much went out.
import { describe, it, expect, beforeAll } from 'vitest';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parse } from '../../src/tex/index.js';
import { exportFigure } from '../../src/export/index.js';
import { ContentError } from '../../src/cli-io.js';
import { WriteError, writeAllOrNone } from '../../src/cli-write.js';
import { compileCli, runShell } from './helpers.js';

/** A spline of 20 000 points: about 1 MB of SVG, many chunks, more than a pipe holds. */
const BIG = (() => {
  const pts: string[] = [];
  for (let i = 0; i < 20000; i++) pts.push(`${(i / 50).toFixed(3)} ${(4 + Math.sin(i / 7) * 3).toFixed(4)}`);
  return (
    String.raw`\PSpicture{400\PSunit}{8\PSunit}\spline{` +
    pts.join(' ') +
    String.raw`}\RTX{Größe $\pi$}{1 1}\endPSpicture`
  );
})();
const bigSvg = () => Buffer.from(exportFigure(parse(BIG).figures[0], 'svg'), 'utf8');

let cli = '';
let work = '';
let n = 0;
function folder(): string {
  const dir = join(work, `case-${++n}`);
  mkdirSync(dir);
  writeFileSync(join(dir, 'big.tex'), BIG);
  return dir;
}

beforeAll(() => {
  cli = compileCli();
  work = mkdtempSync(join(tmpdir(), 'pspictures-stream-'));
}, 120_000);

describe('streamed output', () => {
  it('-o FILE and -o DIR/ hold exactly the library text, for every format', () => {
    const dir = folder();
    const figure = parse(BIG).figures[0];
    expect(bigSvg().length).toBeGreaterThan(9e5);
    for (const format of ['svg', 'eps', 'ps', 'tikz', 'tex'] as const) {
      const r = runShell(cli, dir, `eval "$CLI" convert big.tex -t ${format} -o out.${format}`);
      expect(r.status, r.stderr).toBe(0);
      expect(readFileSync(join(dir, `out.${format}`)).equals(Buffer.from(exportFigure(figure, format), 'utf8'))).toBe(
        true,
      );
    }
    expect(runShell(cli, dir, 'eval "$CLI" convert big.tex big.tex -t svg -o sub/').status).toBe(2); // two of one name
    expect(runShell(cli, dir, 'cp big.tex b2.tex && eval "$CLI" convert big.tex b2.tex -t svg -o sub/').status).toBe(0);
    expect(readFileSync(join(dir, 'sub/b2.svg')).equals(bigSvg())).toBe(true);
    expect(readdirSync(dir).sort()).toEqual([
      'b2.tex',
      'big.tex',
      'out.eps',
      'out.ps',
      'out.svg',
      'out.tex',
      'out.tikz',
      'sub',
    ]);
  });

  it('standard output into a pipe whose reader is slow: every byte arrives (a full pipe is waited for)', () => {
    const dir = folder();
    const r = runShell(cli, dir, 'eval "$CLI" convert big.tex -t svg | (sleep 1; cat) > got.svg');
    expect(r.status, r.stderr).toBe(0);
    expect(r.stderr).toBe('');
    expect(readFileSync(join(dir, 'got.svg')).equals(bigSvg())).toBe(true);
  });

  it('standard output failing part way (a file size limit): how many bytes went out, exit 2', () => {
    const dir = folder();
    // ulimit -f counts 1024-byte blocks: the 101st KiB fails with EFBIG (Node ignores SIGXFSZ)
    const r = runShell(cli, dir, 'ulimit -f 100; eval "$CLI" convert big.tex -t svg > got.svg');
    expect(r.status).toBe(2);
    expect(r.stderr).toBe(
      'pspictures: cannot write to standard output: file too large (the first 102400 bytes were written)\n',
    );
    const got = readFileSync(join(dir, 'got.svg'));
    expect(got.length).toBe(102400);
    expect(got.equals(bigSvg().subarray(0, 102400))).toBe(true);
  });

  it('-o FILE failing part way (a file size limit): the old file whole, no temporary file left, exit 2', () => {
    const dir = folder();
    writeFileSync(join(dir, 'out.svg'), 'old picture\n');
    const r = runShell(cli, dir, 'ulimit -f 100; eval "$CLI" convert big.tex -o out.svg');
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('pspictures: cannot write out.svg: file too large\n');
    expect(readFileSync(join(dir, 'out.svg'), 'utf8')).toBe('old picture\n');
    expect(readdirSync(dir).sort()).toEqual(['big.tex', 'out.svg']);
  });
});

describe('writeAllOrNone with streamed content', () => {
  it("a ContentError part way through a file's chunks: thrown as it is, every old file whole, nothing new", () => {
    const dir = folder();
    writeFileSync(join(dir, 'a.svg'), 'old a\n');
    const chunk = new Uint8Array(1 << 16).fill(65);
    const failing = new ContentError('big.tex: picture 2: cannot be drawn');
    let caught: unknown;
    try {
      writeAllOrNone([
        { path: join(dir, 'a.svg'), content: (sink) => [1, 2, 3].forEach(() => sink(chunk)) },
        {
          path: join(dir, 'b.svg'),
          content: (sink) => {
            sink(chunk);
            throw failing;
          },
        },
      ]);
    } catch (e) {
      caught = e;
    }
    expect(caught).toBe(failing);
    expect(readFileSync(join(dir, 'a.svg'), 'utf8')).toBe('old a\n');
    expect(readdirSync(dir).sort()).toEqual(['a.svg', 'big.tex']);
  });

  it('chunks are written as they come: the file holds each in order, the sink may reuse one buffer', () => {
    const dir = folder();
    const buf = new Uint8Array(4);
    writeAllOrNone([
      {
        path: join(dir, 'c.txt'),
        content: (sink) => {
          for (const word of ['abcd', 'efgh', 'ij']) {
            const n = buf.length;
            buf.set(new TextEncoder().encode(word.padEnd(n, '\0')));
            sink(buf.subarray(0, word.length));
          }
        },
      },
    ]);
    expect(readFileSync(join(dir, 'c.txt'), 'utf8')).toBe('abcdefghij');
    expect(statSync(join(dir, 'c.txt')).size).toBe(10);
    // an OS error is a WriteError naming the file
    expect(() => writeAllOrNone([{ path: join(dir, 'no/such/d.txt'), content: () => {} }])).toThrow(WriteError);
    expect(existsSync(join(dir, 'no'))).toBe(false);
  });
});
