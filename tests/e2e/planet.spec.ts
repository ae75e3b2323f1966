import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { fbmD } from '../../src/noise/fbm';
import { twinHeights } from '../../src/gpu/palette-levels';
import { objectNoise } from '../../src/model/object-noise';
import type { Params } from '../../src/model/params';
import { heightFrame, heightKind, type HeightRule } from '../../src/model/planet-heights';
import { diffFraction, differenceMask, meanLuma, openApp, shoot, toScreen } from './helpers';

test('at Detail 128 every vertex gets the full fBm and its analytic gradient', async ({ page }) => {
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=128&planet.octaves=8');
  const got = await page.evaluate(() => {
    const { app } = window.noiseLab!;
    const geometry = app.planet.mesh.geometry;
    const position = geometry.getAttribute('position');
    const count = position.count;
    const picks = Array.from({ length: 64 }, (_, k) => Math.floor((k * count) / 64) + (k % 7));
    const baked = app.planet.readHeights(app.renderer, picks);
    return {
      count,
      triangles: geometry.index!.count / 3,
      baked,
      positions: picks.map((i) => [position.getX(i), position.getY(i), position.getZ(i)]),
    };
  });
  expect(got.triangles).toBe(20 * 129 * 129);
  expect(got.baked).not.toBeNull();
  const s = { octaves: 8, persistence: 0.5, lacunarity: 2, frequency: 1.4 };
  let worst = 0;
  got.positions.forEach(([x, y, z], k) => {
    const r = Math.hypot(x!, y!, z!);
    const ref = fbmD(x! / r, y! / r, z! / r, s);
    got.baked![k]!.forEach((v, a) => (worst = Math.max(worst, Math.abs(v - ref[a]!) / (a === 0 ? 1 : 10))));
  });
  // Height to 1e-4, and the gradient (which runs to tens) to 1e-3.
  expect(worst).toBeLessThan(1e-4);
});

test('the planet hides the cloud behind it, and the cloud veils the planet in front of it', async ({ page }) => {
  const frame = async (query: string) => {
    await openApp(page, `?t=2&cloud.quality=high&${query}`);
    return shoot(page);
  };
  const differs = (a: PNG, b: PNG, i: number, tol: number) =>
    [0, 1, 2].some((c) => Math.abs(a.data[i * 4 + c]! - b.data[i * 4 + c]!) > tol);
  /** Where cloud and planet share pixels: how many, and how many show only the planet or the planet through the cloud. */
  const overlaps = async (cam: string) => {
    const both = await frame(cam);
    const planet = await frame(`${cam}&cloud.enabled=false`);
    const cloud = await frame(`${cam}&planet.enabled=false`);
    const empty = await frame(`${cam}&cloud.enabled=false&planet.enabled=false`);
    let overlap = 0,
      hidden = 0,
      veiled = 0;
    for (let i = 0; i < both.width * both.height; i++) {
      if (!differs(cloud, empty, i, 8) || !differs(planet, empty, i, 8)) continue;
      overlap++;
      if (!differs(both, planet, i, 2)) hidden++;
      else if (differs(both, planet, i, 12)) veiled++;
    }
    return { overlap, hidden: hidden / overlap, veiled: veiled / overlap };
  };
  // From the start, the cloud stands in front of the planet's right side: it veils it.
  const front = await overlaps('cam=0,0.35,3.7');
  expect(front.overlap).toBeGreaterThan(500);
  expect(front.veiled).toBeGreaterThan(0.5);
  expect(front.hidden).toBeLessThan(0.1);
  // From the far side, the planet stands between the camera and most of the cloud: it hides it.
  const behind = await overlaps('cam=-3.2,0.6,-1.7');
  expect(behind.overlap).toBeGreaterThan(500);
  expect(behind.hidden).toBeGreaterThan(0.5);
  expect(behind.veiled).toBeLessThan(0.3);
});

