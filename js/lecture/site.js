// The lecture widgets, live on the course site: each lecture notebook's widget snapshot
// (saucer_edu.lecture_widgets, `data-saucer-lecture`: its name and sliders) is replaced by the
// same widget computed in the browser by the engine (js/engine/lectures.js, tested equal to the
// Python compute functions) and drawn by pictures.js. No kernel, no request: the page works
// offline and from file://. A snapshot the engine has no widget for (an older page) stays.

import { LECTURE_WIDGETS, lectureUpdate } from "../engine/lectures.js";
import { repairPage } from "./a11y.js";
import { PICTURES } from "./pictures.js";
import { drawPicture } from "./plot.js";

let serial = 0;

function make(tag, cls, attrs = {}) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}

/** The number box shows the slider's value as JavaScript writes it (1.05, 0.3). */
const show = (x) => String(x);

/**
 * Replace one snapshot by a live widget. Returns the widget's root element (or null when the
 * engine does not compute this widget: the snapshot stays).
 */
export function mount(snapshot) {
  let spec;
  try {
    spec = JSON.parse(snapshot.getAttribute("data-saucer-lecture"));
  } catch {
    return null;
  }
  if (!spec || !LECTURE_WIDGETS[spec.key] || !PICTURES[spec.key]) return null;
  const id = `saucer-lw-${++serial}`;
  const root = make("div", "saucer-lecture-widget saucer-lw-live", {
    role: "group",
    "aria-labelledby": `${id}-title`,
    "data-saucer-live": spec.key,
  });
  const title = make("p", "saucer-lw-title", { id: `${id}-title` });
  title.textContent = spec.title;
  const note = make("p", "saucer-lw-live-note");
  note.textContent =
    "Computed in your browser (no server, no kernel): move a slider, or type a value and press Enter.";
  const controls = make("div", "saucer-lw-controls");
  const values = {};
  let good = {};
  const inputs = {};
  for (const s of spec.sliders) {
    values[s.name] = s.value;
    const row = make("div", "saucer-lw-control");
    const label = make("label", "saucer-lw-label", { for: `${id}-${s.name}` });
    label.textContent = s.label;
    const range = make("input", `saucer-lw-${s.name}`, {
      type: "range",
      id: `${id}-${s.name}`,
      min: String(s.min),
      max: String(s.max),
      step: String(s.step),
    });
    range.value = String(s.value);
    const box = make("input", `saucer-lw-${s.name}-value saucer-lw-number`, {
      type: "text",
      inputmode: "decimal",
      "aria-label": `${s.label}, exact value`,
      size: "7",
    });
    box.value = show(s.value);
    range.addEventListener("input", () => {
      values[s.name] = Number(range.value);
      box.value = show(values[s.name]);
      update();
    });
    const fromBox = () => {
      const text = box.value.trim().replace("\u2212", "-");
      values[s.name] = text === "" ? Number.NaN : Number(text);
      update();
    };
    box.addEventListener("change", fromBox);
    box.addEventListener("keydown", (e) => {
      if (e.key === "Enter") fromBox();
    });
    inputs[s.name] = { range, box };
    row.append(label, range, box);
    controls.append(row);
  }
  const figure = make("div", "saucer-lw-figure");
  const canvas = make("canvas", "saucer-lw-canvas", { role: "img" });
  figure.append(canvas);
  const readout = make("div", "saucer-lw-readout", { "aria-live": "polite" });
  const message = make("div", "saucer-lw-message", { role: "status", "aria-live": "polite" });
  root.append(title, note, controls, figure, readout, message);

  let last = null;
  const [W0, H0] = PICTURES[spec.key].size;
  function paint() {
    if (!last) return;
    const avail = Math.floor(figure.clientWidth || W0);
    const W = Math.max(240, Math.min(W0, avail));
    const H = Math.round((W * H0) / W0);
    const dpr = window.devicePixelRatio || 1;
    canvas.style.width = `${W}px`;
    canvas.style.height = `${H}px`;
    canvas.width = Math.round(W * dpr);
    canvas.height = Math.round(H * dpr);
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const panels = drawPicture(ctx, PICTURES[spec.key].draw(last.result), W, H, {
      fontSize: W < 420 ? 10 : 12,
    });
    const axes = panels
      .map((p) =>
        [p.title, p.xlabel && `across ${p.xlabel}`, p.ylabel && `up ${p.ylabel}`].filter(Boolean).join(", "),
      )
      .join("; ");
    canvas.setAttribute("aria-label", `Picture: ${axes}. ${last.readout.replace(/\n/g, " ")}`);
    canvas.dataset.axes = JSON.stringify(panels.map((p) => [p.xlabel || "", p.ylabel || ""]));
  }

  function restore() {
    for (const [name, x] of Object.entries(good)) {
      values[name] = x;
      inputs[name].range.value = String(x);
      inputs[name].box.value = show(x);
    }
  }

  function update() {
    let out;
    try {
      out = lectureUpdate(spec.key, spec.sliders, { ...values });
    } catch (e) {
      out = { error: `the browser could not compute this state (${e.message}); the notebook can` };
    }
    if (out.error) {
      message.textContent = out.error;
      restore();
      return;
    }
    message.textContent = "";
    good = { ...values };
    last = out;
    readout.replaceChildren();
    out.readout.split("\n").forEach((line, i) => {
      if (i) readout.append(make("br"));
      readout.append(document.createTextNode(line));
    });
    root.dataset.readout = out.readout;
    paint();
  }

  snapshot.replaceWith(root);
  update();
  window.addEventListener("resize", paint);
  return root;
}

/** Every lecture widget snapshot of the page, made live. */
export function mountAll(doc = document) {
  return [...doc.querySelectorAll("[data-saucer-lecture]")].map(mount);
}

function start() {
  mountAll();
  repairPage();
  window.addEventListener("resize", () => repairPage());
}

if (typeof document !== "undefined") {
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
}
