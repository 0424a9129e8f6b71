import { describe, it, expect } from 'vitest';
import { makeEditor, key, click } from './helpers.js';
import { sineExample } from '../../src/editor/example.js';
import type { ArrowItem, SplineItem } from '../../src/figure/types.js';
import type { ActionArgList, ActionName } from '../../src/editor/actions/action.js';

describe('actions', () => {
  it('every action has a name, a label and a group, and names are unique', () => {
    const { ed } = makeEditor(sineExample());
    const names = ed.actions.map((a) => a.name);
    expect(new Set(names).size).toBe(names.length);
    for (const a of ed.actions) {
      expect(a.label.length).toBeGreaterThan(0);
      expect(['Tools', 'Curve', 'Edit', 'Arrange', 'View', 'File']).toContain(a.group);
    }
    expect(() => ed.dispatch('no.such' as never)).toThrow(RangeError);
  });

  it('no two shortcuts answer the same key', () => {
    const { ed } = makeEditor(sineExample());
    const keys = [
      'v',
      's',
      'l',
      'p',
      'o',
      'a',
      'r',
      't',
      'm',
      '1',
      '2',
      '3',
      '4',
      'f',
      '+',
      '-',
      '0',
      'g',
      'h',
      'k',
      '?',
      'Delete',
      'ArrowUp',
    ];
    for (const k of keys) {
      const hits = ed.actions.filter((a) => a.keyTest?.({ key: k }, ed));
      expect(hits.length, k).toBe(1);
    }
    for (const k of ['z', 'y', 'a', 'd', 'o', 's']) {
      const hits = ed.actions.filter((a) => a.keyTest?.({ key: k, ctrlKey: true }, ed));
      expect(hits.length, `Ctrl+${k}`).toBe(1);
    }
  });

  it('tool keys choose tools; the checked state follows', () => {
    const { ed } = makeEditor(sineExample());
    for (const [k, t] of [
      ['s', 'spline'],
      ['l', 'polyline'],
      ['p', 'polygon'],
      ['o', 'circle'],
      ['a', 'arc'],
      ['r', 'arrow'],
      ['t', 'label'],
      ['m', 'marks'],
      ['v', 'select'],
    ]) {
      key(ed, k);
      expect(ed.ui.tool).toBe(t);
      expect(ed.action(`tool.${t}`)!.checked!(ed)).toBe(true);
    }
  });

  it('style applies to the selection (undoable) or to new items', () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [0], handles: [] });
    ed.dispatch('style', { lineWidth: { value: 2, unit: 'pt' }, dash: { value: 3, unit: 'pt' } });
    expect(ed.figure.items[0].style.lineWidth).toEqual({ value: 2, unit: 'pt' });
    expect(ed.exportText('tex')).toMatch(/\\setPSlinewidth\{2pt\}/);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items[0].style.lineWidth).toEqual({ value: 0.5, unit: 'pt' });
    ed.select({ items: [], handles: [] });
    ed.dispatch('style', { fill: 0.5 });
    expect(ed.ui.style.fill).toBe(0.5);
    expect(ed.figure.items.every((i) => i.style.fill === null)).toBe(true);
    for (const marks of ['none', 'ps', 'tex'] as const) {
      ed.select({ items: [2], handles: [] });
      ed.dispatch('style', { marks, arrowheadLength: { value: 4, unit: 'pt' } });
      expect(ed.figure.items[2].style.marks).toBe(marks);
    }
  });

  it('picture: size, unit and origin', () => {
    const { ed } = makeEditor(sineExample());
    ed.dispatch('picture', { width: { value: 8, unit: 'PSunit' }, unit: { value: 5, unit: 'mm' }, origin: [-1, -2] });
    expect(ed.figure.width.value).toBe(8);
    expect(ed.scene.box).toMatchObject({ x: -1, y: -2, width: 8 });
    expect(ed.exportText('tex')).toMatch(/\\PSunit=5mm/);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.width.value).toBe(7.2);
  });

  it('point.set edits a point from the table', () => {
    const { ed } = makeEditor(sineExample());
    ed.dispatch('point.set', { item: 2, h: 0, x: 0.5, y: -0.25 });
    expect((ed.figure.items[2] as SplineItem).points.slice(0, 2)).toEqual([0.5, -0.25]);
    ed.dispatch('point.set', { item: 2, h: 0, x: NaN, y: 1 });
    expect((ed.figure.items[2] as SplineItem).points.slice(0, 2)).toEqual([0.5, -0.25]);
    key(ed, 'z', { ctrlKey: true });
    expect((ed.figure.items[2] as SplineItem).points.slice(0, 2)).toEqual([0, 0]);
  });

  it('a style for new items that TeX cannot take is refused with a message, the style kept', () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [], handles: [] });
    const style = ed.ui.style;
    ed.dispatch('style', { lineWidth: { value: 1e9, unit: 'pt' } });
    expect(ed.ui.message).toMatch(/^Not applied: is too large for TeX/);
    expect(ed.ui.style).toBe(style);
    ed.dispatch('style', { lineWidth: { value: 2, unit: 'pt' } });
    expect(ed.ui.style.lineWidth).toEqual({ value: 2, unit: 'pt' });
  });

  it('typed numbers the package cannot take are refused with a message, the figure kept valid', () => {
    const { ed } = makeEditor(sineExample());
    const before = ed.figure;
    const refused = <K extends ActionName>(name: K, ...arg: ActionArgList<K>) => {
      ed.setMessage('');
      ed.dispatch(name, ...arg);
      expect(ed.figure, `${name} ${JSON.stringify(arg)}`).toBe(before);
      expect(ed.ui.message).toMatch(/^Not applied: /);
    };
    refused('point.set', { item: 2, h: 1, x: 1e9, y: 0 }); // beyond the package's 2^15 - 1
    refused('point.set', { item: 2, h: 1, x: 0, y: -40000 });
    refused('picture', { width: { value: -3, unit: 'PSunit' } });
    refused('picture', { height: { value: 1e9, unit: 'PSunit' } }); // too large for TeX
    refused('picture', { unit: { value: 0, unit: 'cm' } });
    refused('picture', { origin: [1e6, 0] });
    ed.select({ items: [2], handles: [] });
    refused('style', { lineWidth: { value: 1e9, unit: 'pt' } });
    expect(ed.store.undoDepth).toBe(0);
    expect(() => ed.exportText('tex')).not.toThrow();
    // a circle's radius may not be negative
    ed.setFigure({
      ...ed.figure,
      items: [...ed.figure.items, { type: 'circle', x: 1, y: 0, r: 0.5, style: ed.figure.items[0].style }],
    });
    const withCircle = ed.figure;
    ed.dispatch('item.set', { item: 6, patch: { r: -1 } });
    expect(ed.figure).toBe(withCircle);
    expect(ed.ui.message).toMatch(/^Not applied: .*negative/);
    ed.dispatch('item.set', { item: 6, patch: { r: 2 } });
    expect(ed.figure.items[6]).toMatchObject({ r: 2 });
  });

  it('select all, duplicate, delete', () => {
    const { ed } = makeEditor(sineExample());
    key(ed, 'a', { ctrlKey: true });
    expect(ed.ui.selection.items.length).toBe(6);
    ed.select({ items: [0], handles: [] });
    key(ed, 'd', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(7);
    const copy = ed.figure.items[6] as ArrowItem;
    expect(copy.points[0]).toBeCloseTo(0.4, 9);
    expect(ed.ui.selection.items).toEqual([6]);
    key(ed, 'Delete');
    expect(ed.figure.items.length).toBe(6);
    key(ed, 'Escape');
    expect(ed.ui.selection.items).toEqual([]);
  });

  it('view: zoom, fit, grid, snap, control polygon, comb (none of them undoable)', () => {
    const { ed } = makeEditor(sineExample());
    const z = ed.ui.camera.zoom;
    key(ed, '+');
    expect(ed.ui.camera.zoom).toBeCloseTo(z * 1.25, 9);
    key(ed, '-');
    key(ed, '-');
    expect(ed.ui.camera.zoom).toBeLessThan(z);
    key(ed, 'f');
    expect(ed.ui.camera.zoom).toBeCloseTo(z, 9);
    key(ed, '0');
    expect(ed.ui.camera.zoom).toBeCloseTo((ed.scene.unitBp * 96) / 72, 6);
    key(ed, 'g');
    expect(ed.ui.grid.show).toBe(false);
    key(ed, 'G', { shiftKey: true });
    expect(ed.ui.grid.snap).toBe(false);
    key(ed, 'h');
    expect(ed.ui.showControlPolygon).toBe(false);
    key(ed, 'k');
    expect(ed.ui.showComb).toBe(true);
    ed.dispatch('gridStep', 0.25);
    expect(ed.ui.grid.step).toBe(0.25);
    ed.dispatch('gridStep', -1);
    expect(ed.ui.grid.step).toBe(0.25);
    expect(ed.store.undoDepth).toBe(0);
  });

  it('wheel zooms about the pointer; middle-button and space drags pan', () => {
    const { ed } = makeEditor(sineExample());
    const p = { x: 300, y: 200 };
    const before = ed.toDoc(p as never);
    ed.wheel({ ...p, deltaY: -200 });
    const after = ed.toDoc(p as never);
    expect(after.x).toBeCloseTo(before.x, 9);
    expect(after.y).toBeCloseTo(before.y, 9);
    const cam = ed.ui.camera;
    ed.pointerDown({ x: 100, y: 100, button: 1 });
    ed.pointerMove({ x: 150, y: 130, button: 1 });
    ed.pointerUp({ x: 150, y: 130, button: 1 });
    expect(ed.ui.camera.x).toBeCloseTo(cam.x - 50 / cam.zoom, 9);
    ed.keyDown({ key: ' ' });
    ed.pointerDown({ x: 100, y: 100, button: 0 });
    ed.pointerMove({ x: 90, y: 100, button: 0 });
    ed.pointerUp({ x: 90, y: 100, button: 0 });
    ed.keyUp({ key: ' ' });
    expect(ed.ui.camera.x).toBeCloseTo(cam.x - 40 / cam.zoom, 9);
    expect(ed.store.undoDepth).toBe(0);
  });

  it('two fingers pinch-zoom and cancel what the first began', () => {
    const { ed } = makeEditor(sineExample());
    const z = ed.ui.camera.zoom;
    ed.pointerDown({ x: 400, y: 300, pointerId: 1, pointerType: 'touch' });
    ed.pointerDown({ x: 500, y: 300, pointerId: 2, pointerType: 'touch' });
    ed.pointerMove({ x: 550, y: 300, pointerId: 2, pointerType: 'touch' });
    expect(ed.ui.camera.zoom).toBeCloseTo(z * 1.5, 6);
    ed.pointerUp({ x: 550, y: 300, pointerId: 2, pointerType: 'touch' });
    ed.pointerUp({ x: 400, y: 300, pointerId: 1, pointerType: 'touch' });
    expect(ed.store.undoDepth).toBe(0);
  });

  it('new asks first; refusing keeps the figure; accepting is undoable', async () => {
    const no = makeEditor(sineExample(), false);
    no.ed.dispatch('new');
    await Promise.resolve();
    expect(no.ed.figure.items.length).toBe(6);
    expect(no.host.calls[0]).toMatch(/^confirm:/);
    const { ed } = makeEditor(sineExample(), true);
    ed.dispatch('new');
    await Promise.resolve();
    expect(ed.figure.items.length).toBe(0);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(6);
  });

  it('copy, download, format and precision', () => {
    const { ed, host } = makeEditor(sineExample());
    ed.dispatch('copy');
    expect(host.copied[0]).toMatch(/\\PSpicture\{7\.2\\PSunit\}\{2\.4\\PSunit\}/);
    ed.dispatch('format', 'svg');
    ed.dispatch('download');
    expect(host.downloads[0].filename).toBe('figure.svg');
    expect(host.downloads[0].text).toMatch(/<svg/);
    ed.dispatch('format', 'tikz');
    expect(ed.exportText()).toMatch(/tikzpicture/);
    ed.dispatch('format', 'eps');
    expect(ed.exportText()).toMatch(/^%!PS-Adobe-3\.0 EPSF/);
    ed.dispatch('format', 'ps');
    expect(ed.exportText()).toMatch(/curveto/);
    ed.dispatch('format', 'bogus' as never);
    expect(ed.ui.exportFormat).toBe('ps');
    ed.dispatch('format', 'tex');
    ed.dispatch('precision', 2);
    expect(ed.exportText()).toMatch(/0\.7 0\.64/);
    ed.dispatch('precision', 99);
    expect(ed.ui.precision).toBe(2);
    key(ed, 's', { ctrlKey: true });
    expect(host.downloads[1].filename).toBe('figure.tex');
  });

  it('opening an example asks first and is undoable', async () => {
    const { ed, host } = makeEditor(sineExample());
    ed.dispatch('example', {
      name: 'square',
      tex: '\\PSunit=5mm\n\\PSpicture{4.5\\PSunit}{4\\PSunit}\\PScline{0 0 4 0 4.5 4 0.5 4}\\endPSpicture',
    });
    await Promise.resolve();
    expect(host.calls[0]).toMatch(/^confirm:/);
    expect(ed.figure.items.map((i) => i.type)).toEqual(['polyline']);
    ed.dispatch('example', { name: 'sine', tex: null });
    await Promise.resolve();
    expect(ed.figure.items.length).toBe(6);
    ed.dispatch('undo');
    expect(ed.figure.items.map((i) => i.type)).toEqual(['polyline']);
  });

  it('help, import and share go to the page', () => {
    const { ed, host } = makeEditor(sineExample());
    key(ed, '?');
    key(ed, 'o', { ctrlKey: true });
    ed.dispatch('share');
    expect(host.calls).toEqual(['help', 'import', 'share']);
  });

  it('undo and redo are disabled when there is nothing to undo or redo', () => {
    const { ed } = makeEditor(sineExample());
    expect(ed.action('undo')!.enabled!(ed)).toBe(false);
    click(ed, 3, 0);
    key(ed, 'ArrowUp');
    expect(ed.action('undo')!.enabled!(ed)).toBe(true);
    expect(ed.action('redo')!.enabled!(ed)).toBe(false);
    ed.dispatch('undo');
    expect(ed.action('redo')!.enabled!(ed)).toBe(true);
  });
});
