/**
 * The PSpicture writer: `write(figure)` returns TeX that the package (our pspictures.sty, which
 * implements the manual) turns into the figure's drawing, and that `parse` reads back as the
 * same figure. Deterministic; the state commands are written only where the state changes.
 */
import { formatDimen } from '../figure/dimen.js';
import { formatNumber, stylePrecision } from '../figure/number.js';
import { defaultStyle } from '../figure/style.js';
import type { Dimen, Figure, Item, Style } from '../figure/types.js';
import { assertFigure } from '../figure/validate.js';
import { BLOCK_GUIDES } from './block.js';
import { newpathDefinition, strokeDefinition } from './idioms.js';
import { pushList } from './write-lines.js';
import { pushPrecomputed } from './write-spline.js';

/** Options of `write`. */
export interface WriteOptions {
  /** Decimals of every number written (default 5). */
  precision?: number;
  /**
   * The most points one `\spline`, `\cspline` or `\dspline` is given (a `\dspline`'s two guide
   * points count); larger splines are written precomputed. Default 48: the original package
   * needs 4n + 5 of TeX's 256 dimension registers for n points and says its limit is "less
   * than 50" (plain TeX leaves about 200 registers free).
   */
  maxSplinePoints?: number;
  /** Longest line written, in characters, where a line can be broken (default 78; at least 40). */
  wrap?: number;
  /** The macro package named in the leading comment (default `pspictures.sty`). */
  package?: string;
  /** Whether to write the leading comment (default true). */
  header?: boolean;
}

/** The default of `WriteOptions.maxSplinePoints`. */
export const DEFAULT_MAX_SPLINE_POINTS = 48;

interface WriterState extends Style {
  /** The `\\llcoords` in force. */
  origin: [number, number];
  /** The figure's own origin: that of an item without one. */
  readonly figureOrigin: readonly [number, number];
  /** Whether `\setPSarrowheadlength` was given: the length no longer follows the line width. */
  arrowheadSet: boolean;
}

/**
 * PSpicture TeX for a figure, in a group that sets `\PSunit`.
 *
 * @throws TypeError/RangeError (from `assertFigure`) for an invalid figure, RangeError for bad options
 * @example write(figure, { precision: 3 })
 */
export function write(figure: Figure, options: WriteOptions = {}): string {
  const o = writeOptions(options);
  assertFigure(figure);
  const { precision } = o;
  const out: string[] = [];
  const num = (x: number) => formatNumber(x, precision);
  const dim = (d: Dimen) => formatDimen(d, stylePrecision(precision));
  if (o.header) {
    out.push(`% PSpicture written by pspictures; needs the macros of ${o.package}`);
    out.push(`% (plain TeX: \\input ${o.package}; LaTeX: \\usepackage{${o.package.replace(/\.sty$/, '')}})`);
    out.push('% and any engine: pdflatex, lualatex, xelatex, or tex/latex then dvips.');
  }
  out.push(`{\\PSunit=${dim(figure.unit)}`);
  out.push(`\\PSpicture{${dim(figure.width)}}{${dim(figure.height)}}`);
  const st = initialState(figure);
  const fo = figure.origin;
  const first = figure.items[0]?.origin;
  // the first \llcoords gives the figure its coordinates (see the reader)
  if (fo[0] !== 0 || fo[1] !== 0 || (first && (first[0] !== 0 || first[1] !== 0))) {
    out.push(`\\llcoords{${num(fo[0])} ${num(fo[1])}}`);
  }
  pushItems(out, figure.items, st, o);
  out.push('\\endPSpicture}');
  return out.join('\n') + '\n';
}

/**
 * The TeX of a figure's items alone, with no picture around them: the lines `write` gives them,
 * with the state commands they need from the package's state at the start of a picture (a
 * `\llcoords` before an item whose origin is not the figure's). The editor copies a selection
 * with it; read inside a picture whose state is the initial one, they give the same items.
 *
 * @throws TypeError/RangeError (from `assertFigure`) for an invalid figure, RangeError for bad
 * options (the messages of `write`: the same checks)
 * @example writeItems({ ...figure, items: [circle] }) // '\\PScircle{1 1 0.5}'
 */
export function writeItems(figure: Figure, options: WriteOptions = {}): string {
  const o = writeOptions(options);
  assertFigure(figure);
  const out: string[] = [];
  pushItems(out, figure.items, initialState(figure), o);
  return out.join('\n');
}

/** The options with their defaults, checked. */
function writeOptions(options: WriteOptions): Required<WriteOptions> {
  const {
    precision = 5,
    maxSplinePoints = DEFAULT_MAX_SPLINE_POINTS,
    wrap = 78,
    package: pkg = 'pspictures.sty',
    header = true,
  } = options;
  if (!Number.isInteger(precision) || precision < 0 || precision > 20) {
    throw new RangeError(`write: options.precision must be an integer from 0 to 20, got ${precision}`);
  }
  if (!Number.isInteger(maxSplinePoints) || maxSplinePoints < 3) {
    throw new RangeError(`write: options.maxSplinePoints must be an integer of at least 3, got ${maxSplinePoints}`);
  }
  if (!Number.isInteger(wrap) || wrap < 40)
    throw new RangeError(`write: options.wrap must be an integer of at least 40, got ${wrap}`);
  if (typeof pkg !== 'string' || /[\n\r]/.test(pkg))
    throw new TypeError(`write: options.package must be a one-line string`);
  return { precision, maxSplinePoints, wrap, package: pkg, header };
}

/** The state at the start of a picture, in the figure's coordinates. */
function initialState(figure: Figure): WriterState {
  const fo = figure.origin;
  return { ...defaultStyle(), origin: [fo[0], fo[1]], figureOrigin: fo, arrowheadSet: false };
}

