import { PNG } from 'pngjs';
import { readFileSync, writeFileSync } from 'node:fs';
const png = PNG.sync.read(readFileSync('/tmp/tex.png'));
const W = 1024, H = 512;
const out = new PNG({ width: W, height: H });
for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
  const i = 4 * (2 * y * png.width + 2 * x);
  out.data.set([png.data[i], png.data[i + 1], png.data[i + 2], 255], 4 * (y * W + x));
}
writeFileSync('/tmp/texsmall.png', PNG.sync.write(out));
