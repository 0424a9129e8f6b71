import { describe, it, expect } from 'vitest';
import { makeEditor, key } from './helpers.js';
import { sineExample } from '../../src/editor/example.js';
import type { SplineItem } from '../../src/figure/types.js';
import { splinePath } from '../../src/editor/lib.js';
import { spline } from '../../src/spline/index.js';

const SPLINE = 2;
const item = (ed: ReturnType<typeof makeEditor>['ed']) => ed.figure.items[SPLINE] as SplineItem;

describe('spline kinds', () => {
  it('the kind keys and actions switch the selected spline, each an undo step', () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [SPLINE], handles: [] });
    expect(ed.action('kind.natural')!.checked!(ed)).toBe(true);
    for (const [k, kind] of [
      ['2', 'closed'],
      ['4', 'parabolic'],
      ['1', 'natural'],
    ] as const) {
      key(ed, k);
      expect(item(ed).kind).toBe(kind);
      expect(ed.action(`kind.${kind}`)!.checked!(ed)).toBe(true);
    }
    expect(ed.store.undoDepth).toBe(3);
    key(ed, 'z', { ctrlKey: true });
    expect(item(ed).kind).toBe('parabolic');
    key(ed, 'z', { ctrlKey: true });
    expect(item(ed).kind).toBe('closed');
    key(ed, 'z', { ctrlKey: true, shiftKey: true });
    expect(item(ed).kind).toBe('parabolic');
  });

  it('switching to directed places the guides on the end tangents: the curve does not jump', () => {
    for (const from of ['natural', 'closed', 'parabolic'] as const) {
      const { ed } = makeEditor(sineExample());
      ed.select({ items: [SPLINE], handles: [] });
      ed.dispatch(`kind.${from}`);
      const before = splinePath(item(ed)).data;
      ed.dispatch('kind.directed');
      const it = item(ed);
      expect(it.kind).toBe('directed');
      expect(it.guides).toHaveLength(4);
      const after = splinePath(it).data;
      const p = it.points,
        n = p.length / 2;
      // g0 = 2 a_1 - z_1 and g1 = 2 a_n - w_{n-1}: the first and last control points are kept.
      expect(after[2]).toBeCloseTo(before[2], 9);
      expect(after[3]).toBeCloseTo(before[3], 9);
      const lastSeg = from === 'closed' ? n - 2 : n - 2;
      expect(after[2 + 6 * (n - 2) + 2]).toBeCloseTo(before[2 + 6 * lastSeg + 2], 9);
      expect(it.guides![0]).toBeCloseTo(2 * p[0] - before[2], 9);
      if (from === 'natural') {
        // A directed spline with the natural spline's end tangents is the natural spline.
        for (let k = 0; k < after.length; k++) expect(after[k]).toBeCloseTo(before[k], 9);
      }
    }
  });

  it("the guides are the \\dspline list's first and last points", () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [SPLINE], handles: [] });
    key(ed, '3');
    const it = item(ed);
    const g = it.guides!;
    const direct = spline([g[0], g[1], ...it.points, g[2], g[3]], { kind: 'directed' }).data;
    expect(Array.from(splinePath(it).data)).toEqual(Array.from(direct));
    expect(ed.exportText('tex')).toMatch(/\\dspline\{/);
  });

  it('with nothing selected a kind sets the kind of new splines', () => {
    const { ed } = makeEditor(sineExample());
    key(ed, '2');
    expect(ed.ui.kind).toBe('closed');
    expect(item(ed).kind).toBe('natural');
    expect(ed.store.undoDepth).toBe(0);
  });

  it('parameterization: uniform by default, chordal and centripetal as options', () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [SPLINE], handles: [] });
    expect(item(ed).parameterization).toBe('uniform');
    ed.dispatch('parameterization', 'chordal');
    expect(item(ed).parameterization).toBe('chordal');
    key(ed, 'z', { ctrlKey: true });
    expect(item(ed).parameterization).toBe('uniform');
  });

  it('the TeX export follows the kind: \\spline, \\cspline, \\dspline', () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [SPLINE], handles: [] });
    expect(ed.exportText('tex')).toMatch(/\\spline\{/);
    key(ed, '2');
    expect(ed.exportText('tex')).toMatch(/\\cspline\{/);
    key(ed, '3');
    expect(ed.exportText('tex')).toMatch(/\\dspline\{/);
  });
});
