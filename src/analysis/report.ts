// The report card: an object's noise sampled on the GPU by the app's sampler, once
// the GPU has finished the frame it has (src/gpu/drain.ts), a piece at a time so the page runs
// between them, and measured in a worker (./report-worker.ts) against Improved Noise's float64
// twin at the same points. Its own chunk: fetched when the Report view opens or noiseLab.report()
// is called.
import type { GpuSampler } from '../gpu/sampler';
import { objectNoise, type ObjectNoise, type Source } from '../model/object-noise';
import type { Params } from '../model/params';
import type { Measures } from './measures';
import type { Precision } from './precision';
import {
  BASIS_PARTS,
  NOISE_PARTS,
  PRECISION_PARTS,
  basisSettings,
  plan,
  type Part,
  type Plan,
  type Settings,
} from './sampling-plan';
import type { ReportRequest, ReportResult } from './report-worker';

export interface Cost {
  /** ns a sample of the noise as set on this machine's GPU, and of Improved Noise under the same
   * fractal; and the ratio (the median of the rounds', each timing both under the same load). */
  nsPerSample: number;
  reference: number;
  ratio: number;
  /** The points the noise was timed over, and the evaluations a point of its two runs (sized to its cost). */
  points: number;
  repeats: readonly [number, number];
}

export interface Row {
  measure: string;
  figure: string;
  verdict: string;
  /** Improved Noise's own verdict, and whether this noise meets it (null: nothing to judge, no Period set). */
  reference: string;
  meets: boolean | null;
  why: string;
  /** The lecture's step that shows it (?step=), or null. */
  step: string | null;
}

export interface Report extends Measures {
  source: Source;
  /** The basis in words, with the controls that shape it; and the fractal. */
  noise: string;
  settings: Settings;
  cost: Cost;
  /** Improved Noise's measures at the same points (one octave; the noise rows with this fractal). */
  reference: Measures;
  /** The GPU against the noise's own twin far from the origin; null for your own GLSL, which has none. */
  precision: Precision | null;
  rows: Row[];
  /** Wall ms from the call to the answer, and of its parts: compiling what was not compiled,
   * sampling (the wait for the GPU to drain included), timing the cost, measuring in the worker;
   * and the longest piece of the GPU's part (the longest the report held the page at once). */
  ms: number;
  phases: { compile: number; sample: number; cost: number; measure: number; longest: number };
}

/** The cost, as the bench takes it (scripts/bench/bases.mjs): the slope between 1 and 5
 * evaluations a point, from each run's fastest over the rounds. Each of 4 rounds times Improved
 * Noise under the same fractal beside the noise, so that both meet the same load. */
const COST_REPEATS = [1, 5] as const;
const COST_ROUNDS = 4;
/** A run of the noise at most this long where it can be (ms), as its sampling rate has it: that
 * counts the points' upload and readback too, about twice the run's own here. */
const RUN_MS = 30;
/** The fewest and most points a noise is timed over (Improved Noise always the most). Fewer
 * than 1024 (four rows of the sampler's target) time the GPU idling: a row is drawn whole, and a
 * short draw runs on fewer of SwiftShader's threads (1024 points read 1.5 × 4096's a sample). */
const COST_POINTS: readonly [number, number] = [1024, 4096];

let worker: Worker | null = null;
let sent = 0;
const waiting = new Map<number, { resolve: (r: ReportResult) => void; reject: (e: Error) => void }>();

function measurer(): Worker {
  if (worker) return worker;
  const w = (worker = new Worker(new URL('./report-worker.ts', import.meta.url), { type: 'module' }));
  w.onmessage = (e: MessageEvent<{ id: number; result?: ReportResult; error?: string }>) => {
    const job = waiting.get(e.data.id);
    waiting.delete(e.data.id);
    if (e.data.result) job?.resolve(e.data.result);
    else job?.reject(new Error(e.data.error ?? 'the report worker failed'));
  };
  w.onerror = (e) => {
    for (const job of waiting.values()) job.reject(new Error(`the report worker failed: ${e.message}`));
    waiting.clear();
    worker = null;
  };
  return w;
}

