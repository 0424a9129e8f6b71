/**
 * Reading a document's macro definitions into `Macro`s: `\def` and its kin (parameter text
 * with `#1`..`#9`, delimited parameters too; `\edef` expands its body at once) and LaTeX's
 * `\newcommand` family with an optional first argument (The TeXbook, ch. 20; LaTeX's
 * `\newcommand[n][default]`). Their use is macro-expansion.ts.
 */
import type { Expander } from './expander.js';
import type { Macro } from './meanings.js';
import { EOF } from './input.js';
import type { Pos } from './reader-state.js';
import {
  CAT_BEGIN,
  CAT_END,
  CAT_OTHER,
  CAT_PARAM,
  END_OF_ARG,
  PARAM_BASE,
  charToken,
  codeOf,
  isCat,
  isCs,
  type TokenList,
} from './tokens.js';
import { readArgument, readGroupTokens } from './unexpanded.js';

export const LBRACKET = charToken(CAT_OTHER, 91);
const RBRACKET = charToken(CAT_OTHER, 93);
const STAR = charToken(CAT_OTHER, 42);
/** Parameter text longer than this without a `{` is no definition (a bounded scan stays linear). */
const MAX_PARAMETER_TEXT = 256;
/** The longest body an `\edef` keeps. */
const MAX_EDEF_BODY = 1_000_000;

/** 1..9 for the digit token `t` (category 12), else -1. */
function digitOf(t: number): number {
  const c = codeOf(t);
  return isCat(t, CAT_OTHER) && c >= 49 && c <= 57 ? c - 48 : -1;
}

/**
 * A body `arenaT[from..to)` (offsets `arenaAt`) as the macro keeps it: `#n` (n up to `params`) becomes
 * the parameter token `PARAM_BASE + n`, `##` one `#`. Null for a `#` followed by anything else.
 */
function bodyOf(
  arenaT: readonly number[],
  arenaAt: readonly number[],
  from: number,
  to: number,
  params: number,
): TokenList | null {
  const t: number[] = [];
  const at: number[] = [];
  for (let k = from; k < to; k++) {
    const tok = arenaT[k];
    if (isCat(tok, CAT_PARAM) && k + 1 < to) {
      const next = arenaT[k + 1];
      const d = digitOf(next);
      if (d > 0 && d <= params) {
        t.push(PARAM_BASE + d);
        at.push(arenaAt[k]);
        k++;
        continue;
      }
      if (isCat(next, CAT_PARAM)) {
        // ## in a body is one # in the expansion (a parameter of a macro it defines)
        t.push(next);
        at.push(arenaAt[k]);
        k++;
        continue;
      }
      return null;
    }
    t.push(tok);
    at.push(arenaAt[k]);
  }
  return { t, at };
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
  const taken = ex.taken;
  taken.begin();
  const pattern: number[] = [];
  let params = 0;
  for (;;) {
    const t = taken.next();
    if (taken.length > MAX_PARAMETER_TEXT) {
      // TeX would read on to the next {; the tokens read are dropped, so the reading stays linear
      ex.report.warn(
        `\\${kind}\\${name}: no {definition} follows (the ${MAX_PARAMETER_TEXT} tokens after it are skipped)`,
        at,
      );
      return null;
    }
    if (t === EOF || t === END_OF_ARG || isCat(t, CAT_END) || (isCs(t) && stop(t))) {
      ex.report.warn(`\\${kind}\\${name}: no {definition} follows`, at);
      taken.giveBack();
      return null;
    }
    if (isCat(t, CAT_BEGIN)) break;
    if (isCat(t, CAT_PARAM)) {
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
  const from = inp.arenaTop;
  if (!readGroupTokens(ex.input, stop)) {
    ex.report.error(
      `\\${kind}\\${name}: runaway definition: no } before the end of the ${inp.depth ? 'argument' : 'input'}`,
      at,
    );
    return null;
  }
  const bodyEnd = inp.at;
  const body = bodyOf(inp.arenaT, inp.arenaAt, from, inp.arenaTop, params);
  if (!body) {
    ex.report.error(`\\${kind}\\${name}: illegal parameter number in the definition (it has ${params})`, at);
    return null;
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
    if (t.length > MAX_EDEF_BODY) {
      ex.report.error(`\\edef\\${m.name}: the expanded body is longer than 10^6 tokens; it is cut there`, at);
      for (let rest = inp.next(); rest !== END_OF_ARG && rest !== EOF; rest = inp.next());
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
  if (t === STAR) {
    long = false;
    t = inp.next();
  }
  let cs = t;
  if (isCat(t, CAT_BEGIN)) {
    const from = inp.arenaTop;
    readGroupTokens(ex.input, stop);
    cs = inp.arenaTop - from === 1 ? inp.arenaT[from] : -1;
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
  if (p === LBRACKET) {
    const from = inp.arenaTop;
    if (!readBracketed(ex, kind, at)) return null;
    optional = { t: inp.arenaT.slice(from, inp.arenaTop), at: inp.arenaAt.slice(from, inp.arenaTop) };
  } else ex.back(p);
  const arg = readArgument(ex.input, stop);
  if (!arg) {
    ex.report.error(`\\${kind}\\${name}: expected {definition}`, at);
    return null;
  }
  const body = bodyOf(arg.t, arg.at, arg.from, arg.to, params);
  if (!body) {
    ex.report.error(`\\${kind}\\${name}: illegal parameter number in the definition (it has ${params})`, at);
    return null;
  }
  const pattern: number[] = [];
  for (let k = optional ? 2 : 1; k <= params; k++) pattern.push(PARAM_BASE + k);
  return {
    name,
    params,
    pattern,
    body: body.t,
    bodyAt: body.at,
    optional,
    long,
    defAt: typeof at === 'number' ? at : at.at,
    bodyStart: arg.start,
    bodyEnd: arg.end,
  };
}

/** `[n]` after `\newcommand\name`: the number of parameters (0 when absent), -1 on a fault. */
function optionalNumber(ex: Expander, kind: string, name: string, at: Pos): number {
  ex.skipSpaces(false);
  const inp = ex.input;
  const t = inp.next();
  if (t !== LBRACKET) {
    ex.back(t);
    return 0;
  }
  const from = inp.arenaTop;
  let text = '';
  if (readBracketed(ex, kind, at)) {
    for (let k = from; k < inp.arenaTop; k++) text += String.fromCharCode(codeOf(inp.arenaT[k]));
  }
  const n = /^\s*[0-9]\s*$/.test(text) ? Number(text) : NaN;
  if (!(n >= 0 && n <= 9)) {
    ex.report.error(`\\${kind}\\${name}: the number of arguments must be 0 to 9, got [${text}]`, at);
    return -1;
  }
  return n;
}

/**
 * The tokens up to the `]` at brace depth 0 (the `[` read), appended to the arena; false
 * (reported) at a runaway.
 */
export function readBracketed(ex: Expander, kind: string, at: Pos): boolean {
  const inp = ex.input;
  let depth = 0;
  for (;;) {
    const t = inp.next();
    if (t === EOF || t === END_OF_ARG) {
      ex.back(t);
      ex.report.error(`\\${kind}: no ] closes the [`, at);
      return false;
    }
    if (t === RBRACKET && depth === 0) return true;
    if (isCat(t, CAT_BEGIN)) depth++;
    else if (isCat(t, CAT_END)) depth--;
    inp.append(t, inp.at);
  }
}
