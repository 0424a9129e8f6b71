/**
 * A reader of source maps (version 3) just big enough to name the functions of a CPU profile
 * of the built site: a generated line and column to the source file and the original name.
 */

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** Where a generated position came from. */
export interface Origin {
  source: string;
  line: number;
  name: string | null;
}

/** One segment: generated column, then source index, source line and name index (-1 for none). */
type Segment = [number, number, number, number];

export class SourceMap {
  private readonly lines: Segment[][] = [];
  private readonly sources: string[];
  private readonly names: string[];

  constructor(map: { sources: string[]; names: string[]; mappings: string }) {
    this.sources = map.sources;
    this.names = map.names;
    let src = 0,
      srcLine = 0,
      name = 0;
    for (const text of map.mappings.split(';')) {
      const line: Segment[] = [];
      let col = 0;
      for (const seg of text.split(',')) {
        if (!seg) continue;
        const v = decode(seg);
        col += v[0];
        if (v.length >= 4) {
          src += v[1];
          srcLine += v[2];
          if (v.length >= 5) name += v[4];
          line.push([col, src, srcLine, v.length >= 5 ? name : -1]);
        }
      }
      this.lines.push(line);
    }
  }

  /** The origin of generated `line`, `column` (both from 0, as CDP gives them), or null. */
  origin(line: number, column: number): Origin | null {
    const segs = this.lines[line];
    if (!segs || segs.length === 0) return null;
    let lo = 0,
      hi = segs.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (segs[mid][0] <= column) lo = mid;
      else hi = mid - 1;
    }
    const s = segs[lo];
    return { source: this.sources[s[1]], line: s[2] + 1, name: s[3] >= 0 ? this.names[s[3]] : null };
  }
}

/** The numbers of one base64 VLQ segment. */
function decode(seg: string): number[] {
  const out: number[] = [];
  let value = 0,
    shift = 0;
  for (const ch of seg) {
    const d = B64.indexOf(ch);
    value += (d & 31) << shift;
    if (d & 32) shift += 5;
    else {
      out.push(value & 1 ? -(value >>> 1) : value >>> 1);
      value = 0;
      shift = 0;
    }
  }
  return out;
}
