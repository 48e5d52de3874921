// A small figure painter for the lecture widgets' pictures: panels with axes (labels with
// units, ticks, grid), lines, dots, arrows, bars, ellipses, shaded spans, a colour raster and
// level lines. Pure drawing: a picture is a plain object made by pictures.js from a widget's
// result; this module knows no physics.

import { linearTicks, logTicks } from "../charts/spec.js";
import { FONT, THEME } from "../shared/theme.js";

const VIRIDIS = [
  [68, 1, 84],
  [71, 44, 122],
  [59, 81, 139],
  [44, 113, 142],
  [33, 144, 141],
  [39, 173, 129],
  [92, 200, 99],
  [170, 220, 50],
  [253, 231, 37],
];

/** Viridis colour of t in [0, 1] as [r, g, b]. */
export function viridis(t) {
  const s = Math.min(Math.max(t, 0), 1) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(s), VIRIDIS.length - 2);
  const f = s - i;
  return VIRIDIS[i].map((c, k) => Math.round(c + f * (VIRIDIS[i + 1][k] - c)));
}

function dataRange(panel, axis) {
  let lo = Infinity;
  let hi = -Infinity;
  const take = (v) => {
    if (Number.isFinite(v)) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
  };
  for (const it of panel.items) {
    const k = axis === "x" ? 0 : 1;
    if (it.t === "line" || it.t === "dots") for (const v of axis === "x" ? it.x : it.y) take(v);
    else if (it.t === "arrow") {
      take(it.from[k]);
      take(it.to[k]);
    } else if (it.t === "ellipse") {
      const c = k === 0 ? it.cx : it.cy;
      const r = k === 0 ? it.rx : it.ry;
      take(c - r);
      take(c + r);
    } else if (it.t === "bars") {
      if (axis === "y") {
        take(0);
        for (const v of it.y) take(v);
      } else for (const v of it.x) take(v);
    }
  }
  if (!Number.isFinite(lo)) return [0, 1];
  if (hi - lo <= 1e-12 * Math.max(Math.abs(lo), Math.abs(hi), 1e-300)) {
    const d = Math.abs(lo) > 0 ? Math.abs(lo) * 0.1 : 1;
    return [lo - d, hi + d];
  }
  const pad = panel[`${axis}log`] ? 0 : 0.06 * (hi - lo);
  return [lo - pad, hi + pad];
}

/** Pixel transforms of a panel in box {x0, y0, x1, y1}; adjusts limits for equal aspect. */
function transforms(panel, box) {
  let [xlo, xhi] = panel.xlim || dataRange(panel, "x");
  let [ylo, yhi] = panel.ylim || dataRange(panel, "y");
  const W = box.x1 - box.x0;
  const H = box.y1 - box.y0;
  if (panel.equal) {
    // matplotlib's "datalim": widen the range that is too narrow for equal scales
    const sx = (xhi - xlo) / W;
    const sy = (yhi - ylo) / H;
    if (sx > sy) {
      const c = (ylo + yhi) / 2;
      ylo = c - (sx * H) / 2;
      yhi = c + (sx * H) / 2;
    } else {
      const c = (xlo + xhi) / 2;
      xlo = c - (sy * W) / 2;
      xhi = c + (sy * W) / 2;
    }
  }
  const lin = (lo, hi, p0, p1) => (v) => p0 + ((v - lo) / (hi - lo)) * (p1 - p0);
  const log = (lo, hi, p0, p1) => (v) =>
    p0 + ((Math.log10(v) - Math.log10(lo)) / (Math.log10(hi) - Math.log10(lo))) * (p1 - p0);
  const sx = (panel.xlog ? log : lin)(xlo, xhi, box.x0, box.x1);
  const sy = (panel.ylog ? log : lin)(ylo, yhi, box.y1, box.y0);
  return { sx, sy, xlim: [xlo, xhi], ylim: [ylo, yhi] };
}

function ticksOf(lo, hi, isLog, count) {
  const t = isLog ? logTicks(lo, hi) : linearTicks(lo, hi, count);
  return t.ticks.filter(([v]) => v >= lo - 1e-9 * (hi - lo) && v <= hi + 1e-9 * (hi - lo));
}

function stroke(ctx, it, fallback = 1.5) {
  ctx.strokeStyle = it.color || THEME.text;
  ctx.lineWidth = it.width || fallback;
  ctx.setLineDash(it.dash || []);
  ctx.globalAlpha = it.alpha ?? 1;
}

