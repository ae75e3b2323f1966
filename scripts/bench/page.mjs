// What every run does with the page: open the app, draw and time frames, take and save pictures,
// and Reference's picture with the cloud's region in it.
import { writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { FRAMES, PICTURES, SEQUENCE, T, WARMUP, median } from './config.mjs';

/** The app opened at `query`, its first frame drawn and the overlays put away. */
export async function open(page, base, query) {
  // A link as the app writes them now (v=2: Amplitude normalised, src/panel/url.ts).
  await page.goto(`${base}?v=2&${query}`, { waitUntil: 'domcontentloaded', timeout: 600_000 });
  await page.waitForFunction(() => Number(document.querySelector('#scene')?.dataset.frame) > 0, null, {
    timeout: 600_000,
  });
  await clearOverlays(page);
}

/** Median wall and GPU ms of `frames` still frames after `warmup`, for the app's current state. */
export async function time(page, frames = FRAMES, warmup = WARMUP) {
  const r = await page.evaluate(async (n) => window.noiseLab.app.profile(n), warmup + frames);
  return { wall: median(r.wallMs.slice(warmup)), gpu: r.gpuMs ? median(r.gpuMs.slice(warmup)) : null };
}

/**
 * Put the panel and the analysis overlay away, as H does, so the scene is framed in the whole
 * canvas and every measured picture is the scene alone. Through CSSOM: the page's CSP blocks the
 * inline style Playwright's `style` option injects.
 */
async function clearOverlays(page) {
  await page.evaluate(async () => {
    window.noiseLab.gui.hide();
    document.querySelectorAll('#analysis, #stats').forEach((el) => (el.style.display = 'none'));
    // The framing follows on the next resize observation.
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  });
}

/** The cloud target's size over the canvas's, as the page's level has it (src/model/quality.ts LEVELS). */
export const cloudScale = (page) =>
  page.evaluate(() => window.noiseLab.app.cloud.uniforms.uResolution.value.x / window.noiseLab.app.canvas.width);

export const shot = async (page) => PNG.sync.read(await page.locator('#scene').screenshot());
export const save = (name, picture) => writeFileSync(`${PICTURES}/${name}.png`, PNG.sync.write(picture));

export async function still(page, t = T) {
  await page.evaluate((t) => window.noiseLab.renderAt(t), t);
  return shot(page);
}

/** Set parameters by path; resolves to their values before, to put them back with. */
export async function assign(page, values) {
  return page.evaluate((values) => {
    const before = {};
    for (const [path, value] of Object.entries(values)) {
      const [group, key] = path.split('.');
      before[path] = window.noiseLab.params[group][key];
      if (!window.noiseLab.set(path, value)) throw new Error(`bench: could not set ${path} to ${value}`);
    }
    return before;
  }, values);
}

/** The camera where the animated run ends: the start view turned by all its orbits. */
export async function toSequenceEnd(page) {
  await page.evaluate(
    (turn) => (window.noiseLab.app.view.reset(), window.noiseLab.app.view.orbit(turn)),
    SEQUENCE.orbit * (SEQUENCE.frames - 1),
  );
}

/** Pixels where the frame with the cloud differs from the one without it. */
export function cloudMask(withCloud, without) {
  const mask = new Uint8Array(withCloud.width * withCloud.height);
  for (let i = 0; i < mask.length; i++) {
    const d = Math.max(...[0, 1, 2].map((c) => Math.abs(withCloud.data[i * 4 + c] - without.data[i * 4 + c])));
    mask[i] = d > 2 ? 1 : 0;
  }
  return mask;
}

/** Reference's picture at time t from the current camera, and its cloud region. */
export async function referencePicture(page, t) {
  const picture = await still(page, t);
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', false));
  const mask = cloudMask(picture, await still(page, t));
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));
  return { picture, mask, pixels: mask.reduce((a, b) => a + b, 0) };
}

/**
 * The animated run: from the converged still at `t` and the start view turned by `turn`, `frames`
 * frames dt apart, orbiting `orbit` degrees a frame; their wall times.
 */
export async function animate(page, dt, frames, orbit, t = T, turn = 0) {
  return page.evaluate(
    async ({ t, dt, frames, orbit, turn }) => {
      window.noiseLab.app.view.reset();
      if (turn) window.noiseLab.app.view.orbit(-turn);
      await window.noiseLab.renderAt(t);
      return window.noiseLab.app.renderSequence(t, dt, frames, { orbit });
    },
    { t, dt, frames, orbit, turn },
  );
}
