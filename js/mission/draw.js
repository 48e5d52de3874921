// Paints the mission view: grid, course (buoys, gates, dock), the planner's and the
// student's paths and the saucer at the playback time, in the lab frame (x right, y up).

import { niceStep } from "../shared/format.js";
import { FONT, THEME } from "../shared/theme.js";
import { poseAt } from "./course.js";

const PLAN = "#007A5A"; // Okabe-Ito green darkened for 3:1 on the background
const BUOY = "#B35C00"; // orange darkened for 3:1 on the background
const POST = "#1F2328";

/** World -> canvas transform that fits box [x0, x1, y0, y1] into w x h with a margin. */
export function fit(box, w, h, margin = 24) {
  const [x0, x1, y0, y1] = box;
  const sx = (w - 2 * margin) / Math.max(x1 - x0, 1e-9);
  const sy = (h - 2 * margin) / Math.max(y1 - y0, 1e-9);
  const k = Math.max(1e-6, Math.min(sx, sy));
  const cx = (x0 + x1) / 2;
  const cy = (y0 + y1) / 2;
  return { k, px: (x) => w / 2 + (x - cx) * k, py: (y) => h / 2 - (y - cy) * k };
}

function grid(ctx, T, w, h) {
  const step = niceStep(60 / T.k);
  ctx.strokeStyle = THEME.gridMajor;
  ctx.lineWidth = 1;
  const xMin = (0 - T.px(0)) / T.k;
  const xMax = (w - T.px(0)) / T.k;
  const yMax = T.py(0) / T.k;
  const yMin = (T.py(0) - h) / T.k;
  ctx.beginPath();
  for (let x = Math.ceil(xMin / step) * step; x <= xMax; x += step) {
    ctx.moveTo(T.px(x), 0);
    ctx.lineTo(T.px(x), h);
  }
  for (let y = Math.ceil(yMin / step) * step; y <= yMax; y += step) {
    ctx.moveTo(0, T.py(y));
    ctx.lineTo(w, T.py(y));
  }
  ctx.stroke();
  // scale bar
  const len = step * T.k;
  ctx.strokeStyle = THEME.text;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(12, h - 14);
  ctx.lineTo(12 + len, h - 14);
  ctx.stroke();
  ctx.fillStyle = THEME.text;
  ctx.font = `12px ${FONT}`;
  ctx.fillText(`${step} m`, 12, h - 20);
}

function arrow(ctx, x, y, ang, len) {
  const ex = x + len * Math.cos(ang);
  const ey = y - len * Math.sin(ang);
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(ex, ey);
  ctx.stroke();
  const hx = 8;
  ctx.beginPath();
  ctx.moveTo(ex, ey);
  ctx.lineTo(ex - hx * Math.cos(ang - 0.45), ey + hx * Math.sin(ang - 0.45));
  ctx.lineTo(ex - hx * Math.cos(ang + 0.45), ey + hx * Math.sin(ang + 0.45));
  ctx.closePath();
  ctx.fill();
}

function hullPath(ctx, T, X, Y, phi, a, b) {
  ctx.beginPath();
  ctx.ellipse(T.px(X), T.py(Y), a * T.k, b * T.k, -phi, 0, 2 * Math.PI);
}

