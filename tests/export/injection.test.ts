/**
 * PostScript injection through a label: a form feed (or a carriage return) in a label's text used
 * to end the `% label at ...:` comment of toPostScript, and the rest of the label ran; under
 * `gs -dSAFER` the label `\f (/tmp/x) (w) file` created the file. Validation refuses the
 * label, and the writers keep any text inside a comment or a string even when given it anyway.
 */
import { describe, it, expect, afterAll } from 'vitest';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parse } from '../../src/tex/index.js';
import { validateFigure } from '../../src/figure/validate.js';
import { resolve } from '../../src/figure/resolve.js';
import { toEPS, toPostScript } from '../../src/export/postscript.js';
import { createFigure, defaultStyle } from '../../src/figure/index.js';
import type { Figure } from '../../src/figure/types.js';
import { hasTool } from './tools.js';

const dir = mkdtempSync(join(tmpdir(), 'pspictures-inject-'));
// -dSAFER lets a job write under /tmp (not under the test's folder there): the target is in /tmp itself
const target = `/tmp/pspictures-injected-${process.pid}-${Date.now()}`;
const LABEL = `\f (${target}) (w) file`;

function withLabel(text: string): Figure {
  const f = createFigure({ width: { value: 100, unit: 'PSunit' }, height: { value: 50, unit: 'PSunit' } });
  f.items.push({ type: 'label', align: 'right', text, x: 10, y: 25, style: defaultStyle() });
  return f;
}

function gs(file: string, device = 'nullpage', extra: string[] = []) {
  return spawnSync('gs', ['-q', '-dSAFER', '-dBATCH', '-dNOPAUSE', `-sDEVICE=${device}`, ...extra, file], {
    encoding: 'utf8',
  });
}

afterAll(() => {
  rmSync(dir, { recursive: true, force: true });
  rmSync(target, { force: true });
});

describe('PostScript injection through a label', () => {
  it('validateFigure and parse refuse the label, naming the form feed', () => {
    expect(validateFigure(withLabel(LABEL))).toEqual([
      {
        path: 'items[0].text',
        message:
          'holds a form feed (U+000C) at character 1: TeX material may hold tabs and line breaks, no other control characters',
      },
    ]);
    const { figures, diagnostics } = parse(`\\PSpicture{100bp}{50bp}\\RTX{${LABEL}}{10 25}\\endPSpicture`);
    expect(figures[0].items).toEqual([]);
    // (the reader then reads the point as stray text, with a warning of its own)
    expect(diagnostics.filter((d) => d.severity === 'error')).toEqual([
      expect.objectContaining({
        severity: 'error',
        line: 1,
        column: 29,
        message: expect.stringMatching(/^\\RTX: the argument holds a form feed/),
      }),
    ]);
    for (const c of ['\v', '\u0000', '\u001b', '\u007f', '\u0085'])
      expect(validateFigure(withLabel(`a${c}b`))[0]?.message, JSON.stringify(c)).toMatch(/^holds /);
    for (const ok of ['tab\there', 'two\nlines', 'crlf\r\nline', 'é ∞ ✓'])
      expect(validateFigure(withLabel(ok)), JSON.stringify(ok)).toEqual([]);
  });

  it('the writers, given the label anyway (a Scene built without validation), keep it in a comment and a string', () => {
    const scene = resolve(withLabel(`${LABEL}\r(${target}) (w) file`));
    const ps = toPostScript(scene);
    expect(ps).toContain(`% label at 10 25:   (${target}) (w) file (${target}) (w) file\n`);
    const eps = toEPS(scene);
    // the EPS sets the label glyph by glyph from the label layout: each glyph a string of its own
    // with its parentheses escaped; outside comments the label's text never appears as code
    expect(eps).toContain('/pl-R (\\() pg');
    expect(eps).toContain('/pl-R (\\)) pg');
    const code = eps.split('\n').filter((l) => !l.startsWith('%'));
    expect(code.some((l) => l.includes(`(${target})`) || l.includes('(w) file'))).toBe(false);
    expect(toEPS(scene, { title: `t\f(${target}) (w) file` })).toContain(`%%Title: t (${target}) (w) file\n`);
  });

  it.skipIf(!(process.env.CI === 'true' || hasTool('gs')))(
    'under gs -dSAFER the label creates no file, and shows as text; the old comment did create it',
    () => {
      const scene = resolve(withLabel(LABEL));
      const ps = join(dir, 'label.ps');
      writeFileSync(ps, `%!PS\n100 100 translate\n${toPostScript(scene)}showpage\n`);
      const eps = join(dir, 'label.eps');
      writeFileSync(eps, toEPS(scene));
      for (const file of [ps, eps]) {
        const r = gs(file);
        expect(r.status, r.stderr + r.stdout).toBe(0);
        expect(existsSync(target), file).toBe(false);
      }
      // the EPS sets the label as text
      const txt = gs(eps, 'txtwrite', ['-sOutputFile=-']);
      // (txtwrite reads the font's hyphen as U+2212)
      expect(txt.stdout.replace(/\u2212/g, '-')).toContain(`(${target}) (w) file`);
      // the control: the label's text after a comment, as the writer wrote it before
      const old = join(dir, 'old.ps');
      writeFileSync(old, `%!PS\n% label at 10 25: ${LABEL}\nshowpage\n`);
      gs(old);
      expect(existsSync(target)).toBe(true);
    },
    60_000,
  );
});
