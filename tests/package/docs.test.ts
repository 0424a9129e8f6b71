// The API reference: `npm run docs` (TypeDoc, typedoc.json) must build from the two public
// entry points with no warning, which with typedoc.json's validation means every exported
// name is documented and every link resolves. Checked here without writing the HTML.
import { describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT } from './tarball.js';

describe('the API reference', () => {
  it('typedoc.json documents pspictures and pspictures/spline, warnings as errors, every name required', () => {
    const config = JSON.parse(readFileSync(join(ROOT, 'typedoc.json'), 'utf8'));
    expect(config.entryPoints).toEqual(['src/index.ts', 'src/spline/index.ts']);
    expect(config.out).toBe('docs/api');
    expect(config.treatWarningsAsErrors).toBe(true);
    expect(config.validation.notDocumented).toBe(true);
    expect(config.requiredToBeDocumented).toEqual(
      expect.arrayContaining(['Function', 'Variable', 'Interface', 'TypeAlias', 'Class']),
    );
    expect(JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).scripts.docs).toBe('typedoc');
    expect(readFileSync(join(ROOT, '.gitignore'), 'utf8').split('\n')).toContain('docs/api/');
  });

  it('builds with no warning', { timeout: 180_000 }, () => {
    const out = execFileSync(join(ROOT, 'node_modules/.bin/typedoc'), ['--emit', 'none'], {
      cwd: ROOT,
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    expect(out).not.toMatch(/warning|error/i);
  });
});
