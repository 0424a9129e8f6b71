/** Small form controls for the inspector: labelled numbers, dimensions, selects and checks. */
import type { Dimen, DimenUnit } from '../../figure/types.js';
import { showNumber } from '../rounding.js';
import { h } from './dom.js';

export interface Field {
  el: HTMLElement;
  /** Re-read the value from the editor (skipped while the control has focus). */
  refresh(): void;
}

let uid = 0;
const nextId = () => `f${++uid}`;

/** A typed number: NaN for an empty field (Number('') would be 0) or anything not a finite number. */
export function typedNumber(s: string): number {
  const v = s.trim() === '' ? NaN : Number(s);
  return Number.isFinite(v) ? v : NaN;
}

export function numberField(
  label: string,
  get: () => number,
  set: (v: number) => void,
  opts: { step?: number; min?: number; max?: number } = {},
): Field {
  const id = nextId();
  const input = h('input', {
    id,
    type: 'number',
    step: opts.step ?? 'any',
    min: opts.min ?? null,
    max: opts.max ?? null,
    class: 'num',
  });
  input.addEventListener('change', () => {
    const v = typedNumber(input.value);
    if (!Number.isNaN(v)) set(v);
    input.value = showNumber(get()); // what was taken: a refused value (empty, out of range) reverts
  });
  const refresh = () => {
    if (document.activeElement !== input) input.value = showNumber(get());
  };
  refresh();
  return { el: h('div', { class: 'field' }, h('label', { for: id }, label), input), refresh };
}

/** A pair of numbers (x and y) on one row. */
export function pairField(label: string, get: () => [number, number], set: (x: number, y: number) => void): Field {
  const a = numberField(
    'x',
    () => get()[0],
    (x) => set(x, get()[1]),
  );
  const b = numberField(
    'y',
    () => get()[1],
    (y) => set(get()[0], y),
  );
  return {
    el: h('fieldset', { class: 'pair' }, h('legend', {}, label), a.el, b.el),
    refresh: () => {
      a.refresh();
      b.refresh();
    },
  };
}

export const UNITS: DimenUnit[] = [
  'pt',
  'bp',
  'mm',
  'cm',
  'in',
  'pc',
  'dd',
  'cc',
  'truept',
  'truebp',
  'truemm',
  'truecm',
  'truein',
];

/** A TeX dimension: a number and a unit. */
export function dimenField(
  label: string,
  get: () => Dimen,
  set: (d: Dimen) => void,
  units: DimenUnit[] = UNITS,
): Field {
  const id = nextId();
  const input = h('input', { id, type: 'number', step: 'any', class: 'num' });
  const sel = h(
    'select',
    { 'aria-label': `${label} unit` },
    ...units.map((u) => h('option', { value: u }, u === 'PSunit' ? '\\PSunit' : u)),
  );
  const fire = () => {
    const v = typedNumber(input.value);
    if (!Number.isNaN(v)) set({ value: v, unit: sel.value as DimenUnit });
    // what was taken: a refused value (empty, zero, too large for TeX) reverts
    const d = get();
    input.value = showNumber(d.value);
    sel.value = d.unit;
  };
  input.addEventListener('change', fire);
  sel.addEventListener('change', fire);
  const refresh = () => {
    const d = get();
    if (document.activeElement !== input) input.value = showNumber(d.value);
    if (!units.includes(d.unit)) sel.append(h('option', { value: d.unit }, d.unit));
    if (document.activeElement !== sel) sel.value = d.unit;
  };
  refresh();
  return { el: h('div', { class: 'field dimen' }, h('label', { for: id }, label), input, sel), refresh };
}

export function selectField<T extends string>(
  label: string,
  options: [T, string][],
  get: () => T,
  set: (v: T) => void,
): Field {
  const id = nextId();
  const sel = h('select', { id }, ...options.map(([v, text]) => h('option', { value: v }, text)));
  sel.addEventListener('change', () => set(sel.value as T));
  const refresh = () => {
    if (document.activeElement !== sel) sel.value = get();
  };
  refresh();
  return { el: h('div', { class: 'field' }, h('label', { for: id }, label), sel), refresh };
}

export function checkField(label: string, get: () => boolean, set: (v: boolean) => void): Field {
  const id = nextId();
  const box = h('input', { id, type: 'checkbox' });
  box.addEventListener('change', () => set(box.checked));
  const refresh = () => {
    box.checked = get();
  };
  refresh();
  return { el: h('div', { class: 'field check' }, box, h('label', { for: id }, label)), refresh };
}

export function textField(
  label: string,
  get: () => string,
  set: (v: string) => void,
  multiline = false,
): Field & { input: HTMLInputElement | HTMLTextAreaElement } {
  const id = nextId();
  const input = multiline
    ? h('textarea', { id, rows: 4, spellcheck: false })
    : h('input', { id, type: 'text', spellcheck: false });
  // A refused text (unbalanced braces) stays in the field, marked, to be put right.
  input.addEventListener('change', () => {
    set(input.value);
    input.ariaInvalid = String(get() !== input.value);
  });
  const refresh = () => {
    if (document.activeElement !== input && input.ariaInvalid !== 'true') input.value = get();
  };
  refresh();
  return { el: h('div', { class: 'field text' }, h('label', { for: id }, label), input), refresh, input };
}

/**
 * The inspector's mark on an item holding raw code: what it uses, kept current as the item's
 * text changes (a Field, refreshed with the others).
 */
export function rawCodeMark(found: () => string[]): { el: HTMLElement; refresh: () => void } {
  const el = h('p', { class: 'insp-raw', role: 'note' });
  const refresh = () => {
    const f = found();
    el.hidden = f.length === 0;
    const text = f.length ? `Raw code: uses ${f.join(', ')}. It is copied into your TeX as it is and runs there.` : '';
    if (el.textContent !== text) el.textContent = text;
  };
  refresh();
  return { el, refresh };
}
