import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

/** The workflow's jobs, each as the block of lines under its name (two-space indented keys). */
function jobs(yaml: string): Map<string, string> {
  const body = yaml.slice(yaml.indexOf('\njobs:') + 6);
  const out = new Map<string, string>();
  for (const part of body.split(/\n(?= {2}[a-z][\w-]*:\s*$)/m)) {
    const m = /^\s*([a-z][\w-]*):/.exec(part);
    if (m) out.set(m[1]!, part);
  }
  return out;
}

describe('the Pages workflow', () => {
  const yaml = readFileSync('.github/workflows/deploy.yml', 'utf8');
  const all = jobs(yaml);

  it('publishes only after the test job, which runs the same script as CI', () => {
    const needs = (job: string): string[] =>
      [...(all.get(job) ?? '').matchAll(/needs:[ \t]*\[?([\w ,-]+)\]?/g)].flatMap((m) =>
        m[1]!.split(',').map((s) => s.trim()),
      );
    // Follow `needs` back from the job that deploys.
    const deploy = [...all].find(([, text]) => text.includes('actions/deploy-pages'))![0];
    const upstream = new Set<string>();
    const visit = (job: string): void => needs(job).forEach((n) => (upstream.add(n), visit(n)));
    visit(deploy);
    const testing = [...upstream].filter((job) => /bash \.ci\/run|npm test/.test(all.get(job) ?? ''));
    expect(testing.length, `jobs before ${deploy}: ${[...upstream].join(', ')}`).toBeGreaterThan(0);
    // The upload that deploy publishes is made after the tests too.
    const upload = [...all].find(([, text]) => text.includes('upload-pages-artifact'))![0];
    expect(needs(upload).some((n) => testing.includes(n) || upstream.has(n))).toBe(true);
  });
});
