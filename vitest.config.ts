import { defineConfig } from 'vitest/config';

// Unit and property tests run in Node; the browser (tests/e2e) and TeX (tests/tex)
// suites start Chromium, TeX and Ghostscript themselves and need longer timeouts.
export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    exclude: ['tests/bench/**', 'node_modules/**'],
    testTimeout: 60_000,
    hookTimeout: 120_000,
    pool: 'forks',
    // the editor's TeX reader is a lazy chunk; headless editor tests read TeX at once
    setupFiles: ['tests/setup-reader.ts'],
  },
});