function drawItem(ctx, it, tr, box) {
  const { sx, sy } = tr;
  ctx.save();
  if (it.t === "line") {
    stroke(ctx, it);
    ctx.beginPath();
    let pen = false;
    for (let i = 0; i < it.x.length; i++) {
      const x = sx(it.x[i]);
      const y = sy(it.y[i]);
      if (!Number.isFinite(x) || !Number.isFinite(y)) {
        pen = false;
        continue;
      }
      if (pen) ctx.lineTo(x, y);
      else ctx.moveTo(x, y);
      pen = true;
    }
    ctx.stroke();
  } else if (it.t === "dots") {
    ctx.fillStyle = it.color || THEME.text;
    for (let i = 0; i < it.x.length; i++) {
      ctx.beginPath();
      ctx.arc(sx(it.x[i]), sy(it.y[i]), it.r || 4, 0, 2 * Math.PI);
      ctx.fill();
    }
  } else if (it.t === "arrow") {
    stroke(ctx, it, 2.5);
    const [x0, y0] = [sx(it.from[0]), sy(it.from[1])];
    const [x1, y1] = [sx(it.to[0]), sy(it.to[1])];
    const len = Math.hypot(x1 - x0, y1 - y0);
    if (len > 0.5) {
      const ux = (x1 - x0) / len;
      const uy = (y1 - y0) / len;
      const head = Math.min(10, len);
      ctx.beginPath();
      ctx.moveTo(x0, y0);
      ctx.lineTo(x1 - ux * head * 0.8, y1 - uy * head * 0.8);
      ctx.stroke();
      ctx.fillStyle = it.color || THEME.text;
      ctx.beginPath();
      ctx.moveTo(x1, y1);
      ctx.lineTo(x1 - ux * head - uy * head * 0.45, y1 - uy * head + ux * head * 0.45);
      ctx.lineTo(x1 - ux * head + uy * head * 0.45, y1 - uy * head - ux * head * 0.45);
      ctx.closePath();
      ctx.fill();
    }
  } else if (it.t === "vline" || it.t === "hline") {
    stroke(ctx, it, 1);
    ctx.beginPath();
    if (it.t === "vline") {
      ctx.moveTo(sx(it.x), box.y0);
      ctx.lineTo(sx(it.x), box.y1);
    } else {
      ctx.moveTo(box.x0, sy(it.y));
      ctx.lineTo(box.x1, sy(it.y));
    }
    ctx.stroke();
  } else if (it.t === "vspan") {
    ctx.fillStyle = it.color;
    ctx.fillRect(sx(it.x0), box.y0, sx(it.x1) - sx(it.x0), box.y1 - box.y0);
  } else if (it.t === "ellipse") {
    ctx.beginPath();
    const rx = Math.abs(sx(it.cx + it.rx) - sx(it.cx));
    const ry = Math.abs(sy(it.cy + it.ry) - sy(it.cy));
    ctx.ellipse(sx(it.cx), sy(it.cy), rx, ry, 0, 0, 2 * Math.PI);
    if (it.fill) {
      ctx.fillStyle = it.fill;
      ctx.globalAlpha = it.alpha ?? 1;
      ctx.fill();
      ctx.globalAlpha = 1;
    }
    if (it.stroke) {
      stroke(ctx, { color: it.stroke, width: it.width, dash: it.dash });
      ctx.stroke();
    }
  } else if (it.t === "bars") {
    const w = Math.abs(sx(it.x[0] + (it.width ?? 0.8) / 2) - sx(it.x[0] - (it.width ?? 0.8) / 2));
    for (let i = 0; i < it.x.length; i++) {
      ctx.fillStyle = it.colors[i % it.colors.length];
      const y0 = sy(0);
      const y1 = sy(it.y[i]);
      ctx.fillRect(sx(it.x[i]) - w / 2, Math.min(y0, y1), w, Math.abs(y1 - y0));
    }
  } else if (it.t === "text") {
    ctx.fillStyle = it.color || THEME.text;
    ctx.font = `${it.size || 12}px ${FONT}`;
    ctx.textAlign = it.align || "center";
    ctx.textBaseline = it.baseline || "bottom";
    ctx.fillText(it.text, sx(it.x), sy(it.y));
  } else if (it.t === "raster") {
    raster(ctx, it, tr);
  } else if (it.t === "contours") {
    stroke(ctx, it, 0.8);
    ctx.beginPath();
    for (const level of it.levels) contour(ctx, it, tr, level);
    ctx.stroke();
  }
  ctx.restore();
}

