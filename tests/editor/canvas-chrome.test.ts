/**
 * The headless side of what sits on the canvas: the zoom in per cent and the keys that change
 * it, the kind badge's text, place and click, and that every shortcut the `?` list shows is the
 * key that runs its action.
 */
import { describe, expect, it } from 'vitest';
import { makeEditor } from './helpers.js';
import { sineExample } from '../../src/editor/example.js';
import { actualZoom, formatPercent, zoomPercent } from '../../src/editor/zoom-level.js';
import { curveBadge } from '../../src/editor/curve-badge.js';
import type { KeyInput } from '../../src/editor/tools/tool.js';
import type { Editor } from '../../src/editor/editor.js';

const SPLINE = 2; // the sine example's curve; items 0 and 1 are its axes (arrows)
const percent = (ed: Editor) => zoomPercent(ed.ui.camera.zoom, ed.scene);

describe('the zoom in per cent', () => {
  it('is 100% at the size the picture prints (1truecm = 96/2.54 CSS px)', () => {
    expect(actualZoom({ unitBp: 72 / 2.54 })).toBeCloseTo(96 / 2.54, 12);
    expect(zoomPercent(96 / 2.54, { unitBp: 72 / 2.54 })).toBeCloseTo(100, 12);
    expect(zoomPercent(2 * 1.3333333333333333, { unitBp: 1 })).toBeCloseTo(200, 12);
  });

  it('reads as whole per cents, with one decimal below 10%', () => {
    expect(formatPercent(100)).toBe('100%');
    expect(formatPercent(124.6)).toBe('125%');
    expect(formatPercent(9.94)).toBe('9.9%');
    expect(formatPercent(9.96)).toBe('10%');
    expect(formatPercent(0.42)).toBe('0.4%');
    expect(formatPercent(1600)).toBe('1600%');
  });

  it('Actual size sets 100%; + and - step by 1.25 and 0.8, with or without Ctrl; Shift+1 fits', () => {
    const { ed } = makeEditor(sineExample());
    const fitted = ed.ui.camera;
    ed.dispatch('zoomActual');
    expect(percent(ed)).toBeCloseTo(100, 9);
    expect(ed.keyDown({ key: '=', code: 'Equal', ctrlKey: true })).toBe(true);
    expect(percent(ed)).toBeCloseTo(125, 9);
    expect(ed.keyDown({ key: '-', code: 'Minus', ctrlKey: true })).toBe(true);
    expect(ed.keyDown({ key: '-', code: 'Minus', metaKey: true })).toBe(true);
    expect(percent(ed)).toBeCloseTo(80, 9);
    expect(ed.keyDown({ key: '0', code: 'Digit0', ctrlKey: true })).toBe(true);
    expect(percent(ed)).toBeCloseTo(100, 9);
    expect(ed.keyDown({ key: '!', code: 'Digit1', shiftKey: true })).toBe(true);
    expect(ed.ui.camera).toEqual(fitted);
    // Alt with the keys is not a zoom (and Shift+1 is no kind key)
    const cam = ed.ui.camera;
    expect(ed.keyDown({ key: '=', code: 'Equal', ctrlKey: true, altKey: true })).toBe(false);
    expect(ed.ui.camera).toEqual(cam);
    expect(ed.figure.items[SPLINE]).toMatchObject({ kind: 'natural' });
  });
});

