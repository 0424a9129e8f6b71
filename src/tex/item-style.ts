/**
 * The style a picture's items are given: the drawing state in force when each was read. Most
 * items of a document are drawn in the same state, so they share one frozen style object,
 * made anew only when the state changes (a figure holds what it means, not a copy per item;
 * the figure model replaces a style, never mutates one, and a frozen style enforces that).
 */
import type { Dimen, Item, Style } from '../figure/types.js';
import type { BareItem, Picture, ReaderState } from './reader-state.js';

/** @internal the reader's last style made, given again while the state stays the same */
export class StyleCache {
  private last: Style | null = null;

  /**
   * The style of an item read now: the drawn width and dash of the picture (`penWidth`,
   * `dash`), the rest from the state `st`; `arrow` for an arrow, whose default arrowhead
   * follows the register `\PSlinewidth`.
   */
  styleOf(pic: Picture, st: ReaderState, arrow: boolean): Style {
    // the arrowhead's default length is 10\PSlinewidth, the register, which a } may have set back
    // while the drawn width stayed: then it is that length, given explicitly
    const head =
      st.arrowheadLength ??
      (arrow && !dimenEq(pic.penWidth, st.lineWidth)
        ? { value: 10 * st.lineWidth.value, unit: st.lineWidth.unit }
        : null);
    const s = this.last;
    if (
      s !== null &&
      dimenEq(s.lineWidth, pic.penWidth) &&
      optionalEq(s.dash, pic.dash) &&
      s.marks === st.marks &&
      dimenEq(s.markRadius, st.markRadius) &&
      optionalEq(s.arrowheadLength, head) &&
      s.fill === st.fill &&
      s.stroke === st.stroke &&
      s.newpath === st.newpath &&
      s.connect === st.connect
    )
      return s;
    return (this.last = Object.freeze({
      lineWidth: frozen(pic.penWidth),
      dash: pic.dash && frozen(pic.dash),
      marks: st.marks,
      markRadius: frozen(st.markRadius),
      arrowheadLength: head && frozen(head),
      fill: st.fill,
      stroke: st.stroke,
      newpath: st.newpath,
      connect: st.connect,
    }));
  }
}

/** Gives `bare` the style and origin in force and adds it to the picture `pic`. */
export function addItemTo(pic: Picture, st: ReaderState, styles: StyleCache, bare: BareItem): void {
  const item = bare as Item;
  item.style = styles.styleOf(pic, st, item.type === 'arrow');
  const fo = pic.figure.origin;
  if (pic.origin[0] !== fo[0] || pic.origin[1] !== fo[1]) item.origin = [pic.origin[0], pic.origin[1]];
  if (pic.pendingGuides) {
    if (item.type === 'spline' && !item.guides) item.guides = pic.pendingGuides;
    pic.pendingGuides = null;
  }
  pic.figure.items.push(item);
}

/** A frozen copy of a dimension (the reader's own objects stay its own). */
function frozen(d: Dimen): Dimen {
  return Object.freeze({ value: d.value, unit: d.unit });
}

function dimenEq(a: Dimen, b: Dimen): boolean {
  return a.value === b.value && a.unit === b.unit;
}

function optionalEq(a: Dimen | null, b: Dimen | null): boolean {
  return a === null || b === null ? a === b : dimenEq(a, b);
}
