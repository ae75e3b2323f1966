// The analysis's small plots on a 2D canvas, shared by the Spectrum view (./panel.ts) and the
// report card's pictures (./report-pictures.ts).

export const COLOURS = {
  curve: '#9fc2ff',
  theory: '#ffcc66',
  fitted: '#ff7a7a',
  band: 'rgba(120, 160, 255, 0.12)',
  label: 'rgba(223, 230, 243, 0.6)',
  wall: 'rgba(255, 255, 255, 0.45)',
};

export interface SpectrumLines {
  /** Radial frequencies and the mean power at each, the octaves' band in the same units. */
  k: ArrayLike<number>;
  power: ArrayLike<number>;
  band: readonly [number, number];
  slope: number;
  theory: number | null;
}

/**
 * The radial power spectrum, log–log, with the octaves' band shaded and the fitted and the
 * theory's slopes through the curve's mean over the band. Returns its x mapping (log10 k to px).
 */
export function plotSpectrum(
  ctx: CanvasRenderingContext2D,
  w: number,
  h: number,
  a: SpectrumLines,
  labels = true,
): (logK: number) => number {
  ctx.clearRect(0, 0, w, h);
  const lx = Array.from(a.k, Math.log10);
  const ly = Array.from(a.power, (p) => Math.log10(Math.max(p, 1e-30)));
  const xMin = lx[0]!,
    xMax = lx[lx.length - 1]!;
  const finite = ly.filter(Number.isFinite);
  const yMax = Math.max(...finite),
    yMin = Math.max(Math.min(...finite), yMax - 12);
  const pad = labels ? 6 : 3;
  const X = (x: number): number => pad + ((x - xMin) / (xMax - xMin || 1)) * (w - 2 * pad);
  const Y = (y: number): number => pad + ((yMax - y) / (yMax - yMin || 1)) * (h - 2 * pad);

  const [b0, b1] = a.band.map(Math.log10) as [number, number];
  ctx.fillStyle = COLOURS.band;
  ctx.fillRect(X(b0), 0, X(b1) - X(b0), h);
  ctx.strokeStyle = COLOURS.curve;
  ctx.lineWidth = 1.25;
  polyline(ctx, lx.map(X), ly.map(Y));

  const inBand = lx.map((x, i) => [x, ly[i]!] as const).filter(([x]) => x >= b0 && x <= b1);
  const cx = inBand.reduce((s, [x]) => s + x, 0) / Math.max(1, inBand.length);
  const cy = inBand.reduce((s, [, y]) => s + y, 0) / Math.max(1, inBand.length);
  const line = (slope: number, colour: string, dash: number[]): void => {
    ctx.strokeStyle = colour;
    ctx.setLineDash(dash);
    polyline(ctx, [X(b0), X(b1)], [Y(cy + slope * (b0 - cx)), Y(cy + slope * (b1 - cx))]);
    ctx.setLineDash([]);
  };
  if (labels) {
    ctx.fillStyle = COLOURS.label;
    ctx.fillText('log power', 8, 14);
    ctx.fillText('log frequency →', w - 88, h - 6);
  }
  if (a.theory !== null) line(a.theory, COLOURS.theory, [4, 3]);
  if (Number.isFinite(a.slope)) line(a.slope, COLOURS.fitted, []);
  return X;
}

/** A line through the points (xs[i], ys[i]), in px. */
export function polyline(ctx: CanvasRenderingContext2D, xs: readonly number[], ys: readonly number[]): void {
  ctx.beginPath();
  xs.forEach((x, i) => (i ? ctx.lineTo(x, ys[i]!) : ctx.moveTo(x, ys[i]!)));
  ctx.stroke();
}

/** Bars for `counts` across [x, x + w], the tallest `h` high, standing on y. */
export function bars(
  ctx: CanvasRenderingContext2D,
  counts: readonly number[],
  x: number,
  y: number,
  w: number,
  h: number,
  peak = Math.max(...counts),
): void {
  const bw = w / counts.length;
  counts.forEach((c, i) => {
    const bh = (c / (peak || 1)) * h;
    ctx.fillRect(x + i * bw + 0.5, y - bh, Math.max(1, bw - 1), bh);
  });
}
