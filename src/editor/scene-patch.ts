/**
 * Re-resolving only what a drag changes. Each frame of a drag makes a Figure that differs from
 * the last in one spline item's points; `resolve()` would rebuild the whole Scene, every item's
 * paths new (at 10,000 points some 2 MB a frame: the point list copied, the path pushed into
 * growing arrays and copied again), and the garbage collector's pauses made the drag's 95th
 * percentile. A ScenePatch keeps the Scene the drag started from and recomputes the dragged
 * spline's curve with the solver's allocation-free functions, into buffers the drag owns.
 *
 * It is used only where it gives exactly what `resolve()` gives: prepared from a Scene that
 * `resolve()` made, it requires the item to be one stroked path of its own, followed by its
 * marks if it has any (no warning, no `\PS` or `\longpath` item in the figure, which could
 * carry a path or a graphics state across items), and checks that this path is, bit for bit,
 * what its solver call computes from the item, and each mark what psMark/texMark (resolve's
 * own) make at its point; a later figure is patched only when nothing but that item's points
 * moved, and only the marks of the points that moved are made anew. Anything else returns
 * null and the caller resolves the whole figure.
 */
import {
  solveClosed,
  solveDirected,
  solveNatural,
  solveParabolic,
  splineDataLength,
  SPLINE_COORDINATE_LIMIT,
} from '../spline/index.js';
import type { Parameterization, SplineKind } from '../spline/index.js';
import { Verb } from '../figure/scene.js';
import type { Scene, SceneElement, ScenePath } from '../figure/scene.js';
import type { Figure, SplineItem } from '../figure/types.js';
import { dimenToUnits } from '../figure/index.js';
import { psMark, texMark, TEX_MARK_SIDE } from '../figure/resolve-shapes.js';

type Solver = (coords: Float64Array, out: Float64Array, parameterization: Parameterization) => number;
const SOLVERS: Record<SplineKind, Solver> = {
  natural: solveNatural,
  closed: solveClosed,
  directed: solveDirected,
  parabolic: solveParabolic,
};

/**
 * The one item in which `b` differs from `a` (the picture and every other item the same
 * objects), else -1. @internal
 */
export function changedItem(a: Figure, b: Figure): number {
  if (
    a.items.length !== b.items.length ||
    a.unit !== b.unit ||
    a.origin !== b.origin ||
    a.width !== b.width ||
    a.height !== b.height
  )
    return -1;
  let found = -1;
  for (let i = 0; i < a.items.length; i++) {
    if (a.items[i] === b.items[i]) continue;
    if (found >= 0) return -1;
    found = i;
  }
  return found;
}

/** One dragged spline item, re-solved into reused buffers. @internal */
export class ScenePatch {
  private constructor(
    /** The index of the patched item. */
    readonly index: number,
    private readonly base: Figure,
    private readonly scene: Scene,
    private readonly at: number,
    private readonly input: Float64Array,
    private readonly out: Float64Array,
    /** The marks' maker (null: no marks) and the points the template's marks sit at. */
    private readonly mark: ((x: number, y: number) => ScenePath) | null,
    private readonly marked: Float64Array,
  ) {}

  /**
   * A patch for item `index` of `figure`, whose Scene (made by `resolve()`) is `scene`; null
   * when the item is not a lone stroked spline path or the solver does not reproduce it.
   */
  static prepare(figure: Figure, scene: Scene, index: number): ScenePatch | null {
    const item = figure.items[index];
    if (!item || item.type !== 'spline' || !item.style.stroke) return null;
    if (item.kind === 'directed' && !item.guides) return null;
    if (figure.items.some((it) => it.type === 'ps' || it.type === 'longpath')) return null;
    if (scene.warnings.some((w) => w.item === index)) return null;
    const n = (item.points.length >> 1) + (item.kind === 'directed' ? 2 : 0);
    // The item's elements: its curve, then a mark at each point of its list (guides included).
    const count = item.style.marks === 'none' ? 1 : 1 + n;
    const els = scene.elements;
    const at = els.findIndex((e) => e.item === index);
    if (at < 0 || els.slice(at + count).some((e) => e.item === index)) return null;
    for (let i = at; i < at + count; i++) if (els[i]?.item !== index) return null;
    const el = els[at];
    if (
      !el ||
      el.type !== 'path' ||
      el.role !== 'curve' ||
      !el.stroke ||
      (el.fill === null) !== (item.style.fill === null)
    )
      return null;
    const size = splineDataLength(item.kind, n);
    if (size === 0 || el.coords.length !== size) return null;
    const segments = (size - 2) / 6;
    const closed = item.kind === 'closed';
    if (
      el.verbs.length !== 1 + segments + (closed ? 1 : 0) ||
      el.verbs[0] !== Verb.Move ||
      (closed && el.verbs[el.verbs.length - 1] !== Verb.Close)
    )
      return null;
    for (let i = 1; i <= segments; i++) if (el.verbs[i] !== Verb.Curve) return null;
    const st = item.style;
    const r = dimenToUnits(st.markRadius, figure.unit),
      side = TEX_MARK_SIDE * dimenToUnits(st.lineWidth, figure.unit);
    const mark =
      st.marks === 'none'
        ? null
        : st.marks === 'ps'
          ? (x: number, y: number) => psMark(x, y, r, 0, index)
          : (x: number, y: number) => texMark(x, y, side, index);
    const patch = new ScenePatch(
      index,
      figure,
      scene,
      at,
      new Float64Array(2 * n),
      new Float64Array(size),
      mark,
      new Float64Array(2 * n),
    );
    if (!patch.solve(item)) return null;
    const c = el.coords,
      out = patch.out;
    for (let i = 0; i < size; i++) if (c[i] !== out[i]) return null;
    if (mark) {
      patch.marked.set(patch.input);
      for (let k = 0; k < n; k++)
        if (!samePath(els[at + 1 + k], mark(patch.input[2 * k], patch.input[2 * k + 1]))) return null;
    }
    return patch;
  }

