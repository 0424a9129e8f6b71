/**
 * Text mode's boxes: `\hbox`, `\mbox` (`to` a width), `\vbox` and `\vtop` of lines with TeX's
 * interline glue, rules with their keywords, `\fbox`, and a text accent over its letter; and the
 * font switches (which a line of a `\vbox` may start with). Their contents are set by text
 * mode through the setter (`s.textList`), so this file does not import text mode back.
 */
import { hpack, kern, rule, shifted, stackLines, vpack, type BoxNode, type Node } from './boxes.js';
import type { FaceId } from './metrics.js';
import type { Setter, TextState } from './setter.js';
import { baselineSkip, exEm, SIZE_COMMANDS } from './sizes.js';
import { Tokens, type Token } from './tokens.js';

/** Font switches: the face each selects (`\em` toggles between italic and roman). */
export const FACES: Record<string, FaceId> = {
  rm: 'rm',
  it: 'it',
  bf: 'bf',
  sl: 'sl',
  tt: 'tt',
  sc: 'sc',
  sf: 'sf',
  normalfont: 'rm',
  rmfamily: 'rm',
  upshape: 'rm',
  mdseries: 'rm',
  itshape: 'it',
  slshape: 'sl',
  bfseries: 'bf',
  ttfamily: 'tt',
  scshape: 'sc',
  sffamily: 'sf',
};

/** A box argument: `\hbox{..}`, `\hbox to 1cm{..}`, `\vbox{..}`, `\vtop{..}`; null if none follows. */
export function boxArgument(s: Setter, ts: Tokens, st: TextState): BoxNode | null {
  ts.skipSpaces();
  const t = ts.peek();
  if (t?.k !== 'cs' || !['hbox', 'vbox', 'vtop', 'mbox'].includes(t.name)) return null;
  ts.next();
  return box(s, t.name, ts, st);
}

/** The box of `\hbox`, `\mbox`, `\vbox` or `\vtop`, whose name is read. */
export function box(s: Setter, name: string, ts: Tokens, st: TextState): BoxNode {
  let to: number | undefined;
  if (name !== 'mbox' && ts.keyword('to')) to = s.dimen(ts, st, `\\${name} to`);
  else if (name !== 'mbox' && ts.keyword('spread')) s.dimen(ts, st, `\\${name} spread`);
  ts.skipSpaces();
  if (ts.peek()?.k !== 'begin') {
    s.warn(`\\${name} needs a {...} argument`);
    return hpack([]);
  }
  ts.next();
  const body = ts.group();
  if (name === 'hbox' || name === 'mbox') return hpack(s.textList(body, st), to);
  return verticalBox(s, body, st, name === 'vtop');
}

/**
 * `\vbox{...}` and `\vtop{...}`: boxes and rules stacked with TeX's interline glue; text
 * between them (a paragraph in TeX, as wide as the page) is set as lines of their natural
 * width, broken at `\\` and `\par`.
 */
function verticalBox(s: Setter, body: Token[], st0: TextState, top: boolean): BoxNode {
  const st = { ...st0 };
  const lines: BoxNode[] = [];
  let line: Token[] = [];
  const flush = () => {
    if (line.some((t) => t.k !== 'space')) lines.push(hpack(s.textList(line, st)));
    line = [];
  };
  const ts = new Tokens(body);
  while (!ts.done) {
    const t = ts.peek()!;
    if (t.k === 'cs' && ['hbox', 'vbox', 'vtop', 'mbox'].includes(t.name) && line.every((u) => u.k === 'space')) {
      line = [];
      lines.push(boxArgument(s, ts, st)!);
    } else if (t.k === 'cs' && (t.name === '\\' || t.name === 'par' || t.name === 'cr')) {
      ts.next();
      flush();
    } else if (t.k === 'cs' && (t.name in SIZE_COMMANDS || t.name in FACES) && line.every((u) => u.k === 'space')) {
      ts.next();
      if (t.name in FACES) st.face = FACES[t.name];
      else st.size = SIZE_COMMANDS[t.name][0];
    } else line.push(ts.next()!);
  }
  flush();
  if (lines.length === 0) return vpack([], top);
  return stackLines(lines, baselineSkip(st.size), 1, top);
}

/** `\vrule`/`\hrule` with their `height`, `depth`, `width` keywords; defaults [width, height, depth]. */
export function ruleSpec(s: Setter, ts: Tokens, st: TextState, dflt: [number, number, number]): Node {
  let [w, h, d] = dflt;
  for (;;) {
    if (ts.keyword('width')) w = s.dimen(ts, st, 'rule width');
    else if (ts.keyword('height')) h = s.dimen(ts, st, 'rule height');
    else if (ts.keyword('depth')) d = s.dimen(ts, st, 'rule depth');
    else break;
  }
  return rule(w, h, d);
}

/** `\fbox`: the box in a 0.4pt frame with `sep` pt between. */
export function framed(b: BoxNode, sep: number): BoxNode {
  const r = 0.4;
  const inner = hpack([kern(sep), b, kern(sep)]);
  const stack = vpack([rule(inner.width, r, 0), kern(sep), inner, kern(sep), rule(inner.width, r, 0)]);
  const lift = inner.depth + sep + r;
  return hpack([
    rule(r, stack.height - lift, lift),
    shifted(stack, lift - stack.depth),
    rule(r, stack.height - lift, lift),
  ]);
}

/** A text accent on the next letter: the composed character when the face has it, else the mark above. */
export function accent(s: Setter, mark: string, ts: Tokens, st: TextState, out: Node[]): void {
  const arg = ts.arg();
  const first = arg[0];
  let base =
    first?.k === 'char' ? first.c : first?.k === 'cs' && (first.name === 'i' || first.name === 'j') ? first.name : '';
  if (base === 'i' && first?.k === 'cs') base = 'i';
  const composed = (base + mark).normalize('NFC');
  if (base && composed.length === 1 && s.metrics.glyph(st.face, composed)) out.push(s.char(st.face, composed, st.size));
  else {
    const b = hpack(s.textList(arg, st));
    const spacing: Record<string, string> = {
      '\u0301': '´',
      '\u0300': '`',
      '\u0302': 'ˆ',
      '\u0308': '¨',
      '\u0303': '˜',
      '\u0304': '¯',
      '\u0307': '˙',
      '\u030c': 'ˇ',
      '\u0306': '˘',
      '\u030b': '˝',
      '\u030a': '˚',
      '\u0327': '¸',
    };
    const a = s.char('math', spacing[mark] ?? '´', st.size);
    const { ex } = exEm(st.face, st.size);
    const lift = Math.max(0, b.height - ex);
    const acc = hpack([kern((b.width - a.width) / 2), a]);
    out.push(b, kern(-b.width), shifted(hpack([acc]), -lift), kern(b.width - acc.width));
  }
  if (arg.length > 1) out.push(...s.textList(arg.slice(1), st));
}
