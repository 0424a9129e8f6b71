/**
 * EPS labels from the label layout: the same glyph positions and rules as the SVG, drawn with
 * the standard PostScript fonts (Times-Roman, -Italic, -Bold, Courier, Helvetica for sans serif, and Symbol for Greek
 * and the math symbols; an oblique Times for slanted text and Symbol's Greek for math italic),
 * each glyph centred in the advance the layout gave it.
 * @internal
 */
import { plainLetter } from '../figure/label-layout/faces.js';
import { builtinMetrics } from '../figure/label-layout/metrics.js';
import { labelFrame } from '../figure/label-layout/geometry.js';
import { labelLayoutOf } from '../figure/label-layout/scene-labels.js';
import type { PlacedGlyph } from '../figure/label-layout/layout.js';
import type { Scene, SceneLabel } from '../figure/scene.js';
import type { TextBuffer } from '../figure/text-buffer.js';
import { formatNumber } from '../figure/number.js';
import { styleFormat } from './options.js';
import { SYMBOL_CODES } from './postscript-labels.js';

/** Writes the fonts, the glyph procedure and each label (nothing without labels). */
export function writeEpsLabels(scene: Scene, b: TextBuffer): void {
  const labels = scene.elements.filter((e): e is SceneLabel => e.type === 'label');
  if (labels.length === 0) return;
  const f = styleFormat(b.precision);
  b.ascii('% labels: the label layout drawn in the standard fonts\n');
  b.ascii('20 dict begin\n');
  for (const [name, font] of [
    ['R', 'Times-Roman'],
    ['I', 'Times-Italic'],
    ['B', 'Times-Bold'],
    ['T', 'Courier'],
    ['H', 'Helvetica'],
  ]) {
    b.ascii(`/${font} findfont dup length dict begin { 1 index /FID ne { def } { pop pop } ifelse } forall\n`);
    b.ascii(`/Encoding ISOLatin1Encoding def currentdict end /pl-${name} exch definefont pop\n`);
  }
  b.ascii('/Symbol findfont dup length dict begin { 1 index /FID ne { def } { pop pop } ifelse } forall\n');
  b.ascii('currentdict end /pl-S exch definefont pop\n');
  // x y advance sx sy slant size /font (string) pg: the string centred in its advance
  b.ascii(
    '/pg { /pl-s exch def findfont /pl-f exch def /pl-z exch def /pl-k exch def /pl-sy exch def /pl-sx exch def\n',
  );
  b.ascii(
    '  /pl-w exch def gsave translate pl-f [pl-z pl-sx mul 0 pl-z pl-k mul pl-z pl-sy mul 0 0] makefont setfont\n',
  );
  b.ascii('  pl-w pl-s stringwidth pop sub 2 div 0 moveto pl-s show grestore } def\n');
  // ... ink-box pf: a math glyph's ink fitted to the layout's ink box (the substitute fonts'
  // shapes differ: Symbol's operators and radical stand on the baseline where Computer Modern's hang)
  b.ascii('/pf { /pl-s exch def findfont /pl-f exch def /pl-t exch def /pl-r exch def /pl-b exch def /pl-l exch def\n');
  b.ascii(
    '  /pl-z exch def /pl-k exch def pop pop pop gsave translate pl-f [pl-z 0 pl-z pl-k mul pl-z 0 0] makefont setfont\n',
  );
  b.ascii('  newpath 0 0 moveto pl-s false charpath flattenpath pathbbox\n');
  b.ascii('  /pl-y2 exch def /pl-x2 exch def /pl-y1 exch def /pl-x1 exch def newpath pl-l pl-b translate\n');
  b.ascii(
    '  pl-r pl-l sub pl-x2 pl-x1 sub div pl-t pl-b sub pl-y2 pl-y1 sub div scale pl-x1 neg pl-y1 neg translate\n',
  );
  b.ascii('  0 0 moveto pl-s show grestore } def\n');
  for (const l of labels) {
    const layout = labelLayoutOf(l);
    const { k, dx, dy } = labelFrame(l, layout, scene.unitBp);
    b.ascii('gsave ').pair(l.x, l.y).ascii(' translate ');
    if (l.rotate !== 0) b.num(-l.rotate).ascii(' rotate '); // PostScript turns counter-clockwise
    b.ascii(formatNumber(k, 10)).ascii(' dup scale ').ascii(f(dx)).char(32).ascii(f(dy)).ascii(' translate\n');
    for (const g of layout.glyphs) {
      const [font, code, slant] = psGlyph(g);
      const sx = g.sx ?? 1,
        sy = g.sy ?? 1;
      b.ascii([g.x, g.y, g.width, sx, sy, slant, g.size].map(f).join(' '));
      const ink = g.face === 'math' ? builtinMetrics.glyph('math', g.ch, g.size) : null;
      if (ink && ink.right > ink.left && ink.top > ink.bottom) {
        const box = [ink.left * g.size * sx, ink.bottom * g.size * sy, ink.right * g.size * sx, ink.top * g.size * sy];
        b.char(32).ascii(box.map(f).join(' ')).ascii(` /pl-${font} (${code}) pf\n`);
      } else b.ascii(` /pl-${font} (${code}) pg\n`);
    }
    for (const r of layout.rules) b.ascii([r.x, r.y, r.width, r.height].map(f).join(' ')).ascii(' rectfill\n');
    b.ascii('grestore\n');
  }
  b.ascii('end\n');
}

