import { describe, it, expect } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { renderGolden } from './golden/render.js';

const dir = join(dirname(fileURLToPath(import.meta.url)), 'golden');
const NUM = /-?\d+(?:\.\d+)?/g;

/**
 * Compares two outputs as d3-shape's tests compare path strings: the text between numbers
 * must be identical, and the numbers equal within `tolerance` (so a last-digit change from a
 * different but correct rounding of the same curve does not fail). Returns the first mismatch.
 */
export function compareRounded(got: string, want: string, tolerance = 2e-5): string | null {
  const gn = got.match(NUM) ?? [];
  const wn = want.match(NUM) ?? [];
  const gt = got.split(NUM);
  const wt = want.split(NUM);
  for (let i = 0; i < Math.max(gt.length, wt.length); i++) {
    if (gt[i] !== wt[i])
      return `text ${i}: ${JSON.stringify(gt[i]?.slice(0, 60))} != ${JSON.stringify(wt[i]?.slice(0, 60))}`;
  }
  for (let i = 0; i < Math.max(gn.length, wn.length); i++) {
    if (!(Math.abs(Number(gn[i]) - Number(wn[i])) <= tolerance)) return `number ${i}: ${gn[i]} != ${wn[i]}`;
  }
  return null;
}

describe('golden files (regenerate with npx tsx tests/export/golden/regenerate.ts)', () => {
  it('the comparator rounds numbers and nothing else', () => {
    expect(compareRounded('M1 2C3.00001 4', 'M1 2C3 4')).toBeNull();
    expect(compareRounded('M1 2C3.001 4', 'M1 2C3 4')).toMatch(/number 2/);
    expect(compareRounded('M1 2L3 4', 'M1 2C3 4')).toMatch(/text/);
  });

  for (const [file, text] of renderGolden()) {
    it(file, () => {
      const path = join(dir, file);
      expect(existsSync(path), `${file} is missing: run the regenerate script`).toBe(true);
      expect(compareRounded(text, readFileSync(path, 'utf8'))).toBeNull();
    });
  }
});
