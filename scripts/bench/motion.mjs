// The moving cloud (`npm run bench -- --motion-only`, and part of every full run): each level's
// last frame of a sequence at a frame interval, against its own still at that time and camera and
// against Reference's, over Reference's cloud region, planet off; and the mosaic figure, the share
// of the difference's energy at temporal reuse's block period. The same angular speed (5° a
// second) and the same span of cloud time (1.2 s) at every interval, so every sequence ends at the
// same time and camera: one still a level, one Reference a size.
import { blockEnergyShare, maskedSsim } from '../cloud-metrics.mjs';
import { T, median } from './config.mjs';
import { animate, cloudMask, open, save, shot, still } from './page.mjs';
import { goal, ISSUE_SIZES } from './targets.mjs';

export const MOTION = { dts: [1 / 60, 1 / 30, 0.1], degreesPerSecond: 5, spanS: 1.2, t: T, levels: ['low', 'medium', 'high', 'ultra'] };
/** A frame interval as the tables write it. */
export const dtName = (dt) => (dt < 0.05 ? `1/${Math.round(1 / dt)} s` : `${dt} s`);
const dtKey = (dt) => (dt < 0.05 ? `1-${Math.round(1 / dt)}s` : `${dt}s`);
/** Canvas pixels between the pixels a frame marches: STRIDE (4) cloud-target pixels, at the level's scale. */
const BLOCK_PX = { low: 8, medium: 8, high: 8, ultra: 4 };
/** A level's motion run: the planet off, so the cloud alone is judged. */
export const motionQuery = (level) => `t=${MOTION.t}&planet.enabled=false&view.autoRotate=false&cloud.quality=${level}`;

// Issue 26's targets: the last frame against the level's own still, at both sizes.
const ownStill = (high, mid, slow) => ({ [1 / 60]: goal('≥', high, { at: ISSUE_SIZES }), [1 / 30]: goal('≥', mid, { at: ISSUE_SIZES }), [0.1]: goal('≥', slow, { at: ISSUE_SIZES }) });
export const MOTION_TARGETS = { ultra: ownStill(0.97, 0.97, 0.93), high: ownStill(0.97, 0.97, 0.93), medium: ownStill(0.97, 0.97, 0.93), low: ownStill(0.95, 0.95, 0.9) };
/** The mosaic figure of a last frame may exceed its still's by this much. */
export const MOSAIC_MARGIN = 0.01;

/** Where every sequence ends: its time, and the camera turned from the start view. */
const end = () => ({ t: MOTION.t + MOTION.spanS, turn: MOTION.degreesPerSecond * MOTION.spanS });

async function toEnd(page) {
  const { t, turn } = end();
  await page.evaluate((turn) => (window.noiseLab.app.view.reset(), window.noiseLab.app.view.orbit(turn)), turn);
  return still(page, t);
}

/** One size: Reference where the sequences end, then each level's still there and its sequences (`query`: each level's page; `name`: its pictures'). */
export async function measureMotion(page, base, size, levels = MOTION.levels, query = motionQuery, name = 'motion') {
  await open(page, base, query('reference'));
  const reference = await toEnd(page);
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', false));
  const mask = cloudMask(reference, await toEnd(page));
  save(`${size}-${name}-reference`, reference);
  const runs = [];
  for (const level of levels) {
    await open(page, base, query(level));
    const own = await toEnd(page);
    save(`${size}-${name}-${level}-still`, own);
    const period = BLOCK_PX[level];
    const run = { size, level, still: { ssim: maskedSsim(own, reference, mask), mosaic: blockEnergyShare(own, reference, mask, period) }, sequences: [] };
    for (const dt of MOTION.dts) {
      const frames = Math.round(MOTION.spanS / dt) + 1;
      const wallMs = await animate(page, dt, frames, MOTION.degreesPerSecond * dt);
      const last = await shot(page);
      save(`${size}-${name}-${level}-${dtKey(dt)}`, last);
      run.sequences.push({
        dt, frames, frameMs: median(wallMs.slice(-12)),
        ownSsim: maskedSsim(last, own, mask), referenceSsim: maskedSsim(last, reference, mask), mosaic: blockEnergyShare(last, reference, mask, period),
      });
    }
    console.log(`${size} ${name} ${level.padEnd(6)} still ${run.still.ssim.toFixed(4)} against Reference; ${run.sequences.map((s) => `${dtName(s.dt)}: ${s.ownSsim.toFixed(4)} own, mosaic ${s.mosaic.toFixed(3)} (${run.still.mosaic.toFixed(3)})`).join('; ')}`);
    runs.push(run);
  }
  return { size, cloudPixels: mask.reduce((a, b) => a + b, 0), runs };
}

/** The target rows: each level and interval against its own still, and each mosaic figure against its still's. */
export function motionRows(results) {
  const levels = [...new Set(results.motion.flatMap((m) => (m.runs ?? []).map((r) => r.level)))];
  const rows = [];
  const find = (size, level) => results.motion.find((m) => m.size === size)?.runs.find((r) => r.level === level);
  for (const level of levels) {
    for (const dt of MOTION.dts) {
      const target = MOTION_TARGETS[level]?.[dt];
      rows.push({
        measure: `${level[0].toUpperCase()}${level.slice(1)} at ${dtName(dt)}: last frame against its own still (SSIM)`,
        target,
        value: (size) => find(size, level)?.sequences.find((s) => s.dt === dt)?.ownSsim ?? null,
        format: (v) => v.toFixed(3),
      });
    }
    rows.push({
      measure: `${level[0].toUpperCase()}${level.slice(1)}: the largest mosaic figure of its last frames, over its still's`,
      target: goal('≤', MOSAIC_MARGIN, { at: ISSUE_SIZES, text: `≤ +${MOSAIC_MARGIN}` }),
      value: (size) => {
        const r = find(size, level);
        if (!r) return null;
        return Math.max(...r.sequences.map((s) => s.mosaic)) - r.still.mosaic;
      },
      format: (v) => `${v >= 0 ? '+' : ''}${v.toFixed(3)}`,
    });
  }
  return rows;
}

/** Every figure: each level's still and sequences at each size. */
export function motionTable(results) {
  const lines = ['| Size | Level | Still against Reference | Interval | Frame (ms) | Against its own still | Against Reference | Mosaic (still\'s) |', '| --- | --- | ---: | --- | ---: | ---: | ---: | ---: |'];
  for (const m of results.motion) {
    for (const r of m.runs ?? []) {
      for (const s of r.sequences) lines.push(`| ${m.size.replace('x', '×')} | ${r.level} | ${r.still.ssim.toFixed(3)} | ${dtName(s.dt)} | ${s.frameMs.toFixed(1)} | ${s.ownSsim.toFixed(3)} | ${s.referenceSsim.toFixed(3)} | ${s.mosaic.toFixed(3)} (${r.still.mosaic.toFixed(3)}) |`);
    }
  }
  return lines.join('\n');
}