/** A piece of the GPU's part holds the page about this long (ms): its points are sized from the
 * last piece's time (Gabor's sample costs 50 times Improved Noise's). */
const PIECE_MS = 20;
const FIRST_PIECE = 1024;
const PIECE_POINTS: readonly [number, number] = [1024, 1 << 15];

/** The next piece's points, from the last's: `n` points in `ms`. */
function nextPiece(n: number, ms: number): number {
  const [lo, hi] = PIECE_POINTS;
  return Math.min(hi, Math.max(lo, 256 * Math.round((n * PIECE_MS) / Math.max(ms, 0.1) / 256)));
}

/** Work run once the GPU has drained (the sampler's drain, src/gpu/drain.ts), and its own ms. */
type Piece = <T>(work: () => T) => Promise<[T, number]>;

/** The parts' points, a piece at a time once the GPU has drained (between()), their values split again. */
async function sampleParts<P extends Part>(
  sampler: GpuSampler,
  piece: Piece,
  noise: ObjectNoise,
  p: Plan,
  parts: readonly P[],
): Promise<{ values: Record<P, Float32Array>; msPerPoint: number }> {
  const total = parts.reduce((n, part) => n + p[part].length, 0);
  const points = new Float32Array(total);
  for (let o = 0, k = 0; k < parts.length; o += p[parts[k]!].length, k++) points.set(p[parts[k]!], o);
  const all = new Float32Array(total / 3);
  // The largest piece's rate (its fixed costs the least): what sizes the cost's runs.
  let msPerPoint = 0,
    largest = 0;
  for (let i = 0, chunk = FIRST_PIECE; i < all.length; ) {
    const n = Math.min(chunk, all.length - i);
    const [values, ms] = await piece(() => sampler.sampleNoise(noise, points.subarray(3 * i, 3 * (i + n))));
    all.set(values, i);
    chunk = nextPiece(n, ms);
    if (n >= largest) (largest = n), (msPerPoint = ms / n);
    i += n;
  }
  const out = {} as Record<P, Float32Array>;
  for (let o = 0, k = 0; k < parts.length; k++) {
    const n = p[parts[k]!].length / 3;
    out[parts[k]!] = all.slice(o, o + n);
    o += n;
  }
  return { values: out, msPerPoint };
}

/** ns a sample of each noise (the object's, then Improved Noise under the same fractal), and
 * their ratio. Each run's time is its fastest over the rounds: what else the machine does only
 * ever adds to a run, and this machine's two cores are shared. A noise that costs too much for
 * RUN_MS at 4096 points (its rate as sampled: `msPerPoint`) is timed over fewer, and if need be
 * at 1 and 2, 3 or 4 evaluations a point, so that Gabor holds the page as little as it can. A
 * round's count at a time, each once the GPU has drained (between()), so the page runs between
 * them and no frame is in a run. Improved Noise itself is timed once: its ratio is 1. */
async function nsPerSample(
  sampler: GpuSampler,
  piece: Piece,
  noises: readonly ObjectNoise[],
  msPerPoint: number,
): Promise<Cost> {
  const [lo, most] = COST_REPEATS;
  const [fewest, points] = COST_POINTS;
  const count = Math.min(
    points,
    Math.max(fewest, 2 ** Math.round(Math.log2(RUN_MS / (most * Math.max(msPerPoint, 1e-6))))),
  );
  const runs = [
    { count, repeats: [lo, Math.min(most, Math.max(lo + 1, Math.floor(RUN_MS / (count * msPerPoint))))] as const },
    // Improved Noise: the most points, at the bench's counts.
    { count: points, repeats: COST_REPEATS },
  ];
  const fastest = noises.map(() => [Infinity, Infinity]);
  for (let round = 0; round < COST_ROUNDS; round++) {
    // Each goes first in every other round: the run after the other's is the quicker here.
    const order = (round % 2 === 0 ? [0, 1] : [1, 0]).filter((i) => i < noises.length);
    for (const k of [0, 1]) {
      await piece(() => {
        // A lane each: the two noises' programs stay compiled side by side.
        for (const i of order) {
          const { count, repeats } = runs[i]!;
          fastest[i]![k] = Math.min(fastest[i]![k]!, sampler.timeNoise(noises[i]!, count, repeats[k]!, i));
        }
      });
    }
  }
  const [ns, reference = ns] = fastest.map(
    ([a, b], i) => ((b! - a!) / ((runs[i]!.repeats[1] - lo) * runs[i]!.count)) * 1e6,
  ) as [number, number?];
  return { nsPerSample: ns, reference, ratio: ns / reference, points: runs[0]!.count, repeats: runs[0]!.repeats };
}

