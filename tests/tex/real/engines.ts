/**
 * The six ways a user compiles our TeX, as the engine tests run them: tex + dvips (the
 * reference), pdftex, pdflatex, lualatex, latex + dvipdfmx and xelatex. A document holds one
 * page per picture, each page its picture's size (dvips: one size, the largest), the picture's
 * top-left corner at the page's, and PDF streams uncompressed so the tests can read them back.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { dvipdfmx, dvips, runTex, type AnyEngine, type TexResult } from './tex-run.js';

export type Pipeline = 'tex+dvips' | 'pdftex' | 'pdflatex' | 'lualatex' | 'latex+dvipdfmx' | 'xelatex';
export const PIPELINES: readonly Pipeline[] = [
  'tex+dvips',
  'pdftex',
  'pdflatex',
  'lualatex',
  'latex+dvipdfmx',
  'xelatex',
];

interface Spec {
  engine: AnyEngine;
  latex: boolean;
  /** What reads the DVI file, for the DVI engines. */
  dvi?: 'dvips' | 'dvipdfmx';
  /** How a page gets its size, and how streams stay uncompressed. */
  kind: 'dvips' | 'pdftex' | 'luatex' | 'dvipdfmx';
}

const SPECS: Record<Pipeline, Spec> = {
  'tex+dvips': { engine: 'tex', latex: false, dvi: 'dvips', kind: 'dvips' },
  pdftex: { engine: 'pdftex', latex: false, kind: 'pdftex' },
  pdflatex: { engine: 'pdflatex', latex: true, kind: 'pdftex' },
  lualatex: { engine: 'lualatex', latex: true, kind: 'luatex' },
  'latex+dvipdfmx': { engine: 'latex', latex: true, dvi: 'dvipdfmx', kind: 'dvipdfmx' },
  xelatex: { engine: 'xelatex', latex: true, kind: 'dvipdfmx' },
};

/** The TeX program and whether it reads LaTeX. */
export function pipelineEngine(p: Pipeline): { engine: AnyEngine; latex: boolean } {
  return { engine: SPECS[p].engine, latex: SPECS[p].latex };
}

/** One page: TeX for the page's body and the page's size in bp. */
export interface Page {
  body: string;
  w: number;
  h: number;
}

const bp = (x: number) => `${x.toFixed(4)}bp`;

function pageSize(kind: Spec['kind'], w: number, h: number): string {
  if (kind === 'pdftex') return `\\pdfpagewidth=${bp(w)} \\pdfpageheight=${bp(h)}`;
  if (kind === 'luatex') return `\\pagewidth=${bp(w)} \\pageheight=${bp(h)}`;
  if (kind === 'dvipdfmx') return `\\special{pdf:pagesize width ${bp(w)} height ${bp(h)}}`;
  return '';
}

function uncompressed(kind: Spec['kind']): string {
  if (kind === 'pdftex') return '\\pdfcompresslevel=0 \\pdfobjcompresslevel=0';
  if (kind === 'luatex') return '\\pdfvariable compresslevel=0 \\pdfvariable objcompresslevel=0';
  return '';
}

/**
 * A document for the pipeline: the pages in order. `preamble` goes after the package is loaded;
 * in LaTeX the text fonts are Computer Modern in OT1 for every engine (xelatex and lualatex would
 * take Latin Modern in TU), so that the labels are the same glyphs as under plain TeX.
 */
export function pagesDocument(p: Pipeline, pages: Page[], preamble = ''): string {
  const { latex, kind } = SPECS[p];
  const W = Math.max(...pages.map((g) => g.w)),
    H = Math.max(...pages.map((g) => g.h));
  const first =
    kind === 'dvips'
      ? `\\special{papersize=${bp(W)},${bp(H)}}`
      : kind === 'dvipdfmx'
        ? '\\special{dvipdfmx:config z 0}\\special{dvipdfmx:config V 4}'
        : '';
  const body = pages.map((g, i) =>
    [i === 0 ? first : '', pageSize(kind, g.w, g.h), g.body, latex ? '\\newpage' : '\\vfill\\eject'].join('\n'),
  );
  const layout = `\\hoffset=-1in \\voffset=-1in \\parindent=0pt \\parskip=0pt \\maxdepth=0pt`;
  if (!latex) {
    return [
      '\\input pspictures.sty',
      uncompressed(kind),
      preamble,
      // no overfull rule (LaTeX's default): a \\TX label without \\hss is an overfull box
      `${layout} \\nopagenumbers \\overfullrule=0pt \\topskip=0pt \\hsize=${bp(W)} \\vsize=${bp(H + 10)}`,
      ...body,
      '\\bye',
      '',
    ].join('\n');
  }
  return [
    '\\documentclass{article}',
    '\\usepackage[OT1]{fontenc}\\renewcommand\\rmdefault{cmr}\\renewcommand\\sfdefault{cmss}',
    `\\usepackage${p === 'latex+dvipdfmx' ? '[dvipdfmx]' : ''}{pspictures}`,
    uncompressed(kind),
    preamble,
    `${layout} \\oddsidemargin=0pt \\evensidemargin=0pt \\topmargin=0pt \\headheight=0pt \\headsep=0pt`,
    `\\footskip=0pt \\textwidth=${bp(W)} \\textheight=${bp(H + 10)} \\pagestyle{empty}`,
    '\\begin{document}\\topskip=0pt',
    ...body,
    '\\end{document}',
    '',
  ].join('\n');
}

export interface Compiled extends TexResult {
  pipeline: Pipeline;
  /** The file to render: name.ps (dvips) or name.pdf. */
  file: string;
  /** dvips: the PostScript; else undefined. */
  ps?: string;
  /** The PDF engines: the PDF file. */
  pdf?: Buffer;
}

/** Compiles `source` in `dir` with the pipeline (TeX, then dvips or dvipdfmx for DVI). */
export async function compile(p: Pipeline, dir: string, name: string, source: string): Promise<Compiled> {
  const { engine, dvi } = SPECS[p];
  const r = await runTex(engine, dir, name, source);
  if (!r.ok) throw new Error(`${p} failed:\n${r.errors}`);
  if (dvi === 'dvips') {
    const ps = await dvips(dir, name);
    return { ...r, pipeline: p, file: `${name}.ps`, ps };
  }
  if (dvi === 'dvipdfmx') await dvipdfmx(dir, name);
  return { ...r, pipeline: p, file: `${name}.pdf`, pdf: readFileSync(join(dir, `${name}.pdf`)) };
}

/**
 * Runs `jobs` at most `limit` at a time (the machine has 2 cores; a TeX run is one process).
 * Results are in the order of the jobs.
 */
export async function limited<T>(limit: number, jobs: (() => Promise<T>)[]): Promise<T[]> {
  const out: T[] = new Array(jobs.length);
  let next = 0;
  const worker = async () => {
    while (next < jobs.length) {
      const k = next++;
      out[k] = await jobs[k]();
    }
  };
  await Promise.all(Array.from({ length: Math.min(limit, jobs.length) }, worker));
  return out;
}