test('without EXT_color_buffer_float the vertex shader computes the heights each frame, and the picture is the same', async ({
  page,
}) => {
  const baked = async () => {
    await openApp(page, '?t=2&cloud.enabled=false&planet.octaves=8');
    return { baked: await page.evaluate(() => window.noiseLab!.app.planet.baked), shot: await shoot(page) };
  };
  const withExt = await baked();
  await page.addInitScript(() => {
    // Hide the extension as a GPU without float render targets would.
    const proto = WebGL2RenderingContext.prototype;
    const get = proto.getExtension,
      list = proto.getSupportedExtensions;
    proto.getExtension = function (this: WebGL2RenderingContext, name: string) {
      return name === 'EXT_color_buffer_float' ? null : (get as (n: string) => unknown).call(this, name);
    } as unknown as typeof get;
    proto.getSupportedExtensions = function (this: WebGL2RenderingContext) {
      return (list.call(this) ?? []).filter((n) => n !== 'EXT_color_buffer_float');
    };
  });
  const without = await baked();
  expect([withExt.baked, without.baked]).toEqual([true, false]);
  expect(meanLuma(without.shot)).toBeGreaterThan(10);
  // The same float32 fBm either way: at most a few pixels differ, by a level or two.
  expect(diffFraction(withExt.shot, without.shot, 2)).toBeLessThan(0.001);
});

/** Where the planet drew, as a mask: a frame with it against the same frame without it. */
async function planetMask(
  page: Page,
  query: string,
): Promise<{ mask: Uint8Array; width: number; centre: number[]; radius: (r: number) => number; core: number }> {
  await openApp(page, `?t=0&cloud.enabled=false&view.autoRotate=false&${query}`);
  // Light the face the camera sees, so the night side does not pass for empty space.
  const { camera, core } = await page.evaluate(async () => {
    const { app } = window.noiseLab!;
    app.planet.mesh.material.uniforms.uSunDirection!.value.copy(app.camera.position).normalize();
    await window.noiseLab!.renderAt(0);
    return { camera: app.camera.position.toArray(), core: Number(app.planet.mesh.material.defines.CORE_RADIUS) };
  });
  // A point on the silhouette of a sphere of radius 1 seen from the camera (up × camera, scaled).
  const d = Math.hypot(...camera);
  const k = d / Math.sqrt(d * d - 1) / Math.hypot(camera[2]!, camera[0]!);
  const [centre, edge] = await toScreen(page, [
    [0, 0, 0],
    [camera[2]! * k, 0, -camera[0]! * k],
  ]);
  const unit = Math.hypot(edge!.x - centre!.x, edge!.y - centre!.y);
  const on = await shoot(page);
  await page.evaluate(() => (window.noiseLab!.set('planet.enabled', false), window.noiseLab!.renderAt(0)));
  const mask = differenceMask(on, await shoot(page), 8);
  // A sphere of radius r subtends asin(r / d): its silhouette is that much wider on screen.
  const radius = (r: number) => (unit * Math.tan(Math.asin(Math.min(r / d, 0.999)))) / Math.tan(Math.asin(1 / d));
  return { mask, width: on.width, centre: [centre!.x, centre!.y], radius, core };
}

test("at the schema's extreme corners the planet stays a body: solid to the core, no spike past its amplitude", async ({
  page,
}) => {
  const corners = [
    'planet.persistence=1&planet.octaves=10&planet.lacunarity=1.5&planet.frequency=2',
    'planet.persistence=1&planet.octaves=10&planet.lacunarity=4&planet.frequency=8&planet.warp=2',
    'planet.persistence=1&planet.octaves=10&planet.fractal=ridged&planet.frequency=0.1&planet.lacunarity=4',
    'planet.persistence=0&planet.octaves=1&planet.frequency=8&planet.fractal=turbulence',
  ];
  for (const corner of corners) {
    const {
      mask,
      width,
      centre,
      radius,
      core: coreRadius,
    } = await planetMask(page, `planet.amplitude=0.5&planet.detail=64&${corner}`);
    const [cx, cy] = centre as [number, number];
    // Amplitude is the largest displacement (within the 10% its measure allows): the surface within 1 ± 0.5 · 1.1.
    expect(coreRadius).toBeGreaterThan(0.2);
    const outer = radius(1 + 0.5 * 1.1) + 2,
      core = radius(coreRadius) * 0.9;
    let outside = 0,
      holes = 0,
      drawn = 0;
    mask.forEach((m, i) => {
      const r = Math.hypot((i % width) + 0.5 - cx, Math.floor(i / width) + 0.5 - cy);
      if (m) drawn++;
      if (m && r > outer) outside++;
      if (!m && r < core) holes++;
    });
    expect(drawn, corner).toBeGreaterThan(1000);
    expect(outside, `${corner}: pixels past the largest radius`).toBe(0);
    expect(holes, `${corner}: holes in the core`).toBe(0);
  }
  // Value noise's cubic overshoots its lattice values, the widest range of any basis: a body still.
  const cubic = await planetMask(
    page,
    'planet.amplitude=0.5&planet.detail=64&planet.basis=value&planet.interpolation=cubic&planet.persistence=1&planet.octaves=10&planet.lacunarity=1',
  );
  const core = cubic.radius(cubic.core) * 0.9;
  let holes = 0;
  cubic.mask.forEach((m, i) => {
    if (
      !m &&
      Math.hypot((i % cubic.width) + 0.5 - cubic.centre[0]!, Math.floor(i / cubic.width) + 0.5 - cubic.centre[1]!) <
        core
    )
      holes++;
  });
  expect(holes).toBe(0);
});

