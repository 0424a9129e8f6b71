import { describe, it, expect } from 'vitest';
import { decodeShare, deserialize, encodeShare, serialize } from '../../src/editor/persist.js';
import { sineExample } from '../../src/editor/example.js';

describe('autosave and share links', () => {
  it('a save reads back as the same figure and settings', () => {
    const f = sineExample();
    const s = deserialize(serialize({ figure: f, exportFormat: 'svg', precision: 3, gridStep: 0.5, snap: false }));
    expect(s.figure).toEqual(f);
    expect(s).toMatchObject({ exportFormat: 'svg', precision: 3, gridStep: 0.5, snap: false });
  });

  it('a damaged save throws (the page then falls back to the example)', () => {
    expect(() => deserialize('{"figure":{"version":1}}')).toThrow();
    expect(() => deserialize('not json')).toThrow();
  });

  it('a share link hash decodes to the same figure, and is URL-safe', async () => {
    const f = sineExample();
    const hash = await encodeShare(f);
    expect(hash).toMatch(/^#[zj]=[A-Za-z0-9_-]+$/);
    expect(await decodeShare(hash)).toEqual(f);
    expect(await decodeShare('#nothing')).toBeNull();
    await expect(decodeShare('#j=AAAA')).rejects.toThrow();
  });
});
