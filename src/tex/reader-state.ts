/**
 * What the picture commands see of the reader: the state TeX groups save, the picture being
 * read, and `CommandContext`, the narrow interface a command handler works through (it reads
 * its arguments, reports, and adds items; it never sees the reader itself).
 */
import type { Dimen, Figure, Item, MarkStyle } from '../figure/types.js';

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

/** An item as read, before the reader gives it the style in force. */
export type BareItem = Item extends infer T
  ? T extends Item
    ? Omit<T, 'style'> & { style?: T['style'] }
    : never
  : never;

/**
 * Where something was read: an offset in the source, or, inside a macro's expansion, the
 * offset of the token together with the expansion it came from (see `Origin`).
 */
export type Pos = number | ExpandedPos;

/** A position inside an expansion. */
export interface ExpandedPos {
  /** Offset of the token in the source (in the macro's definition, or in an argument). */
  at: number;
  origin: Origin;
}

/** The expansion of one macro use. */
export interface Origin {
  /** The macro's name, without the backslash. */
  name: string;
  /** Offset of the macro's definition (`\def`, `\newcommand`, ...). */
  defAt: number;
  /** Offsets of its body in the source: a token between them was written in the definition. */
  bodyStart: number;
  bodyEnd: number;
  /** Offset of the outermost use in the source (where the reader was when expansion began). */
  useAt: number;
}

/** The picture being read. */
export interface Picture {
  figure: Figure;
  /** Offset of its `\PSpicture`. */
  start: number;
  /** Depth of the group stack at `\PSpicture`: braces inside must not go below it. */
  base: number;
  /** The state to restore at `\endPSpicture` (the picture is a TeX group). */
  outer: ReaderState;
  /** The `\llcoords` in force. */
  origin: [number, number];
  /** Whether the figure's origin was set by a `\llcoords` before the first item. */
  originSet: boolean;
  /** Guide points from a `%pspictures-guides` line, for the next spline. */
  pendingGuides: [number, number, number, number] | null;
  /** Whether the curves after the last `\longpath` were warned that `\newpath` discards it. */
  joinWarned?: boolean;
  /**
   * PostScript state of the picture's one special, which a `}` does not undo (as `origin`):
   * the width drawn with (`\setPSlinewidth` writes `setlinewidth`) and the dash (`\setdash`).
   */
  penWidth: Dimen;
  dash: Dimen | null;
}

/** A point list read; `ok` is false when it held a fault (already reported). */
export interface NumberList {
  nums: number[];
  ok: boolean;
}

/** A dimension argument read: its value, and how it was written (to recognise `10\PSlinewidth`). */
export interface DimenArg {
  dimen: Dimen;
  /** The factor and the register or unit as written, or null when not of that form. */
  raw: { value: number; unit: string } | null;
}

/**
 * What a command handler needs: the state, the picture, its arguments (each an undelimited
 * TeX argument: one token or a braced group, macros in it expanded as TeX expands them), the
 * diagnostics, and a place for items. The reader implements it.
 */
export interface CommandContext {
  readonly state: ReaderState;
  setState(patch: Partial<ReaderState>): void;
  error(message: string, at: Pos): void;
  warn(message: string, at: Pos): void;
  /** Reads a point list argument of `cmd` (numbers as the package's `\PS@scanlist` reads them). */
  numbers(cmd: string, what?: string): NumberList;
  /** Reads an argument of `cmd` as TeX text (a label, PostScript code); null on a fault (reported). */
  text(cmd: string, what: string): string | null;
  /** Reads a dimension argument of `cmd`; null on a fault (reported). */
  dimen(cmd: string, what: string): DimenArg | null;
  /** Adds an item with the current style and origin to the picture. */
  addItem(bare: BareItem): void;
}

/** Reads one command at `at` (its arguments follow in the input) inside the picture `pic`. */
export type Handler = (ctx: CommandContext, pic: Picture, at: Pos) => void;
