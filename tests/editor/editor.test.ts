import { describe, expect, it } from 'vitest';
import { makeEditor, key, down, move, up } from './helpers.js';
import { sineExample } from '../../src/editor/example.js';
import type { Dirty } from '../../src/editor/state.js';
import type { ArrowItem, SplineItem } from '../../src/figure/types.js';
import type { Editor } from '../../src/editor/editor.js';

/** What the editor asks to repaint while `fn` runs, merged. */
function repaints(ed: Editor, fn: () => void): Dirty {
  const all: Dirty = {};
  const stop = ed.subscribe((d) => Object.assign(all, d));
  fn();
  stop();
  return all;
}

describe('the UI state repaints what it shows on', () => {
  it('each field repaints its own layers, and an unchanged value nothing', () => {
    const { ed } = makeEditor(sineExample());
    expect(repaints(ed, () => ed.set({ showComb: true }))).toEqual({ overlay: true, chrome: true });
    expect(repaints(ed, () => ed.set({ showComb: true }))).toEqual({});
    expect(repaints(ed, () => ed.setMessage('hello'))).toEqual({ chrome: true });
    expect(repaints(ed, () => ed.set({ precision: 3 }))).toEqual({ chrome: true, doc: true });
    expect(repaints(ed, () => ed.zoomBy(2))).toEqual({ figure: true, overlay: true, chrome: true });
    expect(repaints(ed, () => ed.select({ items: [2], handles: [] }))).toEqual({ overlay: true, chrome: true });
    expect(repaints(ed, () => key(ed, 'g'))).toEqual({ figure: true, chrome: true });
  });

  it('a document change repaints everything and the export; the end of a drag the chrome (Undo)', () => {
    const { ed } = makeEditor(sineExample());
    expect(repaints(ed, () => ed.dispatch('kind.closed'))).toEqual({ chrome: true });
    ed.select({ items: [2], handles: [] });
    expect(repaints(ed, () => ed.dispatch('kind.closed'))).toEqual({
      figure: true,
      overlay: true,
      chrome: true,
      doc: true,
    });
    ed.mark();
    expect(repaints(ed, () => ed.commit())).toEqual({ chrome: true });
    expect(ed.action('undo')!.enabled!(ed)).toBe(true);
  });

  it("a tool's own overlay repaints when it goes: the marquee, at the release", () => {
    const { ed } = makeEditor(sineExample());
    down(ed, 6.5, -1.1); // empty paper
    move(ed, 6.9, -1.15);
    expect(ed.tool.overlay?.()?.marquee).toBeDefined();
    expect(repaints(ed, () => up(ed, 6.9, -1.15))).toEqual({ overlay: true });
    expect(ed.tool.overlay?.()).toBeNull();
  });
});

describe('typed actions', () => {
  it('a shortcut gives its action the argument: an arrow nudges one grid step, with Shift ten', () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [0], handles: [] });
    const step = ed.ui.grid.step;
    const before = (ed.figure.items[0] as ArrowItem).points[0];
    key(ed, 'ArrowRight');
    expect((ed.figure.items[0] as ArrowItem).points[0]).toBeCloseTo(before + step, 9);
    key(ed, 'ArrowLeft', { shiftKey: true });
    expect((ed.figure.items[0] as ArrowItem).points[0]).toBeCloseTo(before - 9 * step, 9);
    ed.dispatch('nudge', { dx: 0, dy: 2 });
    expect((ed.figure.items[0] as ArrowItem).points[1]).toBeCloseTo(2 * step, 9);
  });

  it('an action with an argument gets it from dispatch; a bad one from JavaScript is refused', () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [2], handles: [] });
    ed.dispatch('parameterization', 'chordal');
    expect((ed.figure.items[2] as SplineItem).parameterization).toBe('chordal');
    ed.dispatch('precision', 2.5);
    ed.dispatch('precision', Number.NaN);
    expect(ed.ui.precision).toBe(5);
    ed.dispatch('gridStep', Number.POSITIVE_INFINITY);
    expect(ed.ui.grid.step).toBeGreaterThan(0);
    expect(Number.isFinite(ed.ui.grid.step)).toBe(true);
  });
});

describe('downloads', () => {
  it('are named and typed by the formats table (a TikZ picture is figure.tikz, as the CLI names it)', () => {
    const { ed, host } = makeEditor(sineExample());
    for (const [format, name, mime] of [
      ['tikz', 'figure.tikz', 'application/x-tex'],
      ['eps', 'figure.eps', 'application/postscript'],
      ['svg', 'figure.svg', 'image/svg+xml'],
    ] as const) {
      ed.dispatch('format', format);
      ed.dispatch('download');
      expect(host.downloads.at(-1)).toMatchObject({ filename: name, mime });
    }
  });
});