/** The basis and fractal in words (the period where the noise tiles: the cloud's lattice always wraps). */
export function describe(s: Settings, code: string | null, tile: boolean): string {
  const basis =
    s.basis === 'value'
      ? `value (${s.interpolation ?? 'quintic'})`
      : s.basis === 'worley'
        ? `worley ${s.worleyReturn ?? 'f1'} ${s.distance ?? 'euclidean'}, jitter ${s.jitter ?? 1}`
        : s.basis === 'gabor'
          ? `gabor ${s.isotropic ? 'isotropic' : `anisotropic ${(((s.orientation ?? 0) * 180) / Math.PI).toFixed(0)}°`}, F0 ${s.gaborFrequency ?? 2}`
          : s.basis === 'custom'
            ? `custom (${code === null ? 'no code' : `${code.split('\n').length} lines`})`
            : (s.basis ?? 'perlin');
  const fractal = `${s.fractal ?? 'fbm'}, ${s.octaves} octave${s.octaves === 1 ? '' : 's'}${s.warp ? `, warp ${s.warp}` : ''}${tile && s.period ? `, period ${s.period}` : ''}`;
  return `${basis}; ${fractal}`;
}

/** The object's noise's report card, as its controls (and code) set it now, at scene time `time`. */
export async function makeReport(sampler: GpuSampler, params: Params, source: Source, time = 0): Promise<Report> {
  const start = performance.now();
  // The worker starts (a first report loads its module) while the GPU samples.
  const w = measurer();
  const noise = objectNoise(params, source, time);
  const settings = noise.settings;
  const p = plan(settings, noise.tile);
  // The basis alone, one octave at frequency 1, still: what its cells and lattice show.
  const basis: ObjectNoise = { ...noise, settings: basisSettings(settings), offsets: [] };
  // Improved Noise under the same fractal, timed beside the noise: unless the noise is it.
  const improved = (settings.basis ?? 'perlin') === 'perlin' && noise.code === null;
  const noises = improved
    ? [noise]
    : [noise, { ...noise, settings: { ...settings, basis: 'perlin' as const }, code: null }];
  // The programs first, compiled while the page runs; then the GPU's part, a piece at a time
  // once it has drained (between()): no frame waits in a readback or a timing, and the page runs
  // between the pieces.
  await Promise.all([sampler.prepare(basis), ...noises.map((n, lane) => sampler.prepare(n, lane))]);
  const compiled = performance.now();
  let longest = 0;
  const piece: Piece = (work) =>
    sampler.drain.between(() => {
      const start = performance.now();
      const out = work();
      const ms = performance.now() - start;
      longest = Math.max(longest, ms);
      return [out, ms];
    });
  const ofBasis = await sampleParts(sampler, piece, basis, p, BASIS_PARTS);
  // The points far out go with the noise's own: more points in a piece, not another piece's wait.
  const ofNoise = await sampleParts(sampler, piece, noise, p, [...NOISE_PARTS, ...PRECISION_PARTS]);
  const values: Record<Part, Float32Array> = { ...ofBasis.values, ...ofNoise.values };
  const sampled = performance.now();
  const cost = await nsPerSample(sampler, piece, noises, ofNoise.msPerPoint);
  const timed = performance.now();
  const id = ++sent;
  const request: ReportRequest = { id, settings, tile: noise.tile, offsets: noise.offsets, values };
  const result = await new Promise<ReportResult>((resolve, reject) => {
    waiting.set(id, { resolve, reject });
    w.postMessage(
      request,
      Object.values(values).map((v) => v.buffer),
    );
  });
  const partial = {
    ...result.measures,
    source,
    noise: describe(settings, noise.code, noise.tile),
    settings,
    cost,
    reference: result.reference,
    precision: result.precision,
  };
  const end = performance.now();
  return {
    ...partial,
    rows: rows(partial),
    ms: end - start,
    phases: {
      compile: compiled - start,
      sample: sampled - compiled,
      cost: timed - sampled,
      measure: end - timed,
      longest,
    },
  };
}

