/**
 * `resolve(figure)`: what a Figure draws, as a Scene for the back ends.
 *
 * It runs one PostScript path machine over the whole picture, as the package ships one
 * `\special` per picture: every curve item emits what its macro would (the `\newpath`
 * expansion unless `style.newpath` is false; `moveto`, or `lineto` after `\longpath`; the curve;
 * the `\stroke` expansion: `gsave G setgray fill grestore` when `style.fill` is set, `stroke`
 * when `style.stroke`), and `\PS` path code runs on the same machine. So a path built over
 * several items (`\subpaths`, `\let\stroke=\relax`) is painted by whoever paints it.
 */
import { spline } from '../spline/index.js';
import { dimenToBp, dimenToUnits } from './dimen.js';
import { texToText } from './label-text.js';
import { PathMachine, PostScriptError } from './resolve-machine.js';
import { runPostScript, tokenizePostScript } from './resolve-ps.js';
import { labelPlacement } from './resolve-labels.js';
import { arrowhead, filledPolygon, psMark, texMark, TEX_MARK_SIDE } from './resolve-shapes.js';
import type { Dimen, Figure, Item, Style } from './types.js';
import type { Scene, SceneElement, ScenePath, SceneWarning } from './scene.js';

/**
 * Resolves a Figure into the Scene every back end draws.
 *
 * @throws TypeError if `figure` is not a Figure (no items array)
 * @example resolve(figure).elements.filter((e) => e.type === 'path')
 */