/** How far each basis's outline may lie from Perlin's, as a share of its mean radius on screen,
 * normalised: measured 0.2% (simplex), 0.9% and 0.4% (the Worley returns), and 4.1% for value
 * noise, whose heights crowd its extremes less; as they come, 34% and 13%. */
const SIZE_SPREAD: Record<string, number> = {
  simplex: 0.015,
  value: 0.045,
  'worley f2 manhattan': 0.015,
  'worley f2-f1': 0.015,
};

// Amplitude is the largest displacement (README: r = 1 + Amplitude × (h − centre) / reach): the
// silhouette is where the displaced surface's points project furthest out, so it is measured
// against points displaced by that rule from the planet's own noise (sample('planet')) and its
// frame (uHeightFrame), for each basis and the Worley returns whose h reaches furthest (1.92) and
// least far (0.14) on the sphere; then the last of them as it comes (r = 1 + Amplitude × h).
test("the displaced radius follows Amplitude's rule: each basis's silhouette lies where its displaced points project, and every basis makes a planet of one size", async ({
  page,
}) => {
  await openApp(page, '?t=1&view.autoRotate=false&cloud.enabled=false&planet.palette=cosine&planet.detail=96');
  await page.evaluate(() => (window.noiseLab!.set('planet.enabled', false), window.noiseLab!.renderAt(1)));
  const empty = await shoot(page);
  await page.evaluate(() => window.noiseLab!.set('planet.enabled', true));
  const [centre] = await toScreen(page, [[0, 0, 0]]);
  const mean: Record<string, number> = {};
  // Gabor's planet takes a minute to bake here: amplitude.test.ts has its range on the float64 twin.
  const cases = [
    ['perlin', {}],
    ['simplex', { 'planet.basis': 'simplex' }],
    ['value', { 'planet.basis': 'value' }],
    ['worley f2 manhattan', { 'planet.basis': 'worley', 'planet.worleyReturn': 'f2', 'planet.distance': 'manhattan' }],
    ['worley f2-f1', { 'planet.basis': 'worley', 'planet.worleyReturn': 'f2-f1', 'planet.distance': 'euclidean' }],
    [
      'worley f2 manhattan, as it comes',
      {
        'planet.worleyReturn': 'f2',
        'planet.distance': 'manhattan',
        'planet.heights': 'as it comes',
        'planet.amplitude': 0.24,
      },
    ],
    [
      'worley f2-f1, as it comes',
      {
        'planet.worleyReturn': 'f2-f1',
        'planet.distance': 'euclidean',
        'planet.heights': 'as it comes',
        'planet.amplitude': 0.24,
      },
    ],
  ] as const;
  for (const [name, values] of cases) {
    await page.evaluate(
      async (v) => {
        for (const [k, x] of Object.entries(v)) window.noiseLab!.set(k, x);
        await window.noiseLab!.renderAt(1);
      },
      values as Record<string, string | number>,
    );
    const planet = differenceMask(await shoot(page), empty, 3);
    // Directions near the limb at 480 angles round it, about the tangent,
    // displaced by the rule and projected: in each of 48 sectors the furthest out is where the
    // silhouette's furthest point in that sector must be.
    const { limb, frame, params } = await page.evaluate(async () => {
      const { app } = window.noiseLab!;
      app.camera.updateMatrixWorld();
      const mesh = app.planet.mesh;
      mesh.updateMatrixWorld();
      const toPlanet = mesh.matrixWorld.clone().invert();
      const toCamera = app.camera.position.clone().normalize();
      const right = app.camera.position.clone().set(1, 0, 0).applyQuaternion(app.camera.quaternion);
      const up = toCamera.clone().cross(right).normalize();
      // A sphere of radius r is tangent to the view asin(r / distance) toward the camera from the
      // plane through its centre: 16° at r = 1, 23° at 1.46 here; 4° to 30° cover every basis.
      const angles = 480,
        tilts = 27,
        dirs: number[] = [];
      for (let a = 0; a < angles; a++)
        for (let b = 0; b < tilts; b++) {
          const theta = (2 * Math.PI * a) / angles,
            beta = ((4 + b) * Math.PI) / 180;
          const n = right
            .clone()
            .multiplyScalar(Math.cos(theta))
            .addScaledVector(up, Math.sin(theta))
            .multiplyScalar(Math.cos(beta))
            .addScaledVector(toCamera, Math.sin(beta))
            .transformDirection(toPlanet);
          dirs.push(n.x, n.y, n.z);
        }
      const h = await window.noiseLab!.sample('planet', new Float32Array(dirs));
      const amplitude = window.noiseLab!.params.planet.amplitude as number;
      const [c, scale] = mesh.material.uniforms.uHeightFrame!.value as number[];
      const rect = app.canvas.getBoundingClientRect();
      const points = dirs
        .map((_, k) => k)
        .filter((k) => k % 3 === 0)
        .map((k3) => {
          const k = k3 / 3;
          const s = app.camera.position
            .clone()
            .set(dirs[k3]!, dirs[k3 + 1]!, dirs[k3 + 2]!)
            .multiplyScalar(1 + amplitude * (h[k]! - c!) * scale!)
            .applyMatrix4(mesh.matrixWorld)
            .project(app.camera);
          return [((s.x + 1) / 2) * rect.width, ((1 - s.y) / 2) * rect.height] as [number, number];
        });
      return {
        limb: points,
        frame: [c!, scale!],
        params: JSON.parse(JSON.stringify(window.noiseLab!.params)) as Params,
      };
    });
    // The frame the shader reads is the one the float64 twins give in Node: the same measure.
    const own = params.planet;
    const twins = heightFrame(
      twinHeights(objectNoise(params, 'planet').settings),
      heightKind(own as { basis?: string; fractal?: string }),
      (own.heights ?? 'normalised') as HeightRule,
    );
    expect(Math.abs(frame[0]! - twins.centre), `${name}: centre`).toBeLessThan(1e-9);
    expect(Math.abs(frame[1]! - twins.scale), `${name}: scale`).toBeLessThan(1e-9);
    const sectors = 48,
      sector = (x: number, y: number) =>
        Math.floor(((Math.atan2(y - centre!.y, x - centre!.x) + Math.PI) / (2 * Math.PI)) * sectors) % sectors;
    const want = new Array<number>(sectors).fill(0),
      got = new Array<number>(sectors).fill(0);
    for (const [x, y] of limb)
      want[sector(x, y)] = Math.max(want[sector(x, y)]!, Math.hypot(x - centre!.x, y - centre!.y));
    // The silhouette: the furthest planet pixel's centre from the planet's, in each sector.
    for (let i = 0; i < planet.length; i++) {
      if (!planet[i]) continue;
      const x = (i % empty.width) + 0.5,
        y = Math.floor(i / empty.width) + 0.5;
      got[sector(x, y)] = Math.max(got[sector(x, y)]!, Math.hypot(x - centre!.x, y - centre!.y));
    }
    const errors = want.map((w, k) => Math.abs(got[k]! - w));
    const sum = got.reduce((a, b) => a + b, 0);
    errors.sort((a, b) => a - b);
    mean[name] = sum / sectors;
    console.log(
      `${name}: silhouette ${mean[name]!.toFixed(1)} px out on average, ${errors[errors.length >> 1]!.toFixed(2)} px from the rule's (median), ${errors[Math.floor(0.9 * errors.length)]!.toFixed(2)} px (90th percentile)`,
    );
    expect(errors[errors.length >> 1], name).toBeLessThan(1);
    expect(errors[Math.floor(0.9 * errors.length)], name).toBeLessThan(2);
  }
  // Normalised, every basis's outline lies within its SIZE_SPREAD of Perlin's; as it comes, Worley
  // f2 (manhattan) swells the planet and f2 − f1 sinks it, as docs/planet-and-cloud.md's table says.
  for (const [name, spread] of Object.entries(SIZE_SPREAD))
    expect(Math.abs(mean[name]! / mean.perlin! - 1), name).toBeLessThan(spread);
  expect(mean['worley f2 manhattan, as it comes']! / mean.perlin!).toBeGreaterThan(1.2);
  expect(mean['worley f2-f1, as it comes']! / mean.perlin!).toBeLessThan(0.98);
});

