// The look (measureLook): how far the silhouette moves with seed, basis and octaves, the edge, the
// light from three suns, powder, and each preset's clipping (cloud-metrics.mjs); and its table.
import {
  clippedShare,
  count,
  edgeWidth,
  flipRows,
  lightRatios,
  meanAbsDifference,
  opacityMask,
  rimOverCore,
  silhouetteChange,
} from '../cloud-metrics.mjs';
import { T } from './config.mjs';
import { assign, open, still } from './page.mjs';
import { fixed, goal } from './targets.mjs';

// The look: still frames at T, planet off, High. A pixel is cloud where it differs by more than
// OPACITY_LEVEL (0–255) from the frame without it.
const LOOK_QUERY = `t=${T}&planet.enabled=false&cloud.quality=high`;
const OPACITY_LEVEL = 25;
const SILHOUETTES = [
  { key: 'seed', a: {}, b: { 'cloud.seed': 7 } },
  { key: 'basis', a: { 'cloud.basis': 'perlin' }, b: { 'cloud.basis': 'worley' } },
  { key: 'octaves', a: { 'cloud.octaves': 2 }, b: { 'cloud.octaves': 6 } },
];
// Behind: within 15° of the view from the start camera to the box centre (the angle is printed).
const SUNS = [
  { key: 'side', azimuth: 0, elevation: 5 },
  { key: 'high', azimuth: 0, elevation: 80 },
  { key: 'behind', azimuth: 285, elevation: -3, within: 15 },
];
// src/app/app.ts's CLOUD_BOX, where the page does not say.
const CLOUD_CENTRE = [0.85, -0.15, 0.55];

/** The still at T with the cloud and without it, and the cloud's opacity mask. */
async function cloudFrames(page) {
  const withCloud = await still(page);
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', false));
  const without = await still(page);
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));
  return { withCloud, without, mask: opacityMask(withCloud, without, OPACITY_LEVEL) };
}

/** The cloud pass's own target after a still at T, top row first. */
async function cloudTarget(page) {
  return flipRows(
    await page.evaluate(async (t) => {
      await window.noiseLab.renderAt(t);
      const { width, height, data } = window.noiseLab.app.readCloudTarget();
      return { width, height, data: Array.from(data) };
    }, T),
  );
}

/** The unit vector toward the sun, as src/model/light.ts sunDirection gives it. */
function sunDirection(azimuthDeg, elevationDeg) {
  const az = (azimuthDeg * Math.PI) / 180,
    el = (elevationDeg * Math.PI) / 180;
  return [Math.cos(el) * Math.cos(az), Math.sin(el), Math.cos(el) * Math.sin(az)];
}

