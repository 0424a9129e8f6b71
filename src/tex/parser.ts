/**
 * The PSpicture reader: `parse(source)` finds every `\PSpicture ... \endPSpicture` in a TeX
 * source and reads its commands (the manual's "The Macros") into Figures, with diagnostics.
 * It reads as TeX does: the document's macros are expanded, its registers hold values, and
 * braces, `\begingroup` and environments save and restore what they set (`\PSunit`,
 * `\PSlinewidth`, the path macros, definitions); a picture is a group of its own. Text with no
 * macro in it is read straight from the characters, so a plain document costs no expansion.
 */
import { FIGURE_VERSION } from '../figure/types.js';
import type { Dimen, Figure } from '../figure/types.js';
import type { Diagnostic } from './diagnostics.js';
import { formatDimen } from '../figure/dimen.js';
import { isLetter, isSpace, lookalike } from './scanner.js';
import { strokeCode } from './idioms.js';
import { define, letCommand, newcommand, newenvironment, type DefinitionContext } from './definitions.js';
import { readBlock } from './parse-block.js';
import { PICTURE_COMMANDS } from './commands.js';
import type { Handler, Pos, ReaderState } from './reader-state.js';
import { ArgumentReader } from './arguments.js';
import { EOF, SKIP_BLANKS } from './input.js';
import { allocate, arithmetic, assign, isAllocator, setLength, targetOf } from './registers.js';
import { scanDimen } from './quantities.js';
import { readArgumentRaw } from './macros.js';
import { CAT_BEGIN, CAT_END, CAT_SPACE, catOf, isCs, showTokens } from './tokens.js';
import { decodeTex, type Encoding } from './encoding.js';

// character codes as local constants: hot loops read them (imported bindings can be getters)
const BACKSLASH = 92,
  LBRACE = 123,
  PERCENT = 37,
  RBRACE = 125;

/** What `parse` returns: the pictures in source order, and every problem found. */
export interface ParseResult {
  figures: Figure[];
  diagnostics: Diagnostic[];
  /** How bytes were read (`parse(bytes)`), so a writer can keep the file's encoding; 'utf8' for a string. */
  encoding: Encoding;
}

/** Options of `parse`. */
export interface ParseOptions {
  /** How to read bytes: by default UTF-8 if they are valid UTF-8 (or as the document declares), else Latin-1. */
  encoding?: Encoding;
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

/** Commands that do nothing the reader needs to know. */
const IGNORED = new Set(['relax', 'par', 'ignorespaces', 'long', 'outer', 'protected', 'noindent', 'indent']);

const INITIAL: ReaderState = {
  unit: { value: 1, unit: 'bp' },
  lineWidth: { value: 0.5, unit: 'pt' },
  markRadius: { value: 1, unit: 'pt' },
  marks: 'none',
  arrowheadLength: null,
  fill: null,
  stroke: true,
  newpath: true,
  connect: false,
};

/**
 * Reads every PSpicture of a TeX source, given as text or as the file's bytes (read as UTF-8,
 * or Latin-1 when they are not valid UTF-8 or the document declares it; `options.encoding`
 * chooses). Never throws on any input: faults become diagnostics (with 1-based line and
 * column) and reading goes on after them.
 *
 * @example parse('\\PSpicture{10pt}{10pt}\\PSline{0 0 10 10}\\endPSpicture').figures[0].items[0].type === 'polyline'
 */
export function parse(source: string | Uint8Array, options: ParseOptions = {}): ParseResult {
  let text: string;
  let encoding: Encoding = 'utf8';
  let note: { message: string; offset: number } | null = null;
  if (typeof source === 'string') text = source;
  else if (source instanceof Uint8Array) {
    const d = decodeTex(source, options.encoding);
    ({ text, encoding, note } = d);
  } else throw new TypeError(`parse: source must be a string or a Uint8Array, got ${typeof source}`);
  const r = new Reader(text);
  if (note) r.warn(note.message, note.offset);
  r.run();
  return { figures: r.figures, diagnostics: r.diags.finish(), encoding };
}

/**
 * The first picture of a source (and all diagnostics), or null when there is none.
 * @example parseFirst(tex).figure?.items.length
 */
export function parseFirst(source: string | Uint8Array): { figure: Figure | null; diagnostics: Diagnostic[] } {
  const { figures, diagnostics } = parse(source);
  return { figure: figures[0] ?? null, diagnostics };
}

/**
 * The one picture of a source, for callers that want an exception: throws a SyntaxError
 * quoting the first error (with line and column) or saying that there is no picture.
 */
export function parseFigure(source: string | Uint8Array): Figure {
  const { figures, diagnostics } = parse(source);
  const err = diagnostics.find((d) => d.severity === 'error');
  if (err) throw new SyntaxError(`parseFigure: line ${err.line}, column ${err.column}: ${err.message}`);
  if (figures.length === 0) throw new SyntaxError('parseFigure: no \\PSpicture in the source');
  return figures[0];
}

/** The name of the token that closes an environment's group after its `\endname` (no document can write it). */
const END_GROUP = '\u0000end:';

/** What a group on the stack was opened by: a brace, `\begingroup`, or an environment's name. */
type GroupKind = 0 | 1 | string;

/** @internal the reader: one pass over the source */
export class Reader extends ArgumentReader implements DefinitionContext {
  private readonly kinds: GroupKind[] = [];
  /** Whether the next assignment is `\global`. */
  private global = false;
  private long = false;

