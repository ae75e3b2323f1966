// The cloud layer's runs (measureLayer), and its tables: its targets, and what they would take.
import { maskedSsim } from '../cloud-metrics.mjs';
import { FRAMES, REFERENCE_FRAMES, SEQUENCE, T, WARMUP, median } from './config.mjs';
import { MOTION, dtName, measureMotion, motionQuery } from './motion.mjs';
import { animate, open, referencePicture, save, shot, still, time, toSequenceEnd } from './page.mjs';
import { cap, fixed, goal, sizeName } from './targets.mjs';

// The cloud layer: the Weather preset, measured at these levels against its own Reference.
const LAYER_QUERY = 'preset=Weather';
const LAYER_LEVELS = ['high', 'low'];
// What the layer's SSIM targets would take, at the sizes they are set for: runs beside the levels,
// each measured as they are (still, and animated where `animated`). `scale` resizes the cloud
// target after opening (the app's levels are all at half resolution but Reference).
const LAYER_CEILINGS = [
  {
    key: 'high-computed',
    name: 'High, computed noise',
    query: 'cloud.quality=high&cloud.noiseSource=procedural',
    animated: true,
  },
  {
    key: 'high-no-reuse',
    name: 'High, every pixel marched every frame (no temporal reuse)',
    query: 'cloud.quality=high&cloud.temporal=false',
    animated: true,
    still: false,
  },
  { key: 'reference-half', name: 'Reference at half resolution', query: 'cloud.quality=reference', scale: 0.5 },
  {
    key: 'high-full-computed',
    name: 'High at full resolution, computed noise',
    query: 'cloud.quality=high&cloud.noiseSource=procedural',
    scale: 1,
  },
];
// The thin deck's targets, at 640×360: High's still against the layer's Reference, and High's
// animated frame against the box's, measured in the same run (the mean of two runs), and the
// layer's animated SSIM.
const LAYER_TARGETS = {
  stillSsim: goal('≥', 0.95, { at: ['640x360'] }),
  animatedSsim: goal('≥', 0.95, { at: ['640x360'] }),
  againstBox: goal('≤', 1, { at: ['640x360'], text: '≤ 1 (no dearer than the box)' }),
};
/** The box's High, animated as the layer's levels are: the default look. */
const BOX_QUERY = 'cloud.quality=high';

/**
 * The cloud layer (the Weather preset) at one size: Reference still at T and where the animated
 * run ends, then each of LAYER_LEVELS still and animated against it, as the box's levels are, and
 * where the targets are set, LAYER_CEILINGS.
 */
export async function measureLayer(page, base, size) {
  await open(page, base, `${LAYER_QUERY}&t=${T}&cloud.quality=reference`);
  const ref = await referencePicture(page, T);
  const refFrame = await time(page, REFERENCE_FRAMES, 0);
  await toSequenceEnd(page);
  const refEnd = await referencePicture(page, T + SEQUENCE.dt * (SEQUENCE.frames - 1));
  save(`${size}-layer-reference`, ref.picture);
  save(`${size}-layer-reference-animated`, refEnd.picture);
  console.log(`${size} layer reference: frame ${refFrame.wall.toFixed(0)} ms; the layer covers ${ref.pixels} pixels`);
  // One run: opened with `query` (the cloud target resized by `scale`), its still frame and its
  // animated run against Reference, each where asked; pictures saved as `name`.
  const measureRun = async (
    name,
    query,
    { scale = 0, still: stillToo = true, animated = true, frames = FRAMES, warmup = WARMUP } = {},
  ) => {
    await open(page, base, `${LAYER_QUERY}&t=${T}&${query}`);
    if (scale) {
      await page.evaluate((scale) => {
        const canvas = document.querySelector('#scene');
        window.noiseLab.app.cloud.setSize(Math.round(canvas.width * scale), Math.round(canvas.height * scale));
      }, scale);
    }
    const run = {};
    if (stillToo) {
      const frame = await time(page, frames, warmup);
      const picture = await still(page);
      save(`${size}-layer-${name}`, picture);
      run.still = { frameMs: frame.wall, gpuMs: frame.gpu, ssim: maskedSsim(picture, ref.picture, ref.mask) };
    }
    if (animated) {
      const sequenceMs = await animate(page, SEQUENCE.dt, SEQUENCE.frames, SEQUENCE.orbit);
      const last = await shot(page);
      save(`${size}-layer-${name}-animated`, last);
      run.animated = {
        frameMs: median(sequenceMs.slice(-SEQUENCE.measured)),
        wallMs: sequenceMs,
        ssim: maskedSsim(last, refEnd.picture, refEnd.mask),
      };
    }
    console.log(
      `${size} layer, ${name}:${run.still ? ` still ${run.still.frameMs.toFixed(0)} ms SSIM ${run.still.ssim.toFixed(4)}` : ''}${run.animated ? ` animated ${run.animated.frameMs.toFixed(1)} ms SSIM ${run.animated.ssim.toFixed(4)}` : ''}`,
    );
    return run;
  };
  const boxAnimated = async () => {
    await open(page, base, `t=${T}&${BOX_QUERY}`);
    return median((await animate(page, SEQUENCE.dt, SEQUENCE.frames, SEQUENCE.orbit)).slice(-SEQUENCE.measured));
  };
  const boxMs = [await boxAnimated()];
  const runs = [];
  for (const quality of LAYER_LEVELS)
    runs.push({ quality, ...(await measureRun(quality, `cloud.quality=${quality}`)) });
  boxMs.push(await boxAnimated());
  const box = { animatedMs: boxMs, frameMs: boxMs.reduce((a, b) => a + b, 0) / boxMs.length };
  console.log(`${size} box, High animated: ${boxMs.map((ms) => ms.toFixed(1)).join(' and ')} ms, beside the layer's`);
  const ceilings = [];
  for (const c of LAYER_TARGETS.stillSsim.at.includes(size) ? LAYER_CEILINGS : []) {
    // These take seconds a frame here: a few frames.
    ceilings.push({
      key: c.key,
      name: c.name,
      ...(await measureRun(c.key, c.query, {
        scale: c.scale,
        still: c.still !== false,
        animated: c.animated ?? false,
        frames: 3,
        warmup: 1,
      })),
    });
  }
  // The deck's motion, judged as the box's is (motion.mjs) but with the planet on, as a user sees
  // it (the deck's region then takes in its shadow on the ground), where the targets are set.
  const motion = LAYER_TARGETS.stillSsim.at.includes(size)
    ? await measureMotion(
        page,
        base,
        size,
        ['high'],
        (level, cycle) => `${LAYER_QUERY}&${motionQuery(level, cycle, true)}`,
        'layer-motion',
      )
    : null;
  return {
    size,
    query: LAYER_QUERY,
    reference: { frameMs: refFrame.wall, cloudPixels: ref.pixels, animatedCloudPixels: refEnd.pixels },
    box,
    runs,
    ceilings,
    motion,
  };
}

