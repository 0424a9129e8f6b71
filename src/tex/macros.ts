/**
 * A document's macros: `\def` and its kin (parameter text with `#1`..`#9`, delimited
 * parameters too), LaTeX's `\newcommand` family with an optional first argument,
 * `\newenvironment`, `\let`; and the expansion of a use, matching its arguments exactly as
 * TeX does (The TeXbook, ch. 20: an undelimited argument is one token or a braced group, a
 * delimited one runs to the first delimiter at brace depth 0, one outer brace pair stripped).
 */
import type { Expander, Macro } from './expander.js';
import { originOf } from './expander.js';
import { EOF } from './input.js';
import type { Pos } from './reader-state.js';
import {
  CAT_BEGIN,
  CAT_END,
  CAT_OTHER,
  CAT_PARAM,
  END_OF_ARG,
  PARAM_BASE,
  catOf,
  charToken,
  codeOf,
  emptyList,
  isCs,
  type TokenList,
} from './tokens.js';

const LBRACKET = charToken(CAT_OTHER, 91);
const RBRACKET = charToken(CAT_OTHER, 93);
/** Parameter text longer than this without a `{` is no definition (a bounded scan stays linear). */
const MAX_PARAMETER_TEXT = 256;

function isBegin(t: number): boolean {
  return !isCs(t) && t < PARAM_BASE && catOf(t) === CAT_BEGIN;
}
function isEnd(t: number): boolean {
  return !isCs(t) && t < PARAM_BASE && catOf(t) === CAT_END;
}
function isParamChar(t: number): boolean {
  return !isCs(t) && t < PARAM_BASE && catOf(t) === CAT_PARAM;
}
function digitOf(t: number): number {
  const c = codeOf(t);
  return !isCs(t) && t < PARAM_BASE && c >= 49 && c <= 57 ? c - 48 : -1;
}

/** Tokens read and to be given back if what they began turns out not to be read. */
class Taken {
  readonly t: number[] = [];
  readonly at: number[] = [];
  constructor(private readonly ex: Expander) {}
  next(): number {
    const t = this.ex.input.next();
    if (t !== EOF && t !== END_OF_ARG) {
      this.t.push(t);
      this.at.push(this.ex.input.at);
    } else this.ex.back(t);
    return t;
  }
  giveBack(): void {
    this.ex.input.push(this.t, this.at, this.ex.input.origin);
  }
}

/**
 * `\def\name<parameter text>{<body>}` (and `\gdef`, `\edef`, `\xdef`) after its keyword at
 * `at`. Returns the macro defined, or null (reported; the tokens after the name read again).
 */
export function readDef(
  ex: Expander,
  kind: string,
  at: Pos,
  long: boolean,
  stop: (t: number) => boolean,
): Macro | null {
  const inp = ex.input;
  const cs = inp.next();
  if (!isCs(cs)) {
    ex.report.warn(`\\${kind} without a control sequence to define`, at);
    ex.back(cs);
    return null;
  }
  const name = ex.name(cs);
  const taken = new Taken(ex);
  const pattern: number[] = [];
  let params = 0;
  for (;;) {
    const t = taken.next();
    if (taken.t.length > MAX_PARAMETER_TEXT) {
      // TeX would read on to the next {; the tokens read are dropped, so the reading stays linear
      ex.report.warn(
        `\\${kind}\\${name}: no {definition} follows (the ${MAX_PARAMETER_TEXT} tokens after it are skipped)`,
        at,
      );
      return null;
    }
    if (t === EOF || t === END_OF_ARG || isEnd(t) || (isCs(t) && stop(t))) {
      ex.report.warn(`\\${kind}\\${name}: no {definition} follows`, at);
      taken.giveBack();
      return null;
    }
    if (isBegin(t)) break;
    if (isParamChar(t)) {
      const d = taken.next();
      if (digitOf(d) === params + 1) {
        pattern.push(PARAM_BASE + ++params);
        continue;
      }
      ex.report.error(`\\${kind}\\${name}: parameters must be numbered #1, #2, ... in order`, at);
      taken.giveBack();
      return null;
    }
    pattern.push(t);
  }
  const bodyStart = inp.at + 1;
  const raw = emptyList();
  if (!ex.readGroupTokens(raw, stop)) {
    ex.report.error(
      `\\${kind}\\${name}: runaway definition: no } before the end of the ${inp.depth ? 'argument' : 'input'}`,
      at,
    );
    return null;
  }
  const bodyEnd = inp.at;
  const body = emptyList();
  for (let k = 0; k < raw.t.length; k++) {
    const t = raw.t[k];
    if (isParamChar(t) && k + 1 < raw.t.length) {
      const next = raw.t[k + 1];
      const d = digitOf(next);
      if (d > 0 && d <= params) {
        body.t.push(PARAM_BASE + d);
        body.at.push(raw.at[k]);
        k++;
        continue;
      }
      if (isParamChar(next)) {
        // ## in a body is one # in the expansion (a parameter of a macro it defines)
        body.t.push(next);
        body.at.push(raw.at[k]);
        k++;
        continue;
      }
      ex.report.error(`\\${kind}\\${name}: illegal parameter number in the definition (it has ${params})`, at);
      return null;
    }
    body.t.push(t);
    body.at.push(raw.at[k]);
  }
  const m: Macro = {
    name,
    params,
    pattern,
    body: body.t,
    bodyAt: body.at,
    optional: null,
    long,
    defAt: typeof at === 'number' ? at : at.at,
    bodyStart,
    bodyEnd,
  };
  if (kind === 'edef' || kind === 'xdef') expandBody(ex, m, at);
  return m;
}

