/**
 * The picture commands of the manual ("The Macros"), each reading its arguments with the
 * package's own checks and adding an item or changing the state.
 */
import type { LabelItem } from '../figure/types.js';
import { formatDimen } from '../figure/dimen.js';
import type { BareItem, CommandContext, DimenArg, Handler, Picture, Pos, ReaderState } from './reader-state.js';

/**
 * A curve that starts with the package's `lineto` after `\longpath` (a spline, a line, an
 * arrow's shaft) while `\newpath` still means `newpath`: the newpath discards the subpath, and
 * dvips's PostScript stops with nocurrentpoint. We draw the curve on its own, and say so once.
 */
function warnJoin(r: CommandContext, pic: Picture, cmd: string, i: Pos): void {
  if (!r.state.connect || !r.state.newpath || pic.joinWarned) return;
  pic.joinWarned = true;
  r.warn(
    `\\${cmd} after \\longpath starts with \\newpath, which discards the path \\longpath began: in TeX its lineto has no current point (a PostScript error); put \\subpaths or \\let\\newpath=\\relax before \\longpath`,
    i,
  );
}

function pointList(kind: 'spline' | 'cspline' | 'dspline'): Handler {
  return (r, pic, i) => {
    const { nums, ok } = r.numbers(kind);
    if (!ok) return;
    const min = kind === 'dspline' ? 4 : 3;
    if (!countOk(r, kind, nums, min, i)) return;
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
  };
}

