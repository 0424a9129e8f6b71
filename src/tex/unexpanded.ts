/**
 * Reading tokens without expanding them (The TeXbook, ch. 20, "undelimited parameters"):
 * balanced groups, TeX's undelimited arguments (one token or a braced group), and the record
 * of tokens read that are given back when what they began turns out not to be read.
 */
import { EOF, type Input } from './input.js';
import { CAT_BEGIN, CAT_END, CS_BASE, END_OF_ARG, catOf, isCs, isSpaceToken, type TokenList } from './tokens.js';

/** An argument read: its tokens `t[from..to)` with their offsets `at`, at `start..end` of the source. */
export interface Argument {
  t: number[];
  at: number[];
  from: number;
  to: number;
  start: number;
  end: number;
}

/**
 * Reads a balanced group whose `{` was just read, appending it (without the braces) to the
 * arena. Stops at the end of the input, at `END_OF_ARG`, and at `stop` (which returns true for
 * a token that ends the group early, as `\endPSpicture` in a picture); returns whether the `}`
 * came.
 */
export function readGroupTokens(inp: Input, stop: ((t: number) => boolean) | null): boolean {
  let depth = 1;
  for (;;) {
    const t = inp.next();
    if (t === EOF) return false;
    if (t === END_OF_ARG || (stop && isCs(t) && stop(t))) {
      inp.back(t, inp.at, inp.origin);
      return false;
    }
    if (t < CS_BASE) {
      const cat = catOf(t);
      if (cat === CAT_END) {
        if (--depth === 0) return true;
      } else if (cat === CAT_BEGIN) depth++;
    }
    inp.append(t, inp.at);
  }
}

/**
 * An undelimited argument, not expanded: one token or a braced group (without its braces),
 * as `t[from..to)` with offsets `at`: where it lies when the group is whole in the list being
 * read, else appended to the arena; `start` and `end` are its offsets in the source. Null at
 * the end of the input, of an argument, before a `}`, or at a runaway group.
 */
export function readArgument(inp: Input, stop: ((t: number) => boolean) | null): Argument | null {
  let t = inp.next();
  while (isSpaceToken(t)) t = inp.next();
  return readArgumentFrom(inp, t, stop);
}

/** `readArgument` when its first token, `t`, has been read (the spaces before it skipped). */
export function readArgumentFrom(inp: Input, t: number, stop: ((t: number) => boolean) | null): Argument | null {
  if (t === EOF || t === END_OF_ARG || (t < CS_BASE && catOf(t) === CAT_END)) {
    inp.back(t, inp.at, inp.origin);
    return null;
  }
  const start = inp.at;
  const from = inp.arenaTop;
  if (t < CS_BASE && catOf(t) === CAT_BEGIN) {
    if (inp.skipGroupInList(stop)) {
      return { t: inp.groupT, at: inp.groupAt, from: inp.groupFrom, to: inp.groupTo, start: start + 1, end: inp.at };
    }
    if (!readGroupTokens(inp, stop)) return null;
    return { t: inp.arenaT, at: inp.arenaAt, from, to: inp.arenaTop, start: start + 1, end: inp.at };
  }
  inp.append(t, start);
  return { t: inp.arenaT, at: inp.arenaAt, from, to: inp.arenaTop, start, end: start };
}

/** The tokens of an argument as a list of its own (for a definition, which outlives the arena). */
export function copyList(a: Argument): TokenList {
  return { t: a.t.slice(a.from, a.to), at: a.at.slice(a.from, a.to) };
}

/**
 * Tokens read (unexpanded) and to be given back if what they began turns out not to be read:
 * a use of a macro that does not match, a parameter text with no body. One per expander,
 * reused: reading that records never expands, so it never begins again before it is done.
 */
export class Taken {
  private readonly t: number[] = [];
  private readonly at: number[] = [];
  length = 0;
  constructor(private readonly input: Input) {}
  begin(): void {
    this.length = 0;
  }
  /** The next token, recorded (the end of the input or of an argument is put back instead). */
  next(): number {
    const inp = this.input;
    const t = inp.next();
    if (t !== EOF && t !== END_OF_ARG) {
      const k = this.length++;
      if (k < this.t.length) {
        this.t[k] = t;
        this.at[k] = inp.at;
      } else {
        this.t.push(t);
        this.at.push(inp.at);
      }
    } else inp.back(t, inp.at, inp.origin);
    return t;
  }
  /** Puts back the token `next` returned last, unrecorded. */
  unread(t: number): void {
    if (t === EOF || t === END_OF_ARG) return;
    this.length--;
    this.input.back(t, this.input.at, this.input.origin);
  }
  /** Pushes everything recorded back onto the input. */
  giveBack(): void {
    const inp = this.input;
    const from = inp.arenaTop;
    inp.appendAll(this.t, this.at, 0, this.length);
    inp.pushArena(from, inp.arenaTop, inp.origin);
    this.length = 0;
  }
}
