import { describe, it, expect } from 'vitest';
import { makeEditor, drag } from './helpers.js';
import { sineExample } from '../../src/editor/example.js';

describe('smoke', () => {
  it('drags a point of the sine example', () => {
    const { ed } = makeEditor(sineExample());
    const sp = ed.figure.items[2] as { points: number[] };
    const [x, y] = [sp.points[2], sp.points[3]];
    drag(ed, x, y, x + 0.5, y + 0.3);
    const after = ed.figure.items[2] as { points: number[] };
    expect(after.points[2]).toBeCloseTo(x + 0.5, 0);
    expect(ed.store.undoDepth).toBe(1);
  });
});
