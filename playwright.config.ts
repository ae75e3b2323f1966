import { existsSync } from 'node:fs';
import { defineConfig, devices } from '@playwright/test';

// A system Chromium when there is one (CHROMIUM_PATH, then Debian's), else Playwright's own.
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
// PW_PORT lets two checkouts run their tests side by side.
const PORT = Number(process.env.PW_PORT ?? 4173);
// The built bundle is served under a sub-path, as on GitHub project pages: a wrong base path fails.
const BASE = '/noise-lab/';

export default defineConfig({
  testDir: 'tests/e2e',
  // SwiftShader renders on the CPU: one browser at a time keeps frame times predictable.
  workers: 1,
  timeout: 90_000,
  expect: {
    timeout: 20_000,
    // Baselines (boot.spec.ts) are canvas shots of frozen frames, which SwiftShader draws exactly
    // alike run after run. So the comparison is tight: a pixel counts as changed past a colour
    // distance of 0.02 (about 5/255 in brightness), and 0.1% of pixels (64 at 320×200) may
    // change. Low instead of High, another palette, or one octave less changes 0.2–10% of them;
    // boot.spec.ts checks that each of those fails.
    toMatchSnapshot: { threshold: 0.02, maxDiffPixelRatio: 0.001 },
  },
  retries: process.env.CI ? 1 : 0,
  reporter: [['list']],
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFilePath}/{arg}{ext}',
  use: {
    baseURL: `http://127.0.0.1:${PORT}${BASE}`,
    viewport: { width: 320, height: 200 },
    deviceScaleFactor: 1,
    trace: 'off',
  },
  projects: [
    {
      name: 'chromium',
      use: {
        ...devices['Desktop Chrome'],
        viewport: { width: 320, height: 200 },
        deviceScaleFactor: 1,
        launchOptions: {
          executablePath,
          args: [
            '--use-angle=swiftshader',
            '--enable-unsafe-swiftshader',
            // WebGPU on SwiftShader, for the package's WGSL (on a secure origin: 127.0.0.1 is one).
            '--enable-unsafe-webgpu',
            '--ignore-gpu-blocklist',
            '--disable-background-networking',
            '--disable-component-update',
            '--disable-sync',
            '--no-first-run',
          ],
        },
      },
    },
  ],
  webServer: {
    command: `npm run build && npx vite preview --host 127.0.0.1 --port ${PORT} --strictPort --base ${BASE}`,
    url: `http://127.0.0.1:${PORT}${BASE}`,
    reuseExistingServer: !process.env.CI,
    timeout: 120_000,
  },
});
