/**
 * TeX's expansion (The TeXbook, ch. 20) over the input stack: the meanings of control
 * sequences (a document's macros, registers, `\let` copies; anything else is one of our
 * commands or unknown), the expandable primitives (`\expandafter`, `\csname`, `\the`,
 * `\number`, `\string`, `\noexpand`), arguments as TeX's undelimited parameters take them, and
 * the budget that bounds an expansion.
 */
import type { Dimen } from '../figure/types.js';
import type { Origin, Pos } from './reader-state.js';
import { EOF, Input } from './input.js';
import { Scope } from './scope.js';
import { Taken } from './unexpanded.js';
import type { Macro, Meaning, OpenConditional, Report } from './meanings.js';
import {
  CAT_OTHER,
  CAT_SPACE,
  CS_BASE,
  END_OF_ARG,
  LBRACE_TOKEN,
  RBRACE_TOKEN,
  SPACE,
  catOf,
  charToken,
  codeOf,
  isCs,
} from './tokens.js';

/** The parts of expansion that live in their own files, handed to the expander. */
export interface ExpansionHooks {
  expandMacro(ex: Expander, m: Macro, at: Pos): void;
  /** `\the`: the text of the quantity that follows. */
  the(ex: Expander, at: Pos): string;
  scanInt(ex: Expander, at: Pos): number;
  /** A conditional, `\else`, `\or` or `\fi` (its primitive's name), read at `at`. */
  conditional(ex: Expander, name: string, at: Pos): void;
  /** Whether a control sequence the document gave no meaning is one of TeX's or the reader's (`\relax`, `\PSline`). */
  isPrimitive(t: number): boolean;
}

/** The expandable primitives, by what expanding them does. */
const EXPANDABLE: Readonly<Record<string, number>> = {
  expandafter: 1,
  csname: 2,
  the: 3,
  showthe: 3,
  number: 4,
  romannumeral: 5,
  string: 6,
  noexpand: 7,
};
/** The code of a conditional (`\ifx`, ...) or a word ending a branch in `EXPANDABLE`'s table. */
const CONDITIONAL = 8;

/** Tokens one outermost expansion may produce before it is stopped as endless. */
export const EXPANSION_BUDGET = 1_000_000;
/** Token lists that may be pending at once (TeX's input stack holds a few thousand). */
export const MAX_DEPTH = 5000;

/** @internal */
export class Expander {
  readonly input: Input;
  readonly scope = new Scope();
  /** The recorder of tokens that may be given back (see `Taken`). */
  readonly taken: Taken;
  /** Tokens produced by the outermost expansion under way, and by all of them. */
  private used = 0;
  private total = 0;
  private readonly totalBudget: number;
  /** Set when an expansion ran out of budget: the input after it is read from the source. */
  exhausted = false;
  /** Whether the document is LaTeX (`\documentclass`): the layout parameters' assumed values. */
  latex = false;
  /** The layout parameters whose assumed value was said. */
  readonly assumed = new Set<string>();
  /** The package's registers (`\PSunit`, ...), which live in the reader's state. */
  psDimen: (name: string) => Dimen | null = () => null;
  /** Macros and registers read since the last `takeThrough()`, for the picture's note. */
  through: string[] = [];
  /** Whether a picture is being read (set by the reader): a fault of evaluation is an error there. */
  inPicture = false;
  /** Faults of evaluation met outside pictures (not reported), and the last one's message. */
  faults = 0;
  lastFault = '';
  /** The conditionals open, innermost last. */
  readonly conditions: OpenConditional[] = [];
  /** How many were open when the outermost expansion under way began (an endless one is cut back to it). */
  private conditionsBase = 0;
  /** What each control sequence does when expanded, by index: `EXPANDABLE`'s codes (0: a macro or nothing). */
  private readonly expandable: number[] = [];

  constructor(
    src: string,
    readonly report: Report,
    private readonly hooks: ExpansionHooks,
    conditionalNames: readonly string[],
  ) {
    this.input = new Input(src);
    this.taken = new Taken(this.input);
    this.totalBudget = 10 * EXPANSION_BUDGET + 20 * src.length;
    // the few macros of plain TeX and LaTeX that documents' own macros build on
    const names = this.input.names;
    const builtin = (name: string, body: number[]): void =>
      this.scope.setMeaning(names.token(name) - CS_BASE, {
        kind: 'macro',
        macro: {
          name,
          params: 0,
          pattern: [],
          body,
          bodyAt: body.map(() => 0),
          optional: null,
          long: false,
          defAt: 0,
          bodyStart: -1,
          bodyEnd: -1,
          builtin: true,
        },
      });
    builtin('space', [SPACE]);
    builtin('empty', []);
    builtin('@empty', []);
    for (const [name, code] of Object.entries(EXPANDABLE)) this.expandable[names.token(name) - CS_BASE] = code;
    for (const name of conditionalNames) this.expandable[names.token(name) - CS_BASE] = CONDITIONAL;
    this.scope.setMeaning(names.token('bgroup') - CS_BASE, { kind: 'char', t: LBRACE_TOKEN });
    this.scope.setMeaning(names.token('egroup') - CS_BASE, { kind: 'char', t: RBRACE_TOKEN });
  }

