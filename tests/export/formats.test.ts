import { describe, expect, it } from 'vitest';
import { EXPORT_FORMATS, FORMAT_EXTENSIONS, FORMATS, isExportFormat } from '../../src/export/formats.js';
import { exportFigure } from '../../src/export/index.js';
import { EXAMPLES } from './examples.js';

describe('the formats table', () => {
  it('names every format exportFigure writes, each with a label, an extension and a MIME type', () => {
    expect([...EXPORT_FORMATS].sort()).toEqual(['eps', 'ps', 'svg', 'tex', 'tikz']);
    for (const f of EXPORT_FORMATS) {
      expect(FORMATS[f].label.length, f).toBeGreaterThan(0);
      expect(FORMATS[f].extension, f).toMatch(/^\.[a-z]+$/);
      expect(FORMATS[f].mime, f).toMatch(/^[a-z]+\/[a-z0-9.+-]+$/);
      expect(FORMAT_EXTENSIONS[f]).toBe(FORMATS[f].extension);
      expect(exportFigure(EXAMPLES.square, f).length).toBeGreaterThan(50);
    }
    expect(FORMATS.tikz.extension).toBe('.tikz');
  });

  it('tells format names from anything else', () => {
    expect(isExportFormat('svg')).toBe(true);
    for (const bad of ['SVG', 'pdf', 'toString', '', null, 3]) expect(isExportFormat(bad)).toBe(false);
    expect(() => exportFigure(EXAMPLES.square, 'toString' as never)).toThrow(RangeError);
  });
});
