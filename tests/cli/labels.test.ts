// pspictures convert --labels: the choice checked before anything is read, the label layout's
// warnings listed, and real TeX's labels (or a clear message without TeX, or when TeX stops).
import { describe, it, expect, beforeAll } from 'vitest';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { compileCli, runCli } from './helpers.js';
import { toolsAvailable } from '../tex/real/tex-run.js';

let cli = '';
let work = '';

beforeAll(() => {
  cli = compileCli();
  work = mkdtempSync(join(tmpdir(), 'pspictures-cli-labels-'));
}, 120_000);

const pspictures = (args: string[], input?: string) => runCli(cli, work, args, input);

describe('pspictures convert --labels', () => {
  const LABELS = String.raw`\PSunit=1cm \PSpicture{4\PSunit}{2\PSunit}\RTX{$x_1$}{1 1}\LTX{\bf Fig. 1}{3 1}\endPSpicture`;
  // under CI=true a missing latex or dvisvgm fails the suite instead of skipping
  const hasTeX = toolsAvailable(['latex', 'dvisvgm']);

  it('the help lists --labels', () => {
    expect(pspictures(['convert', '--help']).stdout).toMatch(/--labels HOW +how svg sets the labels: layout \(default/);
  });

  it('a bad choice, or tex for another format than svg: usage errors (exit 2), nothing written', () => {
    writeFileSync(join(work, 'labels.tex'), LABELS);
    const bad = pspictures(['convert', 'labels.tex', '--to', 'svg', '--labels', 'fancy']);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/--labels must be layout or tex, got "fancy"/);
    expect(bad.stdout).toBe('');
    const eps = pspictures(['convert', 'labels.tex', '--to', 'eps', '--labels', 'tex', '-o', 'labels.eps']);
    expect(eps.status).toBe(2);
    expect(eps.stderr).toMatch(/--labels tex applies to svg only, not to --to eps/);
    expect(existsSync(join(work, 'labels.eps'))).toBe(false);
  });

  it('layout (the default) sets the labels itself; their warnings are listed', () => {
    writeFileSync(join(work, 'labels.tex'), LABELS);
    const plain = pspictures(['convert', 'labels.tex', '--to', 'svg']);
    const layout = pspictures(['convert', 'labels.tex', '--to', 'svg', '--labels', 'layout']);
    expect(layout.status).toBe(0);
    expect(layout.stdout).toBe(plain.stdout);
    expect(layout.stdout).toContain('<text');
    writeFileSync(
      join(work, 'unknown.tex'),
      String.raw`\PSpicture{4\PSunit}{2\PSunit}\RTX{a \foo b}{1 1}\endPSpicture`,
    );
    const w = pspictures(['convert', 'unknown.tex', '--to', 'svg']);
    expect(w.status).toBe(0);
    expect(w.stderr).toBe('unknown.tex: picture 1, item 1: warning: label: unknown command \\foo: shown as its name\n');
  });

  it('without TeX: a clear message naming what to install, exit 1, nothing written', () => {
    writeFileSync(join(work, 'labels.tex'), LABELS);
    const r = spawnSync(
      process.execPath,
      [cli, 'convert', 'labels.tex', '--to', 'svg', '--labels', 'tex', '-o', 'x.svg'],
      { cwd: work, encoding: 'utf8', env: { ...process.env, PATH: join(work, 'no-such-bin') } },
    );
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(
      /^labels\.tex: picture 1: typesetLabels: latex was not found: labels typeset by TeX need TeX Live's latex and dvisvgm/,
    );
    expect(existsSync(join(work, 'x.svg'))).toBe(false);
  });

  it.skipIf(!hasTeX)(
    'tex: TeX\u2019s glyph outlines, no <text>; a label TeX refuses stops it with TeX\u2019s error',
    () => {
      writeFileSync(join(work, 'labels.tex'), LABELS);
      const r = pspictures(['convert', 'labels.tex', '--to', 'svg', '--labels', 'tex']);
      expect(r.status, r.stderr).toBe(0);
      expect(r.stdout).not.toContain('<text');
      expect((r.stdout.match(/<use /g) ?? []).length).toBe(7); // x 1, and F i g . 1 (a space is no glyph)
      expect(r.stdout).toMatch(/<path id="[^"]+" d="M/);
      writeFileSync(
        join(work, 'refused.tex'),
        String.raw`\PSpicture{4\PSunit}{2\PSunit}\RTX{ok}{1 1}\RTX{$x^$}{2 1}\endPSpicture`,
      );
      const e = pspictures(['convert', 'refused.tex', '--to', 'svg', '--labels', 'tex', '-o', 'refused.svg']);
      expect(e.status).toBe(1);
      expect(e.stderr).toMatch(
        /refused\.tex: picture 1: typesetLabels: TeX stopped at label "\$x\^\$": ! Missing \{ inserted\./,
      );
      expect(existsSync(join(work, 'refused.svg'))).toBe(false);
    },
  );
});
