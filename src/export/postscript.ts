/**
 * PostScript and EPS: the program the package ships in its `\special`, readable like the
 * manual's "dirty trick" listing (`newpath x y moveto ... curveto stroke`), so a user can copy
 * curves from it into `\PS{...}`; and a complete EPS file around the same program.
 */
import { forEachSegment } from '../figure/scene.js';
import type { Scene, SceneArc, SceneStroke, SegmentSink } from '../figure/scene.js';
import { TextBuffer } from '../figure/text-buffer.js';
import { checkScene, finish, outputBuffer, resolveOptions, stylePrecision, styleFormat } from './options.js';
import type { ExportOptions, OutputTarget } from './options.js';
import { psComment } from './postscript-labels.js';
import { writeEpsLabels } from './eps-label-layout.js';
import { boxBounds, exportBounds } from '../figure/drawn-bounds.js';
import type { Bounds } from '../figure/drawn-bounds.js';

/**
 * The PostScript program of a Scene, as the package would ship it: user space at the picture
 * box's lower-left corner, `\PSunit` as the unit (`U U scale`, then a `translate` for
 * `\llcoords`), the paths, and the labels as comments (TeX sets them).
 *
 * @example toPostScript(resolve(figure), { precision: 5 })
 */
export function toPostScript(scene: Scene, options?: ExportOptions & { output?: 'string' }): string;
/**
 * The PostScript program of `toPostScript` as UTF-8 bytes, never made into a string.
 *
 * @example writeFileSync('fig.ps', toPostScript(resolve(figure), { output: 'bytes' }))
 */
export function toPostScript(scene: Scene, options: ExportOptions & { output: 'bytes' }): Uint8Array;
/**
 * The PostScript program of `toPostScript` streamed to `output` in chunks of UTF-8 of at most
 * 64 KiB, each a view of one reused buffer valid only until `output` returns (see `toSVG`);
 * returns nothing.
 *
 * @example toPostScript(scene, { output: (chunk) => writeSync(fd, chunk) })
 */
export function toPostScript(scene: Scene, options: ExportOptions & { output: (chunk: Uint8Array) => void }): void;
/** The PostScript program of `toPostScript`, as a string, as bytes or streamed, as `options.output` says. */
export function toPostScript(
  scene: Scene,
  options?: ExportOptions & { output?: 'string' | 'bytes' | ((chunk: Uint8Array) => void) },
): string | Uint8Array | void;
export function toPostScript(
  scene: Scene,
  options?: ExportOptions & { output?: OutputTarget },
): string | Uint8Array | void {
  checkScene(scene, 'toPostScript');
  const o = resolveOptions(options, 'toPostScript');
  const { scale } = o;
  const b = outputBuffer(scene, o);
  b.ascii('% pspictures: the PostScript of a PSpicture, as the package ships it in its \\special\n');
  b.ascii("% (origin at the picture box's lower-left corner, in units of \\PSunit)\n");
  writeSetup(scene, b, scale, 0, boxBounds(scene));
  writeBody(scene, b, true);
  return finish(b, o);
}

/**
 * A complete Encapsulated PostScript file of a Scene: DSC header with `%%BoundingBox` and
 * `%%HiResBoundingBox` around the picture box and everything drawn (or, with `clip`, the
 * picture box, the drawing clipped to it), plus the margin, the program of `toPostScript`,
 * and the labels set in Times-Roman (an approximation of the TeX).
 *
 * @example toEPS(resolve(figure), { margin: 0.2 })
 */
export function toEPS(scene: Scene, options?: ExportOptions & { title?: string; output?: 'string' }): string;
/**
 * The EPS file of `toEPS` as UTF-8 bytes, never made into a string.
 *
 * @example writeFileSync('fig.eps', toEPS(resolve(figure), { output: 'bytes' }))
 */
