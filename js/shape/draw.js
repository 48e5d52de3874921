// Paint the shape-space panel: the region enclosed by the loop shaded by the direction of
// the field (cached per data change), the loop with its direction, the dot at the current
// phase, axes with units, and the displacement per period as an arrow in lab axes.

import { linearTicks } from "../charts/spec.js";
import { fmtSig } from "../shared/format.js";
import { FONT, THEME } from "../shared/theme.js";
import { arrow } from "../view/shapes.js";
import { directionColour, pointAt } from "./model.js";

/** The shaded region as an offscreen canvas of nx x ny pixels (row 0 = top = largest zeta). */
export function regionImage(S) {
  const c = document.createElement("canvas");
  c.width = S.nx;
  c.height = S.ny;
  const g = c.getContext("2d");
  const img = g.createImageData(S.nx, S.ny);
  for (let r = 0; r < S.ny; r++) {
    for (let i = 0; i < S.nx; i++) {
      const w = S.winding[r * S.nx + i];
      const p = 4 * ((S.ny - 1 - r) * S.nx + i);
      if (!w) continue;
      const [R, G, B] = directionColour(Math.atan2(w * S.fy[i], w * S.fx[i]));
      img.data[p] = R;
      img.data[p + 1] = G;
      img.data[p + 2] = B;
      img.data[p + 3] = Math.min(255, 120 * Math.abs(w));
    }
  }
  g.putImageData(img, 0, 0);
  return c;
}