function course(ctx, T, C) {
  ctx.font = `13px ${FONT}`;
  C.buoys.forEach((b, i) => {
    ctx.fillStyle = "rgba(230, 159, 0, 0.25)";
    ctx.strokeStyle = BUOY;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(T.px(b.x), T.py(b.y), Math.max(4, b.radius * T.k), 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.fillStyle = THEME.text;
    ctx.fillText(`buoy ${i + 1}`, T.px(b.x) + b.radius * T.k + 4, T.py(b.y) - 4);
  });
  C.gates.forEach((g) => {
    const [p, q] = g.posts;
    ctx.strokeStyle = POST;
    ctx.setLineDash([5, 4]);
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(T.px(p[0]), T.py(p[1]));
    ctx.lineTo(T.px(q[0]), T.py(q[1]));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = POST;
    for (const s of [p, q]) {
      ctx.beginPath();
      ctx.arc(T.px(s[0]), T.py(s[1]), Math.max(3, C.postRadius * T.k), 0, 2 * Math.PI);
      ctx.fill();
    }
  });
  if (C.dock) {
    const d = C.dock;
    ctx.strokeStyle = PLAN;
    ctx.fillStyle = PLAN;
    ctx.lineWidth = 2;
    ctx.setLineDash([6, 4]);
    hullPath(ctx, T, d.x, d.y, d.heading, C.hull[0], C.hull[1]);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.arc(T.px(d.x), T.py(d.y), Math.max(3, d.radius * T.k), 0, 2 * Math.PI);
    ctx.stroke();
    arrow(ctx, T.px(d.x), T.py(d.y), d.heading, C.hull[0] * T.k);
  }
  // start
  ctx.strokeStyle = THEME.muted;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(T.px(0) - 6, T.py(0));
  ctx.lineTo(T.px(0) + 6, T.py(0));
  ctx.moveTo(T.px(0), T.py(0) - 6);
  ctx.lineTo(T.px(0), T.py(0) + 6);
  ctx.stroke();
}

/** Gate arrows and the labels of gates and dock: painted over the saucers, always readable. */
function labels(ctx, T, C) {
  ctx.font = `13px ${FONT}`;
  C.gates.forEach((g, i) => {
    ctx.strokeStyle = POST;
    ctx.fillStyle = POST;
    ctx.lineWidth = 2;
    arrow(ctx, T.px(g.x), T.py(g.y), g.direction, 28);
    // the label beside the arrow's tip, clear of the posts (two gates may share a corner)
    const lx = T.px(g.x) + 44 * Math.cos(g.direction);
    const ly = T.py(g.y) - 44 * Math.sin(g.direction);
    ctx.textAlign = "center";
    halo(ctx, `gate ${i + 1}`, lx, ly + 4);
    ctx.textAlign = "start";
  });
  if (C.dock) halo(ctx, "dock", T.px(C.dock.x) + 6, T.py(C.dock.y) + 16);
}

/** Text with a light halo, readable over any mark. */
function halo(ctx, text, x, y) {
  ctx.lineWidth = 3;
  ctx.strokeStyle = "rgba(246, 249, 252, 0.9)";
  ctx.strokeText(text, x, y);
  ctx.fillStyle = THEME.text;
  ctx.fillText(text, x, y);
}

function line(ctx, T, P, upto, colour, width, dash) {
  if (!P?.ok || P.n < 2) return;
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.beginPath();
  ctx.moveTo(T.px(P.X[0]), T.py(P.Y[0]));
  const last = Math.min(P.n - 1, upto);
  for (let i = 1; i <= last; i++) ctx.lineTo(T.px(P.X[i]), T.py(P.Y[i]));
  ctx.stroke();
  ctx.setLineDash([]);
}

function saucer(ctx, T, C, pose, ghost) {
  if (!pose) return;
  const [a, b] = C.hull;
  hullPath(ctx, T, pose.X, pose.Y, pose.phi, a, b);
  ctx.fillStyle = ghost ? "rgba(0, 122, 90, 0.12)" : THEME.bodyFill;
  ctx.fill();
  ctx.strokeStyle = ghost ? PLAN : THEME.bodyStroke;
  ctx.lineWidth = 2;
  ctx.stroke();
  // the body's xi axis (heading)
  const c = Math.cos(pose.phi);
  const s = Math.sin(pose.phi);
  ctx.beginPath();
  ctx.moveTo(T.px(pose.X), T.py(pose.Y));
  ctx.lineTo(T.px(pose.X + a * c), T.py(pose.Y + a * s));
  ctx.stroke();
  if (!ghost) {
    const ax = pose.X + c * pose.xi - s * pose.eta;
    const ay = pose.Y + s * pose.xi + c * pose.eta;
    ctx.fillStyle = THEME.actuator;
    ctx.strokeStyle = THEME.actuatorStroke;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.arc(T.px(ax), T.py(ay), Math.max(3, C.actuator * T.k), 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}

function legend(ctx, w, hasPath, hasPlan) {
  const items = [];
  if (hasPath) items.push(["your route", THEME.trail, []]);
  if (hasPlan) items.push(["planner's route", PLAN, [7, 5]]);
  if (!items.length) return;
  ctx.font = `13px ${FONT}`;
  const bw = 150;
  const x = w - bw - 8;
  ctx.fillStyle = THEME.panel;
  ctx.strokeStyle = THEME.panelStroke;
  ctx.lineWidth = 1;
  ctx.fillRect(x, 8, bw, 8 + 20 * items.length);
  ctx.strokeRect(x, 8, bw, 8 + 20 * items.length);
  items.forEach(([label, colour, dash], i) => {
    const y = 24 + 20 * i;
    ctx.strokeStyle = colour;
    ctx.lineWidth = 3;
    ctx.setLineDash(dash);
    ctx.beginPath();
    ctx.moveTo(x + 8, y - 4);
    ctx.lineTo(x + 34, y - 4);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = THEME.text;
    ctx.fillText(label, x + 40, y);
  });
}

/**
 * One frame. `scene` = {course, path, plan, box, s} with `s` the playback time [s]: the
 * student's path is drawn up to it (the rest faint), the saucer at it, the planner's path
 * whole with its saucer at the same time.
 */
export function drawMission(ctx, w, h, scene) {
  ctx.fillStyle = THEME.bg;
  ctx.fillRect(0, 0, w, h);
  const C = scene.course;
  if (!C) return;
  const T = fit(scene.box, w, h);
  grid(ctx, T, w, h);
  course(ctx, T, C);
  const { path, plan, s } = scene;
  const planPose = poseAt(plan, s);
  line(ctx, T, plan, plan?.n ?? 0, PLAN, 2.5, [7, 5]);
  const pose = poseAt(path, s);
  if (path?.ok && path.n > 1) {
    line(ctx, T, path, path.n, "rgba(0, 114, 178, 0.35)", 1.5, []);
    line(ctx, T, path, pose ? pose.i + 1 : 0, THEME.trail, 3, []);
  }
  if (planPose) saucer(ctx, T, C, planPose, true);
  saucer(ctx, T, C, pose ?? { X: 0, Y: 0, phi: 0, xi: 0, eta: 0 }, false);
  labels(ctx, T, C);
  legend(ctx, w, !!(path?.ok && path.n), !!(plan?.ok && plan.n));
}
