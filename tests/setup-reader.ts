// The editor loads its TeX reader and its back ends after the first paint (src/editor/io.ts);
// headless editor tests import TeX and export at once, so each test file starts with them loaded.
import { loadBackends, loadReader } from '../src/editor/io.js';

await Promise.all([loadReader(), loadBackends()]);
