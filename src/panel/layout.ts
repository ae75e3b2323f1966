// Screen-size decisions shared by the panel and the analysis overlay.

/** Below this width (CSS px) the panels start closed, so the scene is what a visitor sees first. */
export const NARROW_SCREEN_PX = 640;

export function narrowScreen(): boolean {
  return window.innerWidth < NARROW_SCREEN_PX;
}

/**
 * Where the panel and the analysis view are one sheet at the bottom (src/panel/sheet.ts, loaded only
 * here): a narrow screen tall enough for half a screen of controls, a phone held upright.
 */
export const SHEET_QUERY = `(max-width: ${NARROW_SCREEN_PX - 1}px) and (min-height: 480px)`;
