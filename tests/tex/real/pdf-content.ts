/**
 * Reading back what a PDF engine wrote: the content stream of each page, in page order (the
 * objects, also those packed in object streams, the page tree from the trailer's /Root, each
 * page's /Contents; uncompressed streams, or Flate ones), split into operators with their
 * operands, and the curves among them (`m` then `c`), the PDF counterpart of special.ts's `curves`
 * for dvips.
 */
import { inflateSync } from 'node:zlib';
import type { PsCurve } from './special.js';

interface PdfObject {
  dict: string;
  stream?: Buffer;
}

/** The objects of a PDF file by number (streams skipped by their /Length, so binary is safe). */
function objects(pdf: Buffer): Map<number, PdfObject> {
  const text = pdf.toString('latin1');
  const out = new Map<number, PdfObject>();
  const head = /(\d+)\s+\d+\s+obj\b/g;
  for (let m = head.exec(text); m; m = head.exec(text)) {
    const start = m.index + m[0].length;
    const streamAt = text.indexOf('stream', start);
    const endAt = text.indexOf('endobj', start);
    if (endAt < 0) break;
    if (streamAt < 0 || endAt < streamAt) {
      out.set(Number(m[1]), { dict: text.slice(start, endAt) });
      head.lastIndex = endAt;
      continue;
    }
    const dict = text.slice(start, streamAt);
    let data = streamAt + 'stream'.length;
    if (text[data] === '\r') data++;
    if (text[data] === '\n') data++;
    const obj: PdfObject = { dict };
    out.set(Number(m[1]), obj);
    const len = /\/Length\s+(\d+)(\s+\d+\s+R)?/.exec(dict);
    if (!len) throw new Error(`object ${m[1]}: a stream without /Length`);
    if (len[2]) {
      // an indirect length: find endstream instead (our streams are text)
      const end = text.indexOf('endstream', data);
      obj.stream = pdf.subarray(data, end);
      head.lastIndex = end;
    } else {
      obj.stream = pdf.subarray(data, data + Number(len[1]));
      head.lastIndex = data + Number(len[1]);
    }
  }
  // objects packed in object streams (PDF 1.5): "num offset" pairs, then the objects from /First
  for (const o of [...out.values()]) {
    if (!/\/Type\s*\/ObjStm\b/.test(o.dict) || !o.stream) continue;
    const data = (/\/FlateDecode/.test(o.dict) ? inflateSync(o.stream) : o.stream).toString('latin1');
    const count = Number(/\/N\s+(\d+)/.exec(o.dict)![1]),
      first = Number(/\/First\s+(\d+)/.exec(o.dict)![1]);
    const pairs = data.slice(0, first).trim().split(/\s+/).map(Number);
    for (let k = 0; k < count; k++) {
      const end = k + 1 < count ? pairs[2 * k + 3] : data.length - first;
      out.set(pairs[2 * k], { dict: data.slice(first + pairs[2 * k + 1], first + end) });
    }
  }
  return out;
}

const ref = (s: string, key: string): number | null => {
  const m = new RegExp(`/${key}\\s+(\\d+)\\s+\\d+\\s+R`).exec(s);
  return m ? Number(m[1]) : null;
};

/** The decoded content stream of each page, in page order. */
export function pageContents(pdf: Buffer): string[] {
  const objs = objects(pdf);
  const text = pdf.toString('latin1');
  const trailer = text.lastIndexOf('/Root');
  const root = ref(text.slice(trailer - 1), 'Root');
  if (root === null) throw new Error('pageContents: no /Root');
  const pages = ref(objs.get(root)!.dict, 'Pages');
  const out: string[] = [];
  const walk = (n: number) => {
    const o = objs.get(n);
    if (!o) throw new Error(`pageContents: object ${n} missing`);
    if (/\/Type\s*\/Pages\b/.test(o.dict)) {
      const kids = /\/Kids\s*\[([^\]]*)\]/.exec(o.dict)![1];
      for (const k of kids.matchAll(/(\d+)\s+\d+\s+R/g)) walk(Number(k[1]));
      return;
    }
    const c = /\/Contents\s*(\[[^\]]*\]|\d+\s+\d+\s+R)/.exec(o.dict);
    const refs = c ? [...c[1].matchAll(/(\d+)\s+\d+\s+R/g)].map((r) => Number(r[1])) : [];
    out.push(
      refs
        .map((r) => {
          const s = objs.get(r)!;
          const data = /\/FlateDecode/.test(s.dict) ? inflateSync(s.stream!) : s.stream!;
          return data.toString('latin1');
        })
        .join('\n'),
    );
  };
  walk(pages!);
  return out;
}

