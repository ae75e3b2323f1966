// Screen-size decisions shared by the panel and the analysis overlay.

/** Below this width (CSS px) the panels start closed, so the scene is what a visitor sees first. */
export const NARROW_SCREEN_PX = 640;

export function narrowScreen(): boolean {
  return window.innerWidth < NARROW_SCREEN_PX;
}

/** A phone held sideways: too short for the panel beside the overlays, and a finger to drag a sheet. */
export const SIDE_SHEET_QUERY = '(max-height: 479px) and (orientation: landscape) and (pointer: coarse)';

/**
 * Where the panel and the analysis view are one sheet (src/panel/sheet.ts, loaded only here): at
 * the bottom of a narrow screen tall enough for half a screen of controls, a phone held upright;
 * at the right of a phone held sideways.
 */
export const SHEET_QUERY = `(max-width: ${NARROW_SCREEN_PX - 1}px) and (min-height: 480px), ${SIDE_SHEET_QUERY}`;
