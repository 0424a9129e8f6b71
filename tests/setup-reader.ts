// The editor loads its TeX reader after the first paint (src/editor/io.ts: loadReader); headless
// editor tests import TeX at once, so each test file starts with the reader loaded. (The back
// ends stay lazy: tests/editor/io.test.ts checks that they say so while loading.)
import { loadReader } from '../src/editor/io.js';

await loadReader();
