/**
 * TeX's input stack (The TeXbook, ch. 8 and 20): the source, read by a lexer with TeX's three
 * states (new line, mid line, skipping blanks), under a stack of token lists that expansions
 * push. A token read from a list carries the list's `Origin`, so a diagnostic inside an
 * expansion can name both the use and the definition.
 *
 * Nothing here allocates per token. The lists an expansion makes (arguments, a macro's body
 * with its arguments put in, tokens given back) are appended to one arena, two parallel arrays
 * of token and source offset that are emptied when the reader is back in the source (`release`,
 * called by the main loop only, when no list is pending and nothing holds a range of it). A
 * list pushed when no pending list lies in the arena and no reader holds a range of it
 * (`holds`) is moved to the arena's start: a macro that ends by using itself with arguments
 * (`\def\b#1{#1#1}\b\b`) then runs in the arena's first tokens, as TeX frees a list once read,
 * instead of growing it by its whole expansion. A macro's body keeps arrays of its own. The
 * stack's frames are objects kept for reuse.
 */
import type { Origin } from './reader-state.js';
import { CAT_BEGIN, CAT_END, CAT_LETTER, CS_BASE, END_OF_ARG, Names, SPACE, catcode, charToken } from './tokens.js';

/** The lexer's state: at a line's start, in the middle of one, or skipping blanks after a word. */
export const NEW_LINE = 0,
  MID_LINE = 1,
  SKIP_BLANKS = 2;

/** No more input. */
export const EOF = -1;

/** A token list being read: `t[i..end)` with the source offsets `at`, from an expansion `origin`. */
interface Frame {
  t: number[];
  at: number[];
  i: number;
  end: number;
  origin: Origin | null;
  /** This frame's own one-token arrays, for a token put back or an end marker. */
  readonly oneT: number[];
  readonly oneAt: number[];
}

/** @internal */
export class Input {
  readonly names = new Names();
  readonly n: number;
  /** Offset of the next character of the source to lex. */
  pos = 0;
  state = MID_LINE;
  /** Whether `@` is a letter (`\makeatletter`). */
  atLetter = false;
  /** The frames in use are `frames[0 .. top)`; those above are kept for reuse. */
  private readonly frames: Frame[] = [];
  private top = 0;
  /** The frame the last token came from (null: the source), so `back` can step back in it. */
  private last: Frame | null = null;
  /** The source offset and expansion of the token `next` returned last. */
  at = 0;
  origin: Origin | null = null;
  /** Where the last token lexed from the source began, and the lexer's state before it. */
  private undoPos = -1;
  private undoState = MID_LINE;
  readonly par: number;
  /** The arena: tokens and their offsets; `arenaTop` is its length in use. */
  readonly arenaT: number[] = [];
  readonly arenaAt: number[] = [];
  arenaTop = 0;
  /**
   * Readers holding a range of the arena that is not a pending list (a point list whose items
   * are read one by one): while there are any, nothing in it is moved.
   */
  holds = 0;
  /** How many of the pending lists lie in the arena. */
  private arenaFrames = 0;

  constructor(readonly src: string) {
    this.n = src.length;
    this.par = this.names.token('par');
  }

  /** How many token lists are pending above the source (finished ones are dropped first). */
  get depth(): number {
    this.dropFinished();
    return this.top;
  }

  /** Drops the finished lists on top of the stack. */
  private dropFinished(): void {
    const fs = this.frames;
    while (this.top > 0 && fs[this.top - 1].i >= fs[this.top - 1].end) this.pop();
  }

  private pop(): void {
    if (this.frames[--this.top].t === this.arenaT) this.arenaFrames--;
  }

  /** The next token (not expanded), or EOF. */
  next(): number {
    const fs = this.frames;
    while (this.top > 0) {
      const f = fs[this.top - 1];
      if (f.i < f.end) {
        this.at = f.at[f.i];
        this.origin = f.origin;
        this.undoPos = -1;
        this.last = f;
        return f.t[f.i++];
      }
      this.pop();
    }
    this.origin = null;
    this.last = null;
    return this.lex();
  }

  /** Puts a token read by `next` back, so `next` returns it again. */
  back(t: number, at: number, origin: Origin | null): void {
    if (t === EOF) return;
    const f = this.last;
    if (f && this.top > 0 && this.frames[this.top - 1] === f && f.i > 0 && f.t[f.i - 1] === t) {
      f.i--;
      return;
    }
    if (this.undoPos >= 0 && this.top === 0 && origin === null) {
      // the last token came from the source: un-lex it, so reading stays in the source
      this.pos = this.undoPos;
      this.state = this.undoState;
      this.undoPos = -1;
      return;
    }
    this.pushOne(t, at, origin);
  }

  /** Pushes one token to be read next. */
  pushOne(t: number, at: number, origin: Origin | null): void {
    const f = this.frame();
    f.oneT[0] = t;
    f.oneAt[0] = at;
    f.t = f.oneT;
    f.at = f.oneAt;
    f.i = 0;
    f.end = 1;
    f.origin = origin;
  }

  /** The group `skipGroupInList` found: `groupT[groupFrom..groupTo)`, offsets `groupAt`. */
  groupT: number[] = this.arenaT;
  groupAt: number[] = this.arenaAt;
  groupFrom = 0;
  groupTo = 0;

