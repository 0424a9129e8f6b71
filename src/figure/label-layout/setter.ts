/**
 * What the text and math typesetters share: the metrics, the warnings of the label, the
 * character boxes (with a stand-in for a character no face has), and dimensions and glue read
 * as TeX reads them.
 */
import { glue, type CharNode, type GlueNode, type Node } from './boxes.js';
import type { FaceId, LabelMetrics } from './metrics.js';
import { exEm } from './sizes.js';
import type { Token, Tokens } from './tokens.js';

/** The text state that groups save and restore: face and size (pt). */
export interface TextState {
  face: FaceId;
  size: number;
}

/** pt per unit (The TeXbook, chapter 10). */
const UNITS: Record<string, number> = {
  pt: 1,
  bp: 72.27 / 72,
  mm: 72.27 / 25.4,
  cm: 72.27 / 2.54,
  in: 72.27,
  pc: 12,
  dd: 1238 / 1157,
  cc: (12 * 1238) / 1157,
  sp: 1 / 65536,
};
const UNIT_LIST = Object.entries(UNITS);

export class Setter {
  readonly warnings: string[] = [];
  /**
   * `metrics`: where the glyphs come from. `textMode`: text mode's list builder (text.ts), for
   * `\text` and friends in math: given here by the layout, so that math (which text mode calls
   * for `$...$`) does not import text mode back.
   */
  constructor(
    readonly metrics: LabelMetrics,
    private readonly textMode: (s: Setter, tokens: Token[], st: TextState) => Node[],
  ) {}

  /** The horizontal list of `tokens` set in text mode in state `st`. */
  textList(tokens: Token[], st: TextState): Node[] {
    return this.textMode(this, tokens, st);
  }

  warn(message: string): void {
    if (!this.warnings.includes(message)) this.warnings.push(message);
  }

  /** The box of one character; a character the face lacks comes from the math or roman face, else is a '?' with a warning. */
  char(face: FaceId, ch: string, size: number): CharNode {
    const m = this.metrics;
    const other: FaceId = face !== 'math' ? 'math' : 'rm';
    const own = m.glyph(face, ch, size);
    const g = own ?? m.glyph(other, ch, size);
    if (!g) {
      this.warn(
        `no glyph for '${ch}' (U+${ch.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')}): shown as '?'`,
      );
      return this.char('rm', '?', size);
    }
    const used: FaceId = own ? face : other;
    return {
      t: 'char',
      face: used,
      ch,
      size,
      width: g.width * size,
      height: Math.max(0, g.top) * size,
      depth: Math.max(0, -g.bottom) * size,
      italic: g.italic * size,
      sx: 1,
      sy: 1,
      raise: 0,
      unknown: false,
    };
  }

  /** An unknown command shown as its name, in the typewriter face (flagged for a distinct colour). */
  unknown(name: string, size: number): CharNode[] {
    this.warn(`unknown command \\${name}: shown as its name`);
    return [...`\\${name}`].map((ch) => {
      const n = this.char('tt', ch, size);
      n.unknown = true;
      return n;
    });
  }

  /**
   * A dimension (`4pt`, `-.5em`, `1.2\fontdimen`-free forms only); em and ex of `st`'s face;
   * `mu` when `mu` (the math unit, pt) is given. Missing: 0 with a warning.
   */
  dimen(ts: Tokens, st: TextState, what: string, mu?: number): number {
    const n = ts.number();
    if (n === null) {
      this.warn(`${what}: a dimension is missing (read as 0pt)`);
      return 0;
    }
    ts.keyword('true');
    let f: number | null = null;
    for (let k = 0; k < UNIT_LIST.length && f === null; k++) if (ts.keyword(UNIT_LIST[k][0])) f = UNIT_LIST[k][1];
    if (f === null && ts.keyword('em')) f = exEm(st.face, st.size).em;
    if (f === null && ts.keyword('ex')) f = exEm(st.face, st.size).ex;
    if (f === null && mu !== undefined && ts.keyword('mu')) f = mu;
    if (f !== null) {
      // TeX takes one optional space after the unit
      if (ts.peek()?.k === 'space') ts.next();
      return n * f;
    }
    this.warn(`${what}: a unit is missing after ${n} (read as pt)`);
    return n;
  }

  /** Glue: a dimension, then optional `plus` and `minus` parts, finite or fil, fill, filll. */
  glue(ts: Tokens, st: TextState, what: string, mu?: number): GlueNode {
    const g = glue(this.dimen(ts, st, what, mu));
    for (const part of ['plus', 'minus'] as const) {
      if (!ts.keyword(part)) continue;
      let amount: number, order: number;
      const save = ts.i;
      const n = ts.number();
      if (n !== null && ts.keyword('fil')) {
        order = 1;
        while (ts.keyword('l')) order++;
        amount = n;
      } else {
        ts.i = save;
        amount = this.dimen(ts, st, what, mu);
        order = 0;
      }
      if (part === 'plus') {
        g.stretch = amount;
        g.stretchOrder = Math.min(order, 3);
      } else {
        g.shrink = amount;
        g.shrinkOrder = Math.min(order, 3);
      }
    }
    return g;
  }
}
