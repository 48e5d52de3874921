// Fixed panels over the saucer picture: grid with tick labels, scale bar, legend and the
// period dial. Each takes the frame `f` of draw.js.

import { decimalsFor, fmt, fmtSig, niceStep } from "../shared/format.js";
import { FONT, THEME } from "../shared/theme.js";
import { arrowTime } from "./camera.js";
import { SPEED_COLOURS } from "./fluid_draw.js";
import { timeUnit } from "./playback.js";
import { arrow, roundRect } from "./shapes.js";

/** Minor and major grid lines, tick labels along the bottom and left edges, axis names. */
export function drawGrid(f, legend) {
  const { ctx, W, H, S, sx, sy, FS, cam } = f;
  const units = f.scene.units;
  const major = niceStep(95 / S);
  const minor = major / 5;
  const x0 = cam.x - W / 2 / S;
  const x1 = cam.x + W / 2 / S;
  const y0 = cam.y - H / 2 / S;
  const y1 = cam.y + H / 2 / S;
  ctx.lineWidth = 1;
  if (minor * S >= 9) {
    ctx.strokeStyle = THEME.gridMinor;
    ctx.beginPath();
    for (let x = Math.ceil(x0 / minor) * minor; x <= x1; x += minor) {
      const X = Math.round(sx(x)) + 0.5;
      ctx.moveTo(X, 0);
      ctx.lineTo(X, H);
    }
    for (let y = Math.ceil(y0 / minor) * minor; y <= y1; y += minor) {
      const Y = Math.round(sy(y)) + 0.5;
      ctx.moveTo(0, Y);
      ctx.lineTo(W, Y);
    }
    ctx.stroke();
  }
  ctx.strokeStyle = THEME.gridMajor;
  ctx.beginPath();
  for (let x = Math.ceil(x0 / major) * major; x <= x1; x += major) {
    const X = Math.round(sx(x)) + 0.5;
    ctx.moveTo(X, 0);
    ctx.lineTo(X, H);
  }
  for (let y = Math.ceil(y0 / major) * major; y <= y1; y += major) {
    const Y = Math.round(sy(y)) + 0.5;
    ctx.moveTo(0, Y);
    ctx.lineTo(W, Y);
  }
  ctx.stroke();
  // tick labels along the bottom and left edges
  const dec = decimalsFor(major);
  const fs = 11 * FS;
  ctx.font = `${fs}px ${FONT}`;
  ctx.fillStyle = THEME.muted;
  ctx.textBaseline = "bottom";
  ctx.textAlign = "center";
  for (let x = Math.ceil(x0 / major) * major; x <= x1; x += major) {
    const X = sx(x);
    if (X < 40 * FS || X > W - 30 * FS) continue;
    ctx.fillText(fmt(x, dec), X, H - 4);
  }
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  for (let y = Math.ceil(y0 / major) * major; y <= y1; y += major) {
    const Y = sy(y);
    if (Y < 16 * FS || Y > H - 22 * FS) continue;
    if (legend && Y > legend.y0 - 8 && Y < legend.y0 + legend.h + 8) continue;
    ctx.fillText(fmt(y, dec), 5, Y);
  }
  const u = units ? ` [${units}]` : "";
  ctx.font = `italic ${fs}px ${FONT}`;
  ctx.textAlign = "right";
  ctx.textBaseline = "bottom";
  ctx.fillText(`x${u}`, W - 6, H - 4);
  ctx.textAlign = "left";
  ctx.textBaseline = "bottom";
  ctx.fillText(`y${u}`, 5, H - 4 - fs * 1.3);
}

/** Scale bar of a round length, bottom right. */
export function drawScaleBar(f) {
  const { ctx, W, H, S, LW, FS } = f;
  const units = f.scene.units;
  const len = niceStep(110 / S);
  const px = len * S;
  const fs = 12 * FS;
  const label = `${fmtSig(len, 2)}${units ? ` ${units}` : ""}`;
  ctx.font = `${fs}px ${FONT}`;
  const tw = ctx.measureText(label).width;
  const bw = Math.max(px, tw) + 20;
  const bh = fs + 22 * Math.max(1, FS * 0.8);
  const x1 = W - 14;
  const y1 = H - 22 * FS;
  roundRect(ctx, x1 - bw, y1 - bh, bw, bh, 6, THEME.panel, THEME.panelStroke);
  const barY = y1 - 8 * FS;
  const bx0 = x1 - 10 - px;
  ctx.strokeStyle = THEME.text;
  ctx.lineWidth = 2 * LW;
  ctx.lineCap = "butt";
  ctx.beginPath();
  ctx.moveTo(bx0, barY);
  ctx.lineTo(bx0 + px, barY);
  ctx.moveTo(bx0, barY - 5 * FS);
  ctx.lineTo(bx0, barY + 1);
  ctx.moveTo(bx0 + px, barY - 5 * FS);
  ctx.lineTo(bx0 + px, barY + 1);
  ctx.stroke();
  ctx.lineCap = "round";
  ctx.fillStyle = THEME.text;
  ctx.textAlign = "center";
  ctx.textBaseline = "bottom";
  ctx.fillText(label, bx0 + px / 2, barY - 6 * FS);
}