/** `\edef`: the body expanded now, `\noexpand` keeping the token after it. */
function expandBody(ex: Expander, m: Macro, at: Pos): void {
  const inp = ex.input;
  inp.pushEnd(m.bodyEnd, null);
  inp.push(m.body, m.bodyAt, null);
  const t: number[] = [];
  const where: number[] = [];
  for (;;) {
    const tok = inp.next();
    if (tok === END_OF_ARG || tok === EOF) break;
    if (isCs(tok) && ex.name(tok) === 'noexpand') {
      const kept = inp.next();
      if (kept === END_OF_ARG || kept === EOF) break;
      t.push(kept);
      where.push(inp.at);
      continue;
    }
    if (isCs(tok) && ex.expandOnce(tok, ex.pos())) {
      if (ex.exhausted) break;
      continue;
    }
    t.push(tok);
    where.push(inp.at);
    if (t.length > 1_000_000) {
      ex.report.error(`\\edef\\${m.name}: the expanded body is longer than 10^6 tokens; it is cut there`, at);
      break;
    }
  }
  m.body = t;
  m.bodyAt = where;
}

/**
 * LaTeX's `\newcommand{\name}[n][default]{body}` (also `\renewcommand`, `\providecommand`,
 * `\DeclareRobustCommand`, each with `*`): the macro, or null (reported).
 */
export function readNewcommand(ex: Expander, kind: string, at: Pos, stop: (t: number) => boolean): Macro | null {
  const inp = ex.input;
  let t = inp.next();
  let long = true;
  if (t === charToken(CAT_OTHER, 42)) {
    long = false;
    t = inp.next();
  }
  let cs = t;
  if (isBegin(t)) {
    const g = emptyList();
    ex.readGroupTokens(g, stop);
    cs = g.t.length === 1 ? g.t[0] : -1;
  }
  if (!isCs(cs)) {
    ex.report.error(`\\${kind}: expected the control sequence to define`, at);
    return null;
  }
  const name = ex.name(cs);
  const params = optionalNumber(ex, kind, name, at);
  if (params < 0) return null;
  let optional: TokenList | null = null;
  ex.skipSpaces(false);
  const p = inp.next();
  if (p === LBRACKET) optional = readBracketed(ex, kind, at);
  else ex.back(p);
  if (optional === null && p === LBRACKET) return null;
  const body = readArgumentRaw(ex, stop);
  if (!body) {
    ex.report.error(`\\${kind}\\${name}: expected {definition}`, at);
    return null;
  }
  const pattern: number[] = [];
  for (let k = optional ? 2 : 1; k <= params; k++) pattern.push(PARAM_BASE + k);
  const out = emptyList();
  for (let k = 0; k < body.list.t.length; k++) {
    const tok = body.list.t[k];
    const d = k + 1 < body.list.t.length ? digitOf(body.list.t[k + 1]) : -1;
    if (isParamChar(tok) && d > 0 && d <= params) {
      out.t.push(PARAM_BASE + d);
      out.at.push(body.list.at[k]);
      k++;
    } else if (isParamChar(tok) && k + 1 < body.list.t.length && isParamChar(body.list.t[k + 1])) {
      out.t.push(tok);
      out.at.push(body.list.at[k]);
      k++;
    } else {
      out.t.push(tok);
      out.at.push(body.list.at[k]);
    }
  }
  return {
    name,
    params,
    pattern,
    body: out.t,
    bodyAt: out.at,
    optional,
    long,
    defAt: typeof at === 'number' ? at : at.at,
    bodyStart: body.start,
    bodyEnd: body.end,
  };
}

