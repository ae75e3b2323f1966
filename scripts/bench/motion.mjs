// The moving cloud (`npm run bench -- --motion-only`, and part of every full run): each level and
// reuse cycle's last frame of a sequence at a frame interval, against its own still at that time
// and camera and against Reference's, over Reference's cloud region, planet off; and the grid
// figure (cloud-metrics.mjs gridFigure), which finds steps that repeat with the reuse block. The
// same angular speed (5° a second) and the same span of cloud time (1.2 s) at every interval, so
// every sequence ends at the same time and camera: one still a run, one Reference a size.
import { gridFigure, maskedSsim } from '../cloud-metrics.mjs';
import { T, median } from './config.mjs';
import { animate, cloudMask, cloudScale, open, save, shot, still } from './page.mjs';
import { cap, goal, ISSUE_SIZES } from './targets.mjs';

// Every level at every cycle but Ultra's shorter ones: a software renderer never runs those, and
// here a frame of them takes seconds (a GPU's run, `--gpu`, is where they belong).
export const MOTION = {
  dts: [1 / 60, 1 / 30, 0.1],
  degreesPerSecond: 5,
  spanS: 1.2,
  t: T,
  extraFrames: 3,
  runs: ['low', 'medium', 'high', 'ultra', 'low/4', 'medium/4', 'high/4', 'low/1', 'medium/1', 'high/1'],
};
/** A cycle of 1 marches every pixel every frame: its last frame owes nothing to the ones before, so a few frames show it. */
const EVERY_PIXEL_FRAMES = 3;
/** A frame interval as the tables write it. */
export const dtName = (dt) => (dt < 0.05 ? `1/${Math.round(1 / dt)} s` : `${dt} s`);
const dtKey = (dt) => (dt < 0.05 ? `1-${Math.round(1 / dt)}s` : `${dt}s`);
/**
 * The canvas periods the grid figure looks at for a run: the 4×4 block's (8 canvas pixels at half
 * resolution, 4 at full: `scale`, the cloud target's over the canvas's), and the run's own block
 * where that is smaller.
 */
export const gridPeriods = (scale, cycle) => [
  ...new Set([4, Math.round(Math.sqrt(cycle))].filter((s) => s > 1).map((s) => Math.round(s / scale))),
];
/** The worse axis of the grid figure at every period that applies (null: too small a region). */
export function worstGrid(picture, mask, periods) {
  const figures = periods.map((p) => gridFigure(picture, mask, p));
  const pick = (axis) => {
    const xs = figures.map((f) => f[axis]).filter((v) => v !== null);
    return xs.length ? Math.max(...xs) : null;
  };
  return { x: pick('x'), y: pick('y') };
}
/** A level's motion run: the planet off, so the cloud alone is judged (on for the deck, which wraps it). */
export const motionQuery = (level, cycle = 16, planet = false) =>
  `t=${MOTION.t}&planet.enabled=${planet}&view.autoRotate=false&cloud.quality=${level}&cloud.cycle=${cycle}`;
/** A run's name: its level, and its cycle where that is not 16. */
export const runKey = (level, cycle) => (cycle === 16 ? level : `${level}-c${cycle}`);

// The motion's targets, the last frame against the level's own still: a cycle of 16 (what a software
// renderer runs) and of 4 (a GPU's).
const ownStill = (high, mid, slow) => ({
  [1 / 60]: goal('≥', high, { at: ISSUE_SIZES }),
  [1 / 30]: goal('≥', mid, { at: ISSUE_SIZES }),
  0.1: goal('≥', slow, { at: ISSUE_SIZES }),
});
export const MOTION_TARGETS = {
  16: { high: ownStill(0.96, 0.94, 0.9), medium: ownStill(0.96, 0.94, 0.9), low: ownStill(0.93, 0.9, 0.87) },
  4: { high: ownStill(0.97, 0.97, 0.93), medium: ownStill(0.97, 0.97, 0.93) },
};
/** The grid figure's ceiling: absolute at 1280×720, Reference's own plus this at 640×360. */
export const GRID_TARGETS = { '1280x720': 1.25, '640x360': 0.15 };

