/**
 * The corpus (tests/tex/corpus): ten documents written as people wrote with PSpictures
 * (plain TeX and LaTeX, lecture notes, exercises, a thesis chapter, papers, an AMS article, a
 * Latin-1 file; macros, registers, environments). Each is compiled by real TeX with our
 * pspictures.sty and dvips; `pspictures check` reports no error; and every curve TeX drew
 * agrees with the reader's figure: the same unit, and the control points within TeX's
 * fixed-point tolerance.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { copyFileSync, readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parse } from '../../../src/tex/index.js';
import { dimenToPt } from '../../../src/figure/dimen.js';
import { curveData, curves, expectedCurves, maxDiff, specials } from './special.js';
import { dvips, runTex, toolsAvailable, workDir } from './tex-run.js';

const CORPUS = fileURLToPath(new URL('../corpus/', import.meta.url));
const ROOT = fileURLToPath(new URL('../../../', import.meta.url));
const FILES = readdirSync(CORPUS).filter((f) => f.endsWith('.tex'));
const HAVE = toolsAvailable(['tex', 'latex', 'dvips']);
const dirs: Array<() => void> = [];
afterAll(() => dirs.forEach((r) => r()));

describe.skipIf(!HAVE)('the corpus in real TeX', () => {
  it('has at least ten documents', () => expect(FILES.length).toBeGreaterThanOrEqual(10));

  it.each(FILES)('%s: TeX compiles it, check reports no error, and every curve agrees', async (file) => {
    const bytes = readFileSync(join(CORPUS, file));
    const latex = bytes.includes('\\documentclass');
    const { dir, remove } = workDir();
    dirs.push(remove);
    // the file is copied byte for byte (one is Latin-1) and read through \input
    copyFileSync(join(CORPUS, file), join(dir, file));
    const r = await runTex(latex ? 'latex' : 'tex', dir, 'main', `\\input ${file.replace(/\.tex$/, '')}\n`);
    expect(r.errors).toBe('');
    const codes = specials(await dvips(dir, 'main'));

    const check = execFileSync(
      process.execPath,
      ['--import', 'tsx', join(ROOT, 'src/cli.ts'), 'check', join(CORPUS, file)],
      {
        cwd: ROOT,
        encoding: 'utf8',
        stdio: ['ignore', 'pipe', 'pipe'],
      },
    );
    expect(check).toMatch(/, 0 errors, /);

    const { figures, diagnostics } = parse(bytes);
    expect(diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    expect(codes).toHaveLength(figures.length);
    figures.forEach((f, k) => {
      // the special starts with the unit in pt: "<unit> 72 mul 72.27 div dup scale"
      const unit = Number(/^\s*(-?[\d.]+) 72 mul/.exec(codes[k])?.[1]);
      expect(Math.abs(unit - dimenToPt(f.unit)), `picture ${k + 1}: unit`).toBeLessThan(1e-4);
      const want = expectedCurves(f);
      const got = curves(codes[k]).map(curveData);
      expect(got.length, `picture ${k + 1}: curves`).toBe(want.length);
      want.forEach((w, c) =>
        expect(maxDiff(got[c], w.data), `picture ${k + 1}, curve ${c + 1}: ${w.what}`).toBeLessThan(w.tol),
      );
    });
  });
});
