import { defineConfig } from 'vitest/config';

export default defineConfig({
  // Relative asset URLs, so the build works from any sub-path (GitHub project pages).
  base: './',
  build: { target: 'es2022', chunkSizeWarningLimit: 1024 },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
