import { describe, expect, it } from 'vitest';
import { ByteOut } from '../../src/tex/byte-out.js';
import { formatNumber } from '../../src/figure/number.js';
import { mulberry32 } from './random-figure.js';

describe('ByteOut.num', () => {
  it('prints exactly what formatNumber prints, at every precision, ties and huge values included', () => {
    const rand = mulberry32(11);
    for (const p of [0, 1, 2, 3, 5, 8, 12, 20]) {
      const b = new ByteOut(p);
      const want: string[] = [];
      for (let k = 0; k < 20000; k++) {
        let x = (rand() * 2 - 1) * 10 ** (Math.floor(rand() * 34) - 12);
        if (k % 4 === 0) x = Math.round(x * 10 ** p) / 10 ** p; // representable
        if (k % 8 === 0) x += 0.5 / 10 ** p; // a tie, or near one
        if (k % 97 === 0) x = -0;
        b.num(x);
        b.char(32);
        want.push(formatNumber(x, p));
      }
      expect(b.toString()).toBe(want.join(' ') + ' ');
    }
  });

  it('replaceAt moves what follows', () => {
    const b = new ByteOut(5);
    b.ascii('ab cd');
    b.replaceAt(2, '\n  ');
    expect(b.toString()).toBe('ab\n  cd');
    expect(() => b.num(NaN)).toThrow(RangeError);
  });
});
