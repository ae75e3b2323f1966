// On a phone the panel and the analysis view are one sheet: at the bottom of the screen held
// upright, at its right held sideways. Closed (its handle), half or full; the scene is framed in
// what it leaves (src/app/camera.ts).

import { SHEET_QUERY, SIDE_SHEET_QUERY } from './layout';

export type SheetState = 'closed' | 'half' | 'full';
/** A tap on the handle goes one state on. */
const NEXT: Record<SheetState, SheetState> = { closed: 'half', half: 'full', full: 'closed' };
/** The handle: a finger's target (40 px) and a little. */
const HANDLE_PX = 44;
/** A drag shorter than this is a tap. */
const SLOP_PX = 6;

/** The sheet's size across the screen in a state, for a window `h` tall (or wide, at the side): full leaves a strip of the scene showing, so it reads as a sheet. */
function heightOf(state: SheetState, h: number): number {
  return state === 'closed' ? HANDLE_PX : state === 'half' ? Math.round(h / 2) : h - 8;
}

export class Sheet {
  readonly element = document.createElement('section');
  private readonly handle = document.createElement('button');
  private readonly body = document.createElement('div');
  private readonly media = matchMedia(SHEET_QUERY);
  private readonly sideways = matchMedia(SIDE_SHEET_QUERY);
  private state: SheetState = 'closed';
  private dragged = false;

  /**
   * `parts` go into the sheet, in order, while the screen is a phone's, and back to the page
   * when it is not. `onLayout` runs after each later move (a turn of the phone, a resize), so the
   * framing can avoid the right boxes.
   */
  constructor(
    private readonly parts: readonly HTMLElement[],
    private readonly onLayout: () => void,
  ) {
    this.element.id = 'sheet';
    this.element.setAttribute('aria-label', 'Noise Lab controls');
    this.handle.className = 'sheet-handle';
    this.handle.type = 'button';
    this.handle.title = 'Tap: half, full, closed. Or drag.';
    this.handle.innerHTML = '<span class="grip"></span>Noise Lab';
    this.body.className = 'sheet-body';
    this.body.id = 'sheet-body';
    this.handle.setAttribute('aria-controls', this.body.id);
    this.element.append(this.handle, this.body);
    this.handle.addEventListener('click', () => {
      if (!this.dragged) this.set(NEXT[this.state]);
    });
    this.handle.addEventListener('pointerdown', (e) => this.drag(e));
    for (const m of [this.media, this.sideways]) {
      m.addEventListener('change', () => {
        this.place();
        if (this.active) this.set(this.state);
        this.onLayout();
      });
    }
    addEventListener('resize', () => this.active && this.set(this.state));
    this.place();
  }

  /** Whether the sheet is the layout now. */
  get active(): boolean {
    return this.element.isConnected;
  }

  get current(): SheetState {
    return this.state;
  }

  set(state: SheetState): void {
    this.state = state;
    this.element.dataset.state = state;
    this.handle.setAttribute('aria-expanded', String(state !== 'closed'));
    this.setSize(heightOf(state, this.across()));
  }

  /** The window's size along the sheet's way of opening: its height, or its width at the side. */
  private across(): number {
    return this.sideways.matches ? innerWidth : innerHeight;
  }

  private setSize(px: number): void {
    const side = this.sideways.matches;
    this.element.classList.toggle('side', side);
    this.element.style.height = side ? '' : `${px}px`;
    this.element.style.width = side ? `${px}px` : '';
    // The editors dock above the sheet, or beside it (src/style.css).
    document.documentElement.style.setProperty('--sheet-h', side ? '0px' : `${px}px`);
    document.documentElement.style.setProperty('--sheet-w', side ? `${px}px` : '0px');
  }

  /** Into the sheet on a phone's screen, back onto the page elsewhere. */
  private place(): void {
    if (this.media.matches === this.active) return;
    if (this.media.matches) {
      this.body.append(...this.parts);
      document.body.append(this.element);
      this.set(this.state);
    } else {
      document.body.append(...this.parts);
      this.element.remove();
      document.documentElement.style.removeProperty('--sheet-h');
      document.documentElement.style.removeProperty('--sheet-w');
    }
  }

  /** The handle follows the finger; let go, the sheet settles at the nearest state. */
  private drag(down: PointerEvent): void {
    this.dragged = false;
    const side = this.sideways.matches;
    const size = (): number =>
      side ? this.element.getBoundingClientRect().width : this.element.getBoundingClientRect().height;
    const start = size();
    let moved = false;
    this.handle.setPointerCapture(down.pointerId);
    const move = (e: PointerEvent): void => {
      // Towards the middle of the screen opens it: up from the bottom, left from the right.
      const d = side ? down.clientX - e.clientX : down.clientY - e.clientY;
      if (!moved && Math.abs(d) < SLOP_PX) return;
      moved = true;
      this.element.classList.add('dragging');
      this.setSize(Math.min(heightOf('full', this.across()), Math.max(HANDLE_PX, start + d)));
    };
    const up = (): void => {
      this.handle.removeEventListener('pointermove', move);
      this.handle.removeEventListener('pointerup', up);
      this.handle.removeEventListener('pointercancel', up);
      this.element.classList.remove('dragging');
      if (!moved) return;
      this.dragged = true;
      const h = size(),
        across = this.across();
      const states: SheetState[] = ['closed', 'half', 'full'];
      this.set(
        states.reduce((a, b) => (Math.abs(heightOf(b, across) - h) < Math.abs(heightOf(a, across) - h) ? b : a)),
      );
    };
    this.handle.addEventListener('pointermove', move);
    this.handle.addEventListener('pointerup', up);
    this.handle.addEventListener('pointercancel', up);
  }
}
