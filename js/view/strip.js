// The compact readout strip over the picture (the app shows it on narrow screens): a few
// readouts in one line, sent by the kernel with the trajectory (trait `strip`, a list of
// [label, value] pairs), so that a change costs no extra message. Text only: the strings
// are set as text, never as HTML.

import { el } from "../shared/dom.js";

/** A strip element and its update function. */
export function createStrip() {
  const element = el("div", { class: "saucer-readout-strip" });
  const update = (pairs) => {
    const items = [];
    for (const p of Array.isArray(pairs) ? pairs : []) {
      if (!Array.isArray(p) || p.length !== 2) continue;
      const item = el("span");
      const value = el("b");
      value.textContent = String(p[1]);
      item.append(`${String(p[0])} `, value);
      items.push(item);
    }
    element.replaceChildren(...items.flatMap((x, i) => (i ? [" · ", x] : [x])));
  };
  return { element, update };
}
