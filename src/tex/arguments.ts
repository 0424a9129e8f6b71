/**
 * The reader's side of `CommandContext`: the arguments of the picture commands, read as the
 * package's macros take them (`#1#2`: one token or a braced group). A braced argument in the
 * source, outside any expansion, is read straight from the characters (the common case, and
 * the fast one); anything else goes through the tokens and the expander.
 */
import type { Dimen, Figure } from '../figure/types.js';
import { dimenToSp, formatDimen } from '../figure/dimen.js';
import { controlCharacter, MAX_COORDINATE } from '../figure/validate.js';
import type { BareItem, CommandContext, DimenArg, NumberList, Picture, Pos, ReaderState } from './reader-state.js';
import { Scanner, lookalike } from './scanner.js';
import { Expander } from './expander.js';
import type { Report } from './meanings.js';
import { MID_LINE, EOF } from './input.js';
import { expandMacro } from './macro-expansion.js';
import { BRANCH_WORDS, CONDITIONALS, expandConditional } from './conditionals.js';
import { isLayoutParameter, scanInt, theText } from './internals.js';
import { literalDimen, literalEnd, scanDimen } from './quantities.js';
import { CAT_BEGIN, CAT_END, END_OF_ARG, catOf, isCat, isCs, isSpaceToken, showTokens } from './tokens.js';
import { readArgumentFrom, type Argument } from './unexpanded.js';
import { pointItems, takePoints } from './point-list.js';
import { StyleCache, addItemTo } from './item-style.js';

/** @internal the argument readers and the state of the reader; parser.ts adds the main loop */
export class ArgumentReader extends Scanner implements CommandContext, Report {
  readonly figures: Figure[] = [];
  state: ReaderState;
  readonly stack: ReaderState[] = [];
  pic: Picture | null = null;
  readonly ex: Expander;

  constructor(src: string, initial: ReaderState) {
    super(src);
    this.state = initial;
    this.ex = new Expander(
      src,
      this,
      {
        expandMacro: (ex, m, at) => expandMacro(ex, m, at, this.stop),
        the: theText,
        scanInt,
        conditional: expandConditional,
        isPrimitive: (t) => this.ownCommand(t),
      },
      [...CONDITIONALS, ...BRANCH_WORDS],
    );
    this.ex.psDimen = (name) =>
      name === 'PSunit'
        ? this.state.unit
        : name === 'PSlinewidth'
          ? this.state.lineWidth
          : name === 'PSmarkradius'
            ? this.state.markRadius
            : null;
    this.endToken = this.ex.input.names.token('endPSpicture');
  }

  setState(patch: Partial<ReaderState>): void {
    this.state = { ...this.state, ...patch };
  }

  override error(message: string, at: Pos): void {
    this.report('error', message, at);
  }
  override warn(message: string, at: Pos): void {
    this.report('warning', message, at);
  }
  where(at: Pos): string {
    return `line ${this.diags.position(typeof at === 'number' ? at : at.origin.useAt).line}`;
  }

  /** A diagnostic at the use of the outermost macro, naming where in its definition it arose. */
  private report(severity: 'error' | 'warning', message: string, at: Pos): void {
    // a full list only counts what comes (an endless expansion may warn at every step)
    if (typeof at === 'number' || this.diags.full)
      return this.diags.add(severity, message, typeof at === 'number' ? at : 0);
    const o = at.origin;
    const inBody = at.at >= o.bodyStart && at.at <= o.bodyEnd;
    const p = this.diags.position(inBody ? at.at : o.defAt);
    this.diags.add(
      severity,
      `${message} (in the expansion of \\${o.name}, defined at line ${p.line}, column ${p.column})`,
      o.useAt,
      {
        macro: o.name,
        line: p.line,
        column: p.column,
      },
    );
  }

  /** The token `\endPSpicture`. */
  private readonly endToken: number;

  /** Tokens that end a runaway argument early: the end of the picture. */
  readonly stop = (t: number): boolean => t === this.endToken && this.pic !== null;

