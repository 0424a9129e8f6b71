/**
 * Definitions in a document: `\def` and its kin, `\let`, LaTeX's `\newcommand` family and
 * `\newenvironment`. The manual's path idioms (`\def\stroke{...}`, `\let\newpath=\relax`) set
 * the reader's state, as the package's `\stroke` and `\newpath` mean; every other definition
 * becomes a macro that the reader expands where it is used.
 */
import { readNewpathBody, readStrokeBody } from './idioms.js';
import type { Expander } from './expander.js';
import type { Meaning } from './meanings.js';
import { readDef, readNewcommand } from './macro-definition.js';
import type { Pos, ReaderState } from './reader-state.js';
import { EOF } from './input.js';
import { CAT_OTHER, CAT_SPACE, catOf, charToken, isCs, showTokens } from './tokens.js';
import { readArgument, copyList } from './unexpanded.js';

/** What a definition needs of the reader. */
export interface DefinitionContext {
  readonly ex: Expander;
  readonly state: ReaderState;
  setState(patch: Partial<ReaderState>): void;
  /** Whether a picture is being read (definitions there are kept, but said). */
  readonly inPicture: boolean;
  /** Tokens at which a runaway definition stops (`\endPSpicture` in a picture). */
  readonly stop: (t: number) => boolean;
}

const EQUALS = charToken(CAT_OTHER, 61);
const IDIOMS = new Set(['stroke', 'newpath']);

/** `\def`, `\gdef`, `\edef`, `\xdef` at `at`, with the prefixes read before it. */
export function define(r: DefinitionContext, kind: string, at: Pos, global: boolean, long: boolean): void {
  const ex = r.ex;
  const t = ex.input.next();
  const name = isCs(t) ? ex.name(t) : '';
  ex.back(t);
  if (IDIOMS.has(name)) return defineIdiom(r, kind, name, at);
  const m = readDef(ex, kind, at, long, r.stop);
  if (!m) return;
  ex.define(m.name, { kind: 'macro', macro: m }, global || kind === 'gdef' || kind === 'xdef');
}

/** `\def\stroke{...}` or `\def\newpath{...}`: one of the manual's idioms, or a warning. */
function defineIdiom(r: DefinitionContext, kind: string, name: string, at: Pos): void {
  const ex = r.ex;
  const m = readDef(ex, kind, at, true, r.stop);
  if (!m) return;
  const body = showTokens(m.body, ex.input.names);
  if (m.params > 0) {
    ex.report.warn(`\\${kind}\\${name} with parameters is not understood; ignored`, at);
  } else if (name === 'stroke') {
    const s = readStrokeBody(body);
    if (s) r.setState({ fill: s.fill, stroke: s.stroke });
    else
      ex.report.warn(
        `\\${kind}\\stroke{${body.trim()}} is not one of the fill and stroke idioms; the curves are drawn as before`,
        at,
      );
  } else {
    const s = readNewpathBody(body);
    if (s !== null) r.setState({ newpath: s });
    else ex.report.warn(`\\${kind}\\newpath{${body.trim()}} is not understood; ignored`, at);
  }
}

/** `\let\a=\b` (and `\let\a=b`, `\let\a\b`); `\stroke` and `\newpath` only to `\relax`. */
export function letCommand(r: DefinitionContext, at: Pos, global: boolean): void {
  const ex = r.ex;
  const inp = ex.input;
  const cs = inp.next();
  if (!isCs(cs)) {
    ex.back(cs);
    return;
  }
  const name = ex.name(cs);
  // <optional spaces><optional => <one optional space>
  let t = inp.next();
  while (t !== EOF && !isCs(t) && catOf(t) === CAT_SPACE) t = inp.next();
  if (t === EQUALS) {
    t = inp.next();
    if (t !== EOF && !isCs(t) && catOf(t) === CAT_SPACE) t = inp.next();
  }
  if (t === EOF) return;
  if (IDIOMS.has(name)) {
    if (isCs(t) && ex.name(t) === 'relax')
      r.setState(name === 'stroke' ? { fill: null, stroke: false } : { newpath: false });
    else
      ex.report.warn(
        `\\let\\${name}${isCs(t) ? `=\\${ex.name(t)}` : ' to something other than \\relax'} is not understood (only \\relax is); ignored`,
        at,
      );
    return;
  }
  let m: Meaning | undefined;
  if (isCs(t)) m = ex.meaning(t) ?? { kind: 'command', t };
  else m = { kind: 'char', t };
  ex.define(name, m, global);
}

