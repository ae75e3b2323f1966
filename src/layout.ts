// Screen-size decisions shared by the panel and the analysis overlay.

/** Below this width (CSS px) the panels start closed, so the scene is what a visitor sees first. */
export const NARROW_SCREEN_PX = 640;

export function narrowScreen(): boolean {
  return window.innerWidth < NARROW_SCREEN_PX;
}
