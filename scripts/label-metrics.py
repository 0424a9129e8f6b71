#!/usr/bin/python3
"""Writes src/figure/label-layout/metrics-data.ts: the glyph metrics of the label layout.

Measured on this machine from the Latin Modern fonts (GUST Font License, a free licence; on
Debian the packages fonts-lmodern and lmodern), nothing copied from them:
- glyph advance widths and ink boxes from the OpenType faces LM Roman 10 (regular, italic,
  bold), LM Roman Slanted 10, LM Roman Caps 10, LM Mono 10 and Latin Modern Math, read with
  fontTools (Debian: python3-fonttools); the math italic correction from Latin Modern Math's
  MATH table;
- the TeX font parameters that Appendix G of The TeXbook names (sigma 5..22 of the math
  symbol font at 10, 7 and 5 pt, xi 8..13 of the math extension font) and the text fonts'
  interword glue, from the Latin Modern TFM files lmsy10/7/5, lmex10 and rm-lm*10, printed by
  tftopl; with the sizes and the successor chains of the growing delimiters, radicals and big
  operators of lmex10.

All numbers are rounded to 1/1000 em. Run: /usr/bin/python3 scripts/label-metrics.py
"""
import re
import subprocess
from fontTools.pens.boundsPen import BoundsPen
from fontTools.ttLib import TTFont

