// The command line end to end: the CLI is compiled once into a private folder (never the
// shared dist/) and spawned with node for every conversion, error path and exit status.
import { describe, it, expect, beforeAll } from 'vitest';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parse } from '../../src/tex/index.js';
import { exportFigure } from '../../src/export/index.js';
import { ROOT, compileCli, runCli, runShell } from './helpers.js';

let cli = '';
let work = '';

beforeAll(() => {
  cli = compileCli();
  work = mkdtempSync(join(tmpdir(), 'pspictures-cli-work-'));
  writeFileSync(join(work, 'one.tex'), ONE);
  writeFileSync(join(work, 'two.tex'), TWO);
  writeFileSync(join(work, 'bad.tex'), BAD);
  writeFileSync(join(work, 'none.tex'), 'Just text, no picture.\n');
}, 120_000);

const ONE = String.raw`\documentclass{article}\usepackage{pspictures}\begin{document}
\PSunit=0.5cm
\PSpicture{10\PSunit}{5\PSunit}
\PS{newpath 3.0 2.0 moveto 3.47609 2.988 3.16669 4.95839 4.0 5.0 curveto
4.83331 5.04161 6.80963 3.15477 8.0 2.0 curveto 6.71089 1.79994 4.48886 1.8 3.0 2.0 curveto
gsave 0.8 setgray fill grestore}
\spline{0 1 3 2 4 5 8 2 10 0} \spline{10 3 8 2 3 2 0 3}
\RTX{$x$}{1 4}
\endPSpicture
\end{document}
`;
const TWO = String.raw`\PSpicture{4\PSunit}{3\PSunit}\spline{0 0 1 2 3 1}\PS{0 0 moveto (hi) show}\endPSpicture
and
\PSpicture{4\PSunit}{3\PSunit}\PScircle{2 1.5 1}\foo\endPSpicture
`;
const BAD = String.raw`\PSpicture{4\PSunit}{3\PSunit}
\spline{0 0 1}
\endPSpicture
`;

const pspictures = (args: string[], input?: string) => runCli(cli, work, args, input);

describe('pspictures --help, --version', () => {
  it('prints help for the whole command and each subcommand, exit 0', () => {
    const all = pspictures(['--help']);
    expect(all.status).toBe(0);
    expect(all.stdout).toMatch(/pspictures convert FILE\.\.\. \[-t FORMAT\] \[-o OUT\]/);
    expect(all.stdout).toMatch(/pspictures check FILE/);
    expect(pspictures(['-h']).stdout).toBe(all.stdout);
    const convert = pspictures(['convert', '--help']);
    expect(convert.status).toBe(0);
    for (const o of ['-t, --to', '--precision', '--picture', '-o, --output', '--scale', '--margin'])
      expect(convert.stdout).toContain(o);
    const check = pspictures(['check', '--help']);
    expect(check.status).toBe(0);
    expect(check.stdout).toMatch(/FILE:LINE:COL: message/);
  });

  it('--version prints the package version', () => {
    const v = pspictures(['--version']);
    expect(v.status).toBe(0);
    expect(v.stdout.trim()).toBe(`pspictures ${JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).version}`);
  });
});