/** `\newcommand` and its kin (`\renewcommand`, `\providecommand`, `\DeclareRobustCommand`). */
export function newcommand(r: DefinitionContext, kind: string, at: Pos): void {
  const ex = r.ex;
  const m = readNewcommand(ex, kind, at, r.stop);
  if (!m) return;
  const defined = ex.meaning(ex.input.names.token(m.name)) !== undefined;
  if (kind === 'providecommand' && defined) return;
  if (kind === 'newcommand' && defined) {
    ex.report.error(
      `\\newcommand\\${m.name}: \\${m.name} is already defined (LaTeX stops here); the first definition stays`,
      at,
    );
    return;
  }
  ex.define(m.name, { kind: 'macro', macro: m }, false);
}

/** `\newenvironment{name}[n][default]{begin}{end}`: the macros `\name` and `\endname`. */
export function newenvironment(r: DefinitionContext, kind: string, at: Pos): void {
  const ex = r.ex;
  const inp = ex.input;
  const g = readArgument(ex.input, null);
  if (!g) {
    ex.report.error(`\\${kind}: expected {environment name}`, at);
    return;
  }
  const name = showTokens(g.t, inp.names, g.from, g.to).trim();
  // the rest reads as \newcommand{\name}[n][default]{begin}, then {end}
  inp.pushOne(inp.names.token(name), g.start, inp.origin);
  const begin = readNewcommand(ex, kind, at, r.stop);
  const end = readArgument(ex.input, r.stop);
  if (!begin || !end) {
    ex.report.error(`\\${kind}{${name}}: expected {begin code}{end code}`, at);
    return;
  }
  ex.define(name, { kind: 'macro', macro: begin }, false);
  const body = copyList(end);
  ex.define(
    'end' + name,
    {
      kind: 'macro',
      macro: {
        ...begin,
        name: 'end' + name,
        params: 0,
        pattern: [],
        optional: null,
        body: body.t,
        bodyAt: body.at,
        bodyStart: end.start,
        bodyEnd: end.end,
      },
    },
    false,
  );
}

/**
 * `\newif\ifname`: the switch `\ifname` (false at first), and `\nametrue`, `\namefalse`, which
 * `\let` it to `\iftrue` or `\iffalse`, as plain TeX and LaTeX define them.
 */
export function newif(r: DefinitionContext, at: Pos): void {
  const ex = r.ex;
  const t = ex.input.next();
  const name = isCs(t) ? ex.name(t) : '';
  if (!name.startsWith('if') || name.length < 3) {
    ex.report.error(`\\newif: expected \\if<name>, got ${isCs(t) ? '\\' + name : 'no control sequence'}`, at);
    if (!isCs(t)) ex.back(t);
    return;
  }
  const names = ex.input.names;
  const [ifTrue, ifFalse, let_] = [names.token('iftrue'), names.token('iffalse'), names.token('let')];
  ex.define(name, { kind: 'command', t: ifFalse }, false);
  const defAt = typeof at === 'number' ? at : at.at;
  for (const [word, value] of [
    ['true', ifTrue],
    ['false', ifFalse],
  ] as const) {
    const body = [let_, t, value];
    ex.define(
      name.slice(2) + word,
      {
        kind: 'macro',
        macro: {
          name: name.slice(2) + word,
          params: 0,
          pattern: [],
          body,
          bodyAt: body.map(() => defAt),
          optional: null,
          long: false,
          defAt,
          bodyStart: -1,
          bodyEnd: -1,
          builtin: true,
        },
      },
      false,
    );
  }
}
