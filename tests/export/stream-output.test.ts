// `output: sink`: every writer streams its text as UTF-8 chunks through one reused buffer.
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

/** The streaming buffer's size, the longest chunk a writer hands over. */
const CHUNK = 1 << 16;

type Sink = (chunk: Uint8Array) => void;

/** Each writer as a string and streamed to a sink, with the same options. */
const WRITERS: [string, (scene: Scene, o: object) => string, (scene: Scene, o: object, sink: Sink) => unknown][] = [
  ['toPostScript', (s, o) => toPostScript(s, o), (s, o, output) => toPostScript(s, { ...o, output })],
  ['toEPS', (s, o) => toEPS(s, o), (s, o, output) => toEPS(s, { ...o, output })],
  ['toSVG', (s, o) => toSVG(s, o), (s, o, output) => toSVG(s, { ...o, output })],
  ['toSVG bare', (s, o) => toSVG(s, { ...o, bare: true }), (s, o, output) => toSVG(s, { ...o, bare: true, output })],
  ['svgPathData', (s, o) => svgPathData(s, o), (s, o, output) => svgPathData(s, { ...o, output })],
  ['toTikZ', (s, o) => toTikZ(s, o), (s, o, output) => toTikZ(s, { ...o, output })],
];

/** What a sink saw: copies of its chunks (a chunk is only lent), their buffers, and the joined bytes. */
function recorder() {
  const chunks: Buffer[] = [];
  const buffers: ArrayBufferLike[] = [];
  const sink: Sink = (chunk) => {
    expect(chunk).toBeInstanceOf(Uint8Array);
    chunks.push(Buffer.from(chunk)); // a copy
    buffers.push(chunk.buffer);
  };
  return { sink, chunks, buffers, bytes: () => Buffer.concat(chunks) };
}

/** Checks the chunks: none empty or longer than CHUNK, each valid UTF-8 on its own, together `text`. */
function expectChunksOf(chunks: Buffer[], text: string, name: string): void {
  const strict = new TextDecoder('utf-8', { fatal: true });
  for (const c of chunks) {
    expect(c.length, name).toBeGreaterThan(0);
    expect(c.length, name).toBeLessThanOrEqual(CHUNK);
    expect(() => strict.decode(c), name).not.toThrow();
  }
  expect(Buffer.concat(chunks).equals(Buffer.from(text, 'utf8')), name).toBe(true);
}

