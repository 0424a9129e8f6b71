/**
 * TeX's conditionals (The TeXbook, ch. 20; tex.web 487-510): `\ifnum`, `\ifdim`, `\ifodd`,
 * `\ifx`, `\if`, `\ifcat`, `\ifcase` with `\or`, `\iftrue`, `\iffalse`, e-TeX's `\ifdefined`,
 * `\ifcsname` and `\unless`, and the switches `\newif` makes; `\else` and `\fi`. A test is
 * decided when it is expanded, and the text of the branch not taken is skipped unexpanded
 * (counting the conditionals nested in it), so a document that draws one curve or another by
 * a switch (`\ifsolutions \spline{...}\fi`) is read as TeX draws it. TeX's modes and boxes
 * (`\ifmmode`, `\ifvoid`, ...) are not the reader's: such a test is false, with a warning.
 */
import type { Expander } from './expander.js';
import type { Meaning, OpenConditional as Open } from './meanings.js';
import { EOF } from './input.js';
import { scanInt } from './internals.js';
import type { Pos } from './reader-state.js';
import { scanDimen } from './quantities.js';
import { END_OF_ARG, catOf, codeOf, isCs, isOther, isSpaceToken } from './tokens.js';

/** The conditionals, and the words that end their branches. */
export const CONDITIONALS: readonly string[] = [
  'if',
  'ifcat',
  'ifx',
  'ifnum',
  'ifdim',
  'ifodd',
  'ifcase',
  'iftrue',
  'iffalse',
  'ifdefined',
  'ifcsname',
  'ifmmode',
  'ifvmode',
  'ifhmode',
  'ifinner',
  'ifvoid',
  'ifhbox',
  'ifvbox',
  'ifeof',
  'unless',
];
export const BRANCH_WORDS: readonly string[] = ['else', 'fi', 'or'];

/** Whether the token `t` is a conditional (an `\if...`, or a switch `\let` to one): skipping counts them. */
function isConditional(ex: Expander, t: number): boolean {
  if (!isCs(t)) return false;
  const m = ex.meaning(t);
  const name = m ? (m.kind === 'command' ? ex.name(m.t) : '') : ex.name(t);
  return name.startsWith('if') && CONDITIONALS.includes(name);
}

/** The primitive a control sequence stands for (itself, or what it was `\let` to), or ''. */
function primitiveName(ex: Expander, t: number): string {
  const m = ex.meaning(t);
  if (!m) return ex.name(t);
  return m.kind === 'command' ? ex.name(m.t) : '';
}

/**
 * Skips the text of a branch not taken, unexpanded, up to the `\else` (when `toElse`), `\or`
 * (when `toOr`) or `\fi` that ends it at this level; returns which one ended it, or '' when the
 * text ran out first (reported).
 */
function skip(ex: Expander, open: Open, toElse: boolean, toOr: boolean): string {
  const inp = ex.input;
  let depth = 0;
  for (;;) {
    const t = inp.next();
    if (t === EOF || t === END_OF_ARG) {
      if (t === END_OF_ARG) ex.back(t);
      ex.report.error(
        `\\${open.name}: incomplete conditional: no \\fi before the end of the ${t === EOF ? 'input' : 'argument'}; the text after it was skipped`,
        open.at,
      );
      return '';
    }
    if (!isCs(t)) continue;
    if (isConditional(ex, t)) {
      depth++;
      continue;
    }
    const name = primitiveName(ex, t);
    if (name === 'fi') {
      if (depth === 0) return 'fi';
      depth--;
    } else if (depth === 0 && ((name === 'else' && toElse) || (name === 'or' && toOr))) return name;
  }
}

/** What `\ifx` compares of a token: the document's meaning, else the primitive itself, else undefined. */
function identity(ex: Expander, t: number): Meaning | { kind: 'primitive'; t: number } | { kind: 'undefined' } {
  if (!isCs(t)) return { kind: 'char', t };
  const m = ex.meaning(t);
  if (m) return m.kind === 'command' ? { kind: 'primitive', t: m.t } : m;
  return ex.isPrimitive(t) ? { kind: 'primitive', t } : { kind: 'undefined' };
}

/** Whether two tokens have the same meaning, as `\ifx` compares them. */
function sameMeaning(ex: Expander, a: number, b: number): boolean {
  const x = identity(ex, a);
  const y = identity(ex, b);
  switch (x.kind) {
    case 'undefined':
      return y.kind === 'undefined';
    case 'char':
    case 'primitive':
      return y.kind === x.kind && y.t === x.t;
    case 'register':
      return y.kind === 'register' && y.key === x.key;
    case 'macro': {
      if (y.kind !== 'macro') return false;
      const m = x.macro,
        n = y.macro;
      return m === n || (m.long === n.long && sameList(m.pattern, n.pattern) && sameList(m.body, n.body));
    }
  }
  return false;
}

function sameList(a: readonly number[], b: readonly number[]): boolean {
  if (a.length !== b.length) return false;
  for (let k = 0; k < a.length; k++) if (a[k] !== b[k]) return false;
  return true;
}

/** The next token, expanded, as `\if` and `\ifcat` see it: (code, category); a control sequence is (256, 16). */
function charOf(ex: Expander): [number, number] {
  const t = ex.nextExpanded();
  if (t === EOF || t === END_OF_ARG) {
    ex.back(t);
    return [-1, -1];
  }
  if (!isCs(t)) return [codeOf(t), catOf(t)];
  const m = ex.meaning(t);
  return m?.kind === 'char' ? [codeOf(m.t), catOf(m.t)] : [256, 16];
}