export function drawShape(ctx, S, region, frac, W, H, opt = {}) {
  const fs = opt.projector ? 20 : 14;
  ctx.save();
  ctx.fillStyle = "#ffffff";
  ctx.fillRect(0, 0, W, H);
  ctx.fillStyle = THEME.text;
  ctx.font = `600 ${fs + 1}px ${FONT}`;
  ctx.textAlign = "left";
  ctx.textBaseline = "top";
  ctx.fillText(S.ok ? "Shape space: one period is a loop" : "Shape space", 8, 6, W - 16);
  if (!S.ok) {
    ctx.font = `${fs}px ${FONT}`;
    const y = wrap(ctx, S.message || "No shape-space data.", 8, 12 + fs * 2, W - 16, fs * 1.35);
    if (S.text) displacementKey(ctx, S, y + fs * 2, W, fs, opt, "");
    ctx.restore();
    return;
  }
  const unit = S.units ? ` [${S.units}]` : "";
  const box = { x0: 16 + fs * 3.6, x1: W - 10, y0: 12 + fs * 1.6, y1: H - fs * 6.2 };
  const [p0, p1, z0, z1] = S.extent;
  const sx = (v) => box.x0 + ((v - p0) / (p1 - p0)) * (box.x1 - box.x0);
  const sy = (v) => box.y1 - ((v - z0) / (z1 - z0)) * (box.y1 - box.y0);
  ctx.font = `${fs}px ${FONT}`;
  // grid and ticks
  const tx = linearTicks(p0, p1, Math.max(3, ((box.x1 - box.x0) / 80) | 0));
  const ty = linearTicks(z0, z1, Math.max(3, ((box.y1 - box.y0) / 50) | 0));
  ctx.lineWidth = 1;
  ctx.fillStyle = THEME.text;
  for (const [v, label] of tx.ticks) {
    const x = sx(v);
    if (x < box.x0 - 0.5 || x > box.x1 + 0.5) continue;
    ctx.strokeStyle = THEME.gridMajor;
    line(ctx, x, box.y0, x, box.y1);
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    ctx.fillText(label, x, box.y1 + 3);
  }
  for (const [v, label] of ty.ticks) {
    const y = sy(v);
    if (y < box.y0 - 0.5 || y > box.y1 + 0.5) continue;
    ctx.strokeStyle = THEME.gridMajor;
    line(ctx, box.x0, y, box.x1, y);
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    ctx.fillText(label, box.x0 - 4, y);
  }
  // region
  ctx.imageSmoothingEnabled = false;
  if (region) ctx.drawImage(region, box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
  ctx.strokeStyle = THEME.panelStroke;
  ctx.strokeRect(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
  fieldArrows(ctx, S, box, fs);
  // loop
  ctx.strokeStyle = THEME.text;
  ctx.lineWidth = opt.projector ? 3.5 : 2.5;
  ctx.beginPath();
  for (let i = 0; i < S.n; i++) {
    const X = sx(S.phi[i]);
    const Y = sy(S.zeta[i]);
    if (i === 0) ctx.moveTo(X, Y);
    else ctx.lineTo(X, Y);
  }
  ctx.stroke();
  // direction of travel round the loop: small arrowheads at quarter periods
  ctx.fillStyle = THEME.text;
  for (const f of [0.125, 0.375, 0.625, 0.875]) {
    const a = pointAt(S, f);
    const b = pointAt(S, f + 0.004);
    const ang = Math.atan2(sy(b.zeta) - sy(a.zeta), sx(b.phi) - sx(a.phi));
    head(ctx, sx(a.phi), sy(a.zeta), ang, fs * 0.6);
  }
  // the dot
  const p = pointAt(S, frac);
  ctx.beginPath();
  ctx.arc(sx(p.phi), sy(p.zeta), fs * 0.5, 0, 2 * Math.PI);
  ctx.fillStyle = THEME.actuator;
  ctx.fill();
  ctx.lineWidth = 2;
  ctx.strokeStyle = THEME.actuatorStroke;
  ctx.stroke();
  // axis labels
  ctx.fillStyle = THEME.text;
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  ctx.fillText("body angle φ [rad]", (box.x0 + box.x1) / 2, box.y1 + fs * 1.4);
  ctx.save();
  ctx.translate(4, (box.y0 + box.y1) / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.fillText(`actuator on rail ζ${unit || " (dimensionless)"}`, 0, 0, box.y1 - box.y0);
  ctx.restore();
  displacementKey(
    ctx,
    S,
    box.y1 + fs * 3.2,
    W,
    fs,
    opt,
    `τ = ${fmtSig(p.tau, 3)} rad · arrows: Λe(φ) in lab axes`,
  );
  ctx.restore();
}

/** The field's direction in lab axes (X right, Y up) at a few cells inside the loop. */
function fieldArrows(ctx, S, box, fs) {
  const cols = 7;
  const rows = 6;
  const cw = (box.x1 - box.x0) / S.nx;
  const ch = (box.y1 - box.y0) / S.ny;
  const len = Math.min((box.x1 - box.x0) / cols, (box.y1 - box.y0) / rows) * 0.38;
  for (let a = 0; a < cols; a++) {
    const i = Math.min(S.nx - 1, Math.floor(((a + 0.5) / cols) * S.nx));
    for (let b = 0; b < rows; b++) {
      const r = Math.min(S.ny - 1, Math.floor(((b + 0.5) / rows) * S.ny));
      const w = S.winding[r * S.nx + i];
      if (!w) continue;
      const fx = w * S.fx[i];
      const fy = w * S.fy[i];
      const m = Math.hypot(fx, fy);
      if (!(m > 0)) continue;
      const x = box.x0 + (i + 0.5) * cw;
      const y = box.y1 - (r + 0.5) * ch;
      const ux = (len * fx) / m;
      const uy = (len * fy) / m;
      arrow(ctx, x - ux / 2, y + uy / 2, x + ux / 2, y - uy / 2, THEME.text, Math.max(1.5, fs / 9));
    }
  }
}

/** Displacement per period: an arrow in lab axes in a circle, its text and a note. */
function displacementKey(ctx, S, yb, W, fs, opt, note) {
  const r = fs * 1.2;
  const cx = 10 + r;
  const cy = yb + r;
  const d = S.disp;
  const m = Math.hypot(d[0], d[1]);
  ctx.strokeStyle = THEME.gridMajor;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.arc(cx, cy, r, 0, 2 * Math.PI);
  ctx.stroke();
  if (m > 0) {
    const ux = (0.9 * r * d[0]) / m;
    const uy = (0.9 * r * d[1]) / m;
    arrow(ctx, cx - ux, cy + uy, cx + ux, cy - uy, THEME.mean, opt.projector ? 4 : 3);
  }
  ctx.font = `${fs}px ${FONT}`;
  ctx.fillStyle = THEME.text;
  ctx.textAlign = "left";
  ctx.textBaseline = "top";
  ctx.fillText(`ΔX per period: ${S.text}`, cx + r + 8, yb, W - cx - r - 16);
  if (note) {
    ctx.fillStyle = THEME.muted;
    ctx.fillText(note, cx + r + 8, yb + fs * 1.3, W - cx - r - 16);
  }
}

function line(ctx, x0, y0, x1, y1) {
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
}

function head(ctx, x, y, ang, s) {
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(ang);
  ctx.beginPath();
  ctx.moveTo(s, 0);
  ctx.lineTo(-s * 0.6, s * 0.6);
  ctx.lineTo(-s * 0.6, -s * 0.6);
  ctx.closePath();
  ctx.fill();
  ctx.restore();
}

function wrap(ctx, text, x, y, width, lh) {
  const words = text.split(/\s+/);
  let lineText = "";
  for (const w of words) {
    const t = lineText ? `${lineText} ${w}` : w;
    if (ctx.measureText(t).width > width && lineText) {
      ctx.fillText(lineText, x, y);
      y += lh;
      lineText = w;
    } else lineText = t;
  }
  if (lineText) ctx.fillText(lineText, x, y);
  return y;
}
