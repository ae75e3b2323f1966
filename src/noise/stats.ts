import { fbm, type Fbm } from './fbm';

/**
 * The mean and standard deviation of a fractal's values, from `n` points of a low-discrepancy
 * sequence (the R3 sequence) spread over 32 lattice cells of the first octave. The cloud
 * standardises its noise with them, so Coverage means the same share of the noise whatever the
 * basis, its return, metric and fractal, whose ranges differ (Worley's f2 in manhattan sits about
 * 1.1, its f2 − f1 about −0.6, Perlin's fBm about 0).
 */
export function fbmStats(s: Fbm, n = 1024): { mean: number; std: number } {
  // R3: the additive recurrence with the inverse powers of the plastic number's cube analogue.
  const g = 1.2207440846057596;
  const a = [1 / g, 1 / g ** 2, 1 / g ** 3];
  const span = 32 / s.frequency;
  let sum = 0, squares = 0;
  for (let k = 1; k <= n; k++) {
    const v = fbm(((a[0]! * k) % 1) * span, ((a[1]! * k) % 1) * span, ((a[2]! * k) % 1) * span, s);
    sum += v;
    squares += v * v;
  }
  const mean = sum / n;
  return { mean, std: Math.sqrt(Math.max(0, squares / n - mean * mean)) };
}
