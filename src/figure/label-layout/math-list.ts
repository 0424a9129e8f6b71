/**
 * Math mode, first half: the math list of a formula, as TeX builds it from the tokens (The
 * TeXbook, chapter 17): characters, groups, scripts and primes, generalized fractions (`\over`),
 * `\limits`, `\not`; the commands are in math-commands.ts, the items in math-items.ts.
 * math-layout.ts turns the list into boxes.
 */
import { kern } from './boxes.js';
import { command } from './math-commands.js';
import {
  charAtom,
  ord,
  spaceGlue,
  type Atom,
  type Ctx,
  type Field,
  type Fraction,
  type MathItem,
} from './math-items.js';
import type { Setter, TextState } from './setter.js';
import { NEGATED, Op, Ord, Rel } from './symbols.js';
import { Tokens, type Token } from './tokens.js';

/** The math list of `tokens`. */
export function mathList(s: Setter, tokens: Token[], st: TextState): MathItem[] {
  return buildList({ s, st, alphabet: 'it', build: buildList }, new Tokens(tokens));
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
