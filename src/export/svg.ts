/**
 * SVG: a standalone document whose `viewBox` covers the picture box and everything drawn
 * (or, with `clip`, the picture box, the drawing clipped to it), y pointing up as in the
 * picture (the drawing sits in a `scale(1,-1)` group, so path numbers are the Scene's), with
 * stroke widths, dashes, fills, arrowheads and marks as paths, and labels as the label layout
 * sets them (svg-labels.ts).
 */
import { forEachSegment } from '../figure/scene.js';
import type { Scene, ScenePath } from '../figure/scene.js';
import type { TextBuffer } from '../figure/text-buffer.js';
import { checkScene, finish, outputBuffer, resolveOptions, styleFormat } from './options.js';
import type { ExportOptions, OutputTarget } from './options.js';
import { SvgPathSink } from './svg-path.js';
import { exportBounds } from '../figure/drawn-bounds.js';
import { writeSvgLabels } from './svg-labels.js';
import type { TypesetLabels } from './typeset-labels.js';

/** Options of `toSVG` (with `output`, see `ExportOptions`). */
export interface SVGOptions extends ExportOptions {
  /** Only the `<path>` elements (in picture coordinates, y up), no document around them. */
  bare?: boolean;
  /** Labels typeset by TeX (`await typesetLabels(scene)`): their glyph outlines instead of text. */
  labels?: TypesetLabels;
}

/**
 * The SVG of a Scene. Its size is the picture's in `pt` (PostScript points) times `scale`.
 * Raw PostScript cannot be drawn: it is left out, with a comment.
 *
 * @example toSVG(resolve(figure), { margin: 0.5 })
 */
export function toSVG(scene: Scene, options?: SVGOptions & { output?: 'string' }): string;
/**
 * The SVG of `toSVG` as UTF-8 bytes, never made into a string.
 *
 * @example writeFileSync('fig.svg', toSVG(resolve(figure), { output: 'bytes' }))
 */
export function toSVG(scene: Scene, options: SVGOptions & { output: 'bytes' }): Uint8Array;
/**
 * The SVG of `toSVG` streamed to `output` as UTF-8 bytes, in chunks of at most 64 KiB, each ending between
 * two characters (so each is valid UTF-8 by itself): the writer fills one reused buffer and calls
 * `output` each time it is full, then once with the rest, and returns nothing. The chunk is a
 * view of that buffer, valid only until `output` returns: write it at once (`fs.writeSync`,
 * `hash.update`) or keep a copy (`chunk.slice()`; a Node stream's `write` keeps the chunk it is
 * given, so give it a copy). An error `output` throws stops the writer and reaches the caller as
 * it was thrown.
 *
 * @example const fd = openSync('fig.svg', 'w'); toSVG(scene, { output: (chunk) => writeSync(fd, chunk) }); closeSync(fd)
 */
export function toSVG(scene: Scene, options: SVGOptions & { output: (chunk: Uint8Array) => void }): void;
/** The SVG of `toSVG`, as a string, as bytes or streamed, as `options.output` says. */
export function toSVG(
  scene: Scene,
  options?: SVGOptions & { output?: 'string' | 'bytes' | ((chunk: Uint8Array) => void) },
): string | Uint8Array | void;
export function toSVG(scene: Scene, options?: SVGOptions & { output?: OutputTarget }): string | Uint8Array | void {
  checkScene(scene, 'toSVG');
  const o = resolveOptions(options, 'toSVG');
  const { precision, scale, margin, clip } = o;
  const b = outputBuffer(scene, o);
  const path = new SvgPathSink(b);
  if (options?.bare) {
    for (const e of scene.elements) if (e.type === 'path') writePath(e, b, path);
    return finish(b, o);
  }
  const { box } = scene;
  const v = exportBounds(scene, clip);
  const w = v.x1 - v.x0 + 2 * margin;
  const h = v.y1 - v.y0 + 2 * margin;
  const s = scene.unitBp * scale;
  const f = styleFormat(precision);
  b.ascii('<?xml version="1.0" encoding="UTF-8"?>\n');
  b.ascii(`<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="${f(w * s)}pt" height="${f(h * s)}`);
  // The viewBox is what is drawn and the picture box (plus margin), through the y flip of the drawing group.
  b.ascii(`pt" viewBox="${f(v.x0 - margin)} ${f(-(v.y1 + margin))} ${f(w)} ${f(h)}">\n`);
  b.ascii('<!-- pspictures: y points up inside the group, as in the picture; units are \\PSunit -->\n');
  if (clip) {
    b.ascii('<clipPath id="pspictures-box"><rect x="')
      .ascii(f(box.x))
      .ascii('" y="')
      .ascii(f(-(box.y + box.height)));
    b.ascii('" width="').ascii(f(box.width)).ascii('" height="').ascii(f(box.height)).ascii('"/></clipPath>\n');
    b.ascii('<g clip-path="url(#pspictures-box)">\n');
  }
  b.ascii('<g transform="scale(1,-1)" stroke-linecap="butt" stroke-linejoin="miter" stroke-miterlimit="10">\n');
  for (const e of scene.elements) {
    if (e.type === 'path') writePath(e, b, path);
    else if (e.type === 'raw') b.ascii('<!-- raw PostScript (item ').num(e.item).ascii(') is not drawn in SVG -->\n');
  }
  b.ascii('</g>\n');
  writeSvgLabels(scene, b, escapeXml, options?.labels);
  if (clip) b.ascii('</g>\n');
  b.ascii('</svg>\n');
  return finish(b, o);
}