describe('the kind badge', () => {
  it('labels one selected spline, by itself or by its points, and nothing else', () => {
    const { ed } = makeEditor(sineExample());
    expect(curveBadge(ed)).toBeNull();
    ed.set({ selection: { items: [SPLINE], handles: [] } });
    expect(curveBadge(ed)).toMatchObject({ item: SPLINE, kind: 'natural', text: 'Natural', next: 'closed' });
    ed.set({ selection: { items: [], handles: [{ item: SPLINE, h: 3 }] } });
    expect(curveBadge(ed)?.text).toBe('Natural');
    // an arrow, a label, two items: no badge
    ed.set({ selection: { items: [0], handles: [] } });
    expect(curveBadge(ed)).toBeNull();
    ed.set({ selection: { items: [3], handles: [] } });
    expect(curveBadge(ed)).toBeNull();
    ed.set({ selection: { items: [0, SPLINE], handles: [] } });
    expect(curveBadge(ed)).toBeNull();
  });

  it('stands by the curve: its box holds every point on screen, and follows zoom and pan', () => {
    const { ed } = makeEditor(sineExample());
    ed.set({ selection: { items: [SPLINE], handles: [] } });
    const check = () => {
      const b = curveBadge(ed)!;
      const it = ed.figure.items[SPLINE] as { points: number[] };
      const [ox, oy] = ed.figure.origin; // the example draws in the figure's own coordinates
      expect([ox, oy]).toEqual([0, -1.2]);
      for (let i = 0; i < it.points.length; i += 2) {
        const s = ed.docToScreen(it.points[i], it.points[i + 1]);
        expect(s.x).toBeGreaterThanOrEqual(b.box.left - 1e-9);
        expect(s.x).toBeLessThanOrEqual(b.box.right + 1e-9);
        expect(s.y).toBeGreaterThanOrEqual(b.box.top - 1e-9);
        expect(s.y).toBeLessThanOrEqual(b.box.bottom + 1e-9);
      }
      // the sine's top is the box's top (1 at t = 2pi/9 .. 4pi/9, the curve a little above)
      expect(b.box.top).toBeLessThanOrEqual(ed.docToScreen(0, 0.98).y);
      expect(b.box.top).toBeGreaterThan(ed.docToScreen(0, 1.3).y);
      return b.box;
    };
    const a = check();
    ed.dispatch('zoomIn');
    const z = check();
    expect(z.right - z.left).toBeCloseTo((a.right - a.left) * 1.25, 6);
    ed.wheel({ x: 10, y: 10, deltaY: 0, deltaX: 30 });
    check();
  });

  it('says the parameterization when it is not uniform', () => {
    const { ed } = makeEditor(sineExample());
    ed.set({ selection: { items: [SPLINE], handles: [] } });
    ed.dispatch('parameterization', 'chordal');
    expect(curveBadge(ed)?.text).toBe('Natural \u00b7 chordal');
    ed.dispatch('parameterization', 'centripetal');
    expect(curveBadge(ed)?.text).toBe('Natural \u00b7 centripetal');
  });

  it('a click switches to the next kind (natural, closed, directed, parabolic, natural); undo goes back', () => {
    const { ed } = makeEditor(sineExample());
    ed.set({ selection: { items: [SPLINE], handles: [] } });
    const seen: string[] = [];
    for (let i = 0; i < 4; i++) {
      const b = curveBadge(ed)!;
      seen.push(b.text);
      ed.dispatch(`kind.${b.next}`);
    }
    expect(seen).toEqual(['Natural', 'Closed', 'Directed', 'Parabolic']);
    expect(curveBadge(ed)?.text).toBe('Natural');
    ed.dispatch('undo');
    expect(curveBadge(ed)?.text).toBe('Parabolic');
  });

  it('has no box for a spline the scene does not draw', () => {
    const fig = sineExample();
    const curve = fig.items[SPLINE];
    if (curve.type !== 'spline') throw new Error('the example changed');
    fig.items = [{ ...curve, points: [1, 1] }];
    const { ed } = makeEditor(fig);
    ed.set({ selection: { items: [0], handles: [] } });
    expect(ed.scene.elements.some((e) => e.type === 'path' && e.item === 0)).toBe(false);
    expect(curveBadge(ed)).toBeNull();
  });
});

/** The key press a shortcut as the `?` list writes it stands for ('Arrows': the left arrow). */
function press(keys: string): KeyInput {
  const parts = keys.split(/\+(?=.)/);
  const key = parts.pop()!;
  const k: KeyInput = {
    key,
    ctrlKey: parts.includes('Ctrl'),
    shiftKey: parts.includes('Shift'),
    altKey: parts.includes('Alt'),
  };
  if (key === 'Arrows') k.key = 'ArrowLeft';
  else if (/^[A-Z]$/.test(key)) k.key = k.shiftKey ? key : key.toLowerCase();
  else if (/^[0-9]$/.test(key)) {
    k.code = `Digit${key}`;
    if (k.shiftKey) k.key = '!@#$%^&*()'[(Number(key) + 9) % 10];
  }
  return k;
}

describe('the shortcut list', () => {
  it('shows, for every action with keys, keys that run that action and no other', () => {
    const { ed } = makeEditor(sineExample());
    ed.set({ selection: { items: [SPLINE], handles: [] } });
    let checked = 0;
    // Ctrl+V reaches the page as the browser's paste event (main.ts reads it), not as a key test
    const pageEvents = new Set(['paste']);
    for (const a of ed.actions) {
      if (pageEvents.has(a.name)) continue;
      for (const keys of [a.keys, ...(a.altKeys ?? [])]) {
        if (!keys) continue;
        const k = press(keys);
        const first = ed.actions.find((b) => b.keyTest?.(k, ed));
        expect(first?.name, `${keys} (${a.label})`).toBe(a.name);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(40);
  });

  it('reads its keys as the help dialog splits them', () => {
    expect(press('Ctrl+Shift+Z')).toMatchObject({ key: 'Z', ctrlKey: true, shiftKey: true });
    expect(press('+')).toMatchObject({ key: '+', ctrlKey: false });
    expect(press('Ctrl+-')).toMatchObject({ key: '-', ctrlKey: true });
    expect(press('Shift+1')).toMatchObject({ key: '!', code: 'Digit1', shiftKey: true });
  });
});
