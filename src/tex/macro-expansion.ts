/**
 * The expansion of a use of a document's macro: its arguments matched exactly as TeX matches
 * them (The TeXbook, ch. 20: an undelimited argument is one token or a braced group, a
 * delimited one runs to the first delimiter at brace depth 0 with one outer brace pair
 * stripped; LaTeX's optional first argument in brackets), then its body with the arguments
 * put in, pushed as input. Arguments and the result live in the input's arena, so a use
 * allocates nothing.
 */
import type { Expander } from './expander.js';
import type { Macro } from './meanings.js';
import { EOF } from './input.js';
import type { Pos } from './reader-state.js';
import { LBRACKET, readBracketed } from './macro-definition.js';
import { CAT_BEGIN, CAT_END, END_OF_ARG, PARAM_BASE, isCat, isCs, isSpaceToken } from './tokens.js';

/**
 * Where each argument of the use being read lies in the arena (argument k at index k, from 1).
 * Shared: reading arguments expands nothing, so no other use is read before these are used.
 */
const argFrom = new Int32Array(10);
const argTo = new Int32Array(10);

/**
 * Expands the use of macro `m` (its name read at `at`): reads the arguments, puts them into
 * the body and pushes the result. A use that does not match, or whose argument runs away, is
 * reported and its tokens are read again as they are.
 */
export function expandMacro(ex: Expander, m: Macro, at: Pos, stop: (t: number) => boolean): void {
  if (m.runaway) return; // its expansion ran out of budget once (reported): it now does nothing
  const inp = ex.input;
  if (m.params === 0 && m.pattern.length === 0) {
    // no arguments: the body itself is the expansion (token lists are never changed in place)
    if (ex.charge(m.body.length + 1, m, at)) inp.push(m.body, m.bodyAt, ex.originOf(m, at));
    return;
  }
  const taken = ex.taken;
  taken.begin();
  let n = 0;
  if (m.optional) {
    const t = nextNonSpace(ex);
    n = 1;
    argFrom[1] = inp.arenaTop;
    if (t === LBRACKET) {
      if (!readBracketed(ex, m.name, at)) return taken.giveBack();
    } else {
      taken.unread(t);
      inp.appendAll(m.optional.t, m.optional.at);
    }
    argTo[1] = inp.arenaTop;
  }
  const p = m.pattern;
  let k = 0;
  while (k < p.length && p[k] < PARAM_BASE + 1) {
    if (taken.next() !== p[k]) return fail(ex, m, at, `use of \\${m.name} does not match its definition`);
    k++;
  }
  while (k < p.length) {
    k++; // the #n marker
    let e = k;
    while (e < p.length && !(p[e] > PARAM_BASE && p[e] < END_OF_ARG)) e++;
    n++;
    argFrom[n] = inp.arenaTop;
    if (e === k) {
      const t = nextNonSpace(ex);
      if (t === EOF || t === END_OF_ARG || isCat(t, CAT_END) || (isCs(t) && stop(t)))
        return fail(ex, m, at, `missing argument ${n}`);
      if (t === inp.par && !m.long) return fail(ex, m, at, 'a paragraph ended before its argument was complete');
      if (isCat(t, CAT_BEGIN)) {
        if (!group(ex, m.long, stop)) return fail(ex, m, at, `runaway argument ${n}`);
      } else inp.append(t, inp.at);
      argTo[n] = inp.arenaTop;
    } else if (!delimited(ex, p, k, e, m.long, stop)) {
      return fail(ex, m, at, `runaway argument ${n}: its delimiter never comes`);
    } else stripBraces(ex, n);
    k = e;
  }
  const body = m.body;
  let count = 0;
  for (let b = 0; b < body.length; b++) {
    const tok = body[b];
    count += tok > PARAM_BASE && tok < END_OF_ARG ? argTo[tok - PARAM_BASE] - argFrom[tok - PARAM_BASE] : 1;
  }
  if (!ex.charge(count + 1, m, at)) return;
  const from = inp.arenaTop;
  const { arenaT, arenaAt } = inp;
  for (let b = 0; b < body.length; b++) {
    const tok = body[b];
    if (tok > PARAM_BASE && tok < END_OF_ARG) {
      const a = tok - PARAM_BASE;
      for (let q = argFrom[a], end = argTo[a]; q < end; q++) inp.append(arenaT[q], arenaAt[q]);
    } else inp.append(tok, m.bodyAt[b]);
  }
  inp.pushArena(from, inp.arenaTop, ex.originOf(m, at));
}

/** A use of `m` that cannot be expanded: reported, and its tokens given back to be read as they are. */
function fail(ex: Expander, m: Macro, at: Pos, why: string): void {
  ex.report.error(`\\${m.name}: ${why}; it is not expanded`, at);
  ex.taken.giveBack();
}

/** The first token after the spaces before an undelimited argument (all recorded). */
function nextNonSpace(ex: Expander): number {
  const taken = ex.taken;
  for (;;) {
    const t = taken.next();
    if (!isSpaceToken(t)) return t;
  }
}

/** The rest of a group whose `{` was taken, appended to the arena; false at a runaway. */
function group(ex: Expander, long: boolean, stop: (t: number) => boolean): boolean {
  const inp = ex.input;
  const taken = ex.taken;
  let depth = 1;
  for (;;) {
    const t = taken.next();
    if (t === EOF || t === END_OF_ARG || (isCs(t) && stop(t)) || (t === inp.par && !long)) return false;
    if (isCat(t, CAT_END) && --depth === 0) return true;
    if (isCat(t, CAT_BEGIN)) depth++;
    inp.append(t, inp.at);
  }
}

/**
 * A delimited argument, up to the first occurrence of the delimiter `pattern[from..to)` at
 * brace depth 0, appended to the arena without the delimiter; false at a runaway.
 */
function delimited(
  ex: Expander,
  pattern: readonly number[],
  from: number,
  to: number,
  long: boolean,
  stop: (t: number) => boolean,
): boolean {
  const inp = ex.input;
  const taken = ex.taken;
  const d = to - from;
  let depth = 0;
  let run = 0;
  for (;;) {
    const t = taken.next();
    if (t === EOF || t === END_OF_ARG || (isCs(t) && stop(t)) || (t === inp.par && !long && depth >= 0)) return false;
    inp.append(t, inp.at);
    if (isCat(t, CAT_BEGIN)) {
      depth++;
      run = 0;
    } else if (isCat(t, CAT_END)) {
      depth--;
      run = 0;
    } else run = depth === 0 ? run + 1 : 0;
    if (depth === 0 && run >= d) {
      const end = inp.arenaTop;
      let match = true;
      for (let q = 0; q < d && match; q++) match = inp.arenaT[end - d + q] === pattern[from + q];
      if (match) {
        inp.arenaTop = end - d;
        return true;
      }
    }
  }
}

/** `{...}` as a whole delimited argument `n` loses its braces (The TeXbook, p. 203). */
function stripBraces(ex: Expander, n: number): void {
  const t = ex.input.arenaT;
  const from = argFrom[n];
  const to = ex.input.arenaTop;
  argTo[n] = to;
  if (to - from < 2 || !isCat(t[from], CAT_BEGIN) || !isCat(t[to - 1], CAT_END)) return;
  let depth = 0;
  for (let q = from; q < to - 1; q++) {
    if (isCat(t[q], CAT_BEGIN)) depth++;
    else if (isCat(t[q], CAT_END)) depth--;
    if (depth === 0) return; // the first group closes before the end: `{a}b{c}`
  }
  argFrom[n] = from + 1;
  argTo[n] = to - 1;
}
