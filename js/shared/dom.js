// DOM helpers shared by the browser panels.

/** Create an element with attributes and (trusted, static) inner HTML. */
export function el(tag, attrs = {}, html = "") {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (html) e.innerHTML = html;
  return e;
}
