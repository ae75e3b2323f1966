// What the report card's pictures show, counted afresh from their plots by the unit tests (on the
// twins) and the e2e tests (on the GPU's samples), apart from the code that draws them.

/** Where along a line the series `f` (at positions `x`) changes most from one entry to the next: halfway between the two. */
export function largestChange(x: readonly number[], f: readonly number[]): number {
  let k = 0;
  for (let i = 1; i < f.length - 1; i++) if (Math.abs(f[i + 1]! - f[i]!) > Math.abs(f[k + 1]! - f[k]!)) k = i;
  return (x[k]! + x[k + 1]!) / 2;
}

/** The Isotropy picture's share of power on the axes' sectors (22.5° about 0° and 90°), in the ring 3 ≤ r ≤ n/2. */
export function axesShare({ n, power }: { n: number; power: readonly number[] }): number {
  let axes = 0,
    total = 0;
  power.forEach((p, i) => {
    const kx = (i % n) - n / 2 + 1,
      ky = Math.floor(i / n) - n / 2 + 1,
      r = Math.hypot(kx, ky);
    if (r < 3 || r > n / 2) return;
    total += p;
    const a = ((Math.atan2(ky, kx) * 180) / Math.PI + 360) % 180;
    if (Math.min(a, 180 - a) < 11.25 || Math.abs(a - 90) < 11.25) axes += p;
  });
  return axes / total;
}