  constructor(src: string) {
    super(src, INITIAL);
  }

  get inPicture(): boolean {
    return this.pic !== null;
  }

  run(): void {
    const s = this.src;
    const n = this.n;
    let i = 0;
    while (i < n) {
      const c = s.charCodeAt(i);
      if (c === BACKSLASH) i = this.command(i);
      else if (c === LBRACE) {
        this.openGroup(0);
        i++;
      } else if (c === RBRACE) {
        this.closeGroup(i);
        i++;
      } else if (c === PERCENT) i = this.comment(i);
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

  private openGroup(kind: GroupKind): void {
    this.stack.push(this.state);
    this.kinds.push(kind);
    this.ex.scope.enter();
  }

  private closeGroup(i: Pos): void {
    const pic = this.pic;
    if (pic && this.stack.length === pic.base) {
      this.error('missing \\endPSpicture before this } (the } closes a group opened before \\PSpicture)', i);
      this.endPicture();
    }
    if (this.stack.length === 0) {
      (this.pic ? this.error : this.warn).call(this, 'unbalanced }: no { to close', i);
    } else {
      this.state = this.stack.pop()!;
      this.kinds.pop();
      this.ex.scope.leave();
    }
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
      this.strayWarning(s.slice(at, e), at);
    }
    return i;
  }

  private strayWarning(quote: string, at: Pos): void {
    const note = lookalike(quote);
    this.warn(`text "${quote}"${note ? ` (${note})` : ''} in the picture is not a picture command; ignored`, at);
  }

  /** The control sequence at the backslash `i` of the source; returns where reading goes on. */
  private command(i: number): number {
    const s = this.src;
    const inp = this.ex.input;
    let e = i + 1;
    const at = inp.atLetter;
    while (e < this.n && (isLetter(s.charCodeAt(e)) || (at && s.charCodeAt(e) === 64))) e++;
    if (e === i + 1) return Math.min(i + 2, this.n); // control symbols (\\, \{, \%, \ ...) are text
    const name = s.slice(i + 1, e);
    inp.pos = this.skipSpaces(e);
    inp.state = SKIP_BLANKS;
    this.dispatch(inp.names.token(name), name, i);
    if (inp.depth > 0) this.drain();
    return inp.pos;
  }

  /** Reads the pending token lists (an expansion's), token by token, until the source is next. */
  private drain(): void {
    const ex = this.ex;
    const inp = ex.input;
    let stray = false;
    while (inp.depth > 0) {
      const t = inp.next();
      if (t === EOF) return;
      const pos = ex.pos();
      if (isCs(t)) {
        stray = false;
        if (ex.expandOnce(t, pos)) continue;
        this.dispatch(t, ex.name(t), pos);
        continue;
      }
      const cat = catOf(t);
      if (cat === CAT_BEGIN) this.openGroup(0);
      else if (cat === CAT_END) this.closeGroup(pos);
      else if (this.pic && cat !== CAT_SPACE && !stray) {
        stray = true;
        this.strayWarning(String.fromCharCode(t % 2 ** 21), pos);
      }
      if (cat === CAT_BEGIN || cat === CAT_END) stray = false;
    }
  }

  /** One control sequence `t` (named `name`), read at `at`; its arguments follow in the input. */
  private dispatch(t: number, name: string, at: Pos): void {
    const ex = this.ex;
    const m = ex.meaning(t);
    const global = this.global;
    const long = this.long;
    this.global = this.long = false;
    if (m) {
      if (m.kind === 'macro' ? !m.macro.builtin : m.kind === 'register')
        ex.noteThrough(m.kind === 'macro' ? m.macro.name : name);
      if (m.kind === 'macro') return void ex.expandOnce(t, at);
      if (m.kind === 'register') return assign(ex, { type: m.type, key: 'reg:' + m.key, name: m.name }, global, at);
      if (m.kind === 'char') {
        if (catOf(m.t) === CAT_BEGIN) this.openGroup(0);
        else if (catOf(m.t) === CAT_END) this.closeGroup(at);
        return;
      }
      name = m.name;
    }
    switch (name) {
      case 'PSpicture':
        return this.beginPicture(at);
      case 'endPSpicture':
        return this.closePicture(at, '\\endPSpicture');
      case 'begin':
      case 'end':
        return this.environment(name, at);
      case 'PSunit':
      case 'PSlinewidth':
      case 'PSmarkradius':
        return this.assignPs(name, at);
      case 'def':
      case 'gdef':
      case 'edef':
      case 'xdef':
        return define(this, name, at, global, long);
      case 'let':
        return letCommand(this, at, global);
      case 'global':
      case 'long':
        this.global = global || name === 'global';
        this.long = long || name === 'long';
        return;
      case 'newcommand':
      case 'renewcommand':
      case 'providecommand':
      case 'DeclareRobustCommand':
        return newcommand(this, name, at);
      case 'newenvironment':
      case 'renewenvironment':
        return newenvironment(this, name, at);
      case 'advance':
      case 'multiply':
      case 'divide':
        return arithmetic(ex, name, global, at);
      case 'setlength':
      case 'addtolength':
        return setLength(ex, name, at);
      case 'begingroup':
        return this.openGroup(1);
      case 'endgroup':
        if (this.kinds[this.kinds.length - 1] === 1) this.closeGroup(at);
        else this.warn('\\endgroup without a matching \\begingroup; ignored', at);
        return;
      case 'bgroup':
        return this.openGroup(0);
      case 'egroup':
        return this.closeGroup(at);
      case 'makeatletter':
      case 'makeatother':
        ex.input.atLetter = name === 'makeatletter';
        return;
      case 'documentclass':
      case 'documentstyle':
        ex.latex = true;
        return;
      case 'expandafter':
      case 'csname':
      case 'the':
      case 'number':
      case 'string':
      case 'noexpand':
        ex.expandOnce(t, at);
        return;
    }
    if (name.startsWith(END_GROUP)) return this.endEnvironment(name.slice(END_GROUP.length), at);
    if (isAllocator(name)) return allocate(ex, name, at);
    const target = targetOf(ex, t, at);
    if (target) return assign(ex, target, global, at);
    if (IGNORED.has(name)) return;
    this.pictureCommand(name, at);
  }

  private pictureCommand(name: string, at: Pos): void {
    const handler: Handler | undefined = Object.prototype.hasOwnProperty.call(PICTURE_COMMANDS, name)
      ? PICTURE_COMMANDS[name]
      : undefined;
    if (this.pic) {
      if (handler) return handler(this, this.pic, at);
      if (name === 'newpath' || name === 'stroke') {
        const code =
          name === 'newpath' ? (this.state.newpath ? 'newpath' : '') : strokeCode(this.state.fill, this.state.stroke);
        if (code) this.addItem({ type: 'ps', code });
        return;
      }
      this.warn(`unknown command \\${name} in the picture; ignored`, at);
      // its arguments, if any, go with it
      const ex = this.ex;
      for (;;) {
        ex.skipSpaces(false);
        const t = ex.input.next();
        ex.back(t);
        if (t === EOF || isCs(t) || catOf(t) !== CAT_BEGIN) return;
        if (!readArgumentRaw(ex, (x) => this.stop(x))) return;
      }
    }
    if (handler && OUTSIDE.has(name)) return handler(this, null as never, at);
    if (handler) this.warn(`\\${name} is a picture command; outside \\PSpicture it is ignored`, at);
  }

  protected override known(t: number): boolean {
    const name = this.ex.name(t);
    return super.known(t) || IGNORED.has(name) || Object.prototype.hasOwnProperty.call(PICTURE_COMMANDS, name);
  }

  /** `\begin{name}` or `\end{name}`: LaTeX's environments are groups; PSpicture is the picture. */
  private environment(word: 'begin' | 'end', at: Pos): void {
    const ex = this.ex;
    const g = readArgumentRaw(ex, null);
    if (!g) return;
    const env = showTokens(g.list.t, ex.input.names).trim();
    if (env === 'PSpicture') {
      return word === 'begin' ? this.beginPicture(at) : this.closePicture(at, '\\end{PSpicture}');
    }
    const macro = ex.scope.get(ex.input.names.token(word === 'begin' ? env : 'end' + env));
    if (word === 'begin') {
      this.openGroup(env);
      if (macro) ex.expandOnce(ex.input.names.token(env), at);
      return;
    }
    if (macro) {
      // \endname runs inside the group, which closes after it
      ex.input.push(
        [ex.input.names.token('end' + env), ex.input.names.token(END_GROUP + env)],
        [g.start, g.start],
        null,
      );
      return;
    }
    this.endEnvironment(env, at);
  }

  private endEnvironment(env: string, at: Pos): void {
    if (this.kinds[this.kinds.length - 1] === env) this.closeGroup(at);
    else if (env !== 'document') this.warn(`\\end{${env}} does not match the environment open here; ignored`, at);
  }

  /** `\endPSpicture` or `\end{PSpicture}` at `at`. */
  private closePicture(at: Pos, end: string): void {
    if (!this.pic) {
      this.warn(`${end} without ${end === '\\endPSpicture' ? '\\PSpicture' : '\\begin{PSpicture}'}`, at);
      return;
    }
    if (this.stack.length > this.pic.base) {
      this.error(`${this.stack.length - this.pic.base} group(s) opened in the picture are not closed at ${end}`, at);
    }
    this.endPicture();
  }

  private beginPicture(at: Pos): void {
    const ex = this.ex;
    if (this.pic) {
      this.error('\\PSpicture inside a picture; ignored', at);
      readArgumentRaw(ex, (x) => this.stop(x));
      readArgumentRaw(ex, (x) => this.stop(x));
      return;
    }
    ex.through = typeof at === 'number' ? [] : [at.origin.name];
    const width = this.dimen('PSpicture', 'xdimen');
    const height = this.dimen('PSpicture', 'ydimen');
    const figure: Figure = {
      version: FIGURE_VERSION,
      width: width?.dimen ?? zero(),
      height: height?.dimen ?? zero(),
      unit: { ...this.state.unit },
      origin: [0, 0],
      items: [],
    };
    this.pic = {
      figure,
      start: typeof at === 'number' ? at : at.origin.useAt,
      base: this.stack.length,
      outer: this.state,
      origin: [0, 0],
      originSet: false,
      pendingGuides: null,
      penWidth: this.state.lineWidth,
      dash: null,
      through: new Set(),
      throughAt: at,
    };
    this.ex.scope.enter();
    this.stopAtEnd = true;
    // the PostScript starts fresh (no dash, the register's width) and \\PSpicture ends \\longpath;
    // marks, the arrowhead length and the path macros are TeX state and carry over, as in the package
    this.state = { ...this.state, connect: false };
  }

  endPicture(): void {
    const pic = this.pic!;
    this.stack.length = pic.base;
    this.kinds.length = pic.base;
    this.ex.scope.leaveTo(pic.base + 1);
    this.ex.scope.leave();
    const through = this.ex.through;
    if (through.length > 0) {
      const names = through.map((x) => (x === 'csname' ? '\\csname' : '\\' + x)).join(', ');
      this.warn(
        `the picture is read through the document's macros and registers (${names}); written back, it is plain PSpicture TeX with their values, without them`,
        pic.start,
      );
    }
    this.ex.through = [];
    this.figures.push(pic.figure);
    this.state = pic.outer;
    this.pic = null;
    this.stopAtEnd = false;
  }

  /** `\PSunit=dimen` and the like, with or without `=`. */
  private assignPs(name: string, at: Pos): void {
    const ex = this.ex;
    ex.skipSpaces(true);
    const t = ex.nextExpanded();
    if (!(t < 2 ** 25 && !isCs(t) && t % 2 ** 21 === 61)) ex.back(t);
    const r = scanDimen(ex);
    if ('error' in r) {
      // outside a picture this may be \the\PSunit or the like in the text: only a warning
      const off = typeof r.at === 'number' ? r.at : r.at.at;
      const note = lookalike(this.src.slice(off, off + 2));
      (this.pic ? this.error : this.warn).call(this, `\\${name}=: ${r.error}${note ? ': ' + note : ''}`, r.at);
      return;
    }
    let d: Dimen = r.dimen;
    const valueAt = typeof at === 'number' ? this.valueStart(at, name) : at;
    if (!this.fits(d, valueAt, name)) return;
    if (d.unit === 'PSunit') {
      const u = this.state.unit;
      d = { value: d.value * u.value, unit: u.unit };
    }
    if (name === 'PSunit' && d.value < 0 && !this.pic) {
      // checked with tex, dvips and Ghostscript: `-u 72 mul 72.27 div dup scale` turns the
      // drawing about the reference point, and the box (a rule of negative width) is empty
      const abs: Dimen = { value: -d.value, unit: d.unit };
      this.warn(
        `\\PSunit=${formatDimen(d)} is negative: TeX turns the pictures by 180 degrees about their lower-left corner (a scale by ${formatDimen(d)}), outside their boxes, which it makes empty; they are read here with \\PSunit=${formatDimen(abs)}`,
        at,
      );
      this.state = { ...this.state, unit: abs };
    } else if (name === 'PSunit' && !(d.value > 0)) {
      this.zeroUnit(d, at);
    } else if (name === 'PSunit') {
      // \PSpicture copies \PSunit and scales its PostScript by it: a change inside the
      // picture would not move anything drawn, and the manual resets it outside only
      if (this.pic)
        this.warn(
          '\\PSunit changed inside a picture; the picture keeps the unit of its \\PSpicture, so this is ignored',
          at,
        );
      else this.state = { ...this.state, unit: d };
    } else if (name === 'PSlinewidth') {
      if (this.pic)
        this.warn(
          '\\PSlinewidth= inside a picture: read as \\setPSlinewidth (the package itself would change the register but not the drawn width)',
          at,
        );
      this.state = { ...this.state, lineWidth: d };
      if (this.pic) this.pic.penWidth = d;
    } else {
      this.state = { ...this.state, markRadius: d };
    }
  }

  /** Where the value of `\name=` starts, for a message about it. */
  private valueStart(at: number, name: string): number {
    let k = this.skipSpaces(at + 1 + name.length);
    if (this.src.charCodeAt(k) === 61) k = this.skipSpaces(k + 1);
    return k;
  }

  private zeroUnit(d: Dimen, at: Pos): void {
    this.error(
      `\\PSunit must be positive (it is the picture's scale), got ${d.value}${d.unit}; the unit stays ${this.state.unit.value}${this.state.unit.unit}`,
      at,
    );
  }
}

function zero(): Dimen {
  return { value: 0, unit: 'pt' };
}
