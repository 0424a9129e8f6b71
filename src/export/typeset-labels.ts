/**
 * Exact labels: the Scene's labels typeset by real TeX (`latex`, one page per label, each label
 * in the box the package sets it in), turned into glyph outlines by `dvisvgm --no-fonts`, for
 * `toSVG(scene, { labels })` to place. Runs programs, so it is asynchronous and Node only (the
 * Node modules are loaded when it is called; the rest of the back ends stay pure).
 */
import type { LabelLayout } from '../figure/label-layout/layout.js';
import { labelKey } from '../figure/label-layout/geometry.js';
import type { Scene, SceneLabel } from '../figure/scene.js';

/** One label as TeX set it: its box (pt) and its glyphs and rules in bp, y down from its reference point. */
export interface TypesetLabel extends LabelLayout {
  uses: { id: string; x: number; y: number }[];
  rects: { x: number; y: number; width: number; height: number }[];
}

/** What `typesetLabels` gives: each label by `labelKey`, and the glyph outlines they use (SVG path data, bp). */
export interface TypesetLabels {
  labels: Map<string, TypesetLabel>;
  glyphs: Map<string, string>;
}

/** Options of `typesetLabels`: the LaTeX preamble and the programs to run. */
export interface TypesetOptions {
  /** The LaTeX preamble, default `\documentclass{article}`; add packages the labels need. */
  preamble?: string;
  /** The programs, default `latex` and `dvisvgm` on the PATH. */
  latex?: string;
  dvisvgm?: string;
}

/** Why TeX could not set the labels: a program missing, or TeX's error and the label it stopped at. */
export class TypesetError extends Error {
  override name = 'TypesetError';
}

/**
 * Typesets the Scene's labels with TeX; rejects (TypesetError) with a message naming the missing program, or
 * TeX's first error and the label it came from.
 *
 * @example toSVG(scene, { labels: await typesetLabels(scene) })
 */
export async function typesetLabels(scene: Scene, options: TypesetOptions = {}): Promise<TypesetLabels> {
  const { preamble = '\\documentclass{article}', latex = 'latex', dvisvgm = 'dvisvgm' } = options;
  const keys = [...new Set(scene.elements.filter((e): e is SceneLabel => e.type === 'label').map(labelKey))];
  const result: TypesetLabels = { labels: new Map(), glyphs: new Map() };
  if (keys.length === 0) return result;
  const { execFile } = await import('node:child_process');
  const fs = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const { join } = await import('node:path');
  const run = (cmd: string, args: string[], cwd: string) =>
    new Promise<{ code: number | string; out: string }>((res) =>
      execFile(cmd, args, { cwd, timeout: 120_000, maxBuffer: 64 << 20 }, (err, stdout, stderr) =>
        res({ code: err ? ((err as NodeJS.ErrnoException).code ?? 1) : 0, out: String(stdout) + String(stderr) }),
      ),
    );
  const dir = fs.mkdtempSync(join(tmpdir(), 'pspictures-labels-'));
  try {
    const body = keys.map((k, i) => {
      const box = k[0] === '0' ? '\\hbox to0pt' : '\\hbox';
      return `\\setbox0=${box}{${k.slice(1)}}\\typeout{PSLABEL ${i} \\the\\wd0,\\the\\ht0,\\the\\dp0}\\shipout\\hbox{\\box0}\n`;
    });
    fs.writeFileSync(
      join(dir, 'labels.tex'),
      `${preamble}\n\\pagestyle{empty}\\begin{document}\n${body.join('')}\\end{document}\n`,
    );
    const t = await run(latex, ['-interaction=nonstopmode', '-halt-on-error', 'labels.tex'], dir);
    if (t.code === 'ENOENT') throw new TypesetError(missing(latex));
    const log = fs.existsSync(join(dir, 'labels.log')) ? fs.readFileSync(join(dir, 'labels.log'), 'latin1') : t.out;
    if (t.code !== 0) {
      const done = [...log.matchAll(/^PSLABEL (\d+)/gm)].length;
      const error = /^! .*$/m.exec(log)?.[0] ?? t.out.slice(-500);
      throw new TypesetError(`typesetLabels: TeX stopped at label ${JSON.stringify(keys[done]?.slice(1))}: ${error}`);
    }
    const d = await run(dvisvgm, ['--no-fonts', '--page=1-', '--bbox=none', '-o', 'label-%p.svg', 'labels.dvi'], dir);
    if (d.code === 'ENOENT') throw new TypesetError(missing(dvisvgm));
    if (d.code !== 0) throw new TypesetError(`typesetLabels: dvisvgm failed: ${d.out.slice(-500)}`);
    const bp = 72 / 72.27;
    // dvisvgm pads the page numbers of the file names to the width of the last one
    const pages = new Map<number, string>();
    for (const file of fs.readdirSync(dir)) {
      const n = /^label-(\d+)\.svg$/.exec(file);
      if (n) pages.set(Number(n[1]), file);
    }
    for (const m of log.matchAll(/^PSLABEL (\d+) ([-\d.]+)pt,([-\d.]+)pt,([-\d.]+)pt/gm)) {
      const i = Number(m[1]);
      const [width, height, depth] = [m[2], m[3], m[4]].map(Number);
      const svg = fs.readFileSync(join(dir, pages.get(i + 1) ?? `label-${i + 1}.svg`), 'utf8');
      const label: TypesetLabel = { width, height, depth, glyphs: [], rules: [], warnings: [], uses: [], rects: [] };
      // dvisvgm puts the box's top-left corner at (0, 0); the reference point is height below it
      const top = height * bp;
      for (const p of svg.matchAll(/<path id='([^']+)' d='([^']*)'\/>/g)) result.glyphs.set(p[1], p[2]);
      for (const u of svg.matchAll(/<use x='([-\d.e]+)' y='([-\d.e]+)' xlink:href='#([^']+)'\/>/g))
        label.uses.push({ id: u[3], x: Number(u[1]), y: Number(u[2]) - top });
      for (const r of svg.matchAll(/<rect x='([-\d.e]+)' y='([-\d.e]+)' height='([-\d.e]+)' width='([-\d.e]+)'\/>/g))
        label.rects.push({ x: Number(r[1]), y: Number(r[2]) - top, width: Number(r[4]), height: Number(r[3]) });
      result.labels.set(keys[i], label);
    }
    if (result.labels.size !== keys.length)
      throw new TypesetError(`typesetLabels: TeX set ${result.labels.size} of ${keys.length} labels`);
    return result;
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

function missing(program: string): string {
  return `typesetLabels: ${program} was not found: labels typeset by TeX need TeX Live's latex and dvisvgm (Debian: apt-get install texlive-latex-base dvisvgm)`;
}
