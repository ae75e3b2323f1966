// GLSL without its comments: for exports (src/exports/glsl.ts), and for the build, which ships the
// shaders without them (vite.config.ts). Pure text, so the build's config can import it.

/** The text without its comments; a line that held only a comment goes, and runs of blank lines close up. */
export function stripComments(text: string): string {
  return text
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .split('\n')
    .flatMap((line) => {
      const i = line.indexOf('//');
      if (i < 0) return [line];
      const code = line.slice(0, i).trimEnd();
      return code.trim() ? [code] : [];
    })
    .join('\n')
    .replace(/\n{3,}/g, '\n\n');
}
