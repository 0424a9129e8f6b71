import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { resolve } from '../../src/figure/resolve.js';
import { toEPS, toPostScript } from '../../src/export/postscript.js';
import { EXAMPLES } from './examples.js';
import { hasTool, requireTool } from './tools.js';

const run = process.env.CI === 'true' || hasTool('gs');
const dir = mkdtempSync(join(tmpdir(), 'pspictures-gs-'));

function gs(args: string[]) {
  return spawnSync('gs', ['-q', '-dSAFER', '-dBATCH', '-dNOPAUSE', ...args], { encoding: 'utf8' });
}

describe.skipIf(!run)('EPS and PostScript in Ghostscript', () => {
  it('every example renders to PNG (png16m), with no error', () => {
    requireTool('gs');
    for (const [name, figure] of Object.entries(EXAMPLES)) {
      const file = join(dir, `${name}.eps`);
      writeFileSync(file, toEPS(resolve(figure), { margin: 0.1 }));
      const png = join(dir, `${name}.png`);
      const r = gs(['-sDEVICE=png16m', '-dEPSCrop', '-r150', `-sOutputFile=${png}`, file]);
      expect(r.status, `${name}: ${r.stderr}${r.stdout}`).toBe(0);
      expect(r.stderr + r.stdout, name).not.toMatch(/Error/);
      const head = readFileSync(png);
      expect(head.subarray(1, 4).toString('latin1')).toBe('PNG');
    }
  }, 60_000);

  it('what is drawn lies inside the declared %%HiResBoundingBox, and is not empty', () => {
    requireTool('gs');
    for (const [name, figure] of Object.entries(EXAMPLES)) {
      const eps = toEPS(resolve(figure), { margin: 0.5 });
      const file = join(dir, `${name}-bbox.eps`);
      writeFileSync(file, eps);
      const r = gs(['-sDEVICE=bbox', file]);
      expect(r.status, r.stderr).toBe(0);
      const drawn = /%%HiResBoundingBox: ([-\d.]+) ([-\d.]+) ([-\d.]+) ([-\d.]+)/.exec(r.stderr);
      expect(drawn, `${name}: ${r.stderr}`).not.toBeNull();
      const [x0, y0, x1, y1] = drawn!.slice(1).map(Number);
      const declared = /%%HiResBoundingBox: 0 0 ([\d.]+) ([\d.]+)/.exec(eps)!.slice(1).map(Number);
      expect(x1 - x0, name).toBeGreaterThan(1);
      // The bounds cover labels and strokes too (drawn-bounds.ts): only the device's rounding is left.
      const slack = 0.6;
      expect(x0, name).toBeGreaterThanOrEqual(-slack);
      expect(y0, name).toBeGreaterThanOrEqual(-slack);
      expect(x1, name).toBeLessThanOrEqual(declared[0] + slack);
      expect(y1, name).toBeLessThanOrEqual(declared[1] + slack);
    }
  }, 60_000);

  it('the PostScript program runs as a \\special would run it (translated, then showpage)', () => {
    requireTool('gs');
    for (const [name, figure] of Object.entries(EXAMPLES)) {
      const file = join(dir, `${name}.ps`);
      writeFileSync(
        file,
        `%!PS\n/Times-Roman findfont 10 scalefont setfont\n100 100 translate\nsave\n${toPostScript(resolve(figure))}restore\nshowpage\n`,
      );
      const r = gs(['-sDEVICE=nullpage', file]);
      expect(r.status, `${name}: ${r.stderr}${r.stdout}`).toBe(0);
      expect(r.stderr + r.stdout, name).not.toMatch(/Error/);
    }
  }, 60_000);
});