/** A figure as the table writes it, with a true minus sign. */
export const fmt = (v: number, digits = 2): string =>
  (Number.isFinite(v) ? v.toFixed(digits) : String(v)).replace('-', '−');
const pct = (v: number): string => `${(100 * v).toFixed(v < 0.01 ? 2 : 1)}%`;
const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** A magnitude as 2.4 × 10³ (10ⁿ alone where the mantissa is 1). */
export function sci(v: number): string {
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  const [m, e] = v.toExponential(1).split('e') as [string, string];
  const power = `10${e
    .replace('+', '')
    .replace('-', '⁻')
    .replace(/\d/g, (d) => SUPERSCRIPT[Number(d)]!)}`;
  return m === '1.0' ? power : `${m} × ${power}`;
}
const ORDER = ['C-1', 'C0', 'C1', 'C2'];
const order = (o: string): string => (o === 'C-1' ? 'discontinuous' : o);

/** The table: one row a measure, each against Improved Noise's own verdict. */
export function rows(r: Omit<Report, 'rows' | 'ms' | 'phases'>): Row[] {
  const ref = r.reference;
  const c = r.continuity,
    i = r.isotropy,
    b = r.band,
    l = r.lattice,
    g = r.range;
  const out: Row[] = [
    {
      measure: 'Range',
      figure: `${fmt(g.min)} to ${fmt(g.max)}, mean ${fmt(g.mean)}, std ${fmt(g.std)} (documented ${fmt(g.documented[0], 0)} to ${fmt(g.documented[1], 0)})`,
      verdict: g.inside ? 'inside' : `${pct(g.outside)} outside`,
      reference: ref.range.inside ? 'inside' : `${pct(ref.range.outside)} outside`,
      meets: g.inside,
      why: 'Heights, densities and palettes are set for the documented range: beyond it they clip.',
      step: 'Value noise, cubic',
    },
    {
      measure: 'Continuity',
      figure: `jump in f′ ${fmt(c.jump1, 3)}, in f″ ${fmt(c.jump2, 3)} of their size inside; as h shrinks 4×, they scale as h^${fmt(c.order1, 1)} and h^${fmt(c.order2, 1)}`,
      verdict: order(c.verdict),
      reference: order(ref.continuity.verdict),
      meets: ORDER.indexOf(c.verdict) >= ORDER.indexOf(ref.continuity.verdict),
      why: 'A jump in f′ creases the surface at every cell wall; a jump in f″ shows in its shading and normals.',
      step: 'Value noise, quintic',
    },
    {
      measure: 'Isotropy',
      figure: `axes ${pct(i.axes)} (25% round); along x, y, z ${i.along.map(pct).join(', ')}; lean ${fmt(Math.max(...i.anisotropy))}`,
      verdict: i.detail ? `${i.verdict}: ${i.detail}` : i.verdict,
      reference: ref.isotropy.verdict,
      meets: i.verdict === 'isotropic',
      why: 'Power gathered on the axes draws the lattice: streaks and grid lines a viewer finds at once.',
      step: 'Simplex',
    },
    {
      measure: 'Band',
      figure: `slope ${fmt(b.slope)}${b.theory === null ? '' : ` (theory ${fmt(b.theory)})`}; ${pct(b.high)} above twice the lattice frequency`,
      verdict: b.verdict,
      reference: ref.band.verdict,
      meets: b.verdict === 'band-limited',
      why: 'An octave must stay in its band, or the fractal’s octaves overlap and the finest alias into pixels.',
      step: 'White noise',
    },
    {
      measure: 'Lattice',
      figure: `spread ${fmt(l.atLattice, 3)} at lattice points, ${fmt(l.elsewhere, 3)} elsewhere (× ${fmt(l.ratio)})`,
      verdict: l.verdict,
      reference: ref.lattice.verdict,
      meets: l.verdict !== 'peaks at the lattice',
      why: 'Extremes that sit on the lattice points make the grid visible: value noise’s blocky look.',
      step: 'Perlin noise',
    },
  ];
  const t = r.tiling;
  out.push({
    measure: 'Tiling',
    figure: t
      ? `largest difference ${t.largest.toExponential(1)} across the period (${fmt(t.period)} units)`
      : 'no Period set',
    verdict: t ? t.verdict : '—',
    reference: ref.tiling ? ref.tiling.verdict : '—',
    meets: t ? t.verdict === 'tiles' : null,
    why: 'A texture that repeats must match across its edge, or the seam shows on every tile.',
    step: null,
  });
  const q = r.precision;
  const last = q?.radii[q.radii.length - 1] ?? 0;
  out.push({
    measure: 'Precision',
    figure: q
      ? `error under 10⁻³ out to |p| = ${sci(q.holds)}; ${sci(q.at1e4)} at |p| = 10⁴${q.holdsWrapped === null ? '' : `; wrapped by the period, under 10⁻³ out to ${sci(q.holdsWrapped)}`}`
      : 'your own GLSL has no twin to compare with',
    verdict: !q
      ? '—'
      : q.holds >= last
        ? `holds to ${sci(last)}`
        : q.holds === 0
          ? 'breaks at once'
          : `breaks past ${sci(q.holds)}`,
    reference: q ? `float32's spacing: ${sci(q.predicted)}` : '—',
    // Past a quarter of where float32's own spacing would take it, the noise loses bits of its own.
    meets: q ? q.holds >= q.predicted / 4 : null,
    why: 'Far from the origin float32 holds fewer bits of p: the GPU then draws another noise than the one set, in blocks.',
    step: null,
  });
  // A run of 5 evaluations a point no slower than one of 1 (a busy machine, a driver that skipped
  // the work) leaves no time to share out: the cost is then not measured, rather than negative.
  const timed = r.cost.nsPerSample > 0 && r.cost.reference > 0;
  out.push({
    measure: 'Cost',
    figure: timed
      ? `${r.cost.nsPerSample.toFixed(0)} ns a sample on this GPU`
      : `not measured: ${r.cost.repeats[1]} evaluations a point ran no slower than ${r.cost.repeats[0]}`,
    verdict: timed ? `${fmt(r.cost.ratio)} × Improved Noise` : 'not measured',
    reference: r.cost.reference > 0 ? `${r.cost.reference.toFixed(0)} ns` : 'not measured',
    meets: timed ? r.cost.ratio <= 1.5 : null,
    why: 'Every sample of every octave, on every vertex and every step of the cloud’s march, pays it.',
    step: 'Value noise, cubic',
  });
  return out;
}