/** `[n]` after `\newcommand\name`: the number of parameters (0 when absent), -1 on a fault. */
function optionalNumber(ex: Expander, kind: string, name: string, at: Pos): number {
  ex.skipSpaces(false);
  const t = ex.input.next();
  if (t !== LBRACKET) {
    ex.back(t);
    return 0;
  }
  const list = readBracketed(ex, kind, at);
  const text = list ? list.t.map((x) => String.fromCharCode(codeOf(x))).join('') : '';
  const n = /^\s*[0-9]\s*$/.test(text) ? Number(text) : NaN;
  if (!(n >= 0 && n <= 9)) {
    ex.report.error(`\\${kind}\\${name}: the number of arguments must be 0 to 9, got [${text}]`, at);
    return -1;
  }
  return n;
}

/** The tokens up to the `]` at brace depth 0 (the `[` read), or null at a runaway. */
function readBracketed(ex: Expander, kind: string, at: Pos): TokenList | null {
  const out = emptyList();
  let depth = 0;
  for (;;) {
    const t = ex.input.next();
    if (t === EOF || t === END_OF_ARG) {
      ex.back(t);
      ex.report.error(`\\${kind}: no ] closes the [`, at);
      return null;
    }
    if (t === RBRACKET && depth === 0) return out;
    if (isBegin(t)) depth++;
    else if (isEnd(t)) depth--;
    out.t.push(t);
    out.at.push(ex.input.at);
  }
}

/** An undelimited argument, not expanded: one token or a braced group (without its braces). */
export function readArgumentRaw(
  ex: Expander,
  stop: ((t: number) => boolean) | null,
): { list: TokenList; start: number; end: number; braced: boolean } | null {
  ex.skipSpaces(false);
  const inp = ex.input;
  const t = inp.next();
  if (t === EOF || t === END_OF_ARG || isEnd(t)) {
    ex.back(t);
    return null;
  }
  const start = inp.at;
  if (isBegin(t)) {
    const list = emptyList();
    if (!ex.readGroupTokens(list, stop)) return null;
    return { list, start: start + 1, end: inp.at, braced: true };
  }
  return { list: { t: [t], at: [inp.at] }, start, end: start, braced: false };
}

/**
 * Expands the use of macro `m` (its name read at `at`): reads the arguments, substitutes them
 * into the body and pushes the result. A use that does not match, or whose argument runs away,
 * is reported and its tokens are read again as they are.
 */
