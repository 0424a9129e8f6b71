/**
 * The examples menu: the built-in sine curve and the manual's other figures as TeX, loaded
 * through the importer (so they are exactly what a user could paste).
 */
import type { Editor } from '../editor.js';
import { h } from './dom.js';
import circles from '../../../public/examples/circles.tex?raw';
import cosine from '../../../public/examples/cosine-directed.tex?raw';
import square from '../../../public/examples/square.tex?raw';
import trick from '../../../public/examples/dirty-trick.tex?raw';

const EXAMPLES: [string, string | null][] = [
  ['Sine curve (natural spline)', null],
  ['Closed splines on circles', circles],
  ['Cosine, natural and directed', cosine],
  ['Square with a label', square],
  ['The dirty trick (shaded region)', trick],
];

/** The Examples select of the toolbar. */
export function examplesMenu(ed: Editor): HTMLElement {
  const sel = h('select', { class: 'examples', 'aria-label': 'Examples', title: 'Open an example' },
    h('option', { value: '' }, 'Examples\u2026'), ...EXAMPLES.map(([name], i) => h('option', { value: i }, name)));
  sel.addEventListener('change', () => {
    const ex = EXAMPLES[Number(sel.value)];
    sel.value = '';
    if (ex) ed.dispatch('example', { name: ex[0], tex: ex[1] });
  });
  return sel;
}