/** A relation `<`, `=` or `>` after optional spaces (expanded), or '' (reported). */
function relation(ex: Expander, name: string, at: Pos): string {
  let t = ex.nextExpanded();
  while (isSpaceToken(t)) t = ex.nextExpanded();
  for (const r of ['<', '=', '>']) if (isOther(t, r.charCodeAt(0))) return r;
  ex.back(t);
  ex.report.error(`\\${name}: missing = inserted for the comparison (expected <, = or >)`, at);
  return '=';
}

function compare(a: number, rel: string, b: number): boolean {
  return rel === '<' ? a < b : rel === '>' ? a > b : a === b;
}

/** The value of a dimension for `\ifdim`, in sp (0 with an error when there is none). */
function dimenSp(ex: Expander, name: string): number {
  const d = scanDimen(ex);
  if ('error' in d) {
    ex.report.error(`\\${name}: ${d.error}`, d.at);
    return 0;
  }
  return d.sp;
}

/** The truth of the test `name` (its operands read from the input). */
function test(ex: Expander, name: string, at: Pos): boolean {
  switch (name) {
    case 'iftrue':
      return true;
    case 'iffalse':
      return false;
    case 'ifnum': {
      const a = scanInt(ex, at);
      const rel = relation(ex, name, at);
      return compare(a, rel, scanInt(ex, at));
    }
    case 'ifdim': {
      const a = dimenSp(ex, name);
      const rel = relation(ex, name, at);
      return compare(a, rel, dimenSp(ex, name));
    }
    case 'ifodd':
      return scanInt(ex, at) % 2 !== 0;
    case 'ifx': {
      const inp = ex.input;
      const a = inp.next();
      const b = inp.next();
      if (a === EOF || b === EOF || a === END_OF_ARG || b === END_OF_ARG) {
        if (b === END_OF_ARG || a === END_OF_ARG) ex.back(END_OF_ARG);
        return false;
      }
      return sameMeaning(ex, a, b);
    }
    case 'if':
    case 'ifcat': {
      const a = charOf(ex);
      const b = charOf(ex);
      return name === 'if' ? a[0] === b[0] : a[1] === b[1];
    }
    case 'ifdefined': {
      const t = ex.input.next();
      return isCs(t) && (ex.meaning(t) !== undefined || ex.isPrimitive(t));
    }
    case 'ifcsname': {
      let csName = '';
      for (;;) {
        const t = ex.nextExpanded();
        if (t === EOF || t === END_OF_ARG) {
          ex.back(t);
          ex.report.error('\\ifcsname: missing \\endcsname', at);
          return false;
        }
        if (isCs(t)) {
          if (ex.name(t) !== 'endcsname') ex.report.error(`\\ifcsname: \\${ex.name(t)} cannot be part of a name`, at);
          break;
        }
        csName += String.fromCharCode(codeOf(t));
      }
      const t = ex.input.names.token(csName);
      return ex.meaning(t) !== undefined || ex.isPrimitive(t);
    }
  }
  // a mode, a box or a file: TeX's typesetting state, which the reader does not have; said once per test
  if (!ex.assumed.has(name)) {
    ex.assumed.add(name);
    ex.report.warn(
      `\\${name} asks about TeX's typesetting, which the reader does not follow: it is taken as false`,
      at,
    );
  }
  return false;
}

/**
 * Expands the conditional or branch word `name` (the primitive `t` stands for), read at `at`.
 * A test decides at once: its true branch is read on, a false one skipped to its `\else` or
 * `\fi`. An `\else` or `\or` reached in a branch being read skips to the `\fi`.
 */
export function expandConditional(ex: Expander, name: string, at: Pos): void {
  const open = ex.conditions;
  if (name === 'fi' || name === 'else' || name === 'or') {
    const top = open[open.length - 1];
    if (!top || (name === 'else' && top.kind === 'else') || (name === 'or' && top.kind !== 'case')) {
      ex.report.warn(`extra \\${name}: no conditional is open here; ignored`, at);
      return;
    }
    if (name === 'fi') open.pop();
    else if (skip(ex, top, false, false) !== '') open.pop();
    else open.length = 0;
    return;
  }
  let unless = false;
  let test_ = name;
  if (name === 'unless') {
    const t = ex.input.next();
    const p = isCs(t) ? primitiveName(ex, t) : '';
    if (!p.startsWith('if') || p === 'ifcase' || !CONDITIONALS.includes(p)) {
      ex.back(t);
      ex.report.error('\\unless: expected a conditional after it (not \\ifcase)', at);
      return;
    }
    unless = true;
    test_ = p;
  }
  const entry: Open = { kind: 'then', name: test_, at };
  if (test_ === 'ifcase') {
    let n = scanInt(ex, at);
    entry.kind = 'case';
    open.push(entry);
    // skip to the n-th \or, or to the \else when there are fewer cases (or n < 0)
    if (n < 0) n = Infinity;
    while (n > 0) {
      const end = skip(ex, entry, true, true);
      if (end === 'or') {
        if (n !== Infinity) n--;
      } else {
        if (end === 'fi' || end === '') open.pop();
        else entry.kind = 'else';
        return;
      }
    }
    return;
  }
  const truth = test(ex, test_, at) !== unless;
  open.push(entry);
  if (truth) return;
  const end = skip(ex, entry, true, false);
  if (end === 'else') entry.kind = 'else';
  else open.pop();
}
