/**
 * The limits on a figure that comes from someone else: a share link, a pasted or dropped TeX
 * file, an autosave. The library itself takes any size (the solver indexes 350 million points);
 * these bound what the editor opens, so a figure crafted to be huge (a link of 92 KB can hold a
 * million points, one of 272 KB can inflate to 200 MiB) is answered with a message naming the
 * limit instead of freezing or killing the page.
 */

/** The limits, in one place (the README quotes them). */
export const FIGURE_LIMITS = {
  /** Bytes of a share link's figure once unpacked (its JSON), checked while it is inflated. */
  decodedBytes: 32 * 1024 * 1024,
  /** Characters of TeX source pasted or dropped (a file is checked by its size before it is read). */
  sourceChars: 32 * 1024 * 1024,
  /**
   * Points in all items together (a point is an x y pair; a directed spline's guides count).
   * TeX itself runs out of main memory (5,000,000 words in TeX Live) at some 20,000 to 50,000
   * points in one picture, and the editor stays interactive well past that.
   */
  points: 200_000,
  /** Items of the figure. */
  items: 10_000,
} as const;

/** How big a would-be figure is: its items and its points (with guides). */
export interface FigureSize {
  items: number;
  points: number;
}

/**
 * The size of a would-be Figure, counted on untrusted data before it is validated (anything
 * that is not an array of items or a point list counts as nothing).
 *
 * @example figureSize({ items: [{ points: [0, 0, 1, 1] }] })  // { items: 1, points: 2 }
 */
export function figureSize(x: unknown): FigureSize {
  const items = (x as { items?: unknown } | null)?.items;
  if (!Array.isArray(items)) return { items: 0, points: 0 };
  let coords = 0;
  for (const it of items) {
    if (typeof it !== 'object' || it === null) continue;
    const { points, guides } = it as { points?: unknown; guides?: unknown };
    if (Array.isArray(points)) coords += points.length;
    if (Array.isArray(guides)) coords += guides.length;
  }
  return { items: items.length, points: Math.ceil(coords / 2) };
}

/** `1,000,000`: a count as the messages print it. */
export function formatCount(n: number): string {
  return String(Math.round(n)).replace(/\B(?=(\d{3})+$)/g, ',');
}

/** `32 MiB`, `272 KB`: a size in bytes as the messages print it. */
export function formatBytes(n: number): string {
  if (n >= 1024 * 1024) return `${Math.round((n / (1024 * 1024)) * 10) / 10} MiB`;
  if (n >= 1024) return `${Math.round(n / 1024)} KB`;
  return `${n} bytes`;
}

/**
 * The message for a figure of `size` past a limit, or null when it is within them. With
 * `partial`, the size is where the reading stopped (the figure holds more).
 */
export function sizeProblem(size: FigureSize, partial = false): string | null {
  const say = (n: number, limit: number, what: string) =>
    `the figure has ${partial ? 'more than ' + formatCount(limit) : formatCount(n)} ${what}; the editor opens at most ${formatCount(limit)}`;
  if (size.items > FIGURE_LIMITS.items) return say(size.items, FIGURE_LIMITS.items, 'items');
  if (size.points > FIGURE_LIMITS.points) return say(size.points, FIGURE_LIMITS.points, 'points');
  return null;
}

/** The message for `n` unpacked bytes past the limit (the count may be where the reading stopped). */
export function decodedSizeProblem(n: number): string | null {
  if (n <= FIGURE_LIMITS.decodedBytes) return null;
  return `the figure is larger than ${formatBytes(FIGURE_LIMITS.decodedBytes)} once unpacked (the limit of what the editor opens); reading stopped there`;
}
