import { describe, it, expect } from 'vitest';
import { decodeShare, deserialize, encodeShare, LinkError, serialize } from '../../src/editor/persist.js';
import { checkSetting, settingRule } from '../../src/editor/settings.js';
import { sineExample } from '../../src/editor/example.js';
import { Editor } from '../../src/editor/editor.js';
import { bombLink, linkOf, pointsJson, pointsLink } from './hostile-links.js';

describe('autosave', () => {
  it('a save reads back as the same figure and settings', () => {
    const f = sineExample();
    const s = deserialize(serialize({ figure: f, exportFormat: 'svg', precision: 3, gridStep: 0.5, snap: false }));
    expect(s.figure).toEqual(f);
    expect(s).toMatchObject({ exportFormat: 'svg', precision: 3, gridStep: 0.5, snap: false, notes: [] });
  });

  it('a damaged save throws (the page then falls back to the example)', () => {
    expect(() => deserialize('{"figure":{"version":1}}')).toThrow();
    expect(() => deserialize('not json')).toThrow();
    expect(() => deserialize('[]')).toThrow(/not an object/);
  });

  it('a hostile save loads: every bad setting falls back to its default, with a note, and nothing is polluted', () => {
    const figure = JSON.parse(serialize({ figure: sineExample() })).figure;
    const text = `{"figure": ${JSON.stringify(figure)}, "gridStep": -1, "precision": "9999", "snap": "yes",
      "exportFormat": "<img src=x onerror=alert(1)>", "__proto__": {"precision": 2, "polluted": true},
      "constructor": {"prototype": {"polluted": true}}}`;
    const s = deserialize(text);
    expect(s.figure).toEqual(sineExample());
    for (const k of ['gridStep', 'precision', 'snap', 'exportFormat'] as const) expect(s[k], k).toBeUndefined();
    expect(s.notes).toEqual([
      'the saved exportFormat ("<img src=x onerror=alert(1)>") is not one of tex, ps, eps, svg, tikz; using the default',
      'the saved precision ("9999") is not a whole number of digits from 0 to 10; using the default',
      'the saved gridStep (-1) is not a step from 0.0001 to 1000000 picture units; using the default',
      'the saved snap ("yes") is not true or false; using the default',
    ]);
    expect(({} as { polluted?: boolean }).polluted).toBeUndefined();
    // the editor takes the settings that are left as they are, its defaults for the rest
    const ed = new Editor({ figure: s.figure });
    ed.set({ precision: s.precision ?? 5, exportFormat: s.exportFormat ?? 'tex' });
    expect(ed.exportText()).toMatch(/\\spline\{/);
    // a figure beyond the limits in a save is refused, naming the limit
    const big = `{"figure": ${pointsJson(250_000).toString()}}`;
    expect(() => deserialize(big)).toThrow('the figure has 250,001 points; the editor opens at most 200,000');
  });

  it('the UI and a save share one rule per setting', () => {
    expect(checkSetting('precision', '3')).toBe(3);
    expect(checkSetting('precision', 3.5)).toBeNull();
    expect(checkSetting('precision', '')).toBeNull();
    expect(checkSetting('gridStep', 0)).toBeNull();
    expect(checkSetting('gridStep', 0.25)).toBe(0.25);
    expect(checkSetting('gridStep', Infinity)).toBeNull();
    expect(checkSetting('snap', false)).toBe(false);
    expect(checkSetting('exportFormat', 'toString')).toBeNull();
    expect(settingRule('snap')).toBe('true or false');
    // the actions the panel and inspector dispatch refuse what a save may not hold
    const ed = new Editor();
    for (const [name, bad] of [
      ['gridStep', -1],
      ['precision', '9999'],
      ['format', '<b>'],
    ] as const) {
      const before = JSON.stringify([ed.ui.grid, ed.ui.precision, ed.ui.exportFormat]);
      // (typed actions take a number or a format; a value from outside may still be anything)
      ed.dispatch(name, bad as never);
      expect(JSON.stringify([ed.ui.grid, ed.ui.precision, ed.ui.exportFormat]), name).toBe(before);
    }
  });
});

describe('share links', () => {
  it('a share link hash decodes to the same figure, and is URL-safe', async () => {
    const f = sineExample();
    const hash = await encodeShare(f);
    expect(hash).toMatch(/^#[zj]=[A-Za-z0-9_-]+$/);
    expect(await decodeShare(hash)).toEqual(f);
    expect(await decodeShare('#nothing')).toBeNull();
    expect(await decodeShare('')).toBeNull();
    await expect(decodeShare('#j=AAAA')).rejects.toThrow(LinkError);
  });

  it('damaged and hostile links are refused with a LinkError saying why', async () => {
    const good = await encodeShare(sineExample());
    const cases: [string, RegExp][] = [
      [good.slice(0, -12), /the link is damaged \(its compressed data does not inflate/],
      ['#z=ab!c', /holds characters a share link does not use/],
      ['#z=abcde', /a character too many or too few/],
      [linkOf('{"version": 1, "items": ['), /not valid JSON \(the JSON ends early/],
      [linkOf('[1, 2]'), /not valid: figureFromJSON|must be an object/],
      [linkOf('{"version": 99}'), /format version 99, newer than this pspictures reads/],
      [
        linkOf(JSON.stringify({ ...sineExample(), items: [{ type: 'label', text: '\f(/tmp/x) (w) file' }] })),
        /form feed/,
      ],
      [pointsLink(1e6), /^the figure has more than 200,000 points; the editor opens at most 200,000$/],
      [bombLink(40), /^the figure is larger than 32 MiB once unpacked/],
      [linkOf(`{"items": [${'{},'.repeat(10_001)}{}]}`), /more than 10,000 items/],
    ];
    for (const [hash, want] of cases) {
      const e = await decodeShare(hash).catch((x: unknown) => x);
      expect(e, hash.slice(0, 40)).toBeInstanceOf(LinkError);
      expect((e as Error).message, hash.slice(0, 40)).toMatch(want);
    }
  });

  it('reports progress, and a cancel stops the reading with an AbortError', async () => {
    const hash = pointsLink(150_000);
    const seen: [number, number][] = [];
    const f = await decodeShare(hash, { onProgress: (x, read) => seen.push([x, read]) });
    expect(f!.items[0].type).toBe('polyline');
    expect(seen.length).toBeGreaterThan(1);
    // a deflated link's unpacked size is known at its end: no fraction until then, the bytes read grow
    expect(seen[seen.length - 1]).toEqual([1, pointsJson(149_999).length]);
    for (let i = 0; i < seen.length - 1; i++) expect(seen[i][0]).toBeNaN();
    for (let i = 1; i < seen.length; i++) expect(seen[i][1]).toBeGreaterThan(seen[i - 1][1]);
    // a plain link's fraction is that of the text read
    const plain: number[] = [];
    await decodeShare(`#j=${pointsJson(149_999).toString('base64url')}`, { onProgress: (x) => plain.push(x) });
    expect(plain.length).toBeGreaterThan(1);
    expect(plain[0]).toBeGreaterThan(0);
    expect(plain[0]).toBeLessThan(1);
    for (let i = 1; i < plain.length; i++) expect(plain[i]).toBeGreaterThanOrEqual(plain[i - 1]);
    expect(plain[plain.length - 1]).toBe(1);
    const ac = new AbortController();
    const e = await decodeShare(hash, { signal: ac.signal, onProgress: () => ac.abort() }).catch((x: unknown) => x);
    expect(e).toBeInstanceOf(DOMException);
    expect((e as DOMException).name).toBe('AbortError');
  });
});
