/**
 * PostScript text: strings and comments that no text can end early (the escaping every writer
 * uses), and the Symbol font's codes of Greek letters and math symbols (for the EPS labels of
 * eps-label-layout.ts).
 * @internal
 */

/** Greek letters and symbols as codes of the Symbol font (Adobe's Symbol encoding). */
const SYMBOL: Record<string, number> = {};
'ΑΒΧΔΕΦΓΗΙϑΚΛΜΝΟΠΘΡΣΤΥςΩΞΨΖ'.split('').forEach((c, i) => (SYMBOL[c] = 65 + i));
'αβχδεφγηιϕκλμνοπθρστυϖωξψζ'.split('').forEach((c, i) => (SYMBOL[c] = 97 + i));
Object.assign(SYMBOL, {
  ϵ: 101,
  φ: 102,
  ϱ: 114,
  '∞': 0o245,
  '≤': 0o243,
  '≥': 0o263,
  '±': 0o261,
  '×': 0o264,
  '→': 0o256,
  '←': 0o254,
  '↔': 0o253,
  '⇒': 0o336,
  '⇐': 0o334,
  '≠': 0o271,
  '≈': 0o273,
  '≡': 0o272,
  '∂': 0o266,
  '∇': 0o321,
  '∑': 0o345,
  '∏': 0o325,
  '∫': 0o362,
  '√': 0o326,
  '∈': 0o316,
  '∉': 0o317,
  '⊂': 0o314,
  '⊃': 0o311,
  '⊆': 0o315,
  '∪': 0o310,
  '∩': 0o307,
  '∅': 0o306,
  '∀': 0o42,
  '∃': 0o44,
  '¬': 0o330,
  '∧': 0o331,
  '∨': 0o332,
  '∘': 0o260,
  '•': 0o267,
  '′': 0o242,
  '…': 0o274,
  '⋯': 0o274,
  '∼': 0o176,
  '⟨': 0o341,
  '⟩': 0o361,
  '·': 0o327,
  '÷': 0o270,
  '∓': 0o261,
});
/** @internal Adobe's Symbol encoding of the Greek letters and math symbols, for the label layout's EPS. */
export const SYMBOL_CODES: Readonly<Record<string, number>> = SYMBOL;

/** One byte of a PostScript string literal. */
function escapeByte(c: number): string {
  if (c === 40 || c === 41 || c === 92) return '\\' + String.fromCharCode(c);
  if (c >= 32 && c < 127) return String.fromCharCode(c);
  return '\\' + c.toString(8).padStart(3, '0');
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
    out += escapeByte((c >= 32 && c < 127) || (c >= 160 && c < 256) ? c : 63);
  }
  return out + ')';
}

/**
 * Text for a PostScript comment, which ends at a line feed, a carriage return or a form feed:
 * every control character (and DEL) becomes a space, so nothing after it can run as code.
 *
 * @example psComment('a\f(/tmp/x) (w) file') === 'a (/tmp/x) (w) file'
 */
export function psComment(s: string): string {
  // eslint-disable-next-line no-control-regex
  return s.replace(/[\u0000-\u001f\u007f]+/g, ' ');
}