function countOk(r: CommandContext, cmd: string, nums: number[], minPoints: number, at: Pos): boolean {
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

function exactly(r: CommandContext, cmd: string, nums: number[], count: number, at: Pos, what: string): boolean {
  if (nums.length !== count) {
    r.error(`\\${cmd} needs ${count} numbers (${what}), got ${nums.length}`, at);
    return false;
  }
  return true;
}

function polyline(closed: boolean): Handler {
  const cmd = closed ? 'PScline' : 'PSline';
  return (r, pic, i) => {
    const { nums, ok } = r.numbers(cmd);
    if (ok && countOk(r, cmd, nums, 2, i)) {
      warnJoin(r, pic, cmd, i);
      r.addItem({ type: 'polyline', closed, points: nums });
    }
  };
}

function marks(mark: 'ps' | 'tex'): Handler {
  const cmd = mark === 'ps' ? 'PSmark' : 'TeXmark';
  return (r, _pic, i) => {
    const { nums, ok } = r.numbers(cmd);
    if (ok && countOk(r, cmd, nums, 1, i)) r.addItem({ type: 'marks', mark, points: nums });
  };
}

/** `\LTX{text}{x y}` and the like; `\rotateRTX{angle}{text}{x y}`. */
function label(align: LabelItem['align'], cmd: string): Handler {
  return (r, _pic, i) => {
    const a = align === 'rotate' ? r.numbers(cmd, 'angle') : null;
    if (a && !a.ok) return;
    const text = r.text(cmd, 'TeX material');
    if (text === null) return;
    const p = r.numbers(cmd, 'point');
    if (a && !exactly(r, cmd, a.nums, 1, i, 'an angle')) return;
    if (!p.ok || !exactly(r, cmd, p.nums, 2, i, 'x y')) return;
    const item: BareItem = { type: 'label', align, text, x: p.nums[0], y: p.nums[1] };
    if (a) item.angle = a.nums[0];
    r.addItem(item);
  };
}

function dimenSetter(cmd: string, apply: (r: CommandContext, pic: Picture, d: DimenArg, at: Pos) => void): Handler {
  return (r, pic, i) => {
    const d = r.dimen(cmd, 'dimen');
    if (d) apply(r, pic, d, i);
  };
}

function set(patch: Partial<ReaderState>): Handler {
  return (r) => r.setState(patch);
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
  PScircle(r, _pic, i) {
    const { nums, ok } = r.numbers('PScircle');
    if (!ok || !exactly(r, 'PScircle', nums, 3, i, 'x y radius')) return;
    if (nums[2] < 0) r.error(`\\PScircle: the radius must not be negative, got ${nums[2]}`, i);
    else r.addItem({ type: 'circle', x: nums[0], y: nums[1], r: nums[2] });
  },
  PSarc(r, _pic, i) {
    const a = r.numbers('PSarc', 'angles');
    if (!a.ok) return;
    const c = r.numbers('PSarc', 'circle');
    if (!c.ok) return;
    if (!exactly(r, 'PSarc', a.nums, 2, i, 'angle1 angle2') || !exactly(r, 'PSarc', c.nums, 3, i, 'x y radius')) return;
    if (c.nums[2] < 0) r.error(`\\PSarc: the radius must not be negative, got ${c.nums[2]}`, i);
    else r.addItem({ type: 'arc', x: c.nums[0], y: c.nums[1], r: c.nums[2], start: a.nums[0], end: a.nums[1] });
  },
  PSarrow(r, pic, i) {
    const { nums, ok } = r.numbers('PSarrow');
    if (!ok || !exactly(r, 'PSarrow', nums, 4, i, 'x1 y1 x2 y2')) return;
    if (nums[0] === nums[2] && nums[1] === nums[3]) {
      r.error('\\PSarrow: the two points must differ (the direction of the arrowhead is undefined)', i);
    } else {
      warnJoin(r, pic, 'PSarrow', i);
      r.addItem({ type: 'arrow', points: [nums[0], nums[1], nums[2], nums[3]] });
    }
  },
  PS(r) {
    const code = r.text('PS', 'PostScript');
    if (code !== null) r.addItem({ type: 'ps', code });
  },
  llcoords(r, pic, i) {
    const { nums, ok } = r.numbers('llcoords', 'point');
    if (!ok || !exactly(r, 'llcoords', nums, 2, i, 'x y')) return;
    pic.origin = [nums[0], nums[1]];
    // the figure's own coordinates are those of the first \llcoords, if it precedes every item
    if (pic.figure.items.length === 0 && !pic.originSet) {
      pic.figure.origin = [nums[0], nums[1]];
      pic.originSet = true;
    }
  },
  longpath(r, pic, i) {
    const { nums, ok } = r.numbers('longpath', 'point');
    if (!ok || !exactly(r, 'longpath', nums, 2, i, 'x y')) return;
    pic.joinWarned = false;
    r.addItem({ type: 'longpath', x: nums[0], y: nums[1] });
    r.setState({ connect: true });
  },
  putPSmarks: set({ marks: 'ps' }),
  putTeXmarks: set({ marks: 'tex' }),
  nomarks: set({ marks: 'none' }),
  nodashes(_r, pic) {
    pic.dash = null;
  },
  subpaths: set({ newpath: false, stroke: false, fill: null }),
  shortpaths: set({ connect: false }),
  normalpaths: set({ newpath: true, stroke: true, fill: null, connect: false }),
  setPSlinewidth: dimenSetter('setPSlinewidth', (r, pic, { dimen }) => {
    r.setState({ lineWidth: dimen });
    pic.penWidth = dimen;
  }),
  setdash: dimenSetter('setdash', (r, pic, { dimen }, at) => {
    // `[d d] 0 setdash` with d = 0 or d < 0 is a PostScript rangecheck: the page would not print
    if (!(dimen.value > 0))
      r.error(
        `\\setdash: the dash length must be positive, got ${formatDimen(dimen)}; the dashes stay as they were`,
        at,
      );
    else pic.dash = dimen;
  }),
  setPSarrowheadlength: dimenSetter('setPSarrowheadlength', (r, _pic, { dimen, raw }) => {
    // "As a default, the length of the arrow head is equal to 10 times the \PSlinewidth":
    // the writer returns to the default with exactly this, so it reads back as the default
    const isDefault = raw !== null && raw.value === 10 && raw.unit === '\\PSlinewidth';
    r.setState({ arrowheadLength: isDefault ? null : dimen });
  }),
};
