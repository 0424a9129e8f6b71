/**
 * Label text with random control characters and PostScript, TeX and XML specials, through every
 * writer (seeded): validation refuses exactly the texts with a control character; the TeX writer
 * refuses them with it; PostScript and EPS, given them anyway, never let any of it out of a comment
 * or a string (the executable names of the output are the writer's own, read by a PostScript
 * tokenizer that ends comments where PostScript does); SVG stays well-formed XML; TikZ holds no
 * control character.
 */
import { describe, it, expect } from 'vitest';
import { resolve } from '../../src/figure/resolve.js';
import { validateFigure } from '../../src/figure/validate.js';
import { createFigure, defaultStyle } from '../../src/figure/index.js';
import type { Figure } from '../../src/figure/types.js';
import { toEPS, toPostScript, toSVG, toTikZ } from '../../src/export/index.js';
import { write } from '../../src/tex/index.js';
import { checkXml } from './xml.js';
import { mulberry32 } from '../seeded-random.js';

/**
 * The executable names of a PostScript program, as PostScript reads it: comments end at LF, CR or
 * form feed; strings nest and escape; `/names`, numbers and delimiters are not executable.
 */
export function executableNames(ps: string): Set<string> {
  const out = new Set<string>();
  const n = ps.length;
  let i = 0;
  const delim = /[\s()<>[\]{}/%\0]/;
  while (i < n) {
    const c = ps[i];
    if (c === '%') {
      while (i < n && ps[i] !== '\n' && ps[i] !== '\r' && ps[i] !== '\f') i++;
    } else if (c === '(') {
      let depth = 0;
      for (; i < n; i++) {
        if (ps[i] === '\\') i++;
        else if (ps[i] === '(') depth++;
        else if (ps[i] === ')' && --depth === 0) break;
      }
      i++;
    } else if (c === '<' && ps[i + 1] !== '<') {
      i = ps.indexOf('>', i) + 1 || n;
    } else if (delim.test(c)) i++;
    else {
      let j = i;
      while (j < n && !delim.test(ps[j])) j++;
      const t = ps.slice(i, j);
      if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) out.add(t);
      i = j;
    }
  }
  // a literal name is /name: the tokenizer above skips the slash and reads the name: take those out
  for (const m of ps.matchAll(/\/([^\s()<>[\]{}/%]+)/g)) if (!executableUse(ps, m[1])) out.delete(m[1]);
  return out;
}

/** Whether `name` is also used without a slash somewhere (then it is executable). */
function executableUse(ps: string, name: string): boolean {
  const re = new RegExp(`(^|[\\s()<>[\\]{}%])${name.replace(/[.*+?^${}()|[\]\\-]/g, '\\$&')}(?=$|[\\s()<>[\\]{}/%])`);
  return re.test(ps.replace(/%[^\n\r\f]*/g, ' '));
}

function withLabel(text: string, align: 'right' | 'rotate' = 'right'): Figure {
  const f = createFigure({ width: { value: 100, unit: 'PSunit' }, height: { value: 50, unit: 'PSunit' } });
  f.items.push({
    type: 'label',
    align,
    text,
    x: 10,
    y: 25,
    ...(align === 'rotate' ? { angle: 30 } : {}),
    style: defaultStyle(),
  });
  f.items.push({ type: 'polyline', closed: false, points: [0, 0, 10, 10], style: defaultStyle() });
  return f;
}

const PIECES = [
  '(',
  ')',
  '\\',
  '%',
  '{',
  '}',
  '<',
  '>',
  '&',
  '"',
  "'",
  '/',
  '[',
  ']',
  'file',
  ' (w) ',
  'deletefile',
  '$x$',
  '\\hss',
  'é',
  '∞',
  '✓',
];

/** A random label text: letters, specials, and control characters (each 0 to 31 and 127 likely). */
function randomText(rnd: () => number): string {
  let s = '';
  const n = Math.floor(rnd() * 12);
  for (let k = 0; k < n; k++) {
    const r = rnd();
    if (r < 0.3) s += String.fromCharCode(Math.floor(rnd() * 32));
    else if (r < 0.35) s += '\u007f';
    else if (r < 0.4) s += String.fromCharCode(0x80 + Math.floor(rnd() * 32));
    else if (r < 0.7) s += PIECES[Math.floor(rnd() * PIECES.length)];
    else s += 'abcxyz '[Math.floor(rnd() * 7)];
  }
  return s;
}

// eslint-disable-next-line no-control-regex
const CONTROL = /[\u0000-\u0008\u000b\u000c\u000e-\u001f\u007f-\u009f]/;

describe('label text with control characters, through every writer (seeded fuzz)', () => {
  // the writer's own names: a label set in both fonts, one turned
  const allowed = new Set(
    [withLabel('plain ∞'), withLabel('plain', 'rotate')].flatMap((f) => [
      ...executableNames(toPostScript(resolve(f))),
      ...executableNames(toEPS(resolve(f))),
    ]),
  );

  it('the tokenizer sees what a comment hides and what it does not', () => {
    expect([...executableNames('% a file\n1 2 moveto')]).toEqual(['moveto']);
    expect([...executableNames('% a\f(x) (w) file')]).toEqual(['file']);
    expect([...executableNames('(a (b) \\) file) show')]).toEqual(['show']);
    expect(allowed.has('file')).toBe(false);
    expect(allowed.has('moveto')).toBe(true);
  });

  it('validation refuses exactly the texts with a control character; TeX, PostScript, EPS, SVG and TikZ hold none of it', () => {
    const rnd = mulberry32(2024);
    let refused = 0;
    for (let k = 0; k < 600; k++) {
      const text = randomText(rnd);
      const f = withLabel(text, k % 5 === 0 ? 'rotate' : 'right');
      const problems = validateFigure(f).filter((p) =>
        /control character|form feed|null|bell|backspace|tab|escape|delete/.test(p.message),
      );
      const hasControl = CONTROL.test(text);
      expect(problems.length > 0, JSON.stringify(text)).toBe(hasControl);
      if (hasControl) {
        refused++;
        expect(() => write(f), JSON.stringify(text)).toThrow(/TeX material may hold tabs and line breaks/);
      }
      const scene = resolve(f); // the back ends take a Scene however it was made
      for (const [name, out] of [
        ['ps', toPostScript(scene)],
        ['eps', toEPS(scene)],
      ] as const) {
        const extra = [...executableNames(out)].filter((t) => !allowed.has(t));
        expect(extra, `${name} ${JSON.stringify(text)}`).toEqual([]);
      }
      const svg = toSVG(scene);
      expect(checkXml(svg).problems, JSON.stringify(text)).toEqual([]);
      // eslint-disable-next-line no-control-regex
      expect(/[\u0000-\u0008\u000b\u000c\u000e-\u001f]/.test(svg), JSON.stringify(text)).toBe(false);
      expect(CONTROL.test(toTikZ(scene)), JSON.stringify(text)).toBe(false);
    }
    expect(refused).toBeGreaterThan(200);
  });
});
