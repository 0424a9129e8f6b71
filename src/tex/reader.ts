/**
 * The reader's main loop: one pass over the source, reading the text around and in the
 * pictures straight from the characters (a document without macros costs no tokens), and each
 * control sequence through one table lookup by its index: the document's meaning if it gave
 * one (a macro is expanded, the pending lists it leaves read token by token), else what the
 * reader does at it (`ACTIONS`: structure, definitions, registers, the picture commands).
 */
import { defaultStyle } from '../figure/style.js';
import { readBlock } from './parse-block.js';
import { PICTURE_COMMANDS } from './commands.js';
import { define, letCommand, newcommand, newenvironment, newif, type DefinitionContext } from './definitions.js';
import { BRANCH_WORDS, CONDITIONALS } from './conditionals.js';
import { strokeCode } from './idioms.js';
import { EOF, SKIP_BLANKS } from './input.js';
import { END_GROUP, PictureReader } from './picture-reader.js';
import { LAYOUT_PARAMETERS } from './internals.js';
import type { Handler, Pos, ReaderState } from './reader-state.js';
import { ALLOCATOR_NAMES, allocate, arithmetic, assign, setLength, targetOf } from './registers.js';
import { isLetter, isSpace, lookalike } from './scanner.js';
import { CAT_BEGIN, CAT_END, CAT_SPACE, CS_BASE, catOf, codeOf, isCs } from './tokens.js';
import { readArgument } from './unexpanded.js';

// character codes as local constants: hot loops read them (imported bindings can be getters)
const BACKSLASH = 92,
  LBRACE = 123,
  PERCENT = 37,
  RBRACE = 125;

/** The prefixes read before a command (`\global`, `\long`), as bits. */
const GLOBAL = 1,
  LONG = 2;

/** What the reader does at one of its control sequences, read as `t` at `at` after `prefix`. */
type Action = (r: Reader, t: number, at: Pos, prefix: number) => void;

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
const IGNORED = ['relax', 'par', 'ignorespaces', 'long', 'outer', 'protected', 'noindent', 'indent'];

const expand: Action = (r, t, at) => void r.ex.expandOnce(t, at);
const assignTarget: Action = (r, t, at, prefix) => {
  const target = targetOf(r.ex, t, at);
  if (target) assign(r.ex, target, (prefix & GLOBAL) !== 0, at);
};

/** The reader's own control sequences and what it does at each (unless the document redefines them). */
const ACTIONS: ReadonlyArray<readonly [string, Action]> = [
  ['PSpicture', (r, _t, at) => r.beginPicture(at)],
  ['endPSpicture', (r, _t, at) => r.closePicture(at, '\\endPSpicture')],
  ['begin', (r, _t, at) => r.environment('begin', at)],
  ['end', (r, _t, at) => r.environment('end', at)],
  ...['PSunit', 'PSlinewidth', 'PSmarkradius'].map((name): [string, Action] => [
    name,
    (r, _t, at) => r.assignPs(name, at),
  ]),
  ...['def', 'gdef', 'edef', 'xdef'].map((name): [string, Action] => [
    name,
    (r, _t, at, prefix) => define(r, name, at, (prefix & GLOBAL) !== 0, (prefix & LONG) !== 0),
  ]),
  ['let', (r, _t, at, prefix) => letCommand(r, at, (prefix & GLOBAL) !== 0)],
  ['global', (r, _t, _at, prefix) => void (r.prefix = prefix | GLOBAL)],
  ['long', (r, _t, _at, prefix) => void (r.prefix = prefix | LONG)],
  ...['newcommand', 'renewcommand', 'providecommand', 'DeclareRobustCommand'].map((name): [string, Action] => [
    name,
    (r, _t, at) => newcommand(r, name, at),
  ]),
  ...['newenvironment', 'renewenvironment'].map((name): [string, Action] => [
    name,
    (r, _t, at) => newenvironment(r, name, at),
  ]),
  ...['advance', 'multiply', 'divide'].map((name): [string, Action] => [
    name,
    (r, _t, at, prefix) => arithmetic(r.ex, name, (prefix & GLOBAL) !== 0, at),
  ]),
  ...['setlength', 'addtolength'].map((name): [string, Action] => [name, (r, _t, at) => setLength(r.ex, name, at)]),
  ...ALLOCATOR_NAMES.map((name): [string, Action] => [name, (r, _t, at) => allocate(r.ex, name, at)]),
  ...['dimen', 'count', 'skip', ...LAYOUT_PARAMETERS].map((name): [string, Action] => [name, assignTarget]),
  ['begingroup', (r) => r.openGroup(1)],
  ['endgroup', (r, _t, at) => r.endGroup(at)],
  ['bgroup', (r) => r.openGroup(0)],
  ['egroup', (r, _t, at) => r.closeGroup(at)],
  ['makeatletter', (r) => void (r.ex.input.atLetter = true)],
  ['makeatother', (r) => void (r.ex.input.atLetter = false)],
  ['documentclass', (r) => void (r.ex.latex = true)],
  ['documentstyle', (r) => void (r.ex.latex = true)],
  ...[
    'expandafter',
    'csname',
    'the',
    'number',
    'romannumeral',
    'string',
    'noexpand',
    ...CONDITIONALS,
    ...BRANCH_WORDS,
  ].map((name): [string, Action] => [name, expand]),
  ['newif', (r, _t, at) => newif(r, at)],
  ...IGNORED.map((name): [string, Action] => [name, () => {}]),
  ['newpath', (r) => r.pathMacro('newpath')],
  ['stroke', (r) => r.pathMacro('stroke')],
  ...Object.entries(PICTURE_COMMANDS).map(([name, h]): [string, Action] => [
    name,
    (r, _t, at) => r.pictureCommand(name, h, at),
  ]),
];

