/**
 * Readable plain text from the TeX of a label, for the SVG export and the editor's display:
 * math shifts dropped, Greek letters and common symbols as Unicode, `x^2` as x², spacing and
 * font commands dropped, escapes as their characters. A rendering for eyes, not a TeX engine.
 * The names of the symbols are the label layout's (label-layout/symbol-names.ts).
 */
import { BIG_OPERATORS, MATH_SYMBOLS, OPERATOR_NAMES, TEXT_SYMBOLS } from './label-layout/symbol-names.js';

/** What plain text shows for the commands that are not symbols: spaces, the logos, the radical. */
const PLAIN_WORDS: Readonly<Record<string, string>> = {
  quad: ' ',
  qquad: '  ',
  enspace: ' ',
  thinspace: ' ',
  space: ' ',
  TeX: 'TeX',
  LaTeX: 'LaTeX',
  sqrt: '√',
};

/**
 * The plain form of a math face's character: its italic Greek as the ordinary Greek letters
 * (U+1D6FC-U+1D714 are α-ω in the order of U+03B1-U+03C9, then the variant forms), and the
 * lunate epsilon, the phi symbol, the dotless i and j and the two dots as the forms running text
 * uses.
 */
function plainChar(ch: string): string {
  const c = ch.codePointAt(0)!;
  if (c >= 0x1d6fc && c <= 0x1d714) return String.fromCharCode(0x3b1 + c - 0x1d6fc);
  return PLAIN_FORMS[ch] ?? ch;
}
const PLAIN_FORMS: Readonly<Record<string, string>> = {
  [String.fromCodePoint(0x1d716)]: 'ε',
  [String.fromCodePoint(0x1d717)]: 'ϑ',
  [String.fromCodePoint(0x1d719)]: 'φ',
  [String.fromCodePoint(0x1d71a)]: 'ϱ',
  [String.fromCodePoint(0x1d71b)]: 'ϖ',
  [String.fromCodePoint(0x1d6a4)]: 'ı',
  [String.fromCodePoint(0x1d6a5)]: 'ȷ',
  '⋅': '·',
  '∙': '•',
};

const own = (table: object, name: string) => Object.prototype.hasOwnProperty.call(table, name);

/**
 * The text of control word `name` (the label layout's table: symbol-names.ts), or undefined for a
 * command that leaves nothing (font, size, spacing and box commands, unknown ones).
 */
function symbolText(name: string): string | undefined {
  if (own(PLAIN_WORDS, name)) return PLAIN_WORDS[name];
  if (own(TEXT_SYMBOLS, name)) return TEXT_SYMBOLS[name];
  if (own(MATH_SYMBOLS, name)) return plainChar(MATH_SYMBOLS[name][1]);
  if (own(BIG_OPERATORS, name)) return BIG_OPERATORS[name][0];
  if (own(OPERATOR_NAMES, name)) return name;
  return undefined;
}

/**
 * Commands dropped with nothing in their place (their argument, if any, is kept); unknown
 * commands are dropped the same way. Listed for the reader of this file.
 */
export const DROPPED_COMMANDS: ReadonlySet<string> = new Set([
  'sl',
  'it',
  'bf',
  'rm',
  'tt',
  'sf',
  'sc',
  'em',
  'cal',
  'mit',
  'tiny',
  'scriptsize',
  'footnotesize',
  'small',
  'normalsize',
  'large',
  'Large',
  'LARGE',
  'huge',
  'Huge',
  'hss',
  'hfil',
  'hfill',
  'hfilneg',
  'relax',
  'displaystyle',
  'textstyle',
  'scriptstyle',
  'strut',
  'null',
  'left',
  'right',
  'big',
  'Big',
  'bigg',
  'Bigg',
  'mathrm',
  'mathit',
  'mathbf',
  'mathsf',
  'mathtt',
  'mathcal',
  'mathbb',
  'textrm',
  'textit',
  'textbf',
  'textsl',
  'textsf',
  'texttt',
  'emph',
  'mbox',
  'hbox',
  'text',
  'operatorname',
  'raise',
  'lower',
  'kern',
  'hskip',
  'vskip',
  'vphantom',
  'phantom',
  'hphantom',
  'smash',
  'noindent',
  'ignorespaces',
]);

const SUP: Record<string, string> = {
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
  '+': '⁺',
  '-': '⁻',
  '=': '⁼',
  '(': '⁽',
  ')': '⁾',
  n: 'ⁿ',
  i: 'ⁱ',
  '′': '′',
};
const SUB: Record<string, string> = {
  '0': '₀',
  '1': '₁',
  '2': '₂',
  '3': '₃',
  '4': '₄',
  '5': '₅',
  '6': '₆',
  '7': '₇',
  '8': '₈',
  '9': '₉',
  '+': '₊',
  '-': '₋',
  '=': '₌',
  '(': '₍',
  ')': '₎',
  a: 'ₐ',
  e: 'ₑ',
  o: 'ₒ',
  x: 'ₓ',
  i: 'ᵢ',
  j: 'ⱼ',
  k: 'ₖ',
  n: 'ₙ',
  m: 'ₘ',
  t: 'ₜ',
  r: 'ᵣ',
  s: 'ₛ',
  p: 'ₚ',
  l: 'ₗ',
};

