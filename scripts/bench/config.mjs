// The bench's command line, which every part of it reads, and the little arithmetic they share.
export const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
export const SIZES = arg('sizes', '640x360,1280x720')
  .split(',')
  .map((s) => s.split('x').map(Number));
export const FRAMES = Math.max(3, Number(arg('frames', 10)));
export const WARMUP = 2;
// Reference takes 30 s to 2 min a frame on software: one, after the picture it has just drawn
// (which warms it up), and it varies least.
export const REFERENCE_FRAMES = 1;
export const T = 2;
// The animated run: 24 frames 0.1 s apart (the 100 ms budget's frame interval), 0.5° a frame.
export const SEQUENCE = { frames: 24, dt: 0.1, orbit: 0.5, measured: 12 };
export const BASES_ONLY = process.argv.includes('--bases-only');
// `--layer-only`: the cloud layer's runs alone.
export const LAYER_ONLY = process.argv.includes('--layer-only');
export const NO_BASES = process.argv.includes('--no-bases');
// `--load-only`: the first load alone (scripts/bench/load.mjs): chunk sizes and the first frame.
export const LOAD_ONLY = process.argv.includes('--load-only');
// `--motion-only`: the moving cloud's table and the paused run alone (scripts/bench/motion.mjs).
export const MOTION_ONLY = process.argv.includes('--motion-only');
// `--against DIR`: High's frame costs against another build (scripts/bench/costs.mjs).
export const AGAINST = arg('against', null);
// `--no-readme`: leave bench/README.md's tables as they are. `--readme-from FILE`: measure nothing,
// rewrite those tables from a results file.
export const NO_README = process.argv.includes('--no-readme');
export const README_FROM = arg('readme-from', null);
export const PICTURES = arg('pictures', 'bench');

export const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : null;
};
export const seconds = (since) => Math.round((Date.now() - since) / 1000);