/** @internal the reader: one pass over the source */
export class Reader extends PictureReader implements DefinitionContext {
  /** The prefixes (`GLOBAL`, `LONG`) for the next command. */
  prefix = 0;
  /** What to do at each control sequence, by its index (the names of `ACTIONS` are indexed first). */
  private readonly actions: Action[] = [];

  constructor(src: string) {
    super(src, INITIAL);
    const names = this.ex.input.names;
    for (const [name, action] of ACTIONS) this.actions[names.token(name) - CS_BASE] = action;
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
    const t = inp.names.tokenOf(s, i + 1, e);
    inp.pos = this.skipSpaces(e);
    inp.state = SKIP_BLANKS;
    this.dispatch(t, i);
    if (inp.depth > 0) this.drain();
    // back in the source, with nothing pending: the lists of this command's expansions are done
    inp.release();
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
      if (isCs(t)) {
        stray = false;
        this.dispatch(t, ex.pos());
        continue;
      }
      const cat = catOf(t);
      if (cat === CAT_BEGIN) this.openGroup(0);
      else if (cat === CAT_END) this.closeGroup(ex.pos());
      else if (this.pic && cat !== CAT_SPACE && !stray) {
        stray = true;
        this.strayWarning(String.fromCharCode(codeOf(t)), ex.pos());
      }
      if (cat === CAT_BEGIN || cat === CAT_END) stray = false;
    }
  }

  /** One control sequence `t`, read at `at`; its arguments follow in the input. */
  private dispatch(t: number, at: Pos): void {
    const ex = this.ex;
    const prefix = this.prefix;
    this.prefix = 0;
    const m = ex.meaning(t);
    if (m) {
      if (m.kind === 'macro') return ex.expandMacro(m.macro, at);
      if (m.kind === 'register') {
        ex.noteThrough(ex.name(t));
        return assign(ex, { type: m.type, key: 'reg:' + m.key, name: m.name }, (prefix & GLOBAL) !== 0, at);
      }
      if (m.kind === 'char') {
        if (catOf(m.t) === CAT_BEGIN) this.openGroup(0);
        else if (catOf(m.t) === CAT_END) this.closeGroup(at);
        return;
      }
      // one of our commands under another name (an expandable one is expanded as itself, so a
      // switch of \newif is named as written)
      if (ex.expandOnce(t, at)) return;
      t = m.t;
    }
    const action = this.actions[t - CS_BASE];
    if (action) return action(this, t, at, prefix);
    const name = ex.name(t);
    if (name.startsWith(END_GROUP)) return this.endEnvironment(name.slice(END_GROUP.length), at);
    if (this.pic) this.unknownInPicture(name, at);
  }

  /** A picture command `name` (its handler `h`) at `at`. */
  pictureCommand(name: string, h: Handler, at: Pos): void {
    if (this.pic) return h(this, this.pic, at);
    if (OUTSIDE.has(name)) return h(this, null as never, at);
    this.warn(`\\${name} is a picture command; outside \\PSpicture it is ignored`, at);
  }

  /** `\newpath` and `\stroke` in a picture: the PostScript they stand for, as the path macros say. */
  pathMacro(name: 'newpath' | 'stroke'): void {
    if (!this.pic) return;
    const st = this.state;
    const code = name === 'newpath' ? (st.newpath ? 'newpath' : '') : strokeCode(st.fill, st.stroke);
    if (code) this.addItem({ type: 'ps', code });
  }

  private unknownInPicture(name: string, at: Pos): void {
    this.warn(`unknown command \\${name} in the picture; ignored`, at);
    // its arguments, if any, go with it
    const ex = this.ex;
    for (;;) {
      ex.skipSpaces(false);
      const t = ex.input.next();
      ex.back(t);
      if (t === EOF || isCs(t) || catOf(t) !== CAT_BEGIN) return;
      if (!readArgument(ex.input, this.stop)) return;
    }
  }

  protected override ownCommand(t: number): boolean {
    return this.actions[t - CS_BASE] !== undefined;
  }
}
