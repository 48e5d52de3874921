// Drawing of the saucer view on a 2-D canvas: the lab-frame picture (body, actuator, rail,
// trail, arrows, inertial circle) and, through overlays.js, the fixed panels over it.
//
// Every function takes the frame `f` made by drawFrame:
//   ctx  the CanvasRenderingContext2D        D, scene   trajectory and trait snapshot
//   W, H view size [CSS px]                  S          scale [CSS px per length unit]
//   sx, sy  lab x, y -> canvas px            cam        {x, y}: lab point at the centre
//   LW, FS  line-width and font multipliers (2 and 1.55 in projector mode)

import { FONT, THEME } from "../shared/theme.js";
import { arrowTime } from "./camera.js";
import { drawFluid } from "./fluid_draw.js";
import { loopTransform, stateAt } from "./looping.js";
import { drawGrid, drawLegend, drawPhaseDial, drawScaleBar, legendLayout } from "./overlays.js";
import { arrow } from "./shapes.js";

/**
 * Paint one frame. `st` is the state to show (null: no data), `cam` {x, y} and S from
 * the camera, `opts` {follow, showLegend, dpr, fluid} (fluid: the fluid layer's state, see
 * fluid_draw.js; drawn when fluid.on). Returns {fluidSegments}.
 */
export function drawFrame(ctx, D, scene, st, cam, S, W, H, opts) {
  const proj = scene.projector;
  const f = {
    ctx,
    D,
    scene,
    W,
    H,
    S,
    cam,
    LW: proj ? 2 : 1, // line-width multiplier
    FS: proj ? 1.55 : 1, // font multiplier
    sx: (x) => W / 2 + (x - cam.x) * S,
    sy: (y) => H / 2 - (y - cam.y) * S,
    fluid: opts.fluid?.on ? opts.fluid : null,
  };
  ctx.setTransform(opts.dpr, 0, 0, opts.dpr, 0, 0);
  ctx.fillStyle = THEME.bg;
  ctx.fillRect(0, 0, W, H);
  ctx.lineCap = "round";
  ctx.lineJoin = "round";

  // the legend grows less than the rest in projector mode, and shrinks in narrow views
  const FSL = (proj ? 1.3 : 1) * (W < 640 ? 0.85 : 1);
  const legend = opts.showLegend ? legendLayout(f, FSL) : null;
  drawGrid(f, legend);

  const fluid = f.fluid && st ? drawFluid(f, st, f.fluid) : { segments: 0 };
  if (st && !opts.follow) drawGhostPath(f, st);
  if (st) {
    drawInertial(f, st);
    drawBody(f, st);
    drawArrows(f, st);
  } else {
    ctx.fillStyle = THEME.muted;
    ctx.font = `${15 * f.FS}px ${FONT}`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText("No trajectory yet", W / 2, H / 2);
  }
  drawScaleBar(f);
  if (legend) drawLegend(f, legend);
  if (st) drawPhaseDial(f, st);
  return { fluidSegments: fluid.segments };
}

