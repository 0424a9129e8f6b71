/**
 * The inspector: the selection's properties (parameterization, style, points, a label's text,
 * a circle's centre and radius ...) or, with nothing selected, the picture's (size, \PSunit,
 * origin), the grid, and the style new items get. Rebuilt when the selection's shape changes,
 * refreshed in place otherwise (so typing is never interrupted).
 */
import type { Dimen, Item, LabelItem } from '../../figure/types.js';
import type { Editor } from '../editor.js';
import type { ActionArgs } from '../actions/action.js';
import { selectedItems } from '../ops.js';
import { hasPointList } from '../items.js';
import { h } from './dom.js';
import {
  checkField,
  dimenField,
  rawCodeMark,
  numberField,
  pairField,
  selectField,
  textField,
  UNITS,
} from './fields.js';
import type { Field } from './fields.js';
import { PointsTable } from './points-table.js';
import type { itemRawCode as ItemRawCode } from '../../figure/raw-code.js';
import { loadRawCode } from '../foreign.js';
import { arrangeFields } from './arrange-section.js';
import { styleFields } from './style-fields.js';

const NAMES: Record<Item['type'], string> = {
  spline: 'Spline',
  polyline: 'Polyline',
  circle: 'Circle',
  arc: 'Arc',
  arrow: 'Arrow',
  label: 'Label',
  marks: 'Marks',
  ps: 'PostScript',
  longpath: 'Long path',
};

/**
 * The raw-code tables are not in the first download: the mark on a selected label or `\PS` item
 * appears once they have loaded (a moment after the first paint; the fields refresh then).
 */
let itemRawCode: typeof ItemRawCode | null = null;

export class Inspector {
  readonly el: HTMLElement;
  private key = '';
  private fields: Field[] = [];
  private table: PointsTable | null = null;
  private labelInput: HTMLInputElement | HTMLTextAreaElement | null = null;
  private revealed = '';

  constructor(private ed: Editor) {
    this.el = h('section', { class: 'inspector', 'aria-label': 'Properties' });
    this.update();
    if (!itemRawCode)
      void loadRawCode().then((m) => {
        itemRawCode = m.itemRawCode;
        this.update();
      });
  }

  /** Rebuild if the selection's shape changed, else refresh the values. */
  update(): void {
    const ed = this.ed;
    const items = selectedItems(ed.ui.selection);
    let key = items.length
      ? items
          .map(
            (i) =>
              `${i}:${ed.figure.items[i]?.type}:${(ed.figure.items[i] as { kind?: string })?.kind ?? ''}:${(ed.figure.items[i] as { closed?: boolean })?.closed ?? ''}:${(ed.figure.items[i] as { points?: number[] })?.points?.length ?? ''}`,
          )
          .join(',')
      : `picture:${ed.figure.items.length === 0}`;
    const st = items.length ? ed.figure.items[items[0]]?.style : ed.ui.style;
    const styleKey = st ? `${st.dash !== null}${st.arrowheadLength !== null}${st.fill !== null}` : '';
    const label = items.length === 1 ? ((ed.figure.items[items[0]] as { align?: string }).align ?? '') : '';
    key += `|${styleKey}|${label}`;
    if (key !== this.key) {
      this.key = key;
      this.build(items);
    } else {
      for (const f of this.fields) f.refresh();
      this.table?.refresh();
    }
    // Bring a newly selected point's row into view.
    const hs = ed.ui.selection.handles;
    const one = hs.length === 1 ? `${hs[0].item}:${hs[0].h}` : '';
    if (one && one !== this.revealed && this.table) {
      this.table.reveal(hs[0].h);
      this.table.render();
    }
    this.revealed = one;
  }

  /** Per painted frame during a drag: just the visible table rows. */
  refreshTable(): void {
    this.table?.refresh();
  }

  focusLabel(): void {
    this.update();
    this.labelInput?.focus();
    this.labelInput?.select();
  }