/**
 * Legend entries [kind, label] for what is on screen, and the box they need (font
 * multiplier FSL). Measures text with f.ctx; draws nothing.
 */
export function legendLayout(f, FSL) {
  const { ctx, D, scene } = f;
  const items = [];
  const trail = scene.trailTime;
  const P = scene.period;
  const psi = scene.railAngle;
  items.push(["body", "saucer (axes \u03be, \u03b7)"]);
  if (D.ok && D.hasActuator) {
    items.push(["actuator", "actuator (line = its spin)"]);
    if (psi !== null && psi !== undefined) items.push(["rail", "rail"]);
    else if (D.rmax > 0) items.push(["orbit", "actuator orbit"]);
  }
  if (D.ok && trail > 0) {
    const nper = P > 0 ? trail / P : 0;
    const perText = nper > 0 ? `${fmtSig(nper, 2)} period${Math.abs(nper - 1) < 1e-6 ? "" : "s"}` : "";
    const what = timeUnit(scene)
      ? `last ${fmtSig(trail, 2)}${timeUnit(scene)}${perText ? ` = ${perText}` : ""}`
      : `last ${perText || fmtSig(trail, 2)}`;
    items.push(["trail", `centroid trail (${what})`]);
  }
  const mv = scene.meanVelocity;
  if (D.ok && Math.hypot(mv[0], mv[1]) > 0) items.push(["mean", "mean velocity"]);
  if (D.ok && D.hasVs) items.push(["vstar", "active velocity V*"]);
  if (D.ok && D.hasX0)
    items.push(["inertial", "inertial circle |X\u2080| \u2264 r, \u00d7 = X \u2212 X\u2080"]);
  const fl = f.fluid;
  if (D.ok && fl?.info?.ok) {
    items.push(["flow", `streamlines seen from the ${fl.frame}: slow \u2192 fast`]);
    if (!fl.reducedMotion) items.push(["tracer", "fluid particles (tracers)"]);
  }
  const tA = D.ok ? arrowTime(D, scene) : 0;
  const foot = tA > 0 ? `arrows: length = velocity \u00d7 ${fmtSig(tA, 2)}${timeUnit(scene)}` : "";
  const fs = 12 * FSL;
  const lh = fs * 1.55;
  const icon = 30 * FSL;
  ctx.font = `${fs}px ${FONT}`;
  let tw = 0;
  for (const [, label] of items) tw = Math.max(tw, ctx.measureText(label).width);
  ctx.font = `${fs * 0.9}px ${FONT}`;
  const fw = foot ? ctx.measureText(foot).width : 0;
  const w = Math.max(icon + 8 + tw, fw) + 18;
  const h = items.length * lh + (foot ? lh * 0.95 : 0) + 10;
  return { items, foot, fs, lh, icon, x0: 10, y0: 10, w, h };
}

