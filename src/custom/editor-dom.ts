// What the page must know of a code editor before the editor's own chunk (CodeMirror) has loaded.

/** The class of every editor's host element. */
export const EDITOR_CLASS = 'noise-editor';

/** Whether a (keyboard) event came from inside a code editor, or from any editable text, so page shortcuts leave it alone. */
export function isEditorEvent(e: Event): boolean {
  const path = e.composedPath();
  const first = path[0];
  if (first instanceof HTMLElement && first.isContentEditable) return true;
  return path.some((node) => node instanceof Element && node.classList.contains(EDITOR_CLASS));
}
