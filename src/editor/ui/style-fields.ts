/**
 * The style controls of the inspector: line width, dash, marks, arrowhead, fill and stroke, for
 * the selection or (nothing selected) the style new items get; only those the item type uses.
 */
import type { Dimen, Item, Style } from '../../figure/types.js';
import type { Editor } from '../editor.js';
import { checkField, dimenField, numberField, selectField } from './fields.js';
import type { Field } from './fields.js';

/** The dash a Dashed checkbox turns on, and the arrowhead length an unchecked Default gives. */
const DEFAULT_DASH: Dimen = { value: 2.5, unit: 'pt' };
const DEFAULT_ARROWHEAD: Dimen = { value: 5, unit: 'pt' };

/** The style fields for items of `type` ('all': several items, or the style of new items). */
export function styleFields(
  ed: Editor,
  get: () => Style,
  add: (f: Field) => HTMLElement,
  type: Item['type'] | 'all',
): HTMLElement[] {
  const set = (patch: Partial<Style>) => ed.dispatch('style', patch);
  /** A length field that takes only a positive length (a typed 0 or less is refused: the field reverts). */
  const positiveLength = (label: string, value: () => Dimen, patch: (d: Dimen) => Partial<Style>) =>
    add(
      dimenField(label, value, (d) => {
        if (d.value > 0) set(patch(d));
      }),
    );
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
        (v) => set({ dash: v ? { ...DEFAULT_DASH } : null }),
      ),
    ),
  ];
  if (get().dash)
    out.push(
      positiveLength(
        'Dash length',
        () => get().dash ?? DEFAULT_DASH,
        (d) => ({ dash: d }),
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
      positiveLength(
        'Mark radius',
        () => get().markRadius,
        (d) => ({ markRadius: d }),
      ),
    );
  }
  if (type === 'all' || type === 'arrow') {
    out.push(
      add(
        checkField(
          'Default arrowhead (10 \u00d7 line width)',
          () => get().arrowheadLength === null,
          (v) => set({ arrowheadLength: v ? null : { ...DEFAULT_ARROWHEAD } }),
        ),
      ),
    );
    if (get().arrowheadLength)
      out.push(
        positiveLength(
          'Arrowhead length',
          () => get().arrowheadLength ?? DEFAULT_ARROWHEAD,
          (d) => ({
            arrowheadLength: d,
          }),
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
