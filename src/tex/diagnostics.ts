/** Diagnostics of the reader, with their position in the source. */

/** A problem found while reading TeX: 1-based line and column, 0-based UTF-16 offset. */
export interface Diagnostic {
  severity: 'error' | 'warning';
  message: string;
  line: number;
  column: number;
  offset: number;
  /** For a problem inside a macro's expansion: the macro, and where in its definition it arose. */
  expansion?: { macro: string; line: number; column: number };
}

/** The most diagnostics one parse reports; a last warning says when more were dropped. */
export const MAX_DIAGNOSTICS = 1000;

/**
 * Collects diagnostics; line and column are computed from a table of line starts built on the
 * first diagnostic only (a clean parse never pays for it).
 * @internal
 */
export class DiagnosticSink {
  readonly list: Diagnostic[] = [];
  private lineStarts: Int32Array | null = null;
  private dropped = 0;

  constructor(private readonly src: string) {}

  /** Whether the list is full: what is added now is only counted. */
  get full(): boolean {
    return this.list.length >= MAX_DIAGNOSTICS;
  }

  add(severity: Diagnostic['severity'], message: string, offset: number, expansion?: Diagnostic['expansion']): void {
    if (this.full) {
      this.dropped++;
      return;
    }
    const { line, column } = this.position(offset);
    const d: Diagnostic = { severity, message, line, column, offset };
    if (expansion) d.expansion = expansion;
    this.list.push(d);
  }

  /** Ends the collection: reports how many diagnostics were left out. */
  finish(): Diagnostic[] {
    if (this.dropped > 0) {
      const offset = this.src.length;
      const { line, column } = this.position(offset);
      this.list.push({
        severity: 'warning',
        message: `${this.dropped} more diagnostic${this.dropped > 1 ? 's' : ''} not reported (at most ${MAX_DIAGNOSTICS})`,
        line,
        column,
        offset,
      });
      this.dropped = 0;
    }
    return this.list;
  }

  /** The 1-based line and column of an offset. */
  position(offset: number): { line: number; column: number } {
    if (!this.lineStarts) this.lineStarts = lineStarts(this.src);
    const starts = this.lineStarts;
    let lo = 0;
    let hi = starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid] <= offset) lo = mid;
      else hi = mid - 1;
    }
    // a byte-order mark opening the source is not a character of its first line
    const bom = lo === 0 && offset > 0 && this.src.charCodeAt(0) === 0xfeff ? 1 : 0;
    return { line: lo + 1, column: offset - starts[lo] + 1 - bom };
  }
}

function lineStarts(src: string): Int32Array {
  let count = 1;
  for (let i = src.indexOf('\n'); i >= 0; i = src.indexOf('\n', i + 1)) count++;
  const starts = new Int32Array(count);
  let k = 1;
  for (let i = src.indexOf('\n'); i >= 0; i = src.indexOf('\n', i + 1)) starts[k++] = i + 1;
  return starts;
}
