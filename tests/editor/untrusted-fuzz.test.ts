/**
 * Seeded fuzzers of what arrives from outside the page: share links of random and hostile bytes
 * (random base64url, random deflate, mutated compressed bytes, mutated and truncated JSON) and
 * hostile autosave JSON. Each input is answered, within a time bound, by a figure, by null (not
 * a share link) or by a LinkError with its reason; a save loads with only settings the UI allows.
 */
import { mutateText } from './hostile-links.js';
import { beforeAll, describe, it, expect } from 'vitest';
import { deflateRawSync } from 'node:zlib';
import { decodeShare, deserialize, LinkError, serialize } from '../../src/editor/persist.js';
import { checkSetting, SETTING_NAMES } from '../../src/editor/settings.js';
import { figureFromJSON } from '../../src/figure/json.js';
import { sineExample } from '../../src/editor/example.js';
import { Editor } from '../../src/editor/editor.js';
import { loadBackends } from '../../src/editor/io.js';

// the fuzzed saves export every format, and the editor's back ends load lazily
beforeAll(() => loadBackends());
import { mulberry32 } from '../seeded-random.js';

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const b64 = (b: Uint8Array) => Buffer.from(b).toString('base64url');

/** What decodeShare answers: 'null', 'figure' or the LinkError message; anything else fails. */
async function answer(hash: string): Promise<{ kind: 'null' | 'figure' | 'error'; message?: string; ms: number }> {
  const t0 = performance.now();
  try {
    const f = await decodeShare(hash);
    return { kind: f ? 'figure' : 'null', ms: performance.now() - t0 };
  } catch (e) {
    if (!(e instanceof LinkError))
      throw new Error(`not a LinkError for ${hash.slice(0, 60)}: ${String(e)}`, { cause: e });
    expect(e.message.length).toBeGreaterThan(10);
    return { kind: 'error', message: e.message, ms: performance.now() - t0 };
  }
}

describe('share links of random and hostile bytes (seeded fuzz)', () => {
  const json = JSON.stringify(sineExample());

  it('random base64url text, random deflate output and random bytes in both forms: always a clear answer', async () => {
    const rnd = mulberry32(7);
    const bytes = (n: number) => Uint8Array.from({ length: n }, () => Math.floor(rnd() * 256));
    let slowest = 0;
    for (let k = 0; k < 300; k++) {
      const r = rnd();
      let hash: string;
      if (r < 0.3)
        hash = `#z=${Array.from({ length: Math.floor(rnd() * 400) }, () => B64[Math.floor(rnd() * 64)]).join('')}`;
      else if (r < 0.5) hash = `#j=${b64(bytes(Math.floor(rnd() * 300)))}`;
      else if (r < 0.7) hash = `#z=${b64(deflateRawSync(bytes(Math.floor(rnd() * 2000))))}`;
      else if (r < 0.85)
        hash = `${rnd() < 0.5 ? '#' : ''}${'zjx'[Math.floor(rnd() * 3)]}=${String.fromCharCode(...bytes(20).map((b) => 32 + (b % 95)))}`;
      else hash = `#z=${b64(bytes(Math.floor(rnd() * 500)))}`;
      const a = await answer(hash);
      slowest = Math.max(slowest, a.ms);
      expect(a.kind, hash.slice(0, 40)).not.toBe('figure');
    }
    expect(slowest).toBeLessThan(1000);
  });

  it('mutated compressed bytes of a valid link: a figure only when the inflated JSON is a valid one', async () => {
    const rnd = mulberry32(8);
    const z = deflateRawSync(json);
    for (let k = 0; k < 300; k++) {
      const m = Uint8Array.from(z);
      for (let j = 1 + Math.floor(rnd() * 3); j > 0; j--) m[Math.floor(rnd() * m.length)] = Math.floor(rnd() * 256);
      const cut = rnd() < 0.2 ? m.subarray(0, Math.floor(rnd() * m.length)) : m;
      const a = await answer(`#z=${b64(cut)}`);
      if (a.kind === 'figure') {
        // then it inflates, and reads back, as a valid figure
        const f = await decodeShare(`#z=${b64(cut)}`);
        expect(() => figureFromJSON(JSON.stringify(f))).not.toThrow();
      }
    }
  });

  it('mutated JSON: decodeShare agrees with JSON.parse and figureFromJSON on every text', async () => {
    const rnd = mulberry32(9);
    const alphabet = '{}[],:"\\ 0123456789.eE+-truefalsn\u0000\u001f\u00e9\ud800';
    for (let k = 0; k < 400; k++) {
      const t = mutateText(json, rnd, alphabet);
      let want: 'figure' | 'error';
      try {
        figureFromJSON(new TextDecoder().decode(new TextEncoder().encode(t)));
        want = 'figure';
      } catch {
        want = 'error';
      }
      for (const form of ['z', 'j']) {
        const bytes = new TextEncoder().encode(t);
        const hash = form === 'z' ? `#z=${b64(deflateRawSync(bytes))}` : `#j=${b64(bytes)}`;
        expect((await answer(hash)).kind, t).toBe(want);
      }
    }
  });
});

describe('hostile autosave JSON (seeded fuzz)', () => {
  it('a save loads with each setting the UI allows, or its default; a damaged figure is refused with its reason', () => {
    const rnd = mulberry32(10);
    const figure = JSON.parse(serialize({ figure: sineExample() })).figure;
    const values: unknown[] = [
      -1,
      0,
      1e-300,
      1e300,
      NaN,
      3,
      3.5,
      11,
      '5',
      '9999',
      '',
      'yes',
      true,
      false,
      null,
      [],
      {},
      [5],
      { valueOf: 5 },
      '<img src=x onerror=alert(1)>',
      'svg',
      'tikz',
      'toString',
      '__proto__',
      0.5,
      20,
    ];
    const pick = () => values[Math.floor(rnd() * values.length)];
    for (let k = 0; k < 500; k++) {
      const entry: Record<string, unknown> = { figure };
      for (const name of SETTING_NAMES) if (rnd() < 0.8) entry[name] = pick();
      let text = JSON.stringify(entry);
      if (rnd() < 0.3)
        text = text.replace(
          /^\{/,
          `{"__proto__": {"precision": 2, "polluted": 1}, "constructor": {"prototype": {"polluted": 1}},`,
        );
      if (rnd() < 0.15) text = text.replace('"version":1', `"version":${pick() === 3 ? 2 : '"1"'}`);
      let s: ReturnType<typeof deserialize>;
      try {
        s = deserialize(text);
      } catch (e) {
        expect(e, text).toBeInstanceOf(Error);
        expect((e as Error).message).toMatch(/version|must be|not an object/);
        continue;
      }
      for (const name of SETTING_NAMES) {
        const v = s[name];
        if (v !== undefined) expect(checkSetting(name, v), `${name} ${String(v)}`).toBe(v);
      }
      expect(s.notes.length).toBe(SETTING_NAMES.filter((n) => n in entry && checkSetting(n, entry[n]) === null).length);
      // the editor takes what is left, and exports
      const ed = new Editor({ figure: s.figure });
      ed.set({
        exportFormat: s.exportFormat ?? 'tex',
        precision: s.precision ?? 5,
        grid: { ...ed.ui.grid, step: s.gridStep ?? ed.ui.grid.step, snap: s.snap ?? true },
      });
      if (ed.ui.exportFormat === 'tex' || ed.ui.exportFormat === 'svg')
        expect(ed.exportText().length).toBeGreaterThan(100);
      expect(ed.ui.grid.step).toBeGreaterThan(0);
    }
    expect(({} as { polluted?: number }).polluted).toBeUndefined();
  });
});
