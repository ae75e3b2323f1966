// The sun: one direction, set by azimuth and elevation, that the planet, the cloud and the sky share.

/**
 * The unit vector toward the sun. Azimuth is degrees about the vertical axis, from +x toward +z;
 * elevation is degrees above the horizontal plane.
 */
export function sunDirection(azimuthDeg: number, elevationDeg: number): [number, number, number] {
  const az = (azimuthDeg * Math.PI) / 180, el = (elevationDeg * Math.PI) / 180;
  return [Math.cos(el) * Math.cos(az), Math.sin(el), Math.cos(el) * Math.sin(az)];
}
