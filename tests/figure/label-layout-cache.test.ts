import { describe, expect, it } from 'vitest';
import { builtinMetrics, cachedLayout, layoutLabel } from '../../src/figure/label-layout/index.js';

describe('the remembered label layouts', () => {
  it('returns the same layout for the same text and box, another for the other box', () => {
    const a = cachedLayout('$x_1$ cache', false);
    expect(cachedLayout('$x_1$ cache', false)).toBe(a);
    expect(a).toEqual(layoutLabel('$x_1$ cache'));
    const zero = cachedLayout('$x_1$ cache', true);
    expect(zero).not.toBe(a);
    expect(zero.width).toBe(0);
  });

  it('keeps the layouts per metrics', () => {
    const metrics = { glyph: builtinMetrics.glyph };
    const a = cachedLayout('$df$ per metrics', false);
    const b = cachedLayout('$df$ per metrics', false, metrics);
    expect(b).not.toBe(a);
    expect(b.width).toBeGreaterThan(a.width); // no kerns in these metrics
  });

  it('keeps a label in use while 10,000 others pass, and forgets one not used since 5,000', () => {
    const kept = cachedLayout('kept', false);
    const dropped = cachedLayout('dropped', false);
    for (let i = 0; i < 10_000; i++) {
      cachedLayout(`l${i}`, false);
      if (i % 1000 === 0) expect(cachedLayout('kept', false)).toBe(kept);
    }
    expect(cachedLayout('kept', false)).toBe(kept);
    const again = cachedLayout('dropped', false);
    expect(again).not.toBe(dropped);
    expect(again).toEqual(dropped);
  });
});
