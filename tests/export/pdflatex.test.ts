import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { resolve } from '../../src/figure/resolve.js';
import { toTikZ } from '../../src/export/tikz.js';
import { EXAMPLES } from './examples.js';
import { randomFigure } from './random-figures.js';
import { mulberry32 } from './exact-number.js';
import { hasTool, requireTool } from './tools.js';

const run = process.env.CI === 'true' || hasTool('pdflatex');

describe.skipIf(!run)('TikZ in pdfLaTeX', () => {
  it('every example and 20 random figures compile in one document', () => {
    requireTool('pdflatex');
    const dir = mkdtempSync(join(tmpdir(), 'pspictures-tikz-'));
    const rnd = mulberry32(11);
    const figures = [...Object.values(EXAMPLES), ...Array.from({ length: 20 }, () => randomFigure(rnd))];
    const pictures = figures
      .map((f, i) => `\\section*{Figure ${i + 1}}\n${toTikZ(resolve(f), { margin: 0.2 })}`)
      .join('\n');
    const doc = `\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n${pictures}\n\\end{document}\n`;
    writeFileSync(join(dir, 'figures.tex'), doc);
    const r = spawnSync('pdflatex', ['-interaction=nonstopmode', '-halt-on-error', 'figures.tex'], {
      cwd: dir,
      encoding: 'utf8',
    });
    expect(r.status, r.stdout.slice(-3000)).toBe(0);
    expect(r.stdout).not.toMatch(/^! /m);
    expect(existsSync(join(dir, 'figures.pdf'))).toBe(true);
  }, 120_000);
});