/** The furthest planet pixel from the planet's centre in each of `sectors` sectors round it. */
function outline(mask: Uint8Array, width: number, centre: { x: number; y: number }, sectors = 96): number[] {
  const out = new Array<number>(sectors).fill(0);
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    const x = (i % width) + 0.5 - centre.x,
      y = Math.floor(i / width) + 0.5 - centre.y;
    const k = Math.floor(((Math.atan2(y, x) + Math.PI) / (2 * Math.PI)) * sectors) % sectors;
    out[k] = Math.max(out[k]!, Math.hypot(x, y));
  }
  return out;
}

test.describe('at 1280×720', () => {
  test.use({ viewport: { width: 1280, height: 720 } });

  // Normalising Amplitude keeps the default picture: Perlin fBm at the default 0.123 lies where
  // r = 1 + 0.24 × h put it. A link made before (no v, setting the planet) opens as it was made.
  test('the default planet keeps its outline within a pixel, and a link made before keeps its own', async ({
    page,
  }) => {
    const still = '?t=1&view.autoRotate=false&cloud.enabled=false&planet.palette=cosine';
    const planetOf = async (query: string) => {
      await page.goto(query);
      await page.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#scene')?.dataset.frame) > 0);
      await page.evaluate(() => window.noiseLab!.renderAt(1));
      const on = await shoot(page);
      await page.evaluate(() => (window.noiseLab!.set('planet.enabled', false), window.noiseLab!.renderAt(1)));
      const mask = differenceMask(on, await shoot(page), 3);
      const [centre] = await toScreen(page, [[0, 0, 0]]);
      return {
        on,
        mask,
        width: on.width,
        centre: centre!,
        params: await page.evaluate(() => ({ ...window.noiseLab!.params.planet })),
      };
    };
    const now = await planetOf(still);
    const before = await planetOf(`${still}&v=2&planet.heights=as%20it%20comes&planet.amplitude=0.24`);
    expect(now.params.heights).toBe('normalised');
    const a = outline(now.mask, now.width, now.centre),
      b = outline(before.mask, before.width, before.centre);
    const mean = a.reduce((s, r) => s + r, 0) / a.length;
    console.log(
      `default planet: ${mean.toFixed(1)} px in radius; outline ${Math.max(...a.map((r, k) => Math.abs(r - b[k]!))).toFixed(2)} px from 0.24 × h at most`,
    );
    expect(mean).toBeGreaterThan(200);
    for (let k = 0; k < a.length; k++) expect(Math.abs(a[k]! - b[k]!), `sector ${k}`).toBeLessThanOrEqual(1);
    // And the lit surface with it: the normals follow the same displacement.
    const shaded = diffFraction(now.on, before.on, 2);
    console.log(`default planet: ${(100 * shaded).toFixed(3)}% of pixels differ from 0.24 × h by more than 2 levels`);
    expect(shaded).toBeLessThan(0.001);

    // A Worley link made before normalising: as it was drawn then, the planet swollen past 1.2 ×.
    const old = await planetOf(`${still}&planet.basis=worley&planet.worleyReturn=f2&planet.distance=manhattan`);
    expect([old.params.heights, old.params.amplitude]).toEqual(['as it comes', 0.24]);
    const explicit = await planetOf(
      `${still}&v=2&planet.basis=worley&planet.worleyReturn=f2&planet.distance=manhattan&planet.heights=as%20it%20comes&planet.amplitude=0.24`,
    );
    expect(diffFraction(old.on, explicit.on, 0)).toBe(0);
    const swollen = outline(old.mask, old.width, old.centre);
    expect(swollen.reduce((s, r) => s + r, 0) / swollen.length / mean).toBeGreaterThan(1.2);
  });
});
