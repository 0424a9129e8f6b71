/**
 * The PSpicture reader: `parse(source)` finds every `\PSpicture ... \endPSpicture` in a TeX
 * source and reads its commands (the manual's "The Macros") into Figures, with diagnostics.
 * It keeps TeX's grouping for the registers and macros it tracks (`\PSunit`, `\PSlinewidth`,
 * `\PSmarkradius`, `\stroke`, `\newpath`): braces outside and inside pictures save and restore
 * them, and a picture is a group of its own.
 */
import { FIGURE_VERSION } from '../figure/types.js';
import type { Dimen, Figure, Item, MarkStyle } from '../figure/types.js';
import { dimenToSp, formatDimen, resolveRegister, scanDimen } from '../figure/dimen.js';
import { defaultStyle } from '../figure/style.js';
import type { Diagnostic } from './diagnostics.js';
import { Scanner, isLetter, isSpace, lookalike } from './scanner.js';
import { strokeCode } from './idioms.js';
import { readDefinition, readLet } from './definitions.js';
import { readBlock } from './parse-block.js';
import { PICTURE_COMMANDS } from './commands.js';
import type { BareItem, Handler, Picture } from './commands.js';

// character codes as local constants: hot loops read them (imported bindings can be getters)
const BACKSLASH = 92,
  LBRACE = 123,
  PERCENT = 37,
  RBRACE = 125;

/** What `parse` returns: the pictures in source order, and every problem found. */
export interface ParseResult {
  figures: Figure[];
  diagnostics: Diagnostic[];
}

/** The state TeX groups save and restore. Replaced, never mutated, so a group saves a pointer. */
export interface ReaderState {
  unit: Dimen;
  /** The register `\PSlinewidth` (TeX: a group restores it; the drawn width is `Picture.penWidth`). */
  lineWidth: Dimen;
  markRadius: Dimen;
  marks: MarkStyle;
  arrowheadLength: Dimen | null;
  fill: number | null;
  stroke: boolean;
  newpath: boolean;
  connect: boolean;
}

/**
 * Commands that are plain TeX state in the package, so they work outside a picture and carry
 * into the next one (their handlers do not use the picture).
 */
const OUTSIDE = new Set([
  'putPSmarks',
  'putTeXmarks',
  'nomarks',
  'setPSarrowheadlength',
  'subpaths',
  'shortpaths',
  'normalpaths',
]);

// the manual's drawing state at the start (figure/style.ts), with \PSunit=1bp
const START = defaultStyle();
const INITIAL: ReaderState = {
  unit: { value: 1, unit: 'bp' },
  lineWidth: START.lineWidth,
  markRadius: START.markRadius,
  marks: START.marks,
  arrowheadLength: START.arrowheadLength,
  fill: START.fill,
  stroke: START.stroke,
  newpath: START.newpath,
  connect: START.connect,
};

/**
 * Reads every PSpicture of a TeX source. Never throws on any input: faults become diagnostics
 * (with 1-based line and column) and reading goes on after them.
 *
 * @example parse('\\PSpicture{10pt}{10pt}\\PSline{0 0 10 10}\\endPSpicture').figures[0].items[0].type === 'polyline'
 */
export function parse(source: string): ParseResult {
  if (typeof source !== 'string') throw new TypeError(`parse: source must be a string, got ${typeof source}`);
  const r = new Reader(source);
  r.run();
  return { figures: r.figures, diagnostics: r.diags.finish() };
}

/**
 * The first picture of a source (and all diagnostics), or null when there is none.
 * @example parseFirst(tex).figure?.items.length
 */
export function parseFirst(source: string): { figure: Figure | null; diagnostics: Diagnostic[] } {
  const { figures, diagnostics } = parse(source);
  return { figure: figures[0] ?? null, diagnostics };
}

/**
 * The one picture of a source, for callers that want an exception: throws a SyntaxError
 * quoting the first error (with line and column) or saying that there is no picture.
 */
