// The cloud's motion: each octave drifts with time, and the layer turns with the planet's spin
// and its own flow, each octave at its own rate along latitude (src/noise/fbm.ts's layerFlow and
// octaveSpin). The march reads these uniforms; the noise view reads the offsets too.
import * as THREE from 'three';
import { layerFlow, octaveFrequency, octaveOffset, octaveSpin, type Fbm } from '../noise/fbm';
import { MAX_OCTAVES } from '../noise/glsl';

export class CloudMotion {
  readonly uniforms = {
    uOctaveOffset: { value: Array.from({ length: MAX_OCTAVES }, () => new THREE.Vector3()) },
    uOctaveSpin: { value: new Array<number>(MAX_OCTAVES).fill(0) },
    uLayerTurn: { value: 0 },
  };
  private time = 0;
  private loop = 0;
  /** The planet's spin (radians), which the layer turns with. */
  private spin = 0;
  /** Each octave's lattice cells along a radian of the layer (measure). */
  private cellsPerRadian: number[] = [];

  /** The noise's time now (noise units). */
  get now(): number {
    return this.time;
  }

  /** The noise's time (in noise units) and its loop (0: none): each octave's offset follows. */
  setTime(time: number, loop: number): void {
    if (time === this.time && loop === this.loop) return;
    this.time = time;
    this.loop = loop;
    this.uniforms.uOctaveOffset.value.forEach((o, i) => o.fromArray(octaveOffset(i, time, loop)));
    this.turnOctaves();
  }

  /** The planet's spin about its axis (radians): the layer turns with it. */
  setSpin(angle: number): void {
    if (angle === this.spin) return;
    this.spin = angle;
    this.uniforms.uLayerTurn.value = this.spin + layerFlow(this.time, this.loop);
  }

  /**
   * Each octave's cells along a radian of the layer's middle, `radius` from the centre: they
   * change with the fractal's frequencies and the shell, not with time.
   */
  measure(settings: Omit<Fbm, 'perm'>, radius: number): void {
    this.cellsPerRadian = Array.from({ length: MAX_OCTAVES }, (_, i) => radius * octaveFrequency(settings, i));
    this.turnOctaves();
  }

  /** The layer: where the planet's spin and the flow turn it, and each octave's own drift in it. */
  private turnOctaves(): void {
    this.uniforms.uLayerTurn.value = this.spin + layerFlow(this.time, this.loop);
    const angles = this.uniforms.uOctaveSpin.value;
    for (let i = 0; i < angles.length; i++) angles[i] = octaveSpin(i, this.time, this.loop, this.cellsPerRadian[i]!);
  }
}
