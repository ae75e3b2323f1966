// The browser every bench script opens: Debian's Chromium (or CHROMIUM_PATH), on SwiftShader,
// or with `--gpu` on the machine's GPU.
import { existsSync } from 'node:fs';

export const GPU = process.argv.includes('--gpu');
export const flags = GPU
  ? [
      '--enable-gpu',
      '--ignore-gpu-blocklist',
      '--use-angle=vulkan',
      '--enable-features=Vulkan',
      '--disable-vulkan-surface',
    ]
  : ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'];
export const executablePath =
  process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
