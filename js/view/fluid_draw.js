// Drawing of the fluid layer (canvas): streamlines coloured by speed (cut at the hull by
// fluid.js: no clip path, which costs a software rasteriser dearly) and the tracer particles,
// under the body.
// The maths is in fluid.js (pure).

import { sampleGrid, streamLevels, streamSegments } from "./fluid.js";

/** Colours of the speed classes of fluid.js SPEED_EDGES: grey (slow) to dark indigo. */
export const SPEED_COLOURS = ["#858D97", "#7A7DB0", "#5F58A6", "#46348F", "#2E1A72"];
const TRACER = "#1F2328";
const TRACER_TRAIL = "rgba(31, 35, 40, 0.28)";

/**
 * Paint the layer for the frame `f` of draw.js at state st. `layer` = {on, frame, info,
 * tracers, reducedMotion}. Returns {segments} (how many line pieces were drawn).
 */
export function drawFluid(f, st, layer) {
  const { ctx, W, H, S, cam, sx, sy, LW } = f;
  const info = layer.info;
  if (!info?.ok || !st) return { segments: 0 };
  const grid = sampleGrid(info, st, layer.frame, { W, H, S, cam });
  const bins = streamSegments(grid, streamLevels(grid, layer.frame), info.vref);
  ctx.save();
  ctx.lineWidth = 0.95 * LW;
  // butt caps and bevel joins: round ones multiply the geometry the rasteriser fills
  ctx.lineCap = "butt";
  ctx.lineJoin = "bevel";
  let segments = 0;
  bins.forEach((seg, k) => {
    if (!seg.length) return;
    ctx.strokeStyle = SPEED_COLOURS[k];
    ctx.beginPath();
    for (let i = 0; i < seg.length; i += 4) {
      ctx.moveTo(seg[i], seg[i + 1]);
      ctx.lineTo(seg[i + 2], seg[i + 3]);
    }
    ctx.stroke();
    segments += seg.length / 4;
  });
  const tr = layer.tracers;
  if (tr && tr.n > 0 && !layer.reducedMotion) {
    ctx.strokeStyle = TRACER_TRAIL;
    ctx.lineWidth = 0.95 * LW;
    ctx.beginPath();
    const T = tr.constructor.TRAIL;
    for (let q = 0; q < tr.n; q++) {
      const n = tr.len[q];
      if (n < 2) continue;
      const base = q * T * 2;
      ctx.moveTo(sx(tr.trail[base]), sy(tr.trail[base + 1]));
      for (let i = 1; i < n; i++) ctx.lineTo(sx(tr.trail[base + 2 * i]), sy(tr.trail[base + 2 * i + 1]));
    }
    ctx.stroke();
    ctx.fillStyle = TRACER;
    ctx.beginPath();
    const r = 2 * LW;
    for (let q = 0; q < tr.n; q++) {
      const x = sx(tr.X[q]);
      const y = sy(tr.Y[q]);
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
  ctx.restore();
  return { segments };
}
