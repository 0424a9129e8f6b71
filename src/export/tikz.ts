/**
 * TikZ: a `tikzpicture` with `x` and `y` set to `\PSunit`, so its coordinates are the Scene's
 * numbers: curves as `.. controls .. and ..`, arcs as `arc[...]`, the styles as options, and
 * the labels as nodes anchored as the package sets them, with their TeX verbatim.
 */
import { forEachSegment } from '../figure/scene.js';
import type { Scene, SceneArc, ScenePath, SceneLabel, SegmentSink } from '../figure/scene.js';
import { labelBody } from '../figure/resolve-labels.js';
import { withoutControlCharacters } from '../figure/validate.js';
import type { TextBuffer } from '../figure/text-buffer.js';
import { checkScene, finish, outputBuffer, resolveOptions, styleFormat } from './options.js';
import type { ExportOptions, OutputTarget } from './options.js';

/**
 * The TikZ code of a Scene (needs `\usepackage{tikz}`). Line widths and dashes are in `bp`
 * (times `scale`); raw PostScript is left out with a comment. Its bounding box is the picture
 * box (plus the margin), as the PSpicture's TeX box is: what is drawn past it overlaps the text
 * around, as it does with the package (TikZ, like TeX, does not clip); `clip` clips to the box.
 *
 * @example toTikZ(resolve(figure))
 */
export function toTikZ(scene: Scene, options?: ExportOptions & { output?: 'string' }): string;
/**
 * The TikZ code of `toTikZ` as UTF-8 bytes, never made into a string.
 *
 * @example writeFileSync('fig.tikz', toTikZ(resolve(figure), { output: 'bytes' }))
 */
export function toTikZ(scene: Scene, options: ExportOptions & { output: 'bytes' }): Uint8Array;
/**
 * The TikZ code of `toTikZ` streamed to `output` in chunks of UTF-8 of at most 64 KiB, each a
 * view of one reused buffer valid only until `output` returns (see `toSVG`); returns nothing.
 *
 * @example toTikZ(scene, { output: (chunk) => writeSync(fd, chunk) })
 */
export function toTikZ(scene: Scene, options: ExportOptions & { output: (chunk: Uint8Array) => void }): void;
/** The TikZ code of `toTikZ`, as a string, as bytes or streamed, as `options.output` says. */
export function toTikZ(
  scene: Scene,
  options?: ExportOptions & { output?: 'string' | 'bytes' | ((chunk: Uint8Array) => void) },
): string | Uint8Array | void;
export function toTikZ(scene: Scene, options?: ExportOptions & { output?: OutputTarget }): string | Uint8Array | void {
  checkScene(scene, 'toTikZ');
  const o = resolveOptions(options, 'toTikZ');
  const { precision, scale, margin, clip } = o;
  const b = outputBuffer(scene, o);
  const s = scene.unitBp * scale;
  const { box } = scene;
  b.ascii('% pspictures: TikZ of a PSpicture (needs \\usepackage{tikz}); 1 unit = \\PSunit\n');
  const f = styleFormat(precision);
  b.ascii(`\\begin{tikzpicture}[x=${f(s)}bp,y=${f(s)}bp,line cap=butt,line join=miter,miter limit=10]\n`);
  const grays = new Map<number, string>();
  for (const e of scene.elements) {
    if (e.type !== 'path') continue;
    for (const g of [e.fill?.gray, e.stroke?.gray]) {
      if (g !== undefined && g !== 0 && !grays.has(g)) {
        const name = `pspgray${grays.size + 1}`;
        grays.set(g, name);
        b.ascii(`\\definecolor{${name}}{gray}{${f(g)}}\n`);
      }
    }
  }
  b.ascii(`\\useasboundingbox (${f(box.x - margin)},${f(box.y - margin)}) rectangle (`).ascii(
    `${f(box.x + box.width + margin)},${f(box.y + box.height + margin)});\n`,
  );
  if (clip) b.ascii(`\\clip (${f(box.x)},${f(box.y)}) rectangle (${f(box.x + box.width)},${f(box.y + box.height)});\n`);
  const color = (g: number) => (g === 0 ? 'black' : grays.get(g)!);
  const path = new TikZPathSink(b);
  for (const e of scene.elements) {
    if (e.type === 'path') writePath(e, b, path, s, color);
    else if (e.type === 'label') writeNode(e, b);
    else b.ascii('% raw PostScript (item ').num(e.item).ascii(') is not drawn in TikZ\n');
  }
  b.ascii('\\end{tikzpicture}\n');
  return finish(b, o);
}