OTF = '/usr/share/texmf/fonts/opentype/public/'
TEXT_FACES = {
    'rm': ('lm/lmroman10-regular.otf', 'rm-lmr10'),
    'it': ('lm/lmroman10-italic.otf', 'rm-lmri10'),
    'bf': ('lm/lmroman10-bold.otf', 'rm-lmbx10'),
    'sl': ('lm/lmromanslant10-regular.otf', 'rm-lmr10'),
    'tt': ('lm/lmmono10-regular.otf', 'rm-lmtt10'),
    'sc': ('lm/lmromancaps10-regular.otf', 'rm-lmcsc10'),
    'sf': ('lm/lmsans10-regular.otf', 'rm-lmss10'),
}
# The text faces' kerning pairs, from the T1-encoded Latin Modern TFM files (the typewriter face has none).
KERN_TFMS = {'rm': 'ec-lmr10', 'it': 'ec-lmri10', 'bf': 'ec-lmbx10', 'sl': 'ec-lmro10', 'sc': 'ec-lmcsc10', 'sf': 'ec-lmss10'}
# T1 slots whose characters the layout sets (ASCII letters, digits, punctuation; the quotes and ligatures).
T1_CHARS = {c: chr(c) for c in range(0x21, 0x7F) if chr(c) not in '"<>\\^_{|}~\'`'}
T1_CHARS.update({0x27: '\u2019', 0x60: '\u2018', 0x1B: '\ufb00', 0x1C: '\ufb01', 0x1D: '\ufb02', 0x1E: '\ufb03', 0x1F: '\ufb04'})
# The designs for script (7pt) and scriptscript (5pt) sizes, where Latin Modern has them.
OPTICAL_FACES = {
    'rm7': 'lm/lmroman7-regular.otf',
    'rm5': 'lm/lmroman5-regular.otf',
    'it7': 'lm/lmroman7-italic.otf',
    'bf7': 'lm/lmroman7-bold.otf',
    'bf5': 'lm/lmroman5-bold.otf',
}
TEXT_CHARS = (
    ''.join(chr(c) for c in range(33, 127))
    + '\u00a1\u00bf\u00df\u00e6\u0153\u00f8\u0142\u00e5\u0131\u0237\u00c6\u0152\u00d8\u0141\u00c5'
    + '\u00a7\u00b6\u00a9\u2020\u2021\u2013\u2014\u2018\u2019\u201c\u201d\ufb00\ufb01\ufb02\ufb03\ufb04'
    + ''.join(chr(c) for c in range(0xC0, 0x100) if c not in (0xD7, 0xF7))
)
# Math: italic letters and Greek (Unicode's mathematical italic), upright Greek capitals, and the
# symbols of plain TeX's math tables that the layout knows (see symbols.ts).
MATH_CHARS = (
    ''.join(chr(c) for c in range(0x1D434, 0x1D468) if c != 0x1D455)
    + '\u210e'
    + ''.join(chr(c) for c in range(0x1D6E2, 0x1D736))
    + ''.join(chr(c) for c in range(0x0391, 0x03AA) if c != 0x03A2)
    + '\u0131\u0237\U0001D6A4\U0001D6A5'
    + '+\u2212=<>()[]{}|/\\,.;:!?\'*\u00b1\u2213\u00d7\u00f7\u22c5\u2218\u2219\u2022\u22c6\u2217\u2020\u2021'
    + '\u2264\u2265\u2260\u2248\u2261\u223c\u2243\u2245\u227a\u227b\u2aaf\u2ab0\u226a\u226b\u221d\u2225\u22a5'
    + '\u2282\u2283\u2286\u2287\u2208\u220b\u2209\u222a\u2229\u2228\u2227\u2216\u2294\u2293\u228e\u2295\u2296\u2297\u2298\u2299'
    + '\u2192\u2190\u2194\u21d2\u21d0\u21d4\u21a6\u2191\u2193\u21d1\u21d3\u27f6\u27f5\u27f9\u27f8\u27fa\u27fc\u21aa\u21a9'
    + '\u221e\u2202\u2207\u2200\u2203\u00ac\u2205\u2032\u2026\u22ef\u22ee\u22f1\u2113\u210f\u2118\u211c\u2111\u2135'
    + '\u27e8\u27e9\u230a\u230b\u2308\u2309\u2016\u221a\u2211\u220f\u2210\u222b\u222e\u22c3\u22c2\u2a01\u2a02\u2a00\u22c1\u22c0\u2a04'
    + '\u2322\u2323\u22a2\u22a3\u22a8\u2223\u25b3\u25bd\u2660\u2661\u2662\u2663\u266d\u266e\u266f\u22c4\u25ef\u2240\u2245\u22c8\u2250\u2245'
    + '\u02c6\u02c7\u02d8\u00b4`\u00af\u02dc\u02d9\u00a8\u20d7\u02da'
    + '\u2270\u2271\u226e\u226f\u2284\u2285\u2262\u2241\u2249\u2244\u2247\u2288\u2289'
    + ''.join(chr(c) for c in range(0x1D49C, 0x1D4B6))
    + '\u212c\u2130\u2131\u210b\u2110\u2112\u2133\u211b'
    + ''.join(chr(c) for c in range(0x1D538, 0x1D552))
    + '\u2102\u210d\u2115\u2119\u211a\u211d\u2124'
    + '0123456789'
)
# lmex10 characters starting each chain (plain TeX's delimiter codes, The TeXbook, Appendix B)
DELIMS = {
    '(': 0o0, ')': 0o1, '[': 0o2, ']': 0o3, '\u230a': 0o4, '\u230b': 0o5, '\u2308': 0o6, '\u2309': 0o7,
    '{': 0o10, '}': 0o11, '\u27e8': 0o12, '\u27e9': 0o13, '|': 0o14, '\u2016': 0o15, '/': 0o16, '\\': 0o17,
    '\u221a': 0o160,
}
BIG_OPS = {
    '\u2211': 0o120, '\u220f': 0o121, '\u222b': 0o122, '\u22c3': 0o123, '\u22c2': 0o124, '\u2a04': 0o125,
    '\u22c0': 0o126, '\u22c1': 0o127, '\u2210': 0o140, '\u222e': 0o110, '\u2a00': 0o112, '\u2a01': 0o114,
    '\u2a02': 0o116,
}


def e(x):
    return int(round(x * 1000))


