/**
 * Math mode, first half: the math list of a formula, as TeX builds it from the tokens (The
 * TeXbook, chapter 17): atoms of the eight classes with nucleus, superscript and subscript,
 * generalized fractions, radicals, accents, `\left ... \right`, glue and style changes.
 * math-layout.ts turns the list into boxes.
 */
import type { GlueNode, KernNode } from './boxes.js';
import { glue, kern } from './boxes.js';
import type { FaceId } from './metrics.js';
import type { Setter, TextState } from './setter.js';
import { spaceOf } from './sizes.js';
import {
  BIG_OPERATORS,
  Bin,
  Close,
  Inner,
  MATH_ACCENTS,
  MATH_CHARS,
  MATH_SYMBOLS,
  NEGATED,
  Op,
  Open,
  OPERATOR_NAMES,
  Ord,
  Punct,
  Rel,
  mathLetter,
  type MathClass,
} from './symbols.js';
import { Tokens, tokenize, tokensOf, type Token } from './tokens.js';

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
type Alphabet = 'it' | 'rm' | 'bf' | 'tt' | 'sl' | 'sf' | 'cal' | 'bb';
const ALPHABETS: Record<string, Alphabet> = {
  mathrm: 'rm',
  mathit: 'it',
  mathbf: 'bf',
  mathsf: 'sf',
  mathtt: 'tt',
  mathcal: 'cal',
  mathbb: 'bb',
  mathnormal: 'it',
  boldsymbol: 'bf',
  bm: 'bf',
  rm: 'rm',
  bf: 'bf',
  it: 'it',
  tt: 'tt',
  sl: 'sl',
  cal: 'cal',
  mit: 'it',
  sf: 'sf',
};

const BIG_SIZES: Record<string, number> = { big: 8.5, Big: 11.5, bigg: 14.5, Bigg: 17.5 };
const DELIMITER_NAMES: Record<string, string> = {
  lbrace: '{',
  rbrace: '}',
  '{': '{',
  '}': '}',
  langle: '⟨',
  rangle: '⟩',
  lfloor: '⌊',
  rfloor: '⌋',
  lceil: '⌈',
  rceil: '⌉',
  vert: '|',
  Vert: '‖',
  '|': '‖',
  backslash: '\\',
  lbrack: '[',
  rbrack: ']',
  uparrow: '↑',
  downarrow: '↓',
};
/** `\displaystyle` and friends: the style each sets. */
const STYLE_COMMANDS: Record<string, number> = { displaystyle: D, textstyle: T, scriptstyle: S, scriptscriptstyle: SS };

/** `\mathord` ... `\mathinner`: the class of the atom each makes of its argument. */
const CLASS_COMMANDS: Record<string, MathClass> = {
  mathord: Ord,
  mathop: Op,
  mathbin: Bin,
  mathrel: Rel,
  mathopen: Open,
  mathclose: Close,
  mathpunct: Punct,
  mathinner: Inner,
};

/** `\textit` and friends in math: the face of their text. */
const TEXT_FACE_COMMANDS: Record<string, FaceId> = {
  textit: 'it',
  emph: 'it',
  textbf: 'bf',
  textsl: 'sl',
  texttt: 'tt',
  textsc: 'sc',
  textsf: 'sf',
};

/** Glue of `n` mu (`\,` `\:` `\;` `\!` `\quad` in math). */
function mu(n: number): MathItem[] {
  return [{ k: 'glue', node: kern(n), mu: true }];
}

const MACROS: Record<string, string> = {
  bmod: '\\mathbin{\\mathrm{mod}}',
  iff: '\\;\\Longleftrightarrow\\;',
  implies: '\\;\\Longrightarrow\\;',
  mathstrut: '\\vphantom(',
  cdotp: '\\mathpunct{\\cdot}',
  ldotp: '\\mathpunct{.}',
};

