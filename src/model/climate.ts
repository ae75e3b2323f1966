// The layer's climate: how its coverage varies with latitude when Climate bands is on. One table,
// made here and read by density.glsl (uClimate), so what the tests measure is what the march uses.

/** Degrees of latitude between the table's entries, from the equator to the pole. */
export const CLIMATE_STEP = 5;

const bump = (lat: number, centre: number, width: number): number => Math.exp(-(((lat - centre) / width) ** 2));
const smoothstep = (a: number, b: number, x: number): number => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};

/**
 * Earth's cloud fraction by latitude (MODIS's zonal means) as a multiplier of the coverage, at
 * |latitude| in degrees: the convective band at the equator (the ITCZ), the clear subtropics at
 * 15–35°, the storm tracks at 45–65°, and less toward the poles.
 */
export function climateProfile(latitude: number): number {
  const lat = Math.abs(latitude);
  return 0.45 + 0.6 * bump(lat, 0, 8) + 0.6 * bump(lat, 55, 13) + 0.2 * smoothstep(30, 80, lat);
}

/** The profile every CLIMATE_STEP degrees from 0 to 90: density.glsl interpolates between them. */
export const CLIMATE_TABLE: readonly number[] = Array.from({ length: 90 / CLIMATE_STEP + 1 }, (_, i) =>
  climateProfile(i * CLIMATE_STEP),
);

/** The layer's coverage at a latitude, as the march takes it: the control's, banded by `bands` (0–1). */
export function bandedCoverage(coverage: number, bands: number, latitude: number): number {
  const x = Math.min(Math.abs(latitude), 90) / CLIMATE_STEP,
    i = Math.min(Math.floor(x), CLIMATE_TABLE.length - 2);
  const profile = CLIMATE_TABLE[i]! + (CLIMATE_TABLE[i + 1]! - CLIMATE_TABLE[i]!) * (x - i);
  return Math.min(coverage * (1 + (profile - 1) * bands), 1);
}
