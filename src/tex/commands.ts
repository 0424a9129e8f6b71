/**
 * The picture commands of the manual ("The Macros"), each reading its arguments with the
 * package's own checks and adding an item or changing the state.
 */
import type { Dimen, Figure, Item, LabelItem } from '../figure/types.js';
import type { Reader, ReaderState } from './parser.js';
import { formatDimen } from '../figure/dimen.js';
import { controlCharacter } from '../figure/validate.js';

/** An item as read, before the reader gives it the style in force. */
export type BareItem = Item extends infer T
  ? T extends Item
    ? Omit<T, 'style'> & { style?: T['style'] }
    : never
  : never;

/** The picture being read. */
export interface Picture {
  figure: Figure;
  /** Offset of its `\PSpicture`. */
  start: number;
  /** Depth of the group stack at `\PSpicture`: braces inside must not go below it. */
  base: number;
  /** The state to restore at `\endPSpicture` (the picture is a TeX group). */
  outer: ReaderState;
  /** The `\llcoords` in force. */
  origin: [number, number];
  /** Whether the figure's origin was set by a `\llcoords` before the first item. */
  originSet: boolean;
  /** Guide points from a `%pspictures-guides` line, for the next spline. */
  pendingGuides: [number, number, number, number] | null;
  /** Whether the curves after the last `\longpath` were warned that `\newpath` discards it. */
  joinWarned?: boolean;
  /**
   * PostScript state of the picture's one special, which a `}` does not undo (as `origin`):
   * the width drawn with (`\setPSlinewidth` writes `setlinewidth`) and the dash (`\setdash`).
   */
  penWidth: Dimen;
  dash: Dimen | null;
}

/**
 * A curve that starts with the package's `lineto` after `\longpath` (a spline, a line, an
 * arrow's shaft) while `\newpath` still means `newpath`: the newpath discards the subpath, and
 * dvips's PostScript stops with nocurrentpoint. We draw the curve on its own, and say so once.
 */
function warnJoin(r: Reader, pic: Picture, cmd: string, i: number): void {
  if (!r.state.connect || !r.state.newpath || pic.joinWarned) return;
  pic.joinWarned = true;
  r.warn(
    `\\${cmd} after \\longpath starts with \\newpath, which discards the path \\longpath began: in TeX its lineto has no current point (a PostScript error); put \\subpaths or \\let\\newpath=\\relax before \\longpath`,
    i,
  );
}

/** Reads one command whose name ended at `j` (spaces after it skipped); returns where to go on. */
export type Handler = (r: Reader, pic: Picture, i: number, j: number) => number;

function pointList(kind: 'spline' | 'cspline' | 'dspline'): Handler {
  return (r, pic, i, j) => {
    const { nums, ok, next } = r.readNumbers(j, kind);
    if (!ok) return next;
    const min = kind === 'dspline' ? 4 : 3;
    if (!countOk(r, kind, nums, min, i)) return next;
    warnJoin(r, pic, kind, i);
    if (kind === 'dspline') {
      const m = nums.length;
      r.addItem({
        type: 'spline',
        kind: 'directed',
        parameterization: 'uniform',
        points: nums.slice(2, m - 2),
        guides: [nums[0], nums[1], nums[m - 2], nums[m - 1]],
      });
    } else {
      r.addItem({
        type: 'spline',
        kind: kind === 'spline' ? 'natural' : 'closed',
        parameterization: 'uniform',
        points: nums,
      });
    }
    return next;
  };
}

function countOk(r: Reader, cmd: string, nums: number[], minPoints: number, at: number): boolean {
  if (nums.length % 2 !== 0) {
    r.error(`\\${cmd} needs an even number of coordinates (x y pairs), got ${nums.length}`, at);
    return false;
  }
  if (nums.length < 2 * minPoints) {
    r.error(
      `\\${cmd} needs at least ${minPoints} point${minPoints > 1 ? 's' : ''} (${2 * minPoints} coordinates), got ${nums.length / 2}`,
      at,
    );
    return false;
  }
  return true;
}

function exactly(r: Reader, cmd: string, nums: number[], count: number, at: number, what: string): boolean {
  if (nums.length !== count) {
    r.error(`\\${cmd} needs ${count} numbers (${what}), got ${nums.length}`, at);
    return false;
  }
  return true;
}

