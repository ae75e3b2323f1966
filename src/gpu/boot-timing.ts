// The first frame's parts as User Timing measures (`noise-lab:NAME`), which the bench reads
// (scripts/bench/load.mjs) and DevTools' Performance panel shows.

/** Run fn and record how long it took as the measure `noise-lab:name`. */
export function timed<T>(name: string, fn: () => T): T {
  const start = performance.now();
  try {
    return fn();
  } finally {
    performance.measure(`noise-lab:${name}`, { start });
  }
}

/** Run fn, timed as `name` when `on` (the first frame), else untimed. */
export const timedIf = <T>(on: boolean, name: string, fn: () => T): T => (on ? timed(name, fn) : fn());
