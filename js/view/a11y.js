// Screen-reader and keyboard aids beside the playback bar (DOM): the canvas's text
// alternative, a polite live region for the readouts and the keyboard-help dialog.
// widget.js calls them where the state changes (new data, play/pause), never per frame.

import { el } from "../shared/dom.js";
import { FINE, PAGE } from "../slider/keys.js";
import { KEYS } from "./toolbar.js";

/** Wait after the last change before announcing [ms]: a slider drag is announced once. */
export const SETTLE_MS = 900;

const KEY_NAMES = {
  " ": "Space",
  ArrowRight: "Right arrow",
  ArrowLeft: "Left arrow",
  "?": "?",
};

/** Polite live region (visually hidden) that announces a text once it has settled. */
export function createLiveRegion() {
  const node = el("div", { class: "saucer-live saucer-sr-only", role: "status", "aria-live": "polite" });
  let timer = 0;
  let last = "";
  return {
    element: node,
    /** Announce `text` after SETTLE_MS without a newer call (same text: nothing). */
    say(text) {
      if (timer) clearTimeout(timer);
      timer = setTimeout(() => {
        timer = 0;
        if (text && text !== last) {
          node.textContent = text;
          last = text;
        }
      }, SETTLE_MS);
    },
    destroy() {
      if (timer) clearTimeout(timer);
    },
  };
}

/** The keyboard-help dialog: lists KEYS (the canvas) and the slider keys. */
export function createHelpDialog() {
  const dlg = el("dialog", { class: "saucer-help", "aria-labelledby": "" });
  const id = `saucer-help-title-${Math.random().toString(36).slice(2, 9)}`;
  dlg.setAttribute("aria-labelledby", id);
  const title = el("h2", { id, class: "saucer-help-title" });
  title.textContent = "Keyboard";
  const intro = el("p");
  intro.textContent = "Tab moves between controls. With the animation focused:";
  const list = el("dl", { class: "saucer-help-keys" });
  const add = (keys, help) => {
    const dt = el("dt");
    dt.textContent = keys.join(" or ");
    const dd = el("dd");
    dd.textContent = help;
    list.append(dt, dd);
  };
  for (const k of KEYS)
    add(
      k.keys.map((x) => KEY_NAMES[x] || x),
      k.help,
    );
  const p2 = el("p");
  p2.textContent = "On a slider:";
  const list2 = el("dl", { class: "saucer-help-keys" });
  const add2 = (keys, help) => {
    const dt = el("dt");
    dt.textContent = keys;
    const dd = el("dd");
    dd.textContent = help;
    list2.append(dt, dd);
  };
  add2("Left or Right arrow", "one step");
  add2("Shift + arrow", `a fine step (1/${FINE} of a step)`);
  add2("Page Up or Page Down", `${PAGE} steps`);
  add2("Home or End", "the smallest or largest value");
  const close = el("button", { type: "button", class: "saucer-btn saucer-help-close" }, "<span>Close</span>");
  close.addEventListener("click", () => dlg.close());
  dlg.append(title, intro, list, p2, list2, close);
  let opener = null;
  dlg.addEventListener("close", () => {
    if (opener?.isConnected) opener.focus();
  });
  return {
    element: dlg,
    open(from) {
      opener = from || document.activeElement;
      if (!dlg.open) dlg.showModal();
      close.focus();
    },
  };
}
