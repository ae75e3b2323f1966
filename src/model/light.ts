// The sun: one direction, set by azimuth and elevation, that the planet, the cloud and the sky
// share; and the constants of the cloud's multiple scattering.

/**
 * The unit vector toward the sun. Azimuth is degrees about the vertical axis, from +x toward +z;
 * elevation is degrees above the horizontal plane.
 */
export function sunDirection(azimuthDeg: number, elevationDeg: number): [number, number, number] {
  const az = (azimuthDeg * Math.PI) / 180,
    el = (elevationDeg * Math.PI) / 180;
  return [Math.cos(el) * Math.cos(az), Math.sin(el), Math.cos(el) * Math.sin(az)];
}

/**
 * Wrenninge's multiple scattering (the cloud's march): octave k sees attenuation^k of the optical
 * depth toward the sun, adds contribution^k of its light, and scatters with eccentricity^k of the
 * phase's anisotropy. Energy is conserved while contribution ≤ attenuation: no octave scatters
 * more of what reaches it than the one before, so none has an albedo above 1.
 */
export const MULTI_SCATTER = { attenuation: 0.5, contribution: 0.5, eccentricity: 0.5 } as const;
