// Shader includes, expanded as three does as it compiles (its resolver is private): for the custom
// basis's probe (src/gpu/user-code.ts) and for exports (src/noise/glsl.ts). Pure text, free of three.

/**
 * `source` with each `#include <name>` line replaced by `chunk(name)`, itself expanded. `chunk`
 * may give '' to leave one out. An unknown chunk, or includes nested over 16 deep, throws.
 */
export function expandIncludes(source: string, chunk: (name: string) => string | undefined, depth = 0): string {
  if (depth > 16) throw new Error('shader includes nest too deep');
  return source.replace(/^[ \t]*#include +<([\w.]+)>[^\n]*$/gm, (_, name: string) => {
    const text = chunk(name);
    if (text === undefined) throw new Error(`unknown shader chunk <${name}>`);
    return expandIncludes(text, chunk, depth + 1);
  });
}
