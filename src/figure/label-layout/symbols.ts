/**
 * The label language's tables: the symbols by name (symbol-names.ts, given on from here), the
 * characters typed in math mode, negated relations, accents, ligatures and the math alphabets.
 */
import { Bin, Close, Open, Ord, Punct, Rel, type MathSymbol } from './symbol-names.js';

export {
  Ord,
  Op,
  Bin,
  Rel,
  Open,
  Close,
  Punct,
  Inner,
  MATH_SYMBOLS,
  BIG_OPERATORS,
  OPERATOR_NAMES,
  TEXT_SYMBOLS,
} from './symbol-names.js';
export type { MathClass, MathSymbol } from './symbol-names.js';

/** Characters typed in math mode: class and glyph (letters and digits are handled apart). */
export const MATH_CHARS: Readonly<Record<string, MathSymbol>> = {
  '+': [Bin, '+'],
  '-': [Bin, '−'],
  '*': [Bin, '∗'],
  '=': [Rel, '='],
  '<': [Rel, '<'],
  '>': [Rel, '>'],
  ':': [Rel, ':'],
  '(': [Open, '('],
  '[': [Open, '['],
  ')': [Close, ')'],
  ']': [Close, ']'],
  '!': [Close, '!'],
  '?': [Close, '?'],
  ',': [Punct, ','],
  ';': [Punct, ';'],
  '.': [Ord, '.'],
  '/': [Ord, '/'],
  '|': [Ord, '|'],
  '@': [Ord, '@'],
  '"': [Ord, '"'],
};

/** A relation negated by `\not`, as its own character where Unicode has one. */
export const NEGATED: Readonly<Record<string, string>> = {
  '=': '≠',
  '∈': '∉',
  '≤': '≰',
  '≥': '≱',
  '<': '≮',
  '>': '≯',
  '⊂': '⊄',
  '⊃': '⊅',
  '≡': '≢',
  '∼': '≁',
  '≈': '≉',
  '≃': '≄',
  '≅': '≇',
  '⊆': '⊈',
  '⊇': '⊉',
};

/** Math accents: the accent character of the math face. */
export const MATH_ACCENTS: Readonly<Record<string, string>> = {
  hat: 'ˆ',
  widehat: 'ˆ',
  check: 'ˇ',
  breve: '˘',
  acute: '´',
  grave: '`',
  bar: '¯',
  tilde: '˜',
  widetilde: '˜',
  dot: '˙',
  ddot: '¨',
  vec: '\u20d7',
  mathring: '˚',
};

/** Accents of text mode (`\'e`, `\c c`): the combining mark that composes with the letter. */
export const TEXT_ACCENTS: Readonly<Record<string, string>> = {
  "'": '\u0301',
  '`': '\u0300',
  '^': '\u0302',
  '"': '\u0308',
  '~': '\u0303',
  '=': '\u0304',
  '.': '\u0307',
  c: '\u0327',
  v: '\u030c',
  u: '\u0306',
  H: '\u030b',
  r: '\u030a',
};

/** TeX's ligatures of the text faces (not the typewriter's), longest first. */
export const LIGATURES: readonly (readonly [string, string])[] = [
  ['ffi', 'ﬃ'],
  ['ffl', 'ﬄ'],
  ['---', '—'],
  ['ff', 'ﬀ'],
  ['fi', 'ﬁ'],
  ['fl', 'ﬂ'],
  ['--', '–'],
  ['``', '“'],
  ["''", '”'],
  ['!`', '¡'],
  ['?`', '¿'],
  ['`', '‘'],
  ["'", '’'],
];

const HOLES = {
  cal: { B: 'ℬ', E: 'ℰ', F: 'ℱ', H: 'ℋ', I: 'ℐ', L: 'ℒ', M: 'ℳ', R: 'ℛ' } as Record<string, string>,
  bb: { C: 'ℂ', H: 'ℍ', N: 'ℕ', P: 'ℙ', Q: 'ℚ', R: 'ℝ', Z: 'ℤ' } as Record<string, string>,
};

function cp(c: number): string {
  return String.fromCodePoint(c);
}

/** The letter `ch` (A-Z, a-z) in a math alphabet, computed. */
function letterIn(ch: string, alphabet: 'it' | 'cal' | 'bb'): string {
  const c = ch.charCodeAt(0);
  const upper = c < 97;
  const k = upper ? c - 65 : c - 97;
  if (alphabet === 'it') {
    if (ch === 'h') return 'ℎ';
    return cp((upper ? 0x1d434 : 0x1d44e) + k);
  }
  if (!upper) return alphabet === 'cal' ? cp(0x1d44e + k) : ch;
  return HOLES[alphabet][ch] ?? cp((alphabet === 'cal' ? 0x1d49c : 0x1d538) + k);
}

/** The letters A-Z, a-z of each math alphabet, by character code. */
const LETTERS = { it: [] as string[], cal: [] as string[], bb: [] as string[] };
for (const alphabet of ['it', 'cal', 'bb'] as const)
  for (let c = 65; c <= 122; c++)
    if (c <= 90 || c >= 97) LETTERS[alphabet][c] = letterIn(String.fromCharCode(c), alphabet);

/** The letter `ch` (A-Z, a-z) in a math alphabet: italic (default), calligraphic or blackboard bold. */
export function mathLetter(ch: string, alphabet: 'it' | 'cal' | 'bb'): string {
  return LETTERS[alphabet][ch.charCodeAt(0)];
}