/** A grid {x0, x1, y0, y1, nx, ny, values} (row j at y0 + j dy) painted by colour: one pixel a
 * grid point on a small canvas, scaled into place (NaN stays transparent). */
function raster(ctx, g, tr) {
  const dx = (g.x1 - g.x0) / (g.nx - 1);
  const dy = (g.y1 - g.y0) / (g.ny - 1);
  const doc = ctx.canvas?.ownerDocument;
  if (!doc) return; // a context without a page (node --test): nothing to paint on
  const small = doc.createElement("canvas");
  small.width = g.nx;
  small.height = g.ny;
  const sctx = small.getContext("2d");
  const img = sctx.createImageData(g.nx, g.ny);
  for (let j = 0; j < g.ny; j++) {
    const row = g.ny - 1 - j; // image rows run downwards, y upwards
    for (let i = 0; i < g.nx; i++) {
      const v = g.values[j * g.nx + i];
      const o = 4 * (row * g.nx + i);
      if (!Number.isFinite(v)) continue;
      const [r, gg, b] = viridis(v / g.vmax);
      img.data[o] = r;
      img.data[o + 1] = gg;
      img.data[o + 2] = b;
      img.data[o + 3] = 255;
    }
  }
  sctx.putImageData(img, 0, 0);
  const xa = tr.sx(g.x0 - 0.5 * dx);
  const xb = tr.sx(g.x1 + 0.5 * dx);
  const ya = tr.sy(g.y1 + 0.5 * dy);
  const yb = tr.sy(g.y0 - 0.5 * dy);
  ctx.imageSmoothingEnabled = true;
  ctx.drawImage(small, xa, ya, xb - xa, yb - ya);
}

/** Level line `level` of a grid by marching squares (segments added to the current path). */
function contour(ctx, g, tr, level) {
  const dx = (g.x1 - g.x0) / (g.nx - 1);
  const dy = (g.y1 - g.y0) / (g.ny - 1);
  const f = (i, j) => g.values[j * g.nx + i];
  const cross = (xa, ya, va, xb, yb, vb) => {
    const s = (level - va) / (vb - va);
    return [xa + s * (xb - xa), ya + s * (yb - ya)];
  };
  for (let j = 0; j < g.ny - 1; j++) {
    for (let i = 0; i < g.nx - 1; i++) {
      const v = [f(i, j), f(i + 1, j), f(i + 1, j + 1), f(i, j + 1)];
      if (!v.every(Number.isFinite)) continue;
      const x = [g.x0 + i * dx, g.x0 + (i + 1) * dx];
      const y = [g.y0 + j * dy, g.y0 + (j + 1) * dy];
      const corners = [
        [x[0], y[0]],
        [x[1], y[0]],
        [x[1], y[1]],
        [x[0], y[1]],
      ];
      const pts = [];
      for (let e = 0; e < 4; e++) {
        const a = e;
        const b = (e + 1) % 4;
        if (v[a] < level !== v[b] < level) {
          pts.push(cross(corners[a][0], corners[a][1], v[a], corners[b][0], corners[b][1], v[b]));
        }
      }
      for (let p = 0; p + 1 < pts.length; p += 2) {
        ctx.moveTo(tr.sx(pts[p][0]), tr.sy(pts[p][1]));
        ctx.lineTo(tr.sx(pts[p + 1][0]), tr.sy(pts[p + 1][1]));
      }
    }
  }
}

