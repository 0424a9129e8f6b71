/**
 * Comparing two renderings of the same figure pixel by pixel: for each dark pixel of one
 * raster, the distance to the nearest dark pixel of the other, both ways. Rasters are aligned
 * at their top-left corner (where TeX puts the picture); a raster whose picture sits lower (the
 * EPS, whose box is rounded up to whole bp) is given a row shift. Also: an SVG rendered in
 * Chromium to a gray raster of a given size.
 */
import type { Browser } from 'playwright-core';
import type { Gray } from './tex-run.js';

/** Dark: below 0.375 gray (so a 0.5 gray fill, 127 or 128 by renderer, is never dark). */
const DARK = 96;

export interface Comparison {
  /** Dark pixels of a and b. */
  darkA: number;
  darkB: number;
  /** Largest distance (px, capped at `cap`) from a dark pixel of one to the other's, both ways. */
  maxDist: number;
  /** Fraction of dark pixels (of both) farther than 1 px from the other's. */
  beyond1: number;
  /** Fraction of dark pixels (of both) farther than 2 px from the other's. */
  beyond2: number;
  /** A few of the pixels farther than 2 px: [x, y from the top, distance, which: 'a' or 'b']. */
  worst: [number, number, number, string][];
}

/**
 * Pixel distance from each dark pixel of a to the pixels of b darker than `inked` and back
 * (Euclidean, capped); row y of b is row y - shiftB of a. With `inked` lighter than dark (192:
 * a quarter covered), a thin stroke that one renderer leaves half gray where the other makes it
 * dark is not counted as missing, while a glyph moved by a whole pixel still is.
 */
export function compareRasters(a: Gray, b: Gray, shiftB = 0, cap = 6, inked = DARK): Comparison {
  const w = Math.max(a.width, b.width),
    h = Math.max(a.height, b.height);
  const mask = (g: Gray, shift: number, below: number) => {
    const m = new Uint8Array(w * h);
    for (let y = 0; y < g.height; y++) {
      const ys = y - shift;
      if (ys < 0 || ys >= h) continue;
      for (let x = 0; x < g.width; x++) if (g.data[y * g.width + x] < below) m[ys * w + x] = 1;
    }
    return m;
  };
  const ma = mask(a, 0, DARK),
    mb = mask(b, shiftB, DARK);
  const ia = inked === DARK ? ma : mask(a, 0, inked),
    ib = inked === DARK ? mb : mask(b, shiftB, inked);
  const offsets: [number, number, number][] = [];
  for (let dy = -cap; dy <= cap; dy++) {
    for (let dx = -cap; dx <= cap; dx++) {
      const d = Math.hypot(dx, dy);
      if (d <= cap) offsets.push([dx, dy, d]);
    }
  }
  offsets.sort((p, q) => p[2] - q[2]);
  let maxDist = 0,
    far = 0,
    far2 = 0;
  const worst: [number, number, number, string][] = [];
  const oneWay = (from: Uint8Array, to: Uint8Array, which: string) => {
    let n = 0;
    for (let y = 0; y < h; y++) {
      for (let x = 0; x < w; x++) {
        if (!from[y * w + x]) continue;
        n++;
        let best = cap;
        for (const [dx, dy, d] of offsets) {
          const xx = x + dx,
            yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < w && yy < h && to[yy * w + xx]) {
            best = d;
            break;
          }
        }
        if (best > 1) far++;
        if (best > 2) {
          far2++;
          if (worst.length < 8) worst.push([x, y, best, which]);
        }
        if (best > maxDist) maxDist = best;
      }
    }
    return n;
  };
  const darkA = oneWay(ma, ib, 'a');
  const darkB = oneWay(mb, ia, 'b');
  const n = Math.max(1, darkA + darkB);
  return { darkA, darkB, maxDist, beyond1: far / n, beyond2: far2 / n, worst };
}

/**
 * An SVG drawn by Chromium into a `width` x `height` canvas at `pxPerPt` pixels per pt, at its
 * top-left corner, as a gray raster.
 */
export async function renderSvg(
  browser: Browser,
  svg: string,
  wPt: number,
  hPt: number,
  width: number,
  height: number,
  pxPerPt: number,
): Promise<Gray> {
  const page = await browser.newPage();
  try {
    await page.setContent('<!doctype html><body style="margin:0"></body>');
    const b64 = await page.evaluate(
      async ({ svg, wPt, hPt, width, height, pxPerPt }) => {
        const img = new Image();
        img.src = 'data:image/svg+xml;base64,' + btoa(unescape(encodeURIComponent(svg)));
        await img.decode();
        const c = document.createElement('canvas');
        c.width = width;
        c.height = height;
        const ctx = c.getContext('2d')!;
        ctx.fillStyle = '#fff';
        ctx.fillRect(0, 0, width, height);
        const dw = wPt * pxPerPt,
          dh = hPt * pxPerPt;
        ctx.drawImage(img, 0, 0, dw, dh);
        const d = ctx.getImageData(0, 0, width, height).data;
        const g = new Uint8Array(width * height);
        for (let i = 0; i < g.length; i++)
          g[i] = Math.round(0.299 * d[4 * i] + 0.587 * d[4 * i + 1] + 0.114 * d[4 * i + 2]);
        let s = '';
        for (let i = 0; i < g.length; i += 0x8000) s += String.fromCharCode(...g.subarray(i, i + 0x8000));
        return btoa(s);
      },
      { svg, wPt, hPt, width, height, pxPerPt },
    );
    return { width, height, data: new Uint8Array(Buffer.from(b64, 'base64')) };
  } finally {
    await page.close();
  }
}

