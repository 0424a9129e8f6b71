import { describe, expect, it } from 'vitest';
import { placed, readout, roundTo, showNumber, tidy } from '../../src/editor/rounding.js';

describe('rounding', () => {
  it('tidy drops the dust of sums; placed keeps 4 decimals; neither gives -0', () => {
    expect(tidy(0.1 + 0.2)).toBe(0.3);
    expect(tidy(0.866 + -0.666)).toBe(0.2);
    expect(placed(1.23456)).toBe(1.2346);
    expect(Object.is(placed(-0.00001), 0)).toBe(true);
    expect(Object.is(roundTo(-1e-12, 6), 0)).toBe(true);
  });

  it('shows numbers without trailing zeros, exponents or -0, and non-numbers as they are', () => {
    expect(showNumber(0.5)).toBe('0.5');
    expect(showNumber(1 / 3)).toBe('0.333333');
    expect(showNumber(2.00004, 4)).toBe('2');
    expect(showNumber(-0.0000001)).toBe('0');
    expect(showNumber(1e21)).toBe('1000000000000000000000');
    expect(showNumber(1e-7)).toBe('0');
    expect(showNumber(Number.NaN)).toBe('NaN');
  });

  it("the pointer's readout keeps 3 decimals, and 0 for what rounds to nothing", () => {
    expect(readout(1.5)).toBe('1.500');
    expect(readout(-1e-12)).toBe('0');
  });
});
