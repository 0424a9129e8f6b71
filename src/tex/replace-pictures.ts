/**
 * A document's pictures, and new source for some of them spliced into the document: every
 * character outside the replaced pictures stays as it was (comments, spacing, the user's own
 * macros, line endings), so a paper's figures can be edited in place.
 */
import type { Figure } from '../figure/types.js';
import type { Diagnostic } from './diagnostics.js';
import { Reader } from './reader.js';
import { write } from './writer.js';
import type { WriteOptions } from './writer.js';

/** One picture of a document: where its source lies, what it reads as, and the problems in it. */
export interface DocumentPicture {
  /** 0-based, in source order. */
  index: number;
  /** UTF-16 offset where the source replaced by an edit starts (its `\PSpicture`, or the macro use that began it). */
  start: number;
  /** UTF-16 offset just after that source: `[start, end)`. */
  end: number;
  /** 1-based line of its `\PSpicture` (or `\begin{PSpicture}`, or the macro use). */
  line: number;
  /** What the picture reads as. */
  figure: Figure;
  /** Whether the picture has its own end command (one left open cannot be replaced). */
  closed: boolean;
  /**
   * The document's macros and registers the picture was read through (empty for plain
   * PSpicture TeX): a rewrite writes it expanded, with their values and without them, so
   * callers say so before they replace it.
   */
  through: string[];
  /**
   * Whether the picture shares its source with another (one macro use draws both): it cannot
   * be replaced alone.
   */
  shared: boolean;
  /**
   * The diagnostics of the picture, the note that it was read through macros included: a
   * rewrite leaves out what the reader ignored there (an unknown command, stray text).
   */
  diagnostics: Diagnostic[];
}

/** New content for one picture: a figure, written as `write` writes it (without its header comment). */
export interface PictureEdit {
  /** The picture's `index`, 0-based. */
  picture: number;
  /** Its new content. */
  figure: Figure;
}

/** What `replacePictures` returns. */
export interface ReplaceResult {
  /** The document with the edited pictures replaced. */
  text: string;
  /** The pictures whose source changed, in source order. */
  changed: number[];
}

/**
 * The group the writer wraps a picture in, `{\PSunit=<dimen>` on its own line before the
 * picture and `}` after it: a picture written by us once is replaced with its group, so that
 * rewriting it again does not nest a second group.
 */
const OWN_GROUP_BEFORE = /\{\\PSunit=[^{}\r\n]*\r?\n$/;

/**
 * The pictures of a TeX document, with their source spans.
 * @example readPictures(tex).map((p) => p.line)
 */
export function readPictures(source: string): DocumentPicture[] {
  if (typeof source !== 'string') throw new TypeError(`readPictures: source must be a string, got ${typeof source}`);
  const r = new Reader(source);
  r.run();
  const diagnostics = r.diags.finish();
  const lines = lineStarts(source);
  const spans = r.spans;
  return spans.map((span, index) => {
    let { start, end } = span;
    const before = OWN_GROUP_BEFORE.exec(source.slice(Math.max(0, start - 80), start));
    if (span.closed && before && source[end] === '}') {
      start -= before[0].length;
      end += 1;
    }
    const overlaps = (o: (typeof spans)[number] | undefined) =>
      o !== undefined && o.start < Math.max(span.end, span.start + 1) && span.start < Math.max(o.end, o.start + 1);
    return {
      index,
      start,
      end,
      line: lineOf(lines, span.start),
      figure: r.figures[index],
      closed: span.closed,
      through: span.through,
      shared: overlaps(spans[index - 1]) || overlaps(spans[index + 1]),
      diagnostics: diagnostics.slice(span.diagnostics[0], span.diagnostics[1]),
    };
  });
}

/**
 * The document with the edited pictures' source replaced by the writer's TeX for their new
 * figures; every character outside those pictures is kept. The new source takes the line
 * ending the picture had (CRLF or LF). A picture that comes out the same is left alone.
 *
 * A picture read through the document's macros is written expanded (plain PSpicture TeX with
 * their values, without them); `DocumentPicture.through` names them, for callers to say so.
 *
 * @throws RangeError for an edit of a picture the document does not have, one left open, one
 *   that shares its source with another (one macro use draws both), or two edits of the same
 *   picture; TypeError/RangeError from `write` for an invalid figure
 * @example replacePictures(tex, [{ picture: 1, figure }]).text
 */
export function replacePictures(
  source: string,
  edits: readonly PictureEdit[],
  options: Omit<WriteOptions, 'header'> = {},
): ReplaceResult {
  const pictures = readPictures(source);
  const seen = new Set<number>();
  for (const e of edits) {
    const p = pictures[e.picture];
    if (!Number.isInteger(e.picture) || !p)
      throw new RangeError(
        `replacePictures: no picture ${e.picture} (the document has ${pictures.length}, numbered from 0)`,
      );
    if (!p.closed) throw new RangeError(`replacePictures: picture ${e.picture} (line ${p.line}) is never closed`);
    if (p.shared)
      throw new RangeError(
        `replacePictures: picture ${e.picture} (line ${p.line}) shares its source with another picture (one macro use draws both)`,
      );
    if (seen.has(e.picture)) throw new RangeError(`replacePictures: picture ${e.picture} is edited twice`);
    seen.add(e.picture);
  }
  const ordered = [...edits].sort((a, b) => a.picture - b.picture);
  const parts: string[] = [];
  const changed: number[] = [];
  let at = 0;
  for (const e of ordered) {
    const p = pictures[e.picture];
    const old = source.slice(p.start, p.end);
    const text = pictureSource(
      e.figure,
      options,
      old.includes('\r\n') || (!old.includes('\n') && crlfAround(source, p)),
    );
    if (text === old) continue;
    parts.push(source.slice(at, p.start), text);
    at = p.end;
    changed.push(e.picture);
  }
  parts.push(source.slice(at));
  return { text: changed.length ? parts.join('') : source, changed };
}

/** The writer's source for a figure as it stands in a document: no header comment, no final line break. */
function pictureSource(figure: Figure, options: Omit<WriteOptions, 'header'> = {}, crlf = false): string {
  const t = write(figure, { ...options, header: false }).replace(/\n$/, '');
  return crlf ? t.replace(/\n/g, '\r\n') : t;
}

/** Whether the line the picture stands on ends in CRLF (for a picture written on one line). */
function crlfAround(source: string, p: DocumentPicture): boolean {
  const nl = source.indexOf('\n', p.end);
  return nl > 0 && source[nl - 1] === '\r';
}

function lineStarts(s: string): number[] {
  const out = [0];
  for (let i = s.indexOf('\n'); i >= 0; i = s.indexOf('\n', i + 1)) out.push(i + 1);
  return out;
}

function lineOf(starts: readonly number[], offset: number): number {
  let lo = 0,
    hi = starts.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (starts[mid] <= offset) lo = mid;
    else hi = mid - 1;
  }
  return lo + 1;
}