/** Where every sequence ends: its time, and the camera turned from the start view. */
const end = () => ({ t: MOTION.t + MOTION.spanS, turn: MOTION.degreesPerSecond * MOTION.spanS });

async function toEnd(page) {
  const { t, turn } = end();
  await page.evaluate((turn) => (window.noiseLab.app.view.reset(), window.noiseLab.app.view.orbit(turn)), turn);
  return still(page, t);
}

/** A run as `level` or `level/cycle` (cycle 16 unless given). */
const parseRun = (r) => {
  const [level, cycle] = String(r).split('/');
  return { level, cycle: cycle ? Number(cycle) : 16 };
};

/**
 * One size: Reference where the sequences end, then each run's still there and its sequences
 * (`runs`: levels, or `level/cycle`; `query`: each run's page; `name`: its pictures'). A last
 * frame depends on how many frames the sequence drew (which pixels were marched last): each is
 * judged at two lengths, `extraFrames` apart, and the worse figure of the two kept.
 */
export async function measureMotion(page, base, size, runs = MOTION.runs, query = motionQuery, name = 'motion') {
  await open(page, base, query('reference'));
  const reference = await toEnd(page);
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', false));
  const mask = cloudMask(reference, await toEnd(page));
  save(`${size}-${name}-reference`, reference);
  const referenceGrid = worstGrid(reference, mask, [8, 4]);
  const results = [];
  for (const { level, cycle } of runs.map(parseRun)) {
    await open(page, base, query(level, cycle));
    const key = runKey(level, cycle);
    const own = await toEnd(page);
    save(`${size}-${name}-${key}-still`, own);
    const periods = gridPeriods(await cloudScale(page), cycle);
    const run = {
      size,
      level,
      cycle,
      still: { ssim: maskedSsim(own, reference, mask), grid: worstGrid(own, mask, periods) },
      sequences: [],
    };
    for (const dt of MOTION.dts) {
      const frames = cycle === 1 ? EVERY_PIXEL_FRAMES : Math.round(MOTION.spanS / dt) + 1;
      const lengths = [];
      for (const n of [frames, frames + MOTION.extraFrames]) {
        // Every run ends where the still is: it starts that many frames before, the camera turned back as far.
        const orbit = MOTION.degreesPerSecond * dt;
        const wallMs = await animate(
          page,
          dt,
          n,
          orbit,
          MOTION.t + MOTION.spanS - (n - 1) * dt,
          (n - 1) * orbit - MOTION.degreesPerSecond * MOTION.spanS,
        );
        const last = await shot(page);
        if (n === frames) save(`${size}-${name}-${key}-${dtKey(dt)}`, last);
        lengths.push({
          frames: n,
          frameMs: median(wallMs.slice(-12)),
          ownSsim: maskedSsim(last, own, mask),
          referenceSsim: maskedSsim(last, reference, mask),
          grid: worstGrid(last, mask, periods),
        });
      }
      const worse = (k) => Math.min(...lengths.map((l) => l[k]));
      const worseGrid = (axis) => Math.max(...lengths.map((l) => l.grid[axis] ?? -Infinity));
      run.sequences.push({
        dt,
        frames,
        frameMs: lengths[0].frameMs,
        ownSsim: worse('ownSsim'),
        referenceSsim: worse('referenceSsim'),
        grid: { x: worseGrid('x'), y: worseGrid('y') },
        lengths,
      });
    }
    const g = (f) => `${f.x?.toFixed(2)}/${f.y?.toFixed(2)}`;
    console.log(
      `${size} ${name} ${key.padEnd(9)} still ${run.still.ssim.toFixed(4)} against Reference, grid ${g(run.still.grid)}; ${run.sequences.map((s) => `${dtName(s.dt)}: ${s.ownSsim.toFixed(4)} own, ${s.referenceSsim.toFixed(4)} ref, grid ${g(s.grid)}, ${s.frameMs.toFixed(0)} ms`).join('; ')}`,
    );
    results.push(run);
  }
  return { size, cloudPixels: mask.reduce((a, b) => a + b, 0), referenceGrid, runs: results };
}

