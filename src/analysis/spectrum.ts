// Power spectrum and histogram of a 2D slice of the planet's noise. Pure functions: the analysis
// worker runs them off the main thread, and the unit tests check them against the theory.
import FFT from 'fft.js';
import { fbm, type Fbm, type Offsets } from '../noise/fbm';

export interface Analysis {
  /** Radial frequency bins (cycles across the slice) and the mean power in each. */
  k: Float64Array;
  power: Float64Array;
  /** The band the octaves cover, in the same bins, clipped to what the slice resolves. */
  band: [number, number];
  slope: number;
  theory: number | null;
  histogram: { counts: Uint32Array; min: number; max: number; mean: number };
}

/** fbm on the plane z = origin z over origin + [-extent/2, extent/2]^2, n x n samples. */
export function sampleSlice(
  s: Fbm,
  n: number,
  extent: number,
  origin: readonly [number, number, number] = [0, 0, 0],
  offsets: Offsets = [],
): Float64Array {
  const out = new Float64Array(n * n);
  for (let j = 0; j < n; j++) {
    const y = origin[1] + (j / n - 0.5) * extent;
    for (let i = 0; i < n; i++) out[j * n + i] = fbm(origin[0] + (i / n - 0.5) * extent, y, origin[2], s, offsets);
  }
  return out;
}

/**
 * |FFT|^2 of the slice, mean removed and Hann-windowed: the slice is not periodic, and without the
 * window its edges would leak a k^-2 floor over every steeper spectrum.
 */
export function powerSpectrum2D(data: Float64Array, n: number): Float64Array {
  let mean = 0;
  for (const v of data) mean += v;
  mean /= data.length;
  const hann = Float64Array.from({ length: n }, (_, i) => 0.5 - 0.5 * Math.cos((2 * Math.PI * i) / n));
  const fft = new FFT(n);
  const rows = new Float64Array(2 * n * n);
  const line = new Array<number>(2 * n).fill(0);
  const out = fft.createComplexArray();
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      line[2 * i] = (data[j * n + i]! - mean) * hann[i]! * hann[j]!;
      line[2 * i + 1] = 0;
    }
    fft.transform(out, line);
    rows.set(out, 2 * n * j);
  }
  const power = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      line[2 * j] = rows[2 * (n * j + i)]!;
      line[2 * j + 1] = rows[2 * (n * j + i) + 1]!;
    }
    fft.transform(out, line);
    for (let j = 0; j < n; j++) power[j * n + i] = out[2 * j]! ** 2 + out[2 * j + 1]! ** 2;
  }
  return power;
}

/** Each bin of an n × n spectrum (powerSpectrum2D's layout): its signed frequencies kx, ky in
 * cycles across the slice, their radius, and its index. */
export function forEachBin(n: number, fn: (kx: number, ky: number, r: number, index: number) => void): void {
  for (let j = 0; j < n; j++) {
    const ky = j <= n / 2 ? j : j - n;
    for (let i = 0; i < n; i++) {
      const kx = i <= n / 2 ? i : i - n;
      fn(kx, ky, Math.hypot(kx, ky), j * n + i);
    }
  }
}

/** Mean power over rings of integer radius 1 .. n/2 (not the sum: a 2D density). */
export function radialAverage(power: Float64Array, n: number): { k: Float64Array; power: Float64Array } {
  const half = n / 2;
  const sum = new Float64Array(half + 1),
    count = new Float64Array(half + 1);
  forEachBin(n, (_kx, _ky, radius, index) => {
    const r = Math.round(radius);
    if (r >= 1 && r <= half) {
      sum[r]! += power[index]!;
      count[r]!++;
    }
  });
  const k = new Float64Array(half),
    p = new Float64Array(half);
  for (let r = 1; r <= half; r++) {
    k[r - 1] = r;
    p[r - 1] = sum[r]! / Math.max(1, count[r]!);
  }
  return { k, power: p };
}

/** Least-squares slope of log P against log k over kMin <= k <= kMax. */
export function fitSlope(k: Float64Array, power: Float64Array, kMin: number, kMax: number): number {
  let n = 0,
    sx = 0,
    sy = 0,
    sxx = 0,
    sxy = 0;
  for (let i = 0; i < k.length; i++) {
    if (k[i]! < kMin || k[i]! > kMax || !(power[i]! > 0)) continue;
    const x = Math.log(k[i]!),
      y = Math.log(power[i]!);
    n++;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return n < 2 ? NaN : (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/** H = -log(persistence) / log(lacunarity); a 2D spectrum falls as f^-(2H + 2). */
export function theorySlope(persistence: number, lacunarity: number): number | null {
  if (!(persistence > 0) || !(lacunarity > 1)) return null;
  const H = -Math.log(persistence) / Math.log(lacunarity);
  return -(2 * H + 2);
}

/** From the first octave's frequency to the last's, in bins of a slice `extent` wide. */
export function octaveBand(s: Fbm, extent: number, n: number): [number, number] {
  const lo = s.frequency * extent;
  const hi = s.frequency * s.lacunarity ** (s.octaves - 1) * extent;
  return [Math.max(1, lo), Math.min(hi, 0.8 * (n / 2))];
}

/** Counts of `data` in `bins` equal bins from `lo` to `hi`; values beyond them count in the end bins. */
export function binCounts(data: ArrayLike<number>, lo: number, hi: number, bins: number): number[] {
  const counts = new Array<number>(bins).fill(0);
  const width = hi - lo || 1;
  for (let i = 0; i < data.length; i++)
    counts[Math.min(bins - 1, Math.max(0, Math.floor(((data[i]! - lo) / width) * bins)))]!++;
  return counts;
}

export function histogram(data: Float64Array, bins: number): Analysis['histogram'] {
  let min = Infinity,
    max = -Infinity,
    mean = 0;
  for (const v of data) {
    if (v < min) min = v;
    if (v > max) max = v;
    mean += v;
  }
  mean /= data.length;
  return { counts: Uint32Array.from(binCounts(data, min, max, bins)), min, max, mean };
}

/** The slice's spectrum and histogram; `samples` are its values where they come from elsewhere (the GPU). */
export function analyse(
  s: Fbm,
  n: number,
  extent: number,
  origin?: readonly [number, number, number],
  offsets?: Offsets,
  samples?: Float64Array,
): Analysis {
  const slice = samples ?? sampleSlice(s, n, extent, origin, offsets);
  const { k, power } = radialAverage(powerSpectrum2D(slice, n), n);
  const band = octaveBand(s, extent, n);
  return {
    k,
    power,
    band,
    slope: fitSlope(k, power, band[0], band[1]),
    theory: theorySlope(s.persistence, s.lacunarity),
    histogram: histogram(slice, 32),
  };
}
