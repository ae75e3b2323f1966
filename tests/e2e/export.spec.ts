import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { decode } from 'fast-png';
import { openApp } from './helpers';

/** Random points in [-8, 8]³ and a few far out, as the GPU sees them. */
function points(): number[] {
  let s = 99;
  const rnd = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;
  const out: number[] = [];
  for (let i = 0; i < 1536; i++) out.push(Math.fround((rnd() * 2 - 1) * 8));
  for (let i = 0; i < 513; i++) out.push(Math.fround((rnd() * 2 - 1) * 60));
  return out;
}

/** The export compiled alone in a fresh WebGL2 context (not three's), evaluated at the points. */
async function runExport(page: Page, glsl: string, pts: number[]): Promise<number[]> {
  return page.evaluate(
    ([source, p]) => {
      const gl = document.createElement('canvas').getContext('webgl2')!;
      const shader = (type: number, text: string): WebGLShader => {
        const sh = gl.createShader(type)!;
        gl.shaderSource(sh, text);
        gl.compileShader(sh);
        if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(sh) ?? 'compile failed');
        return sh;
      };
      const program = gl.createProgram()!;
      gl.attachShader(
        program,
        shader(gl.VERTEX_SHADER, '#version 300 es\nin vec2 a;\nvoid main() { gl_Position = vec4(a, 0.0, 1.0); }'),
      );
      gl.attachShader(
        program,
        shader(
          gl.FRAGMENT_SHADER,
          `#version 300 es\n${source}\nuniform highp sampler2D points;\nout vec4 color;\nvoid main() {\n  uint b = floatBitsToUint(noiseLab(texelFetch(points, ivec2(gl_FragCoord.xy), 0).xyz));\n  color = vec4(uvec4(b, b >> 8u, b >> 16u, b >> 24u) & 255u) / 255.0;\n}`,
        ),
      );
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS))
        throw new Error(gl.getProgramInfoLog(program) ?? 'link failed');
      gl.useProgram(program);
      const n = p.length / 3,
        w = 256,
        h = Math.ceil(n / w);
      const texels = new Float32Array(w * h * 4);
      for (let i = 0; i < n; i++) texels.set(p.slice(i * 3, i * 3 + 3), i * 4);
      gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, w, h, 0, gl.RGBA, gl.FLOAT, texels);
      const fb = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      const rb = gl.createRenderbuffer();
      gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, w, h);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb);
      gl.viewport(0, 0, w, h);
      gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 3, -1, -1, 3]), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(0);
      gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const bytes = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, bytes);
      return Array.from(new Float32Array(bytes.buffer).slice(0, n));
    },
    [glsl, pts] as const,
  );
}

/** How many of two images' samples differ. */
const diffCount = (a: ArrayLike<number>, b: ArrayLike<number>): number =>
  Array.from(a).filter((v, i) => v !== b[i]).length;

const { version } = JSON.parse(readFileSync('package.json', 'utf8')) as { version: string };

const CASES: [string, string][] = [
  ['planet', ''],
  ['planet', 'planet.basis=value&planet.interpolation=cubic&planet.fractal=ridged&planet.seed=7'],
  ['planet', 'planet.basis=simplex&planet.fractal=turbulence&planet.warp=0.4&planet.seed=3'],
  [
    'planet',
    'planet.basis=worley&planet.worleyReturn=f2-f1&planet.distance=manhattan&planet.period=8&planet.lacunarity=2.3',
  ],
  [
    'planet',
    'planet.basis=gabor&planet.gaborDirections=anisotropic&planet.orientation=30&planet.impulses=6&planet.fractal=ridged&planet.octaves=3',
  ],
  ['cloud', ''],
  ['cloud', 'cloud.basis=value&cloud.interpolation=linear&cloud.fractal=turbulence&cloud.period=5&animation.loop=6'],
  // The user's own code (the default template) goes out with the export.
  ['planet', 'planet.basis=custom&planet.octaves=4&planet.fractal=ridged'],
  ['cloud', 'cloud.basis=custom&cloud.period=4'],
];

