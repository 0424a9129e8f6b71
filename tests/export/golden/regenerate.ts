/**
 * Regenerates the golden files of the export tests. Run it on purpose, read the diff, commit:
 *   npx tsx tests/export/golden/regenerate.ts
 */
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { renderGolden } from './render.js';

const dir = dirname(fileURLToPath(import.meta.url));
for (const [file, text] of renderGolden()) writeFileSync(join(dir, file), text);
console.log(`wrote ${renderGolden().length} golden files to ${dir}`);
