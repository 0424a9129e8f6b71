/**
 * EPS labels: the TeX of each label shown as plain text in Times-Roman (re-encoded to
 * ISO Latin-1), placed at its anchor and turned by its rotation. An approximation of the TeX.
 * @internal
 */
import type { Scene } from '../figure/scene.js';
import type { TextBuffer } from './buffer.js';
import { anchorFraction, labelBaselineShift, labelFontSize } from './options.js';

/** Writes the font set-up and one `show` per label (nothing when there are no labels). */
export function writeEpsLabels(scene: Scene, b: TextBuffer): void {
  const labels = scene.elements.filter((e) => e.type === 'label');
  if (labels.length === 0) return;
  const fs = labelFontSize(scene);
  b.ascii('% labels: plain-text renderings of the TeX, in Times-Roman\n');
  b.ascii('/Times-Roman findfont dup length dict begin\n');
  b.ascii('{ 1 index /FID ne { def } { pop pop } ifelse } forall\n');
  b.ascii('/Encoding ISOLatin1Encoding def currentdict end\n');
  b.ascii('/Times-Roman-Latin1 exch definefont ').num(fs).ascii(' scalefont setfont\n');
  b.ascii('0 setgray\n');
  for (const l of labels) {
    b.ascii('gsave ').pair(l.x, l.y).ascii(' translate ');
    if (l.rotate !== 0) b.num(-l.rotate).ascii(' rotate '); // PostScript turns counter-clockwise
    b.ascii(psString(l.text)).ascii(' dup stringwidth pop ');
    b.num(-anchorFraction(l.anchor)).ascii(' mul ').num(labelBaselineShift(l, fs)).ascii(' moveto show grestore\n');
  }
}

/**
 * A PostScript string literal: `(`, `)` and `\` escaped, characters outside printable ASCII
 * as octal escapes of their Latin-1 code, and `?` for what Latin-1 cannot hold.
 *
 * @example psString('a(b)') === '(a\\(b\\))'
 */
export function psString(s: string): string {
  let out = '(';
  for (const ch of s) {
    const c = ch.codePointAt(0)!;
    if (ch === '(' || ch === ')' || ch === '\\') out += '\\' + ch;
    else if (c >= 32 && c < 127) out += ch;
    else if (c >= 160 && c < 256) out += '\\' + c.toString(8).padStart(3, '0');
    else out += '?';
  }
  return out + ')';
}