test.describe('Copy GLSL', () => {
  for (const [source, query] of CASES) {
    test(`the exported ${source} noise, compiled alone, matches noiseLab.sample('${source}'): ${query || 'defaults'}`, async ({
      page,
    }) => {
      await openApp(page, `?t=2.5&cloud.quality=low&${query}`);
      const glsl = await page.evaluate((s) => window.noiseLab!.exportGlsl(s as 'planet' | 'cloud'), source);
      // Self-contained: nothing for the caller to bind or include.
      const code = glsl.replace(/\/\/[^\n]*/g, '');
      expect(code).not.toMatch(/\buniform\b|\btexture\w*\s*\(|#include|sampler/);
      expect(glsl).toMatch(/float noiseLab\(vec3 p\)/);
      expect(glsl).toMatch(/ShaderMaterial/);
      expect(glsl).toMatch(/mainImage/);
      // A library file: the build's version, the settings, and nothing of the app's internals
      // (tests/unit/export-glsl.test.ts checks the header line by line).
      expect(glsl).toContain(`exported from Noise Lab ${version}, the ${source}'s noise`);
      expect(glsl).toMatch(/\/\/ {3}fractal \w+, octaves \d+, frequency/);
      expect(glsl).not.toMatch(/swiftshader|software rasteri|slider|uniform switch|recompil/i);
      const pts = points();
      const app = await page.evaluate(
        async ([s, p]) => Array.from(await window.noiseLab!.sample(s as 'planet', new Float32Array(p))),
        [source, pts] as const,
      );
      const exported = await runExport(page, glsl, pts);
      let worst = 0;
      for (let i = 0; i < app.length; i++) worst = Math.max(worst, Math.abs(app[i]! - exported[i]!));
      expect(worst).toBeLessThanOrEqual(1e-4);
      // And it is that object's noise: another seed exports other numbers.
      const spread = Math.max(...app) - Math.min(...app);
      expect(spread).toBeGreaterThan(0.3);
    });
  }

  test('a change of a control changes the export; a bad source is refused', async ({ page }) => {
    await openApp(page, '?t=0&cloud.quality=low');
    const a = await page.evaluate(() => window.noiseLab!.exportGlsl('planet'));
    const b = await page.evaluate(
      () => (window.noiseLab!.set('planet.seed', 5), window.noiseLab!.exportGlsl('planet')),
    );
    expect(b).not.toBe(a);
    const error = await page.evaluate(() => {
      try {
        window.noiseLab!.exportGlsl('moon' as never);
        return '';
      } catch (e) {
        return (e as Error).message;
      }
    });
    expect(error).toMatch(/'planet' or 'cloud'/);
  });
});

/** An image export, decoded here with fast-png, and the slice points of its pixels' centres. */
async function exported(
  page: Page,
  options: Record<string, unknown>,
): Promise<{ png: ReturnType<typeof decode>; range: [number, number] }> {
  const bytes = await page.evaluate(
    async (o) => Array.from(new Uint8Array(await (await window.noiseLab!.exportImage(o)).arrayBuffer())),
    options,
  );
  const png = decode(new Uint8Array(bytes));
  const range = png.text['noise-lab:range']!.split(' ').map(Number) as [number, number];
  return { png, range };
}

/** Each export's error message, tried in turn ('no error' where it succeeds). */
async function exportErrors(page: Page, options: Record<string, unknown>[]): Promise<string[]> {
  return page.evaluate(async (list) => {
    const out: string[] = [];
    for (const o of list) {
      try {
        await window.noiseLab!.exportImage(o as never);
        out.push('no error');
      } catch (e) {
        out.push((e as Error).message);
      }
    }
    return out;
  }, options);
}

/**
 * The GPU finds each point of the sphere with its own sin and cos, so not to the 16-bit step
 * (2.4e-5): within 0.002 (measured 0.001 here), where a flat slice or a turned map is off by tenths.
 */
const SPHERE_TOLERANCE = 0.002;

/**
 * A 64-pixel 16-bit export of `source` on its unrolled sphere of radius r, the view [x, y, width]:
 * every third column's pixels beyond the poles, and the largest difference of the others from
 * sample() at their points. Pixel (i, j), top row first, is at arc lengths u = x - width/2 + (i + ½)
 * step across and v = y - width/2 + (n - 1 - j + ½) step up: longitude u / r, latitude v / r.
 */
async function sphereExport(
  page: Page,
  source: 'planet' | 'cloud',
  r: number,
  [x, y, width]: [number, number, number],
) {
  const n = 64,
    step = width / n,
    left = x - width / 2,
    bottom = y - width / 2;
  const { png, range } = await exported(page, { source, size: n, bits: 16 });
  const q = (range[1] - range[0]) / 65535;
  expect(range[1] - range[0]).toBeGreaterThan(0.3);
  const pts: number[] = [],
    at: number[] = [],
    beyond: number[] = [];
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i += 3) {
      const lon = (left + (i + 0.5) * step) / r,
        lat = (bottom + (n - 1 - j + 0.5) * step) / r;
      if (Math.abs(lat) > Math.PI / 2) beyond.push(png.data[j * n + i]!);
      else {
        pts.push(r * Math.cos(lat) * Math.sin(lon), r * Math.sin(lat), r * Math.cos(lat) * Math.cos(lon));
        at.push(j * n + i);
      }
    }
  const values = await page.evaluate(
    async ([s, p]) => Array.from(await window.noiseLab!.sample(s as 'planet', new Float32Array(p))),
    [source, pts] as const,
  );
  let worst = 0;
  at.forEach((k, m) => (worst = Math.max(worst, Math.abs(range[0] + png.data[k]! * q - values[m]!))));
  return { png, beyond, worst };
}

test.describe('Save noise PNG', () => {
  for (const basis of ['perlin', 'custom']) {
    test(`16 bits (${basis}): a 16-bit greyscale PNG whose values, mapped back through the range it states, are the noise`, async ({
      page,
    }) => {
      await openApp(page, `?t=0&explorer.x=0.3&explorer.y=-0.2&explorer.z=0.4&explorer.width=3&planet.basis=${basis}`);
      const size = 64;
      const { png, range } = await exported(page, { source: 'planet', size, bits: 16 });
      expect([png.width, png.height, png.depth, png.channels]).toEqual([size, size, 16, 1]);
      expect(range[1]).toBeGreaterThan(range[0]);
      // The range is the data's: some pixel is 0 and some 65535.
      expect(Math.min(...png.data)).toBe(0);
      expect(Math.max(...png.data)).toBe(65535);
      // Pixel (i, j), top row first, is at x = 0.3 - 1.5 + (i + ½) × 3/64, y = -0.2 - 1.5 + (63 - j + ½) × 3/64.
      const step = 3 / size,
        pts: number[] = [],
        at: number[] = [];
      for (let j = 0; j < size; j += 7)
        for (let i = 0; i < size; i += 5) {
          pts.push(0.3 - 1.5 + (i + 0.5) * step, -0.2 - 1.5 + (size - 1 - j + 0.5) * step, 0.4);
          at.push(j * size + i);
        }
      const values = await page.evaluate(
        async (p) => Array.from(await window.noiseLab!.sample('planet', new Float32Array(p))),
        pts,
      );
      const q = (range[1] - range[0]) / 65535;
      let worst = 0;
      at.forEach((k, n) => (worst = Math.max(worst, Math.abs(range[0] + png.data[k]! * q - values[n]!))));
      expect(worst).toBeLessThanOrEqual(q + 1e-5);
    });
  }

  test('8 bits, the cloud: an 8-bit greyscale PNG, also of the custom basis', async ({ page }) => {
    await openApp(page, '?t=0&explorer.source=cloud');
    const { png } = await exported(page, { size: 96, bits: 8 });
    expect([png.width, png.depth, png.channels]).toEqual([96, 8, 1]);
    expect(png.text.Description).toMatch(/^cloud noise/);
    // The cloud's own code: its pixels are its noise (the view 4 units wide about 0, at t = 0).
    await page.evaluate(() => window.noiseLab!.set('cloud.basis', 'custom'));
    const custom = await exported(page, { size: 96, bits: 8 });
    const step = 4 / 96,
      pts: number[] = [],
      at: number[] = [];
    for (let j = 0; j < 96; j += 11)
      for (let i = 0; i < 96; i += 7) {
        pts.push(-2 + (i + 0.5) * step, -2 + (95 - j + 0.5) * step, 0);
        at.push(j * 96 + i);
      }
    const values = await page.evaluate(
      async (p) => Array.from(await window.noiseLab!.sample('cloud', new Float32Array(p))),
      pts,
    );
    const q = (custom.range[1] - custom.range[0]) / 255;
    let worst = 0;
    at.forEach((k, n) => (worst = Math.max(worst, Math.abs(custom.range[0] + custom.png.data[k]! * q - values[n]!))));
    expect(worst).toBeLessThanOrEqual(q / 2 + 1e-5);
    expect(diffCount(png.data, custom.png.data)).toBeGreaterThan(96 * 96 * 0.5);
  });

  // Worley, and the custom basis's template, which wraps its lattice with the Period it is given.
  for (const basis of ['worley', 'custom']) {
    test(`tiled, with a period (${basis}): its pixels are the noise at their centres over [0, period / frequency)², and the column and row after the last are the first again`, async ({
      page,
    }) => {
      // Period 3 at frequency 1.5: one tile is 2 units, not 3.
      await openApp(
        page,
        `?t=0&planet.period=3&planet.frequency=1.5&planet.lacunarity=2.4&planet.basis=${basis}&planet.octaves=4&explorer.z=0.4`,
      );
      const n = 64,
        extent = 3 / 1.5,
        step = extent / n;
      const { png, range } = await exported(page, { source: 'planet', size: n, bits: 16, tile: true });
      expect(png.text.Description).toMatch(/over x 0 to 2, y 0 to 2, z 0\.4; tiles every 2$/);
      const q = (range[1] - range[0]) / 65535;
      expect(range[1] - range[0]).toBeGreaterThan(0.3);
      // Pixel (i, j), top row first, is the noise at x = (i + ½) step, y = (n - 1 - j + ½) step.
      const pixel = (i: number, j: number): number => range[0] + png.data[j * n + i]! * q;
      const pts: number[] = [];
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) pts.push((i + 0.5) * step, (n - 1 - j + 0.5) * step, 0.4);
      // One past the last column (x = extent + ½ step) and one past the top row (y = extent + ½ step).
      for (let k = 0; k < n; k++) pts.push(extent + 0.5 * step, (n - 1 - k + 0.5) * step, 0.4);
      for (let k = 0; k < n; k++) pts.push((k + 0.5) * step, extent + 0.5 * step, 0.4);
      const values = await page.evaluate(
        async (p) => Array.from(await window.noiseLab!.sample('planet', new Float32Array(p))),
        pts,
      );
      let worst = 0,
        worstLast = 0,
        worstWrap = 0;
      for (let j = 0; j < n; j++)
        for (let i = 0; i < n; i++) {
          const e = Math.abs(pixel(i, j) - values[j * n + i]!);
          worst = Math.max(worst, e);
          if (i === n - 1 || j === 0) worstLast = Math.max(worstLast, e);
        }
      // The wrap: past the last column is column 0 again, past the top row (j = 0) the bottom one.
      for (let k = 0; k < n; k++) {
        worstWrap = Math.max(
          worstWrap,
          Math.abs(values[n * n + k]! - pixel(0, k)),
          Math.abs(values[n * n + n + k]! - pixel(k, n - 1)),
        );
      }
      expect(worstLast, 'the last column and the top row').toBeLessThanOrEqual(q + 1e-5);
      expect(worst, 'every pixel').toBeLessThanOrEqual(q + 1e-5);
      expect(worstWrap, 'one past the edges').toBeLessThanOrEqual(q + 1e-5);
    });
  }

  test('on the sphere: its pixels are the noise at their points on the unrolled sphere, 0 beyond the poles, and it does not tile', async ({
    page,
  }) => {
    // 4.5 units of arc about (0.4, 0.3) on the planet's sphere (radius 1): the north pole is 14 rows down from the top.
    // The panel's Tile is on, but hidden with the sphere: it does nothing.
    await openApp(
      page,
      '?t=0&explorer.surface=sphere&explorer.x=0.4&explorer.y=0.3&explorer.width=4.5&planet.period=4&export.tile=true',
    );
    const { png, beyond, worst } = await sphereExport(page, 'planet', 1, [0.4, 0.3, 4.5]);
    expect(png.text.Description).toMatch(
      / on the sphere of radius 1 unrolled \(arc lengths: longitude x \/ r from \+z toward \+x, latitude y \/ r\), over x -1\.85 to 2\.65, y -1\.95 to 2\.55; 0 beyond the poles$/,
    );
    expect(beyond.length).toBeGreaterThan((64 / 3) * 15);
    expect(
      beyond.every((b) => b === 0),
      'beyond the poles',
    ).toBe(true);
    expect(worst, 'on the sphere').toBeLessThanOrEqual(SPHERE_TOLERANCE);
    const [tiled] = await exportErrors(page, [{ tile: true }]);
    expect(tiled).toMatch(/a tiled image is one period of the slice: set explorer.surface to plane/);
    // Panned past the north pole: nothing to export.
    await page.evaluate(() => window.noiseLab!.set('explorer.y', 5));
    const [past] = await exportErrors(page, [{}]);
    expect(past).toMatch(/shows none of the sphere/);
  });

  test("on the cloud layer's sphere: the middle of its shell, unrolled", async ({ page }) => {
    // The layer's default deck, 1.015 to 1.055: its noise is shown and exported on radius 1.035.
    await openApp(
      page,
      '?t=0&explorer.surface=sphere&explorer.x=0.4&explorer.y=0.3&explorer.width=5&cloud.shape=layer',
    );
    const r = 0.5 * (1.015 + 1.055);
    // The view's source is the planet; the export asks for the cloud's.
    const { png, beyond, worst } = await sphereExport(page, 'cloud', r, [0.4, 0.3, 5]);
    expect(png.text.Description).toMatch(new RegExp(`^cloud noise .* on the sphere of radius ${r} unrolled`));
    // At radius 1.035 the poles are 1.63 from the equator: 22 rows are beyond them (24 would be at
    // radius 1, 9 at the old shell's 1.375).
    expect(beyond.length).toBe(22 * 22);
    expect(
      beyond.every((b) => b === 0),
      'beyond the poles',
    ).toBe(true);
    expect(worst, 'on the sphere').toBeLessThanOrEqual(SPHERE_TOLERANCE);
  });

  test('bad requests are refused with a clear message', async ({ page }) => {
    await openApp(page, '?t=0');
    const messages = await exportErrors(page, [
      { tile: true },
      { size: 32 },
      { size: 5000 },
      { size: 100.5 },
      { bits: 12 },
      { source: 'moon' },
    ]);
    expect(messages[0]).toMatch(/a tiled image needs a period: set planet.period above 0/);
    expect(messages[1]).toMatch(/size must be a whole number of pixels from 64 to 4096/);
    expect(messages[2]).toMatch(/from 64 to 4096/);
    expect(messages[3]).toMatch(/whole number/);
    expect(messages[4]).toMatch(/bits must be 8 or 16/);
    expect(messages[5]).toMatch(/source must be 'planet' or 'cloud'/);
  });

  test('a large export from the panel shows its progress and downloads a PNG', async ({ page }) => {
    await openApp(page, '?t=0&export.size=2048&planet.octaves=2', { panel: true });
    const button = page.locator('.lil-controller', { hasText: /Save noise PNG|Saving/ });
    const download = page.waitForEvent('download', { timeout: 120_000 });
    await page.evaluate(() =>
      window
        .noiseLab!.gui.controllersRecursive()
        .find((c) => c.property === 'exportPng')!
        .domElement.querySelector('button')!
        .click(),
    );
    await expect(button).toContainText('Saving…');
    const file = await download;
    expect(file.suggestedFilename()).toBe('noise-lab-planet.png');
    await expect(button).toContainText('Save noise PNG');
  });
});