/** Context of the list being built: the setter, the text state for `\text`, the alphabet. */
interface Ctx {
  s: Setter;
  st: TextState;
  alphabet: Alphabet;
}

/** The math list of `tokens`. */
export function mathList(s: Setter, tokens: Token[], st: TextState): MathItem[] {
  return buildList({ s, st, alphabet: 'it' }, new Tokens(tokens));
}

function buildList(c: Ctx, ts: Tokens): MathItem[] {
  let list: MathItem[] = [];
  // A generalized fraction (\over, \atop, \choose) takes what came before as its numerator.
  let frac: Fraction | null = null;
  while (!ts.done) {
    const t = ts.next()!;
    switch (t.k) {
      case 'space':
        break;
      case 'char':
        if (t.c === "'") {
          primes(c, ts, scriptBase(c, list, 'sup'));
          break;
        }
        list.push(charAtom(c, t.c));
        break;
      case 'begin':
        list.push(ord({ k: 'list', list: buildList({ ...c }, new Tokens(ts.group())) }));
        break;
      case 'end':
        break;
      case 'sup':
      case 'sub': {
        const a = scriptBase(c, list, t.k);
        a[t.k] = field(c, ts);
        break;
      }
      case 'active':
        list.push({ k: 'glue', node: spaceGlue(c), mu: false });
        break;
      case 'math':
        break;
      case 'tab':
        c.s.warn('& outside an alignment: ignored');
        break;
      case 'cs': {
        if (t.name === 'over' || t.name === 'atop' || t.name === 'choose' || t.name === 'above') {
          if (frac) c.s.warn(`ambiguous: two of \\over, \\atop, \\choose in one group (the first is used)`);
          else {
            const thickness = t.name === 'over' ? null : t.name === 'above' ? c.s.dimen(ts, c.st, '\\above') : 0;
            const paren = t.name === 'choose';
            frac = { k: 'frac', num: list, den: [], thickness, left: paren ? '(' : null, right: paren ? ')' : null };
            list = [];
          }
          break;
        }
        if (t.name === 'limits' || t.name === 'nolimits' || t.name === 'displaylimits') {
          const a = lastAtom(list);
          if (a?.cls === Op) a.limits = t.name === 'limits' ? true : t.name === 'nolimits' ? false : null;
          else c.s.warn(`\\${t.name} must follow a big operator such as \\sum`);
          break;
        }
        if (t.name === 'not') {
          negate(c, ts, list);
          break;
        }
        list.push(...command(c, t.name, ts));
      }
    }
  }
  if (frac) {
    frac.den = list;
    return [frac];
  }
  return list;
}

/** The last item of `list` if it is an atom. */
function lastAtom(list: MathItem[]): Atom | null {
  const a = list[list.length - 1];
  return a?.k === 'atom' ? a : null;
}

/** The atom a `^` or `_` attaches to: the last one if it has no such script yet, else a new empty one. */
function scriptBase(c: Ctx, list: MathItem[], which: 'sup' | 'sub'): Atom {
  const a = lastAtom(list);
  if (a && !a[which]) return a;
  if (a) c.s.warn(which === 'sup' ? 'double superscript: write {x^a}^b' : 'double subscript: write {x_a}_b');
  const e: Atom = { k: 'atom', cls: Ord, nucleus: null, sup: null, sub: null };
  list.push(e);
  return e;
}

function ord(nucleus: Field, cls: MathClass = Ord): Atom {
  return { k: 'atom', cls, nucleus, sup: null, sub: null };
}