describe('output: a sink (streaming)', () => {
  it("every writer's chunks are its string's UTF-8, for every example and 60 random figures at precisions 0 to 8", () => {
    const rnd = mulberry32(7);
    const figures = [...Object.values(EXAMPLES), ...Array.from({ length: 60 }, () => randomFigure(rnd))];
    figures.forEach((figure, n) => {
      const scene = resolve(figure);
      const o = { precision: n % 9, margin: n % 3, clip: n % 2 === 1 };
      for (const [name, asString, streamed] of WRITERS) {
        const r = recorder();
        expect(streamed(scene, o, r.sink), name).toBeUndefined();
        expectChunksOf(r.chunks, asString(scene, o), `${name}, figure ${n}`);
      }
    });
  });

  it('characters of 2 to 4 bytes across chunk boundaries: each chunk ends between characters', () => {
    for (let shift = 0; shift < 4; shift++) {
      const scene = resolve(wideFigure(shift));
      for (const [name, asString, streamed] of WRITERS) {
        const r = recorder();
        streamed(scene, {}, r.sink);
        const text = asString(scene, {});
        if (name !== 'svgPathData' && name !== 'toSVG bare') expect(r.chunks.length, name).toBeGreaterThan(1);
        expectChunksOf(r.chunks, text, `${name}, shift ${shift}`);
      }
    }
  });

  it('10^5 points: full chunks of one buffer, reused from call to call', () => {
    const scene = sceneOf(curvePath(1e5).data);
    let first: ArrayBufferLike | undefined;
    for (const [name, asString, streamed] of WRITERS) {
      const r = recorder();
      streamed(scene, { precision: 5 }, r.sink);
      expectChunksOf(r.chunks, asString(scene, { precision: 5 }), name);
      expect(r.chunks.length, name).toBeGreaterThan(50);
      // every chunk but the last fills the buffer but for less than one number's room
      for (const c of r.chunks.slice(0, -1)) expect(c.length, name).toBeGreaterThan(CHUNK - 64);
      // one buffer for every chunk, and the same buffer for the next call
      expect(new Set(r.buffers).size, name).toBe(1);
      expect(r.buffers[0].byteLength, name).toBe(CHUNK);
      first ??= r.buffers[0];
      expect(r.buffers[0], name).toBe(first);
    }
  });

  it('an empty text never calls the sink', () => {
    const empty = sceneOf(new Float64Array(0));
    let calls = 0;
    svgPathData({ ...empty, elements: [] }, { output: () => calls++ });
    toSVG({ ...empty, elements: [] }, { bare: true, output: () => calls++ });
    expect(calls).toBe(0);
  });

  it('exportScene and exportFigure stream every format, tex included', () => {
    const figure = wideFigure(1);
    const scene = resolve(figure);
    for (const format of EXPORT_FORMATS) {
      const r = recorder();
      expect(exportFigure(figure, format, { output: r.sink, precision: 3 })).toBeUndefined();
      expectChunksOf(r.chunks, exportFigure(figure, format, { precision: 3 }), format);
      if (format === 'tex') {
        expect(r.chunks.length).toBeGreaterThan(1); // the TeX writer's string, cut into chunks
        continue;
      }
      const s = recorder();
      expect(exportScene(scene, format, { output: s.sink, precision: 3 })).toBeUndefined();
      expect(s.bytes().equals(r.bytes()), format).toBe(true);
    }
  });

  it('a sink that throws stops the writer, and its error reaches the caller unchanged', () => {
    const scene = sceneOf(curvePath(3e4).data);
    const want = toPostScript(scene);
    for (const [name, , streamed] of WRITERS) {
      for (const at of [1, 3]) {
        const error = new Error(`disk full at chunk ${at}`);
        let calls = 0;
        const sink: Sink = () => {
          if (++calls === at) throw error;
        };
        let caught: unknown;
        try {
          streamed(scene, {}, sink);
        } catch (e) {
          caught = e;
        }
        expect(caught, name).toBe(error);
        expect(calls, name).toBe(at); // nothing more was written after the throw
      }
    }
    // and the next call is whole (the buffer given up with the error is not shared)
    const r = recorder();
    toPostScript(scene, { output: r.sink });
    expectChunksOf(r.chunks, want, 'after the errors');
  });

  it('a sink may call a writer itself: each call streams through a buffer of its own', () => {
    const outer = sceneOf(curvePath(2e4).data);
    const inner = resolve(EXAMPLES.labels);
    const a = recorder();
    const b = recorder();
    toSVG(outer, {
      output: (chunk) => {
        a.sink(chunk);
        toTikZ(inner, { output: b.sink });
      },
    });
    expectChunksOf(a.chunks, toSVG(outer), 'outer');
    const tikz = toTikZ(inner);
    expect(b.bytes().equals(Buffer.from(tikz.repeat(a.chunks.length), 'utf8'))).toBe(true);
  });

  it('another output is a TypeError naming the writer and the value; a stream object is told what to give', () => {
    const scene = resolve(EXAMPLES.square);
    const bad = (output: unknown) => ({ output }) as { output: 'bytes' };
    const stream = { write: (chunk: Uint8Array) => chunk.length > 0 };
    expect(() => toSVG(scene, bad(stream))).toThrow(TypeError);
    expect(() => toSVG(scene, bad(stream))).toThrow(
      /^toSVG: options\.output must be 'string', 'bytes' or a function \(chunk: Uint8Array\) => void, got an object with a write method \(a stream\? give \(chunk\) => stream\.write\(chunk\.slice\(\)\)\)$/,
    );
    expect(() => toEPS(scene, bad({}))).toThrow(/^toEPS: options\.output must be .*got \[object Object\]$/);
    expect(() => exportScene(scene, 'tikz', bad(Symbol.iterator))).toThrow(/^toTikZ: options\.output .*Symbol/);
    expect(() => exportFigure(EXAMPLES.square, 'tex', bad(stream))).toThrow(/^exportFigure: options\.output .*write/);
    let calls = 0;
    expect(() => toPostScript(scene, { output: () => calls++, precision: 99 })).toThrow(RangeError);
    expect(calls).toBe(0); // options are checked before the first byte
  });
});
