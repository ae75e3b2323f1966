// What a change costs (`--against DIR`): High's whole frame, still and animated (0.1 s apart, as
// the levels table has it), at 640x360, for the build in dist/ and another build, measured in
// turns in one browser, so a disturbance falls on both.
import { preview } from 'vite';
import { SEQUENCE, T, median } from './config.mjs';
import { animate, open, time } from './page.mjs';
import { goal } from './targets.mjs';

const SIZE = [640, 360];
const ROUNDS = 3;
const QUERY = `t=${T}&cloud.quality=high&view.autoRotate=false`;
/** Issue 26: no more than this of the other build's frame. */
export const COST_LIMIT = 1.1;

async function frames(page, base) {
  await open(page, base, QUERY);
  const still = (await time(page)).wall;
  const wallMs = await animate(page, SEQUENCE.dt, SEQUENCE.frames, SEQUENCE.orbit);
  return { still, animated: median(wallMs.slice(-SEQUENCE.measured)) };
}

/** High's still and animated frame for each build, ROUNDS turns each; the medians, and this build's over the other's. */
export async function compareCosts(browser, against) {
  const servers = { now: await preview({ preview: { port: 0, host: '127.0.0.1' }, build: { outDir: 'dist' }, logLevel: 'silent' }), against: await preview({ preview: { port: 0, host: '127.0.0.1' }, build: { outDir: against }, logLevel: 'silent' }) };
  const page = await browser.newPage({ viewport: { width: SIZE[0], height: SIZE[1] }, deviceScaleFactor: 1 });
  page.setDefaultTimeout(600_000);
  const seen = { now: [], against: [] };
  try {
    for (let round = 0; round < ROUNDS; round++) {
      for (const key of round % 2 ? ['against', 'now'] : ['now', 'against']) seen[key].push(await frames(page, servers[key].resolvedUrls.local[0]));
    }
  } finally {
    await page.close();
    for (const s of Object.values(servers)) await s.close();
  }
  const of = (key, kind) => median(seen[key].map((f) => f[kind]));
  const result = { size: `${SIZE[0]}x${SIZE[1]}`, against, rounds: ROUNDS, now: { still: of('now', 'still'), animated: of('now', 'animated') }, other: { still: of('against', 'still'), animated: of('against', 'animated') }, frames: seen };
  result.ratio = { still: result.now.still / result.other.still, animated: result.now.animated / result.other.animated };
  console.log(`costs at ${result.size} against ${against}: still ${result.now.still.toFixed(0)} / ${result.other.still.toFixed(0)} ms (${result.ratio.still.toFixed(2)} ×), animated ${result.now.animated.toFixed(1)} / ${result.other.animated.toFixed(1)} ms (${result.ratio.animated.toFixed(2)} ×)`);
  return result;
}

/** The target rows: this build's High frames over the other build's. */
export function costRows(results) {
  const c = results.costs;
  const row = (kind, text) => ({
    measure: `High, ${text}, planet on: whole frame over the build before (${c.now[kind].toFixed(kind === 'still' ? 0 : 1)} against ${c.other[kind].toFixed(kind === 'still' ? 0 : 1)} ms)`,
    target: goal('≤', COST_LIMIT, { at: [c.size], text: `≤ ${COST_LIMIT} ×` }),
    value: (size) => (size === c.size ? c.ratio[kind] : null),
    format: (v) => `${v.toFixed(2)} ×`,
  });
  return [row('still', 'still'), row('animated', 'animated 0.1 s apart')];
}
