// Builds the noise package (packages/noise) from the app's sources: its version from the
// project's, its ES modules with Vite, its declarations with tsc. `npm run package`; the package
// test (tests/e2e/package.spec.ts) runs it, packs the result and installs it as a user would.
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const dir = `${root}packages/noise/`;
const project = JSON.parse(readFileSync(`${root}package.json`, 'utf8'));
const manifest = JSON.parse(readFileSync(`${dir}package.json`, 'utf8'));
if (manifest.version !== project.version) {
  manifest.version = project.version;
  writeFileSync(`${dir}package.json`, `${JSON.stringify(manifest, null, 2)}\n`);
  console.log(`packages/noise: version ${project.version}, the project's`);
}
await build({ configFile: `${dir}vite.config.ts`, logLevel: 'warn' });
execFileSync(process.execPath, [`${root}node_modules/typescript/bin/tsc`, '-p', `${dir}tsconfig.json`], { stdio: 'inherit' });
