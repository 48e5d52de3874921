// saucer_edu.widgets.slider -- an accessible slider for one parameter (anywidget entry).
//
// A WAI-ARIA slider (role="slider", named by the parameter's label, value spoken with its
// unit): arrows step, Shift + arrows fine steps, PageUp/PageDown ten steps, Home/End the
// ends; mouse, pen and touch drag the thumb (pointer events). Only `value` is sent to the
// kernel, at most one message per animation frame while dragging or holding a key (at once
// with the trait `immediate`, for a back end in the page); the kernel checks it
// (dashboards/guard.py).
//
// With a `box_label`, the slider has its number box beside it (class `box_class`, labelled
// for screen readers). The box shows the trait `text`, and the browser keeps that trait equal
// to what the box shows: a move of the slider is written into the box here, as the kernel
// writes it (formatG), and sent with the value ({value, text}), so a move costs no message
// from the kernel; what the student types is sent on Enter or when the box loses focus, as
// {text} alone; the kernel answers with the value and the box's text when they differ.

import { formatG, keyValue, snap, valueAt, valueText } from "./keys.js";

/** An id no other box of the page has (each model imports this module afresh). */
function boxId() {
  const c = globalThis.crypto;
  const u = c && typeof c.randomUUID === "function" ? c.randomUUID() : Math.random().toString(36).slice(2);
  return `saucer-slider-box-${u}`;
}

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
  const row = document.createElement("div");
  row.className = "saucer-slider-row";
  row.append(root);
  host.append(row);

  // the number box (optional)
  let input = null;
  const boxLabel = model.get("box_label");
  if (boxLabel) {
    const box = document.createElement("div");
    box.className = "widget-inline-hbox widget-text saucer-slider-box";
    const cls = model.get("box_class");
    if (cls) box.classList.add(...String(cls).split(/\s+/).filter(Boolean));
    const label = document.createElement("label");
    label.className = "widget-label";
    input = document.createElement("input");
    input.type = "text";
    input.className = "widget-input";
    input.id = boxId();
    label.htmlFor = input.id;
    label.textContent = boxLabel;
    box.append(label, input);
    row.append(box);
  }
  function showText(text) {
    if (input && input.value !== text) input.value = text;
  }
  function submitTyped() {
    // the model's text is always what the box showed last: a new text is what was typed
    if (!input || input.value === String(model.get("text") ?? "")) return;
    model.set("text", input.value);
    model.save_changes();
  }
  if (input) {
    input.addEventListener("keydown", (ev) => {
      if (ev.key !== "Enter") return;
      ev.preventDefault();
      submitTyped();
    });
    input.addEventListener("blur", submitTyped);
  }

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
    if (input) {
      // the box shows the move, and the model says so (sent with the value)
      const text = formatG(x);
      showText(text);
      model.set("text", text);
    }
    pending = x;
    // a kernel gets at most one message a frame; a back end in the page (the static edition's
    // engine, trait `immediate`) answers at once, so the picture changes in this frame
    if (model.get("immediate")) send();
    else if (!raf) raf = requestAnimationFrame(send);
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

  // from the kernel: the value moves the thumb; the box shows the text (a value the slider
  // cannot reach -- a mass of 100 on a slider to 10 -- is still written in the box)
  const fromKernel = () => {
    value = Number(model.get("value"));
    show();
  };
  const fromText = () => showText(String(model.get("text") ?? ""));
  const names = ["value", "min", "max", "step", "label", "unit", "decimals", "tooltip"];
  for (const n of names) model.on(`change:${n}`, fromKernel);
  model.on("change:text", fromText);
  show();
  fromText();
  return () => {
    if (raf) cancelAnimationFrame(raf);
    for (const n of names) model.off(`change:${n}`, fromKernel);
    model.off("change:text", fromText);
  };
}

export default { render };
