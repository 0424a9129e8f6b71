/**
 * A small XML 1.0 well-formedness checker for the SVG tests: one root element, properly
 * nested and closed tags, quoted attributes without duplicates, no `<` or bare `&` in text or
 * attribute values, only the predefined or numeric entities, comments without `--`.
 * Returns the list of problems (empty when well formed) and the element names seen.
 */
export function checkXml(xml: string): { problems: string[]; elements: string[] } {
  const problems: string[] = [];
  const elements: string[] = [];
  const stack: string[] = [];
  let roots = 0;
  let i = 0;
  const NAME = /^[A-Za-z_:][-A-Za-z0-9_:.]*/;
  const checkText = (t: string, where: string) => {
    if (t.includes('<')) problems.push(`"<" in ${where}`);
    for (const m of t.matchAll(/&([^;]*);?/g)) {
      if (!m[0].endsWith(';') || !/^(amp|lt|gt|quot|apos|#\d+|#x[0-9a-fA-F]+)$/.test(m[1]))
        problems.push(`bad entity ${m[0]} in ${where}`);
    }
  };
  if (xml.startsWith('<?xml')) {
    const end = xml.indexOf('?>');
    if (end < 0) return { problems: ['unclosed XML declaration'], elements };
    i = end + 2;
  }
  while (i < xml.length) {
    const lt = xml.indexOf('<', i);
    const text = xml.slice(i, lt < 0 ? xml.length : lt);
    if (stack.length === 0 && text.trim() !== '')
      problems.push(`text outside the root: ${JSON.stringify(text.slice(0, 20))}`);
    checkText(text, 'text');
    if (lt < 0) break;
    if (xml.startsWith('<!--', lt)) {
      const end = xml.indexOf('-->', lt + 4);
      if (end < 0) {
        problems.push('unclosed comment');
        break;
      }
      if (xml.slice(lt + 4, end).includes('--')) problems.push('"--" inside a comment');
      i = end + 3;
      continue;
    }
    const gt = xml.indexOf('>', lt);
    if (gt < 0) {
      problems.push('unclosed tag');
      break;
    }
    let tag = xml.slice(lt + 1, gt);
    // a ">" inside a quoted attribute value: extend to the real end of the tag
    let end = gt;
    while (
      (tag.match(/"/g) ?? []).length % 2 === 1 ||
      (tag.replace(/"[^"]*"/g, '').match(/'/g) ?? []).length % 2 === 1
    ) {
      const next = xml.indexOf('>', end + 1);
      if (next < 0) {
        problems.push('unclosed attribute value');
        return { problems, elements };
      }
      end = next;
      tag = xml.slice(lt + 1, end);
    }
    i = end + 1;
    if (tag.startsWith('/')) {
      const name = tag.slice(1).trim();
      const open = stack.pop();
      if (open !== name) problems.push(`</${name}> closes <${open}>`);
      continue;
    }
    const selfClosing = tag.endsWith('/');
    const body = selfClosing ? tag.slice(0, -1) : tag;
    const name = NAME.exec(body)?.[0];
    if (!name) {
      problems.push(`bad tag <${tag.slice(0, 20)}>`);
      continue;
    }
    if (stack.length === 0) roots++;
    elements.push(name);
    let rest = body.slice(name.length);
    const seen = new Set<string>();
    while (rest.trim() !== '') {
      const m = /^\s+([A-Za-z_:][-A-Za-z0-9_:.]*)\s*=\s*("([^"]*)"|'([^']*)')/.exec(rest);
      if (!m) {
        problems.push(`bad attribute in <${name}>: ${JSON.stringify(rest.slice(0, 30))}`);
        break;
      }
      if (seen.has(m[1])) problems.push(`duplicate attribute ${m[1]} in <${name}>`);
      seen.add(m[1]);
      checkText(m[3] ?? m[4], `attribute ${m[1]}`);
      rest = rest.slice(m[0].length);
    }
    if (!selfClosing) stack.push(name);
  }
  if (stack.length > 0) problems.push(`unclosed <${stack.join('>, <')}>`);
  if (roots !== 1) problems.push(`${roots} root elements`);
  return { problems, elements };
}