export function resolve(figure: Figure): Scene {
  if (!figure || !Array.isArray(figure.items))
    throw new TypeError('resolve: figure must be a Figure with an items array');
  const unit = figure.unit;
  const unitBp = dimenToBp(unit);
  if (!(unitBp > 0)) throw new RangeError(`resolve: figure.unit must be positive, got ${unitBp}bp`);
  const units = (d: Dimen) => dimenToUnits(d, unit);
  const [ox, oy] = figure.origin;
  const elements: SceneElement[] = [];
  const warnings: SceneWarning[] = [];
  const m = new PathMachine();
  let lastWidth = NaN;
  let lastDash: number | null | undefined;

  figure.items.forEach((item, index) => {
    m.item = index;
    const dx = item.origin ? ox - item.origin[0] : 0;
    const dy = item.origin ? oy - item.origin[1] : 0;
    const style = item.style;
    const lw = units(style.lineWidth);
    // `\setPSlinewidth` and `\setdash` emit code only when called: a width or dash set by
    // `\PS` code stays in force until the style changes again.
    if (lw !== lastWidth) m.setLineWidth((lastWidth = lw));
    const dash = style.dash ? units(style.dash) : null;
    if (dash !== lastDash) m.setDash(dash === null ? [] : [dash, dash], 0);
    lastDash = dash;
    try {
      draw(item, index, dx, dy, lw);
    } catch (e) {
      if (!(e instanceof RangeError || e instanceof TypeError || e instanceof PostScriptError)) throw e;
      warnings.push({ item: index, message: `${item.type} not drawn: ${e.message}` });
    }
    elements.push(...m.drain());
  });

  function draw(item: Item, index: number, dx: number, dy: number, lw: number): void {
    const style = item.style;
    switch (item.type) {
      case 'spline': {
        const coords = item.kind === 'directed' ? directedCoords(item.points, item.guides) : item.points;
        const path = spline(translate(coords, dx, dy), { kind: item.kind, parameterization: item.parameterization });
        const d = path.data;
        begin(style, d[0], d[1]);
        for (let i = 2; i + 5 < d.length; i += 6) m.curveto(d[i], d[i + 1], d[i + 2], d[i + 3], d[i + 4], d[i + 5]);
        if (path.closed) m.closepath();
        end(style);
        marks(style, coords, dx, dy, lw, index); // every point of the list, a directed spline's guides too (as \putPSmarks says)
        return;
      }
      case 'polyline': {
        const p = item.points;
        if (p.length < 4 || p.length % 2 !== 0)
          throw new RangeError('points must hold at least two points (an even count of coordinates)');
        begin(style, p[0] + dx, p[1] + dy);
        for (let i = 2; i + 1 < p.length; i += 2) m.lineto(p[i] + dx, p[i + 1] + dy);
        if (item.closed) m.closepath();
        end(style);
        marks(style, p, dx, dy, lw, index);
        return;
      }
      case 'circle':
      case 'arc': {
        // The arc macros start with the arc itself (PostScript `arc` moves to its start when
        // there is no current point, and otherwise draws a line to it: the manual's warning).
        if (style.newpath) m.newpath();
        const [a1, a2] = item.type === 'circle' ? [0, 360] : [item.start, item.end];
        const alone = !m.hasCurrentPoint;
        m.arc(item.x + dx, item.y + dy, item.r, a1, a2);
        // A circle that is its own subpath is closed, so its stroke has no seam at angle 0.
        if (item.type === 'circle' && alone) m.closepath();
        end(style);
        return;
      }
      case 'arrow': {
        const [x1, y1, x2, y2] = translate(item.points, dx, dy);
        if (x1 === x2 && y1 === y2) throw new RangeError('the two points are equal, so the arrowhead has no direction');
        const length = style.arrowheadLength ? units(style.arrowheadLength) : 10 * lw;
        const head = arrowhead(x1, y1, x2, y2, length);
        if (head.shaft) {
          begin(style, x1, y1);
          m.lineto(head.base[0], head.base[1]);
          end(style);
        }
        extra(filledPolygon(head.corners, m.gray, index, 'arrowhead'));
        return;
      }
      case 'marks':
        marks({ ...style, marks: item.mark }, item.points, dx, dy, lw, index);
        return;
      case 'label':
        elements.push(...m.drain());
        elements.push({
          type: 'label',
          x: item.x + dx,
          y: item.y + dy,
          tex: item.text,
          text: texToText(item.text),
          ...labelPlacement(item),
          item: index,
          align: item.align,
        });
        return;
      case 'longpath':
        if (style.newpath) m.newpath();
        m.moveto(item.x + dx, item.y + dy);
        return;
      case 'ps': {
        const t = tokenizePostScript(item.code);
        let reason = 'unknown' in t ? `it uses ${t.unknown}` : '';
        if ('tokens' in t) {
          const saved = m.snapshot();
          try {
            runPostScript(m, t.tokens, dx, dy);
            return;
          } catch (e) {
            if (!(e instanceof PostScriptError)) throw e;
            m.restore(saved);
            reason = e.message;
          }
        }
        elements.push(...m.drain());
        elements.push({ type: 'raw', code: item.code, dx, dy, item: index });
        warnings.push({
          item: index,
          message: `\\PS code passed through to PostScript and EPS only (${reason}): SVG, TikZ and the editor cannot draw it`,
        });
        return;
      }
    }
  }

  function begin(style: Style, x: number, y: number): void {
    if (style.newpath) m.newpath();
    if (style.connect && m.hasCurrentPoint) m.lineto(x, y);
    else m.moveto(x, y);
  }

  function end(style: Style): void {
    if (style.fill !== null) {
      m.gsave();
      m.setGray(style.fill);
      m.fill('nonzero');
      m.grestore();
    }
    if (style.stroke) m.stroke();
  }

  /** Marks drawn apart from the current path (a mark does not end a path being built). */
  function extra(p: ScenePath): void {
    elements.push(...m.drain(), p);
  }

  function marks(style: Style, p: number[], dx: number, dy: number, lw: number, index: number): void {
    if (style.marks === 'none') return;
    const r = units(style.markRadius);
    for (let i = 0; i + 1 < p.length; i += 2) {
      if (style.marks === 'ps') extra(psMark(p[i] + dx, p[i + 1] + dy, r, m.gray, index));
      else extra(texMark(p[i] + dx, p[i + 1] + dy, TEX_MARK_SIDE * lw, index));
    }
  }

  const box = { x: ox, y: oy, width: units(figure.width), height: units(figure.height) };
  return { box, unitBp, elements: mergeFillStroke(elements), warnings };
}

/** The directed spline's input: guides first and last around the points. */
function directedCoords(points: number[], guides: [number, number, number, number] | undefined): number[] {
  if (!guides) throw new RangeError('a directed spline needs its guide points (guides)');
  return [guides[0], guides[1], ...points, guides[2], guides[3]];
}

function translate(p: ArrayLike<number>, dx: number, dy: number): number[] {
  const out = new Array<number>(p.length);
  for (let i = 0; i < p.length; i += 2) {
    out[i] = p[i] + dx;
    out[i + 1] = p[i + 1] + dy;
  }
  return out;
}

/**
 * `gsave G setgray fill grestore stroke` paints the same path twice; one ScenePath with both a
 * fill and a stroke says so (the fill is painted first, as the Scene defines).
 */
function mergeFillStroke(elements: SceneElement[]): SceneElement[] {
  const out: SceneElement[] = [];
  for (const e of elements) {
    const prev = out[out.length - 1];
    if (
      e.type === 'path' &&
      e.stroke &&
      !e.fill &&
      prev &&
      prev.type === 'path' &&
      prev.fill &&
      !prev.stroke &&
      prev.role === e.role &&
      sameArray(prev.verbs, e.verbs) &&
      sameArray(prev.coords, e.coords)
    ) {
      out[out.length - 1] = { ...prev, stroke: e.stroke, item: e.item };
    } else out.push(e);
  }
  return out;
}

function sameArray(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
