// Binary buffers from the kernel (pure, no DOM).

export const LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

/**
 * View a little-endian float64 buffer as a Float64Array (copying only when the platform
 * is big-endian or the data is not 8-byte aligned).
 *
 * @param {ArrayBuffer | ArrayBufferView | number[] | null | undefined} value
 *   What ipywidgets hands out for a `traitlets.Bytes` trait (a DataView), any typed array,
 *   an ArrayBuffer or a plain array; anything else gives an empty array.
 * @returns {Float64Array}
 */
export function asFloat64(value) {
  if (value == null) return new Float64Array(0);
  let buffer;
  let offset = 0;
  let length;
  if (value instanceof ArrayBuffer) {
    buffer = value;
    length = value.byteLength;
  } else if (ArrayBuffer.isView(value)) {
    // DataView (what ipywidgets hands out for binary buffers) or any typed array
    buffer = value.buffer;
    offset = value.byteOffset;
    length = value.byteLength;
  } else if (Array.isArray(value)) {
    return Float64Array.from(value);
  } else {
    return new Float64Array(0);
  }
  const count = Math.floor(length / 8);
  if (LITTLE_ENDIAN && offset % 8 === 0) return new Float64Array(buffer, offset, count);
  const dv = new DataView(buffer, offset, length);
  const out = new Float64Array(count);
  for (let i = 0; i < count; i++) out[i] = dv.getFloat64(8 * i, true);
  return out;
}
