// Render small slices of each noise through the app's own GPU sampler (noiseLab.sample) and save
// them as grey PNGs for docs/noise.md: `npm run docs:noise` writes docs/noise/*.png.
import { chromium } from '@playwright/test';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { preview } from 'vite';

const SIZE = 128;
const SPAN = 8; // lattice cells across a slice
const SLICES = {
  perlin: ['perlin', {}],
  simplex: ['simplex', {}],
  'fbm-simplex': ['fbm', { octaves: 6, frequency: 0.5, basis: 'simplex' }],
  'worley-f1': ['worley', {}],
  'worley-f2-f1': ['worley', { return: 'f2-f1' }],
  'worley-manhattan': ['worley', { distance: 'manhattan', jitter: 0.7 }],
  'gabor-isotropic': ['gabor', { frequency: 1.5, bandwidth: 1.5, impulses: 16 }],
  'gabor-anisotropic': ['gabor', { frequency: 1.5, bandwidth: 1.5, impulses: 16, isotropic: false, orientation: 0.5 }],
  'value-linear': ['value', { interpolation: 'linear' }],
  'value-cosine': ['value', { interpolation: 'cosine' }],
  'value-cubic': ['value', { interpolation: 'cubic' }],
  'value-quintic': ['value', { interpolation: 'quintic' }],
  fbm: ['fbm', { octaves: 6, frequency: 0.5 }],
  'fbm-value': ['fbm', { octaves: 6, frequency: 0.5, basis: 'value' }],
  ridged: ['fbm', { octaves: 6, frequency: 0.5, fractal: 'ridged' }],
  turbulence: ['fbm', { octaves: 6, frequency: 0.5, fractal: 'turbulence' }],
  warp: ['fbm', { octaves: 6, frequency: 0.5, warp: 1.2 }],
  'persistence-0.3': ['fbm', { octaves: 6, frequency: 0.5, persistence: 0.3 }],
  'persistence-0.8': ['fbm', { octaves: 6, frequency: 0.5, persistence: 0.8 }],
};

const points = new Float32Array(SIZE * SIZE * 3);
for (let j = 0; j < SIZE; j++)
  for (let i = 0; i < SIZE; i++) points.set([(i / SIZE) * SPAN, (j / SIZE) * SPAN, 0.5], (j * SIZE + i) * 3);

const server = await preview({ preview: { port: 0, host: '127.0.0.1' } });
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
const browser = await chromium.launch({
  executablePath,
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking'],
});
try {
  const page = await browser.newPage({ viewport: { width: 64, height: 64 } });
  await page.goto(`${server.resolvedUrls.local[0]}?t=0&planet.enabled=false&cloud.enabled=false`);
  await page.waitForFunction(() => window.noiseLab);
  mkdirSync('docs/noise', { recursive: true });
  for (const [name, [fn, options]] of Object.entries(SLICES)) {
    const values = await page.evaluate(
      async ([f, p, o]) => Array.from(await window.noiseLab.sample(f, new Float32Array(p), o)),
      [fn, Array.from(points), options],
    );
    const lo = Math.min(...values),
      hi = Math.max(...values);
    const png = new PNG({ width: SIZE, height: SIZE });
    values.forEach((v, i) => {
      const g = Math.round(((v - lo) / (hi - lo || 1)) * 255);
      png.data.set([g, g, g, 255], i * 4);
    });
    writeFileSync(`docs/noise/${name}.png`, PNG.sync.write(png));
    console.log(`docs/noise/${name}.png  range [${lo.toFixed(3)}, ${hi.toFixed(3)}]`);
  }
} finally {
  await browser.close();
  await server.close();
}
