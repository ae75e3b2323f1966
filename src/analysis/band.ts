// The Band row: the noise's spectrum slope over its octaves' band, and the share of one octave's
// power above twice its lattice frequency, the next octave's band, where a basis should have little.
import { analyse, forEachBin, powerSpectrum2D } from './spectrum';
import { BAND_CELLS, SLICE, SLOPE_EXTENT, SLOPE_N, type Settings } from './sampling-plan';

export interface Band {
  /** The noise's spectrum slope over its octaves' band (as the panel fits it), and the theory's. */
  slope: number;
  theory: number | null;
  /** One octave of the basis: the power's share above twice its lattice frequency. */
  high: number;
  verdict: 'band-limited' | 'broadband';
  /** The Band picture, the Spectrum view's plot: the noise's radial power by frequency (cycles across its slice), and the octaves' band. */
  plot: { k: number[]; power: number[]; band: [number, number] };
}

/** Above twice the lattice frequency, a basis should have next to nothing: the next octave's band. */
const HIGH_SHARE = 0.05;

/** From the basis's band slice (n × n over BAND_CELLS cells) and the noise's own slice. */
export function band(slice: ArrayLike<number>, noiseSlice: ArrayLike<number>, s: Settings, n = SLICE): Band {
  const power = powerSpectrum2D(Float64Array.from(slice), n);
  // Bins are cycles across the slice: twice the lattice frequency is 2 × BAND_CELLS.
  const cut = 2 * BAND_CELLS;
  let high = 0,
    total = 0;
  forEachBin(n, (_kx, _ky, r, index) => {
    if (r < 1) return;
    total += power[index]!;
    if (r > cut) high += power[index]!;
  });
  const a = analyse({ ...s }, SLOPE_N, SLOPE_EXTENT, [0, 0, 0], [], Float64Array.from(noiseSlice));
  const share = high / (total || 1);
  return {
    slope: a.slope,
    theory: a.theory,
    high: share,
    verdict: share < HIGH_SHARE ? 'band-limited' : 'broadband',
    plot: { k: Array.from(a.k), power: Array.from(a.power, (p) => Number(p.toPrecision(4))), band: a.band },
  };
}
