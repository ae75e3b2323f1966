import { describe, expect, it } from 'vitest';
import {
  fbm,
  octaveDrift,
  octaveOffset,
  LAYER_EVOLUTION,
  LAYER_FLOW,
  layerFlow,
  octaveSpin,
  type Fbm,
} from '../../src/noise/fbm';

const s: Fbm = { octaves: 5, persistence: 0.5, lacunarity: 2.1, frequency: 1.6 };
const offsets = (time: number, loop = 0) => Array.from({ length: s.octaves }, (_, i) => octaveOffset(i, time, loop));
const dist = (a: readonly number[], b: readonly number[]) => Math.hypot(...a.map((v, k) => v - b[k]!));

describe('octave motion', () => {
  it('without a loop, each octave drifts in a line: its drift times time', () => {
    for (let i = 0; i < 6; i++) {
      const d = octaveDrift(i);
      expect(octaveOffset(i, 2.5)).toEqual(d.map((c) => c * 2.5));
    }
    expect(fbm(0.4, 0.2, 0.1, s, offsets(1))).not.toBe(fbm(0.4, 0.2, 0.1, s, offsets(0)));
  });

  it('with a loop, the offsets at t and t + loop are the same, and differ within the loop', () => {
    const loop = 1.5;
    for (const t of [0, 0.3, 1.49, 2.2, 17.9]) {
      for (let i = 0; i < 6; i++) {
        const a = octaveOffset(i, t, loop),
          b = octaveOffset(i, t + loop, loop),
          c = octaveOffset(i, t + 3 * loop, loop);
        for (let k = 0; k < 3; k++) {
          expect(b[k]).toBeCloseTo(a[k]!, 12);
          expect(c[k]).toBeCloseTo(a[k]!, 12);
        }
        expect(dist(octaveOffset(i, t + loop / 2, loop), a)).toBeGreaterThan(0.1);
      }
    }
  });

  it('with a loop, moves at the drift speed and never jumps, across the wrap too', () => {
    const dt = 1e-3;
    for (const loop of [2, 1.3]) {
      // A coarse grid through two loops, and steps that straddle each multiple of the loop (the
      // wrap, where the phase restarts) from -loop to 3·loop, starting on either side of it.
      const times: number[] = [];
      for (let t = -0.05; t < 2 * loop; t += 0.0371) times.push(t);
      const wraps = [-1, 0, 1, 2, 3].map((k) => k * loop);
      for (const w of wraps) for (let j = -6; j <= 2; j++) times.push(w + (j / 4) * dt);
      // Each wrap really is crossed by some step of length dt.
      for (const w of wraps) expect(times.some((t) => t < w && t + dt > w)).toBe(true);
      for (let i = 0; i < 6; i++) {
        const speed = Math.hypot(...octaveDrift(i));
        let worst = 0;
        for (const t of times)
          worst = Math.max(worst, dist(octaveOffset(i, t + dt, loop), octaveOffset(i, t, loop)) / dt);
        // A circle at constant speed: every step is the speed times dt (a jump would be far more).
        expect(worst).toBeCloseTo(speed, 3);
        // It leaves along the drift, as the line does.
        const start = octaveOffset(i, dt, loop).map((c) => c / dt);
        expect(dist(start, octaveDrift(i))).toBeLessThan(1e-2);
      }
    }
  });

  it('makes the noise itself periodic in time', () => {
    const loop = 3;
    for (const [x, y, z] of [
      [0.1, 0.2, 0.3],
      [-0.7, 0.4, 0.9],
      [0.5, -0.5, 0.05],
    ] as const) {
      expect(fbm(x, y, z, s, offsets(0.8 + loop, loop))).toBeCloseTo(fbm(x, y, z, s, offsets(0.8, loop)), 10);
      expect(
        Math.abs(fbm(x, y, z, s, offsets(0.8 + loop / 2, loop)) - fbm(x, y, z, s, offsets(0.8, loop))),
      ).toBeGreaterThan(1e-3);
    }
  });
});

describe("the cloud layer turns about the planet's axis", () => {
  const cells = (i: number) => 1.35 * 2.8 * 2.1 ** i;
  it('without a loop: the flow at its rate, and each octave along its latitude at a share of its drift speed in its own cells, east and west in turn', () => {
    expect(layerFlow(2.5)).toBeCloseTo(LAYER_FLOW * 2.5, 12);
    for (let i = 0; i < 6; i++) {
      const rate = octaveSpin(i, 2.5, 0, cells(i)) / 2.5;
      expect(Math.abs(rate) * cells(i)).toBeCloseTo(LAYER_EVOLUTION * Math.hypot(...octaveDrift(i)), 10);
      expect(Math.sign(rate)).toBe(i % 2 === 0 ? 1 : -1);
    }
  });

  it('with a loop: the same angles a loop on, the flow a whole number of turns (at least one), each octave leaving at its speed', () => {
    for (const loop of [1.5, 4.5, 30, 60]) {
      const turns = Math.max(1, Math.round((LAYER_FLOW * loop) / (2 * Math.PI)));
      for (const t of [0, 0.4, 1.49, 7.3, loop - 1e-9]) {
        // The same rotation a loop on (modulo a turn), and no jump anywhere, the wrap included.
        expect(Math.cos(layerFlow(t + loop, loop) - layerFlow(t, loop))).toBeCloseTo(1, 9);
        expect(Math.abs(Math.sin(layerFlow(t + 1e-5, loop) - layerFlow(t, loop)))).toBeLessThan(
          1.01e-5 * ((2 * Math.PI * turns) / loop),
        );
        for (let i = 0; i < 6; i++) {
          const a = octaveSpin(i, t, loop, cells(i));
          expect(octaveSpin(i, t + loop, loop, cells(i))).toBeCloseTo(a, 9);
          expect(Math.abs(octaveSpin(i, t + 1e-5, loop, cells(i)) - a)).toBeLessThan(
            1.01e-5 * ((LAYER_EVOLUTION * Math.hypot(...octaveDrift(i))) / cells(i)),
          );
        }
      }
      // Half a loop on, the flow has made half its turns: it moves.
      expect(layerFlow(loop / 2, loop)).toBeCloseTo(Math.PI * turns, 9);
      for (let i = 0; i < 6; i++) {
        const rate = (octaveSpin(i, 1e-6, loop, cells(i)) - octaveSpin(i, 0, loop, cells(i))) / 1e-6;
        expect(Math.abs(rate) * cells(i)).toBeCloseTo(LAYER_EVOLUTION * Math.hypot(...octaveDrift(i)), 4);
        expect(Math.sign(rate)).toBe(i % 2 === 0 ? 1 : -1);
      }
    }
  });
});
