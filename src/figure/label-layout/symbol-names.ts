/**
 * The names of the label language's symbols, the one table of them: plain TeX's math symbols
 * with their classes (The TeXbook, Appendix B and F) as characters of the math face, Greek, the
 * big operators, the operator names and the text symbols. The layout sets them (symbols.ts
 * gives them with the rest of its tables); the plain text of a label (label-text.ts) shows
 * them, so this file goes with the editor's first download and holds nothing else.
 */

/** Math atom classes (The TeXbook, chapter 17): the order of TeX's \mathchar classes. */
export const Ord = 0,
  Op = 1,
  Bin = 2,
  Rel = 3,
  Open = 4,
  Close = 5,
  Punct = 6,
  Inner = 7;
export type MathClass = 0 | 1 | 2 | 3 | 4 | 5 | 6 | 7;

function cp(c: number): string {
  return String.fromCodePoint(c);
}

/** A math character: its class and its glyph in the math face. */
export type MathSymbol = readonly [MathClass, string];

const table: Record<string, MathSymbol> = {};
function add(cls: MathClass, spec: string): void {
  for (const pair of spec.trim().split(/\s+/)) {
    const eq = pair.indexOf('=');
    table[pair.slice(0, eq)] = [cls, pair.slice(eq + 1)];
  }
}

// Greek: lowercase italic (Unicode's mathematical italic, as TeX takes them from cmmi), capitals upright.
const greek =
  'alpha beta gamma delta varepsilon zeta eta theta iota kappa lambda mu nu xi omicron pi rho varsigma sigma tau upsilon varphi chi psi omega';
greek.split(' ').forEach((name, i) => (table[name] = [Ord, cp(0x1d6fc + i)]));
Object.assign(table, {
  epsilon: [Ord, cp(0x1d716)],
  vartheta: [Ord, cp(0x1d717)],
  phi: [Ord, cp(0x1d719)],
  varrho: [Ord, cp(0x1d71a)],
  varpi: [Ord, cp(0x1d71b)],
  imath: [Ord, cp(0x1d6a4)],
  jmath: [Ord, cp(0x1d6a5)],
});
add(Ord, 'Gamma=Γ Delta=Δ Theta=Θ Lambda=Λ Xi=Ξ Pi=Π Sigma=Σ Upsilon=Υ Phi=Φ Psi=Ψ Omega=Ω');
add(
  Ord,
  'infty=∞ partial=∂ nabla=∇ forall=∀ exists=∃ neg=¬ lnot=¬ emptyset=∅ prime=′ ell=ℓ hbar=ℏ wp=℘ Re=ℜ Im=ℑ aleph=ℵ ' +
    'triangle=△ backslash=\\ vert=| Vert=‖ |=‖ surd=√ clubsuit=♣ diamondsuit=♢ heartsuit=♡ spadesuit=♠ ' +
    'flat=♭ natural=♮ sharp=♯ vdots=⋮',
);
add(Inner, 'ldots=… cdots=⋯ ddots=⋱ dots=…');
add(Punct, 'colon=:');
add(Open, 'lbrace={ {={ langle=⟨ lfloor=⌊ lceil=⌈');
add(Close, 'rbrace=} }=} rangle=⟩ rfloor=⌋ rceil=⌉');
add(
  Bin,
  'pm=± mp=∓ times=× div=÷ cdot=⋅ circ=∘ bullet=∙ star=⋆ ast=∗ dagger=† ddagger=‡ cup=∪ cap=∩ uplus=⊎ ' +
    'sqcup=⊔ sqcap=⊓ vee=∨ lor=∨ wedge=∧ land=∧ setminus=∖ wr=≀ oplus=⊕ ominus=⊖ otimes=⊗ oslash=⊘ odot=⊙ ' +
    'diamond=⋄ bigtriangleup=△ bigtriangledown=▽ bigcirc=◯',
);
add(
  Rel,
  'le=≤ leq=≤ ge=≥ geq=≥ ne=≠ neq=≠ approx=≈ equiv=≡ sim=∼ simeq=≃ cong=≅ prec=≺ succ=≻ preceq=⪯ succeq=⪰ ' +
    'll=≪ gg=≫ propto=∝ parallel=∥ subset=⊂ supset=⊃ subseteq=⊆ supseteq=⊇ in=∈ ni=∋ owns=∋ notin=∉ mid=∣ ' +
    'to=→ rightarrow=→ leftarrow=← gets=← leftrightarrow=↔ Rightarrow=⇒ Leftarrow=⇐ Leftrightarrow=⇔ ' +
    'implies=⟹ iff=⟺ mapsto=↦ longrightarrow=⟶ longleftarrow=⟵ Longrightarrow=⟹ Longleftarrow=⟸ ' +
    'Longleftrightarrow=⟺ longmapsto=⟼ uparrow=↑ downarrow=↓ Uparrow=⇑ Downarrow=⇓ hookrightarrow=↪ ' +
    'hookleftarrow=↩ perp=⊥ vdash=⊢ dashv=⊣ models=⊨ smile=⌣ frown=⌢ bowtie=⋈ doteq=≐ nleq=≰ ngeq=≱ nless=≮ ' +
    'ngtr=≯ nsubset=⊄ nsupset=⊅ nsim=≁',
);

/** Plain TeX's math symbols by command name. */
export const MATH_SYMBOLS: Readonly<Record<string, MathSymbol>> = table;

/** Big operators (their sizes are in metrics-data.ts's BIG_OPS); `true`: limits in display style. */
export const BIG_OPERATORS: Readonly<Record<string, readonly [string, boolean]>> = {
  sum: ['∑', true],
  prod: ['∏', true],
  coprod: ['∐', true],
  int: ['∫', false],
  oint: ['∮', false],
  bigcup: ['⋃', true],
  bigcap: ['⋂', true],
  bigvee: ['⋁', true],
  bigwedge: ['⋀', true],
  bigoplus: ['⨁', true],
  bigotimes: ['⨂', true],
  bigodot: ['⨀', true],
  biguplus: ['⨄', true],
};

/** Operator names set upright (`\mathop{\rm sin}`); `true`: limits in display style (`\lim`). */
export const OPERATOR_NAMES: Readonly<Record<string, boolean>> = {};
for (const n of 'sin cos tan cot sec csc sinh cosh tanh coth arcsin arccos arctan log ln lg exp dim ker deg arg hom'.split(
  ' ',
))
  (OPERATOR_NAMES as Record<string, boolean>)[n] = false;
for (const n of 'lim max min sup inf det gcd Pr liminf limsup'.split(' '))
  (OPERATOR_NAMES as Record<string, boolean>)[n] = true;

/** Text symbols by command name. */
export const TEXT_SYMBOLS: Readonly<Record<string, string>> = {
  S: '§',
  P: '¶',
  copyright: '©',
  dag: '†',
  ddag: '‡',
  ss: 'ß',
  ae: 'æ',
  oe: 'œ',
  o: 'ø',
  l: 'ł',
  aa: 'å',
  AE: 'Æ',
  OE: 'Œ',
  O: 'Ø',
  L: 'Ł',
  AA: 'Å',
  i: 'ı',
  j: 'ȷ',
  textendash: '–',
  textemdash: '—',
  textbackslash: '\\',
  textbar: '|',
  textless: '<',
  textgreater: '>',
  textasciitilde: '~',
  textquoteleft: '‘',
  textquoteright: '’',
  $: '$',
  '%': '%',
  '&': '&',
  '#': '#',
  _: '_',
  '{': '{',
  '}': '}',
};
