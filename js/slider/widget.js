// saucer_edu.dashboards.slider -- an accessible slider for one parameter (anywidget entry).
//
// A WAI-ARIA slider (role="slider", named by the parameter's label, value spoken with its
// unit): arrows step, Shift + arrows fine steps, PageUp/PageDown ten steps, Home/End the
// ends; mouse, pen and touch drag the thumb (pointer events). Only `value` is sent to the
// kernel, at most one message per animation frame while dragging or holding a key; the
// kernel checks it (dashboards/guard.py).

import { keyValue, snap, valueAt, valueText } from "./keys.js";

function render({ model, el: host }) {
  const root = document.createElement("div");
  root.className = "saucer-slider";
  const track = document.createElement("div");
  track.className = "saucer-slider-track";
  const fill = document.createElement("div");
  fill.className = "saucer-slider-fill";
  const thumb = document.createElement("div");
  thumb.className = "saucer-slider-thumb slider-handle";
  thumb.tabIndex = 0;
  thumb.setAttribute("role", "slider");
  thumb.setAttribute("aria-orientation", "horizontal");
  track.append(fill, thumb);
  root.append(track);
  host.append(root);

  let value = Number(model.get("value"));
  let pending = null; // value waiting to be sent
  let raf = 0;

  const range = () => ({
    min: Number(model.get("min")),
    max: Number(model.get("max")),
    step: Number(model.get("step")) || 0,
  });

  function show() {
    const { min, max } = range();
    const f = max > min ? (Math.min(max, Math.max(min, value)) - min) / (max - min) : 0;
    thumb.style.left = `${(100 * f).toFixed(3)}%`;
    fill.style.width = `${(100 * f).toFixed(3)}%`;
    thumb.setAttribute("aria-valuemin", String(min));
    thumb.setAttribute("aria-valuemax", String(max));
    thumb.setAttribute("aria-valuenow", String(value));
    thumb.setAttribute("aria-valuetext", valueText(value, model.get("decimals"), model.get("unit")));
    thumb.setAttribute("aria-label", model.get("label") || "value");
    const tip = model.get("tooltip");
    if (tip) thumb.title = tip;
  }

  function send() {
    raf = 0;
    if (pending === null) return;
    model.set("value", pending);
    model.save_changes();
    pending = null;
  }

  function setValue(v) {
    const { min, max, step } = range();
    const x = snap(v, min, max, step);
    if (x === value) return;
    value = x;
    show();
    pending = x;
    if (!raf) raf = requestAnimationFrame(send);
  }

  thumb.addEventListener("keydown", (ev) => {
    const { min, max, step } = range();
    const v = keyValue(ev.key, ev.shiftKey, value, min, max, step);
    if (v === null) return;
    ev.preventDefault();
    setValue(v);
  });

  let dragging = null;
  function fromPointer(ev) {
    const r = track.getBoundingClientRect();
    const { min, max, step } = range();
    setValue(valueAt(ev.clientX, r.left, r.width, min, max, step));
  }
  root.addEventListener("pointerdown", (ev) => {
    if (ev.button !== undefined && ev.button > 0) return;
    dragging = ev.pointerId;
    try {
      root.setPointerCapture(ev.pointerId);
    } catch (_e) {
      /* synthetic pointers cannot be captured */
    }
    thumb.focus();
    fromPointer(ev);
    ev.preventDefault();
  });
  root.addEventListener("pointermove", (ev) => {
    if (dragging === ev.pointerId) fromPointer(ev);
  });
  const end = (ev) => {
    if (dragging === ev.pointerId) dragging = null;
  };
  root.addEventListener("pointerup", end);
  root.addEventListener("pointercancel", end);

  const fromKernel = () => {
    value = Number(model.get("value"));
    show();
  };
  const names = ["value", "min", "max", "step", "label", "unit", "decimals", "tooltip"];
  for (const n of names) model.on(`change:${n}`, fromKernel);
  show();
  return () => {
    if (raf) cancelAnimationFrame(raf);
    for (const n of names) model.off(`change:${n}`, fromKernel);
  };
}

export default { render };