/** Draw the legend laid out by {@link legendLayout}. */
export function drawLegend(f, lay) {
  const { ctx, LW } = f;
  const { items, foot, fs, lh, icon, x0, y0, w, h } = lay;
  roundRect(ctx, x0, y0, w, h, 7, THEME.panel, THEME.panelStroke);
  let y = y0 + 5 + lh / 2;
  for (const [kind, label] of items) {
    const ix = x0 + 9;
    const icx = ix + icon / 2;
    ctx.save();
    switch (kind) {
      case "body":
        ctx.beginPath();
        ctx.ellipse(icx, y, icon / 2 - 1, fs * 0.42, 0, 0, 2 * Math.PI);
        ctx.fillStyle = THEME.bodyFill;
        ctx.fill();
        ctx.strokeStyle = THEME.bodyStroke;
        ctx.lineWidth = 2 * LW;
        ctx.stroke();
        break;
      case "actuator":
        ctx.beginPath();
        ctx.arc(icx, y, fs * 0.45, 0, 2 * Math.PI);
        ctx.fillStyle = THEME.actuator;
        ctx.fill();
        ctx.strokeStyle = THEME.actuatorStroke;
        ctx.lineWidth = 1.2 * LW;
        ctx.stroke();
        ctx.strokeStyle = THEME.text;
        ctx.lineWidth = 1.6 * LW;
        ctx.beginPath();
        ctx.moveTo(icx, y);
        ctx.lineTo(icx + fs * 0.32, y - fs * 0.32);
        ctx.stroke();
        break;
      case "rail":
        ctx.strokeStyle = THEME.rail;
        ctx.lineWidth = 1.4 * LW;
        ctx.beginPath();
        ctx.moveTo(ix + 2, y);
        ctx.lineTo(ix + icon - 2, y);
        ctx.moveTo(ix + 2, y - 4);
        ctx.lineTo(ix + 2, y + 4);
        ctx.moveTo(ix + icon - 2, y - 4);
        ctx.lineTo(ix + icon - 2, y + 4);
        ctx.stroke();
        break;
      case "orbit":
        ctx.strokeStyle = THEME.orbit;
        ctx.lineWidth = 1.4 * LW;
        ctx.setLineDash([3 * LW, 3 * LW]);
        ctx.beginPath();
        ctx.arc(icx, y, fs * 0.5, 0, 2 * Math.PI);
        ctx.stroke();
        break;
      case "trail":
        ctx.strokeStyle = THEME.trail;
        ctx.lineWidth = 2.5 * LW;
        ctx.beginPath();
        ctx.moveTo(ix + 2, y + 3);
        ctx.quadraticCurveTo(icx, y - 6, ix + icon - 2, y + 1);
        ctx.stroke();
        break;
      case "mean":
        arrow(ctx, ix + 1, y, ix + icon, y, THEME.mean, 3 * LW, null);
        break;
      case "vstar":
        arrow(ctx, ix + 1, y, ix + icon, y, THEME.vstar, 2.5 * LW, [5 * LW, 3 * LW]);
        break;
      case "inertial":
        ctx.strokeStyle = THEME.inertial;
        ctx.lineWidth = 1.5 * LW;
        ctx.setLineDash([4 * LW, 3 * LW]);
        ctx.beginPath();
        ctx.arc(icx, y, fs * 0.5, 0, 2 * Math.PI);
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.beginPath();
        ctx.moveTo(icx - 3, y - 3);
        ctx.lineTo(icx + 3, y + 3);
        ctx.moveTo(icx - 3, y + 3);
        ctx.lineTo(icx + 3, y - 3);
        ctx.stroke();
        break;
      case "flow": {
        const w = icon / SPEED_COLOURS.length;
        ctx.lineWidth = 3 * LW;
        ctx.lineCap = "butt";
        SPEED_COLOURS.forEach((c, k) => {
          ctx.strokeStyle = c;
          ctx.beginPath();
          ctx.moveTo(ix + k * w, y);
          ctx.lineTo(ix + (k + 1) * w, y);
          ctx.stroke();
        });
        break;
      }
      case "tracer":
        ctx.strokeStyle = "rgba(31, 35, 40, 0.28)";
        ctx.lineWidth = 1.2 * LW;
        ctx.beginPath();
        ctx.moveTo(ix + 2, y + 4);
        ctx.quadraticCurveTo(icx - 4, y - 5, icx + 4, y);
        ctx.stroke();
        ctx.fillStyle = THEME.text;
        ctx.beginPath();
        ctx.arc(icx + 4, y, 2.2 * LW, 0, 2 * Math.PI);
        ctx.fill();
        break;
      default:
        break;
    }
    ctx.restore();
    ctx.fillStyle = THEME.text;
    ctx.font = `${fs}px ${FONT}`;
    ctx.textAlign = "left";
    ctx.textBaseline = "middle";
    ctx.fillText(label, ix + icon + 8, y);
    y += lh;
  }
  if (foot) {
    ctx.fillStyle = THEME.muted;
    ctx.font = `${fs * 0.9}px ${FONT}`;
    ctx.fillText(foot, x0 + 9, y - lh * 0.1);
  }
}

/** Dial of the phase within the current period, with "period N", top right. */
export function drawPhaseDial(f, st) {
  const { ctx, W, LW, FS } = f;
  const P = f.scene.period;
  if (!(P > 0)) return;
  const frac = (((st.s / P) % 1) + 1) % 1;
  const r = 17 * FS;
  const cx = W - 16 - r;
  const cy = 14 + r;
  const lab = `period ${Math.floor(st.s / P + 1e-9) + 1}`;
  ctx.font = `${12 * FS}px ${FONT}`;
  const tw = ctx.measureText(lab).width;
  roundRect(
    ctx,
    cx - r - tw - 20,
    cy - r - 6,
    2 * r + tw + 28,
    2 * r + 12,
    7,
    THEME.panel,
    THEME.panelStroke,
  );
  ctx.beginPath();
  ctx.arc(cx, cy, r, 0, 2 * Math.PI);
  ctx.fillStyle = "#FFFFFF";
  ctx.fill();
  ctx.strokeStyle = THEME.muted;
  ctx.lineWidth = 1.2 * LW;
  ctx.stroke();
  if (frac > 0) {
    ctx.beginPath();
    ctx.moveTo(cx, cy);
    ctx.arc(cx, cy, r - 2, -Math.PI / 2, -Math.PI / 2 + frac * 2 * Math.PI);
    ctx.closePath();
    ctx.fillStyle = "rgba(0, 114, 178, 0.25)";
    ctx.fill();
  }
  const ang = -Math.PI / 2 + frac * 2 * Math.PI;
  ctx.strokeStyle = THEME.text;
  ctx.lineWidth = 2 * LW;
  ctx.beginPath();
  ctx.moveTo(cx, cy);
  ctx.lineTo(cx + Math.cos(ang) * (r - 3), cy + Math.sin(ang) * (r - 3));
  ctx.stroke();
  ctx.fillStyle = THEME.text;
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  ctx.fillText(lab, cx - r - 8, cy);
}