export function layerRows(results) {
  const run = (s, q) => results.layer.find((l) => l.size === s)?.runs.find((r) => r.quality === q);
  return LAYER_LEVELS.flatMap((q) => [
    {
      measure: `${cap(q)}, still: whole frame`,
      value: (s) => run(s, q)?.still.frameMs,
      target: null,
      format: fixed(0, ' ms'),
    },
    {
      measure: `${cap(q)}, still: SSIM`,
      value: (s) => run(s, q)?.still.ssim,
      target: q === 'high' ? LAYER_TARGETS.stillSsim : null,
      format: fixed(3),
    },
    {
      measure: `${cap(q)}, animated (0.1 s a frame): whole frame`,
      value: (s) => run(s, q)?.animated.frameMs,
      target: null,
      format: fixed(1, ' ms'),
    },
    ...(q === 'high'
      ? [
          {
            measure: "High, animated: against the box's High animated, same run",
            value: (s) => run(s, q)?.animated.frameMs / results.layer.find((l) => l.size === s)?.box?.frameMs,
            target: LAYER_TARGETS.againstBox,
            format: fixed(2, ' ×'),
          },
        ]
      : []),
    {
      measure: `${cap(q)}, animated: SSIM of the last frame`,
      value: (s) => run(s, q)?.animated.ssim,
      target: q === 'high' ? LAYER_TARGETS.animatedSsim : null,
      format: fixed(3),
    },
  ]).concat([
    {
      measure: "The box's High, animated: whole frame (same run)",
      value: (s) => results.layer.find((l) => l.size === s)?.box?.frameMs,
      target: null,
      format: fixed(1, ' ms'),
    },
    {
      measure: 'Reference: whole frame',
      value: (s) => results.layer.find((l) => l.size === s)?.reference.frameMs,
      target: null,
      format: fixed(0, ' ms'),
    },
    {
      measure: 'Layer pixels at t = 2 (Reference)',
      value: (s) => results.layer.find((l) => l.size === s)?.reference.cloudPixels,
      target: null,
      format: (v) => v.toLocaleString('en-US'),
    },
  ]);
}

/** The layer's ceilings, a table for each size they were measured at. */
export function ceilingsTable(results) {
  const ms = (v, digits) => (Number.isFinite(v) ? `${v.toFixed(digits)} ms` : '');
  const ssimOf = (v) => (Number.isFinite(v) ? v.toFixed(3) : '');
  return results.layer
    .filter((l) => l.ceilings?.length)
    .map((l) =>
      [
        `| At ${sizeName(l.size)} | Still: whole frame | Still: SSIM | Animated: whole frame | Animated: SSIM of the last frame |`,
        '| --- | ---: | ---: | ---: | ---: |',
        ...l.ceilings.map(
          (c) =>
            `| ${c.name} | ${ms(c.still?.frameMs, 0)} | ${ssimOf(c.still?.ssim)} | ${ms(c.animated?.frameMs, 1)} | ${ssimOf(c.animated?.ssim)} |`,
        ),
      ].join('\n'),
    )
    .join('\n\n');
}

/** The deck's motion: High's last frame at each interval against its own still, and its grid figure (the worse axis), where it was measured. */
export function layerMotionTable(results) {
  const dts = MOTION.dts.map(dtName);
  const lines = [
    `| Size | Still against Reference | ${dts.join(' | ')} | Grid: Reference's, the still's | Grid: ${dts.join(', ')} |`,
    `| --- | ---: |${' ---: |'.repeat(MOTION.dts.length)} ---: | ---: |`,
  ];
  const worse = (g) => (g && g.x !== null ? Math.max(g.x, g.y).toFixed(2) : '—');
  for (const l of results.layer) {
    const high = l.motion?.runs.find((r) => r.level === 'high');
    if (high)
      lines.push(
        `| ${sizeName(l.size)} | ${high.still.ssim.toFixed(3)} | ${high.sequences.map((q) => q.ownSsim.toFixed(3)).join(' | ')} | ${worse(l.motion.referenceGrid)}, ${worse(high.still.grid)} | ${high.sequences.map((q) => worse(q.grid)).join(', ')} |`,
      );
  }
  return lines.length > 2 ? lines.join('\n') : null;
}
