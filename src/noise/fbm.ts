// Fractional Brownian motion, the reference for src/shaders/noise/fbm.glsl.
import { improvedNoise3, improvedNoise3d } from './perlin';

export interface Fbm {
  octaves: number;
  persistence: number;
  lacunarity: number;
  frequency: number;
}

/**
 * Each octave drifts along its own direction, faster as it gets finer, so animated fBm billows
 * rather than slides. time = 0 is plain fBm.
 */
export function octaveDrift(i: number): [number, number, number] {
  const speed = 0.35 + 0.25 * i;
  return [Math.sin(1.7 * i + 0.3) * speed, Math.cos(2.3 * i + 0.1) * speed, Math.sin(0.9 * i + 1.3) * speed];
}

/** Sum of octaves: amplitude persistence^i at frequency frequency * lacunarity^i. */
export function fbm(x: number, y: number, z: number, s: Fbm, time = 0, p?: Uint8Array): number {
  let sum = 0, amp = 1, freq = s.frequency;
  for (let i = 0; i < s.octaves; i++) {
    const [dx, dy, dz] = octaveDrift(i);
    sum += amp * improvedNoise3(x * freq + time * dx, y * freq + time * dy, z * freq + time * dz, p);
    freq *= s.lacunarity;
    amp *= s.persistence;
  }
  return sum;
}

/** fBm and its gradient, [f, df/dx, df/dy, df/dz]. */
export function fbmD(x: number, y: number, z: number, s: Fbm, p?: Uint8Array): [number, number, number, number] {
  const out: [number, number, number, number] = [0, 0, 0, 0];
  let amp = 1, freq = s.frequency;
  for (let i = 0; i < s.octaves; i++) {
    const n = improvedNoise3d(x * freq, y * freq, z * freq, p);
    out[0] += amp * n[0];
    for (let a = 1; a < 4; a++) out[a]! += amp * freq * n[a]!;
    freq *= s.lacunarity;
    amp *= s.persistence;
  }
  return out;
}