function legend(ctx, panel, box, fs) {
  const rows = panel.legend || [];
  if (!rows.length) return;
  ctx.font = `${fs - 1}px ${FONT}`;
  const w = Math.max(...rows.map((r) => ctx.measureText(r.label).width)) + 34;
  const h = rows.length * (fs + 3) + 6;
  const pos = panel.legendPos || "ul";
  const x = pos.includes("l") ? box.x0 + 6 : box.x1 - w - 6;
  const y = pos.includes("u") ? box.y0 + 6 : box.y1 - h - 6;
  ctx.fillStyle = "rgba(255, 255, 255, 0.85)";
  ctx.fillRect(x, y, w, h);
  ctx.strokeStyle = THEME.panelStroke;
  ctx.lineWidth = 1;
  ctx.strokeRect(x, y, w, h);
  rows.forEach((r, i) => {
    const cy = y + 3 + (i + 0.5) * (fs + 3);
    ctx.strokeStyle = r.color;
    ctx.fillStyle = r.color;
    if (r.kind === "dot") {
      ctx.beginPath();
      ctx.arc(x + 14, cy, 4, 0, 2 * Math.PI);
      ctx.fill();
    } else if (r.kind === "box") {
      ctx.fillRect(x + 6, cy - 5, 16, 10);
    } else {
      ctx.lineWidth = 2;
      ctx.setLineDash(r.dash || []);
      ctx.beginPath();
      ctx.moveTo(x + 6, cy);
      ctx.lineTo(x + 22, cy);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.fillStyle = THEME.text;
    ctx.textAlign = "left";
    ctx.textBaseline = "middle";
    ctx.fillText(r.label, x + 28, cy);
  });
}

/**
 * Paint a picture: {panels: [{weight?, title?, xlabel, ylabel, xlim?, ylim?, equal?, xlog?,
 * ylog?, xticks?: [[v, label]], items, legend?, legendPos?}]} on `ctx` (CSS pixels W x H).
 * Returns the panels' plot boxes and axis labels (for tests and screen-reader text).
 */
export function drawPicture(ctx, picture, W, H, opt = {}) {
  const fs = opt.fontSize || 12;
  ctx.save();
  ctx.fillStyle = "#ffffff";
  ctx.fillRect(0, 0, W, H);
  const panels = picture.panels;
  const total = panels.reduce((s, p) => s + (p.weight || 1), 0);
  let left = 0;
  const out = [];
  for (const p of panels) {
    const pw = (W * (p.weight || 1)) / total;
    const box = {
      x0: left + fs * 5.6,
      x1: left + pw - fs * 0.8,
      y0: fs * (p.title ? 2.2 : 0.8),
      y1: H - fs * 3.2,
    };
    left += pw;
    const tr = transforms(p, box);
    ctx.font = `${fs}px ${FONT}`;
    // grid and ticks
    const xt =
      p.xticks || ticksOf(tr.xlim[0], tr.xlim[1], p.xlog, Math.max(2, Math.round((box.x1 - box.x0) / 70)));
    const yt =
      p.yticks || ticksOf(tr.ylim[0], tr.ylim[1], p.ylog, Math.max(2, Math.round((box.y1 - box.y0) / 45)));
    ctx.strokeStyle = THEME.gridMajor;
    ctx.lineWidth = 1;
    ctx.fillStyle = THEME.text;
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    for (const [v, label] of xt) {
      const x = tr.sx(v);
      if (!p.xticks) {
        ctx.beginPath();
        ctx.moveTo(x, box.y0);
        ctx.lineTo(x, box.y1);
        ctx.stroke();
      }
      ctx.fillText(label, x, box.y1 + 4);
    }
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (const [v, label] of yt) {
      const y = tr.sy(v);
      ctx.beginPath();
      ctx.moveTo(box.x0, y);
      ctx.lineTo(box.x1, y);
      ctx.stroke();
      ctx.fillText(label, box.x0 - 4, y);
    }
    // the data, clipped to the plot box
    ctx.save();
    ctx.beginPath();
    ctx.rect(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
    ctx.clip();
    for (const it of p.items) drawItem(ctx, it, tr, box);
    ctx.restore();
    ctx.strokeStyle = THEME.panelStroke;
    ctx.strokeRect(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
    legend(ctx, p, box, fs);
    // labels
    ctx.fillStyle = THEME.text;
    ctx.textAlign = "center";
    ctx.textBaseline = "bottom";
    if (p.title) {
      ctx.font = `600 ${fs}px ${FONT}`;
      ctx.fillText(p.title, (box.x0 + box.x1) / 2, box.y0 - 4, box.x1 - box.x0);
    }
    ctx.font = `${fs}px ${FONT}`;
    if (p.xlabel) ctx.fillText(p.xlabel, (box.x0 + box.x1) / 2, H - 2, box.x1 - box.x0);
    if (p.ylabel) {
      ctx.save();
      ctx.translate(box.x0 - fs * 5.3, (box.y0 + box.y1) / 2);
      ctx.rotate(-Math.PI / 2);
      ctx.textBaseline = "top";
      ctx.fillText(p.ylabel, 0, 0, box.y1 - box.y0);
      ctx.restore();
    }
    out.push({ box, xlabel: p.xlabel, ylabel: p.ylabel, title: p.title, xlim: tr.xlim, ylim: tr.ylim });
  }
  ctx.restore();
  return out;
}
