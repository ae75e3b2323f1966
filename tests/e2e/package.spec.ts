// The noise package as a user gets it: packed with `npm pack` from a checkout where nothing is
// built (its prepack builds it), installed into a fresh directory outside the repository, then
// used from Node, from a three.js page that Vite builds there, and from a bundler that keeps only
// what is imported. The package README's examples are the ones run here, taken from its text.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { expect, type Page, test } from '@playwright/test';
import { build, preview, type PreviewServer, type Rollup } from 'vite';
import { fractal as sourceFractal, perlin as sourcePerlin } from '../../src/noise/index';
import { openApp, watch } from './helpers';

const ROOT = new URL('../../', import.meta.url).pathname;
const PACKAGE = join(ROOT, 'packages/noise');
/** The environment a user's shell has: the test runner's FORCE_COLOR would colour Node's numbers. */
const { FORCE_COLOR: _, ...env } = process.env;
const npm = (args: string[], cwd: string): string =>
  execFileSync('npm', args, { cwd, env, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
/** Node, run in `cwd` as a user runs it there. */
const node = (args: string[], cwd: string): string =>
  execFileSync(process.execPath, args, { cwd, env, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

/** What the package ships: its manifest, README and licence, the three entries and their declarations. */
const SHIPPED = [
  'package.json',
  'README.md',
  'LICENSE',
  'dist/index.js',
  'dist/glsl.js',
  'dist/wgsl.js',
  'dist/three.js',
  'dist/tsl.js',
  'dist/types/packages/noise/src/index.d.ts',
  'dist/types/packages/noise/src/glsl.d.ts',
  'dist/types/packages/noise/src/wgsl.d.ts',
  'dist/types/packages/noise/src/three.d.ts',
  'dist/types/packages/noise/src/tsl.d.ts',
];

/** The README's examples: on the CPU, GLSL and WGSL text in Node; the three.js and TSL scenes in a page. */
const EXAMPLES = ['cpu.mjs', 'glsl.mjs', 'scene.js', 'tsl-scene.js', 'wgsl.mjs'];

/** The package README's examples, by file name: each code block after a `<!-- package example: NAME -->` line. */
function examples(): Record<string, string> {
  const readme = readFileSync(join(PACKAGE, 'README.md'), 'utf8');
  const out: Record<string, string> = {};
  for (const m of readme.matchAll(/<!-- package example: ([\w.-]+) -->\n```\w*\n([\s\S]*?)\n```/g))
    out[m[1]!] = `${m[2]!}\n`;
  return out;
}

/** The page that draws each noise with the helper into a float target and reads it back, beside the installed twins at the same float32 points. */
const COMPARE = `import * as THREE from 'three';
import { addNoise, noiseChunk, noiseMaterial } from '@noise-lab/noise/three';
import { fractal, fractalD } from '@noise-lab/noise';
import * as GLSL from '@noise-lab/noise/glsl';
const W = 48, H = 24;
const renderer = new THREE.WebGLRenderer();
renderer.setSize(W, H);
const target = new THREE.WebGLRenderTarget(W, H, { type: THREE.FloatType });
const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
const f = Math.fround;
const vertexShader = 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }';
const main = 'out vec4 color; void main() { vec3 p = vec3(gl_FragCoord.xy * vec2(0.173, 0.231) - 3.0, 0.61); color = vec4(noiseLab(p), 0.0, 0.0, 1.0); }';
// The helper's material (its controls uniforms), or one of the constants' texts in a plain ShaderMaterial.
/** Three's own material with the noise added in onBeforeCompile, its controls then changed by set(). */
function hooked(settings, changes) {
  const chunk = noiseChunk(settings);
  const material = new THREE.MeshBasicMaterial();
  material.onBeforeCompile = (shader) => {
    addNoise(shader, chunk);
    shader.vertexShader = shader.vertexShader.replace('#include <project_vertex>', 'gl_Position = vec4(position.xy, 0.0, 1.0);');
    shader.fragmentShader = shader.fragmentShader.replace('#include <dithering_fragment>', '#include <dithering_fragment>\\n  gl_FragColor = vec4(noiseLab(vec3(gl_FragCoord.xy * vec2(0.173, 0.231) - 3.0, 0.61)), 0.0, 0.0, 1.0);');
  };
  chunk.set(changes);
  return material;
}
window.compare = (settings, text, changes) => {
  const material = changes
    ? hooked(settings, changes)
    : text
      ? new THREE.ShaderMaterial({ glslVersion: THREE.GLSL3, vertexShader, fragmentShader: GLSL[text] + main })
      : noiseMaterial(settings, { vertexShader, fragmentShader: main });
  settings = { ...settings, ...changes };
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  const gpu = new Float32Array(4 * W * H);
  renderer.readRenderTargetPixels(target, 0, 0, W, H, gpu);
  renderer.setRenderTarget(null);
  let largest = 0, spread = 0;
  for (let j = 0; j < H; j++) for (let i = 0; i < W; i++) {
    const x = f(f(f(i + 0.5) * f(0.173)) - 3), y = f(f(f(j + 0.5) * f(0.231)) - 3), z = f(0.61);
    const twin = fractal(x, y, z, { octaves: 6, persistence: 0.5, lacunarity: 2, frequency: 1, ...settings });
    largest = Math.max(largest, Math.abs(gpu[4 * (j * W + i)] - twin));
    spread = Math.max(spread, Math.abs(twin));
  }
  material.dispose();
  return { largest, spread, points: W * H };
};
/** The gradients: fractalD(p), or the basis's own (its name + D) against one octave at frequency 1, in rgba. */
window.compareD = (settings, own) => {
  const basis = settings.basis ?? 'perlin';
  const call = own ? basis + 'D(p)' : 'fractalD(p)';
  const fragmentShader = 'out vec4 color; void main() { vec3 p = vec3(gl_FragCoord.xy * vec2(0.173, 0.231) - 3.0, 0.61); color = ' + call + '; }';
  const material = noiseMaterial(settings, { vertexShader, fragmentShader });
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  const gpu = new Float32Array(4 * W * H);
  renderer.readRenderTargetPixels(target, 0, 0, W, H, gpu);
  renderer.setRenderTarget(null);
  const s = { octaves: 6, persistence: 0.5, lacunarity: 2, frequency: 1, ...settings, ...(own ? { octaves: 1, frequency: 1, fractal: 'fbm', warp: 0 } : {}) };
  let value = 0, gradient = 0, size = 0;
  for (let j = 0; j < H; j++) for (let i = 0; i < W; i++) {
    const x = f(f(f(i + 0.5) * f(0.173)) - 3), y = f(f(f(j + 0.5) * f(0.231)) - 3), z = f(0.61);
    const twin = fractalD(x, y, z, s);
    const k = 4 * (j * W + i);
    value = Math.max(value, Math.abs(gpu[k] - twin[0]));
    for (let a = 1; a < 4; a++) gradient = Math.max(gradient, Math.abs(gpu[k + a] - twin[a]));
    size = Math.max(size, Math.hypot(twin[1], twin[2], twin[3]));
  }
  material.dispose();
  return { value, gradient, size, frequency: s.frequency * s.lacunarity ** (s.octaves - 1) };
};
document.body.dataset.ready = '1';
`;

/**
 * The WGSL on WebGPU: a compute shader evaluates noiseLab, fractalD and the basis's own gradient at
 * 3,000 float32 points, beside the installed twins at the same points. No WebGPU is a failure.
 */
const WGSL_PAGE = `import { wgsl } from '@noise-lab/noise/wgsl';
import { fractal, fractalD } from '@noise-lab/noise';
const N = 3000;
const f = Math.fround;
const points = new Float32Array(4 * N);
let seed = 12345;
const random = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);
for (let i = 0; i < N; i++) for (let a = 0; a < 3; a++) points[4 * i + a] = 16 * random() - 8;
let device = null;
async function gpu() {
  if (device) return device;
  if (!navigator.gpu) throw new Error('WebGPU is missing: navigator.gpu is undefined (Chromium needs --enable-unsafe-webgpu, on a secure origin)');
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) throw new Error('WebGPU is missing: requestAdapter() gave no adapter');
  device = await adapter.requestDevice();
  return device;
}
window.runWgsl = async (settings) => {
  const d = await gpu();
  const basis = settings.basis ?? 'perlin';
  const code = wgsl(settings) + \`
@group(0) @binding(0) var<storage, read> points: array<vec4f>;
@group(0) @binding(1) var<storage, read_write> out: array<vec4f>;
@compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3u) {
  let i = id.x;
  if (i >= arrayLength(&points)) { return; }
  let p = points[i].xyz;
  out[3u * i] = vec4f(noiseLab(p), 0.0, 0.0, 0.0);
  out[3u * i + 1u] = fractalD(p);
  out[3u * i + 2u] = \${basis}D(p);
}\`;
  d.pushErrorScope('validation');
  const module = d.createShaderModule({ code });
  const info = await module.getCompilationInfo();
  const errors = info.messages.filter((m) => m.type === 'error');
  if (errors.length) throw new Error('WGSL: ' + errors.map((m) => m.lineNum + ': ' + m.message).join('; '));
  const pipeline = d.createComputePipeline({ layout: 'auto', compute: { module, entryPoint: 'main' } });
  const input = d.createBuffer({ size: points.byteLength, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
  d.queue.writeBuffer(input, 0, points);
  const size = 3 * points.byteLength;
  const output = d.createBuffer({ size, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
  const read = d.createBuffer({ size, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  const group = d.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries: [{ binding: 0, resource: { buffer: input } }, { binding: 1, resource: { buffer: output } }] });
  const encoder = d.createCommandEncoder();
  const pass = encoder.beginComputePass();
  pass.setPipeline(pipeline);
  pass.setBindGroup(0, group);
  pass.dispatchWorkgroups(Math.ceil(N / 64));
  pass.end();
  encoder.copyBufferToBuffer(output, 0, read, 0, size);
  d.queue.submit([encoder.finish()]);
  const error = await d.popErrorScope();
  if (error) throw new Error('WebGPU: ' + error.message);
  await read.mapAsync(GPUMapMode.READ);
  const g = new Float32Array(read.getMappedRange().slice(0));
  read.unmap();
  [input, output, read].forEach((b) => b.destroy());
  const s = { octaves: 6, persistence: 0.5, lacunarity: 2, frequency: 1, ...settings };
  const one = { ...s, octaves: 1, frequency: 1, fractal: 'fbm', warp: 0 };
  let value = 0, gradient = 0, own = 0, spread = 0;
  for (let i = 0; i < N; i++) {
    const [x, y, z] = [points[4 * i], points[4 * i + 1], points[4 * i + 2]];
    const k = 12 * i;
    const twin = fractal(x, y, z, s);
    value = Math.max(value, Math.abs(g[k] - twin));
    spread = Math.max(spread, Math.abs(twin));
    const jet = fractalD(x, y, z, s), basisJet = fractalD(x, y, z, one);
    for (let a = 0; a < 4; a++) {
      gradient = Math.max(gradient, Math.abs(g[k + 4 + a] - jet[a]));
      own = Math.max(own, Math.abs(g[k + 8 + a] - basisJet[a]));
    }
  }
  return { value, gradient, own, spread, points: N, frequency: s.frequency * s.lacunarity ** (s.octaves - 1) };
};
document.body.dataset.ready = '1';
`;

/**
 * The TSL nodes drawn by WebGPURenderer, on WebGPU or on its WebGL2 fallback, into a float target:
 * each pixel holds the noise and the point it was taken at (so the rows' order does not matter),
 * then the gradient at the same pixel. The installed twins are evaluated at those points.
 */
const TSL_PAGE = `import * as THREE from 'three/webgpu';
import { positionGeometry, screenCoordinate, vec3, vec4 } from 'three/tsl';
import { noiseNode } from '@noise-lab/noise/tsl';
import { fractal, fractalD } from '@noise-lab/noise';
const W = 48, H = 24;
window.runTsl = async (settings, forceWebGL, changes) => {
  const renderer = new THREE.WebGPURenderer({ forceWebGL });
  await renderer.init();
  renderer.setSize(W, H);
  const target = new THREE.RenderTarget(W, H, { type: THREE.FloatType });
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  const noise = noiseNode(settings);
  const p = vec3(screenCoordinate.x.mul(0.173).sub(3), screenCoordinate.y.mul(0.231).sub(3), 0.61);
  const draw = async (fragmentNode) => {
    const material = new THREE.MeshBasicNodeMaterial();
    material.vertexNode = vec4(positionGeometry.xy, 0, 1);
    material.fragmentNode = fragmentNode;
    const scene = new THREE.Scene();
    scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
    renderer.setRenderTarget(target);
    await renderer.renderAsync(scene, camera);
    renderer.setRenderTarget(null);
    const pixels = await renderer.readRenderTargetPixelsAsync(target, 0, 0, W, H);
    material.dispose();
    return new Float32Array(pixels);
  };
  if (changes) noise.set(changes);
  const s = { octaves: 6, persistence: 0.5, lacunarity: 2, frequency: 1, ...settings, ...(changes ?? {}) };
  const values = await draw(vec4(noise(p), p.x, p.y, 1));
  const gradients = await draw(noise.gradient(p));
  let value = 0, gradient = 0, spread = 0;
  for (let i = 0; i < W * H; i++) {
    const x = values[4 * i + 1], y = values[4 * i + 2], z = Math.fround(0.61);
    const twin = fractal(x, y, z, s), jet = fractalD(x, y, z, s);
    value = Math.max(value, Math.abs(values[4 * i] - twin));
    spread = Math.max(spread, Math.abs(twin));
    for (let a = 0; a < 4; a++) gradient = Math.max(gradient, Math.abs(gradients[4 * i + a] - jet[a]));
  }
  const backend = renderer.backend.isWebGPUBackend ? 'WebGPU' : 'WebGL2';
  renderer.dispose();
  return { value, gradient, spread, points: W * H, backend, frequency: s.frequency * s.lacunarity ** (s.octaves - 1) };
};
document.body.dataset.ready = '1';
`;

/** The built pages, each with its script. */
const PAGES = {
  index: 'scene.js',
  'tsl-scene': 'tsl-scene.js',
  compare: 'compare.js',
  'compare-wgsl': 'compare-wgsl.js',
  'compare-tsl': 'compare-tsl.js',
};

/** Whether `url` draws a sphere in the noise's greys, as the README's scenes do, within 20 s (a first compile is slow in software). */
async function drawsGreys(page: Page, url: string): Promise<void> {
  await page.setViewportSize({ width: 320, height: 200 });
  await page.goto(url);
  const { PNG } = await import('pngjs');
  const look = async () => {
    const png = PNG.sync.read(await page.locator('canvas').screenshot());
    let lit = 0;
    const greys = new Set<number>();
    for (let i = 0; i < png.data.length; i += 4)
      if (png.data[i]! + png.data[i + 1]! + png.data[i + 2]! > 30) lit++, greys.add(png.data[i]!);
    return { lit: lit / (png.width * png.height) > 0.1, greys: greys.size > 40 };
  };
  await expect.poll(look, { message: url, timeout: 20_000 }).toEqual({ lit: true, greys: true });
}

/** A built comparison page, open and ready. */
async function ready(page: Page, name: string): Promise<void> {
  await page.goto(`${base}${name}.html`);
  await page.waitForFunction(() => document.body.dataset.ready === '1');
}

/** The comparison page's `window[name](...args)`, awaited: each page defines its own function. */
function onPage<R>(page: Page, name: string, ...args: unknown[]): Promise<R> {
  return page.evaluate(([n, a]) => (window as unknown as Record<string, (...x: unknown[]) => unknown>)[n]!(...a), [
    name,
    args,
  ] as [string, unknown[]]) as Promise<R>;
}

/** The GPU's noise within 1e-4 of the twins', its gradient within 1e-4 × the top octave's frequency. */
function agrees(name: string, r: { value: number; gradient: number; frequency: number }): void {
  expect(r.value, name).toBeLessThanOrEqual(1e-4);
  expect(r.gradient, name).toBeLessThanOrEqual(1e-4 * r.frequency);
}

let dir = '';
/** What `npm pack` put in the tarball. */
let packed: string[] = [];
let server: PreviewServer | null = null;
let base = '';

test.beforeAll(async ({}, info) => {
  info.setTimeout(180_000);
  // As on a clean clone after `npm ci`: no dist. `npm pack` must build it (the package's prepack);
  // without that it packs the README, the licence and package.json, and no code.
  rmSync(join(PACKAGE, 'dist'), { recursive: true, force: true });
  dir = mkdtempSync(join(tmpdir(), 'noise-lab-package-'));
  const [report] = JSON.parse(npm(['pack', '--pack-destination', dir, '--json'], PACKAGE)) as {
    filename: string;
    files: { path: string }[];
  }[];
  packed = report!.files.map((f) => f.path);
  expect(packed, 'npm pack with nothing built: the tarball holds the code, so its prepack built it').toEqual(
    expect.arrayContaining(SHIPPED),
  );
  const tarball = report!.filename;
  expect(readdirSync(dir)).toContain(tarball);
  writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'a-user', private: true, type: 'module' }));
  // As a user installs it: the tarball, and three beside it (from this machine, so offline).
  npm(['install', join(dir, tarball), join(ROOT, 'node_modules/three'), '--offline', '--no-audit', '--no-fund'], dir);
  for (const [name, code] of Object.entries(examples())) writeFileSync(join(dir, name), code);
  writeFileSync(join(dir, 'compare.js'), COMPARE);
  writeFileSync(join(dir, 'compare-wgsl.js'), WGSL_PAGE);
  writeFileSync(join(dir, 'compare-tsl.js'), TSL_PAGE);
  // Each page runs its script: the README's two scenes, and the pages that compare.
  for (const [page, script] of Object.entries(PAGES))
    writeFileSync(
      join(dir, `${page}.html`),
      `<!doctype html><link rel="icon" href="data:,"><body style="margin:0"><script type="module" src="./${script}"></script></body>`,
    );
  await build({
    root: dir,
    configFile: false,
    logLevel: 'warn',
    build: {
      outDir: 'dist',
      rollupOptions: {
        input: Object.fromEntries(Object.keys(PAGES).map((page) => [page, join(dir, `${page}.html`)])),
      },
    },
  });
  server = await preview({
    root: dir,
    configFile: false,
    logLevel: 'warn',
    preview: { port: 4391, host: '127.0.0.1' },
  });
  base = server.resolvedUrls!.local[0]!;
});

test.afterAll(async () => {
  await server?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test("installed from its tarball, the README's CPU, GLSL and WGSL examples run in Node as written, and give the twins' values and gradient", () => {
  expect(dir.startsWith(ROOT)).toBe(false);
  const ex = examples();
  expect(Object.keys(ex).sort()).toEqual(EXAMPLES);
  const [first, second, third] = node(['cpu.mjs'], dir).trim().split('\n');
  expect(first).toBe('0.13691995878400012');
  // The gradient: its value is perlin's, its partials central differences of perlin's.
  const jet = third!.split(' ').map(Number);
  expect(jet).toHaveLength(4);
  expect(jet[0]).toBe(0.13691995878400012);
  for (const [a, e] of [
    [1, [1, 0, 0]],
    [2, [0, 1, 0]],
    [3, [0, 0, 1]],
  ] as const) {
    const h = 1e-6;
    const at = (s: number) => sourcePerlin(3.14 + s * e[0], 42 + s * e[1], 7 + s * e[2]);
    expect(Math.abs(jet[a]! - (at(h) - at(-h)) / (2 * h))).toBeLessThan(1e-6);
  }
  const height = sourceFractal(0.3, 0.7, 1.1, {
    basis: 'perlin',
    octaves: 6,
    persistence: 0.5,
    lacunarity: 2,
    frequency: 1.4,
  });
  expect(second!.split(' ').map(Number)[0]).toBe(height);
  expect(node(['glsl.mjs'], dir).trim()).toMatch(
    /^\/\/ noiseLab: procedural noise exported from Noise Lab \d+\.\d+\.\d+, @noise-lab\/noise's simplex ridged\.$/,
  );
  expect(node(['wgsl.mjs'], dir).trim()).toMatch(
    /^\/\/ noiseLab: procedural noise exported from Noise Lab \d+\.\d+\.\d+, @noise-lab\/noise's worley fbm\.$/,
  );
  // Typed: a user's TypeScript finds the declarations through the exports map.
  writeFileSync(
    join(dir, 'typed.ts'),
    "import { fractal, perlin, type FractalSettings } from '@noise-lab/noise';\nimport { glsl, PERLIN } from '@noise-lab/noise/glsl';\nconst s: FractalSettings = { octaves: 4, persistence: 0.5, lacunarity: 2, frequency: 1, basis: 'simplex' };\nconst n: number = perlin(1, 2, 3) + fractal(0, 0, 0, s);\nconst t: string = glsl(s) + PERLIN;\nexport { n, t };\n",
  );
  /** tsc's complaints about `file`, as a user's strict project with Node's resolution has them ('' for none). */
  const tsc = (file: string): string => {
    try {
      node(
        [
          join(ROOT, 'node_modules/typescript/bin/tsc'),
          '--noEmit',
          '--strict',
          '--module',
          'nodenext',
          '--moduleResolution',
          'nodenext',
          '--target',
          'es2022',
          '--skipLibCheck',
          file,
        ],
        dir,
      );
      return '';
    } catch (err) {
      return String((err as { stdout?: string }).stdout);
    }
  };
  expect(tsc('typed.ts')).toBe('');
  writeFileSync(
    join(dir, 'wrong.ts'),
    "import { perlin } from '@noise-lab/noise';\nconst s: string = perlin(1, 2, 3);\nexport { s };\n",
  );
  expect(tsc('wrong.ts')).toMatch(/wrong\.ts\(2,7\): error TS2322: Type 'number' is not assignable to type 'string'/);
  // The entry points are the exports map's: a path inside the package is not one.
  expect(() => node(['--input-type=module', '-e', "await import('@noise-lab/noise/dist/index.js')"], dir)).toThrow(
    /ERR_PACKAGE_PATH_NOT_EXPORTED/,
  );
});

test("the package's README stands alone on npm: no link into the repository, and the examples' five files", () => {
  const readme = readFileSync(join(PACKAGE, 'README.md'), 'utf8');
  // npm's page has no repository beside it: a relative link (../../docs/x.md, LICENSE) goes nowhere.
  const targets = [...readme.matchAll(/\]\(([^)\s]+)\)|(?:href|src)="([^"]+)"/g)].map((m) => (m[1] ?? m[2])!);
  expect(targets.filter((t) => !/^(https:|#)/.test(t))).toEqual([]);
  expect(readme).not.toMatch(/\.\.\//);
  expect(Object.keys(examples()).sort()).toEqual(EXAMPLES);
});

test("the installed twins match the app's noiseLab.sample at 3,000 points, to 1e-4", async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=8');
  const cases: { fn: string; options: Record<string, unknown>; n: number; twin: string }[] = [
    { fn: 'perlin', options: {}, n: 1000, twin: 'perlin(x, y, z)' },
    { fn: 'value', options: { interpolation: 'cubic' }, n: 500, twin: "value(x, y, z, 'cubic')" },
    { fn: 'simplex', options: {}, n: 500, twin: 'simplex(x, y, z)' },
    {
      fn: 'fbm',
      options: {
        basis: 'perlin',
        fractal: 'ridged',
        octaves: 5,
        persistence: 0.5,
        lacunarity: 2,
        frequency: 1.3,
        warp: 0.3,
        seed: 7,
      },
      n: 500,
      twin: "fractal(x, y, z, { basis: 'perlin', fractal: 'ridged', octaves: 5, persistence: 0.5, lacunarity: 2, frequency: 1.3, warp: 0.3, seed: 7 })",
    },
    {
      fn: 'fbm',
      options: { basis: 'worley', octaves: 3, persistence: 0.5, lacunarity: 2, frequency: 1.1, period: 4 },
      n: 300,
      twin: "fractal(x, y, z, { basis: 'worley', octaves: 3, persistence: 0.5, lacunarity: 2, frequency: 1.1, period: 4 })",
    },
    {
      fn: 'gabor',
      options: { frequency: 2, impulses: 8 },
      n: 200,
      twin: 'gabor(x, y, z, { frequency: 2, impulses: 8 })',
    },
  ];
  let s = 38;
  const rnd = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;
  let total = 0;
  for (const c of cases) {
    const points = Array.from({ length: 3 * c.n }, () => Math.fround((rnd() * 2 - 1) * 6));
    const gpu = await page.evaluate(
      async ([fn, pts, o]) =>
        Array.from(await window.noiseLab!.sample(fn as 'perlin', new Float32Array(pts as number[]), o as object)),
      [c.fn, points, c.options] as const,
    );
    writeFileSync(join(dir, 'points.json'), JSON.stringify(points));
    const script = `import { readFileSync } from 'node:fs';
import { perlin, value, simplex, fractal, gabor } from '@noise-lab/noise';
const p = JSON.parse(readFileSync('points.json', 'utf8'));
const out = [];
for (let i = 0; i < p.length; i += 3) { const [x, y, z] = [p[i], p[i + 1], p[i + 2]]; out.push(${c.twin}); }
console.log(JSON.stringify(out));`;
    const twins = JSON.parse(node(['--input-type=module', '-e', script], dir)) as number[];
    expect(twins).toHaveLength(c.n);
    const largest = Math.max(...twins.map((t, i) => Math.abs(t - gpu[i]!)));
    console.log(`${c.fn} ${JSON.stringify(c.options)}: ${c.n} points, largest difference ${largest.toExponential(2)}`);
    expect(largest, c.fn).toBeLessThanOrEqual(1e-4);
    expect(Math.max(...twins.map(Math.abs)), `${c.fn} is not flat`).toBeGreaterThan(0.2);
    total += c.n;
  }
  expect(total).toBe(3000);
});

test("a three.js page built with Vite from the install: the helper's GPU values match the installed twins to 1e-4, and the README's scene draws", async ({
  page,
}) => {
  const w = watch(page);
  await ready(page, 'compare');
  const settings = [
    {},
    { basis: 'value', interpolation: 'linear', octaves: 3 },
    { basis: 'simplex', fractal: 'turbulence', octaves: 4, frequency: 1.7 },
    { basis: 'worley', worleyReturn: 'f2-f1', distance: 'chebyshev', octaves: 2 },
    { basis: 'perlin', period: 4, seed: 3, warp: 0.25 },
    { basis: 'gabor', octaves: 1, gaborFrequency: 2, impulses: 6 },
  ];
  const texts = [
    ['PERLIN', 'perlin'],
    ['VALUE', 'value'],
    ['SIMPLEX', 'simplex'],
    ['WORLEY', 'worley'],
    ['GABOR', 'gabor'],
  ] as const;
  // Added to three's MeshBasicMaterial in onBeforeCompile, then its uniforms changed before the draw.
  const hooks = [
    [
      { basis: 'simplex', octaves: 6 },
      { octaves: 2, persistence: 0.7, frequency: 1.9, warp: 0.2 },
    ],
    [
      { basis: 'gabor', octaves: 1 },
      { gaborFrequency: 3, bandwidth: 2.5 },
    ],
  ] as const;
  for (const [s, text, changes] of [
    ...settings.map((x) => [x, null, null] as const),
    ...texts.map(([t, basis]) => [{ basis }, t, null] as const),
    ...hooks.map(([x, c]) => [x, null, c] as const),
  ]) {
    const r = await onPage<{ largest: number; spread: number; points: number }>(page, 'compare', s, text, changes);
    const name = `${text ?? (changes ? `addNoise, then set(${JSON.stringify(changes)})` : 'noiseMaterial')} ${JSON.stringify(s)}`;
    console.log(`${name}: ${r.points} pixels, largest difference ${r.largest.toExponential(2)}`);
    expect(r.largest, name).toBeLessThanOrEqual(1e-4);
    expect(r.spread, `${name} is not flat`).toBeGreaterThan(0.1);
  }
  // The README's three.js example: the sphere drawn in the noise's greys, the background black.
  await drawsGreys(page, base);
  expect(w.errors).toEqual([]);
});

test("the GLSL's gradients, fractalD and each basis's own, match the installed twins' to 1e-4 × the top octave's frequency", async ({
  page,
}) => {
  const w = watch(page);
  await ready(page, 'compare');
  for (const [s, own] of [
    [{}, false],
    [{ fractal: 'ridged', octaves: 4 }, false],
    [{ basis: 'value', interpolation: 'cubic', octaves: 3, warp: 0.2 }, false],
    [{ basis: 'simplex', fractal: 'turbulence', octaves: 4, frequency: 1.7 }, false],
    [{ basis: 'worley', worleyReturn: 'f2', octaves: 2 }, false],
    [{ basis: 'gabor', octaves: 1, gaborFrequency: 2, impulses: 6 }, false],
    [{ basis: 'perlin', period: 4, seed: 3 }, true],
    [{ basis: 'value', interpolation: 'cosine', seed: 2 }, true],
    [{ basis: 'simplex' }, true],
    [{ basis: 'worley', distance: 'manhattan' }, true],
    [{ basis: 'gabor', impulses: 4 }, true],
  ] as const) {
    const r = await onPage<{ value: number; gradient: number; size: number; frequency: number }>(
      page,
      'compareD',
      s,
      own,
    );
    const name = `${own ? `${(s as { basis?: string }).basis}D` : 'fractalD'} ${JSON.stringify(s)}`;
    console.log(
      `${name}: value ${r.value.toExponential(2)}, gradient ${r.gradient.toExponential(2)} of ${r.size.toFixed(2)}`,
    );
    agrees(name, r);
    expect(r.size, `${name} is not flat`).toBeGreaterThan(0.5);
  }
  expect(w.errors).toEqual([]);
});

test("the WGSL on WebGPU: every basis and fractal, and their gradients, match the installed twins at 3,000 points, to 1e-4 (gradients × the top octave's frequency)", async ({
  page,
}) => {
  const w = watch(page);
  await ready(page, 'compare-wgsl');
  for (const s of [
    {},
    { seed: 7, fractal: 'ridged', octaves: 4 },
    { fractal: 'turbulence', warp: 0.3, octaves: 3 },
    { period: 4, seed: 3, octaves: 4 },
    { basis: 'value', interpolation: 'linear', octaves: 3 },
    { basis: 'value', interpolation: 'cosine', seed: 2, octaves: 3 },
    { basis: 'value', interpolation: 'cubic', octaves: 2, period: 8 },
    { basis: 'value', octaves: 4 },
    { basis: 'simplex', octaves: 4, frequency: 1.7 },
    { basis: 'simplex', seed: 5, fractal: 'ridged', octaves: 3 },
    { basis: 'worley', octaves: 2 },
    { basis: 'worley', worleyReturn: 'f2', distance: 'manhattan', jitter: 0.5, octaves: 2 },
    { basis: 'worley', worleyReturn: 'f2-f1', distance: 'chebyshev', octaves: 2, period: 4 },
    { basis: 'gabor', octaves: 1, impulses: 6 },
    { basis: 'gabor', octaves: 2, isotropic: false, orientation: 0.6, gaborFrequency: 3, period: 4 },
  ]) {
    const r = await onPage<{
      value: number;
      gradient: number;
      own: number;
      spread: number;
      points: number;
      frequency: number;
    }>(page, 'runWgsl', s);
    const name = JSON.stringify(s);
    console.log(
      `WGSL ${name}: ${r.points} points, noiseLab ${r.value.toExponential(2)}, fractalD ${r.gradient.toExponential(2)}, basis D ${r.own.toExponential(2)}`,
    );
    agrees(name, r);
    expect(r.own, name).toBeLessThanOrEqual(1e-4);
    expect(r.spread, `${name} is not flat`).toBeGreaterThan(0.1);
  }
  expect(w.errors).toEqual([]);
});

test("the TSL nodes in WebGPURenderer, on WebGPU and on its WebGL2 fallback: the noise and its gradient match the installed twins to 1e-4 (the gradient × the top octave's frequency), set() included", async ({
  page,
}) => {
  const w = watch(page);
  await ready(page, 'compare-tsl');
  for (const forceWebGL of [false, true])
    for (const [s, changes] of [
      [{}, null],
      [{ basis: 'value', interpolation: 'cubic', octaves: 3 }, null],
      [
        { basis: 'simplex', fractal: 'ridged', octaves: 4 },
        { persistence: 0.6, frequency: 1.3 },
      ],
      [{ basis: 'worley', worleyReturn: 'f2-f1', octaves: 2 }, { jitter: 0.6 }],
      [
        { basis: 'gabor', octaves: 1 },
        { gaborFrequency: 3, impulses: 4 },
      ],
      [{ period: 4, seed: 3, warp: 0.2, octaves: 3 }, { octaves: 4 }],
    ] as const) {
      const r = await onPage<{
        value: number;
        gradient: number;
        spread: number;
        points: number;
        backend: string;
        frequency: number;
      }>(page, 'runTsl', s, forceWebGL, changes);
      const name = `${r.backend} ${JSON.stringify(s)}${changes ? `, then set(${JSON.stringify(changes)})` : ''}`;
      console.log(
        `TSL ${name}: ${r.points} pixels, value ${r.value.toExponential(2)}, gradient ${r.gradient.toExponential(2)}`,
      );
      expect(r.backend).toBe(forceWebGL ? 'WebGL2' : 'WebGPU');
      agrees(name, r);
      expect(r.spread, `${name} is not flat`).toBeGreaterThan(0.1);
    }
  expect(w.errors).toEqual([]);
  // The README's TSL example as written, on the renderer's WebGL2 fallback: headless Chromium here
  // does not present a WebGPU canvas (its frames drop the instance), so the page has no
  // navigator.gpu, as a browser without WebGPU has none. The nodes' WebGPU half is checked above.
  const own = await page.context().newPage();
  await own.addInitScript(() => Object.defineProperty(navigator, 'gpu', { value: undefined }));
  const errors: string[] = [];
  own.on('pageerror', (e) => errors.push(String(e)));
  own.on('console', (m) => void (m.type() === 'error' && errors.push(m.text())));
  await drawsGreys(own, `${base}tsl-scene.html`);
  expect(errors).toEqual([]);
});

test('importing only perlin costs under 5 KB gzipped, bundled from the install', async () => {
  const entry = join(dir, 'only-perlin.js');
  writeFileSync(entry, "import { perlin } from '@noise-lab/noise';\nconsole.log(perlin(3.14, 42, 7));\n");
  const result = await build({
    root: dir,
    configFile: false,
    logLevel: 'warn',
    build: { write: false, minify: true, lib: { entry, formats: ['es'], fileName: 'only-perlin' } },
  });
  const chunks = (Array.isArray(result) ? result : [result])
    .flatMap((o) => (o as Rollup.RollupOutput).output)
    .filter((c): c is Rollup.OutputChunk => c.type === 'chunk');
  const bytes = chunks.reduce((n, c) => n + gzipSync(c.code, { level: 9 }).length, 0);
  console.log(`import { perlin }: ${bytes} bytes gzipped`);
  expect(bytes).toBeLessThan(5 * 1024);
  // And the whole entry is more: the bundle kept only Perlin.
  writeFileSync(entry, "import * as all from '@noise-lab/noise';\nconsole.log(Object.values(all).length);\n");
  const whole = await build({
    root: dir,
    configFile: false,
    logLevel: 'warn',
    build: { write: false, minify: true, lib: { entry, formats: ['es'], fileName: 'all' } },
  });
  const wholeBytes = (Array.isArray(whole) ? whole : [whole])
    .flatMap((o) => (o as Rollup.RollupOutput).output)
    .filter((c): c is Rollup.OutputChunk => c.type === 'chunk')
    .reduce((n, c) => n + gzipSync(c.code, { level: 9 }).length, 0);
  expect(wholeBytes).toBeGreaterThan(2 * bytes);
});

test('npm publish --dry-run lists the built modules, their declarations, the README, the licence and package.json: no tests, no app, no pictures', () => {
  // Its prepack already built dist, in the pack above: --ignore-scripts spares a second build.
  const out = JSON.parse(npm(['publish', '--dry-run', '--json', '--ignore-scripts'], PACKAGE)) as Record<
    string,
    { name: string; version: string; files: { path: string }[] }
  >;
  const pkg = out['@noise-lab/noise']!;
  expect(pkg.version).toBe(JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).version);
  const files = pkg.files.map((f) => f.path);
  expect(files).toEqual(expect.arrayContaining(SHIPPED));
  // What the pack that the install used held, no more and no less.
  expect([...files].sort()).toEqual([...packed].sort());
  for (const f of files) {
    expect(f, f).toMatch(/^(package\.json|README\.md|LICENSE|dist\/.+\.(js|d\.ts))$/);
    expect(f, f).not.toMatch(/test|spec|\.png$|\/app\.|main\.|bench|sampler|gui/);
  }
});
