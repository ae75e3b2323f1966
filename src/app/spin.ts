// The planet's spin about its axis: on or off from where it is, its rate set by the loop.
import { spinRate } from '../model/clock';

export class PlanetSpin {
  /** The angle at `since` (scene seconds), and the rate (radians a second) from then. */
  private base = 0;
  private since = 0;
  private rate: number;

  constructor(loop: number) {
    this.rate = spinRate(loop);
  }

  /** The angle at scene time `time`, turning or not. */
  angle(time: number, turning: boolean): number {
    return turning ? this.base + (time - this.since) * this.rate : this.base;
  }

  /** The spin starts or stops at `time`: the planet stays where it is. */
  toggle(time: number, on: boolean): void {
    this.base = this.angle(time, !on);
    this.since = time;
  }

  /** A new loop changes the rate: the spin goes on from where the planet is. */
  setLoop(time: number, turning: boolean, loop: number): void {
    this.base = this.angle(time, turning);
    this.since = time;
    this.rate = spinRate(loop);
  }
}
