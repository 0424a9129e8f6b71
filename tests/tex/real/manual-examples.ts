/**
 * The manual's examples as TeX, hand-written the way spec/NOTES.md reads the garbled passages,
 * for the real TeX tests. Each is one picture in a group; `size` is the picture in bp.
 */

const CM = 72 / 2.54;
const sine = Array.from({ length: 10 }, (_, k) => {
  const t = (k * 2 * Math.PI) / 9;
  return `${t.toFixed(4)} ${Math.sin(t).toFixed(4)}`;
});
const cosine = Array.from({ length: 10 }, (_, k) => {
  const t = (k * 2 * Math.PI) / 9;
  return `${t.toFixed(4)} ${Math.cos(t).toFixed(4)}`;
});

export interface TexExample {
  name: string;
  tex: string;
  w: number;
  h: number;
}

/** The manual's worked example ("A dirty trick") and what the manual printed for it. */
export const WORKED = {
  tex: '\\spline{0 1 3 2 4 5 8 2 10 0} \\spline{10 3 8 2 3 2 0 3}',
  printed: [
    '0.0 1.0 moveto',
    '1.26195 1.006 2.52391 1.012 3.0 2.0 curveto',
    '3.47609 2.988 3.16669 4.95839 4.0 5.0 curveto',
    '4.83331 5.04161 6.80963 3.15477 8.0 2.0 curveto',
    '9.19037 0.84523 9.59546 0.42259 10.0 0.0 curveto',
    'stroke newpath 10.0 3.0 moveto',
    '9.64455 2.60002 9.28911 2.20006 8.0 2.0 curveto',
    '6.71089 1.79994 4.48886 1.8 3.0 2.0 curveto',
    '1.51114 2.2 0.75554 2.6001 0.0 3.0 curveto',
  ].join(' '),
};

export const MANUAL_EXAMPLES: TexExample[] = [
  {
    name: 'closed splines',
    w: 6 * CM,
    h: 2 * CM,
    tex: `{\\PSunit=1truecm \\PSpicture{6\\PSunit}{2\\PSunit}
\\putPSmarks
\\llcoords{-1 -1}
\\cspline{
1 0
0 1
-1 0
0 -1}
\\llcoords{-4 -1}
\\putTeXmarks
\\cspline{
1 0
0.5 0.8660
-0.5 0.8660
-1 0
-0.5 -0.8660
0.5 -0.8660}
\\endPSpicture}`,
  },
  {
    name: 'sine',
    w: 7.2 * CM,
    h: 2.4 * CM,
    tex: `{\\PSunit=1truecm
\\PSpicture{7.2\\PSunit}{2.4\\PSunit}
\\llcoords{0 -1.2}
\\PSarrow{0 0 7 0}
\\PSarrow{0 -1 0 1}
\\putPSmarks
\\spline{
${sine.join('\n')}}
\\TX{$x$\\hss}{0 1}
\\TX{$t$\\hss}{7 0}
\\TX{$x=\\sin t$\\hss}{3.5 0.9}
\\endPSpicture}`,
  },
  {
    name: 'cosine, natural and directed',
    w: 7.2 * CM,
    h: 2.4 * CM,
    tex: `{\\PSunit=1truecm
\\PSpicture{7.2\\PSunit}{2.4\\PSunit}
\\llcoords{0 -1.2}
\\putPSmarks
\\spline{
${cosine.join('\n')}}
\\nomarks\\setdash{2pt}
\\dspline{-1 1
${cosine.slice(0, 4).join('\n')}
${cosine.slice(-1).join('\n')}
7.2832 1}
\\endPSpicture}`,
  },
  {
    name: 'square',
    w: (4.5 * 5 * 72) / 25.4,
    h: (4 * 5 * 72) / 25.4,
    tex: `{\\PSunit=5mm
\\PSpicture{4.5\\PSunit}{4\\PSunit}
   \\setPSlinewidth{2mm}
   \\PScline{0 0 4 0 4.5 4 0.5 4}
   \\TX{\\hss \\sl Square\\hss}{2.25 2}
\\endPSpicture}`,
  },
  {
    name: 'dirty trick',
    w: (10 * CM) / 2,
    h: (5 * CM) / 2,
    tex: `{\\PSunit=0.5cm \\PSpicture{10\\PSunit}{5\\PSunit}
\\PS{newpath 3.0 2.0 moveto
3.47609 2.988 3.16669 4.95839 4.0 5.0 curveto
4.83331 5.04161 6.80963 3.15477 8.0 2.0 curveto
6.71089 1.79994 4.48886 1.8 3.0 2.0 curveto
gsave 0.8 setgray fill grestore}
${WORKED.tex}
\\endPSpicture}`,
  },
  {
    name: 'white cover, lines and arcs',
    w: (8 * 8 * 72) / 72.27,
    h: (3 * 8 * 72) / 72.27,
    tex: `{\\PSunit=8pt \\PSpicture{8\\PSunit}{3\\PSunit}\\llcoords{0 -1.5}
\\PSline{1 0 0 1 0 0 1 1}\\PSarc{-60 60}{2 0 1}\\PSarc{0 360}{3.5 0 0.5}
\\setPSlinewidth{2pt}\\PSline{4.5 -1 7.5 1}
\\def\\stroke{\\PS{gsave 1 setgray fill grestore}}
\\PScircle{6 0 1}\\PScline{6 0 7 0 7 1 6 1}\\normalpaths
\\PSmark{2 0}\\TeXmark{3.5 0.5}
\\endPSpicture}`,
  },
];