  /**
   * The Scene of `figure`, when it is the prepared figure with only this item's points (and
   * guides) moved; else null. The returned Scene shares the patch's buffer: the next `apply`
   * overwrites it, so a patch belongs to one drag, whose Scenes are each current until the next.
   */
  apply(figure: Figure): Scene | null {
    const base = this.base,
      i = this.index;
    if (changedItem(base, figure) !== i) return null;
    const item = figure.items[i],
      was = base.items[i] as SplineItem;
    if (
      item.type !== 'spline' ||
      item.kind !== was.kind ||
      item.parameterization !== was.parameterization ||
      item.style !== was.style ||
      item.origin !== was.origin ||
      item.points.length !== was.points.length ||
      !item.guides !== !was.guides
    )
      return null;
    if (!this.solve(item)) return null;
    const elements = this.scene.elements.slice();
    elements[this.at] = { ...(elements[this.at] as ScenePath), coords: this.out };
    if (this.mark) {
      const p = this.input,
        m = this.marked;
      for (let j = 0; j < p.length; j += 2) {
        if (p[j] !== m[j] || p[j + 1] !== m[j + 1]) elements[this.at + 1 + (j >> 1)] = this.mark(p[j], p[j + 1]);
      }
    }
    return { ...this.scene, elements };
  }

  /** The item's point list, translated as resolve() does, into `input`; solved into `out`. */
  private solve(item: SplineItem): boolean {
    const [ox, oy] = this.base.origin;
    const dx = item.origin ? ox - item.origin[0] : 0;
    const dy = item.origin ? oy - item.origin[1] : 0;
    const input = this.input,
      p = item.points;
    let k = 0;
    const put = (x: number, y: number) => {
      input[k++] = x + dx;
      input[k++] = y + dy;
    };
    if (item.kind === 'directed') put(item.guides![0], item.guides![1]);
    for (let j = 0; j + 1 < p.length; j += 2) put(p[j], p[j + 1]);
    if (item.kind === 'directed') put(item.guides![2], item.guides![3]);
    if (k !== input.length) return false;
    for (let j = 0; j < k; j++) {
      const v = input[j];
      // spline()'s check, which the low-level solvers leave to their caller: NaN, an infinity or
      // a huge number is for resolve() to report
      if (!(Math.abs(v) <= SPLINE_COORDINATE_LIMIT)) return false;
    }
    SOLVERS[item.kind](input, this.out, item.parameterization);
    return true;
  }
}

/** Whether a Scene element is the path `b` (same verbs, numbers, paint, role and item). */
function samePath(a: SceneElement | undefined, b: ScenePath): boolean {
  if (!a || a.type !== 'path' || a.role !== b.role || a.item !== b.item || a.stroke !== null || b.stroke !== null)
    return false;
  if (!a.fill || !b.fill || a.fill.gray !== b.fill.gray || a.fill.rule !== b.fill.rule) return false;
  if (a.verbs.length !== b.verbs.length || a.coords.length !== b.coords.length) return false;
  for (let i = 0; i < a.verbs.length; i++) if (a.verbs[i] !== b.verbs[i]) return false;
  for (let i = 0; i < a.coords.length; i++) if (a.coords[i] !== b.coords[i]) return false;
  return true;
}