export function expandMacro(ex: Expander, m: Macro, at: Pos, stop: (t: number) => boolean): void {
  if (m.runaway) return; // its expansion ran out of budget once (reported): it now does nothing
  if (m.params === 0 && m.pattern.length === 0) {
    // no arguments: the body itself is the expansion (token lists are never changed in place)
    if (ex.charge(m.body.length + 1, m, at)) ex.input.push(m.body, m.bodyAt, originOf(m.name, m, at));
    return;
  }
  const args: TokenList[] = [emptyList()];
  const taken = new Taken(ex);
  const fail = (why: string): void => {
    ex.report.error(`\\${m.name}: ${why}; it is not expanded`, at);
    taken.giveBack();
  };
  const p = m.pattern;
  let k = 0;
  if (m.optional) {
    skipRawSpaces(taken, ex);
    const t = taken.next();
    if (t === LBRACKET) {
      const list = readBracketed(ex, m.name, at);
      if (!list) return taken.giveBack();
      args.push(list);
    } else {
      if (t !== EOF && t !== END_OF_ARG) {
        taken.t.pop();
        taken.at.pop();
        ex.back(t);
      }
      args.push(m.optional);
    }
  }
  while (k < p.length && p[k] < PARAM_BASE + 1) {
    if (taken.next() !== p[k]) return fail(`use of \\${m.name} does not match its definition`);
    k++;
  }
  while (k < p.length) {
    k++; // the #n marker
    let e = k;
    while (e < p.length && !(p[e] > PARAM_BASE && p[e] < END_OF_ARG)) e++;
    const delim = p.slice(k, e);
    k = e;
    const arg = emptyList();
    if (delim.length === 0) {
      skipRawSpaces(taken, ex);
      const t = taken.next();
      if (t === EOF || t === END_OF_ARG || isEnd(t) || (isCs(t) && stop(t)))
        return fail(`missing argument ${args.length}`);
      if (t === ex.input.par && !m.long) return fail('a paragraph ended before its argument was complete');
      if (isBegin(t)) {
        if (!groupInto(taken, ex, arg, m.long, stop)) return fail(`runaway argument ${args.length}`);
      } else {
        arg.t.push(t);
        arg.at.push(ex.input.at);
      }
    } else if (!delimited(taken, ex, arg, delim, m.long, stop)) {
      return fail(`runaway argument ${args.length}: its delimiter never comes`);
    }
    args.push(arg);
  }
  let count = 0;
  for (const t of m.body) count += t > PARAM_BASE && t < END_OF_ARG ? args[t - PARAM_BASE].t.length : 1;
  if (!ex.charge(count + 1, m, at)) return;
  const t: number[] = new Array<number>(count);
  const where: number[] = new Array<number>(count);
  let j = 0;
  for (let b = 0; b < m.body.length; b++) {
    const tok = m.body[b];
    if (tok > PARAM_BASE && tok < END_OF_ARG) {
      const a = args[tok - PARAM_BASE];
      for (let q = 0; q < a.t.length; q++, j++) {
        t[j] = a.t[q];
        where[j] = a.at[q];
      }
    } else {
      t[j] = tok;
      where[j] = m.bodyAt[b];
      j++;
    }
  }
  ex.input.push(t, where, originOf(m.name, m, at));
}

function skipRawSpaces(taken: Taken, ex: Expander): void {
  for (;;) {
    const t = taken.next();
    if (!(t !== EOF && !isCs(t) && t < PARAM_BASE && catOf(t) === 10)) {
      if (t !== EOF && t !== END_OF_ARG) {
        taken.t.pop();
        taken.at.pop();
        ex.back(t);
      }
      return;
    }
  }
}

/** The rest of a group whose `{` was taken, into `arg`; false at a runaway. */
function groupInto(taken: Taken, ex: Expander, arg: TokenList, long: boolean, stop: (t: number) => boolean): boolean {
  let depth = 1;
  for (;;) {
    const t = taken.next();
    if (t === EOF || t === END_OF_ARG || (isCs(t) && stop(t)) || (t === ex.input.par && !long)) return false;
    if (isEnd(t) && --depth === 0) return true;
    if (isBegin(t)) depth++;
    arg.t.push(t);
    arg.at.push(ex.input.at);
  }
}

/** A delimited argument: up to the first `delim` at brace depth 0; one outer brace pair stripped. */
function delimited(
  taken: Taken,
  ex: Expander,
  arg: TokenList,
  delim: number[],
  long: boolean,
  stop: (t: number) => boolean,
): boolean {
  const d = delim.length;
  let depth = 0;
  let run = 0;
  for (;;) {
    const t = taken.next();
    if (t === EOF || t === END_OF_ARG || (isCs(t) && stop(t)) || (t === ex.input.par && !long && depth >= 0))
      return false;
    arg.t.push(t);
    arg.at.push(ex.input.at);
    if (isBegin(t)) {
      depth++;
      run = 0;
    } else if (isEnd(t)) {
      depth--;
      run = 0;
    } else run = depth === 0 ? run + 1 : 0;
    if (depth === 0 && run >= d) {
      let match = true;
      const n = arg.t.length;
      for (let q = 0; q < d && match; q++) match = arg.t[n - d + q] === delim[q];
      if (match) {
        arg.t.length = n - d;
        arg.at.length = n - d;
        stripBraces(arg);
        return true;
      }
    }
  }
}

/** `{...}` as a whole argument loses its braces (The TeXbook, p. 203). */
function stripBraces(arg: TokenList): void {
  const n = arg.t.length;
  if (n < 2 || !isBegin(arg.t[0]) || !isEnd(arg.t[n - 1])) return;
  let depth = 0;
  for (let q = 0; q < n - 1; q++) {
    if (isBegin(arg.t[q])) depth++;
    else if (isEnd(arg.t[q])) depth--;
    if (depth === 0) return; // the first group closes before the end: `{a}b{c}`
  }
  arg.t = arg.t.slice(1, n - 1);
  arg.at = arg.at.slice(1, n - 1);
}