/** A character typed in math mode. */
function charAtom(c: Ctx, ch: string): Atom {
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

/** `x'`, `x''`: primes as a superscript, with a following `^{...}` joined to them. */
function primes(c: Ctx, ts: Tokens, base: Atom): void {
  const list: MathItem[] = [ord({ k: 'sym', face: 'math', ch: '′' })];
  while (ts.peek()?.k === 'char' && (ts.peek() as { c: string }).c === "'") {
    ts.next();
    list.push(ord({ k: 'sym', face: 'math', ch: '′' }));
  }
  if (ts.peek()?.k === 'sup') {
    ts.next();
    const f = field(c, ts);
    if (f) list.push(ord(f));
  }
  base.sup = { k: 'list', list };
}

/** A script or an argument as a field: one symbol, or a group's list. */
function field(c: Ctx, ts: Tokens): Field | null {
  ts.skipSpaces();
  const t = ts.peek();
  if (!t) {
    c.s.warn('a superscript or subscript is missing its argument');
    return null;
  }
  if (t.k === 'begin') {
    ts.next();
    return { k: 'list', list: buildList({ ...c }, new Tokens(ts.group())) };
  }
  ts.next();
  if (t.k === 'char') return charAtom(c, t.c).nucleus;
  if (t.k === 'cs') return { k: 'list', list: command(c, t.name, ts) };
  return null;
}

/** A group's list (`{...}` or one token) for the arguments of \frac, \sqrt, \mathbin, ... */
function argList(c: Ctx, ts: Tokens): MathItem[] {
  return buildList({ ...c }, new Tokens(ts.arg()));
}

function spaceGlue(c: Ctx): GlueNode {
  const sp = spaceOf(c.st.face, c.st.size);
  return glue(sp.space, sp.stretch, 0, sp.shrink, 0);
}

/** `\not` before a relation: its negated character, or the relation with a slash through it. */
function negate(c: Ctx, ts: Tokens, list: MathItem[]): void {
  const before = list.length;
  ts.skipSpaces();
  const t = ts.next();
  if (t?.k === 'char') list.push(charAtom(c, t.c));
  else if (t?.k === 'cs') list.push(...command(c, t.name, ts));
  const a = list[before];
  if (a?.k === 'atom' && a.nucleus?.k === 'sym' && NEGATED[a.nucleus.ch])
    a.nucleus = { ...a.nucleus, ch: NEGATED[a.nucleus.ch] };
  else {
    c.s.warn('\\not of a relation without a negated form: shown with a slash');
    list.splice(
      before,
      0,
      {
        k: 'atom',
        cls: Rel,
        nucleus: { k: 'list', list: [ord({ k: 'sym', face: 'math', ch: '/' })] },
        sup: null,
        sub: null,
      },
      { k: 'glue', node: kern(0), mu: false },
    );
  }
}

/** A delimiter after `\left`, `\right`, `\big`: its character, or '.' for none. */
function delimiter(c: Ctx, ts: Tokens, who: string): string {
  ts.skipSpaces();
  const t = ts.next();
  if (t?.k === 'char') {
    const m = MATH_CHARS[t.c];
    if (t.c === '.') return '.';
    if (m && '([)]|/<>'.includes(t.c)) return t.c === '<' ? '⟨' : t.c === '>' ? '⟩' : t.c;
  }
  if (t?.k === 'cs' && DELIMITER_NAMES[t.name]) return DELIMITER_NAMES[t.name];
  c.s.warn(`${who} needs a delimiter such as ( [ \\{ | or . (none): got ${t ? describe(t) : 'nothing'}`);
  return '.';
}

function describe(t: Token): string {
  return t.k === 'cs' ? `\\${t.name}` : t.k === 'char' ? t.c : t.k;
}

/** One command in math mode: the items it adds. */
function command(c: Ctx, name: string, ts: Tokens): MathItem[] {
  const sym = MATH_SYMBOLS[name];
  if (sym) return [ord({ k: 'sym', face: 'math', ch: sym[1] }, sym[0])];
  const big = BIG_OPERATORS[name];
  if (big)
    return [
      {
        k: 'atom',
        cls: Op,
        nucleus: { k: 'sym', face: 'math', ch: big[0] },
        sup: null,
        sub: null,
        limits: big[1] ? null : false,
        big: true,
      },
    ];
  if (name in OPERATOR_NAMES)
    return [
      {
        k: 'atom',
        cls: Op,
        nucleus: { k: 'text', tokens: tokensOf(name), st: { ...c.st, face: 'rm' }, scaled: true },
        sup: null,
        sub: null,
        limits: OPERATOR_NAMES[name] ? null : false,
      },
    ];
  if (name in MACROS) return buildList(c, new Tokens(tokensOf(MACROS[name])));
  if (name in ALPHABETS) {
    const alphabet = ALPHABETS[name];
    if (name.startsWith('math') || name === 'boldsymbol' || name === 'bm')
      return buildList({ ...c, alphabet }, new Tokens(ts.arg()));
    c.alphabet = alphabet; // \rm, \bf ... switch the alphabet for the rest of the group
    return [];
  }
  const accent = MATH_ACCENTS[name];
  if (accent) {
    const a = ord({ k: 'list', list: argList(c, ts) });
    a.accent = accent;
    a.wide = name.startsWith('wide');
    return [a];
  }
  const style = STYLE_COMMANDS[name];
  if (style !== undefined) return [{ k: 'style', style }];
  const cls = CLASS_COMMANDS[name];
  if (cls !== undefined) {
    const a = ord({ k: 'list', list: argList(c, ts) }, cls);
    if (cls === Op) a.limits = null;
    return [a];
  }
  switch (name) {
    case ',':
      return mu(3);
    case ':':
    case '>':
      return mu(4);
    case ';':
      return mu(5);
    case '!':
      return mu(-3);
    case 'quad':
      return mu(18);
    case 'qquad':
      return mu(36);
    case 'enspace':
      return mu(9);
    case ' ':
      return [{ k: 'glue', node: spaceGlue(c), mu: false }];
    case 'hskip':
      return [{ k: 'glue', node: c.s.glue(ts, c.st, '\\hskip'), mu: false }];
    case 'kern':
      return [{ k: 'glue', node: kern(c.s.dimen(ts, c.st, '\\kern')), mu: false }];
    case 'mskip':
    case 'mkern':
      return [
        {
          k: 'glue',
          node: name === 'mkern' ? kern(c.s.dimen(ts, c.st, '\\mkern', 1)) : c.s.glue(ts, c.st, '\\mskip', 1),
          mu: true,
        },
      ];
    case 'hfil':
    case 'hfill':
    case 'hss':
      return [
        {
          k: 'glue',
          node: glue(0, 1, name === 'hfill' ? 2 : 1, name === 'hss' ? 1 : 0, name === 'hss' ? 1 : 0),
          mu: false,
        },
      ];
    case 'frac':
    case 'dfrac':
    case 'tfrac':
    case 'binom':
    case 'dbinom':
    case 'tbinom': {
      const num = argList(c, ts);
      const den = argList(c, ts);
      const binom = name.endsWith('binom');
      const f: Fraction = {
        k: 'frac',
        num,
        den,
        thickness: binom ? 0 : null,
        left: binom ? '(' : null,
        right: binom ? ')' : null,
      };
      if (name[0] === 'd') f.style = D;
      if (name[0] === 't') f.style = T;
      return [f];
    }
    case 'sqrt': {
      const opt = ts.optional();
      const degree = opt ? buildList({ ...c }, new Tokens(opt)) : null;
      const a = ord({ k: 'list', list: argList(c, ts) });
      a.radical = { degree };
      return [a];
    }
    case 'overline':
    case 'underline': {
      const a = ord({ k: 'list', list: argList(c, ts) });
      a.over = name;
      return [a];
    }
    case 'left': {
      const left = delimiter(c, ts, '\\left');
      const inner: Token[] = [];
      let depth = 0;
      while (!ts.done) {
        const u = ts.peek()!;
        if (u.k === 'cs' && u.name === 'left') depth++;
        if (u.k === 'cs' && u.name === 'right' && depth-- === 0) break;
        inner.push(ts.next()!);
      }
      let right = '.';
      if (ts.done) c.s.warn('\\left without \\right: closed with \\right. at the end');
      else {
        ts.next();
        right = delimiter(c, ts, '\\right');
      }
      return [{ k: 'leftright', left, right, list: buildList({ ...c }, new Tokens(inner)) }];
    }
    case 'right':
      c.s.warn('\\right without \\left: ignored');
      delimiter(c, ts, '\\right');
      return [];
    case 'middle':
      return [ord({ k: 'sym', face: 'math', ch: delimiter(c, ts, '\\middle') })];
    case 'text':
    case 'textrm':
    case 'textit':
    case 'textbf':
    case 'textsl':
    case 'texttt':
    case 'textsc':
    case 'textsf':
    case 'textup':
    case 'textnormal':
    case 'emph':
    case 'operatorname': {
      const face = TEXT_FACE_COMMANDS[name] ?? (name === 'text' ? c.st.face : 'rm');
      const f: Field = { k: 'text', tokens: ts.arg(), st: { ...c.st, face }, scaled: true };
      if (name === 'operatorname') return [{ k: 'atom', cls: Op, nucleus: f, sup: null, sub: null, limits: false }];
      return [ord(f)];
    }
    case 'mbox':
    case 'hbox':
    case 'vbox':
    case 'vtop':
    case 'raise':
    case 'lower':
    case 'strut':
    case 'rule':
    case 'vrule':
    case 'fbox':
    case 'hrulefill':
      // text-mode material: the command and its arguments set as text, at the text size
      return [
        ord({ k: 'text', tokens: [{ k: 'cs', name }, ...textMaterial(name, ts)], st: c.st, scaled: false, box: name }),
      ];
    case 'phantom':
    case 'hphantom':
    case 'vphantom':
    case 'smash':
      return [ord({ k: 'phantom', list: argList(c, ts), kind: name })];
    case 'pmod': {
      const arg = ts.arg();
      return buildList(
        c,
        new Tokens([
          ...tokenize('\\mkern18mu(\\mathrm{mod}\\mkern6mu'),
          { k: 'begin' },
          ...arg,
          { k: 'end' },
          ...tokenize(')'),
        ]),
      );
    }
    case 'big':
    case 'Big':
    case 'bigg':
    case 'Bigg':
    case 'bigl':
    case 'Bigl':
    case 'biggl':
    case 'Biggl':
    case 'bigr':
    case 'Bigr':
    case 'biggr':
    case 'Biggr':
    case 'bigm':
    case 'Bigm':
    case 'biggm':
    case 'Biggm': {
      const base = name.replace(/[lrm]$/, '');
      const kind = name.length > base.length ? name[name.length - 1] : '';
      const d = delimiter(c, ts, `\\${name}`);
      const cls = kind === 'l' ? Open : kind === 'r' ? Close : kind === 'm' ? Rel : Ord;
      return [{ k: 'leftright', left: d, right: '.', list: [], fixed: { height: BIG_SIZES[base], cls } }];
    }
    case 'relax':
    case 'nonumber':
    case 'nolimits':
    case 'allowbreak':
    case 'nobreak':
    case '/':
    case 'ensuremath':
    case 'limits':
      return [];
    case 'nonscript':
      return [];
  }
  return [ord({ k: 'text', tokens: [{ k: 'cs', name }], st: c.st, scaled: true })];
}

/** The arguments of a text-mode command met in math: to the end of its last `{...}` group. */
function textMaterial(name: string, ts: Tokens): Token[] {
  const out: Token[] = [];
  const groups = name === 'rule' ? 2 : name === 'strut' || name === 'hrulefill' || name === 'vrule' ? 0 : 1;
  let seen = 0;
  while (!ts.done && seen < groups) {
    const t = ts.next()!;
    out.push(t);
    if (t.k === 'begin') {
      out.push(...ts.group(), { k: 'end' });
      seen++;
    }
  }
  return out;
}
