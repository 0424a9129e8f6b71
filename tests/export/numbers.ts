/**
 * Reading the path numbers back out of each back end's text, to check that PostScript, SVG
 * and TikZ print the same control points (and the Scene's, through formatNumber).
 */
import { formatNumber } from '../../src/figure/number.js';
import { Verb } from '../../src/figure/scene.js';
import type { Scene, ScenePath } from '../../src/figure/scene.js';

const NUM = /-?\d+(?:\.\d+)?/g;

/** Numbers of `moveto`, `lineto`, `curveto` in a PostScript program, in order. */
export function psPathNumbers(ps: string): string[] {
  const out: string[] = [];
  for (const m of ps.matchAll(/(?:^|newpath )((?:-?\d+(?:\.\d+)? )+)(moveto|lineto|curveto)$/gm))
    out.push(...m[1].match(NUM)!);
  return out;
}

/** Numbers of every `d` attribute of an SVG document, in order. */
export function svgPathNumbers(svg: string): string[] {
  const out: string[] = [];
  for (const m of svg.matchAll(/ d="([^"]*)"/g)) out.push(...(m[1].match(NUM) ?? []));
  return out;
}

/** Numbers of the path operations (after the options) of every `\path[...]` in TikZ. */
export function tikzPathNumbers(tikz: string): string[] {
  const out: string[] = [];
  for (const m of tikz.matchAll(/^\\path\[[^\]]*\](.*);$/gm)) out.push(...(m[1].match(NUM) ?? []));
  return out;
}

/** The Scene's path coordinates as every back end must print them (paths without arcs). */
export function scenePathNumbers(scene: Scene, precision = 5): string[] {
  const out: string[] = [];
  for (const e of scene.elements) {
    if (e.type !== 'path') continue;
    if (hasArc(e)) throw new Error('scenePathNumbers: arcs are printed differently by each back end');
    for (const v of e.coords) out.push(formatNumber(v, precision));
  }
  return out;
}

export function hasArc(p: ScenePath): boolean {
  return p.verbs.some((v) => v === Verb.Arc || v === Verb.ArcN);
}
