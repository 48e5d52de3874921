// Paint one chart of the plots panel on a canvas (axes with labels and units, ticks,
// lines, points, bars). The numbers and texts come from spec.js.

import { fmtSig } from "../shared/format.js";
import { FONT, OI, THEME } from "../shared/theme.js";
import { extent, linearTicks, logTicks } from "./spec.js";

const colour = (name) => OI[name] || OI.blue;

/**
 * @param {CanvasRenderingContext2D} ctx  already scaled to CSS pixels
 * @param {object} c  a chart from readCharts
 * @param {number} W  width [CSS px]
 * @param {number} H  height [CSS px]
 * @param {{projector?: boolean}} opt
 */
export function drawChart(ctx, c, W, H, opt = {}) {
  const fs = opt.projector ? 20 : 14;
  const lw = opt.projector ? 3.5 : 2.5;
  ctx.save();
  ctx.fillStyle = "#ffffff";
  ctx.fillRect(0, 0, W, H);
  ctx.font = `600 ${fs + 1}px ${FONT}`;
  ctx.fillStyle = THEME.text;
  ctx.textAlign = "left";
  ctx.textBaseline = "top";
  ctx.fillText(c.title, 8, 6, W - 16);
  const top = 6 + fs * 1.6 + (c.note ? fs * 1.3 : 0);
  if (c.note) {
    ctx.font = `${fs}px ${FONT}`;
    ctx.fillStyle = THEME.muted;
    ctx.fillText(c.note, 8, 6 + fs * 1.55, W - 16);
  }
  ctx.font = `${fs}px ${FONT}`;
  if (c.kind === "hbars") hbars(ctx, c, W, H, top, fs);
  else if (c.kind === "bars") bars(ctx, c, W, H, top, fs);
  else xy(ctx, c, W, H, top, fs, lw);
  ctx.restore();
}