  /**
   * After a `{` read from a token list: when the balanced group it opens lies whole in that
   * list (its `}` there, no `stop` token inside), reads past it and returns true, the group's
   * tokens being `groupT[groupFrom..groupTo)`, so it is used where it lies rather than copied;
   * false, reading nothing, otherwise.
   */
  skipGroupInList(stop: ((t: number) => boolean) | null): boolean {
    const f = this.last;
    if (!f || this.top === 0 || this.frames[this.top - 1] !== f) return false;
    const t = f.t;
    let depth = 1;
    for (let k = f.i; k < f.end; k++) {
      const tok = t[k];
      if (tok < CS_BASE) {
        const cat = tok >> 21;
        if (cat === CAT_END) {
          if (--depth > 0) continue;
          this.groupT = t;
          this.groupAt = f.at;
          this.groupFrom = f.i;
          this.groupTo = k;
          f.i = k + 1;
          this.at = f.at[k];
          return true;
        }
        if (cat === CAT_BEGIN) depth++;
      } else if (tok >= END_OF_ARG || (stop && stop(tok))) return false;
    }
    return false;
  }

  /** Pushes `t[from..to)` (offsets `at`) to be read before everything else; the arrays are not copied. */
  push(t: number[], at: number[], origin: Origin | null, from = 0, to = t.length): void {
    if (to <= from) {
      this.undoPos = -1;
      this.last = null;
      return;
    }
    const f = this.frame();
    f.t = t;
    f.at = at;
    f.i = from;
    f.end = to;
    f.origin = origin;
    if (t === this.arenaT) this.arenaFrames++;
  }

  /**
   * Pushes the arena's tokens `[from, to)`, a list just built at its top. When nothing else in
   * the arena is pending or held, everything below the list is read and done with: the list
   * moves to the arena's start, so a chain of expansions reuses the same tokens' room.
   */
  pushArena(from: number, to: number, origin: Origin | null): void {
    this.dropFinished();
    if (from > 0 && to === this.arenaTop && this.arenaFrames === 0 && this.holds === 0) {
      const { arenaT, arenaAt } = this;
      for (let k = from; k < to; k++) {
        arenaT[k - from] = arenaT[k];
        arenaAt[k - from] = arenaAt[k];
      }
      to -= from;
      from = 0;
      this.arenaTop = to;
    }
    this.push(this.arenaT, this.arenaAt, origin, from, to);
  }

  /** Pushes the marker that ends an argument read as input, at `at`. */
  pushEnd(at: number, origin: Origin | null): void {
    this.pushOne(END_OF_ARG, at, origin);
  }

  /** A frame on top of the stack, reused when one is kept (a finished list is dropped first). */
  private frame(): Frame {
    this.undoPos = -1;
    this.last = null;
    const fs = this.frames;
    // a finished list is popped first, so a macro that ends by calling itself does not pile up
    this.dropFinished();
    if (this.top === fs.length) {
      const oneT = [0],
        oneAt = [0];
      fs.push({ t: oneT, at: oneAt, i: 0, end: 0, origin: null, oneT, oneAt });
    }
    return fs[this.top++];
  }

  /** Appends a token to the arena (a list being built there must not be interleaved with another). */
  append(t: number, at: number): void {
    const k = this.arenaTop++;
    if (k < this.arenaT.length) {
      this.arenaT[k] = t;
      this.arenaAt[k] = at;
    } else {
      this.arenaT.push(t);
      this.arenaAt.push(at);
    }
  }

  /** Appends `t[from..to)` with offsets to the arena. */
  appendAll(t: readonly number[], at: readonly number[], from = 0, to = t.length): void {
    for (let k = from; k < to; k++) this.append(t[k], at[k]);
  }

  /**
   * Empties the arena. Only when no list is pending and no range of the arena is held: the
   * reader's main loop calls it between commands read from the source.
   */
  release(): void {
    if (this.depth === 0) this.arenaTop = 0;
  }

  /** Drops every pending token list (after an expansion went wrong). */
  clear(): void {
    this.top = 0;
    this.arenaFrames = 0;
    this.last = null;
    this.undoPos = -1;
  }

  /** The next token of the source, by TeX's lexing rules, or EOF. */
  private lex(): number {
    const s = this.src;
    const n = this.n;
    for (;;) {
      let p = this.pos;
      if (p >= n) {
        this.at = n;
        this.undoPos = -1;
        return EOF;
      }
      const c = s.charCodeAt(p);
      this.undoPos = p;
      this.undoState = this.state;
      this.at = p;
      if (c === 92 /* \ */) {
        p++;
        if (p >= n) {
          this.pos = p;
          this.state = MID_LINE;
          return this.names.token('');
        }
        const d = s.charCodeAt(p);
        if (catcode(d, this.atLetter) === CAT_LETTER) {
          let e = p + 1;
          while (e < n && catcode(s.charCodeAt(e), this.atLetter) === CAT_LETTER) e++;
          this.pos = e;
          this.state = SKIP_BLANKS;
          return this.names.tokenOf(s, p, e);
        }
        this.pos = p + 1;
        this.state = d === 32 || d === 10 ? SKIP_BLANKS : MID_LINE;
        return this.names.tokenOf(s, p, p + 1, d === 10 ? 32 : d);
      }
      if (c === 37 /* % */) {
        const e = s.indexOf('\n', p);
        this.pos = e < 0 ? n : e + 1;
        this.state = NEW_LINE;
        continue;
      }
      if (c === 10) {
        this.pos = p + 1;
        const was = this.state;
        this.state = NEW_LINE;
        if (was === NEW_LINE) return this.par;
        if (was === MID_LINE) return SPACE;
        continue;
      }
      if (c === 32 || c === 9 || c === 13 || c === 12 || c === 0) {
        this.pos = p + 1;
        if (this.state === MID_LINE && c !== 0) {
          this.state = SKIP_BLANKS;
          return SPACE;
        }
        continue;
      }
      this.pos = p + 1;
      this.state = MID_LINE;
      return charToken(catcode(c, this.atLetter), c);
    }
  }

  /** Whether `t` is the control sequence `name`. */
  isCs(t: number, name: string): boolean {
    return t >= CS_BASE && this.names.name(t) === name;
  }
}