/** The result of `compareInk`: how many pixels of each rendering break each rule. */
export interface InkComparison {
  /** Pixels below the dark threshold, in a and in b. */
  darkA: number;
  darkB: number;
  /** Dark pixels (below 96) of one with no pixel of the other below 192 within one pixel. */
  dark: number;
  /** Inked pixels (below 240) of one with no pixel of the other below 250 within one pixel. */
  ink: number;
  /** Pixels in flat regions of both (a fill's inside) whose grays differ by more than 24. */
  gray: number;
  /** A few offenders: [x, y from the top, which rule, 'a' or 'b']. */
  worst: [number, number, string, string][];
}

/**
 * Whether two renderings of the same page put the same ink within one pixel, over the top-left
 * `w` x `h` pixels (the page's size, rounded down): every dark pixel of one has, among the other's 3 x 3 pixels around it, one
 * at least a quarter inked; every inked pixel of one has an inked one of the other there; and
 * where both are flat (the inside of a fill) the grays agree. Two renderers antialias a thin
 * stroke differently (one pixel dark, or two gray), which these rules allow and a shifted,
 * missing or wrongly filled shape does not.
 */
export function compareInk(a: Gray | InkRaster, b: Gray | InkRaster, w: number, h: number): InkComparison {
  const A = 'lo' in a ? a : inkRaster(a, w, h),
    B = 'lo' in b ? b : inkRaster(b, w, h);
  if (A.w !== w || A.h !== h || B.w !== w || B.h !== h) throw new Error('compareInk: rasters of another size');
  const W = w + 3; // the padded row
  const out: InkComparison = { darkA: 0, darkB: 0, dark: 0, ink: 0, gray: 0, worst: [] };
  const rule = (x: number, y: number, name: 'dark' | 'ink' | 'gray', which: string) => {
    out[name]++;
    if (out.worst.length < 8) out.worst.push([x, y, name, which]);
  };
  for (let y = 0; y < h - 1; y++) {
    for (let x = 0; x < w - 1; x++) {
      const p = (y + 1) * W + x + 1;
      const va = A.v[p],
        vb = B.v[p];
      if (va < DARK) out.darkA++;
      if (vb < DARK) out.darkB++;
      if (va < DARK && B.lo[p] >= 192) rule(x, y, 'dark', 'a');
      if (vb < DARK && A.lo[p] >= 192) rule(x, y, 'dark', 'b');
      if (va < 240 && B.lo[p] >= 250) rule(x, y, 'ink', 'a');
      if (vb < 240 && A.lo[p] >= 250) rule(x, y, 'ink', 'b');
      // flat: the whole neighbourhood within 6 of the pixel, in both
      const flat = A.hi[p] - va <= 6 && va - A.lo[p] <= 6 && B.hi[p] - vb <= 6 && vb - B.lo[p] <= 6;
      if (flat && Math.abs(va - vb) > 24) rule(x, y, 'gray', 'both');
    }
  }
  return out;
}

/** A raster prepared for `compareInk` (prepare a reference once to compare it with several). */
export interface InkRaster {
  w: number;
  h: number;
  /** The grays, over (w + 3) x (h + 3) pixels with a white border of one. */
  v: Uint8Array;
  /** The least and the greatest gray of each pixel's 3 x 3 neighbourhood. */
  lo: Uint8Array;
  hi: Uint8Array;
}

/**
 * The top-left (w + 1) x (h + 1) pixels of a raster, white beyond its edge, with the extremes of
 * each 3 x 3 neighbourhood (a row pass, then a column pass). Neighbours may lie one pixel beyond
 * the compared w x h: the page's edge cuts them in one rendering and not in the other.
 */
export function inkRaster(g: Gray, w: number, h: number): InkRaster {
  const W = w + 3,
    H = h + 3;
  const v = new Uint8Array(W * H).fill(255);
  for (let y = 0; y < Math.min(h + 1, g.height); y++) {
    const row = g.data.subarray(y * g.width, y * g.width + Math.min(w + 1, g.width));
    v.set(row, (y + 1) * W + 1);
  }
  const rlo = new Uint8Array(W * H).fill(255),
    rhi = new Uint8Array(W * H).fill(255);
  for (let y = 0; y < H; y++) {
    for (let x = 1; x < W - 1; x++) {
      const p = y * W + x;
      const l = v[p - 1],
        c = v[p],
        r = v[p + 1];
      rlo[p] = l < c ? (l < r ? l : r) : c < r ? c : r;
      rhi[p] = l > c ? (l > r ? l : r) : c > r ? c : r;
    }
  }
  const lo = new Uint8Array(W * H).fill(255),
    hi = new Uint8Array(W * H).fill(255);
  for (let y = 1; y < H - 1; y++) {
    for (let x = 0; x < W; x++) {
      const p = y * W + x;
      const u = rlo[p - W],
        c = rlo[p],
        d = rlo[p + W];
      lo[p] = u < c ? (u < d ? u : d) : c < d ? c : d;
      const U = rhi[p - W],
        C = rhi[p],
        D = rhi[p + W];
      hi[p] = U > C ? (U > D ? U : D) : C > D ? C : D;
    }
  }
  return { w, h, v, lo, hi };
}