export function toEPS(scene: Scene, options: ExportOptions & { title?: string; output: 'bytes' }): Uint8Array;
/**
 * The EPS file of `toEPS` streamed to `output` in chunks of UTF-8 of at most 64 KiB, each a view
 * of one reused buffer valid only until `output` returns (see `toSVG`); returns nothing.
 *
 * @example toEPS(scene, { output: (chunk) => writeSync(fd, chunk) })
 */
export function toEPS(
  scene: Scene,
  options: ExportOptions & { title?: string; output: (chunk: Uint8Array) => void },
): void;
/** The EPS file of `toEPS`, as a string, as bytes or streamed, as `options.output` says. */
export function toEPS(
  scene: Scene,
  options?: ExportOptions & { title?: string; output?: 'string' | 'bytes' | ((chunk: Uint8Array) => void) },
): string | Uint8Array | void;
export function toEPS(
  scene: Scene,
  options?: ExportOptions & { title?: string; output?: OutputTarget },
): string | Uint8Array | void {
  checkScene(scene, 'toEPS');
  const o = resolveOptions(options, 'toEPS');
  const { precision, scale, margin, clip } = o;
  const v = exportBounds(scene, clip);
  const s = scene.unitBp * scale;
  const w = (v.x1 - v.x0 + 2 * margin) * s;
  const h = (v.y1 - v.y0 + 2 * margin) * s;
  const b = outputBuffer(scene, o);
  const title = psComment(options?.title ?? 'PSpicture');
  b.ascii('%!PS-Adobe-3.0 EPSF-3.0\n');
  b.ascii(`%%BoundingBox: 0 0 ${Math.ceil(w - 1e-9)} ${Math.ceil(h - 1e-9)}\n`);
  const fine = styleFormat(precision);
  b.ascii(`%%HiResBoundingBox: 0 0 ${fine(w)} ${fine(h)}\n`);
  b.ascii('%%Creator: pspictures\n%%Title: ').text(title).ascii('\n');
  // ISOLatin1Encoding, used to show the labels, is LanguageLevel 2.
  const labels = scene.elements.some((e) => e.type === 'label');
  b.ascii(
    labels
      ? '%%LanguageLevel: 2\n%%DocumentNeededResources: font Times-Roman\n%%+ font Times-Italic\n%%+ font Times-Bold\n' +
          '%%+ font Courier\n%%+ font Helvetica\n%%+ font Symbol\n'
      : '%%LanguageLevel: 1\n',
  );
  b.ascii('%%EndComments\n');
  if (labels)
    b.ascii(
      '% The labels are set in Times-Roman and Symbol: an approximation of the TeX that sets them in the document.\n',
    );
  b.ascii('%%BeginProlog\n%%EndProlog\n%%BeginSetup\n%%EndSetup\n');
  b.ascii('gsave\n');
  writeSetup(scene, b, scale, margin, v);
  if (clip) writeClip(scene, b);
  writeBody(scene, b, false);
  writeEpsLabels(scene, b);
  b.ascii('grestore\nshowpage\n%%Trailer\n%%EOF\n');
  return finish(b, o);
}

/** `U U scale` and the translate that puts the lower-left corner of `bounds` (less the margin) at 0 0. */
function writeSetup(scene: Scene, b: TextBuffer, scale: number, margin: number, bounds: Bounds): void {
  const f = styleFormat(b.precision);
  const s = scene.unitBp * scale;
  if (s !== 1) b.ascii(`${f(s)} ${f(s)} scale\n`);
  const tx = margin - bounds.x0;
  const ty = margin - bounds.y0;
  if (tx !== 0 || ty !== 0) b.ascii(`${f(tx)} ${f(ty)} translate\n`);
}

/** The picture box as the clipping path (`clip: true`). */
function writeClip(scene: Scene, b: TextBuffer): void {
  const { x, y, width, height } = scene.box;
  b.ascii('newpath ')
    .pair(x, y)
    .ascii(' moveto ')
    .pair(x + width, y)
    .ascii(' lineto ');
  b.pair(x + width, y + height)
    .ascii(' lineto ')
    .pair(x, y + height)
    .ascii(' lineto closepath clip newpath\n');
}

