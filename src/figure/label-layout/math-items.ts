/**
 * The items of a math list (The TeXbook, chapter 17): atoms of the eight classes with nucleus,
 * superscript and subscript, generalized fractions, `\left ... \right`, glue and style
 * changes; the context they are built in, and the atoms and glue that many commands make.
 */
import type { GlueNode, KernNode } from './boxes.js';
import { kern } from './boxes.js';
import type { FaceId } from './metrics.js';
import type { Setter, TextState } from './setter.js';
import { interwordGlue } from './sizes.js';
import { MATH_CHARS, Ord, mathLetter, type MathClass } from './symbols.js';
import { Tokens, type Token } from './tokens.js';

/** A nucleus, superscript or subscript. */
export type Field =
  | { k: 'sym'; face: FaceId; ch: string }
  | { k: 'list'; list: MathItem[] }
  /** Text in a box: `\text` follows the style's size, `\mbox` and `\hbox` keep the text size. */
  | { k: 'text'; tokens: Token[]; st: TextState; scaled: boolean; box?: string }
  | { k: 'phantom'; list: MathItem[]; kind: string };

export interface Atom {
  k: 'atom';
  cls: MathClass;
  nucleus: Field | null;
  sup: Field | null;
  sub: Field | null;
  /** Op: true `\limits`, false `\nolimits`, null `\displaylimits` (limits in display style). */
  limits?: boolean | null;
  /** Big operator: drawn from the extension font's sizes. */
  big?: boolean;
  accent?: string;
  /** `\widehat`, `\widetilde`: the accent grows with its nucleus. */
  wide?: boolean;
  over?: 'overline' | 'underline';
  /** Radical (`\sqrt`), with its degree. */
  radical?: { degree: MathItem[] | null };
}

export interface Fraction {
  k: 'frac';
  num: MathItem[];
  den: MathItem[];
  /** Rule thickness in pt, or null for the default. */
  thickness: number | null;
  left: string | null;
  right: string | null;
  /** `\dfrac`, `\tfrac`: a style forced on the fraction. */
  style?: number;
}

export interface LeftRight {
  k: 'leftright';
  left: string;
  right: string;
  list: MathItem[];
  /** `\big` and friends: the size of the inner box to fit, pt; the class of the result. */
  fixed?: { height: number; cls: MathClass };
}

export type MathItem =
  | Atom
  | Fraction
  | LeftRight
  | { k: 'glue'; node: GlueNode | KernNode; mu: boolean; nonscript?: boolean }
  | { k: 'style'; style: number };

/** Styles: D, D', T, T', S, S', SS, SS' as 0..7 (odd: cramped). */
export const D = 0,
  T = 2,
  S = 4,
  SS = 6;

/** The alphabet of letters and digits: math italic, or a text face, or calligraphic, blackboard. */
export type Alphabet = 'it' | 'rm' | 'bf' | 'tt' | 'sl' | 'sf' | 'cal' | 'bb';

/**
 * Context of the list being built: the setter, the text state for `\text`, the alphabet, and
 * the list builder (math-list.ts), given here so that commands build their arguments' lists
 * without importing the builder back.
 */
export interface Ctx {
  s: Setter;
  st: TextState;
  alphabet: Alphabet;
  build: (c: Ctx, ts: Tokens) => MathItem[];
}

/** An atom of class `cls` (default Ord) with nucleus `nucleus` and no scripts. */
export function ord(nucleus: Field, cls: MathClass = Ord): Atom {
  return { k: 'atom', cls, nucleus, sup: null, sub: null };
}

/** A character typed in math mode. */
export function charAtom(c: Ctx, ch: string): Atom {
  const a = c.alphabet;
  const code = ch.length === 1 ? ch.charCodeAt(0) : 0;
  if ((code >= 65 && code <= 90) || (code >= 97 && code <= 122)) {
    if (a === 'it' || a === 'cal' || a === 'bb') return ord({ k: 'sym', face: 'math', ch: mathLetter(ch, a) });
    return ord({ k: 'sym', face: a, ch });
  }
  if (code >= 48 && code <= 57)
    return ord({ k: 'sym', face: a === 'bf' || a === 'tt' || a === 'sl' || a === 'sf' ? a : 'rm', ch });
  const m = MATH_CHARS[ch];
  if (m) return ord({ k: 'sym', face: 'math', ch: m[1] }, m[0]);
  return ord({ k: 'sym', face: 'math', ch });
}

/** Glue of `n` mu (`\,` `\:` `\;` `\!` `\quad` in math). */
export function mu(n: number): MathItem[] {
  return [{ k: 'glue', node: kern(n), mu: true }];
}

/** A group's list (`{...}` or one token) for the arguments of \frac, \sqrt, \mathbin, ... */
export function argList(c: Ctx, ts: Tokens): MathItem[] {
  return c.build({ ...c }, new Tokens(ts.arg()));
}

/** An interword space of the text face, in math (`~`, `\ `). */
export function spaceGlue(c: Ctx): GlueNode {
  return interwordGlue(c.st.face, c.st.size);
}
