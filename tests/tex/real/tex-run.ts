/**
 * Running real TeX (every engine), dvips, dvipdfmx, Ghostscript and pdftoppm for the tests in
 * tests/tex/real: temporary folders holding our `public/pspictures.sty`, the log lines that matter
 * on failure, and the tools check (locally a missing program skips; under CI=true it fails).
 */
import { execFile, spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const STY = fileURLToPath(new URL('../../../public/pspictures.sty', import.meta.url));
/** The shim with the original package's name, which loads pspictures.sty. */
export const SPLINE_STY = fileURLToPath(new URL('../../../public/spline.sty', import.meta.url));

export type Engine = 'tex' | 'etex' | 'latex';
/** Every TeX engine and format the tests run: the DVI ones above and the PDF ones. */
export type AnyEngine = Engine | 'pdftex' | 'pdflatex' | 'luatex' | 'lualatex' | 'dvilualatex' | 'xetex' | 'xelatex';

function hasTool(cmd: string): boolean {
  return spawnSync('sh', ['-c', `command -v ${cmd}`], { encoding: 'utf8' }).status === 0;
}

/**
 * Whether the programs are installed: true if all are; locally false (with a message, the tests
 * skip); under CI=true a missing program throws, so the suite fails instead of skipping.
 */
export function toolsAvailable(cmds: string[]): boolean {
  const missing = cmds.filter((c) => !hasTool(c));
  if (missing.length === 0) return true;
  const msg = `real TeX tests need ${missing.join(', ')}, which is not installed`;
  if (process.env.CI === 'true') throw new Error(`${msg} (CI=true: these tests must run)`);
  console.warn(`Skipping: ${msg}`);
  return false;
}

/** A fresh temporary folder with pspictures.sty (and spline.sty) in it; `remove()` deletes it. */
export function workDir(): { dir: string; remove: () => void } {
  const dir = mkdtempSync(join(tmpdir(), 'pspictures-tex-'));
  copyFileSync(STY, join(dir, 'pspictures.sty'));
  copyFileSync(SPLINE_STY, join(dir, 'spline.sty'));
  return { dir, remove: () => rmSync(dir, { recursive: true, force: true }) };
}

/** The lines of a TeX log that matter: each line starting with `!` and the few after it. */
export function logErrors(log: string): string {
  const lines = log.split('\n');
  const out: string[] = [];
  for (let i = 0; i < lines.length; i++) {
    if (lines[i].startsWith('!')) out.push(...lines.slice(i, i + 6), '--');
  }
  return out.join('\n');
}

function run(cmd: string, args: string[], cwd: string, timeoutMs = 120_000): Promise<{ code: number; out: string }> {
  return new Promise((res) => {
    execFile(cmd, args, { cwd, timeout: timeoutMs, maxBuffer: 64 << 20, encoding: 'utf8' }, (err, stdout, stderr) => {
      const code = err
        ? typeof (err as { code?: unknown }).code === 'number'
          ? (err as { code: number }).code
          : 1
        : 0;
      res({ code, out: String(stdout) + String(stderr) });
    });
  });
}

export interface TexResult {
  ok: boolean;
  /** The `!` lines of the log with their context (empty when there was no error). */
  errors: string;
  log: string;
  dir: string;
}

/** Runs `engine` on `name.tex` in `dir` (non-stop, so errors are in the log, not a prompt). */
export async function runTex(engine: AnyEngine, dir: string, name: string, source: string): Promise<TexResult> {
  writeFileSync(join(dir, `${name}.tex`), source);
  const r = await run(engine, ['-interaction=nonstopmode', '-halt-on-error', `${name}.tex`], dir);
  const logFile = join(dir, `${name}.log`);
  const log = existsSync(logFile) ? readFileSync(logFile, 'latin1') : r.out;
  const errors = logErrors(log);
  return { ok: r.code === 0 && errors === '', errors: errors || (r.code ? r.out.slice(-2000) : ''), log, dir };
}

/** Runs TeX without stopping at errors (for the tests of the package's error messages). */
export async function runTexCollectingErrors(
  engine: AnyEngine,
  dir: string,
  name: string,
  source: string,
): Promise<TexResult> {
  writeFileSync(join(dir, `${name}.tex`), source);
  const r = await run(engine, ['-interaction=nonstopmode', `${name}.tex`], dir);
  const logFile = join(dir, `${name}.log`);
  const log = existsSync(logFile) ? readFileSync(logFile, 'latin1') : r.out;
  const errors = logErrors(log);
  return { ok: errors === '', errors, log, dir };
}

/** dvips `name.dvi` to `name.ps`; returns the PostScript. */
export async function dvips(dir: string, name: string): Promise<string> {
  const r = await run('dvips', ['-q', '-o', `${name}.ps`, `${name}.dvi`], dir);
  if (r.code !== 0) throw new Error(`dvips failed: ${r.out}`);
  return readFileSync(join(dir, `${name}.ps`), 'latin1');
}

/** dvipdfmx `name.dvi` to `name.pdf`. */
export async function dvipdfmx(dir: string, name: string): Promise<void> {
  const r = await run('dvipdfmx', ['-q', '-o', `${name}.pdf`, `${name}.dvi`], dir);
  if (r.code !== 0) throw new Error(`dvipdfmx failed: ${r.out}`);
}

/** A grayscale raster (0 black .. 255 white), row by row. */
export interface Gray {
  width: number;
  height: number;
  data: Uint8Array;
}

/** Reads a binary PGM (P5, maxval 255), which both gs and pdftoppm write. */
export function readPgm(buf: Buffer): Gray {
  let off = 0;
  const token = (): string => {
    for (;;) {
      while (off < buf.length && /\s/.test(String.fromCharCode(buf[off]))) off++;
      if (buf[off] === 35 /* # */) {
        while (buf[off] !== 10) off++;
        continue;
      }
      break;
    }
    const start = off;
    while (off < buf.length && !/\s/.test(String.fromCharCode(buf[off]))) off++;
    return buf.toString('latin1', start, off);
  };
  if (token() !== 'P5') throw new Error('readPgm: not a binary PGM');
  const width = Number(token()),
    height = Number(token()),
    max = Number(token());
  if (max !== 255) throw new Error(`readPgm: maxval ${max}`);
  off++;
  return { width, height, data: new Uint8Array(buf.subarray(off, off + width * height)) };
}

/** Ghostscript's arguments for a gray raster at `dpi`, antialiased, of `file` into `out`. */
function gsArgs(dpi: number, file: string, out: string, eps = false): string[] {
  return [
    '-q',
    '-dSAFER',
    '-dBATCH',
    '-dNOPAUSE',
    '-sDEVICE=pgmraw',
    `-r${dpi}`,
    '-dTextAlphaBits=4',
    '-dGraphicsAlphaBits=4',
    ...(eps ? ['-dEPSCrop'] : []),
    `-sOutputFile=${out}`,
    file,
  ];
}

/** Renders PostScript/EPS with Ghostscript at `dpi` to a gray raster of the page (or EPS box). */
export async function ghostscript(dir: string, file: string, dpi: number, eps = false): Promise<Gray> {
  const out = `${file}.pgm`;
  const r = await run('gs', gsArgs(dpi, file, out, eps), dir);
  if (r.code !== 0) throw new Error(`gs failed on ${file}: ${r.out}`);
  return readPgm(readFileSync(join(dir, out)));
}

/** Renders page 1 of a PDF with pdftoppm at `dpi`. */
export async function pdftoppm(dir: string, file: string, dpi: number): Promise<Gray> {
  const r = await run('pdftoppm', ['-gray', '-r', String(dpi), '-singlefile', file, 'page'], dir);
  if (r.code !== 0) throw new Error(`pdftoppm failed: ${r.out}`);
  return readPgm(readFileSync(join(dir, 'page.pgm')));
}

/** Every page of a PostScript file (Ghostscript) or a PDF (pdftoppm) at `dpi`, as gray rasters. */
export async function renderPages(dir: string, file: string, dpi: number): Promise<Gray[]> {
  const prefix = `${file.replace(/\.\w+$/, '')}-page`;
  const r = file.endsWith('.pdf')
    ? await run('pdftoppm', ['-gray', '-r', String(dpi), file, prefix], dir)
    : await run('gs', gsArgs(dpi, file, `${prefix}-%04d.pgm`), dir);
  if (r.code !== 0) throw new Error(`rendering ${file} failed: ${r.out}`);
  // pdftoppm numbers pages with as many digits as the last page has, gs with four
  const pages = readdirSync(dir)
    .filter((f) => f.startsWith(`${prefix}-`) && f.endsWith('.pgm'))
    .sort((a, b) => Number(a.slice(prefix.length + 1, -4)) - Number(b.slice(prefix.length + 1, -4)));
  return pages.map((f) => readPgm(readFileSync(join(dir, f))));
}