/**
 * Plain text for the TeX material of a label.
 *
 * @example texToText('$x^2$\\hss') === 'x²'
 * @example texToText('\\hss \\sl Square\\hss') === 'Square'
 * @example texToText('$\\alpha_1 = 5\\$$') === 'α₁ = 5$'
 */
export function texToText(tex: string): string {
  if (typeof tex !== 'string') throw new TypeError(`texToText: tex must be a string, got ${typeof tex}`);
  const [text] = convert(tex, 0, false);
  return text.replace(/\s+/g, ' ').trim();
}

/** @internal converts from `i` to the end, or to the `}` closing a group when `inGroup` */
function convert(s: string, i: number, inGroup: boolean): [string, number] {
  let out = '';
  // groups are walked with an explicit stack, so deep nesting cannot overflow
  const stack: string[] = [];
  while (i < s.length) {
    const c = s[i];
    if (c === '\\') {
      const m = /^[A-Za-z]+/.exec(s.slice(i + 1, i + 40));
      if (m) {
        const name = m[0];
        i += 1 + name.length;
        if (Object.prototype.hasOwnProperty.call(ACCENT_WORDS, name)) {
          const [arg, j] = readArg(s, i);
          out += accent(arg, ACCENT_WORDS[name]);
          i = j;
          continue;
        }
        if (name === 'frac') {
          const [a, j] = readArg(s, i);
          const [b, k] = readArg(s, j);
          out += `${a}/${b}`;
          i = k;
        } else out += symbolText(name) ?? '';
        // DROPPED_COMMANDS and unknown commands leave nothing (a following group's text stays)
        while (i < s.length && s[i] === ' ') i++;
        // TeX sets a thin space after an operator name such as \sin before its argument.
        if (own(OPERATOR_NAMES, name) && i < s.length && /[A-Za-z0-9\\]/.test(s[i])) out += ' ';
      } else if (Object.prototype.hasOwnProperty.call(ACCENT_SYMBOLS, s[i + 1] ?? '')) {
        const [arg, j] = readArg(s, i + 2);
        out += accent(arg, ACCENT_SYMBOLS[s[i + 1]]);
        i = j;
      } else {
        const e = s[i + 1] ?? '';
        out +=
          e === ',' || e === ';' || e === ':' || e === '!' || e === ' ' || e === '/'
            ? e === '!' || e === '/'
              ? ''
              : ' '
            : e;
        i += 2;
      }
    } else if (c === '$' || c === '&') i++;
    else if (c === '%') {
      while (i < s.length && s[i] !== '\n') i++;
    } else if (c === '~') {
      out += ' ';
      i++;
    } else if (c === '{') {
      stack.push(out);
      out = '';
      i++;
    } else if (c === '}') {
      if (stack.length) out = stack.pop() + out;
      else if (inGroup) return [out, i + 1];
      i++;
    } else if (c === '^' || c === '_') {
      const [arg, j] = readArg(s, i + 1);
      out += script(arg, c === '^' ? SUP : SUB, c);
      i = j;
    } else {
      const ligature = LIGATURES.find(([from]) => s.startsWith(from, i));
      out += ligature ? ligature[1] : c;
      i += ligature ? ligature[0].length : 1;
    }
  }
  while (stack.length) out = stack.pop() + out;
  return [out, i];
}

/** The ligatures of TeX's text fonts: the dashes and the double quotes (longest first). */
const LIGATURES: readonly [string, string][] = [
  ['---', '—'],
  ['--', '–'],
  ['``', '“'],
  ["''", '”'],
];

/** Plain TeX's accents (The TeXbook, appendix B) as Unicode combining marks. */
const ACCENT_SYMBOLS: Record<string, string> = {
  '"': '\u0308',
  "'": '\u0301',
  '`': '\u0300',
  '^': '\u0302',
  '~': '\u0303',
  '=': '\u0304',
  '.': '\u0307',
};
const ACCENT_WORDS: Record<string, string> = {
  c: '\u0327',
  v: '\u030C',
  u: '\u0306',
  H: '\u030B',
  r: '\u030A',
  k: '\u0328',
  d: '\u0323',
  b: '\u0331',
};

/** The accent on the first letter of `arg` (`\'e` is é; `\"\i` is ï: the dotless i takes it). */
function accent(arg: string, mark: string): string {
  if (arg === '') return '';
  const first = String.fromCodePoint(arg.codePointAt(0)!);
  const base = first === 'ı' ? 'i' : first === 'ȷ' ? 'j' : first;
  return (base + mark).normalize('NFC') + arg.slice(first.length);
}

/** @internal one argument: a `{group}`, a control word, or one character; converted */
function readArg(s: string, i: number): [string, number] {
  while (i < s.length && s[i] === ' ') i++;
  if (s[i] === '{') return convert(s, i + 1, true);
  if (s[i] === '\\') {
    const m = /^[A-Za-z]+/.exec(s.slice(i + 1, i + 40));
    const len = m ? m[0].length : 1;
    const [t] = convert(s.slice(i, i + 1 + len), 0, false);
    let next = i + 1 + len;
    if (m) while (next < s.length && s[next] === ' ') next++; // TeX skips spaces after a control word
    return [t, next];
  }
  return [s[i] ?? '', i + 1];
}

function script(arg: string, table: Record<string, string>, mark: string): string {
  let out = '';
  for (const ch of arg) {
    const t = table[ch];
    if (t === undefined) return arg.length === 1 ? mark + arg : `${mark}(${arg})`;
    out += t;
  }
  return out;
}
