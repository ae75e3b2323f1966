// The Isotropy row: how the basis's power spreads over directions, on three slices along the
// lattice's planes. A lattice shows on the axes; a directional noise leans off them.
import { forEachBin } from './spectrum';
import { SLICE } from './sampling-plan';

export interface Isotropy {
  /** The power's share in each of eight 22.5° sectors of direction, the first centred on the
   * slice's first axis, averaged over the three slices (xy, xz, yz). */
  sectors: number[];
  /** The share in the sectors on the axes (0° and 90°): a quarter for an isotropic noise. */
  axes: number;
  /** The share along each of x, y and z (its sector in the two slices that hold it): 1/8 each
   * for an isotropic noise; gradients with no z make z's next to nothing. */
  along: [number, number, number];
  /** Per slice: how much the power leans one way (0 round, 1 one line) and that way's angle in degrees. */
  anisotropy: number[];
  angle: number[];
  verdict: 'isotropic' | 'axis-aligned' | 'directional';
  /** For axis-aligned: the axis whose share is furthest from 1/8; for directional: the slice's plane and angle. */
  detail: string;
  /**
   * The Isotropy picture: the three slices' power, each as a share of its own within the measured
   * ring (3 ≤ r ≤ n/2), averaged; n × n, row by row, frequency 0 at column and row n/2 − 1 (kx =
   * column − n/2 + 1, ky = row − n/2 + 1). Its share on the axes' sectors within the ring is `axes`.
   */
  plot: { n: number; power: number[] };
}

/** Below this lean in every slice, a noise is round; Improved Noise's is about 0.1. */
const ROUND = 0.25;
/** The lean's angle within this of an axis (degrees) is the axis's. */
const ON_AXIS = 11.25;
const PLANES = ['xy', 'xz', 'yz'] as const;

/** Within the ring the directions are measured over: the first rings carry the window's leakage, and a disc, not the square (its corners are all diagonal). */
const inRing = (r: number, n: number): boolean => r >= 3 && r <= n / 2;

/** The power spectrum's sectors and lean, of one n × n slice. */
function directions(power: Float64Array, n: number): { shares: number[]; lean: number; angle: number; total: number } {
  const sectors = new Array<number>(8).fill(0);
  let total = 0,
    xx = 0,
    yy = 0,
    xy = 0;
  forEachBin(n, (kx, ky, r, index) => {
    if (!inRing(r, n)) return;
    const p = power[index]!;
    const s = Math.round((Math.atan2(ky, kx) + Math.PI) / (Math.PI / 8)) % 8;
    sectors[s]! += p;
    total += p;
    xx += (p * kx * kx) / (r * r);
    yy += (p * ky * ky) / (r * r);
    xy += (p * kx * ky) / (r * r);
  });
  const lean = Math.hypot(xx - yy, 2 * xy) / (xx + yy || 1);
  const angle = ((0.5 * Math.atan2(2 * xy, xx - yy) * 180) / Math.PI + 180) % 180;
  return { shares: sectors.map((p) => p / (total || 1)), lean, angle, total };
}

/** The slices' power as shares of their own totals, averaged, with frequency 0 in the middle. */
function meanSpectrum(spectra: Float64Array[], totals: number[], n: number): number[] {
  const out = new Array<number>(n * n).fill(0);
  spectra.forEach((p, k) =>
    forEachBin(n, (kx, ky, _r, index) => {
      out[(ky + n / 2 - 1) * n + kx + n / 2 - 1]! += p[index]! / (totals[k]! || 1) / spectra.length;
    }),
  );
  return out.map((v) => Number(v.toPrecision(4)));
}

/** From the power spectra (powerSpectrum2D) of three slices on the lattice's planes: xy, xz, yz, each n × n. */
export function isotropy(spectra: Float64Array[], n = SLICE): Isotropy {
  const d = spectra.map((p) => directions(p, n));
  const sectors = [0, 1, 2, 3, 4, 5, 6, 7].map((k) => d.reduce((sum, x) => sum + x.shares[k]! / d.length, 0));
  const [xy, xz, yz] = d.map((x) => x.shares) as [number[], number[], number[]];
  const along: [number, number, number] = [(xy[0]! + xz[0]!) / 2, (xy[4]! + yz[0]!) / 2, (xz[4]! + yz[4]!) / 2];
  // A slice that leans off the axes is one direction (an axis-aligned one leans on them in its
  // slices); one that leans on an axis, with none off them, is the lattice's.
  const onAxis = (angle: number): boolean => Math.min(angle, Math.abs(angle - 90), 180 - angle) <= ON_AXIS;
  const leaning = d
    .map((x, i) => ({ ...x, i }))
    .filter((x) => x.lean >= ROUND)
    .sort((a, b) => b.lean - a.lean);
  const off = leaning.find((x) => !onAxis(x.angle));
  const far = [0, 1, 2].reduce(
    (b, i) => (Math.abs(Math.log(along[i]! * 8)) > Math.abs(Math.log(along[b]! * 8)) ? i : b),
    0,
  );
  const verdict = off ? 'directional' : leaning.length ? 'axis-aligned' : 'isotropic';
  const detail = off
    ? `${off.angle.toFixed(0)}° in ${PLANES[off.i]}`
    : leaning.length
      ? `${'xyz'[far]} ${along[far]! < 1 / 8 ? 'lacks' : 'holds'} power (${(along[far]! * 100).toFixed(0)}%, 12.5% round)`
      : '';
  return {
    sectors,
    axes: sectors[0]! + sectors[4]!,
    along,
    anisotropy: d.map((x) => x.lean),
    angle: d.map((x) => x.angle),
    verdict,
    detail,
    plot: {
      n,
      power: meanSpectrum(
        spectra,
        d.map((x) => x.total),
        n,
      ),
    },
  };
}
