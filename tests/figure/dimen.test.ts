import { describe, expect, it } from 'vitest';
import {
  dimenEqual,
  dimenToBp,
  dimenToPt,
  dimenToSp,
  dimenToUnits,
  formatDimen,
  parseDimen,
} from '../../src/figure/dimen.js';
import type { Dimen } from '../../src/figure/types.js';

const d = (value: number, unit: Dimen['unit']): Dimen => ({ value, unit });

describe('parseDimen', () => {
  it('reads every unit, with and without true, spaces and case as TeX allows', () => {
    for (const u of ['pt', 'bp', 'mm', 'cm', 'in', 'pc', 'dd', 'cc', 'sp'] as const) {
      expect(parseDimen(`2.5${u}`)).toEqual(d(2.5, u));
      expect(parseDimen(`2.5true${u}`)).toEqual(d(2.5, `true${u}`));
    }
    expect(parseDimen(' 1 true cm ')).toEqual(d(1, 'truecm'));
    expect(parseDimen('-.5PT')).toEqual(d(-0.5, 'pt'));
    expect(parseDimen('- -3,5mm')).toEqual(d(3.5, 'mm'));
    expect(parseDimen('3.5\\PSunit')).toEqual(d(3.5, 'PSunit'));
    expect(parseDimen('\\PSunit')).toEqual(d(1, 'PSunit'));
    expect(parseDimen('5\\PSlinewidth', { lineWidth: d(2, 'mm') })).toEqual(d(10, 'mm'));
    expect(parseDimen('2\\PSmarkradius', { markRadius: d(1, 'pt') })).toEqual(d(2, 'pt'));
  });

  it('throws RangeError naming the fault', () => {
    expect(() => parseDimen('1em')).toThrow(/expected a unit/);
    expect(() => parseDimen('pt')).toThrow(RangeError);
    expect(() => parseDimen('1pt 2pt')).toThrow(/unexpected "2pt"/);
    expect(() => parseDimen('1\\hsize')).toThrow(/\\hsize/);
    expect(() => parseDimen('2\\PSlinewidth')).toThrow(/not known/);
    expect(() => parseDimen(3 as unknown as string)).toThrow(TypeError);
  });

  it('formatDimen writes what parseDimen reads', () => {
    for (const x of [d(0.5, 'pt'), d(1, 'truecm'), d(3.5, 'PSunit'), d(-2, 'dd')])
      expect(parseDimen(formatDimen(x))).toEqual(x);
    expect(formatDimen(d(1 / 3, 'mm'), 3)).toBe('0.333mm');
  });
});

describe('dimenEqual', () => {
  it('compares value and unit as written, and null only with null', () => {
    expect(dimenEqual({ value: 1, unit: 'pt' }, { value: 1, unit: 'pt' })).toBe(true);
    expect(dimenEqual({ value: 1, unit: 'cm' }, { value: 10, unit: 'mm' })).toBe(false);
    expect(dimenEqual({ value: 1, unit: 'pt' }, { value: 1, unit: 'truept' })).toBe(false);
    expect(dimenEqual(null, null)).toBe(true);
    expect(dimenEqual(null, { value: 0, unit: 'pt' })).toBe(false);
  });
});

describe('TeX arithmetic', () => {
  it('gives the scaled points TeX gives (\\the\\dimen of each unit)', () => {
    expect(dimenToSp(d(1, 'pt'))).toBe(65536);
    expect(dimenToSp(d(1, 'in'))).toBe(4736286); // 72.27pt
    expect(dimenToSp(d(1, 'cm'))).toBe(1864679); // 28.45274pt
    expect(dimenToSp(d(1, 'mm'))).toBe(186467); // 2.84526pt
    expect(dimenToSp(d(1, 'bp'))).toBe(65781); // 1.00374pt
    expect(dimenToSp(d(1, 'dd'))).toBe(70124); // 1.07pt
    expect(dimenToSp(d(1, 'cc'))).toBe(841489); // 12.8401pt
    expect(dimenToSp(d(1, 'pc'))).toBe(786432);
    expect(dimenToSp(d(1, 'sp'))).toBe(1);
    expect(dimenToSp(d(1.9, 'sp'))).toBe(1); // TeX drops the fraction of sp
    expect(dimenToSp(d(0.5, 'pt'))).toBe(32768);
    expect(dimenToSp(d(-2.5, 'truemm'))).toBe(-dimenToSp(d(2.5, 'mm')));
    expect(dimenToSp(d(0.1, 'pt'))).toBe(6554); // 0.1pt rounds to 6554sp
  });

  it('multiplies \\PSunit as TeX multiplies an internal dimen', () => {
    // 3.5\PSunit with \PSunit=1bp: 3 * 65781 + floor(65781 * 32768 / 65536)
    expect(dimenToSp(d(3.5, 'PSunit'), d(1, 'bp'))).toBe(3 * 65781 + 32890);
    expect(() => dimenToSp(d(1, 'PSunit'))).toThrow(RangeError);
  });

  it('converts to pt and bp (1in = 72.27pt = 72bp)', () => {
    expect(dimenToPt(d(1, 'in'))).toBeCloseTo(72.27, 4);
    expect(dimenToBp(d(1, 'in'))).toBeCloseTo(72, 4);
    expect(dimenToBp(d(1, 'bp'))).toBeCloseTo(1, 4);
    expect(dimenToPt(d(1, 'cm'))).toBeCloseTo(72.27 / 2.54, 4);
    expect(dimenToPt(d(1, 'dd'))).toBeCloseTo(1238 / 1157, 4);
    expect(dimenToPt(d(1, 'cc'))).toBeCloseTo((12 * 1238) / 1157, 4);
    expect(dimenToUnits(d(1, 'cm'), d(1, 'mm'))).toBeCloseTo(10, 4);
    expect(dimenToUnits(d(2, 'PSunit'), d(1, 'mm'))).toBe(2);
  });

  it('refuses dimensions too large for TeX', () => {
    expect(() => dimenToSp(d(16384, 'pt'))).toThrow(/too large/);
    expect(() => dimenToSp(d(600, 'cm'))).toThrow(RangeError);
    expect(dimenToSp(d(16383.99998, 'pt'))).toBe(2 ** 30 - 1);
  });
});
