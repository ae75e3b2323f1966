// What a change costs (`--against DIR`): each level's whole frame with a reuse cycle of 16, still
// and animated (0.1 s apart, as the levels table has it), at 640x360, for the build in dist/ and
// another build, measured in turns in one browser, so a disturbance falls on both. Ultra's still
// (seconds a frame on a software renderer) is left out: its still marches every pixel in either build.
import { preview } from 'vite';
import { SEQUENCE, T, median } from './config.mjs';
import { animate, open, time } from './page.mjs';
import { goal } from './targets.mjs';

const SIZE = [640, 360];
const ROUNDS = 3;
const LEVELS = ['low', 'medium', 'high', 'ultra'];
// A build before the cycle was a setting ignores cloud.cycle (with a warning): it had only 16.
const query = (level) => `t=${T}&cloud.quality=${level}&cloud.cycle=16&view.autoRotate=false`;
/** A change may cost no more than this of the other build's frame. */
export const COST_LIMIT = 1.1;

async function frames(page, base, level) {
  await open(page, base, query(level));
  const still = level === 'ultra' ? null : (await time(page)).wall;
  const wallMs = await animate(page, SEQUENCE.dt, SEQUENCE.frames, SEQUENCE.orbit);
  return { still, animated: median(wallMs.slice(-SEQUENCE.measured)) };
}

/** Each level's still and animated frame for each build, ROUNDS turns each; the medians, and this build's over the other's. */
export async function compareCosts(browser, against) {
  const servers = {
    now: await preview({ preview: { port: 0, host: '127.0.0.1' }, build: { outDir: 'dist' }, logLevel: 'silent' }),
    against: await preview({ preview: { port: 0, host: '127.0.0.1' }, build: { outDir: against }, logLevel: 'silent' }),
  };
  const page = await browser.newPage({ viewport: { width: SIZE[0], height: SIZE[1] }, deviceScaleFactor: 1 });
  page.setDefaultTimeout(600_000);
  const levels = {};
  try {
    for (const level of LEVELS) {
      const seen = { now: [], against: [] };
      for (let round = 0; round < ROUNDS; round++) {
        for (const key of round % 2 ? ['against', 'now'] : ['now', 'against'])
          seen[key].push(await frames(page, servers[key].resolvedUrls.local[0], level));
      }
      const of = (key, kind) => median(seen[key].map((f) => f[kind]));
      const r = {
        now: { still: of('now', 'still'), animated: of('now', 'animated') },
        other: { still: of('against', 'still'), animated: of('against', 'animated') },
        frames: seen,
      };
      r.ratio = { still: r.now.still / r.other.still, animated: r.now.animated / r.other.animated };
      levels[level] = r;
      const ms = (v, d) => (Number.isFinite(v) ? v.toFixed(d) : '—');
      console.log(
        `costs of ${level} at ${SIZE.join('x')} against ${against}: still ${ms(r.now.still, 0)} / ${ms(r.other.still, 0)} ms (${ms(r.ratio.still, 2)} ×), animated ${ms(r.now.animated, 1)} / ${ms(r.other.animated, 1)} ms (${ms(r.ratio.animated, 2)} ×)`,
      );
    }
  } finally {
    await page.close();
    for (const s of Object.values(servers)) await s.close();
  }
  return { size: `${SIZE[0]}x${SIZE[1]}`, against, rounds: ROUNDS, levels };
}

/** The target rows: each level's frames with a cycle of 16 over the other build's. */
export function costRows(results) {
  const c = results.costs;
  // A run before every level was measured: High's alone.
  const levels = c.levels ?? { high: c };
  const row = (level, r, kind, text) => ({
    measure: `${level[0].toUpperCase()}${level.slice(1)}, cycle 16, ${text}, planet on: whole frame over the build before (${r.now[kind].toFixed(kind === 'still' ? 0 : 1)} against ${r.other[kind].toFixed(kind === 'still' ? 0 : 1)} ms)`,
    target: goal('≤', COST_LIMIT, { at: [c.size], text: `≤ ${COST_LIMIT} ×` }),
    value: (size) => (size === c.size ? r.ratio[kind] : null),
    format: (v) => `${v.toFixed(2)} ×`,
  });
  return Object.entries(levels).flatMap(([level, r]) => [
    ...(Number.isFinite(r.now.still) ? [row(level, r, 'still', 'still')] : []),
    row(level, r, 'animated', 'animated 0.1 s apart'),
  ]);
}