  /**
   * An undelimited argument as tokens, or null (reported). A lone control sequence is taken
   * when it can stand for a value (a macro, a register); a lone character only for text.
   */
  private argument(cmd: string, what: string, chars: boolean): Argument | null {
    const ex = this.ex;
    const inp = ex.input;
    ex.skipSpaces(false);
    const t = inp.next();
    // where the argument starts (made a position only for a message)
    const open = inp.at;
    const origin = inp.origin;
    const bare = t !== EOF && t !== END_OF_ARG && !isCat(t, CAT_BEGIN) && !isCat(t, CAT_END);
    if (bare && (isCs(t) ? !this.standsForValue(t) : !chars)) {
      ex.back(t);
      this.error(`\\${cmd}: expected {${what}}`, ex.posAt(open, origin));
      return null;
    }
    const a = readArgumentFrom(ex.input, t, this.stop);
    if (a) return a;
    const stopped = inp.next();
    const stopPos = ex.pos();
    ex.back(stopped);
    if (t === EOF || t === END_OF_ARG || catOf(t) === 2)
      this.error(`\\${cmd}: expected {${what}}`, ex.posAt(open, origin));
    else if (what === 'TeX material' || what === 'PostScript' || stopped === EOF)
      this.error(
        `\\${cmd}: runaway ${what}: no } before ${stopped === EOF ? 'the end of the input' : '\\' + ex.name(stopped)}`,
        ex.posAt(open, origin),
      );
    else this.error(`\\${cmd}: missing } at the end of the ${what}`, stopPos);
    return null;
  }

  private standsForValue(t: number): boolean {
    const m = this.ex.meaning(t);
    if (m) return m.kind === 'macro' || m.kind === 'register';
    const name = this.ex.name(t);
    return internalName(name) || this.ex.psDimen(name) !== null;
  }

  numbers(cmd: string, what = 'point list'): NumberList {
    const inp = this.ex.input;
    if (inp.depth === 0) {
      const count = this.fastNumbers(this.skipWs(inp.pos));
      if (count >= 0) {
        inp.pos = this.fastEnd;
        inp.state = MID_LINE;
        return { nums: takePoints(this, count), ok: true };
      }
    }
    const a = this.argument(cmd, what, false);
    if (!a) return { nums: [], ok: false };
    return pointItems(this, a, cmd, what);
  }

  /** Where the numbers of a point list are collected (point-list.ts: `takePoints`). */
  points: number[] = [];
  /** Where reading goes on after the list `fastNumbers` read last. */
  private fastEnd = 0;

  /**
   * A point list of plain decimal numbers `{x y ...}` at `open`, read from the characters into
   * `points`: their count, or -1 when it holds anything else (a macro, a decimal comma, a
   * fault), which the tokens then read.
   */
  private fastNumbers(open: number): number {
    const s = this.src;
    if (s.charCodeAt(open) !== 123) return -1;
    const nums = this.points;
    let count = 0;
    let j = open + 1;
    for (;;) {
      j = this.skipWs(j);
      if (j >= this.n) return -1;
      if (s.charCodeAt(j) === 125) {
        this.fastEnd = j + 1;
        return count;
      }
      const k = this.numberEnd(j);
      if (k === j) return -1;
      const v = this.lastValue;
      if (!(Math.abs(v) <= MAX_COORDINATE)) return -1;
      if (count < nums.length) nums[count] = v === 0 ? 0 : v;
      else nums.push(v === 0 ? 0 : v);
      count++;
      j = k;
    }
  }

  /** Whether a control sequence means something to the reader or the document. */
  known(t: number): boolean {
    return this.ex.meaning(t) !== undefined || this.ex.isPrimitive(t);
  }

  /** Whether `t` is one of the reader's own control sequences (reader.ts knows them). */
  protected ownCommand(_t: number): boolean {
    return false;
  }

