// Builds the noise package (packages/noise) from the app's sources: its version from the
// project's, its ES modules with Vite, its declarations with tsc. It is the package's `prepack`,
// so `npm pack` and `npm publish` in packages/noise build first (the root's node_modules, from
// `npm ci` there, must exist); `npm run package` at the root runs it alone. Its paths come from
// this file's own place, so it runs from any directory. The package test
// (tests/e2e/package.spec.ts) packs from nothing built and installs the tarball as a user would.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const dir = `${root}packages/noise/`;
const project = JSON.parse(readFileSync(`${root}package.json`, 'utf8'));
const manifest = JSON.parse(readFileSync(`${dir}package.json`, 'utf8'));
if (manifest.version !== project.version) {
  manifest.version = project.version;
  writeFileSync(`${dir}package.json`, `${JSON.stringify(manifest, null, 2)}\n`);
  // On stderr: `npm pack --json` prints its report on stdout, which this script shares.
  console.error(`packages/noise: version ${project.version}, the project's`);
}
await build({ configFile: `${dir}vite.config.ts`, logLevel: 'warn' });
execFileSync(process.execPath, [`${root}node_modules/typescript/bin/tsc`, '-p', `${dir}tsconfig.json`], {
  stdio: 'inherit',
});

// The declarations as Node's ESM resolution reads them (a user's `moduleResolution: nodenext`):
// relative specifiers with their extension, which the app's bundler resolution leaves out.
for (const entry of readdirSync(`${dir}dist/types`, { recursive: true })) {
  const file = join(`${dir}dist/types`, String(entry));
  if (!file.endsWith('.d.ts')) continue;
  const text = readFileSync(file, 'utf8').replace(
    /(from\s+|import\()(['"])(\.{1,2}\/[^'"]+?)\2/g,
    (m, lead, q, spec) => {
      if (/\.(js|json)$/.test(spec)) return m;
      const at = join(dirname(file), spec);
      const to = existsSync(`${at}.d.ts`)
        ? `${spec}.js`
        : existsSync(join(at, 'index.d.ts'))
          ? `${spec}/index.js`
          : null;
      return to ? `${lead}${q}${to}${q}` : m;
    },
  );
  writeFileSync(file, text);
}