  /** The position of the token read last. */
  pos(): Pos {
    const inp = this.input;
    return inp.origin ? { at: inp.at, origin: inp.origin } : inp.at;
  }

  /** The position of offset `at` in the expansion `origin` (null: the source). */
  posAt(at: number, origin: Origin | null): Pos {
    return origin ? { at, origin } : at;
  }

  name(t: number): string {
    return this.input.names.name(t);
  }

  /** The document's meaning of a control sequence token, if it gave one. */
  meaning(t: number): Meaning | undefined {
    return this.scope.meaning(t - CS_BASE) as Meaning | undefined;
  }

  define(name: string, m: Meaning | undefined, global: boolean): void {
    this.scope.setMeaning(this.input.names.token(name) - CS_BASE, m, global);
  }

  /**
   * Counts `n` tokens against the budget of the expansion under way; false (reported, and the
   * pending input dropped) when it is spent.
   */
  charge(n: number, m: Macro, at: Pos): boolean {
    // a use read from the source begins an outermost expansion (a tail call leaves no list pending)
    if (typeof at === 'number') {
      this.used = 0;
      this.conditionsBase = this.conditions.length;
    }
    this.used += n;
    this.total += n;
    if (this.used <= EXPANSION_BUDGET && this.total <= this.totalBudget && this.input.depth < MAX_DEPTH) return true;
    const why =
      this.input.depth >= MAX_DEPTH
        ? `nests more than ${MAX_DEPTH} expansions deep`
        : `produced more than ${this.used > EXPANSION_BUDGET ? '10^6 tokens' : `${this.totalBudget} tokens in all`}`;
    this.report.error(
      `\\${m.name}: the expansion ${why} (an endless recursion?); it is stopped here, and later uses of \\${m.name} are skipped`,
      at,
    );
    m.runaway = true;
    this.input.clear();
    // the \fi of conditionals the dropped lists opened will never come
    this.conditions.length = Math.min(this.conditions.length, this.conditionsBase);
    this.exhausted = true;
    this.used = 0;
    return false;
  }

  /**
   * A quantity that could not be evaluated (an unknown one, a missing number): an error in a
   * picture, which it would draw wrong; outside one it is TeX's business (a document reads
   * `\the\year`, which the reader does not know), counted but not said: a register set from it
   * holds a value the reader does not know, said where a picture uses it.
   */
  fault(message: string, at: Pos): void {
    if (this.inPicture) this.report.error(message, at);
    else {
      this.faults++;
      this.lastFault = message;
    }
  }

  /** Notes that the reading went through a document's macro or register. */
  noteThrough(name: string): void {
    if (this.through.length < 64 && !this.through.includes(name)) this.through.push(name);
  }

  /**
   * Expands `t` (just read, at `at`) once if it is expandable: a macro or an expandable
   * primitive. Returns false, reading nothing more, when it is not.
   */
  expandOnce(t: number, at: Pos): boolean {
    if (!isCs(t)) return false;
    const written = t;
    const m = this.meaning(t);
    if (m) {
      if (m.kind === 'macro') {
        this.expandMacro(m.macro, at);
        return true;
      }
      // a primitive under another name (\let\ea=\expandafter, \newif's switches)
      if (m.kind !== 'command') return false;
      t = m.t;
    }
    const inp = this.input;
    switch (this.expandable[t - CS_BASE]) {
      case 1: {
        // \expandafter
        const a = inp.next();
        const aAt = inp.at,
          aOrigin = inp.origin;
        const b = inp.next();
        const bPos = this.pos();
        const bAt = inp.at,
          bOrigin = inp.origin;
        if (!this.expandOnce(b, bPos)) inp.back(b, bAt, bOrigin);
        inp.pushOne(a, aAt, aOrigin);
        return true;
      }
      case 2:
        this.csname(at);
        return true;
      case 3:
        this.pushChars(this.hooks.the(this, at), at);
        return true;
      case 4:
        this.pushChars(String(this.hooks.scanInt(this, at)), at);
        return true;
      case 5:
        this.pushChars(roman(this.hooks.scanInt(this, at)), at);
        return true;
      case 6: {
        // \string
        const s = inp.next();
        if (s === EOF) return true;
        this.pushChars(isCs(s) ? '\\' + this.name(s) : String.fromCharCode(codeOf(s)), at);
        return true;
      }
      case 7: {
        // \noexpand: the next token is not expanded: as TeX, a macro so marked acts as \relax here
        const s = inp.next();
        if (s !== EOF && !(isCs(s) && this.meaning(s)?.kind === 'macro')) inp.back(s, inp.at, null);
        return true;
      }
      case CONDITIONAL: {
        const name = this.name(t);
        // a picture drawn by a test is written back as drawn, without the test: its note says so
        if (name !== 'else' && name !== 'fi' && name !== 'or') this.noteThrough(this.name(written));
        this.hooks.conditional(this, name, at);
        return true;
      }
    }
    return false;
  }