  text(cmd: string, what: string): string | null {
    const inp = this.ex.input;
    let text: string | null;
    let at: Pos;
    if (inp.depth === 0 && this.src.charCodeAt(this.skipWs(inp.pos)) === 123) {
      const g = this.readGroup(inp.pos, cmd, what);
      if (typeof g === 'number') {
        inp.pos = g;
        return null;
      }
      inp.pos = g.next;
      inp.state = MID_LINE;
      text = this.src.slice(g.start, g.end);
      at = g.start;
    } else {
      const a = this.argument(cmd, what, true);
      if (!a) return null;
      text = showTokens(a.t, this.ex.input.names, a.from, a.to);
      at = this.ex.pos();
    }
    if (text.includes('\uFFFD')) {
      this.error(
        `\\${cmd}: the ${what} holds U+FFFD, the mark of a character lost when the file was decoded with the wrong encoding; read the file's bytes (parse(bytes), or --encoding latin1)`,
        at,
      );
      return null;
    }
    // validateFigure's rule, at the character: a form feed would end a PostScript comment
    const control = controlCharacter(text);
    if (control) {
      this.error(`\\${cmd}: the argument ${control.message}`, typeof at === 'number' ? at + control.index : at);
      return null;
    }
    return text;
  }

  dimen(cmd: string, what: string): DimenArg | null {
    const inp = this.ex.input;
    if (inp.depth === 0) {
      const open = this.skipWs(inp.pos);
      const d = literalDimen(this.ex, this.src, open);
      if (d) {
        inp.pos = literalEnd;
        inp.state = MID_LINE;
        return this.fits(d.dimen, d.sp, open + 1, cmd) ? { dimen: d.dimen, raw: d.raw } : null;
      }
    }
    const a = this.argument(cmd, what, false);
    if (!a) return null;
    const ex = this.ex;
    ex.input.pushEnd(a.end, ex.input.origin);
    ex.input.push(a.t, a.at, ex.input.origin, a.from, a.to);
    const d = scanDimen(ex);
    if ('error' in d) {
      const off = typeof d.at === 'number' ? d.at : d.at.at;
      const note = lookalike(this.src.slice(off, Math.min(a.end, off + 2)));
      this.error(`\\${cmd}: ${d.error}${note ? ': ' + note : ''}`, d.at);
      this.dropArg();
      return null;
    }
    let rest = ex.nextExpanded();
    while (isSpaceToken(rest)) rest = ex.nextExpanded();
    if (rest !== END_OF_ARG && rest !== EOF) {
      const pos = ex.pos();
      const off = typeof pos === 'number' ? pos : pos.at;
      this.error(`\\${cmd}: unexpected "${this.src.slice(off, Math.min(a.end, off + 20))}" after the dimension`, pos);
      this.dropArg();
      return null;
    }
    if (!this.fits(d.dimen, d.sp, a.start, cmd)) return null;
    return { dimen: d.dimen, raw: d.raw };
  }

  private dropArg(): void {
    for (let t = this.ex.input.next(); t !== END_OF_ARG && t !== EOF; t = this.ex.input.next());
  }

  /**
   * TeX stops at "Dimension too large" (|d| >= 16384pt); such a figure could not be written.
   * `sp` is the value as TeX computed it; near the limit the figure's own dimension decides.
   */
  fits(d: Dimen, sp: number, at: Pos, cmd: string): boolean {
    if (Math.abs(sp) < 2 ** 30 - 2 ** 22) return true;
    try {
      dimenToSp(d, this.state.unit);
      return true;
    } catch {
      this.error(
        `\\${cmd}: ${formatDimen(d)}${d.unit === 'PSunit' ? ` (with \\PSunit=${formatDimen(this.state.unit)})` : ''} is too large for TeX (at most 16383.99998pt)`,
        at,
      );
      return false;
    }
  }

  /** The style the items read are given: one object while the state stays the same. */
  private readonly styles = new StyleCache();

  addItem(bare: BareItem): void {
    addItemTo(this.pic!, this.state, this.styles, bare);
  }
}

function internalName(name: string): boolean {
  return name === 'count' || name === 'dimen' || name === 'skip' || isLayoutParameter(name);
}
