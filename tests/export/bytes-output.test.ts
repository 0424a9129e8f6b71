// `output: 'bytes'`: every writer's text as UTF-8 bytes, written straight into one buffer.
import { describe, expect, it } from 'vitest';
import { resolve } from '../../src/figure/resolve.js';
import type { Scene } from '../../src/figure/scene.js';
import {
  EXPORT_FORMATS,
  exportFigure,
  exportScene,
  svgPathData,
  toEPS,
  toPostScript,
  toSVG,
  toTikZ,
} from '../../src/export/index.js';
import { EXAMPLES } from './examples.js';
import { wideFigure } from './wide-figure.js';
import { randomFigure } from './random-figures.js';
import { mulberry32 } from './exact-number.js';
import { curvePath, sceneOf } from '../bench/export-scene.js';

/** Whether `bytes` are exactly `text`'s UTF-8 (compared by Buffer: toEqual on megabytes takes minutes). */
const isUtf8Of = (bytes: Uint8Array, text: string) => Buffer.from(text, 'utf8').equals(bytes);

/** Each writer as string and as bytes, with the same options. */
const WRITERS: [string, (scene: Scene, o: object) => string, (scene: Scene, o: object) => Uint8Array][] = [
  ['toPostScript', (s, o) => toPostScript(s, o), (s, o) => toPostScript(s, { ...o, output: 'bytes' })],
  ['toEPS', (s, o) => toEPS(s, o), (s, o) => toEPS(s, { ...o, output: 'bytes' })],
  ['toSVG', (s, o) => toSVG(s, o), (s, o) => toSVG(s, { ...o, output: 'bytes' })],
  ['toSVG bare', (s, o) => toSVG(s, { ...o, bare: true }), (s, o) => toSVG(s, { ...o, bare: true, output: 'bytes' })],
  ['svgPathData', (s, o) => svgPathData(s, o), (s, o) => svgPathData(s, { ...o, output: 'bytes' })],
  ['toTikZ', (s, o) => toTikZ(s, o), (s, o) => toTikZ(s, { ...o, output: 'bytes' })],
];

describe("output: 'bytes'", () => {
  it("every writer's bytes are its string's UTF-8, for every example and 60 random figures at precisions 0 to 8", () => {
    const rnd = mulberry32(3);
    const figures = [...Object.values(EXAMPLES), ...Array.from({ length: 60 }, () => randomFigure(rnd))];
    figures.forEach((figure, n) => {
      const scene = resolve(figure);
      const o = { precision: n % 9, margin: n % 3, clip: n % 2 === 0 };
      for (const [name, asString, asBytes] of WRITERS) {
        const bytes = asBytes(scene, o);
        expect(bytes, name).toBeInstanceOf(Uint8Array);
        expect(isUtf8Of(bytes, asString(scene, o)), name).toBe(true);
      }
    });
  });

  it('characters outside ASCII are UTF-8, also past the first buffer (labels and raw code longer than it)', () => {
    const scene = resolve(wideFigure(0));
    expect(scene.elements.some((e) => e.type === 'label' && /π/.test(e.tex))).toBe(true);
    for (const [name, asString, asBytes] of WRITERS) {
      const text = asString(scene, {});
      const bytes = asBytes(scene, {});
      expect(isUtf8Of(bytes, text), name).toBe(true);
      expect(new TextDecoder('utf-8', { fatal: true }).decode(bytes), name).toBe(text);
    }
  });

  it('10^5 points: the same bytes as the string, and the result holds at most twice its length', () => {
    const scene = sceneOf(curvePath(1e5).data);
    for (const [name, asString, asBytes] of WRITERS) {
      const bytes = asBytes(scene, { precision: 5 });
      expect(isUtf8Of(bytes, asString(scene, { precision: 5 })), name).toBe(true);
      expect(bytes.buffer.byteLength, name).toBeLessThanOrEqual(2 * bytes.length);
    }
    // a result that fills little of its buffer is an exact copy
    const small = toSVG(resolve(EXAMPLES.square), { output: 'bytes' });
    expect(small.byteOffset).toBe(0);
    expect(small.buffer.byteLength).toBeLessThanOrEqual(2 * small.length);
  });

  it('exportScene and exportFigure give bytes for every format, tex included', () => {
    const figure = EXAMPLES.square;
    const scene = resolve(figure);
    for (const format of EXPORT_FORMATS) {
      const bytes = exportFigure(figure, format, { output: 'bytes' });
      expect(isUtf8Of(bytes, exportFigure(figure, format)), format).toBe(true);
      if (format !== 'tex')
        expect(Buffer.from(bytes).equals(exportScene(scene, format, { output: 'bytes' }))).toBe(true);
    }
    expect(typeof exportFigure(figure, 'tex', { output: 'string' })).toBe('string');
  });

  it("output: 'string' is the default, and each call's bytes are a buffer of their own", () => {
    const scene = resolve(EXAMPLES.square);
    expect(toPostScript(scene, { output: 'string' })).toBe(toPostScript(scene));
    const a = toSVG(scene, { output: 'bytes' });
    const b = toSVG(scene, { output: 'bytes' });
    expect(a.buffer).not.toBe(b.buffer);
    a.fill(0);
    expect(isUtf8Of(b, toSVG(scene))).toBe(true);
  });

  it('another output (null, a misspelling, an encoding name) is a TypeError naming the writer and the value', () => {
    const scene = resolve(EXAMPLES.square);
    const bad = (output: unknown) => ({ output }) as { output: 'bytes' };
    expect(() => toSVG(scene, bad('utf8'))).toThrow(
      /^toSVG: options\.output must be 'string', 'bytes' or a function \(chunk: Uint8Array\) => void, got "utf8"$/,
    );
    expect(() => toPostScript(scene, bad('Bytes'))).toThrow(/^toPostScript: options\.output must be .*got "Bytes"$/);
    expect(() => toEPS(scene, bad(true))).toThrow(/^toEPS: options\.output must be .*got true$/);
    expect(() => toTikZ(scene, bad(null))).toThrow(/^toTikZ: options\.output must be .*got null$/);
    expect(() => svgPathData(scene, bad(1))).toThrow(/^svgPathData: options\.output .*got 1$/);
    expect(() => exportFigure(EXAMPLES.square, 'tex', bad('buffer'))).toThrow(TypeError);
    expect(() => exportFigure(EXAMPLES.square, 'tex', bad('buffer'))).toThrow(/^exportFigure: options\.output/);
    expect(() => exportScene(scene, 'eps', bad({}))).toThrow(/^toEPS: options\.output .*got \[object Object\]$/);
  });
});