export function parseFigure(source: string): Figure {
  const { figures, diagnostics } = parse(source);
  const err = diagnostics.find((d) => d.severity === 'error');
  if (err) throw new SyntaxError(`parseFigure: line ${err.line}, column ${err.column}: ${err.message}`);
  if (figures.length === 0) throw new SyntaxError('parseFigure: no \\PSpicture in the source');
  return figures[0];
}

/** @internal the reader: one pass over the source */
export class Reader extends Scanner {
  readonly figures: Figure[] = [];
  /** Each picture's source: from its `\PSpicture` to just after its end (`closed`: by its own end command). */
  readonly spans: { start: number; end: number; closed: boolean }[] = [];
  state: ReaderState = INITIAL;
  readonly stack: ReaderState[] = [];
  pic: Picture | null = null;

  run(): void {
    const s = this.src;
    const n = this.n;
    let i = 0;
    while (i < n) {
      const c = s.charCodeAt(i);
      if (c === BACKSLASH) i = this.command(i);
      else if (c === LBRACE) {
        this.stack.push(this.state);
        i++;
      } else if (c === RBRACE) i = this.closeGroup(i);
      else if (c === PERCENT) i = this.comment(i);
      else if (this.pic) i = this.strayText(i);
      else {
        // text around the pictures: skip to the next character that matters
        i++;
        while (i < n) {
          const d = s.charCodeAt(i);
          if (d === BACKSLASH || d === LBRACE || d === RBRACE || d === PERCENT) break;
          i++;
        }
      }
    }
    if (this.pic) {
      this.error('\\PSpicture is never closed: missing \\endPSpicture', this.pic.start);
      this.endPicture();
    }
  }

  private closeGroup(i: number): number {
    const pic = this.pic;
    if (pic && this.stack.length === pic.base) {
      this.error('missing \\endPSpicture before this } (the } closes a group opened before \\PSpicture)', i);
      this.endPicture();
    }
    if (this.stack.length === 0) {
      (this.pic ? this.error : this.warn).call(this, 'unbalanced }: no { to close', i);
    } else {
      this.state = this.stack.pop()!;
    }
    return i + 1;
  }

  private comment(i: number): number {
    const e = this.src.indexOf('\n', i);
    const end = e < 0 ? this.n : e;
    if (this.pic && this.src.startsWith('%pspictures-', i)) {
      const next = readBlock(this, i, end);
      if (next >= 0) return next;
    }
    return end < this.n ? end + 1 : end;
  }

  private strayText(i: number): number {
    const s = this.src;
    const start = i;
    let text = false;
    while (i < this.n) {
      const c = s.charCodeAt(i);
      if (c === BACKSLASH || c === LBRACE || c === RBRACE || c === PERCENT) break;
      if (!isSpace(c)) text = true;
      i++;
    }
    if (text) {
      const at = this.skipSpaces(start);
      let e = Math.min(i, at + 20);
      while (e > at && isSpace(s.charCodeAt(e - 1))) e--;
      const quote = s.slice(at, e);
      const note = lookalike(quote);
      this.warn(`text "${quote}"${note ? ` (${note})` : ''} in the picture is not a picture command; ignored`, at);
    }
    return i;
  }