function polyline(closed: boolean): Handler {
  const cmd = closed ? 'PScline' : 'PSline';
  return (r, pic, i, j) => {
    const { nums, ok, next } = r.readNumbers(j, cmd);
    if (ok && countOk(r, cmd, nums, 2, i)) {
      warnJoin(r, pic, cmd, i);
      r.addItem({ type: 'polyline', closed, points: nums });
    }
    return next;
  };
}

function marks(mark: 'ps' | 'tex'): Handler {
  const cmd = mark === 'ps' ? 'PSmark' : 'TeXmark';
  return (r, _pic, i, j) => {
    const { nums, ok, next } = r.readNumbers(j, cmd);
    if (ok && countOk(r, cmd, nums, 1, i)) r.addItem({ type: 'marks', mark, points: nums });
    return next;
  };
}

function label(align: LabelItem['align'], cmd: string): Handler {
  return (r, _pic, i, j) => {
    let angle: number | undefined;
    let k = j;
    if (align === 'rotate') {
      const a = r.readNumbers(k, cmd, 'angle');
      if (!a.ok) return a.next;
      if (!exactly(r, cmd, a.nums, 1, i, 'an angle')) return a.next;
      angle = a.nums[0];
      k = a.next;
    }
    const g = r.readGroup(k, cmd, 'TeX material');
    if (typeof g === 'number') return g;
    const p = r.readNumbers(g.next, cmd, 'point');
    if (!p.ok || !exactly(r, cmd, p.nums, 2, i, 'x y') || !plainText(r, cmd, g.start, g.end)) return p.next;
    const item: BareItem = { type: 'label', align, text: r.src.slice(g.start, g.end), x: p.nums[0], y: p.nums[1] };
    if (angle !== undefined) item.angle = angle;
    r.addItem(item);
    return p.next;
  };
}

/** Refuses an argument holding a control character (validateFigure's rule), at the character. */
function plainText(r: Reader, cmd: string, start: number, end: number): boolean {
  const c = controlCharacter(r.src.slice(start, end));
  if (c) r.error(`\\${cmd}: the argument ${c.message}`, start + c.index);
  return !c;
}

function dimenSetter(
  cmd: string,
  apply: (r: Reader, pic: Picture, d: Dimen, raw: { value: number; unit: string }, at: number) => void,
): Handler {
  return (r, pic, i, j) => {
    const g = r.readGroup(j, cmd, 'dimen');
    if (typeof g === 'number') return g;
    const d = r.dimenIn(g.start, g.end, cmd);
    if (d) apply(r, pic, d, rawDimen(r.src.slice(g.start, g.end)), i);
    return g.next;
  };
}

/** The dimension as written, to recognise `10\PSlinewidth`. */
function rawDimen(text: string): { value: number; unit: string } {
  const t = text.replace(/\s+/g, '');
  const m = /^([-+]?[\d.]*)(\\?[A-Za-z]+)$/.exec(t);
  if (!m) return { value: NaN, unit: '' };
  return { value: m[1] === '' ? 1 : Number(m[1]), unit: m[2] };
}

function set(patch: Partial<ReaderState>): Handler {
  return (r, _pic, _i, j) => {
    r.state = { ...r.state, ...patch };
    return j;
  };
}

