/**
 * The commands of math mode: symbols, big operators, operator names, alphabets, accents,
 * styles, classes, spaces and glue, fractions, radicals, `\left ... \right` and `\big`, text
 * in math, phantoms; each turned into the items it adds to the math list.
 */
import { glue, kern } from './boxes.js';
import type { FaceId } from './metrics.js';
import {
  argList,
  D,
  mu,
  ord,
  S,
  spaceGlue,
  SS,
  T,
  type Alphabet,
  type Ctx,
  type Field,
  type Fraction,
  type MathItem,
} from './math-items.js';
import {
  BIG_OPERATORS,
  Bin,
  Close,
  Inner,
  MATH_ACCENTS,
  MATH_CHARS,
  MATH_SYMBOLS,
  Op,
  Open,
  OPERATOR_NAMES,
  Ord,
  Punct,
  Rel,
  type MathClass,
} from './symbols.js';
import { Tokens, tokenize, tokensOf, type Token } from './tokens.js';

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

const MACROS: Record<string, string> = {
  bmod: '\\mathbin{\\mathrm{mod}}',
  iff: '\\;\\Longleftrightarrow\\;',
  implies: '\\;\\Longrightarrow\\;',
  mathstrut: '\\vphantom(',
  cdotp: '\\mathpunct{\\cdot}',
  ldotp: '\\mathpunct{.}',
};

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
export function command(c: Ctx, name: string, ts: Tokens): MathItem[] {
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
  if (name in MACROS) return c.build(c, new Tokens(tokensOf(MACROS[name])));
  if (name in ALPHABETS) {
    const alphabet = ALPHABETS[name];
    if (name.startsWith('math') || name === 'boldsymbol' || name === 'bm')
      return c.build({ ...c, alphabet }, new Tokens(ts.arg()));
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
      const degree = opt ? c.build({ ...c }, new Tokens(opt)) : null;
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
      return [{ k: 'leftright', left, right, list: c.build({ ...c }, new Tokens(inner)) }];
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
      return c.build(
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