const FACE_FONTS: Record<string, [string, number]> = {
  rm: ['R', 0],
  it: ['I', 0],
  bf: ['B', 0],
  sl: ['R', 0.167],
  tt: ['T', 0],
  sc: ['R', 0],
  sf: ['H', 0],
};

/** The math accents as the standard fonts have them. */
const ACCENTS: Record<string, [string, string, number]> = {
  ˆ: ['R', '^', 0],
  '˜': ['R', '~', 0],
  '¯': ['R', escape(0xaf), 0],
  '´': ['R', escape(0xb4), 0],
  '¨': ['R', escape(0xa8), 0],
  '`': ['R', '`', 0],
  '˙': ['R', '.', 0],
  '˚': ['R', escape(0xb0), 0],
  '\u20d7': ['S', escape(0o256), 0],
};

/** The PostScript font, string bytes and slant of a glyph. */
function psGlyph(g: PlacedGlyph): [string, string, number] {
  const c = g.ch.codePointAt(0)!;
  if (g.face !== 'math') {
    const [font, slant] = FACE_FONTS[g.face];
    return [font, bytes(g.ch), slant];
  }
  // math italic letters and Greek (Unicode's mathematical italic) back to their plain letters
  const plain = plainLetter(g.ch);
  if (plain !== null && c < 0x1d6fc) return ['I', bytes(plain), 0];
  if (plain !== null) {
    const code = SYMBOL_CODES[plain];
    if (code !== undefined) return ['S', escape(code), 0.2];
  }
  if (g.ch === '−') return ['S', escape(0x2d), 0];
  const accent = ACCENTS[g.ch];
  if (accent !== undefined) return accent;
  const sym = SYMBOL_CODES[g.ch];
  if (sym !== undefined) return ['S', escape(sym), 0];
  return ['R', bytes(g.ch), 0];
}

/** A string's bytes in ISO Latin-1 (what Latin-1 lacks: its plain letters, or '?'). */
function bytes(s: string): string {
  let out = '';
  for (const ch of s.normalize('NFKD')) {
    const c = ch.codePointAt(0)!;
    if (c >= 0x300 && c < 0x370) continue;
    out += escape((c >= 32 && c < 127) || (c >= 160 && c < 256) ? c : 63);
  }
  return out || '?';
}

function escape(c: number): string {
  if (c === 40 || c === 41 || c === 92) return '\\' + String.fromCharCode(c);
  if (c >= 32 && c < 127) return String.fromCharCode(c);
  return '\\' + c.toString(8).padStart(3, '0');
}
