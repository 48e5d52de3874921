// The shape-space panel beside the view (DOM): a canvas with role="img" and a description.
// The view's frame loop calls draw(frac) with the phase of its own clock, so the dot moves
// in step with the animation and nothing is sent to the kernel.

import { el, fitCanvas } from "../shared/dom.js";
import { drawShape, regionImage } from "./draw.js";
import { describeShape, pointAt, readShape } from "./model.js";

export function createShapePanel() {
  const element = el("div", { class: "saucer-shape-space", "data-draws": "0" });
  const canvas = el("canvas", {
    class: "saucer-shape-canvas",
    role: "img",
    "aria-label": "Shape space: no data.",
  });
  element.append(canvas);
  element.hidden = true;
  let S = { ok: false, message: "" };
  let region = null;
  let draws = 0;
  const ctx = canvas.getContext("2d");

  function update(info, frames) {
    S = readShape(info, frames);
    region = S.ok ? regionImage(S) : null;
    element.hidden = !S.ok && !S.message;
    element.dataset.ok = S.ok ? "true" : "false";
    element.dataset.displacement = S.text || "";
    canvas.setAttribute("aria-label", describeShape(S));
  }

  function draw(frac, projector) {
    if (element.hidden) return;
    const w = Math.max(240, Math.floor(element.clientWidth || 340));
    const h = S.ok ? (projector ? 460 : 400) : projector ? 260 : 200;
    const r = window.devicePixelRatio || 1;
    fitCanvas(canvas, w, h, r);
    ctx.setTransform(r, 0, 0, r, 0, 0);
    drawShape(ctx, S, region, frac, w, h, { projector });
    draws++;
    element.dataset.draws = String(draws);
    element.dataset.frac = String(frac);
    if (S.ok) {
      // the dot's place, for tests and for anyone reading the page
      const p = pointAt(S, frac);
      element.dataset.tau = String(p.tau);
      element.dataset.phi = String(p.phi);
      element.dataset.zeta = String(p.zeta);
    }
  }

  return { element, update, draw };
}