  /** Whether a control sequence with no meaning of the document's is one of TeX's or the reader's. */
  isPrimitive(t: number): boolean {
    return this.expandable[t - CS_BASE] !== undefined || this.hooks.isPrimitive(t);
  }

  /** Expands a use of the macro `m` at `at`. */
  expandMacro(m: Macro, at: Pos): void {
    if (!m.builtin) this.noteThrough(m.name);
    this.hooks.expandMacro(this, m, at);
  }

  /** The next token, with everything expandable before it expanded. */
  nextExpanded(): number {
    for (;;) {
      const t = this.input.next();
      if (t === EOF || !isCs(t)) return t;
      if (!this.expandOnce(t, this.pos())) return t;
    }
  }

  /** Puts back the token read last (by `next` or `nextExpanded`). */
  back(t: number): void {
    this.input.back(t, this.input.at, this.input.origin);
  }

  /** `\csname ... \endcsname`: the control sequence of the characters between. */
  private csname(at: Pos): void {
    let name = '';
    for (;;) {
      const t = this.nextExpanded();
      if (t === EOF || t === END_OF_ARG) {
        this.report.error('\\csname: missing \\endcsname', at);
        if (t === END_OF_ARG) this.back(t);
        return;
      }
      if (isCs(t)) {
        if (this.name(t) === 'endcsname') break;
        this.report.error(`\\csname: \\${this.name(t)} cannot be part of a name; missing \\endcsname inserted`, at);
        this.back(t);
        break;
      }
      name += String.fromCharCode(codeOf(t));
    }
    const cs = this.input.names.token(name);
    this.noteThrough('csname');
    this.input.pushOne(cs, typeof at === 'number' ? at : at.at, typeof at === 'number' ? null : at.origin);
  }

  /** Pushes the characters of `s` as TeX's `\the` makes them (category 12, spaces 10). */
  private pushChars(s: string, at: Pos): void {
    const inp = this.input;
    const off = typeof at === 'number' ? at : at.at;
    const from = inp.arenaTop;
    for (let k = 0; k < s.length; k++) {
      const c = s.charCodeAt(k);
      inp.append(c === 32 ? SPACE : charToken(CAT_OTHER, c), off);
    }
    inp.pushArena(from, inp.arenaTop, typeof at === 'number' ? null : at.origin);
  }

  /** Skips space tokens (expanded), as TeX does before a keyword or an undelimited argument. */
  skipSpaces(expand: boolean): void {
    for (;;) {
      const t = expand ? this.nextExpanded() : this.input.next();
      if (t === SPACE || (t !== EOF && !isCs(t) && catOf(t) === CAT_SPACE)) continue;
      this.back(t);
      return;
    }
  }

  /**
   * The origin of an expansion of `m` used at `at` (its outermost use is the one in the
   * source). A recursion that uses the same macro again at the same place shares one object.
   */
  originOf(m: Macro, at: Pos): Origin {
    const useAt = typeof at === 'number' ? at : at.origin.useAt;
    const o = this.lastOrigin;
    if (o && this.lastMacro === m && o.useAt === useAt) return o;
    this.lastMacro = m;
    return (this.lastOrigin = { name: m.name, defAt: m.defAt, bodyStart: m.bodyStart, bodyEnd: m.bodyEnd, useAt });
  }
  private lastOrigin: Origin | null = null;
  private lastMacro: Macro | null = null;
}

/** TeX's `\romannumeral`: lower-case roman numerals, nothing for n <= 0. */
function roman(n: number): string {
  const digits: ReadonlyArray<readonly [number, string]> = [
    [1000, 'm'],
    [900, 'cm'],
    [500, 'd'],
    [400, 'cd'],
    [100, 'c'],
    [90, 'xc'],
    [50, 'l'],
    [40, 'xl'],
    [10, 'x'],
    [9, 'ix'],
    [5, 'v'],
    [4, 'iv'],
    [1, 'i'],
  ];
  let out = '';
  for (const [v, s] of digits) for (; n >= v; n -= v) out += s;
  return out;
}