/** Centroid trail over the last scene.trailTime of simulated time, fading with age. */
export function drawTrail(f, st) {
  const { ctx, D, sx, sy, LW } = f;
  const trail = Math.max(0, f.scene.trailTime);
  if (!(trail > 0) || !(D.L > 0)) return;
  const pts = [];
  pts.push([sx(st.X), sy(st.Y)]);
  const sMin = Math.max(0, st.s - trail);
  let k = st.k;
  let j = st.j;
  // skip the sample we are sitting on if it is (almost) the current point
  const stride = Math.max(1, Math.ceil(trail / D.dt / 1500));
  let count = 0;
  for (;;) {
    const sj = k * D.L + (D.t[j] - D.t0);
    if (sj < sMin - 1e-12 || k < 0) break;
    if (count % stride === 0) {
      const T = loopTransform(D, k);
      const x = D.X[j];
      const y = D.Y[j];
      pts.push([sx(T.c * x - T.s * y + T.tx), sy(T.s * x + T.c * y + T.ty)]);
    }
    count++;
    j--;
    if (j < 0) {
      k--;
      j = D.m - 1;
    }
    if (count > 200000) break;
  }
  if (sMin > 0) {
    const e = stateAt(D, sMin);
    pts.push([sx(e.X), sy(e.Y)]);
  }
  if (pts.length < 2) return;
  // fade from transparent (old) to strong (new) in chunks
  const chunks = 8;
  const per = Math.ceil((pts.length - 1) / chunks);
  ctx.strokeStyle = THEME.trail;
  ctx.lineWidth = 2.5 * LW;
  for (let c = 0; c < chunks; c++) {
    const a = c * per;
    const b = Math.min(pts.length - 1, a + per);
    if (b <= a) break;
    ctx.globalAlpha = 0.9 - (0.8 * c) / chunks;
    ctx.beginPath();
    ctx.moveTo(pts[a][0], pts[a][1]);
    for (let q = a + 1; q <= b; q++) ctx.lineTo(pts[q][0], pts[q][1]);
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
}

/**
 * Whole-path view: the centroid path of the current loop, faint, so the trail can be
 * read against where the saucer is going.
 */
export function drawGhostPath(f, st) {
  const { ctx, D, sx, sy, LW } = f;
  if (!(D.L > 0)) return;
  const T = loopTransform(D, st.k);
  const stride = Math.max(1, Math.ceil(D.m / 2000));
  ctx.strokeStyle = THEME.trail;
  ctx.globalAlpha = 0.28;
  ctx.lineWidth = 1.5 * LW;
  ctx.setLineDash([2 * LW, 4 * LW]);
  ctx.beginPath();
  for (let i = 0; i < D.m; i += stride) {
    const x = sx(T.c * D.X[i] - T.s * D.Y[i] + T.tx);
    const y = sy(T.s * D.X[i] + T.c * D.Y[i] + T.ty);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  const e = stateAt(D, (st.k + 1) * D.L);
  ctx.lineTo(sx(e.X), sy(e.Y));
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
}

/** Inertial circle |X0| <= r about the active point X - X0 (a cross), joined to the centroid. */
export function drawInertial(f, st) {
  const { ctx, D, sx, sy, S, LW } = f;
  if (!D.hasX0) return;
  const r = f.scene.inertialRadius;
  const ax = st.X - st.X0x;
  const ay = st.Y - st.X0y;
  const cx = sx(ax);
  const cy = sy(ay);
  ctx.strokeStyle = THEME.inertial;
  ctx.lineWidth = 1.6 * LW;
  if (r > 0) {
    ctx.setLineDash([6 * LW, 5 * LW]);
    ctx.beginPath();
    ctx.arc(cx, cy, Math.max(2, r * S), 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  // the "active" point X - X0: a small cross, joined to the centroid by a thin line
  const c = 5 * LW;
  ctx.lineWidth = 1.8 * LW;
  ctx.beginPath();
  ctx.moveTo(cx - c, cy - c);
  ctx.lineTo(cx + c, cy + c);
  ctx.moveTo(cx - c, cy + c);
  ctx.lineTo(cx + c, cy - c);
  ctx.stroke();
  ctx.globalAlpha = 0.6;
  ctx.lineWidth = 1 * LW;
  ctx.beginPath();
  ctx.moveTo(cx, cy);
  ctx.lineTo(sx(st.X), sy(st.Y));
  ctx.stroke();
  ctx.globalAlpha = 1;
}

/** Body ellipse with its axes, the trail, the rail or orbit, the actuator and the centroid. */
export function drawBody(f, st) {
  const { ctx, D, sx, sy, S, LW, FS } = f;
  const [a, b] = f.scene.semiAxes;
  const cx = sx(st.X);
  const cy = sy(st.Y);
  const c = Math.cos(st.phi);
  const s_ = Math.sin(st.phi);
  // body
  ctx.beginPath();
  ctx.ellipse(cx, cy, Math.max(1, a * S), Math.max(1, b * S), -st.phi, 0, 2 * Math.PI);
  ctx.fillStyle = THEME.bodyFill;
  ctx.fill();
  drawTrail(f, st); // over the translucent fill, under the outline
  ctx.beginPath();
  ctx.ellipse(cx, cy, Math.max(1, a * S), Math.max(1, b * S), -st.phi, 0, 2 * Math.PI);
  ctx.strokeStyle = THEME.bodyStroke;
  ctx.lineWidth = 2.5 * LW;
  ctx.stroke();
  // symmetry axes xi, eta (thin), slightly beyond the rim, with labels
  const ext = 1.12;
  ctx.strokeStyle = THEME.bodyAxes;
  ctx.lineWidth = 1 * LW;
  ctx.setLineDash([4 * LW, 3 * LW]);
  ctx.beginPath();
  ctx.moveTo(cx - c * a * ext * S, cy + s_ * a * ext * S);
  ctx.lineTo(cx + c * a * ext * S, cy - s_ * a * ext * S);
  ctx.moveTo(cx + s_ * b * ext * S, cy + c * b * ext * S);
  ctx.lineTo(cx - s_ * b * ext * S, cy - c * b * ext * S);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = THEME.bodyAxes;
  ctx.font = `italic ${13 * FS}px ${FONT}`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  const lab = 10 * FS;
  ctx.fillText("\u03be", cx + c * (a * ext * S + lab), cy - s_ * (a * ext * S + lab));
  ctx.fillText("\u03b7", cx - s_ * (b * ext * S + lab), cy - c * (b * ext * S + lab));

  // rail (psi) or circular orbit of the actuator
  const psi = f.scene.railAngle;
  const ra = f.scene.actuatorRadius;
  ctx.strokeStyle = THEME.rail;
  if (psi !== null && psi !== undefined && Number.isFinite(psi)) {
    const cp = Math.cos(psi);
    const sp = Math.sin(psi);
    const r = 1 / Math.sqrt((cp * cp) / (a * a) + (sp * sp) / (b * b));
    const half = Math.max(0, r * 0.94) * S;
    const ang = st.phi + psi;
    const ux = Math.cos(ang);
    const uy = -Math.sin(ang);
    ctx.lineCap = "butt";
    ctx.lineWidth = 5 * LW;
    ctx.globalAlpha = 0.35;
    ctx.beginPath();
    ctx.moveTo(cx - ux * half, cy - uy * half);
    ctx.lineTo(cx + ux * half, cy + uy * half);
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.lineWidth = 1.2 * LW;
    ctx.beginPath();
    ctx.moveTo(cx - ux * half, cy - uy * half);
    ctx.lineTo(cx + ux * half, cy + uy * half);
    ctx.stroke();
    // end stops
    const nx = -uy * 4 * LW;
    const ny = ux * 4 * LW;
    ctx.lineWidth = 2 * LW;
    ctx.beginPath();
    for (const sgn of [-1, 1]) {
      ctx.moveTo(cx + sgn * ux * half - nx, cy + sgn * uy * half - ny);
      ctx.lineTo(cx + sgn * ux * half + nx, cy + sgn * uy * half + ny);
    }
    ctx.stroke();
    ctx.lineCap = "round";
  } else if (D.rmax > 0) {
    ctx.lineWidth = 1.4 * LW;
    ctx.setLineDash([3 * LW, 4 * LW]);
    ctx.beginPath();
    ctx.arc(cx, cy, D.rmax * S, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
  }

  // actuator disc with a radial line showing its own spin (phi + spin)
  if (D.hasActuator) {
    const px = st.X + c * st.xi - s_ * st.eta;
    const py = st.Y + s_ * st.xi + c * st.eta;
    const ax = sx(px);
    const ay = sy(py);
    const rr = Math.max(4 * LW, ra * S);
    ctx.beginPath();
    ctx.arc(ax, ay, rr, 0, 2 * Math.PI);
    ctx.fillStyle = THEME.actuator;
    ctx.fill();
    ctx.strokeStyle = THEME.actuatorStroke;
    ctx.lineWidth = 1.5 * LW;
    ctx.stroke();
    const sa = st.phi + st.spin;
    const ex = ax + Math.cos(sa) * rr;
    const ey = ay - Math.sin(sa) * rr;
    ctx.strokeStyle = THEME.text;
    ctx.lineWidth = 2 * LW;
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(ex, ey);
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(ax, ay, 1.8 * LW, 0, 2 * Math.PI);
    ctx.fillStyle = THEME.text;
    ctx.fill();
  }

  // centroid
  ctx.beginPath();
  ctx.arc(cx, cy, 3.5 * LW, 0, 2 * Math.PI);
  ctx.fillStyle = THEME.text;
  ctx.fill();
  ctx.strokeStyle = "#FFFFFF";
  ctx.lineWidth = 1.2 * LW;
  ctx.stroke();
}

/** Active velocity V* (dashed) and mean velocity (solid) from the centroid. */
export function drawArrows(f, st) {
  const { ctx, D, sx, sy, S, LW } = f;
  const tA = arrowTime(D, f.scene);
  if (!(tA > 0)) return;
  const cx = sx(st.X);
  const cy = sy(st.Y);
  const T = st.k !== 0 ? loopTransform(D, st.k) : { c: 1, s: 0 };
  const [mvx, mvy] = f.scene.meanVelocity;
  const mx = T.c * mvx - T.s * mvy;
  const my = T.s * mvx + T.c * mvy;
  if (D.hasVs) {
    arrow(ctx, cx, cy, cx + st.Vsx * tA * S, cy - st.Vsy * tA * S, THEME.vstar, 2.5 * LW, [7 * LW, 4 * LW]);
  }
  if (Math.hypot(mx, my) > 0) {
    arrow(ctx, cx, cy, cx + mx * tA * S, cy - my * tA * S, THEME.mean, 3.5 * LW, null);
  }
}