const runLabel = (r) => `${cap(r.level)}, cycle ${r.cycle ?? 16}`;
/** A run's worst grid figure: its still's and every last frame's, either axis. */
export const worstRunGrid = (r) =>
  Math.max(
    ...[r.still.grid, ...r.sequences.map((s) => s.grid)]
      .flatMap((g) => (g ? [g.x, g.y] : []))
      .filter((v) => v !== null && Number.isFinite(v)),
  );

/**
 * The target rows: each run's last frames against its own still (where the issue sets targets for
 * its level and cycle), and its grid figure: absolute at 1280×720, over Reference's own at 640×360.
 */
export function motionRows(results) {
  const runs = [
    ...new Map(results.motion.flatMap((m) => (m.runs ?? []).map((r) => [runKey(r.level, r.cycle ?? 16), r]))).values(),
  ];
  const rows = [];
  const find = (size, r) =>
    results.motion
      .find((m) => m.size === size)
      ?.runs?.find((x) => x.level === r.level && (x.cycle ?? 16) === (r.cycle ?? 16));
  for (const r of runs) {
    const targets = MOTION_TARGETS[r.cycle ?? 16]?.[r.level];
    if (targets) {
      for (const dt of MOTION.dts) {
        rows.push({
          measure: `${runLabel(r)}, at ${dtName(dt)}: last frame against its own still (SSIM)`,
          target: targets[dt],
          value: (size) => find(size, r)?.sequences.find((s) => s.dt === dt)?.ownSsim ?? null,
          format: (v) => v.toFixed(3),
        });
      }
    }
    rows.push({
      measure: `${runLabel(r)}: grid figure, the worst of its still and last frames`,
      target: goal('≤', GRID_TARGETS['1280x720'], { at: ['1280x720'] }),
      value: (size) => (size === '1280x720' && find(size, r) ? worstRunGrid(find(size, r)) : null),
      format: (v) => v.toFixed(2),
    });
    rows.push({
      measure: `${runLabel(r)}: grid figure over Reference's own`,
      target: goal('≤', GRID_TARGETS['640x360'], { at: ['640x360'], text: `≤ +${GRID_TARGETS['640x360']}` }),
      value: (size) => {
        const m = results.motion.find((x) => x.size === size);
        const run = find(size, r);
        if (size !== '640x360' || !run || !m.referenceGrid) return null;
        return worstRunGrid(run) - Math.max(m.referenceGrid.x, m.referenceGrid.y);
      },
      format: (v) => `${v >= 0 ? '+' : ''}${v.toFixed(2)}`,
    });
  }
  return rows;
}

const grid = (g) => (g && g.x !== null ? `${g.x.toFixed(2)} / ${g.y.toFixed(2)}` : '—');

/** Every figure: each run's still and sequences at each size, with its frame time here. */
export function motionTable(results) {
  const lines = [
    "| Size | Level | Cycle | Still against Reference | Still's grid | Interval | Frame (ms) | Against its own still | Against Reference | Grid x / y |",
    '| --- | --- | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: |',
  ];
  for (const m of results.motion) {
    if (m.referenceGrid)
      lines.push(`| ${m.size.replace('x', '×')} | reference | | | ${grid(m.referenceGrid)} | | | | | |`);
    for (const r of m.runs ?? []) {
      for (const s of r.sequences)
        lines.push(
          `| ${m.size.replace('x', '×')} | ${r.level} | ${r.cycle ?? 16} | ${r.still.ssim.toFixed(3)} | ${grid(r.still.grid)} | ${dtName(s.dt)} | ${s.frameMs.toFixed(1)} | ${s.ownSsim.toFixed(3)} | ${s.referenceSsim.toFixed(3)} | ${grid(s.grid)} |`,
        );
    }
  }
  return lines.join('\n');
}
