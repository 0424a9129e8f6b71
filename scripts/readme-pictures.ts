// Regenerates the README's pictures from the manual's examples with the library itself:
//   npx tsx scripts/readme-pictures.ts
import { writeFileSync } from 'node:fs';
import { parse, resolve, toSVG } from '../src/index.js';

const EXAMPLES: Record<string, string> = {
  'docs/closed-splines.svg': String.raw`\PSunit=1truecm \PSpicture{6\PSunit}{2\PSunit}
\putPSmarks \llcoords{-1 -1} \cspline{1 0 0 1 -1 0 0 -1}
\llcoords{-4 -1} \putTeXmarks
\cspline{1 0 0.5 0.8660 -0.5 0.8660 -1 0 -0.5 -0.8660 0.5 -0.8660}
\endPSpicture`,
  'docs/sine.svg': String.raw`\PSunit=1truecm \PSpicture{7.2\PSunit}{2.4\PSunit}
\llcoords{0 -1.2} \PSarrow{0 0 7 0} \PSarrow{0 -1 0 1} \putPSmarks
\spline{0 0 0.6981 0.6428 1.3963 0.9848 2.0944 0.8660 2.7925 0.3420
 3.4907 -0.3420 4.1888 -0.8660 4.8869 -0.9848 5.5851 -0.6428 6.2832 0}
\TX{$x$\hss}{0 1} \TX{$t$\hss}{7 0} \TX{$x=\sin t$\hss}{4.5 0.5}
\endPSpicture`,
};

for (const [file, tex] of Object.entries(EXAMPLES)) {
  const { figures, diagnostics } = parse(tex);
  if (diagnostics.some((d) => d.severity === 'error') || figures.length !== 1) {
    throw new Error(`${file}: ${diagnostics.map((d) => `${d.line}:${d.column}: ${d.message}`).join('; ')}`);
  }
  writeFileSync(file, toSVG(resolve(figures[0]), { precision: 3, margin: 0.3 }));
  console.log('wrote', file);
}
