/** The LaTeX form of a picture: \begin{PSpicture}{w}{h} ... \end{PSpicture} (README: The TeX package). */
import { describe, expect, it } from 'vitest';
import { parse, write } from '../../src/tex/index.js';

describe('\\begin{PSpicture} ... \\end{PSpicture}', () => {
  it('is read like \\PSpicture ... \\endPSpicture, in a LaTeX document', () => {
    const doc = String.raw`\documentclass{article}
\usepackage{pspictures}
\begin{document}
\begin{center}
\PSunit=1cm
\begin{PSpicture}{4\PSunit}{3\PSunit}
  \putPSmarks \spline{0 0 1 2 3 1 4 3}
\end{PSpicture}
\end{center}
\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}\putPSmarks \spline{0 0 1 2 3 1 4 3}\endPSpicture
\end{document}`;
    const r = parse(doc);
    expect(r.diagnostics).toEqual([]);
    expect(r.figures).toHaveLength(2);
    expect(r.figures[0]).toEqual(r.figures[1]);
    expect(parse(write(r.figures[0])).figures[0]).toEqual(r.figures[0]);
  });

  it('spaces between \\begin and its {PSpicture}, and a runaway argument stops at \\end{PSpicture}', () => {
    const r = parse('\\begin {PSpicture}{10pt}{10pt}\\TX{abc\n\\end{PSpicture} \\PSline{0 0 1 1}');
    expect(r.figures).toHaveLength(1);
    expect(r.diagnostics.map((d) => d.message)).toEqual([
      '\\TX: runaway TeX material: no } before \\end{PSpicture}',
      '\\PSline is a picture command; outside \\PSpicture it is ignored',
    ]);
  });

  it('an \\end{PSpicture} without its \\begin is a warning, like \\endPSpicture', () => {
    const r = parse('\\end{PSpicture}');
    expect(r.diagnostics).toMatchObject([{ severity: 'warning', line: 1, column: 1 }]);
    expect(r.figures).toEqual([]);
  });
});
