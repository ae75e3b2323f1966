import { NodeIO } from '@gltf-transform/core';
import { PNG } from 'pngjs';
import { writeFileSync } from 'node:fs';
const doc = await new NodeIO().read('test-results/tmp.glb');
const tex = doc.getRoot().listTextures()[0];
const png = PNG.sync.read(Buffer.from(tex.getImage()));
console.log(png.width, png.height);
writeFileSync('/tmp/tex.png', PNG.sync.write(png));
const [x0, y0, W, H, S] = [Number(process.argv[2]), Number(process.argv[3]), 100, 60, 6];
const out = new PNG({ width: W * S, height: H * S });
for (let y = 0; y < H * S; y++) for (let x = 0; x < W * S; x++) {
  const i = 4 * ((y0 + Math.floor(y / S)) * png.width + x0 + Math.floor(x / S));
  out.data.set([png.data[i], png.data[i + 1], png.data[i + 2], 255], 4 * (y * W * S + x));
}
writeFileSync('/tmp/texcrop.png', PNG.sync.write(out));