def measure(path, chars, italics=False, script=0):
    f = TTFont(OTF + path)
    upm = f['head'].unitsPerEm
    cmap = f.getBestCmap()
    gs = f.getGlyphSet()
    hmtx = f['hmtx']
    ic = {}
    if italics and 'MATH' in f:
        info = f['MATH'].table.MathGlyphInfo.MathItalicsCorrectionInfo
        for g, v in zip(info.Coverage.glyphs, info.ItalicsCorrection):
            ic[g] = v.Value
    alternates = {}
    if script:
        gsub = f['GSUB'].table
        for fr in gsub.FeatureList.FeatureRecord:
            if fr.FeatureTag == 'ssty':
                for li in fr.Feature.LookupListIndex:
                    for st in gsub.LookupList.Lookup[li].SubTable:
                        alternates.update(st.alternates)
    out_chars, nums = '', []
    for ch in chars:
        g = cmap.get(ord(ch))
        if g is None or ch in out_chars:
            continue
        if script and g in alternates:
            alt = alternates[g]
            g = alt[min(script, len(alt)) - 1]
        p = BoundsPen(gs)
        gs[g].draw(p)
        b = p.bounds or (0, 0, 0, 0)
        s = 1000 / upm
        nums += [round(hmtx[g][0] * s), round(b[0] * s), round(b[1] * s), round(b[2] * s), round(b[3] * s)]
        if italics:
            nums.append(round(ic.get(g, 0) * s))
        out_chars += ch
    return out_chars, nums


def tfm(name):
    pl = subprocess.run(['tftopl', subprocess.run(['kpsewhich', name + '.tfm'], capture_output=True, text=True).stdout.strip()],
                        capture_output=True, text=True, check=True).stdout
    dimen = {}
    block = pl[pl.index('(FONTDIMEN'):]
    block = block[:block.index('\n   )')]
    for i, (k, v) in enumerate(re.findall(r'\((\w+(?: D \d+)?) R (-?[\d.]+)\)', block)):
        dimen[i + 1] = float(v)
    kerns = {}
    if '(LIGTABLE' in pl:
        table = pl[pl.index('(LIGTABLE'):]
        table = table[:table.index('\n   )')]
        labels, stopped = [], False
        for line in table.split('\n'):
            m = re.match(r'\s*\(LABEL (C|O) (\S+)\)', line)
            if m:
                if stopped:
                    labels, stopped = [], False
                labels.append(ord(m.group(2)) if m.group(1) == 'C' else int(m.group(2), 8))
                continue
            m = re.match(r'\s*\(KRN (C|O) (\S+) R (-?[\d.]+)\)', line)
            if m:
                right = ord(m.group(2)) if m.group(1) == 'C' else int(m.group(2), 8)
                for left in labels:
                    kerns.setdefault((left, right), float(m.group(3)))
            if '(STOP)' in line:
                stopped = True
    chars = {}
    for m in re.finditer(r'\(CHARACTER O (\d+)\n(.*?)\n   \)', pl, re.S):
        body = m.group(2)
        d = {'wd': 0.0, 'ht': 0.0, 'dp': 0.0, 'ic': 0.0}
        for k, v in re.findall(r'\(CHAR(WD|HT|DP|IC) R (-?[\d.]+)\)', body):
            d[k.lower()] = float(v)
        n = re.search(r'NEXTLARGER O (\d+)', body)
        d['next'] = int(n.group(1), 8) if n else None
        d['ext'] = 'VARCHAR' in body
        chars[int(m.group(1), 8)] = d
    return dimen, chars, kerns