/** The `d` of every path in the Scene, one after the other (for embedding or testing). */
export function svgPathData(scene: Scene, options?: { precision?: number; output?: 'string' }): string;
/** The path data of `svgPathData` as bytes (ASCII), never made into a string. */
export function svgPathData(scene: Scene, options: { precision?: number; output: 'bytes' }): Uint8Array;
/**
 * The path data of `svgPathData` streamed to `output` in chunks of at most 64 KiB, each a view
 * of one reused buffer valid only until `output` returns (see `toSVG`); returns nothing.
 *
 * @example svgPathData(scene, { output: (chunk) => hash.update(chunk) })
 */
export function svgPathData(scene: Scene, options: { precision?: number; output: (chunk: Uint8Array) => void }): void;
/** The path data of `svgPathData`, as a string, as bytes or streamed, as `options.output` says. */
export function svgPathData(
  scene: Scene,
  options?: { precision?: number; output?: 'string' | 'bytes' | ((chunk: Uint8Array) => void) },
): string | Uint8Array | void;
export function svgPathData(
  scene: Scene,
  options?: { precision?: number; output?: OutputTarget },
): string | Uint8Array | void {
  checkScene(scene, 'svgPathData');
  const o = resolveOptions(options, 'svgPathData');
  const b = outputBuffer(scene, o);
  const path = new SvgPathSink(b);
  for (const e of scene.elements) if (e.type === 'path') forEachSegment(e, path);
  return finish(b, o);
}

/** `#rrggbb` of a PostScript gray level. */
export function grayColor(g: number): string {
  const v = Math.round(Math.min(1, Math.max(0, g)) * 255)
    .toString(16)
    .padStart(2, '0');
  return '#' + v + v + v;
}

function writePath(p: ScenePath, b: TextBuffer, path: SvgPathSink): void {
  b.ascii('<path d="');
  forEachSegment(p, path);
  b.ascii('" fill="');
  if (p.fill) {
    b.ascii(grayColor(p.fill.gray));
    if (p.fill.rule === 'evenodd') b.ascii('" fill-rule="evenodd');
  } else b.ascii('none');
  if (p.stroke) {
    const f = styleFormat(b.precision);
    b.ascii('" stroke="').ascii(grayColor(p.stroke.gray)).ascii('" stroke-width="').ascii(f(p.stroke.width));
    if (p.stroke.dash && p.stroke.dash.length > 0) {
      b.ascii('" stroke-dasharray="');
      p.stroke.dash.forEach((d, i) => (i ? b.char(32) : b).ascii(f(d)));
      if (p.stroke.dashOffset) b.ascii('" stroke-dashoffset="').ascii(f(p.stroke.dashOffset));
    }
  }
  b.ascii('"/>\n');
}

/**
 * Text escaped for XML content and attributes; characters XML 1.0 forbids are dropped.
 *
 * @example escapeXml('a < b & "c"') === 'a &lt; b &amp; &quot;c&quot;'
 */
export function escapeXml(s: string): string {
  return s
    .replace(/[^\t\n\r\u0020-\uD7FF\uE000-\uFFFD\u{10000}-\u{10FFFF}]/gu, '')
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&apos;');
}