function frame(ctx, box) {
  ctx.strokeStyle = THEME.panelStroke;
  ctx.lineWidth = 1;
  ctx.strokeRect(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
}

function gridX(ctx, box, ticks, sx) {
  ctx.fillStyle = THEME.text;
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  for (const [v, label] of ticks) {
    const x = sx(v);
    if (x < box.x0 - 0.5 || x > box.x1 + 0.5) continue;
    ctx.strokeStyle = THEME.gridMajor;
    ctx.beginPath();
    ctx.moveTo(x, box.y0);
    ctx.lineTo(x, box.y1);
    ctx.stroke();
    ctx.fillText(label, x, box.y1 + 4);
  }
}

function gridY(ctx, box, ticks, sy) {
  ctx.fillStyle = THEME.text;
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  for (const [v, label] of ticks) {
    const y = sy(v);
    if (y < box.y0 - 0.5 || y > box.y1 + 0.5) continue;
    ctx.strokeStyle = THEME.gridMajor;
    ctx.beginPath();
    ctx.moveTo(box.x0, y);
    ctx.lineTo(box.x1, y);
    ctx.stroke();
    ctx.fillText(label, box.x0 - 5, y);
  }
}

function axisLabels(ctx, c, box, W, H, fs, xlabel, ylabel) {
  ctx.fillStyle = THEME.text;
  ctx.textAlign = "center";
  ctx.textBaseline = "bottom";
  if (xlabel) ctx.fillText(xlabel, (box.x0 + box.x1) / 2, H - 4, W - 16);
  if (ylabel) {
    ctx.save();
    ctx.translate(4 + fs * 0.1, (box.y0 + box.y1) / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = "top";
    ctx.fillText(ylabel, 0, 0, box.y1 - box.y0 + 20);
    ctx.restore();
  }
  void c;
}

function xy(ctx, c, W, H, top, fs, lw) {
  const box = { x0: 18 + fs * 4.2, x1: W - 12 - fs, y0: top + 4, y1: H - fs * 3.2 };
  const xs = c.series.map((s) => s.x);
  const ys = c.series.map((s) => s.y);
  let [xl, xh] = extent(xs);
  let [yl, yh] = extent(ys, !c.equal);
  if (c.equal) {
    // same scale on both axes, centred on the data
    const pw = box.x1 - box.x0;
    const ph = box.y1 - box.y0;
    const k = Math.max((xh - xl) / pw, (yh - yl) / ph) * 1.08;
    const cx = (xl + xh) / 2;
    const cy = (yl + yh) / 2;
    [xl, xh] = [cx - (k * pw) / 2, cx + (k * pw) / 2];
    [yl, yh] = [cy - (k * ph) / 2, cy + (k * ph) / 2];
  }
  const tx = c.xticks.length
    ? { lo: xl, hi: xh, ticks: c.xticks }
    : linearTicks(xl, xh, Math.max(3, (W / 110) | 0));
  const ty = linearTicks(yl, yh, Math.max(3, ((box.y1 - box.y0) / 55) | 0));
  if (!c.equal && !c.xticks.length) [xl, xh] = [tx.lo, tx.hi];
  if (!c.equal) [yl, yh] = [ty.lo, ty.hi];
  const sx = (v) => box.x0 + ((v - xl) / (xh - xl)) * (box.x1 - box.x0);
  const sy = (v) => box.y1 - ((v - yl) / (yh - yl)) * (box.y1 - box.y0);
  gridX(ctx, box, tx.ticks, sx);
  gridY(ctx, box, ty.ticks, sy);
  frame(ctx, box);
  ctx.save();
  ctx.beginPath();
  ctx.rect(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
  ctx.clip();
  for (const s of c.series) {
    ctx.strokeStyle = colour(s.color);
    ctx.fillStyle = colour(s.color);
    if (s.style === "point") {
      for (let i = 0; i < s.x.length; i++) {
        ctx.beginPath();
        ctx.arc(sx(s.x[i]), sy(s.y[i]), fs * 0.42, 0, 2 * Math.PI);
        ctx.fill();
        ctx.strokeStyle = "#ffffff";
        ctx.lineWidth = 1.5;
        ctx.stroke();
      }
    } else {
      ctx.lineWidth = lw;
      ctx.lineJoin = "round";
      ctx.beginPath();
      for (let i = 0; i < s.x.length; i++) {
        const X = sx(s.x[i]);
        const Y = sy(s.y[i]);
        if (i === 0) ctx.moveTo(X, Y);
        else ctx.lineTo(X, Y);
      }
      ctx.stroke();
    }
  }
  ctx.restore();
  axisLabels(ctx, c, box, W, H, fs, c.xlabel, c.ylabel);
  legend(ctx, c, box, fs);
}

function legend(ctx, c, box, fs) {
  const named = c.series.filter((s) => s.name);
  if (named.length < 2) return;
  ctx.font = `${fs - 1}px ${FONT}`;
  const w = Math.max(...named.map((s) => ctx.measureText(s.name).width)) + fs * 2.4;
  const h = named.length * fs * 1.35 + 6;
  const x = box.x1 - w - 6;
  const y = box.y0 + 6;
  ctx.fillStyle = THEME.panel;
  ctx.fillRect(x, y, w, h);
  ctx.strokeStyle = THEME.panelStroke;
  ctx.strokeRect(x, y, w, h);
  named.forEach((s, i) => {
    const yy = y + 3 + fs * 0.7 + i * fs * 1.35;
    ctx.fillStyle = colour(s.color);
    ctx.strokeStyle = colour(s.color);
    if (s.style === "point") {
      ctx.beginPath();
      ctx.arc(x + fs * 0.9, yy, fs * 0.35, 0, 2 * Math.PI);
      ctx.fill();
    } else {
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.moveTo(x + 4, yy);
      ctx.lineTo(x + fs * 1.7, yy);
      ctx.stroke();
    }
    ctx.fillStyle = THEME.text;
    ctx.textAlign = "left";
    ctx.textBaseline = "middle";
    ctx.fillText(s.name, x + fs * 2, yy);
  });
}

function bars(ctx, c, W, H, top, fs) {
  const s = c.series[0];
  const vals = s ? Array.from(s.y) : [];
  const box = { x0: 18 + fs * 4.2, x1: W - 12 - fs, y0: top + 4, y1: H - fs * 3.2 };
  const ty = linearTicks(...extent([vals], true), 4);
  const sy = (v) => box.y1 - ((v - ty.lo) / (ty.hi - ty.lo)) * (box.y1 - box.y0);
  gridY(ctx, box, ty.ticks, sy);
  frame(ctx, box);
  const n = Math.max(1, vals.length);
  const slot = (box.x1 - box.x0) / n;
  const palette = [OI.green, OI.orange];
  vals.forEach((v, i) => {
    const x = box.x0 + slot * (i + 0.2);
    ctx.fillStyle = palette[i % palette.length];
    const y = sy(Math.max(v, 0));
    ctx.fillRect(x, y, slot * 0.6, sy(Math.min(v, 0)) - y);
    ctx.fillStyle = THEME.text;
    ctx.textAlign = "center";
    ctx.textBaseline = "bottom";
    ctx.fillText(fmtSig(v, 3), x + slot * 0.3, y - 2);
    ctx.textBaseline = "top";
    ctx.fillText(c.categories[i] || "", x + slot * 0.3, box.y1 + 4, slot - 4);
  });
  axisLabels(ctx, c, box, W, H, fs, "", c.ylabel);
}

function hbars(ctx, c, W, H, top, fs) {
  const s = c.series[0];
  const vals = s ? Array.from(s.y) : [];
  ctx.font = `${fs}px ${FONT}`;
  const labelW = Math.min(W * 0.45, Math.max(0, ...c.categories.map((t) => ctx.measureText(t).width)) + 10);
  const box = { x0: 8 + labelW, x1: W - 14 - fs, y0: top + 4, y1: H - fs * 3.2 };
  const pos = vals.filter((v) => v > 0);
  let sx;
  let ticks;
  if (c.log && pos.length) {
    const lt = logTicks(Math.min(...pos), Math.max(...pos));
    const a = Math.log10(lt.lo);
    const b = Math.log10(lt.hi) === a ? a + 1 : Math.log10(lt.hi);
    sx = (v) => box.x0 + ((Math.log10(v) - a) / (b - a)) * (box.x1 - box.x0);
    ticks = lt.ticks;
  } else {
    const lt = linearTicks(...extent([vals], true), 4);
    sx = (v) => box.x0 + ((v - lt.lo) / (lt.hi - lt.lo)) * (box.x1 - box.x0);
    ticks = lt.ticks;
  }
  gridX(ctx, box, ticks, sx);
  frame(ctx, box);
  const n = Math.max(1, vals.length);
  const slot = (box.y1 - box.y0) / n;
  vals.forEach((v, i) => {
    const y = box.y0 + slot * (i + 0.15);
    ctx.fillStyle = THEME.text;
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    ctx.fillText(c.categories[i] || "", box.x0 - 5, y + slot * 0.35, labelW - 6);
    if (!(v > 0) && c.log) {
      ctx.textAlign = "left";
      ctx.fillText("0", box.x0 + 4, y + slot * 0.35);
      return;
    }
    const x1 = Math.max(box.x0 + 1, sx(v));
    ctx.fillStyle = OI.blue;
    ctx.fillRect(box.x0, y, x1 - box.x0, slot * 0.7);
    const label = fmtSig(v, 3);
    const inside = x1 - box.x0 > ctx.measureText(label).width + 12;
    ctx.fillStyle = inside ? "#ffffff" : THEME.text;
    ctx.textAlign = inside ? "right" : "left";
    ctx.fillText(label, inside ? x1 - 4 : x1 + 4, y + slot * 0.35);
  });
  axisLabels(ctx, c, box, W, H, fs, c.xlabel, "");
}