/** The paths and raw code, tracking the graphics state so each setting is written when it changes. */
function writeBody(scene: Scene, b: TextBuffer, labelComments: boolean): void {
  let width = NaN;
  let dash = '[] 0';
  let gray = 0;
  const f = styleFormat(b.precision);
  const path = new PostScriptPathSink(b);
  const setGray = (g: number) => {
    if (g !== gray) b.ascii(f(g)).ascii(' setgray\n');
    gray = g;
  };
  for (const e of scene.elements) {
    if (e.type === 'raw') {
      const moved = e.dx !== 0 || e.dy !== 0;
      if (moved) b.ascii(`${f(e.dx)} ${f(e.dy)} translate\n`);
      b.text(e.code).ascii('\n');
      if (moved) b.ascii(`${f(-e.dx)} ${f(-e.dy)} translate\n`);
      // The raw code may have changed the state: write everything again.
      width = NaN;
      dash = '?';
      gray = NaN;
      continue;
    }
    if (e.type === 'label') {
      if (labelComments) {
        b.ascii('% label at ').pair(e.x, e.y).ascii(': ').text(psComment(e.tex)).ascii('\n');
      }
      continue;
    }
    if (e.stroke) {
      if (e.stroke.width !== width) b.ascii(f((width = e.stroke.width))).ascii(' setlinewidth\n');
      const d = dashCode(e.stroke, b);
      if (d !== dash) b.ascii(d).ascii(' setdash\n');
      dash = d;
    }
    const fill = e.fill;
    const stroke = e.stroke;
    if (stroke) setGray(stroke.gray);
    else if (fill) setGray(fill.gray);
    b.ascii('newpath ');
    forEachSegment(e, path);
    const fillOp = fill?.rule === 'evenodd' ? 'eofill' : 'fill';
    if (fill && stroke) {
      if (fill.gray !== gray) b.ascii('gsave ').ascii(f(fill.gray)).ascii(` setgray ${fillOp} grestore stroke\n`);
      else b.ascii(`gsave ${fillOp} grestore stroke\n`);
    } else if (fill) b.ascii(fillOp).ascii('\n');
    else if (stroke) b.ascii('stroke\n');
  }
}

/** `[d1 d2] offset` of a stroke (or `[] 0`), numbers printed at the buffer's precision. */
function dashCode(s: SceneStroke, b: TextBuffer): string {
  if (!s.dash || s.dash.length === 0) return '[] 0';
  const t = new TextBuffer(stylePrecision(b.precision));
  t.ascii('[');
  s.dash.forEach((d, i) => (i ? t.char(32) : t).num(d));
  t.ascii('] ').num(s.dashOffset ?? 0);
  return t.toString();
}

/**
 * The construction of a path: `x y moveto`, `x y lineto`, `c1x c1y c2x c2y x y curveto`,
 * `closepath`, `x y r a1 a2 arc` / `arcn` (PostScript's own arc, its operands as the path holds
 * them), one segment a line as in the manual's listing.
 */
export class PostScriptPathSink implements SegmentSink {
  constructor(private readonly b: TextBuffer) {}

  moveTo(x: number, y: number): void {
    this.b.num(x, 32).num(y).ascii(' moveto\n');
  }
  lineTo(x: number, y: number): void {
    this.b.num(x, 32).num(y).ascii(' lineto\n');
  }
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void {
    this.b.num(c1x, 32).num(c1y, 32).num(c2x, 32).num(c2y, 32).num(x, 32).num(y).ascii(' curveto\n');
  }
  bezierCurves(c: Float64Array, from: number, to: number): void {
    for (let k = from; k < to; k += 6) this.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]);
  }
  closePath(): void {
    this.b.ascii('closepath\n');
  }
  arc(a: SceneArc): void {
    this.b
      .num(a.cx, 32)
      .num(a.cy, 32)
      .num(a.r, 32)
      .num(a.a1, 32)
      .num(a.a2)
      .ascii(a.clockwise ? ' arcn\n' : ' arc\n');
  }
}
