import { describe, it, expect } from 'vitest';
import { handleCount, handlesOf } from '../../src/editor/items.js';
import { sineExample } from '../../src/editor/example.js';
import { defaultStyle } from '../../src/figure/index.js';
import type { Item } from '../../src/figure/types.js';

describe('handleCount', () => {
  it('is handlesOf(item).length for every kind of item', () => {
    const style = defaultStyle();
    const items: Item[] = [
      ...sineExample().items,
      {
        type: 'spline',
        kind: 'directed',
        parameterization: 'uniform',
        points: [1, 1, 2, 2, 3, 1],
        guides: [0, 0, 4, 0],
        style,
      },
      { type: 'spline', kind: 'directed', parameterization: 'uniform', points: [1, 1, 2, 2], style },
      { type: 'polyline', points: [0, 0, 1, 1, 2, 0], closed: true, style } as Item,
      { type: 'marks', mark: 'ps', points: [0, 0, 1, 1], style } as Item,
      { type: 'circle', x: 1, y: 1, r: 1, style },
      { type: 'arc', x: 1, y: 1, r: 1, start: 0, end: 90, style } as Item,
      { type: 'longpath', x: 0, y: 0, style } as Item,
      { type: 'ps', code: 'newpath', style } as Item,
    ];
    for (const it of items) expect(handleCount(it)).toBe(handlesOf(it).length);
    expect(handleCount(items[6])).toBe(5);
  });
});
