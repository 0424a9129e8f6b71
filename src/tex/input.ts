/**
 * TeX's input stack (The TeXbook, ch. 8 and 20): the source, read by a lexer with TeX's three
 * states (new line, mid line, skipping blanks), under a stack of token lists that expansions
 * push. A token read from a list carries the list's `Origin`, so a diagnostic inside an
 * expansion can name both the use and the definition.
 */
import type { Origin } from './reader-state.js';
import { CAT_LETTER, CS_BASE, END_OF_ARG, Names, SPACE, catcode, charToken } from './tokens.js';

const END_LIST: readonly number[] = [END_OF_ARG];

/** The lexer's state: at a line's start, in the middle of one, or skipping blanks after a word. */
export const NEW_LINE = 0,
  MID_LINE = 1,
  SKIP_BLANKS = 2;

/** No more input. */
export const EOF = -1;

interface Frame {
  t: number[];
  at: number[];
  i: number;
  end: number;
  origin: Origin | null;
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
  private readonly frames: Frame[] = [];
  /** The list the last token came from (null: the source), so `back` can step back in it. */
  private last: Frame | null = null;
  /** The source offset and expansion of the token `next` returned last. */
  at = 0;
  origin: Origin | null = null;
  /** Where the last token lexed from the source began, and the lexer's state before it. */
  private undoPos = -1;
  private undoState = MID_LINE;
  readonly par: number;

  constructor(readonly src: string) {
    this.n = src.length;
    this.par = this.names.token('par');
  }

  /** How many token lists are pending above the source (finished ones are dropped first). */
  get depth(): number {
    const fs = this.frames;
    while (fs.length > 0 && fs[fs.length - 1].i >= fs[fs.length - 1].end) fs.pop();
    return fs.length;
  }

  /** The next token (not expanded), or EOF. */
  next(): number {
    const fs = this.frames;
    while (fs.length > 0) {
      const f = fs[fs.length - 1];
      if (f.i < f.end) {
        this.at = f.at[f.i];
        this.origin = f.origin;
        this.undoPos = -1;
        this.last = f;
        return f.t[f.i++];
      }
      fs.pop();
    }
    this.origin = null;
    this.last = null;
    return this.lex();
  }

  /** Puts a token read by `next` back, so `next` returns it again. */
  back(t: number, at: number, origin: Origin | null): void {
    if (t === EOF) return;
    const fs = this.frames;
    const f = this.last;
    if (f && fs.length > 0 && fs[fs.length - 1] === f && f.i > 0 && f.t[f.i - 1] === t) {
      f.i--;
      return;
    }
    if (this.undoPos >= 0 && this.frames.length === 0 && origin === null) {
      // the last token came from the source: un-lex it, so reading stays in the source
      this.pos = this.undoPos;
      this.state = this.undoState;
      this.undoPos = -1;
      return;
    }
    this.push([t], [at], origin);
  }

  /** Pushes a token list to be read before everything else. */
  push(t: number[], at: number[], origin: Origin | null, from = 0, to = t.length): void {
    this.undoPos = -1;
    this.last = null;
    // a finished list is popped first, so a macro that ends by calling itself does not pile up
    const fs = this.frames;
    while (fs.length > 0 && fs[fs.length - 1].i >= fs[fs.length - 1].end) fs.pop();
    if (to > from) fs.push({ t, at, i: from, end: to, origin });
  }

  /** Pushes the marker that ends an argument read as input, at `at`. */
  pushEnd(at: number, origin: Origin | null): void {
    this.push(END_LIST as number[], [at], origin);
  }

  /** Drops every pending token list (after an expansion went wrong). */
  clear(): void {
    this.frames.length = 0;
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
          return this.names.token(s.slice(p, e));
        }
        this.pos = p + 1;
        this.state = d === 32 || d === 10 ? SKIP_BLANKS : MID_LINE;
        return this.names.token(d === 10 ? ' ' : s[p]);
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
