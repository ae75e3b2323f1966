import { expect, test, type Page } from '@playwright/test';
import { openApp } from './helpers';

/** Random points in [-8, 8]³ and a few far out, as the GPU sees them. */
function points(): number[] {
  let s = 99;
  const rnd = (): number => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296);
  const out: number[] = [];
  for (let i = 0; i < 1536; i++) out.push(Math.fround((rnd() * 2 - 1) * 8));
  for (let i = 0; i < 512; i++) out.push(Math.fround((rnd() * 2 - 1) * 60));
  return out;
}

/** The export compiled alone in a fresh WebGL2 context (not three's), evaluated at the points. */
async function runExport(page: Page, glsl: string, pts: number[]): Promise<number[]> {
  return page.evaluate(([source, p]) => {
    const gl = document.createElement('canvas').getContext('webgl2')!;
    const shader = (type: number, text: string): WebGLShader => {
      const sh = gl.createShader(type)!;
      gl.shaderSource(sh, text);
      gl.compileShader(sh);
      if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(sh) ?? 'compile failed');
      return sh;
    };
    const program = gl.createProgram()!;
    gl.attachShader(program, shader(gl.VERTEX_SHADER, '#version 300 es\nin vec2 a;\nvoid main() { gl_Position = vec4(a, 0.0, 1.0); }'));
    gl.attachShader(program, shader(gl.FRAGMENT_SHADER, `#version 300 es\n${source}\nuniform highp sampler2D points;\nout vec4 color;\nvoid main() {\n  uint b = floatBitsToUint(noiseLab(texelFetch(points, ivec2(gl_FragCoord.xy), 0).xyz));\n  color = vec4(uvec4(b, b >> 8u, b >> 16u, b >> 24u) & 255u) / 255.0;\n}`));
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program) ?? 'link failed');
    gl.useProgram(program);
    const n = p.length / 3, w = 256, h = Math.ceil(n / w);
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
  }, [glsl, pts] as const);
}

const CASES: [string, string][] = [
  ['planet', ''],
  ['planet', 'planet.basis=value&planet.interpolation=cubic&planet.fractal=ridged&planet.seed=7'],
  ['planet', 'planet.basis=simplex&planet.fractal=turbulence&planet.warp=0.4&planet.seed=3'],
  ['planet', 'planet.basis=worley&planet.worleyReturn=f2-f1&planet.distance=manhattan&planet.period=8&planet.lacunarity=2.3'],
  ['planet', 'planet.basis=gabor&planet.gaborDirections=anisotropic&planet.orientation=30&planet.impulses=6&planet.fractal=ridged&planet.octaves=3'],
  ['cloud', ''],
  ['cloud', 'cloud.basis=value&cloud.interpolation=linear&cloud.fractal=turbulence&cloud.period=5&animation.loop=6'],
];

test.describe('Copy GLSL', () => {
  for (const [source, query] of CASES) {
    test(`the exported ${source} noise, compiled alone, matches noiseLab.sample('${source}'): ${query || 'defaults'}`, async ({ page }) => {
      await openApp(page, `?t=2.5&cloud.quality=low&${query}`);
      const glsl = await page.evaluate((s) => window.noiseLab!.exportGlsl(s as 'planet' | 'cloud'), source);
      // Self-contained: nothing for the caller to bind or include.
      expect(glsl).not.toMatch(/\buniform\b|\btexture\w*\s*\(|#include|sampler/);
      expect(glsl).toMatch(/float noiseLab\(vec3 p\)/);
      expect(glsl).toMatch(/ShaderMaterial/);
      expect(glsl).toMatch(/mainImage/);
      const pts = points();
      const app = await page.evaluate(async ([s, p]) => Array.from(await window.noiseLab!.sample(s as 'planet', new Float32Array(p))), [source, pts] as const);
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
    const b = await page.evaluate(() => (window.noiseLab!.set('planet.seed', 5), window.noiseLab!.exportGlsl('planet')));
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