/** One content-stream operator and its operands (numbers, or the source text of anything else). */
export interface PdfOp {
  op: string;
  args: (number | string)[];
  /** The operands and the operator as written, one space apart. */
  text: string;
}

const NUM = /^[+-]?(\d+\.?\d*|\.\d+)$/;

/**
 * The operators of a content stream. Strings `( )` with their escapes, hex strings, names,
 * arrays and dictionaries are operands; `%` comments are skipped.
 */
export function contentOps(content: string): PdfOp[] {
  const ops: PdfOp[] = [];
  let args: (number | string)[] = [];
  let words: string[] = [];
  let i = 0;
  const n = content.length;
  const isWhite = (c: string) => c === ' ' || c === '\n' || c === '\r' || c === '\t' || c === '\f' || c === '\0';
  const isDelim = (c: string) => '()<>[]{}/%'.includes(c);
  const readString = (): string => {
    const start = i;
    let depth = 0;
    for (; i < n; i++) {
      const c = content[i];
      if (c === '\\') i++;
      else if (c === '(') depth++;
      else if (c === ')' && --depth === 0) {
        i++;
        break;
      }
    }
    return content.slice(start, i);
  };
  while (i < n) {
    const c = content[i];
    if (isWhite(c)) {
      i++;
    } else if (c === '%') {
      while (i < n && content[i] !== '\n' && content[i] !== '\r') i++;
    } else if (c === '(') {
      const str = readString();
      args.push(str);
      words.push(str);
    } else if (c === '[' || c === ']' || c === '{' || c === '}') {
      args.push(c);
      words.push(c);
      i++;
    } else if (c === '<') {
      const end = content.indexOf(content[i + 1] === '<' ? '>>' : '>', i);
      const tok = content.slice(i, end + (content[i + 1] === '<' ? 2 : 1));
      args.push(tok);
      words.push(tok);
      i += tok.length;
    } else {
      const start = i;
      i++;
      while (i < n && !isWhite(content[i]) && !isDelim(content[i])) i++;
      const tok = content.slice(start, i);
      words.push(tok);
      if (NUM.test(tok)) args.push(Number(tok));
      else if (tok[0] === '/' || tok === 'true' || tok === 'false' || tok === 'null') args.push(tok);
      else {
        ops.push({ op: tok, args, text: words.join(' ') });
        args = [];
        words = [];
      }
    }
  }
  return ops;
}

/**
 * The curves among the operators: every `m` (or `l`) followed by at least one `c`, as
 * special.ts reads `moveto ... curveto` from dvips's PostScript.
 */
export function pdfCurves(ops: PdfOp[]): PsCurve[] {
  const out: PsCurve[] = [];
  let cur: PsCurve | null = null;
  let start: [number, number] | null = null;
  for (const { op, args } of ops) {
    const nums = args.filter((a): a is number => typeof a === 'number');
    if ((op === 'm' || op === 'l') && nums.length === 2) {
      start = [nums[0], nums[1]];
      cur = null;
    } else if (op === 'c' && nums.length === 6) {
      if (!cur) {
        if (!start) throw new Error('pdfCurves: c without a current point');
        cur = { start, segs: [] };
        out.push(cur);
      }
      cur.segs.push(...nums);
      start = [nums[4], nums[5]];
    } else {
      cur = null;
      start = null;
    }
  }
  return out;
}