const cell = (s: string): string => s.replace(/\|/g, '\\|');
/** ✓ where the noise meets Improved Noise's verdict, ✗ where not, nothing where there is none. */
export const mark = (r: Row): string => (r.meets === null ? '' : r.meets ? '✓ ' : '✗ ');

/** The table as Markdown, with the lecture's steps as links relative to the app's address, and
 * each row's picture where `pictures` has one (an image URL by measure: the view's data URIs). */
export function markdown(
  r: Pick<Report, 'rows' | 'noise' | 'source'>,
  base = '',
  pictures: Readonly<Record<string, string>> = {},
): string {
  const link = (step: string | null): string => (step ? `[${step}](${base}?step=${encodeURIComponent(step)})` : '—');
  const art = (measure: string): string => (pictures[measure] ? `![${measure}](${pictures[measure]})` : '—');
  return [
    `Report card: the ${r.source}'s noise, ${r.noise}`,
    '',
    '| Measure | Figure | Verdict | Improved Noise | Why it matters | Step | Picture |',
    '| --- | --- | --- | --- | --- | --- | --- |',
    ...r.rows.map(
      (x) =>
        `| ${x.measure} | ${cell(x.figure)} | ${mark(x)}${cell(x.verdict)} | ${cell(x.reference)} | ${cell(x.why)} | ${link(x.step)} | ${art(x.measure)} |`,
    ),
  ].join('\n');
}
