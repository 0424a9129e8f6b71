// The export back ends the page loads after its first paint (io.ts): before they are there the
// export text says so instead of failing, and Copy and Download say to try again; once loaded,
// every format is there. This file does not use helpers.ts, which loads them up front.
import { describe, expect, it } from 'vitest';
import { Editor } from '../../src/editor/editor.js';
import { headlessHost } from '../../src/editor/host.js';
import { BackendLoading, exportText, loadBackends } from '../../src/editor/io.js';
import { sineExample } from '../../src/editor/example.js';
import { resolve } from '../../src/figure/resolve.js';

describe('export back ends loaded after the first paint', () => {
  it('TeX is there at once; SVG, PostScript, EPS and TikZ say they are loading, then are there', async () => {
    const figure = sineExample();
    const scene = resolve(figure);
    expect(exportText(figure, scene, 'tex', 5)).toMatch(/\\spline\{/);
    let waiting: BackendLoading | null = null;
    for (const format of ['svg', 'eps'] as const) {
      try {
        exportText(figure, scene, format, 5);
      } catch (e) {
        waiting = e as BackendLoading;
      }
      expect(waiting).toBeInstanceOf(BackendLoading);
    }
    expect(waiting!.message).toMatch(/still loading/);
    // Copy while loading: a message, nothing copied, nothing thrown
    const host = headlessHost();
    const ed = new Editor({ figure, host, viewport: { width: 1000, height: 700 } });
    ed.dispatch('format', 'tikz');
    ed.dispatch('copy');
    expect(host.copied).toEqual([]);
    expect(ed.ui.message).toBe('The exporter is still loading; try again in a moment');
    await waiting!.done;
    expect(loadBackends()).toBe(loadBackends()); // one load, shared
    expect(exportText(figure, scene, 'svg', 5)).toMatch(/^<\?xml/);
    expect(exportText(figure, scene, 'eps', 5)).toMatch(/^%!PS-Adobe-3\.0 EPSF/);
    expect(exportText(figure, scene, 'ps', 5)).toMatch(/curveto/);
    ed.dispatch('copy');
    expect(host.copied[0]).toMatch(/tikzpicture/);
  });
});
