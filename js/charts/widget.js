// saucer_edu.widgets.charts -- the app's plots panel, drawn in the browser (anywidget entry).
//
// The kernel sends every chart once per change, in one message (trait `data`: float64
// little-endian; trait `spec`: what each slice is). Each chart gets its own canvas with
// role="img" and a description. Nothing is sent to the kernel.

import { el, fitCanvas } from "../shared/dom.js";
import { drawChart } from "./draw.js";
import { describeChart, readCharts } from "./spec.js";

function render({ model, el: host }) {
  const root = el("div", { class: "saucer-charts", "data-draws": "0" });
  const banner = el("div", { class: "saucer-charts-message", role: "status" });
  banner.hidden = true;
  host.append(root);
  let draws = 0;
  let rafId = 0;
  let destroyed = false;
  let cells = [];

  function rebuild() {
    const { charts, errors } = readCharts(model.get("spec"), model.get("data"));
    const projector = !!model.get("projector");
    root.classList.toggle("saucer-projector", projector);
    if (cells.length !== charts.length || cells.some((c, i) => c.key !== charts[i].key)) {
      root.replaceChildren();
      cells = charts.map((c) => {
        const canvas = el("canvas", { class: "saucer-chart", role: "img" });
        const fig = el("figure", { class: `saucer-chart-cell saucer-chart-${c.key}` });
        fig.append(canvas);
        root.append(fig);
        return { key: c.key, canvas, fig };
      });
      root.append(banner);
    }
    banner.textContent = errors.length ? `Some charts could not be drawn: ${errors.join("; ")}` : "";
    banner.hidden = !errors.length;
    const dpr = window.devicePixelRatio || 1;
    charts.forEach((c, i) => {
      const { canvas, fig } = cells[i];
      const w = Math.max(240, Math.floor(fig.clientWidth || 320));
      const h = projector ? 380 : 300;
      fitCanvas(canvas, w, h, dpr); // only when the cell changed: a new size reallocates
      const ctx = canvas.getContext("2d");
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      drawChart(ctx, c, w, h, { projector });
      canvas.setAttribute("aria-label", describeChart(c));
      fig.dataset.kind = c.kind;
    });
    draws++;
    root.dataset.draws = String(draws);
    root.dataset.charts = charts.map((c) => c.key).join(" ");
  }

  function request() {
    if (!rafId && !destroyed)
      rafId = requestAnimationFrame(() => {
        rafId = 0;
        if (!destroyed) rebuild();
      });
  }

  // new data: draw as soon as the message has been handled (one microtask joins the
  // message's trait changes) instead of waiting for the next animation frame
  let queued = false;
  function drawSoon() {
    if (queued || destroyed) return;
    queued = true;
    queueMicrotask(() => {
      queued = false;
      if (!destroyed) rebuild();
    });
  }
  const events = ["change:data", "change:spec", "change:projector"];
  for (const ev of events) model.on(ev, drawSoon);
  const ro = typeof ResizeObserver !== "undefined" ? new ResizeObserver(request) : null;
  if (ro) ro.observe(root);
  request();
  return () => {
    destroyed = true;
    if (rafId) cancelAnimationFrame(rafId);
    if (ro) ro.disconnect();
    for (const ev of events) model.off(ev, drawSoon);
  };
}

export default { render };
