// The analysis panel's frame, made at boot so the scene is framed clear of it from the first frame;
// what fills it (./panel.ts, the spectrum's worker) loads after that frame.
import { narrowScreen } from '../panel/layout';

/** The spectrum's canvas, and the histogram's height below it, in pixels. */
export const SPECTRUM_SIZE = [240, 130] as const;
export const HISTOGRAM_HEIGHT = 48;

/** The panel, closed on a narrow screen, with its canvases at their sizes. */
export function analysisShell(parent: HTMLElement): HTMLDetailsElement {
  const [w, h] = SPECTRUM_SIZE;
  const element = document.createElement('details');
  element.id = 'analysis';
  element.open = !narrowScreen();
  element.innerHTML = `<summary>Planet noise: spectrum and histogram</summary>
      <canvas class="spectrum" width="${w}" height="${h}" aria-label="Radially averaged power spectrum, log–log"></canvas>
      <p class="slope"></p>
      <canvas class="histogram" width="${w}" height="${HISTOGRAM_HEIGHT}" aria-label="Histogram of the noise values"></canvas>
      <p class="stats"></p>`;
  parent.append(element);
  return element;
}
