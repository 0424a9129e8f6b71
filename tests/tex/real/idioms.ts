/**
 * Pictures that use the manual's path idioms and every drawing command, hand-written, for the
 * engine tests: each must draw the same ink under every back end. Each is one picture in a group;
 * `w`, `h` are its size in bp. (The manual's own examples are in manual-examples.ts.)
 */
import type { TexExample } from './manual-examples.js';

const CM = 72 / 2.54;

export const IDIOMS: TexExample[] = [
  {
    name: 'gray fill, then stroke',
    w: 6 * CM,
    h: 3 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{6\\PSunit}{3\\PSunit}
\\def\\stroke{\\PS{gsave 0.8 setgray fill grestore stroke}}
\\cspline{1 1.5 2 2.5 3 1.5 2 0.5}\\PScircle{4.5 1.5 1}\\PScline{0.2 0.2 1 0.2 0.6 1}
\\spline{3.2 0.2 4 2.8 5.8 0.2}
\\normalpaths\\PSline{0 2.8 6 2.8}
\\endPSpicture}`,
  },
  {
    name: 'white cover',
    w: 6 * CM,
    h: 3 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{6\\PSunit}{3\\PSunit}
\\setPSlinewidth{3pt}\\PSline{0 0 6 3}\\PSline{0 3 6 0}\\setPSlinewidth{0.5pt}
\\def\\stroke{\\PS{gsave 1 setgray fill grestore}}
\\PScircle{3 1.5 1}\\PScline{0 0 1 0 1 2 0 2}\\normalpaths
\\PScircle{3 1.5 0.5}
\\endPSpicture}`,
  },
  {
    name: 'subpaths and long paths, even-odd fill',
    w: 4 * CM,
    h: 3 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{4\\PSunit}{3\\PSunit}
\\subpaths\\PS{newpath}\\longpath{0.5 0.5}\\PSline{1 0.5 3.5 0.5}
\\spline{3.5 1 2 2.5 0.5 1}\\PScline{1 2 2 2 2 3}\\shortpaths\\PScline{1.5 1 2.5 1 2 1.8}
\\PScircle{3 2.3 0.4}
\\PS{gsave 0.5 setgray eofill grestore stroke}\\normalpaths\\PSline{0 0 1 1}
\\endPSpicture}`,
  },
  {
    name: 'curves combined by \\let\\newpath=\\relax',
    w: 5 * CM,
    h: 3 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{5\\PSunit}{3\\PSunit}
\\PS{newpath}\\let\\newpath=\\relax \\let\\stroke=\\relax
\\PScline{0.5 0.5 4.5 0.5 4.5 2.5 0.5 2.5}\\cspline{2.5 1 3.5 1.5 2.5 2 1.5 1.5}
\\PS{gsave 0.6 setgray eofill grestore 1.5 setlinewidth stroke}
\\normalpaths
\\endPSpicture}`,
  },
  {
    name: 'an arc after a moveto, one filled path',
    w: 3 * CM,
    h: 3 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{3\\PSunit}{3\\PSunit}\\llcoords{-0.2 -0.2}
\\subpaths\\PS{newpath 1 2 moveto}\\PSarc{90 180}{1 1 1}\\PSline{0 1 0 0 2 0 2 1}
\\PSarc{0 -60}{1.5 1 0.5}
\\PS{closepath gsave 0.7 setgray fill grestore stroke}\\normalpaths
\\endPSpicture}`,
  },
  {
    name: 'raw PostScript: the translated subset',
    w: 6 * CM,
    h: 3 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{6\\PSunit}{3\\PSunit}
\\PS{gsave 0.5 0.3 translate 30 rotate 0.8 0.8 scale newpath 0 0 moveto 2 0 rlineto
0 1 rlineto -1 0.5 -2 0.5 -2 -1 rcurveto closepath gsave 0.7 setgray fill grestore
0.05 setlinewidth stroke grestore}
\\PS{[0.2 0.1] 0 setdash newpath 3 0.3 moveto 4 0.8 5 -0.2 5.8 0.5 curveto stroke [] 0 setdash}
\\PS{newpath 4 1.5 0.9 0 270 arc 4 1.5 0.45 270 0 arcn closepath 0.3 setgray eofill 0 setgray}
\\PS{gsave 1.2 0.6 scale newpath 1 4.5 0.35 0 360 arc 0.5 setgray fill grestore}
\\PS{newpath 1 2.5 moveto 3 2.5 lineto 2 2.9 1.5 2.1 1 2.5 curveto 0.05 setlinewidth stroke}
\\PS{newpath 5 0.2 moveto 0.5 0.5 translate 5 0.2 lineto stroke -0.5 -0.5 translate}
\\PS{newpath 5.5 2.8 moveto 45 rotate 1 0 rlineto -45 rotate 0.5 0.5 scale 11 4 lineto 2 2 scale
0.1 setlinewidth stroke}
\\endPSpicture}`,
  },
  {
    name: 'labels of every kind, turned labels, marks',
    w: 6 * CM,
    h: 4 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{6\\PSunit}{4\\PSunit}
\\LTX{left $x^2$}{2 3.5}\\RTX{right}{2 3}\\CTX{\\it centre}{4.5 3.5}\\TX{\\hss zero\\hss}{4.5 3}
\\rotateRTX{30}{thirty}{0.5 2}\\rotateRTX{90}{ninety}{2.5 2.5}\\rotateRTX{-45}{minus}{3 1.5}
\\rotateRTX{135}{turned}{5.5 1}\\rotateRTX{200}{back}{5.8 2.5}
\\putTeXmarks\\PSline{0.2 0.2 1 0.8 1.8 0.2}\\putPSmarks\\spline{2 0.2 3 0.8 4 0.2 5 0.8}
\\nomarks\\TeXmark{0.5 1 1 1}\\PSmarkradius=2pt \\PSmark{1.5 1 2 1}
\\endPSpicture}`,
  },
  {
    name: 'arrows in every direction',
    w: 6 * CM,
    h: 4 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{6\\PSunit}{4\\PSunit}\\llcoords{-3 -2}
\\PSarrow{0 0 2.5 0}\\PSarrow{0 0 0 1.8}\\PSarrow{0 0 -2.5 -1.5}\\PSarrow{0 0 1.3 -1.7}
\\PSarrow{0 0 -1 1.5}\\PSarrow{-2.8 1.8 -2.75 1.75}\\setPSarrowheadlength{12pt}\\PSarrow{1 1 2.5 1.8}
\\setPSlinewidth{1.5pt}\\PSarrow{-2 0.5 -0.8 0.5}\\PSarrow{2.8 -1.8 2.8 -0.5}
\\endPSpicture}`,
  },
  {
    name: 'dashes, widths, circles and arcs',
    w: 6 * CM,
    h: 3 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{6\\PSunit}{3\\PSunit}
\\setdash{3pt}\\PSline{0.2 0.2 5.8 0.2}\\PScircle{1 1.5 0.8}\\nodashes
\\setPSlinewidth{1pt}\\PSarc{-60 60}{2.5 1.5 0.8}\\PSarc{200 -100}{4 1.5 0.6}
\\setPSlinewidth{0.3mm}\\setdash{1mm}\\PSarc{0 400}{5.2 1.5 0.5}\\nodashes
\\PSarc{30 30}{5.2 1.5 0.2}\\PScircle{5.2 1.5 0.1}
\\endPSpicture}`,
  },
  {
    name: '\\llcoords inside a long path',
    w: 4 * CM,
    h: 3 * CM,
    tex: `{\\PSunit=1cm \\PSpicture{4\\PSunit}{3\\PSunit}
\\subpaths\\PS{newpath}\\longpath{0.5 0.5}\\PSline{2 0.5 2 1.5}\\llcoords{-1 -1}
\\PSline{3 2.5 4 3}\\llcoords{0 0}\\PSline{3 0.5 3.5 0.5}
\\PS{closepath gsave 0.8 setgray fill grestore stroke}\\normalpaths
\\endPSpicture}`,
  },
];
