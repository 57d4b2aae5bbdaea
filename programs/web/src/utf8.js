// Spans in the model are UTF-8 byte offsets; JavaScript strings index UTF-16 code units.
// These helpers convert between the two for one text, caching the table per string.

const encoder = new TextEncoder();

export function byteLength(text) {
  // Fast path: ASCII text has one byte per code unit.
  let ascii = true;
  for (let i = 0; i < text.length; i++) {
    if (text.charCodeAt(i) > 0x7f) { ascii = false; break; }
  }
  return ascii ? text.length : encoder.encode(text).length;
}

function utf8LengthOfCodeUnit(text, i) {
  const c = text.charCodeAt(i);
  if (c < 0x80) return 1;
  if (c < 0x800) return 2;
  if (c >= 0xd800 && c <= 0xdbff && i + 1 < text.length) {
    const d = text.charCodeAt(i + 1);
    if (d >= 0xdc00 && d <= 0xdfff) return 4; // counted once for the pair, on the high half
  }
  if (c >= 0xdc00 && c <= 0xdfff && i > 0) {
    const h = text.charCodeAt(i - 1);
    if (h >= 0xd800 && h <= 0xdbff) return 0; // low half of a pair: already counted
  }
  return 3;
}

// A converter for one text. For ASCII text both directions are the identity.
export class OffsetMap {
  constructor(text) {
    this.text = text;
    this.ascii = true;
    for (let i = 0; i < text.length; i++) {
      if (text.charCodeAt(i) > 0x7f) { this.ascii = false; break; }
    }
    if (!this.ascii) {
      // byteAt[i] = byte offset of code unit i; byteAt[length] = total bytes.
      const byteAt = new Uint32Array(text.length + 1);
      let b = 0;
      for (let i = 0; i < text.length; i++) {
        byteAt[i] = b;
        b += utf8LengthOfCodeUnit(text, i);
      }
      byteAt[text.length] = b;
      this.byteAt = byteAt;
      this.totalBytes = b;
    } else {
      this.totalBytes = text.length;
    }
  }

  toByte(index) {
    if (index <= 0) return 0;
    if (index >= this.text.length) return this.totalBytes;
    return this.ascii ? index : this.byteAt[index];
  }

  // A byte offset inside a multi-byte character maps to the start of that character.
  toIndex(byte) {
    if (byte <= 0) return 0;
    if (byte >= this.totalBytes) return this.text.length;
    if (this.ascii) return byte;
    let lo = 0, hi = this.text.length;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.byteAt[mid] <= byte) lo = mid; else hi = mid - 1;
    }
    // A low surrogate shares its byte offset with the next character, so the search
    // above (largest index at or before `byte`) never stops on one.
    return lo;
  }
}

let cached = null;
export function offsetMap(text) {
  if (cached && cached.text === text) return cached;
  cached = new OffsetMap(text);
  return cached;
}

export function spanToRange(text, span) {
  const map = offsetMap(text);
  return { from: map.toIndex(span[0]), to: map.toIndex(span[1]) };
}