/** Writes the items, each after the commands that take the state `st` to its own. */
function pushItems(out: string[], items: readonly Item[], st: WriterState, o: Required<WriteOptions>): void {
  const num = (x: number) => formatNumber(x, o.precision);
  for (const item of items) {
    const io = item.origin ?? st.figureOrigin;
    if (io[0] !== st.origin[0] || io[1] !== st.origin[1]) {
      out.push(`\\llcoords{${num(io[0])} ${num(io[1])}}`);
      st.origin = [io[0], io[1]];
    }
    changeState(out, st, item.style, o.precision);
    pushItem(out, item, o.precision, o.wrap, o.maxSplinePoints);
    if (item.type === 'longpath') st.connect = true;
  }
}

/** Writes the commands that take the state `st` to `target`, and updates `st`. */
function changeState(out: string[], st: WriterState, target: Style, precision: number): void {
  const dim = (d: Dimen) => formatDimen(d, stylePrecision(precision));
  let widthChanged = false;
  if (!dimenEq(st.lineWidth, target.lineWidth)) {
    out.push(`\\setPSlinewidth{${dim(target.lineWidth)}}`);
    st.lineWidth = target.lineWidth;
    widthChanged = true;
  }
  if (!dimenEq(st.markRadius, target.markRadius)) {
    out.push(`\\PSmarkradius=${dim(target.markRadius)}`);
    st.markRadius = target.markRadius;
  }
  if (!dimenEq(st.dash, target.dash)) {
    out.push(target.dash ? `\\setdash{${dim(target.dash)}}` : '\\nodashes');
    st.dash = target.dash;
  }
  if (st.marks !== target.marks) {
    out.push(target.marks === 'ps' ? '\\putPSmarks' : target.marks === 'tex' ? '\\putTeXmarks' : '\\nomarks');
    st.marks = target.marks;
  }
  const ah = target.arrowheadLength;
  if (ah ? !dimenEq(st.arrowheadLength, ah) : st.arrowheadLength !== null || (st.arrowheadSet && widthChanged)) {
    // the default is 10 times the line width; once set, it is restated after each width change
    out.push(`\\setPSarrowheadlength{${ah ? dim(ah) : '10\\PSlinewidth'}}`);
    st.arrowheadLength = ah;
    st.arrowheadSet = true;
  }
  const normal = target.fill === null && target.stroke && target.newpath && !target.connect;
  const differ =
    Number(st.fill !== target.fill || st.stroke !== target.stroke) +
    Number(st.newpath !== target.newpath) +
    Number(st.connect !== target.connect);
  if (normal && differ >= 2) {
    out.push('\\normalpaths');
    Object.assign(st, { fill: null, stroke: true, newpath: true, connect: false });
    return;
  }
  if (st.fill !== target.fill || st.stroke !== target.stroke) {
    out.push(strokeDefinition(target.fill, target.stroke, stylePrecision(precision)));
    st.fill = target.fill;
    st.stroke = target.stroke;
  }
  if (st.newpath !== target.newpath) {
    out.push(newpathDefinition(target.newpath));
    st.newpath = target.newpath;
  }
  if (st.connect && !target.connect) {
    out.push('\\shortpaths');
    st.connect = false;
  }
  // (connect only starts with a \longpath item; validateFigure reports a connect without one)
}

function pushItem(out: string[], item: Item, precision: number, wrap: number, maxPoints: number): void {
  const num = (x: number) => formatNumber(x, precision);
  switch (item.type) {
    case 'spline': {
      const { kind, parameterization, points, guides } = item;
      const count = points.length / 2 + (kind === 'directed' ? 2 : 0);
      const macro = parameterization === 'uniform' && kind !== 'parabolic' && count <= maxPoints;
      if (!macro) return pushPrecomputed(out, item, precision, wrap);
      if (kind === 'directed') {
        const g = guides!;
        return pushList(out, '\\dspline{', [g[0], g[1], ...points, g[2], g[3]], '}', precision, wrap);
      }
      if (guides) out.push(`${BLOCK_GUIDES} ${guides.map(num).join(' ')}`);
      return pushList(out, kind === 'natural' ? '\\spline{' : '\\cspline{', points, '}', precision, wrap);
    }
    case 'polyline':
      return pushList(out, item.closed ? '\\PScline{' : '\\PSline{', item.points, '}', precision, wrap);
    case 'marks':
      return pushList(out, item.mark === 'ps' ? '\\PSmark{' : '\\TeXmark{', item.points, '}', precision, wrap);
    case 'circle':
      out.push(`\\PScircle{${num(item.x)} ${num(item.y)} ${num(item.r)}}`);
      return;
    case 'arc':
      out.push(`\\PSarc{${num(item.start)} ${num(item.end)}}{${num(item.x)} ${num(item.y)} ${num(item.r)}}`);
      return;
    case 'arrow':
      out.push(`\\PSarrow{${item.points.map(num).join(' ')}}`);
      return;
    case 'label': {
      const cmd = { left: 'LTX', right: 'RTX', center: 'CTX', zero: 'TX', rotate: 'rotateRTX' }[item.align];
      const angle = item.align === 'rotate' ? `{${num(item.angle ?? 0)}}` : '';
      out.push(`\\${cmd}${angle}{${item.text}}{${num(item.x)} ${num(item.y)}}`);
      return;
    }
    case 'ps':
      out.push(`\\PS{${item.code}}`);
      return;
    case 'longpath':
      out.push(`\\longpath{${num(item.x)} ${num(item.y)}}`);
      return;
  }
}

function dimenEq(a: Dimen | null, b: Dimen | null): boolean {
  if (a === null || b === null) return a === b;
  return a.value === b.value && a.unit === b.unit;
}
