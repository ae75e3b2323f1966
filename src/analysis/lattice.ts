// The Lattice row: the basis's spread at the lattice's points against its spread anywhere. A
// gradient noise is zero there; a value noise peaks there.
import { extremes, histograms, std, type Histograms } from './histograms';

export interface Lattice {
  /** The standard deviation of the basis at lattice points, and at points anywhere. */
  atLattice: number;
  elsewhere: number;
  ratio: number;
  verdict: 'zero at the lattice' | 'peaks at the lattice' | 'no lattice signature';
  /** The Lattice picture: histograms of the values at lattice points and elsewhere, over the same bins. */
  plot: Histograms;
}

export function lattice(at: ArrayLike<number>, elsewhere: ArrayLike<number>): Lattice {
  const a = std(at).std,
    b = std(elsewhere).std;
  const ratio = a / (b || 1);
  const [lo, hi] = extremes([at, elsewhere]);
  return {
    atLattice: a,
    elsewhere: b,
    ratio,
    verdict: ratio < 0.25 ? 'zero at the lattice' : ratio > 1.25 ? 'peaks at the lattice' : 'no lattice signature',
    plot: histograms([at, elsewhere], lo, hi),
  };
}