  private command(i: number): number {
    const s = this.src;
    const e = this.nameEnd(i);
    const name = s.slice(i + 1, e);
    const letters = e > i + 1 && isLetter(s.charCodeAt(i + 1));
    const j = letters ? this.skipSpaces(e) : e;
    if (!letters) return j; // control symbols (\\, \{, \%, \ ...) are text
    switch (name) {
      case 'PSpicture':
        return this.beginPicture(i, j);
      case 'endPSpicture':
        return this.closePicture(i, j);
      case 'begin':
      case 'end': {
        // LaTeX's environment form, \begin{PSpicture}{w}{h} ... \end{PSpicture}
        const k = this.environmentEnd(i, name);
        if (k >= 0) return name === 'begin' ? this.beginPicture(i, k) : this.closePicture(i, k);
        break;
      }
      case 'PSunit':
      case 'PSlinewidth':
      case 'PSmarkradius':
        return this.assign(i, name, j);
      case 'def':
      case 'gdef':
      case 'edef':
      case 'xdef':
        return readDefinition(this, i, name, j);
      case 'let':
        return readLet(this, i, j);
    }
    const handler: Handler | undefined = Object.prototype.hasOwnProperty.call(PICTURE_COMMANDS, name)
      ? PICTURE_COMMANDS[name]
      : undefined;
    if (this.pic) {
      if (handler) return handler(this, this.pic, i, j);
      if (name === 'newpath' || name === 'stroke') {
        const code =
          name === 'newpath' ? (this.state.newpath ? 'newpath' : '') : strokeCode(this.state.fill, this.state.stroke);
        if (code) this.addItem({ type: 'ps', code });
        return j;
      }
      if (name === 'relax' || name === 'par' || name === 'ignorespaces') return j;
      this.warn(`unknown command \\${name} in the picture; ignored`, i);
      // its arguments, if any, go with it
      let k = j;
      while (k < this.n && s.charCodeAt(this.skipWs(k)) === LBRACE) {
        const g = this.readGroup(k, name);
        if (typeof g === 'number') return g;
        k = g.next;
      }
      return k;
    }
    if (handler && OUTSIDE.has(name)) return handler(this, null as never, i, j);
    if (handler) {
      this.warn(`\\${name} is a picture command; outside \\PSpicture it is ignored`, i);
    }
    return j;
  }

  /** `\endPSpicture` or `\end{PSpicture}` at `i`; reading goes on at `j`. */
  private closePicture(i: number, j: number): number {
    const end = this.endName(i);
    if (!this.pic) {
      this.warn(`${end} without ${end === '\\endPSpicture' ? '\\PSpicture' : '\\begin{PSpicture}'}`, i);
      return j;
    }
    if (this.stack.length > this.pic.base) {
      this.error(`${this.stack.length - this.pic.base} group(s) opened in the picture are not closed at ${end}`, i);
      this.stack.length = this.pic.base;
    }
    this.endPicture(end === '\\endPSpicture' ? i + end.length : j);
    return j;
  }

  private beginPicture(i: number, j: number): number {
    if (this.pic) {
      this.error('\\PSpicture inside a picture; ignored', i);
      const a = this.readGroup(j, 'PSpicture', 'xdimen');
      if (typeof a === 'number') return a;
      const b = this.readGroup(a.next, 'PSpicture', 'ydimen');
      return typeof b === 'number' ? b : b.next;
    }
    const width = this.dimenArg(j, 'PSpicture', 'xdimen');
    const height = this.dimenArg(width.next, 'PSpicture', 'ydimen');
    const figure: Figure = {
      version: FIGURE_VERSION,
      width: width.dimen,
      height: height.dimen,
      unit: { ...this.state.unit },
      origin: [0, 0],
      items: [],
    };
    this.pic = {
      figure,
      start: i,
      base: this.stack.length,
      outer: this.state,
      origin: [0, 0],
      originSet: false,
      pendingGuides: null,
      penWidth: this.state.lineWidth,
      dash: null,
    };
    this.stopAtEnd = true;
    // the PostScript starts fresh (no dash, the register's width) and \\PSpicture ends \\longpath;
    // marks, the arrowhead length and the path macros are TeX state and carry over, as in the package
    this.state = { ...this.state, connect: false };
    return height.next;
  }

  /** Ends the picture; `end` is where its source ends (for one left open: where it was cut off). */
  endPicture(end?: number): void {
    const pic = this.pic!;
    this.figures.push(pic.figure);
    this.spans.push({ start: pic.start, end: end ?? pic.start, closed: end !== undefined });
    this.state = pic.outer;
    this.pic = null;
    this.stopAtEnd = false;
  }