  private build(items: number[]): void {
    const ed = this.ed;
    this.fields = [];
    this.table = null;
    this.labelInput = null;
    const sections: HTMLElement[] = [];
    const add = (f: Field) => {
      this.fields.push(f);
      return f.el;
    };
    const section = (title: string, ...els: (HTMLElement | null)[]) =>
      h('div', { class: 'insp-section' }, h('h2', {}, title), ...els);

    if (!items.length) {
      const fig = () => ed.figure;
      const pic = (patch: ActionArgs['picture']) => ed.dispatch('picture', patch);
      const units = ['PSunit', ...UNITS] as Dimen['unit'][];
      sections.push(
        section(
          'Picture',
          add(
            dimenField(
              'Width',
              () => fig().width,
              (d) => pic({ width: d }),
              units,
            ),
          ),
          add(
            dimenField(
              'Height',
              () => fig().height,
              (d) => pic({ height: d }),
              units,
            ),
          ),
          add(
            dimenField(
              '\\PSunit',
              () => fig().unit,
              (d) => {
                if (d.value > 0) pic({ unit: d });
              },
            ),
          ),
          add(
            pairField(
              'Origin (\\llcoords)',
              () => fig().origin,
              (x, y) => pic({ origin: [x, y] }),
            ),
          ),
        ),
      );
      sections.push(
        section(
          'Grid',
          add(
            numberField(
              'Step',
              () => ed.ui.grid.step,
              (v) => ed.dispatch('gridStep', v),
              { min: 0 },
            ),
          ),
          add(
            checkField(
              'Snap to grid (Alt bypasses)',
              () => ed.ui.grid.snap,
              () => ed.dispatch('snap'),
            ),
          ),
          add(
            checkField(
              'Snap to other items (Alt bypasses)',
              () => ed.ui.grid.objects,
              () => ed.dispatch('snapObjects'),
            ),
          ),
        ),
      );
      sections.push(section('Style of new items', ...styleFields(ed, () => ed.ui.style, add, 'all')));
    } else {
      const first = ed.figure.items[items[0]];
      const many = items.length > 1;
      const title = many ? `${items.length} items` : NAMES[first.type];
      const body: (HTMLElement | null)[] = [];
      if (!many && (first.type === 'ps' || first.type === 'label'))
        body.push(
          add(
            rawCodeMark(() => (ed.figure.items[items[0]] && itemRawCode ? itemRawCode(ed.figure.items[items[0]]) : [])),
          ),
        );
      if (!many) body.push(...this.itemFields(items[0], add));
      const splines = items.filter((i) => ed.figure.items[i]?.type === 'spline');
      if (splines.length) {
        body.push(
          add(
            selectField(
              'Parameterization',
              [
                ['uniform', 'Uniform (as the TeX package computes)'],
                ['chordal', 'Chordal'],
                ['centripetal', 'Centripetal'],
              ],
              () => (ed.figure.items[splines[0]] as { parameterization: 'uniform' }).parameterization ?? 'uniform',
              (v) => ed.dispatch('parameterization', v),
            ),
          ),
        );
      }
      sections.push(section(title, ...body));
      sections.push(section('Arrange', ...arrangeFields(ed).map(add)));
      if (!many && hasPointList(first)) {
        this.table = new PointsTable(ed, items[0]);
        sections.push(section('Points', this.table.el));
      }
      sections.push(
        section(
          'Style',
          ...styleFields(ed, () => ed.figure.items[items[0]]?.style ?? ed.ui.style, add, many ? 'all' : first.type),
        ),
      );
    }
    this.el.replaceChildren(...sections);
  }

  private itemFields(i: number, add: (f: Field) => HTMLElement): HTMLElement[] {
    const ed = this.ed;
    const it = () => ed.figure.items[i] as Item;
    const set = (patch: Partial<Item>) => ed.dispatch('item.set', { item: i, patch });
    const num = (label: string, key: string) =>
      add(
        numberField(
          label,
          () => (it() as unknown as Record<string, number>)[key] ?? 0,
          (v) => set({ [key]: v }),
        ),
      );
    const item = it();
    switch (item.type) {
      case 'spline': {
        const n = item.points.length / 2;
        return [
          h(
            'p',
            { class: 'insp-note' },
            `${item.kind[0].toUpperCase()}${item.kind.slice(1)}, ${n} points`,
            item.kind === 'parabolic' || item.parameterization !== 'uniform'
              ? h('span', { class: 'badge' }, 'written as computed curve')
              : null,
          ),
        ];
      }
      case 'polyline':
        return [
          add(
            checkField(
              'Closed (\\PScline)',
              () => (it() as { closed: boolean }).closed,
              (v) => set({ closed: v }),
            ),
          ),
        ];
      case 'circle':
        return [num('x', 'x'), num('y', 'y'), num('Radius', 'r')];
      case 'arc':
        return [num('x', 'x'), num('y', 'y'), num('Radius', 'r'), num('Start angle', 'start'), num('End angle', 'end')];
      case 'label': {
        const t = textField(
          'TeX',
          () => (it() as LabelItem).text,
          (v) => set({ text: v }),
        );
        this.labelInput = t.input;
        this.fields.push(t);
        return [
          t.el,
          add(
            selectField(
              'Placement',
              [
                ['right', 'Right of the point (\\RTX)'],
                ['left', 'Left of the point (\\LTX)'],
                ['center', 'Centred (\\CTX)'],
                ['zero', 'Zero width (\\TX)'],
                ['rotate', 'Rotated (\\rotateRTX)'],
              ],
              () => (it() as LabelItem).align,
              (v) => set({ align: v, angle: v === 'rotate' ? ((it() as LabelItem).angle ?? 0) : undefined }),
            ),
          ),
          add(
            pairField(
              'Point',
              () => [(it() as LabelItem).x, (it() as LabelItem).y],
              (x, y) => set({ x, y }),
            ),
          ),
          ...(item.align === 'rotate' ? [num('Angle (clockwise)', 'angle')] : []),
        ];
      }
      case 'marks':
        return [
          add(
            selectField(
              'Mark',
              [
                ['ps', 'PS mark (\\PSmark)'],
                ['tex', 'TeX mark (\\TeXmark)'],
              ],
              () => (it() as { mark: 'ps' }).mark,
              (v) => set({ mark: v }),
            ),
          ),
        ];
      case 'ps': {
        const t = textField(
          'PostScript',
          () => (it() as { code: string }).code,
          (v) => set({ code: v }),
          true,
        );
        this.fields.push(t);
        return [t.el];
      }
      case 'longpath':
        return [
          add(
            pairField(
              'Start',
              () => [(it() as { x: number }).x, (it() as { y: number }).y],
              (x, y) => set({ x, y }),
            ),
          ),
        ];
      default:
        return [];
    }
  }

  /** Rebuild on the next update (a style toggle adds or removes fields). */
  invalidate(): void {
    this.key = '';
  }
}
