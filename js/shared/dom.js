// DOM helpers shared by the browser panels.

/** Create an element with attributes and (trusted, static) inner HTML. */
export function el(tag, attrs = {}, html = "") {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (html) e.innerHTML = html;
  return e;
}

const canvasSizes = new WeakMap();

/**
 * Give `canvas` w x h CSS pixels and a backing store of (w x h) * dpr device pixels, if it
 * has not that size already. Returns true when it was resized: a new size clears the canvas
 * and reallocates its memory, so the caller redraws (and may re-fit what depends on the size).
 */
export function fitCanvas(canvas, w, h, dpr) {
  const size = canvasSizes.get(canvas);
  if (size && size.w === w && size.h === h && size.dpr === dpr) return false;
  canvasSizes.set(canvas, { w, h, dpr });
  canvas.style.width = `${w}px`;
  canvas.style.height = `${h}px`;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  return true;
}
