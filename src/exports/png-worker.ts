// Encodes an image export off the main thread (src/exports/image.ts): the values mapped from their
// range to 0–255 or 0–65535, greyscale, the range written as a text chunk. NaN (no point there:
// beyond the unrolled sphere's poles) is 0.
import { encode } from 'fast-png';

export interface EncodeRequest {
  values: Float32Array;
  size: number;
  bits: 8 | 16;
  text: Record<string, string>;
}

export interface EncodeResult {
  png?: Uint8Array;
  min?: number;
  max?: number;
  error?: string;
}

self.onmessage = (e: MessageEvent<EncodeRequest>) => {
  try {
    const { values, size, bits, text } = e.data;
    let min = Infinity,
      max = -Infinity;
    for (const v of values) {
      if (v < min) min = v;
      if (v > max) max = v;
    }
    const top = bits === 16 ? 65535 : 255;
    const scale = max > min ? top / (max - min) : 0;
    const data = bits === 16 ? new Uint16Array(values.length) : new Uint8Array(values.length);
    // Row 0 of the values is the slice's lowest y; a PNG's first row is its top.
    for (let j = 0; j < size; j++) {
      const row = (size - 1 - j) * size;
      for (let i = 0; i < size; i++) {
        const v = values[row + i]!;
        data[j * size + i] = Number.isNaN(v) ? 0 : Math.round((v - min) * scale);
      }
    }
    const png = encode({
      width: size,
      height: size,
      data,
      depth: bits,
      channels: 1,
      text: { ...text, 'noise-lab:range': `${min} ${max}` },
    });
    (self as unknown as Worker).postMessage({ png, min, max } satisfies EncodeResult, [png.buffer]);
  } catch (err) {
    self.postMessage({ error: err instanceof Error ? err.message : String(err) } satisfies EncodeResult);
  }
};
