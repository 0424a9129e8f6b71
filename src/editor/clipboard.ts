/**
 * Copy and Cut: the selected items onto the clipboard as PSpicture TeX that reads back to the
 * same items with the same styles when pasted into any figure (paste.ts), and as SVG for other
 * programs. Items keep their coordinates in picture units (see `adoptItem`). A chunk of its own,
 * loaded on the first Copy (actions/clipboard.ts), with paste.ts.
 */
import type { Figure, Item } from '../figure/types.js';
import { deepEqual } from '../figure/equal.js';
import { dimenEqual, formatDimen } from '../figure/dimen.js';
import { defaultStyle } from '../figure/style.js';
import { resolve } from '../figure/resolve.js';
import { writeItems } from '../tex/writer.js';
import { exportText } from './io.js';
import { tidy } from './rounding.js';
import { translateItem } from './items.js';
import { deleteSelection, selectedItems } from './ops.js';
import { FORMATS } from '../export/formats.js';
import type { ActionContext } from './actions/action.js';
import { COPY_REFUSED, exportOrSay } from './actions/file.js';

/** The first line of copied TeX: the `\PSunit` of the picture it came from, for the paste's message. */
const UNIT_LINE = '% pspictures: copied from a picture with \\PSunit=';

/**
 * `item` of figure `from` in the coordinates of a figure whose origin is `to`: its numbers are
 * kept in picture units (what the same TeX typed into that picture means), so an item with an
 * `\llcoords` of its own is first moved into `from`'s coordinates. Raw PostScript, which has no
 * coordinates to move, keeps its offset from the figure's origin.
 */
export function adoptItem(item: Item, from: Figure, to: readonly [number, number]): Item {
  const fo = from.origin;
  if (item.type === 'ps') {
    const o = item.origin ?? fo;
    const { origin: _, ...rest } = item;
    const moved: [number, number] = [tidy(o[0] - fo[0] + to[0]), tidy(o[1] - fo[1] + to[1])];
    return moved[0] === to[0] && moved[1] === to[1] ? rest : { ...rest, origin: moved };
  }
  if (!item.origin) return item;
  const { origin, ...rest } = item;
  return translateItem(rest as Item, fo[0] - origin[0], fo[1] - origin[1], from);
}

/**
 * The items of `indices`, ready to stand alone: a curve joined to a `\longpath` that is not
 * among them starts its own path instead (the figure would be invalid without it).
 */
function standalone(fig: Figure, indices: readonly number[]): Item[] {
  const out: Item[] = [];
  for (const i of indices) {
    const it = fig.items[i];
    const prev = out[out.length - 1];
    const joined = prev && (prev.type === 'longpath' || prev.style.connect) && indices.includes(i - 1);
    out.push(it.style.connect && !joined ? { ...it, style: { ...it.style, connect: false } } : it);
  }
  return out;
}

/**
 * The selected items as PSpicture TeX: a line naming the source's `\PSunit`, then the writer's
 * own lines for the items, with the state commands their styles need from the state at the
 * start of a picture. With state commands, the lines are one TeX group (`{...}`), so that
 * pasted into a picture of a paper the fill, path macros, marks and mark radius of the copy end
 * with it instead of changing the items after it; the dash and the line width are PostScript
 * state of the picture's special, which a `}` does not undo, so the group ends by setting them
 * back to the start's (`\nodashes`, `\setPSlinewidth{0.5pt}`). Without state commands the items
 * are written bare, as a user types `\PScircle{1 1 0.5}`. The editor reads either the same way.
 */
export function copiedTeX(fig: Figure, indices: readonly number[], precision: number): string {
  const items = standalone(fig, indices).map((it) => adoptItem(it, fig, [0, 0]));
  const body = writeItems({ ...fig, origin: [0, 0], items }, { precision });
  const start = defaultStyle();
  const last = items[items.length - 1]?.style ?? start;
  const back = [
    ...(dimenEqual(last.lineWidth, start.lineWidth) ? [] : [`\\setPSlinewidth{${formatDimen(start.lineWidth)}}`]),
    ...(last.dash ? ['\\nodashes'] : []),
  ];
  const stateful = items.some((it) => it.origin || !deepEqual(it.style, start));
  // the closing brace on a line of its own: the writer's last line may be a comment
  const text = stateful ? `{${body}\n${back.join('\n')}}` : body;
  return `${UNIT_LINE}${formatDimen(fig.unit)}\n${text}\n`;
}

/**
 * The selected items as SVG in the picture's box, or null while the SVG exporter is still
 * loading (the clipboard then gets the TeX alone).
 */
export function copiedSVG(fig: Figure, indices: readonly number[], precision: number): string | null {
  const sub: Figure = { ...fig, items: standalone(fig, indices) };
  try {
    return exportText(sub, resolve(sub), 'svg', precision);
  } catch {
    return null;
  }
}

/** The `\PSunit` named by copied TeX's first line (as written), or null for TeX from elsewhere. */
export function copiedUnit(text: string): string | null {
  const start = text.indexOf(UNIT_LINE);
  if (start < 0 || (start > 0 && text[start - 1] !== '\n')) return null;
  const rest = text.slice(start + UNIT_LINE.length);
  return /^\S+/.exec(rest)?.[0] ?? null;
}

const counted = (n: number) => `${n} item${n === 1 ? '' : 's'}`;

/** Items `sel` onto the clipboard as TeX and SVG; resolves whether the clipboard took them. */
function copyItems(ed: ActionContext, sel: number[]): Promise<boolean> {
  return ed.host.copyText(copiedTeX(ed.figure, sel, ed.ui.precision), copiedSVG(ed.figure, sel, ed.ui.precision));
}

/**
 * Copy (Ctrl+C): the items touched by the selection (a selected point copies its whole item),
 * said in the status line once the clipboard holds them; with nothing selected, what the export
 * panel's Copy gives (the export text), said as such.
 */
export async function copySelection(ed: ActionContext): Promise<void> {
  const sel = selectedItems(ed.ui.selection);
  if (sel.length) {
    const ok = await copyItems(ed, sel);
    return ed.setMessage(
      ok ? `Copied ${counted(sel.length)} as PSpicture TeX: Ctrl+V pastes them into any figure` : COPY_REFUSED,
    );
  }
  const text = exportOrSay(ed);
  if (text === null) return;
  const ok = await ed.host.copyText(text);
  ed.setMessage(
    ok ? `Nothing selected: copied the whole figure as ${FORMATS[ed.ui.exportFormat].label}` : COPY_REFUSED,
  );
}

/**
 * Cut (Ctrl+X): the items touched by the selection copied, then removed (one undo step). They
 * are removed only once the clipboard holds them, and only from the figure they were copied
 * from: a refused copy, or an edit while the clipboard was being written, leaves them in place.
 */
export async function cutSelection(ed: ActionContext): Promise<void> {
  const sel = selectedItems(ed.ui.selection);
  if (!sel.length) return;
  const figure = ed.figure;
  if (!(await copyItems(ed, sel))) return ed.setMessage(`Nothing was cut. ${COPY_REFUSED}`);
  if (ed.figure !== figure) return ed.setMessage('Copied, not cut: the figure changed while it was copied');
  ed.setFigure(deleteSelection(figure, { items: sel, handles: [] }).figure);
  ed.select({ items: [], handles: [] });
  ed.setMessage(`Cut ${counted(sel.length)}: Ctrl+V pastes them, Undo puts them back`);
}