  /** Reads `{dimen}`; a fault is reported and gives 0pt. */
  dimenArg(i: number, cmd: string, what: string): { dimen: Dimen; next: number; ok: boolean } {
    const g = this.readGroup(i, cmd, what);
    if (typeof g === 'number') return { dimen: { value: 0, unit: 'pt' }, next: g, ok: false };
    const d = this.dimenIn(g.start, g.end, cmd);
    return { dimen: d ?? { value: 0, unit: 'pt' }, next: g.next, ok: d !== null };
  }

  /** A dimension filling `[start, end)`, registers resolved; null (reported) on a fault. */
  dimenIn(start: number, end: number, cmd: string): Dimen | null {
    const r = scanDimen(this.src, start, end);
    if ('error' in r) {
      const note = lookalike(this.src.slice(r.at, Math.min(end, r.at + 2)));
      this.error(`\\${cmd}: ${r.error}${note ? ': ' + note : ''}`, r.at);
      return null;
    }
    const rest = this.skipWs(r.end);
    if (rest < end) {
      this.error(`\\${cmd}: unexpected "${this.src.slice(rest, Math.min(end, rest + 20))}" after the dimension`, rest);
      return null;
    }
    return this.resolve(r, start, cmd);
  }

  private resolve(
    r: { value: number; unit: Dimen['unit'] | 'PSlinewidth' | 'PSmarkradius' },
    at: number,
    cmd: string,
  ): Dimen | null {
    const d = resolveRegister(r, this.state);
    if (typeof d === 'string') {
      this.error(`\\${cmd}: ${d}`, at);
      return null;
    }
    // TeX stops at "Dimension too large" (|d| >= 16384pt); such a figure could not be written
    try {
      dimenToSp(d, this.state.unit);
    } catch {
      this.error(
        `\\${cmd}: ${formatDimen(d)}${d.unit === 'PSunit' ? ` (with \\PSunit=${formatDimen(this.state.unit)})` : ''} is too large for TeX (at most 16383.99998pt)`,
        at,
      );
      return null;
    }
    return d;
  }

  /** `\PSunit=dimen` and the like, with or without `=`. */
  private assign(i: number, name: string, j: number): number {
    const s = this.src;
    let k = j;
    if (s.charCodeAt(k) === 61 /* = */) k = this.skipSpaces(k + 1);
    const r = scanDimen(s, k);
    if ('error' in r) {
      // outside a picture this may be \the\PSunit or the like in the text: only a warning
      const note = lookalike(s.slice(r.at, r.at + 2));
      (this.pic ? this.error : this.warn).call(this, `\\${name}=: ${r.error}${note ? ': ' + note : ''}`, r.at);
      return Math.max(k, r.at);
    }
    let d = this.resolve(r, k, name);
    if (!d) return r.end;
    if (d.unit === 'PSunit') {
      const u = this.state.unit;
      d = { value: d.value * u.value, unit: u.unit };
    }
    if (name === 'PSunit' && !(d.value > 0)) {
      // PostScript would scale the picture by zero or mirror it; every back end needs a scale
      this.error(
        `\\PSunit must be positive (it is the picture's scale), got ${d.value}${d.unit}; the unit stays ${this.state.unit.value}${this.state.unit.unit}`,
        i,
      );
    } else if (name === 'PSunit') {
      // \PSpicture copies \PSunit and scales its PostScript by it: a change inside the
      // picture would not move anything drawn, and the manual resets it outside only
      if (this.pic)
        this.warn(
          '\\PSunit changed inside a picture; the picture keeps the unit of its \\PSpicture, so this is ignored',
          i,
        );
      else this.state = { ...this.state, unit: d };
    } else if (name === 'PSlinewidth') {
      if (this.pic)
        this.warn(
          '\\PSlinewidth= inside a picture: read as \\setPSlinewidth (the package itself would change the register but not the drawn width)',
          i,
        );
      this.state = { ...this.state, lineWidth: d };
      if (this.pic) this.pic.penWidth = d;
    } else {
      this.state = { ...this.state, markRadius: d };
    }
    return r.end;
  }

  /** Adds an item with the current style and origin to the picture. */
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

function dimenEq(a: Dimen, b: Dimen): boolean {
  return a.value === b.value && a.unit === b.unit;
}
