/**
 * The reader's side of `CommandContext`: the arguments of the picture commands, read as the
 * package's macros take them (`#1#2`: one token or a braced group). A braced argument in the
 * source, outside any expansion, is read straight from the characters (the common case, and
 * the fast one); anything else goes through the tokens and the expander.
 */
import type { Dimen, Figure, Item } from '../figure/types.js';
import { dimenToSp, formatDimen } from '../figure/dimen.js';
import { controlCharacter, MAX_COORDINATE } from '../figure/validate.js';
import type { BareItem, CommandContext, DimenArg, NumberList, Picture, Pos, ReaderState } from './reader-state.js';
import { Scanner, lookalike } from './scanner.js';
import { Expander } from './expander.js';
import type { Report } from './meanings.js';
import { MID_LINE, EOF } from './input.js';
import { expandMacro } from './macro-expansion.js';
import { BRANCH_WORDS, CONDITIONALS, expandConditional } from './conditionals.js';
import { decimal, integerConstant, lastDecimal, literalNumber } from './numbers.js';
import { internal, isLayoutParameter, scanInt, theText, unknownValue } from './internals.js';
import { literalDimen, literalEnd, scanDimen } from './quantities.js';
import { CAT_BEGIN, CAT_END, END_OF_ARG, catOf, isCat, isCs, isOther, isSpaceToken, showTokens } from './tokens.js';
import { readArgumentFrom, type Argument } from './unexpanded.js';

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
      const r = this.fastNumbers(this.skipWs(inp.pos));
      if (r) {
        inp.pos = r.next;
        inp.state = MID_LINE;
        return { nums: r.nums, ok: true };
      }
    }
    const a = this.argument(cmd, what, false);
    if (!a) return { nums: [], ok: false };
    return this.items(a, cmd, what);
  }

  /**
   * A point list of plain decimal numbers `{x y ...}` at `open`, read from the characters; null
   * when it holds anything else (a macro, a decimal comma, a fault), which the tokens then read.
   */
  private fastNumbers(open: number): { nums: number[]; next: number } | null {
    const s = this.src;
    if (s.charCodeAt(open) !== 123) return null;
    const nums: number[] = [];
    let j = open + 1;
    for (;;) {
      j = this.skipWs(j);
      if (j >= this.n) return null;
      if (s.charCodeAt(j) === 125) return { nums, next: j + 1 };
      const k = this.numberEnd(j);
      if (k === j) return null;
      const v = this.lastValue;
      if (!(Math.abs(v) <= MAX_COORDINATE)) return null;
      nums.push(v === 0 ? 0 : v);
      j = k;
    }
  }

  /** The items of a point list (split at spaces, as the package's `\PS@scan#1 ` does), each a number. */
  private items(a: Argument, cmd: string, what: string): NumberList {
    const nums: number[] = [];
    let ok = true;
    const t = a.t;
    let k = a.from;
    // the items after the one being read stay where they are while it expands
    this.ex.input.holds++;
    while (k < a.to) {
      while (k < a.to && isSpaceToken(t[k])) k++;
      if (k >= a.to) break;
      let e = k;
      let depth = 0;
      while (e < a.to && !(depth === 0 && isSpaceToken(t[e]))) {
        if (isCat(t[e], CAT_BEGIN)) depth++;
        else if (isCat(t[e], CAT_END)) depth--;
        e++;
      }
      // an item of characters only expands to itself: its number is read from the tokens as they are
      const v = literalNumber(t, k, e) ?? this.item(a, k, e, cmd, what);
      if (v === null) ok = false;
      else nums.push(v);
      k = e;
    }
    this.ex.input.holds--;
    return { nums, ok };
  }

  /**
   * One item of a point list, `a.t[from..to)`: optional signs, then a decimal constant or an
   * integer, nothing after.
   */
  private item(a: Argument, from: number, to: number, cmd: string, what: string): number | null {
    const ex = this.ex;
    const inp = ex.input;
    const list = a.t;
    let f = from,
      e = to;
    // `{1.5}` as a whole item loses its braces, as a delimited argument does
    if (e - f >= 2 && isCat(list[f], CAT_BEGIN) && isCat(list[e - 1], CAT_END)) {
      f++;
      e--;
    }
    inp.pushEnd(a.at[to - 1], inp.origin);
    inp.push(list, a.at, inp.origin, f, e);
    let negative = false;
    let t = ex.nextExpanded();
    const pos = ex.pos();
    for (; ; t = ex.nextExpanded()) {
      if (isOther(t, 45)) negative = !negative;
      else if (!isOther(t, 43) && !isSpaceToken(t)) break;
    }
    let value: number | null = null;
    let fault = '';
    if (isCs(t)) {
      const iv = internal(ex, t, pos);
      if (iv?.type === 'count') value = iv.value;
      else if (iv?.type === 'unknown') fault = unknownValue(iv);
      else if (iv) fault = `\\${iv.name} is a dimension, not a number`;
      else if (!this.known(t)) fault = `undefined control sequence \\${ex.name(t)}`;
    } else if (isOther(t, 34) || isOther(t, 39) || isOther(t, 96)) {
      // "hex, 'octal, `c: TeX's integer constants are factors too
      value = integerConstant(ex, t);
    } else if (decimal(ex, t)) value = lastDecimal.value;
    // after the number only spaces (TeX reads the package's unit next)
    let rest = ex.nextExpanded();
    while (isSpaceToken(rest)) rest = ex.nextExpanded();
    if (rest !== END_OF_ARG) {
      if (value !== null) value = null;
      while (rest !== END_OF_ARG && rest !== EOF) rest = inp.next();
    }
    if (value === null) {
      const quote = showTokens(list, inp.names, from, to);
      const note = fault ? '' : lookalike(quote);
      this.error(
        fault
          ? `\\${cmd}: ${fault} in the ${what}`
          : `\\${cmd}: expected a number in the ${what}, got "${quote}"${note ? ': ' + note : ''}`,
        pos,
      );
      return null;
    }
    if (negative) value = -value;
    if (!(Math.abs(value) <= MAX_COORDINATE)) {
      this.error(
        `\\${cmd}: ${showTokens(list, inp.names, from, to)} is beyond the largest coordinate 2^15 - 1 = ${MAX_COORDINATE}`,
        pos,
      );
      return null;
    }
    return value === 0 ? 0 : value;
  }

  /** Whether a control sequence means something to the reader or the document. */
  protected known(t: number): boolean {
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

  addItem(bare: BareItem): void {
    const item = bare as Item;
    const pic = this.pic!;
    const st = this.state;
    // the arrowhead's default length is 10\PSlinewidth, the register, which a } may have set back
    // while the drawn width stayed: then it is that length, given explicitly
    const arrowhead =
      st.arrowheadLength ??
      (item.type === 'arrow' && !dimenEq(pic.penWidth, st.lineWidth)
        ? { value: 10 * st.lineWidth.value, unit: st.lineWidth.unit }
        : null);
    item.style = {
      lineWidth: { ...pic.penWidth },
      dash: pic.dash && { ...pic.dash },
      marks: st.marks,
      markRadius: { ...st.markRadius },
      arrowheadLength: arrowhead && { ...arrowhead },
      fill: st.fill,
      stroke: st.stroke,
      newpath: st.newpath,
      connect: st.connect,
    };
    const fo = pic.figure.origin;
    if (pic.origin[0] !== fo[0] || pic.origin[1] !== fo[1]) item.origin = [pic.origin[0], pic.origin[1]];
    if (pic.pendingGuides) {
      if (item.type === 'spline' && !item.guides) item.guides = pic.pendingGuides;
      pic.pendingGuides = null;
    }
    pic.figure.items.push(item);
  }
}

function internalName(name: string): boolean {
  return name === 'count' || name === 'dimen' || name === 'skip' || isLayoutParameter(name);
}

function dimenEq(a: Dimen, b: Dimen): boolean {
  return a.value === b.value && a.unit === b.unit;
}
