/**
 * The style controls of the inspector: line width, dash, marks, arrowhead, fill and stroke, for
 * the selection or (nothing selected) the style new items get; only those the item type uses.
 */
import type { Item, Style } from '../../figure/types.js';
import type { Editor } from '../editor.js';
import { checkField, dimenField, numberField, selectField } from './fields.js';
import type { Field } from './fields.js';

/** The style fields for items of `type` ('all': several items, or the style of new items). */
export function styleFields(
  ed: Editor,
  get: () => Style,
  add: (f: Field) => HTMLElement,
  type: Item['type'] | 'all',
): HTMLElement[] {
  const set = (patch: Partial<Style>) => ed.dispatch('style', patch);
  const out: HTMLElement[] = [
    add(
      dimenField(
        'Line width',
        () => get().lineWidth,
        (d) => {
          if (d.value >= 0) set({ lineWidth: d });
        },
      ),
    ),
    add(
      checkField(
        'Dashed',
        () => get().dash !== null,
        (v) => set({ dash: v ? { value: 2.5, unit: 'pt' } : null }),
      ),
    ),
  ];
  if (get().dash)
    out.push(
      add(
        dimenField(
          'Dash length',
          () => get().dash ?? { value: 2.5, unit: 'pt' },
          (d) => {
            if (d.value > 0) set({ dash: d });
          },
        ),
      ),
    );
  if (type === 'all' || type === 'spline' || type === 'polyline' || type === 'marks') {
    out.push(
      add(
        selectField(
          'Marks at points',
          [
            ['none', 'None (\\nomarks)'],
            ['ps', 'PS marks (\\putPSmarks)'],
            ['tex', 'TeX marks (\\putTeXmarks)'],
          ],
          () => get().marks,
          (v) => set({ marks: v }),
        ),
      ),
    );
    out.push(
      add(
        dimenField(
          'Mark radius',
          () => get().markRadius,
          (d) => {
            if (d.value > 0) set({ markRadius: d });
          },
        ),
      ),
    );
  }
  if (type === 'all' || type === 'arrow') {
    out.push(
      add(
        checkField(
          'Default arrowhead (10 \u00d7 line width)',
          () => get().arrowheadLength === null,
          (v) => set({ arrowheadLength: v ? null : { value: 5, unit: 'pt' } }),
        ),
      ),
    );
    if (get().arrowheadLength)
      out.push(
        add(
          dimenField(
            'Arrowhead length',
            () => get().arrowheadLength ?? { value: 5, unit: 'pt' },
            (d) => {
              if (d.value > 0) set({ arrowheadLength: d });
            },
          ),
        ),
      );
  }
  if (type !== 'label' && type !== 'arrow') {
    out.push(
      add(
        checkField(
          'Fill',
          () => get().fill !== null,
          (v) => set({ fill: v ? 0.8 : null }),
        ),
      ),
    );
    if (get().fill !== null)
      out.push(
        add(
          numberField(
            'Fill gray (0 black, 1 white)',
            () => get().fill ?? 0.8,
            (v) => set({ fill: Math.min(1, Math.max(0, v)) }),
            { step: 0.05, min: 0, max: 1 },
          ),
        ),
      );
    out.push(
      add(
        checkField(
          'Stroke',
          () => get().stroke,
          (v) => set({ stroke: v }),
        ),
      ),
    );
  }
  return out;
}
