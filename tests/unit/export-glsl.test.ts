import { readFileSync } from 'node:fs';
import { ShaderChunk } from 'three';
import { describe, expect, it } from 'vitest';
import { USER_CODE_MARK, exportGlsl } from '../../src/exports/glsl';
import { stripComments } from '../../src/shaders/strip';
import { DEFAULT_CODE } from '../../src/custom/templates';
import { BASES } from '../../src/noise/fbm';
import { defaults, type Params } from '../../src/model/params';
import '../../src/shaders';

const { version } = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8')) as {
  version: string;
};

// What the shared GLSL's comments say about the app itself, not about the noise.
const INTERNAL =
  /swiftshader|software rasteri|slider|uniform switch|uniform loop|recompil|\bschema\b|src\/|\.ts\b|readme|light march|each frame|perm-textures/i;

const header = (glsl: string): string => glsl.slice(0, glsl.indexOf('precision highp float;'));

function params(source: 'planet' | 'cloud', values: Record<string, string | number>): Params {
  const p = defaults();
  Object.assign(p[source], values);
  return p;
}

describe('Copy GLSL, as a library file', () => {
  it('its header names the function, its call, its range, the settings it was exported with and the version', () => {
    const p = params('planet', {
      basis: 'worley',
      worleyReturn: 'f2-f1',
      distance: 'manhattan',
      jitter: 0.7,
      fractal: 'ridged',
      octaves: 5,
      frequency: 1.5,
      lacunarity: 2.3,
      persistence: 0.55,
      warp: 0.4,
      seed: 7,
      period: 6,
    });
    const h = header(exportGlsl(p, 'planet'));
    expect(h.length).toBeGreaterThan(0);
    for (const line of h.trimEnd().split('\n')) expect(line).toMatch(/^\/\//);
    expect(h).toContain(`Noise Lab ${version}`);
    expect(h).toMatch(/float noiseLab\(vec3 p\)/);
    expect(h).toMatch(/p: the point to evaluate.*\n.*1\.5 lattice cells a unit/);
    expect(h).toMatch(/returns: 0 to about 1.*\(1 - \|n\|\)\^2/);
    expect(h).toMatch(/n: 2r - 1, r the f2-f1 distance in lattice cells \(manhattan\)/);
    expect(h).toMatch(/basis worley, return f2-f1, distance manhattan, jitter 0\.7\n/);
    expect(h).toMatch(/fractal ridged, octaves 5, frequency 1\.5, lacunarity 2\.3, persistence 0\.55, seed 7\n/);
    expect(h).toMatch(/warp 0\.4: the sum f is taken at p \+ 0\.4 f\(p\)/);
    expect(h).toMatch(/period 6 cells: repeats every 6 \/ 1\.5 = 4 along x, y and z/);
    // How to call it, from three.js and from Shadertoy.
    expect(h).toMatch(/ShaderMaterial\(\{ glslVersion: THREE\.GLSL3.*noiseLab\(vPosition\)/s);
    expect(h).toMatch(/void mainImage\(out vec4 c, in vec2 f\) \{ float n = noiseLab\(/);
  });

  it("names each basis's own settings, and the cloud's time", () => {
    const value = header(
      exportGlsl(params('planet', { basis: 'value', interpolation: 'cubic', fractal: 'turbulence' }), 'planet'),
    );
    expect(value).toMatch(/basis value, interpolation cubic\n/);
    expect(value).toMatch(/returns: 0 to about 1: each octave is \|n\|/);
    expect(value).toMatch(/period none\n/);
    const gabor = header(
      exportGlsl(
        params('cloud', {
          basis: 'gabor',
          gaborDirections: 'anisotropic',
          gaborFrequency: 3,
          orientation: 30,
          bandwidth: 2.5,
          impulses: 6,
        }),
        'cloud',
        2.5,
      ),
    );
    expect(gabor).toMatch(
      /basis gabor, anisotropic, F0 3 cycles a cell, orientation 30°, bandwidth 2\.5, impulses 6 a cell\n/,
    );
    expect(gabor).toMatch(/drift at t = 2\.5 s/);
    expect(gabor).toMatch(/the cloud's noise/);
  });

  it("leaves out the shared GLSL's comments about the app: no comment after the header, none of its internal words anywhere", () => {
    // The chunks do say such things, so there is something to leave out.
    const chunks = ['noise_value', 'noise_fbm', 'noise_controls']
      .map((c) => (ShaderChunk as Record<string, string>)[c]!)
      .join('\n');
    expect(chunks).toMatch(INTERNAL);
    for (const source of ['planet', 'cloud'] as const) {
      for (const basis of BASES) {
        for (const extra of [
          {},
          { fractal: 'ridged', warp: 0.5 },
          { fractal: 'turbulence', period: basis === 'simplex' ? 0 : 4 },
        ] as Record<string, string | number>[]) {
          const glsl = exportGlsl(params(source, { basis, ...extra }), source, 1);
          const what = `${source} ${basis} ${JSON.stringify(extra)}`;
          // The custom basis's own code keeps the user's comments; the rest is the app's, stripped.
          const own =
            basis === 'custom'
              ? glsl.slice(glsl.indexOf(USER_CODE_MARK), glsl.indexOf('float noiseLab(vec3 p) {'))
              : '';
          if (basis === 'custom') expect(own, what).toBe(`${USER_CODE_MARK}\n${DEFAULT_CODE.trimEnd()}\n`);
          const app = glsl.replace(own, '');
          expect(app, what).not.toMatch(INTERNAL);
          expect(app.slice(header(app).length), what).not.toMatch(/\/\/|\/\*/);
        }
      }
    }
  });

  it('stripComments keeps the code and drops line and block comments', () => {
    expect(
      stripComments('// only a comment\nfloat a = 1.0; // trailing\n/* block\n spanning */ int b;\n\n\n\nvoid f() {}'),
    ).toBe('float a = 1.0;\n int b;\n\nvoid f() {}');
  });
});
