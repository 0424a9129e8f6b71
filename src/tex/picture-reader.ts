/**
 * The reader's structure around the picture commands: TeX groups (braces, `\begingroup`,
 * LaTeX environments), which save and restore the reader's state and the document's
 * definitions; the picture itself (`\PSpicture{w}{h} ... \endPSpicture`, or the environment),
 * which is a group of its own; and the package's registers `\PSunit`, `\PSlinewidth` and
 * `\PSmarkradius` as assignments.
 */
import { FIGURE_VERSION } from '../figure/types.js';
import type { Dimen, Figure } from '../figure/types.js';
import { formatDimen } from '../figure/dimen.js';
import { ArgumentReader } from './arguments.js';
import { isLetter, isSpace, lookalike } from './scanner.js';
import { MID_LINE } from './input.js';
import type { Pos } from './reader-state.js';
import { scanDimen } from './quantities.js';
import { isOther, showTokens } from './tokens.js';
import { readArgument } from './unexpanded.js';

/** The name of the token that closes an environment's group after its `\endname` (no document can write it). */
export const END_GROUP = '\u0000end:';

/**
 * Where a picture's source lies: `[start, end)` from its `\PSpicture` (or the use of the macro
 * that began it) to just after its end command (or the macro use that held it); `closed` when
 * it has its own end. `through`: the document's macros and registers it was read through;
 * `diagnostics`: the indices `[from, to)` of its diagnostics in the reader's list.
 */
export interface PictureSpan {
  start: number;
  end: number;
  closed: boolean;
  through: string[];
  diagnostics: [number, number];
}

/** What a group on the stack was opened by: a brace, `\begingroup`, or an environment's name. */
export type GroupKind = 0 | 1 | string;

/** @internal groups, pictures and the package's registers; reader.ts adds the main loop */
export class PictureReader extends ArgumentReader {
  protected readonly kinds: GroupKind[] = [];
  /** The macros and registers named in a note that a picture was read through them. */
  private readonly noted = new Set<string>();
  /** Each picture's source span, in source order (for `replacePictures`). */
  readonly spans: PictureSpan[] = [];
  private firstDiagnostic = 0;

  get inPicture(): boolean {
    return this.pic !== null;
  }

  openGroup(kind: GroupKind): void {
    this.stack.push(this.state);
    this.kinds.push(kind);
    this.ex.scope.enter();
  }

