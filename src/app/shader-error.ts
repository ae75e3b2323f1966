// A shader that failed to compile, told as the page shows it: the driver's log and the line it names.

/** The compiler's complaint, with the offending line of source, for the page to show. */
export function describeShaderError(
  gl: WebGLRenderingContext,
  program: WebGLProgram,
  ...shaders: WebGLShader[]
): string {
  const parts: string[] = [];
  for (const shader of shaders) {
    if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) continue;
    const kind = gl.getShaderParameter(shader, gl.SHADER_TYPE) === gl.VERTEX_SHADER ? 'vertex' : 'fragment';
    const log = (gl.getShaderInfoLog(shader) ?? '').trim();
    const lines = (gl.getShaderSource(shader) ?? '').split('\n');
    const at = /ERROR:\s*\d+:(\d+)/.exec(log);
    const n = at ? Number(at[1]) : 0;
    parts.push(
      `${kind} shader: ${log}${n > 0 && lines[n - 1] !== undefined ? `\n  line ${n}: ${lines[n - 1]!.trim()}` : ''}`,
    );
  }
  if (parts.length === 0) parts.push(`link: ${(gl.getProgramInfoLog(program) ?? '').trim()}`);
  return `A shader failed to compile.\n${parts.join('\n')}`;
}