function writePath(p: ScenePath, b: TextBuffer, path: TikZPathSink, s: number, color: (g: number) => string): void {
  const f = styleFormat(b.precision);
  b.ascii('\\path[');
  if (p.fill) {
    b.ascii('fill=').ascii(color(p.fill.gray));
    if (p.fill.rule === 'evenodd') b.ascii(',even odd rule');
  }
  if (p.stroke) {
    if (p.fill) b.char(44);
    b.ascii('draw=')
      .ascii(color(p.stroke.gray))
      .ascii(',line width=')
      .ascii(f(p.stroke.width * s))
      .ascii('bp');
    const dash = p.stroke.dash;
    if (dash && dash.length > 0) {
      b.ascii(',dash pattern=');
      for (let i = 0; i < dash.length; i++) {
        b.ascii(i % 2 === 0 ? (i ? ' on ' : 'on ') : ' off ')
          .ascii(f(dash[i] * s))
          .ascii('bp');
      }
      if (dash.length % 2 === 1)
        b.ascii(' off ')
          .ascii(f(dash[0] * s))
          .ascii('bp'); // PostScript repeats an odd array
      if (p.stroke.dashOffset)
        b.ascii(',dash phase=')
          .ascii(f(p.stroke.dashOffset * s))
          .ascii('bp');
    }
  }
  b.ascii(']');
  forEachSegment(p, path);
  b.ascii(';\n');
}

/** ` (x,y) -- (x,y) .. controls (x,y) and (x,y) .. (x,y) -- cycle`, arcs as `arc[...]`. */
class TikZPathSink implements SegmentSink {
  constructor(private readonly b: TextBuffer) {}

  private point(x: number, y: number): void {
    this.b.char(40).num(x, 44).num(y).char(41);
  }
  moveTo(x: number, y: number): void {
    this.b.char(32);
    this.point(x, y);
  }
  lineTo(x: number, y: number): void {
    this.b.ascii(' -- ');
    this.point(x, y);
  }
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void {
    this.b.ascii(' .. controls ');
    this.point(c1x, c1y);
    this.b.ascii(' and ');
    this.point(c2x, c2y);
    this.b.ascii(' .. ');
    this.point(x, y);
  }
  bezierCurves(c: Float64Array, from: number, to: number): void {
    for (let k = from; k < to; k += 6) this.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]);
  }
  closePath(): void {
    this.b.ascii(' -- cycle');
  }
  arc(a: SceneArc): void {
    const b = this.b;
    b.ascii(a.connected ? ' -- ' : ' ');
    this.point(a.x0, a.y0);
    b.ascii(' arc[start angle=')
      .num(a.a1)
      .ascii(',end angle=')
      .num(a.a1 + a.sweep)
      .ascii(',radius=')
      .num(a.r)
      .ascii(']');
  }
}

const ANCHORS: Record<SceneLabel['baseline'], Record<SceneLabel['anchor'], string>> = {
  middle: { start: 'west', middle: 'center', end: 'east' },
  baseline: { start: 'base west', middle: 'base', end: 'base east' },
};

function writeNode(l: SceneLabel, b: TextBuffer): void {
  const body = withoutControlCharacters(labelBody(l.tex));
  b.ascii('\\node[anchor=').ascii(ANCHORS[l.baseline][l.anchor]).ascii(',inner sep=0pt,outer sep=0pt');
  if (l.rotate !== 0) b.ascii(',rotate=').num(-l.rotate); // TikZ turns counter-clockwise
  b.ascii('] at (').num(l.x, 44).num(l.y).ascii(') {').text(body);
  // A `%` in the TeX comments out the rest of its line: close the node on a line of its own.
  b.ascii(/%/.test(body) ? '\n};\n' : '};\n');
}
