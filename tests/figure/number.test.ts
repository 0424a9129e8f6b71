import { describe, it, expect } from 'vitest';
import { formatNumber } from '../../src/figure/number.js';
import { TextBuffer } from '../../src/figure/text-buffer.js';
import { exactFormat, mulberry32, nextDouble } from '../export/exact-number.js';

/** Seeded cases of every kind that trips formatters: near ties, halves, tiny, huge, integers. */
function* cases(seed: number, count: number): Generator<[number, number]> {
  const rnd = mulberry32(seed);
  const view = new DataView(new ArrayBuffer(8));
  for (let i = 0; i < count; i++) {
    const p = rnd() < 0.6 ? 5 : Math.floor(rnd() * 21);
    const sign = rnd() < 0.5 ? -1 : 1;
    let x: number;
    switch (i % 8) {
      case 0: // ordinary coordinates
        x = (rnd() - 0.5) * 2000;
        break;
      case 1: {
        // a decimal tie at this precision, and its neighbours a few ulps away
        const k = Math.floor(rnd() * 1e6);
        x = nextDouble((k + 0.5) / 10 ** p, Math.floor(rnd() * 7) - 3);
        break;
      }
      case 2: // binary halves, quarters... (exact ties at small precisions)
        x = Math.floor(rnd() * 1e5) / 2 ** Math.floor(rnd() * 12);
        break;
      case 3: // tiny
        x = rnd() * 10 ** -Math.floor(rnd() * 330);
        break;
      case 4: // huge
        x = rnd() * 10 ** Math.floor(rnd() * 308);
        break;
      case 5: // integers and integers plus a hair
        x = nextDouble(Math.floor(rnd() * 2 ** (rnd() * 60)), Math.floor(rnd() * 5) - 2);
        break;
      case 6: {
        // random finite bit patterns
        view.setUint32(0, Math.floor(rnd() * 0x7fefffff));
        view.setUint32(4, Math.floor(rnd() * 2 ** 32));
        x = view.getFloat64(0);
        break;
      }
      default: // around 2^50 / 10^p, where the fast path hands over
        x = nextDouble(2 ** 50 / 10 ** p, Math.floor(rnd() * 2001) - 1000) * (0.5 + rnd());
    }
    yield [sign * x, p];
  }
}

describe('formatNumber', () => {
  it('prints known values', () => {
    expect(formatNumber(1.2619047, 5)).toBe('1.2619');
    expect(formatNumber(-0.000001, 3)).toBe('0');
    expect(formatNumber(-0)).toBe('0');
    expect(formatNumber(3)).toBe('3');
    expect(formatNumber(0.5, 0)).toBe('1');
    expect(formatNumber(-0.5, 0)).toBe('-1');
    expect(formatNumber(2.5, 0)).toBe('3');
    expect(formatNumber(1.005, 2)).toBe('1'); // 1.005 is 1.00499999999999989...
    expect(formatNumber(1e21)).toBe('1000000000000000000000');
    expect(formatNumber(1e-7, 20)).toBe('0.0000001');
    expect(formatNumber(123456.789, 1)).toBe('123456.8');
  });

  it('rejects bad input, naming it', () => {
    expect(() => formatNumber(NaN)).toThrow(RangeError);
    expect(() => formatNumber(Infinity)).toThrow(/x must be finite/);
    expect(() => formatNumber(1, 21)).toThrow(/precision/);
    expect(() => formatNumber(1, 1.5)).toThrow(/precision/);
    expect(() => new TextBuffer(-1)).toThrow(/precision/);
  });

  it('equals the exact BigInt reference on 3 million seeded values', () => {
    let bad = 0;
    const first: string[] = [];
    for (const [x, p] of cases(20261213, 3_000_000)) {
      const want = exactFormat(x, p);
      const got = formatNumber(x, p);
      if (got !== want) {
        bad++;
        if (first.length < 5) first.push(`${x} p=${p}: ${got} != ${want}`);
      }
    }
    expect(first).toEqual([]);
    expect(bad).toBe(0);
  }, 60_000);

  it('TextBuffer.num prints exactly what formatNumber prints', () => {
    for (const p of [0, 1, 3, 5, 8, 12, 20]) {
      const buffer = new TextBuffer(p, 16);
      const want: string[] = [];
      let i = 0;
      for (const [x] of cases(p + 7, 100_000)) {
        buffer.num(x).char(32);
        want.push(formatNumber(x, p) + ' ');
        if (i++ % 1000 === 0) {
          buffer.text('é→');
          want.push('é→');
        }
      }
      const got = buffer.toString();
      const expected = want.join('');
      let at = 0;
      while (at < got.length && got[at] === expected[at]) at++;
      expect(got.slice(at, at + 80)).toBe(expected.slice(at, at + 80));
    }
  }, 60_000);

  it('TextBuffer.num from 2^31 to 2^50 units of the last place (TeX coordinates of 21475 and more at 5 decimals) is exact', () => {
    const rnd = mulberry32(31);
    for (const p of [0, 1, 2, 3, 5, 7, 9]) {
      const buffer = new TextBuffer(p);
      const want: string[] = [];
      for (let i = 0; i < 40_000; i++) {
        const scaled = 2 ** (31 + rnd() * 19); // |x| * 10^p, spread over the whole range
        let x = ((rnd() < 0.5 ? -1 : 1) * scaled) / 10 ** p;
        if (i % 4 === 1) x = nextDouble((Math.floor(scaled) + 0.5) / 10 ** p, Math.floor(rnd() * 7) - 3); // near a tie
        if (i % 4 === 2) x = Math.floor(rnd() * 32768) + Math.floor(rnd() * 10 ** p) / 10 ** p; // a coordinate
        buffer.num(x, 32);
        want.push(exactFormat(x, p) + ' ');
      }
      expect(buffer.toString()).toBe(want.join(''));
    }
  }, 60_000);

  it('never prints an exponent or -0', () => {
    for (const [x, p] of cases(5, 200_000)) {
      const s = formatNumber(x, p);
      expect(/^-?\d+(\.\d*[1-9])?$/.test(s) && s !== '-0').toBe(true);
    }
  });
});
