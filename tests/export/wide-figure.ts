/** A figure for the byte and streaming outputs: much text outside ASCII. */
import type { Figure, Item } from '../../src/figure/types.js';
import { EXAMPLES, style } from './examples.js';

/**
 * A figure whose label and raw code hold characters of 2, 3 and 4 bytes in UTF-8 (a surrogate
 * pair in JavaScript), far more than a chunk, shifted by `shift` ASCII characters so that the
 * chunk boundaries fall at every byte of a character in one figure or another.
 */
export function wideFigure(shift: number): Figure {
  const wide = 'x'.repeat(shift) + 'é€𝛼'.repeat(12000); // 9 bytes a repeat: 108 000 bytes
  const items: Item[] = [
    ...EXAMPLES.labels.items,
    { type: 'label', align: 'left', text: `Größe $\\alpha$ — π ≈ ${wide}`, x: 1, y: 2, style: style() },
    { type: 'ps', code: '% ' + 'ü'.repeat(40000) + wide + '\n', style: style() },
  ];
  return { ...EXAMPLES.labels, items };
}
