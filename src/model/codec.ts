// A custom basis's code in a link: deflated, then URL-safe base64 (RFC 4648 §5, no padding).
import { deflateSync, inflateSync } from 'fflate';

const utf8 = (text: string): Uint8Array => new TextEncoder().encode(text);

/** The longest code a link or a setter takes, in UTF-8 bytes. */
export const MAX_CODE_BYTES = 16 * 1024;

export type Decoded = { ok: true; code: string } | { ok: false; why: string };

export function codeBytes(code: string): number {
  return utf8(code).length;
}

export function encodeCode(code: string): string {
  const bytes = deflateSync(utf8(code), { level: 9 });
  let binary = '';
  for (const b of bytes) binary += String.fromCharCode(b);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** The code a link's parameter holds; a clear reason where it does not decode or is too long. */
export function decodeCode(text: string): Decoded {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) return { ok: false, why: 'is not URL-safe base64' };
  // Deflate shrinks code about 3 times; a parameter far past the limit is refused before it is read.
  if (text.length > MAX_CODE_BYTES * 2)
    return {
      ok: false,
      why: `is ${text.length} characters long, more than a ${MAX_CODE_BYTES / 1024} KB code could take`,
    };
  let bytes: Uint8Array;
  try {
    const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
    bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
  } catch {
    return { ok: false, why: 'is not URL-safe base64' };
  }
  let code: Uint8Array;
  try {
    // One byte over the limit is enough to know it is too long: inflate stops where `out` ends.
    code = inflateSync(bytes, { out: new Uint8Array(MAX_CODE_BYTES + 1) });
  } catch (err) {
    return { ok: false, why: `does not inflate (${err instanceof Error ? err.message : String(err)})` };
  }
  if (code.length > MAX_CODE_BYTES)
    return { ok: false, why: `holds more than the ${MAX_CODE_BYTES / 1024} KB a code may have` };
  try {
    return { ok: true, code: new TextDecoder('utf-8', { fatal: true }).decode(code) };
  } catch {
    return { ok: false, why: 'is not UTF-8 text' };
  }
}
