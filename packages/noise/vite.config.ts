// The package's build (npm run package): the twins, the GLSL and the three.js helper as ES
// modules, from the app's own sources. Its declarations come from tsconfig.json beside this.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { shadersWithoutComments } from '../../vite.config.ts';

const here = (p: string): string => fileURLToPath(new URL(p, import.meta.url));

export default defineConfig({
  root: here('.'),
  // The GLSL ships without the app's comments (they are about its renderer), as the app's build does.
  plugins: [shadersWithoutComments()],
  build: {
    outDir: here('dist'),
    emptyOutDir: true,
    minify: false,
    lib: {
      entry: {
        index: here('src/index.ts'),
        glsl: here('src/glsl.ts'),
        wgsl: here('src/wgsl.ts'),
        three: here('src/three.ts'),
        tsl: here('src/tsl.ts'),
      },
      formats: ['es'],
    },
    rollupOptions: { external: [/^three(\/|$)/], output: { chunkFileNames: 'shared/[name]-[hash].js' } },
  },
});
