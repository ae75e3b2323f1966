// The frame-rate meter (view.stats): three's Stats, fetched the first time it is turned on.
import type Stats from 'three/addons/libs/stats.module.js';

export class StatsMeter {
  private stats: Stats | null = null;

  /** `wanted()` says whether it is still asked for once its module arrives. */
  constructor(private readonly wanted: () => boolean) {}

  show(on: boolean): void {
    if (on && !this.stats) {
      void import('three/addons/libs/stats.module.js').then(
        ({ default: Meter }) => {
          if (!this.wanted() || this.stats) return;
          this.stats = new Meter();
          this.stats.dom.id = 'stats';
          document.body.append(this.stats.dom);
        },
        (err: unknown) => console.warn(`[noise-lab] the frame-rate meter could not load: ${String(err)}`),
      );
    } else if (!on && this.stats) {
      this.stats.dom.remove();
      this.stats = null;
    }
  }

  /** A frame was drawn. */
  update(): void {
    this.stats?.update();
  }
}