describe('pspictures convert', () => {
  const figure = () => parse(ONE).figures[0];

  it('writes each format to standard output, the same text as the library', () => {
    for (const format of ['ps', 'eps', 'svg', 'tikz', 'tex'] as const) {
      const r = pspictures(['convert', 'one.tex', '--to', format]);
      expect(r.status, `${format}: ${r.stderr}`).toBe(0);
      expect(r.stdout).toBe(exportFigure(figure(), format));
      expect(r.stderr).toBe('');
    }
    expect(pspictures(['convert', 'one.tex', '--to', 'ps']).stdout).toContain(
      '1.2619 1.00595 2.52381 1.0119 3 2 curveto',
    );
  });

  it('takes --precision, --scale and --margin (and --to=FORMAT, -oFILE forms)', () => {
    const r = pspictures(['convert', 'one.tex', '--to=svg', '--precision', '2', '--scale', '2', '--margin', '0.5']);
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(exportFigure(figure(), 'svg', { precision: 2, scale: 2, margin: 0.5 }));
    expect(r.stdout).toContain('C1.26 1.01 2.52 1.01 3 2');
    const o = pspictures(['convert', 'one.tex', '--to', 'tikz', '-oout.tikz']);
    expect(o.status).toBe(0);
    expect(o.stdout).toBe('');
    expect(readFileSync(join(work, 'out.tikz'), 'utf8')).toBe(exportFigure(figure(), 'tikz'));
  });

  it('-o - writes to standard output; --scale and --margin for tex or ps are ignored with a warning', () => {
    const r = pspictures(['convert', 'one.tex', '--to', 'svg', '-o', '-']);
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(exportFigure(figure(), 'svg'));
    expect(existsSync(join(work, '-'))).toBe(false);
    const t = pspictures(['convert', 'one.tex', '--to', 'tex', '--scale', '2', '--margin', '1']);
    expect(t.status).toBe(0);
    expect(t.stdout).toBe(exportFigure(figure(), 'tex'));
    expect(t.stderr).toBe(
      'pspictures: warning: --scale applies to eps, svg and tikz, not to --to tex; ignored\n' +
        'pspictures: warning: --margin applies to eps, svg and tikz, not to --to tex; ignored\n',
    );
    expect(pspictures(['convert', 'one.tex', '--to', 'eps', '--scale', '2']).stderr).toBe('');
  });

  it('reads standard input from -', () => {
    const r = pspictures(['convert', '-', '--to', 'eps'], ONE);
    expect(r.status).toBe(0);
    expect(r.stdout.startsWith('%!PS-Adobe-3.0 EPSF-3.0')).toBe(true);
  });

  it('several pictures: --picture K picks one; -o writes OUT-1, OUT-2; otherwise it says what to do (exit 2)', () => {
    const none = pspictures(['convert', 'two.tex', '--to', 'svg']);
    expect(none.status).toBe(2);
    expect(none.stdout).toBe('');
    expect(none.stderr).toMatch(/two\.tex holds 2 pictures: pick one with --picture K \(1 to 2\)/);
    expect(none.stderr).toMatch(/-o OUT .*OUT-1\.svg, OUT-2\.svg/);
    const second = pspictures(['convert', 'two.tex', '--to', 'ps', '--picture', '2']);
    expect(second.status).toBe(0);
    expect(second.stdout).toContain('2 1.5 1 0 360 arc');
    expect(second.stderr).toMatch(/^two\.tex:3:49: warning: unknown command \\foo/m);
    const all = pspictures(['convert', 'two.tex', '--to', 'svg', '-o', 'pics.svg']);
    expect(all.status).toBe(0);
    expect(readFileSync(join(work, 'pics-1.svg'), 'utf8')).toContain('<!-- raw PostScript');
    expect(readFileSync(join(work, 'pics-2.svg'), 'utf8')).toContain('A1 1 0 0 1');
    expect(all.stderr).toMatch(/picture 1, item 2: warning: \\PS code passed through to PostScript and EPS only/);
    const noExt = pspictures(['convert', 'two.tex', '--to', 'eps', '-o', 'pics']);
    expect(noExt.status).toBe(0);
    expect(existsSync(join(work, 'pics-2.eps'))).toBe(true);
    const far = pspictures(['convert', 'two.tex', '--to', 'svg', '--picture', '3']);
    expect(far.status).toBe(2);
    expect(far.stderr).toMatch(/--picture 3: two\.tex holds 2 pictures/);
  });

  it('errors in the input: FILE:LINE:COL: message on stderr, nothing on stdout, exit 1', () => {
    const r = pspictures(['convert', 'bad.tex', '--to', 'svg']);
    expect(r.status).toBe(1);
    expect(r.stdout).toBe('');
    expect(r.stderr).toBe('bad.tex:2:1: \\spline needs an even number of coordinates (x y pairs), got 3\n');
    const stdin = pspictures(['convert', '-', '--to', 'svg'], BAD);
    expect(stdin.status).toBe(1);
    expect(stdin.stderr).toMatch(/^<stdin>:2:1: /);
    const none = pspictures(['convert', 'none.tex', '--to', 'svg']);
    expect(none.status).toBe(1);
    expect(none.stderr).toMatch(/none\.tex: no \\PSpicture/);
  });

  it('bad usage: exit 2 and a message naming the problem', () => {
    const cases: [string[], RegExp][] = [
      [[], /missing command/],
      [['draw'], /unknown command "draw"/],
      [['--frobnicate'], /unknown option --frobnicate/],
      [['convert', 'one.tex'], /convert needs --to FORMAT \(ps\|eps\|svg\|tikz\|tex\), or -o FILE/],
      [['convert', '--to', 'svg'], /convert needs a FILE/],
      [['convert', 'one.tex', 'two.tex', '--to', 'svg'], /2 inputs need a folder to write into: -o DIR\//],
      [['convert', 'one.tex', '--to', 'pdf'], /unknown format "pdf"/],
      [['convert', 'one.tex', '--to'], /option --to needs a value/],
      [['convert', 'one.tex', '--to', 'svg', '--to', 'ps'], /option --to given twice/],
      [
        ['convert', 'one.tex', '--to', 'svg', '--precision', '21'],
        /--precision needs a whole number from 0 to 20, got 21/,
      ],
      [['convert', 'one.tex', '--to', 'svg', '--precision', '2.5'], /--precision needs a whole number/],
      [
        ['convert', 'one.tex', '--to', 'svg', '--scale', '0'],
        /--scale needs a number above 0 and at most 1000, got "0"/,
      ],
      [['convert', 'one.tex', '--to', 'svg', '--margin', 'wide'], /--margin needs a number/],
      [['convert', 'one.tex', '--to', 'svg', '--picture', '0'], /--picture needs a whole number from 1/],
      [['convert', 'one.tex', '--to', 'svg', '--help=yes'], /option --help takes no value/],
      [['convert', 'one.tex', '--to', 'svg', '-x'], /unknown option -x/],
      [['convert', 'missing.tex', '--to', 'svg'], /cannot read missing\.tex: no such file or directory/],
      [
        ['convert', 'one.tex', '--to', 'svg', '-o', join('no', 'such', 'dir', 'out.svg')],
        /cannot write no\/such\/dir\/out\.svg: no such file or directory/,
      ],
      [['check'], /check needs a FILE/],
      [['check', 'one.tex', '--precision', '2'], /unknown option --precision/],
    ];
    for (const [args, message] of cases) {
      const r = pspictures(args);
      expect(r.status, args.join(' ')).toBe(2);
      expect(r.stderr, args.join(' ')).toMatch(message);
      expect(r.stderr, args.join(' ')).toMatch(/Try "pspictures( convert| check)? --help"|cannot (read|write)/);
      expect(r.stdout, args.join(' ')).toBe('');
    }
  });
});

describe('pspictures convert into a pipe', () => {
  it('a reader that stops early (| head) ends it quietly: no EPIPE stack trace, exit 0', () => {
    const points = Array.from(
      { length: 20000 },
      (_, i) => `${(i / 100).toFixed(2)} ${Math.sin(i / 100).toFixed(4)}`,
    ).join(' ');
    writeFileSync(join(work, 'long.tex'), `\\PSpicture{300bp}{10bp}\\spline{${points}}\\endPSpicture\n`);
    const r = runShell(
      cli,
      work,
      'eval "$CLI" convert long.tex --to svg | head -c 100 >/dev/null; echo "status ${PIPESTATUS[0]}"',
    );
    expect(r.stderr).toBe('');
    expect(r.stdout.trim()).toBe('status 0');
  });
});

describe('pspictures check', () => {
  it('clean input: a summary, exit 0', () => {
    const r = pspictures(['check', 'one.tex']);
    expect(r.status).toBe(0);
    expect(r.stdout).toBe('one.tex: 1 picture, 0 errors, 0 warnings\n');
    expect(r.stderr).toBe('');
  });

  it('warnings are printed as FILE:LINE:COL: warning: message, exit 0', () => {
    const r = pspictures(['check', 'two.tex']);
    expect(r.status).toBe(0);
    expect(r.stderr).toMatch(/^two\.tex:3:49: warning: unknown command \\foo in the picture; ignored$/m);
    // and the raw PostScript of picture 1 (src/figure/check.ts)
    expect(r.stderr).toMatch(/^two\.tex: picture 1, item 2: warning: \\PS code uses a string, show: /m);
    expect(r.stdout).toBe('two.tex: 2 pictures, 0 errors, 2 warnings\n');
  });

  it('errors: FILE:LINE:COL: message, exit 1; stdin is <stdin>', () => {
    const r = pspictures(
      ['check', '-'],
      String.raw`\PSpicture{4\PSunit}{3\PSunit}
\PSline{0 0 1 x}`,
    );
    expect(r.status).toBe(1);
    expect(r.stderr.split('\n')[0]).toBe('<stdin>:2:15: \\PSline: expected a number in the point list, got "x"');
    expect(r.stdout).toMatch(/<stdin>: 1 picture, 2 errors, 0 warnings/);
  });
});