/** Degrees between the sun and the view from the camera to the cloud box's centre. */
async function sunFromView(page, sun) {
  const { camera, centre } = await page.evaluate(() => ({
    camera: window.noiseLab.app.view.camera.position.toArray(),
    centre: window.noiseLab.app.cloud.uniforms?.uCenter?.value?.toArray() ?? null,
  }));
  const view = (centre ?? CLOUD_CENTRE).map((c, i) => c - camera[i]);
  const s = sunDirection(sun.azimuth, sun.elevation);
  const cos = view.reduce((a, v, i) => a + v * s[i], 0) / Math.hypot(...view);
  return (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI;
}

/** The look at one size: silhouettes, edge, light, powder (planet off), then each preset's clipping. */
export async function measureLook(page, base, size) {
  await open(page, base, LOOK_QUERY);
  const defaults = await page.evaluate(() => JSON.parse(JSON.stringify(window.noiseLab.params)));
  const defaultOf = (path) => defaults[path.split('.')[0]][path.split('.')[1]];
  // A setting the defaults already have is the defaults' frames: drawn once.
  const drawn = new Map();
  const framesWith = async (values) => {
    const key = JSON.stringify(Object.entries(values).filter(([p, v]) => defaultOf(p) !== v));
    if (!drawn.has(key)) {
      const before = await assign(page, values);
      drawn.set(key, await cloudFrames(page));
      await assign(page, before);
    }
    return drawn.get(key);
  };

  const plain = await framesWith({});
  const silhouette = {};
  for (const { key, a, b } of SILHOUETTES)
    silhouette[key] = silhouetteChange((await framesWith(a)).mask, (await framesWith(b)).mask);
  const edge = edgeWidth(plain.withCloud, plain.without, plain.mask);

  const light = {};
  for (const sun of SUNS) {
    const before = await assign(page, { 'light.azimuth': sun.azimuth, 'light.elevation': sun.elevation });
    const target = await cloudTarget(page);
    light[sun.key] = {
      azimuth: sun.azimuth,
      elevation: sun.elevation,
      angleDeg: await sunFromView(page, sun),
      ...lightRatios(target),
      rimOverCore: rimOverCore(target),
    };
    if (light[sun.key].angleDeg > sun.within)
      console.warn(
        `  the ${sun.key} sun is ${light[sun.key].angleDeg.toFixed(1)}° from the view, not within ${sun.within}°`,
      );
    await assign(page, before);
  }

  const powder = {};
  for (const p of [0, 1]) {
    const before = await assign(page, { 'cloud.powder': p });
    powder[p] = await still(page);
    await assign(page, before);
  }

  const presets = await page.evaluate(() =>
    [...window.noiseLab.gui.controllers.find((c) => c.property === 'preset').$select.options].map((o) => o.textContent),
  );
  const clipping = [];
  for (const preset of presets) {
    await open(page, base, `preset=${encodeURIComponent(preset)}&t=${T}&cloud.quality=high`);
    if (!(await page.evaluate(() => window.noiseLab.params.cloud.enabled))) {
      clipping.push({ preset, cloud: false });
      continue;
    }
    const f = await cloudFrames(page);
    clipping.push({ preset, cloud: true, pixels: count(f.mask), share: clippedShare(f.withCloud, f.mask) });
  }

  return {
    size,
    opacityLevel: OPACITY_LEVEL,
    cloudPixels: count(plain.mask),
    silhouette,
    edgePx: edge.px,
    edgeInterior: edge.interior,
    light,
    powder: { meanDifference: meanAbsDifference(powder[0], powder[1], plain.mask) },
    clipping,
  };
}

/** Rows of a target table: a measure, its value at a size (a number, a word, or nothing), its target. */
export function lookRows(results) {
  const at = (size) => results.look.find((l) => l.size === size);
  const first = results.look[0];
  const sun = (key) => first.light[key];
  const deg = (v) => `${v < 0 ? '−' : ''}${Math.abs(v)}°`;
  const place = (key) => `azimuth ${deg(sun(key).azimuth)}, elevation ${deg(sun(key).elevation)}`;
  return [
    {
      measure: 'Silhouette change (1 − IoU), the defaults against seed 7',
      value: (s) => at(s)?.silhouette.seed,
      target: goal('≥', 0.35),
      format: fixed(3),
    },
    {
      measure: 'Silhouette change, Perlin against Worley',
      value: (s) => at(s)?.silhouette.basis,
      target: goal('≥', 0.35),
      format: fixed(3),
    },
    {
      measure: 'Silhouette change, 2 octaves against 6',
      value: (s) => at(s)?.silhouette.octaves,
      target: goal('≥', 0.1, { text: '≥ 0.10' }),
      format: fixed(3),
    },
    {
      measure: "Edge: pixels in from the silhouette to 80% of the inside's light",
      value: (s) => at(s)?.edgePx,
      target: goal('≤', 5, { at: ['640x360'], text: '≤ 5 px' }),
      format: (v) => `${v} px`,
    },
    {
      measure: `Sun to the side (${place('side')}): lit third over shaded third`,
      value: (s) => at(s)?.light.side.litOverShaded,
      target: goal('≥', 2),
      format: fixed(2),
    },
    {
      measure: `Sun high (${place('high')}): top third over base third`,
      value: (s) => at(s)?.light.high.topOverBase,
      target: goal('≥', 1.5),
      format: fixed(2),
    },
    {
      measure: `Sun behind (${place('behind')}, ${sun('behind').angleDeg.toFixed(1)}° from the view): rim over core`,
      value: (s) => at(s)?.light.behind.rimOverCore.ratio,
      target: goal('≥', 1.25),
      format: fixed(2),
    },
    {
      measure: 'Powder 0 against 1: mean difference over the cloud',
      value: (s) => at(s)?.powder.meanDifference,
      target: null,
      format: fixed(1, ' /255'),
    },
    ...first.clipping.map(({ preset }) => ({
      measure: `${preset}, planet on: cloud pixels clipped`,
      value: (s) => {
        const c = at(s)?.clipping.find((x) => x.preset === preset);
        return c && !c.cloud ? 'no cloud' : c?.share;
      },
      target: goal('<', 0.005, { text: '< 0.5%' }),
      format: (v) => `${(v * 100).toFixed(2)}%`,
    })),
  ];
}