def main():
    lines = [
        '// Generated by scripts/label-metrics.py from the Latin Modern fonts (GUST Font License) on',
        '// the machine that ran it: do not edit. Units: 1/1000 em of a 10pt design size.',
        '',
        '/** Per face: its characters, and for each 5 numbers (advance, ink xmin, ymin, xmax, ymax). */',
        'export const TEXT_FACES: Record<string, { chars: string; m: readonly number[] }> = {',
    ]
    params = {}
    for face, (path, tfmname) in TEXT_FACES.items():
        chars, nums = measure(path, TEXT_CHARS)
        lines.append(f'  {face}: {{ chars: {js_string(chars)}, m: [{",".join(map(str, nums))}] }},')
        d, _, _ = tfm(tfmname)
        params[face] = [e(d[2]), e(d[3]), e(d[4]), e(d[5]), e(d[6]), e(d[7])]
    for face, path in OPTICAL_FACES.items():
        chars, nums = measure(path, TEXT_CHARS)
        lines.append(f'  {face}: {{ chars: {js_string(chars)}, m: [{",".join(map(str, nums))}] }},')
    lines.append('};')
    lines.append('')
    lines.append('/** Latin Modern Math at 10pt, and its script-style designs (ssty) for 7 and 5pt: characters, 6 numbers each')
    lines.append(' * (advance, ink box, italic correction). */')
    lines.append('export const MATH_FACES: Record<string, { chars: string; m: readonly number[] }> = {')
    for key, script in (('math', 0), ('math7', 1), ('math5', 2)):
        chars, nums = measure('lm-math/latinmodern-math.otf', MATH_CHARS, italics=True, script=script)
        lines.append(f'  {key}: {{ chars: {js_string(chars)}, m: [{",".join(map(str, nums))}] }},')
    lines.append('};')
    lines.append('')
    lines.append('/** Interword glue and sizes of each text face: space, stretch, shrink, x-height, quad, extra space. */')
    lines.append('export const TEXT_PARAMS: Record<string, readonly number[]> = {')
    for face, p in params.items():
        lines.append(f'  {face}: [{",".join(map(str, p))}],')
    lines.append('};')
    lines.append('')
    lines.append('/** sigma_1 .. sigma_22 of the math symbol font at text (10pt), script (7pt) and scriptscript (5pt) size. */')
    lines.append('export const SIGMA: readonly (readonly number[])[] = [')
    for size in (10, 7, 5):
        d, _, _ = tfm(f'lmsy{size}')
        lines.append('  [' + ','.join(str(e(d[i])) for i in range(1, 23)) + '],')
    lines.append('];')
    dex, cex, _ = tfm('lmex10')
    lines.append('')
    lines.append('/** xi_8 .. xi_13 of the math extension font: rule thickness and big operator spacing. */')
    lines.append('export const XI: readonly number[] = [' + ','.join(str(e(dex[i])) for i in range(8, 14)) + '];')
    lines.append('')
    lines.append('/** Growing delimiters: the successive sizes (width, height, depth each) and whether it extends past the last. */')
    lines.append('export const DELIMITERS: Record<string, { sizes: readonly number[]; ext: boolean }> = {')
    for ch, start in DELIMS.items():
        sizes, c, ext = [], start, False
        while c is not None:
            d = cex[c]
            if d['ext']:
                ext = True
                break
            sizes += [e(d['wd']), e(d['ht']), e(d['dp'])]
            c = d['next']
        lines.append(f'  {js_string(ch)}: {{ sizes: [{",".join(map(str, sizes))}], ext: {"true" if ext else "false"} }},')
    lines.append('};')
    lines.append('')
    lines.append('/** Big operators: text and display size, width, height, depth and italic correction each. */')
    lines.append('export const BIG_OPS: Record<string, readonly number[]> = {')
    for ch, start in BIG_OPS.items():
        t = cex[start]
        dsp = cex[t['next']]
        nums = [e(t['wd']), e(t['ht']), e(t['dp']), e(t['ic']), e(dsp['wd']), e(dsp['ht']), e(dsp['dp']), e(dsp['ic'])]
        lines.append(f'  {js_string(ch)}: [{",".join(map(str, nums))}],')
    lines.append('};')
    lines.append('')
    lines.append('/** Kerning pairs of the text faces: each pair of characters, and its kern (1/1000 em), as TeX kerns them. */')
    lines.append('export const KERNS: Record<string, { pairs: string; k: readonly number[] }> = {')
    for face, name in KERN_TFMS.items():
        _, _, kerns = tfm(name)
        pairs, ks = '', []
        for (a, b), v in sorted(kerns.items()):
            if a in T1_CHARS and b in T1_CHARS and e(v) != 0:
                pairs += T1_CHARS[a] + T1_CHARS[b]
                ks.append(e(v))
        lines.append(f'  {face}: {{ pairs: {js_string(pairs)}, k: [{",".join(map(str, ks))}] }},')
    lines.append('};')
    # The math italic letters' kerns with the skew character (octal 177 of lmmi10): how far an
    # accent over each moves right (The TeXbook, Appendix G, rule 12). OML slots: Greek from 013.
    oml = {c: chr((0x1D434 if c < 0x61 else 0x1D44E - 0x61 + 0x41) + c - 0x41) for c in range(0x41, 0x5B)}
    oml.update({c: chr(0x1D44E + c - 0x61) for c in range(0x61, 0x7B) if c != 0x68})
    oml[0x68] = '\u210e'
    # OML's Greek (013-047) by TeX's names, as symbols.ts codes them (Unicode's math italic)
    ours = {n: 0x1D6FC + i for i, n in enumerate('alpha beta gamma delta varepsilon zeta eta theta iota kappa lambda mu nu xi omicron pi rho varsigma sigma tau upsilon varphi chi psi omega'.split())}
    ours.update({'epsilon': 0x1D716, 'vartheta': 0x1D717, 'phi': 0x1D719, 'varrho': 0x1D71A, 'varpi': 0x1D71B})
    names = 'alpha beta gamma delta epsilon zeta eta theta iota kappa lambda mu nu xi pi rho sigma tau upsilon phi chi psi omega varepsilon vartheta varpi varrho varsigma varphi'.split()
    oml.update({0o13 + i: chr(ours[n]) for i, n in enumerate(names)})
    _, _, mkern = tfm('lmmi10')
    pairs, ks = '', []
    for (a, b), v in sorted(mkern.items()):
        if b == 0o177 and a in oml and e(v) != 0:
            pairs += oml[a]
            ks.append(e(v))
    lines.append('')
    lines.append('/** The skew of an accent over a math italic letter (its kern with the skew character), 1/1000 em. */')
    lines.append(f'export const SKEW: {{ chars: string; k: readonly number[] }} = {{ chars: {js_string(pairs)}, k: [{",".join(map(str, ks))}] }};')
    # The math italic font's kerning pairs (The TeXbook, Appendix G, rule 14), at its 10, 7 and 5pt
    # designs: between its letters, Greek and the punctuation plain TeX takes from it (OML's
    # . , < / > and the partial sign), as the layout writes those characters.
    oml.update({0o72: '.', 0o73: ',', 0o74: '<', 0o75: '/', 0o76: '>', 0o100: '\u2202', 0o140: '\u2113'})
    designs = [tfm(f'lmmi{size}')[2] for size in (10, 7, 5)]
    keys = sorted(k for k in designs[0] if k[1] != 0o177 and k[0] in oml and k[1] in oml)
    assert all(sorted(k for k in d if k[1] != 0o177 and k[0] in oml and k[1] in oml) == keys for d in designs)
    lines.append('')
    lines.append('/** Kerning pairs of the math italic font: each pair of characters, and its kern (1/1000 em) at the 10, 7 and 5pt designs. */')
    lines.append('export const MATH_KERNS: { pairs: string; k: readonly (readonly number[])[] } = {')
    lines.append(f'  pairs: {js_string("".join(oml[a] + oml[b] for a, b in keys))},')
    lines.append('  k: [' + ', '.join('[' + ','.join(str(e(d[k])) for k in keys) + ']' for d in designs) + '],')
    lines.append('};')
    out = 'src/figure/label-layout/metrics-data.ts'
    with open(out, 'w', encoding='utf-8') as fh:
        fh.write('\n'.join(lines) + '\n')
    print('wrote', out)


def js_string(s):
    out = "'"
    for ch in s:
        c = ord(ch)
        if ch in "'\\":
            out += '\\' + ch
        elif 32 <= c < 127:
            out += ch
        elif c < 0x10000:
            out += '\\u%04x' % c
        else:
            out += '\\u{%x}' % c
    return out + "'"


if __name__ == '__main__':
    main()