/** Every command the picture environment knows, by name. */
export const PICTURE_COMMANDS: Readonly<Record<string, Handler>> = {
  spline: pointList('spline'),
  cspline: pointList('cspline'),
  dspline: pointList('dspline'),
  PSline: polyline(false),
  PScline: polyline(true),
  PSmark: marks('ps'),
  TeXmark: marks('tex'),
  LTX: label('left', 'LTX'),
  RTX: label('right', 'RTX'),
  CTX: label('center', 'CTX'),
  TX: label('zero', 'TX'),
  rotateRTX: label('rotate', 'rotateRTX'),
  PScircle(r, _pic, i, j) {
    const { nums, ok, next } = r.readNumbers(j, 'PScircle');
    if (!ok || !exactly(r, 'PScircle', nums, 3, i, 'x y radius')) return next;
    if (nums[2] < 0) r.error(`\\PScircle: the radius must not be negative, got ${nums[2]}`, i);
    else r.addItem({ type: 'circle', x: nums[0], y: nums[1], r: nums[2] });
    return next;
  },
  PSarc(r, _pic, i, j) {
    const a = r.readNumbers(j, 'PSarc', 'angles');
    if (!a.ok) return a.next;
    const c = r.readNumbers(a.next, 'PSarc', 'circle');
    if (!c.ok) return c.next;
    if (!exactly(r, 'PSarc', a.nums, 2, i, 'angle1 angle2') || !exactly(r, 'PSarc', c.nums, 3, i, 'x y radius'))
      return c.next;
    if (c.nums[2] < 0) r.error(`\\PSarc: the radius must not be negative, got ${c.nums[2]}`, i);
    else r.addItem({ type: 'arc', x: c.nums[0], y: c.nums[1], r: c.nums[2], start: a.nums[0], end: a.nums[1] });
    return c.next;
  },
  PSarrow(r, pic, i, j) {
    const { nums, ok, next } = r.readNumbers(j, 'PSarrow');
    if (!ok || !exactly(r, 'PSarrow', nums, 4, i, 'x1 y1 x2 y2')) return next;
    if (nums[0] === nums[2] && nums[1] === nums[3]) {
      r.error('\\PSarrow: the two points must differ (the direction of the arrowhead is undefined)', i);
    } else {
      warnJoin(r, pic, 'PSarrow', i);
      r.addItem({ type: 'arrow', points: [nums[0], nums[1], nums[2], nums[3]] });
    }
    return next;
  },
  PS(r, _pic, _i, j) {
    const g = r.readGroup(j, 'PS', 'PostScript');
    if (typeof g === 'number') return g;
    if (plainText(r, 'PS', g.start, g.end)) r.addItem({ type: 'ps', code: r.src.slice(g.start, g.end) });
    return g.next;
  },
  llcoords(r, pic, i, j) {
    const { nums, ok, next } = r.readNumbers(j, 'llcoords', 'point');
    if (!ok || !exactly(r, 'llcoords', nums, 2, i, 'x y')) return next;
    pic.origin = [nums[0], nums[1]];
    // the figure's own coordinates are those of the first \llcoords, if it precedes every item
    if (pic.figure.items.length === 0 && !pic.originSet) {
      pic.figure.origin = [nums[0], nums[1]];
      pic.originSet = true;
    }
    return next;
  },
  longpath(r, pic, i, j) {
    const { nums, ok, next } = r.readNumbers(j, 'longpath', 'point');
    if (!ok || !exactly(r, 'longpath', nums, 2, i, 'x y')) return next;
    pic.joinWarned = false;
    r.addItem({ type: 'longpath', x: nums[0], y: nums[1] });
    r.state = { ...r.state, connect: true };
    return next;
  },
  putPSmarks: set({ marks: 'ps' }),
  putTeXmarks: set({ marks: 'tex' }),
  nomarks: set({ marks: 'none' }),
  nodashes(_r, pic, _i, j) {
    pic.dash = null;
    return j;
  },
  subpaths: set({ newpath: false, stroke: false, fill: null }),
  shortpaths: set({ connect: false }),
  normalpaths: set({ newpath: true, stroke: true, fill: null, connect: false }),
  setPSlinewidth: dimenSetter('setPSlinewidth', (r, pic, d) => {
    r.state = { ...r.state, lineWidth: d };
    pic.penWidth = d;
  }),
  setdash: dimenSetter('setdash', (r, pic, d, _raw, at) => {
    // `[d d] 0 setdash` with d = 0 or d < 0 is a PostScript rangecheck: the page would not print
    if (!(d.value > 0))
      r.error(`\\setdash: the dash length must be positive, got ${formatDimen(d)}; the dashes stay as they were`, at);
    else pic.dash = d;
  }),
  setPSarrowheadlength: dimenSetter('setPSarrowheadlength', (r, _pic, d, raw) => {
    // "As a default, the length of the arrow head is equal to 10 times the \PSlinewidth":
    // the writer returns to the default with exactly this, so it reads back as the default
    const isDefault = raw.value === 10 && raw.unit === '\\PSlinewidth';
    r.state = { ...r.state, arrowheadLength: isDefault ? null : d };
  }),
};
