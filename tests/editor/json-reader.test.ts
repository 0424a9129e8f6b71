import { mutateText } from './hostile-links.js';
import { describe, it, expect } from 'vitest';
import { JsonReader, FigureLimitError } from '../../src/editor/json-reader.js';
import { FIGURE_LIMITS } from '../../src/figure/limits.js';
import { sineExample } from '../../src/editor/example.js';
import { mulberry32 } from '../seeded-random.js';

/** Reads `text` cut into pieces of random sizes (1 to `max` characters). */
function readInPieces(text: string, rand: () => number, max = 7): unknown {
  const r = new JsonReader();
  for (let i = 0; i < text.length;) {
    const k = 1 + Math.floor(rand() * max);
    r.push(text.slice(i, i + k));
    i += k;
  }
  return r.end();
}

/** What JSON.parse says of a text: its value, or that it throws. */
function parsed(text: string): { value?: unknown; error?: true } {
  try {
    return { value: JSON.parse(text) };
  } catch {
    return { error: true };
  }
}

function read(text: string, rand: () => number): { value?: unknown; error?: true } {
  try {
    return { value: readInPieces(text, rand) };
  } catch (e) {
    if (!(e instanceof SyntaxError)) throw e;
    return { error: true };
  }
}

describe('JsonReader', () => {
  it('reads what JSON.parse reads, cut anywhere: a figure, escapes, numbers, literals, nesting', () => {
    const rand = mulberry32(1);
    const texts = [
      JSON.stringify(sineExample()),
      JSON.stringify(sineExample(), null, 2),
      '{"a":"x\\"y\\\\z\\/\\b\\f\\n\\r\\t\\u00e9\\ud83d\\ude00","b":[true,false,null,-0,1e-7,2.5E+3,0.1]}',
      '[[],{},[[]],{"":{}}]',
      ' "top" ',
      '12345.678e-2',
      'null',
    ];
    for (const t of texts) {
      for (let k = 0; k < 20; k++) expect(readInPieces(t, rand), t).toEqual(JSON.parse(t));
    }
  });

  it('a __proto__ key is an own property, as JSON.parse makes it, and no prototype changes', () => {
    const v = readInPieces('{"__proto__": {"polluted": 1}, "a": {"__proto__": []}}', mulberry32(2)) as Record<
      string,
      unknown
    >;
    expect(Object.getPrototypeOf(v)).toBe(Object.prototype);
    expect(Object.prototype.hasOwnProperty.call(v, '__proto__')).toBe(true);
    expect((v as { polluted?: number }).polluted).toBeUndefined();
    expect(({} as { polluted?: number }).polluted).toBeUndefined();
    expect(Object.getPrototypeOf(v.a)).toBe(Object.prototype);
  });

  it('refuses what JSON.parse refuses, with a SyntaxError naming the place (random and hostile texts)', () => {
    const rand = mulberry32(3);
    const bad = [
      '{"a":1,}',
      '[1,]',
      '{"a" 1}',
      '01',
      '1.',
      '.5',
      '+1',
      '"\u0001"',
      '"\\x"',
      '[1 2]',
      '{}}',
      '[',
      'tru',
      '"abc',
      '{"a":1',
      '1 2',
      '"\\u12"',
      'NaN',
      '[-]',
      '--1',
    ];
    for (const t of bad) {
      expect(parsed(t).error, t).toBe(true);
      expect(read(t, rand).error, t).toBe(true);
    }
    expect(() => readInPieces('{"a": [1, 2, x]}', rand)).toThrow(/unexpected "x" at character 13/);
    expect(() => readInPieces('{"a": [1, 2', rand)).toThrow(/ends early/);
    // random mutations of a figure's JSON: the reader agrees with JSON.parse on every one
    const good = JSON.stringify(sineExample());
    const alphabet = '{}[],:"\\ 0123456789.eE+-truefalsn\u0000\u001f';
    for (let k = 0; k < 3000; k++) {
      const t = mutateText(good, rand, alphabet);
      const want = parsed(t);
      const got = read(t, rand);
      expect(got, t).toEqual(want);
    }
  });

  it('refuses nesting deeper than 64 (JSON.parse would take it, the validator would recurse)', () => {
    expect(() => readInPieces('['.repeat(65) + ']'.repeat(65), mulberry32(4))).toThrow(/nested more than 64/);
    expect(readInPieces('['.repeat(60) + ']'.repeat(60), mulberry32(4))).toBeTruthy();
  });

  it('stops at the point and item limits while reading, naming the limit', () => {
    const r = new JsonReader();
    r.push('{"version":1,"items":[{"type":"spline","points":[');
    const chunk = '0,0,'.repeat(10_000);
    let thrown: unknown = null;
    try {
      for (let k = 0; k < 200; k++) r.push(chunk);
    } catch (e) {
      thrown = e;
    }
    expect(thrown).toBeInstanceOf(FigureLimitError);
    expect((thrown as Error).message).toBe('the figure has more than 200,000 points; the editor opens at most 200,000');
    expect(r.coords).toBe(2 * FIGURE_LIMITS.points + 1);

    const items = new JsonReader();
    items.push('{"items":[');
    expect(() => items.push('{},'.repeat(FIGURE_LIMITS.items + 1))).toThrow(/more than 10,000 items/);
    // numbers elsewhere (a label's coordinates, a style) do not count as points
    const other = new JsonReader();
    other.push(`{"items":[{"x":1,"y":2,"style":{"w":[${'1,'.repeat(10)}1]}}],"origin":[${'0,'.repeat(100)}0]}`);
    other.end();
    expect(other.coords).toBe(0);
    expect(other.items).toBe(1);
  });
});
