// Where the analysis samples its slice, apart from the spectrum's code (and its FFT), which only the worker needs.

/** The x, y, z of sampleSlice's points, in its order (the custom basis is sampled on the GPU there). */
export function slicePoints(
  n: number,
  extent: number,
  origin: readonly [number, number, number] = [0, 0, 0],
): Float64Array {
  const out = new Float64Array(3 * n * n);
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++)
      out.set([origin[0] + (i / n - 0.5) * extent, origin[1] + (j / n - 0.5) * extent, origin[2]], 3 * (j * n + i));
  return out;
}