  closeGroup(i: Pos): void {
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

  /** `\endgroup`: closes the group of a `\begingroup`. */
  endGroup(at: Pos): void {
    if (this.kinds[this.kinds.length - 1] === 1) this.closeGroup(at);
    else this.warn('\\endgroup without a matching \\begingroup; ignored', at);
  }

  /** `\begin{name}` or `\end{name}`: LaTeX's environments are groups; PSpicture is the picture. */
  environment(word: 'begin' | 'end', at: Pos): void {
    const ex = this.ex;
    const inp = ex.input;
    let env = inp.depth === 0 ? this.literalName(inp.pos) : null;
    let start: number;
    if (env !== null) {
      start = inp.pos + 1;
      inp.pos = start + env.length + 1;
      inp.state = MID_LINE;
    } else {
      const g = readArgument(ex.input, null);
      if (!g) return;
      env = showTokens(g.t, inp.names, g.from, g.to).trim();
      start = g.start;
    }
    if (env === 'PSpicture') {
      return word === 'begin' ? this.beginPicture(at) : this.closePicture(at, '\\end{PSpicture}');
    }
    const macro = ex.meaning(inp.names.token(word === 'begin' ? env : 'end' + env));
    if (word === 'begin') {
      this.openGroup(env);
      if (macro) ex.expandOnce(inp.names.token(env), at);
      return;
    }
    if (macro) {
      // \endname runs inside the group, which closes after it
      inp.pushOne(inp.names.token(END_GROUP + env), start, null);
      inp.pushOne(inp.names.token('end' + env), start, null);
      return;
    }
    this.endEnvironment(env, at);
  }

  /**
   * The name in a group of letters (and `*`) right at `i` of the source (`{center}`), which
   * tokens would give the same; null for anything else (spaces, comments, macros, ...).
   */
  private literalName(i: number): string | null {
    const s = this.src;
    if (s.charCodeAt(i) !== 123) return null;
    let e = i + 1;
    for (let c = s.charCodeAt(e); isLetter(c) || c === 42; c = s.charCodeAt(++e));
    return e > i + 1 && s.charCodeAt(e) === 125 ? s.slice(i + 1, e) : null;
  }

  endEnvironment(env: string, at: Pos): void {
    if (this.kinds[this.kinds.length - 1] === env) this.closeGroup(at);
    else if (env !== 'document') this.warn(`\\end{${env}} does not match the environment open here; ignored`, at);
  }

  /** `\endPSpicture` or `\end{PSpicture}` at `at`. */
  closePicture(at: Pos, end: string): void {
    if (!this.pic) {
      this.warn(`${end} without ${end === '\\endPSpicture' ? '\\PSpicture' : '\\begin{PSpicture}'}`, at);
      return;
    }
    if (this.stack.length > this.pic.base) {
      this.error(`${this.stack.length - this.pic.base} group(s) opened in the picture are not closed at ${end}`, at);
    }
    // the source read so far ends with the end command, or with the macro use it came from
    let stop = this.ex.input.pos;
    while (stop > this.pic.start && isSpace(this.src.charCodeAt(stop - 1))) stop--;
    this.endPicture(stop);
  }

  beginPicture(at: Pos): void {
    const ex = this.ex;
    if (this.pic) {
      this.error('\\PSpicture inside a picture; ignored', at);
      readArgument(ex.input, this.stop);
      readArgument(ex.input, this.stop);
      return;
    }
    this.firstDiagnostic = this.diags.list.length;
    ex.through = typeof at === 'number' ? [] : [at.origin.name];
    ex.inPicture = true;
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
    };
    this.ex.scope.enter();
    this.stopAtEnd = true;
    // the PostScript starts fresh (no dash, the register's width) and \\PSpicture ends \\longpath;
    // marks, the arrowhead length and the path macros are TeX state and carry over, as in the package
    this.state = { ...this.state, connect: false };
  }

  /** Ends the picture; `end` is where its source ends (none for one left open). */
  endPicture(end?: number): void {
    const pic = this.pic!;
    const through = [...this.ex.through];
    this.stack.length = pic.base;
    this.kinds.length = pic.base;
    this.ex.scope.leaveTo(pic.base + 1);
    this.ex.scope.leave();
    this.noteThrough(pic.start);
    this.spans.push({
      start: pic.start,
      end: end ?? pic.start,
      closed: end !== undefined,
      through,
      diagnostics: [this.firstDiagnostic, this.diags.list.length],
    });
    this.ex.inPicture = false;
    this.figures.push(pic.figure);
    this.state = pic.outer;
    this.pic = null;
    this.stopAtEnd = false;
  }

  /**
   * Says that the picture starting at `at` was read through the document's macros and
   * registers, when it was and some of them were not named before (a document that draws
   * every picture through the same macros is told once).
   */
  private noteThrough(at: number): void {
    const through = this.ex.through;
    this.ex.through = [];
    if (through.every((x) => this.noted.has(x))) return;
    for (const x of through) this.noted.add(x);
    const names = through.map((x) => (x === 'csname' ? '\\csname' : '\\' + x)).join(', ');
    this.warn(
      `the picture is read through the document's macros and registers (${names}); written back, it is plain PSpicture TeX with their values, without them (later pictures read through only these are not noted again)`,
      at,
    );
  }

  /** `\PSunit=dimen` and the like, with or without `=`. */
  assignPs(name: string, at: Pos): void {
    const ex = this.ex;
    ex.skipSpaces(true);
    const t = ex.nextExpanded();
    if (!isOther(t, 61)) ex.back(t);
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
    if (!this.fits(d, r.sp, valueAt, name)) return;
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
      this.error(
        `\\PSunit must be positive (it is the picture's scale), got ${d.value}${d.unit}; the unit stays ${this.state.unit.value}${this.state.unit.unit}`,
        at,
      );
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
}

function zero(): Dimen {
  return { value: 0, unit: 'pt' };
}
