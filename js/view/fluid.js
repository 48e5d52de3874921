// The fluid layer of the saucer view (pure, no DOM): the instantaneous ideal flow round the
// hull (js/engine/flow.js) sampled on a grid of canvas points, its streamlines as level
// lines of the stream function (marching squares), the fluid's speed for their colour, and
// tracers -- fluid particles carried by the flow along the animation's own clock.
//
// The body's velocity (U, V, Omega in body axes) comes with the trajectory (rows Ub, Vb,
// Omega); the hull from trait flow_hull {semi_axes, text}. Streamlines depend on the frame:
// "lab" (the fluid's velocity relative to the lab: the fluid far away is at rest, the lines
// leave and reach the hull where it pushes and draws fluid) or "body" (relative to the body:
// the fluid streams past and the hull itself is a streamline). Tracers always move with the
// fluid in the lab: the particles are the same whichever frame the lines are drawn in.

import { fieldsAt, inside } from "../engine/flow.js";
import { stateAt } from "./looping.js";

/** Frames the streamlines can be seen from. */
export const FLOW_FRAMES = ["lab", "body"];
/** Speed classes of the streamlines' colour: upper edges as fractions of the reference speed. */
export const SPEED_EDGES = [0.15, 0.3, 0.5, 0.75, Infinity];
/** Grid spacing of the stream function [CSS px]. */
export const CELL_PX = 9;
/** Level lines across the visible range (body frame) or from the hull's extreme (lab frame). */
export const LEVELS = { body: 26, lab: 11 };

/**
 * What the layer can draw for trajectory D and the scene: {ok, a, b, text, vref,
 * actuatorOutside (the actuator's path leaves the hull)}. `ok` is
 * false (with the reason in `text`) without a hull or without the body's velocity; vref,
 * the largest |(U, V)| + |Omega| max(a, b) over the samples (a bound on the speed of the
 * hull's points) [length/time], is what the colours are relative to, so a colour means the
 * same speed all period long.
 */
export function flowInfo(D, scene) {
  const hull = scene.flowHull || {};
  const text = typeof hull.text === "string" ? hull.text : "";
  const axes = hull.semi_axes;
  if (!D?.ok) return { ok: false, offered: !!text, text };
  if (!Array.isArray(axes) || axes.length !== 2 || !(axes[0] > 0 && axes[1] > 0) || !D.hasFlow) {
    return { ok: false, offered: !!text, text: text || "No flow is drawn for this robot." };
  }
  const [a, b] = axes.map(Number);
  let vref = 0;
  const r = Math.max(a, b);
  let outside = false; // does the actuator's path leave this hull? (a robot given by masses)
  for (let i = 0; i < D.n; i++) {
    vref = Math.max(vref, Math.hypot(D.Ub[i], D.Vb[i]) + Math.abs(D.Om[i]) * r);
    if (D.hasActuator && (D.xi[i] / a) ** 2 + (D.eta[i] / b) ** 2 > 1) outside = true;
  }
  return { ok: true, offered: true, a, b, text, vref, actuatorOutside: outside };
}

/** Speed class (index into SPEED_EDGES) of speed q for reference speed vref. */
export function speedClass(q, vref) {
  const x = vref > 0 ? q / vref : 0;
  let k = 0;
  while (x > SPEED_EDGES[k]) k++;
  return k;
}

/**
 * The stream function and the speed of the chosen frame on a grid of canvas points.
 * `view` = {W, H, S, cam} (canvas size [CSS px], scale [px per length], lab centre);
 * `st` the body's state (X, Y, phi, Ub, Vb, Om). Values inside the hull are the formulas'
 * continuation (streamSegments cuts the lines at the hull), so level lines reach it exactly.
 * Returns {nx, ny, h, psi, speed, out (1 = outside the hull), hull (psi on the hull, body
 * frame), lo, hi (range of psi outside the hull), ellipse (the hull in canvas px)}.
 */
export function sampleGrid(info, st, frame, view, cell = CELL_PX) {
  const { a, b } = info;
  const { W, H, S, cam } = view;
  const nx = Math.max(2, Math.ceil(W / cell) + 1);
  const ny = Math.max(2, Math.ceil(H / cell) + 1);
  const h = cell;
  const N = nx * ny;
  const psi = new Float64Array(N);
  const speed = new Float64Array(N);
  const out = new Uint8Array(N);
  const c = Math.cos(st.phi);
  const s = Math.sin(st.phi);
  const { Ub: U, Vb: V, Om } = st;
  const body = frame === "body";
  const f = new Float64Array(4);
  let lo = Infinity;
  let hi = -Infinity;
  for (let j = 0; j < ny; j++) {
    const Y = cam.y - (j * h - H / 2) / S;
    for (let i = 0; i < nx; i++) {
      const X = cam.x + (i * h - W / 2) / S;
      const dx = X - st.X;
      const dy = Y - st.Y;
      const xi = c * dx + s * dy;
      const eta = -s * dx + c * dy;
      fieldsAt(a, b, U, V, Om, xi, eta, f, true);
      let p = f[1];
      let u = f[2];
      let v = f[3];
      if (body) {
        p += -U * eta + V * xi + 0.5 * Om * (xi * xi + eta * eta);
        u -= U - Om * eta;
        v -= V + Om * xi;
      }
      const k = j * nx + i;
      psi[k] = p;
      speed[k] = Math.hypot(u, v);
      if (!inside(a, b, xi, eta) && Number.isFinite(p)) {
        out[k] = 1;
        if (p < lo) lo = p;
        if (p > hi) hi = p;
      }
    }
  }
  // the body frame's stream function on the hull (a streamline): at the end of the xi axis
  fieldsAt(a, b, U, V, Om, a, 0, f, true);
  const hull = f[1] + V * a + 0.5 * Om * a * a;
  // the hull in canvas px: centre, scale, orientation, semi-axes (to cut lines at it)
  const ellipse = { cx: W / 2 + (st.X - cam.x) * S, cy: H / 2 - (st.Y - cam.y) * S, S, c, s, a, b };
  return { nx, ny, h, psi, speed, out, hull, lo, hi, ellipse };
}

/**
 * The part of the canvas segment (x0, y0)-(x1, y1) outside the hull `e` (from sampleGrid),
 * pushed onto `seg`: none, the segment, a piece, or two pieces (the hull is convex).
 */
export function pushOutside(seg, e, x0, y0, x1, y1) {
  // body-axis coordinates, in semi-axis units, along p(t) = p0 + t (p1 - p0)
  const body = (x, y) => {
    const dx = (x - e.cx) / e.S;
    const dy = -(y - e.cy) / e.S;
    return [(e.c * dx + e.s * dy) / e.a, (-e.s * dx + e.c * dy) / e.b];
  };
  const [u0, v0] = body(x0, y0);
  const [u1, v1] = body(x1, y1);
  const du = u1 - u0;
  const dv = v1 - v0;
  // |p(t)|^2 - 1 = A t^2 + 2 B t + C
  const A = du * du + dv * dv;
  const B = u0 * du + v0 * dv;
  const C = u0 * u0 + v0 * v0 - 1;
  const disc = B * B - A * C;
  if (!(A > 0) || disc <= 0) {
    if (C >= 0) seg.push(x0, y0, x1, y1);
    return;
  }
  const r = Math.sqrt(disc);
  const t0 = (-B - r) / A; // entry
  const t1 = (-B + r) / A; // exit
  if (t0 >= 1 || t1 <= 0) {
    seg.push(x0, y0, x1, y1);
    return;
  }
  const dx = x1 - x0;
  const dy = y1 - y0;
  if (t0 > 0) seg.push(x0, y0, x0 + t0 * dx, y0 + t0 * dy);
  if (t1 < 1) seg.push(x0 + t1 * dx, y0 + t1 * dy, x1, y1);
}

/**
 * Level values of the streamlines: {base, step} (levels base + k step); step 0 = none.
 * Lab frame: 0 (the line to infinity) and steps of the largest |psi| outside the hull
 * over LEVELS.lab; body frame: the hull's value and LEVELS.body steps across the range.
 */
export function streamLevels(grid, frame) {
  const { lo, hi } = grid;
  if (!(hi >= lo) || !Number.isFinite(hi - lo)) return { base: 0, step: 0 };
  if (frame === "body") {
    const step = (hi - lo) / LEVELS.body;
    return { base: grid.hull, step: step > 0 && Number.isFinite(grid.hull) ? step : 0 };
  }
  const m = Math.max(Math.abs(lo), Math.abs(hi));
  const step = m / LEVELS.lab;
  return { base: 0, step: Math.max(step, 0) };
}

/**
 * Level lines of grid.psi at base + k step (marching squares, linear on the cell edges,
 * saddles split by the cell's mean), in canvas px. In a cell the hull passes through, the
 * values inside are the flow's continuation and the pieces are cut exactly at the hull, so
 * the lines reach it and none enters it.
 * Returns one flat array [x0, y0, x1, y1, ...] per speed class (SPEED_EDGES), the class of
 * each segment being that of the cell's mean speed relative to vref.
 */
export function streamSegments(grid, levels, vref) {
  const { nx, ny, h, psi, speed, out } = grid;
  const bins = SPEED_EDGES.map(() => []);
  const cut = [];
  const { base, step } = levels;
  if (!(step > 0)) return bins;
  for (let j = 0; j + 1 < ny; j++) {
    for (let i = 0; i + 1 < nx; i++) {
      const k0 = j * nx + i;
      const k1 = k0 + 1;
      const k2 = k0 + nx + 1;
      const k3 = k0 + nx;
      const outside = out[k0] + out[k1] + out[k2] + out[k3];
      if (outside === 0) continue; // inside the hull
      const v0 = psi[k0];
      const v1 = psi[k1];
      const v2 = psi[k2];
      const v3 = psi[k3];
      const mn = Math.min(v0, v1, v2, v3);
      const mx = Math.max(v0, v1, v2, v3);
      if (!Number.isFinite(mn) || !Number.isFinite(mx)) continue;
      const q0 = Math.ceil((mn - base) / step);
      const q1 = Math.floor((mx - base) / step);
      if (q1 < q0) continue;
      const seg = bins[speedClass(0.25 * (speed[k0] + speed[k1] + speed[k2] + speed[k3]), vref)];
      const x = i * h;
      const y = j * h;
      // a cell the hull passes through: its pieces are cut at the hull
      const dst = outside === 4 ? seg : cut;
      for (let q = q0; q <= q1; q++) cellSegments(dst, base + q * step, v0, v1, v2, v3, x, y, h);
      if (outside < 4) {
        for (let m = 0; m < cut.length; m += 4)
          pushOutside(seg, grid.ellipse, cut[m], cut[m + 1], cut[m + 2], cut[m + 3]);
        cut.length = 0;
      }
    }
  }
  return bins;
}

// corners 0 (x, y), 1 (x + h, y), 2 (x + h, y + h), 3 (x, y + h); edges 0: 0-1, 1: 1-2, 2: 3-2, 3: 0-3
function cellSegments(seg, L, v0, v1, v2, v3, x, y, h) {
  const idx = (v0 > L ? 1 : 0) | (v1 > L ? 2 : 0) | (v2 > L ? 4 : 0) | (v3 > L ? 8 : 0);
  if (idx === 0 || idx === 15) return;
  const ex = (e) => {
    switch (e) {
      case 0:
        return [x + (h * (L - v0)) / (v1 - v0), y];
      case 1:
        return [x + h, y + (h * (L - v1)) / (v2 - v1)];
      case 2:
        return [x + (h * (L - v3)) / (v2 - v3), y + h];
      default:
        return [x, y + (h * (L - v0)) / (v3 - v0)];
    }
  };
  const add = (e0, e1) => {
    const p = ex(e0);
    const r = ex(e1);
    seg.push(p[0], p[1], r[0], r[1]);
  };
  switch (idx) {
    case 1:
    case 14:
      add(0, 3);
      break;
    case 2:
    case 13:
      add(0, 1);
      break;
    case 3:
    case 12:
      add(1, 3);
      break;
    case 4:
    case 11:
      add(1, 2);
      break;
    case 6:
    case 9:
      add(0, 2);
      break;
    case 7:
    case 8:
      add(2, 3);
      break;
    case 5:
    case 10: {
      const centre = 0.25 * (v0 + v1 + v2 + v3) > L;
      // corners 0 and 2 on one side: join them through the centre or not
      if ((idx === 5) === centre) {
        add(0, 1);
        add(2, 3);
      } else {
        add(0, 3);
        add(1, 2);
      }
      break;
    }
    default:
      break;
  }
}

/** The fluid's lab velocity, lab components, at lab point (X, Y) for body state st. */
export function labVelocity(info, st, X, Y, f = new Float64Array(4)) {
  const c = Math.cos(st.phi);
  const s = Math.sin(st.phi);
  const dx = X - st.X;
  const dy = Y - st.Y;
  let xi = c * dx + s * dy;
  let eta = -s * dx + c * dy;
  if (inside(info.a, info.b, xi, eta)) [xi, eta] = ontoHull(info, xi, eta);
  fieldsAt(info.a, info.b, st.Ub, st.Vb, st.Om, xi, eta, f);
  return [c * f[2] - s * f[3], s * f[2] + c * f[3]];
}

/** A body-axis point inside the hull moved out along its ray onto the hull (as core.flow). */
export function ontoHull(info, xi, eta) {
  const q = Math.hypot(xi / info.a, eta / info.b);
  const g = q > 0 ? (1 + 4e-12) / q : 1;
  return q > 0 ? [xi * g, eta * g] : [info.a * (1 + 4e-12), 0];
}

/** Seeded pseudo-random numbers in [0, 1) (tracers are placed the same way every time). */
export function rng(seed) {
  let x = seed >>> 0 || 1;
  return () => {
    x ^= x << 13;
    x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    return x / 4294967296;
  };
}

/**
 * Fluid particles carried by the flow in the lab. Positions X, Y (lab), a short history per
 * particle (its trail, TRAIL points), advanced along the view's simulated time by the
 * classical Runge-Kutta method with steps of at most 1/MAX_STEP_PER_PERIOD period.
 */
export class Tracers {
  static COUNT = 140;
  static TRAIL = 12;
  static STEPS_PER_PERIOD = 240;

  constructor(seed = 21) {
    this.seed = seed;
    this.n = 0;
    this.X = new Float64Array(Tracers.COUNT);
    this.Y = new Float64Array(Tracers.COUNT);
    this.trail = new Float64Array(Tracers.COUNT * Tracers.TRAIL * 2);
    this.len = new Uint8Array(Tracers.COUNT); // points in each trail
    this.s = null; // simulated time of the positions (null: not placed)
    this.steps = 0; // Runge-Kutta steps taken (tests: do the tracers move?)
    this.random = rng(seed);
  }

  /** Forget the particles: they are placed again at the next `sync`. */
  reset() {
    this.s = null;
    this.n = 0;
  }

  /** A random lab point of the view's rectangle outside the hull (state st). */
  place(info, st, box, q) {
    for (let tries = 0; tries < 20; tries++) {
      const X = box.x0 + this.random() * (box.x1 - box.x0);
      const Y = box.y0 + this.random() * (box.y1 - box.y0);
      const c = Math.cos(st.phi);
      const s = Math.sin(st.phi);
      const xi = c * (X - st.X) + s * (Y - st.Y);
      const eta = -s * (X - st.X) + c * (Y - st.Y);
      if (Math.hypot(xi / info.a, eta / info.b) > 1.02) {
        this.X[q] = X;
        this.Y[q] = Y;
        this.len[q] = 0;
        this.push(q);
        return;
      }
    }
    this.X[q] = box.x1;
    this.Y[q] = box.y1;
    this.len[q] = 0;
    this.push(q);
  }

  push(q) {
    const T = Tracers.TRAIL;
    const base = q * T * 2;
    const n = this.len[q];
    if (n === T) this.trail.copyWithin(base, base + 2, base + T * 2);
    const k = n === T ? T - 1 : n;
    this.trail[base + 2 * k] = this.X[q];
    this.trail[base + 2 * k + 1] = this.Y[q];
    if (n < T) this.len[q] = n + 1;
  }

  /**
   * Bring the particles to simulated time s of trajectory D. First call (or after reset,
   * a jump back in time or more than two periods ahead): place them in the view `box`
   * {x0, x1, y0, y1} (lab). Moving
   * forward: carry them with the flow; a particle that leaves the box (with a margin) is
   * placed again inside it. `advance` false (reduced motion): they stay where they are.
   */
  sync(D, info, s, box, advance = true) {
    if (!info.ok || !D.ok) return;
    const period = D.L / Math.max(1, D.periods || 1);
    // placed afresh: at the start, after a jump back, or a jump ahead of more than two
    // periods (too far to carry them there frame by frame)
    const far = this.s !== null && advance && s - this.s > 2 * period;
    if (this.s === null || s < this.s - 1e-12 || this.n === 0 || far) {
      const st = stateAt(D, s);
      this.n = Tracers.COUNT;
      this.random = rng(this.seed);
      for (let q = 0; q < this.n; q++) this.place(info, st, box, q);
      this.s = s;
      return;
    }
    if (!advance || s === this.s) {
      if (!advance) this.s = s;
      return;
    }
    const total = s - this.s;
    const steps = Math.min(400, Math.max(1, Math.ceil((total * Tracers.STEPS_PER_PERIOD) / period)));
    const dt = total / steps;
    const f = new Float64Array(4);
    for (let m = 0; m < steps; m++) {
      const t0 = this.s + m * dt;
      const sa = stateAt(D, t0);
      const sb = stateAt(D, t0 + dt / 2);
      const sc = stateAt(D, t0 + dt);
      for (let q = 0; q < this.n; q++) {
        const X = this.X[q];
        const Y = this.Y[q];
        const k1 = labVelocity(info, sa, X, Y, f);
        const k2 = labVelocity(info, sb, X + 0.5 * dt * k1[0], Y + 0.5 * dt * k1[1], f);
        const k3 = labVelocity(info, sb, X + 0.5 * dt * k2[0], Y + 0.5 * dt * k2[1], f);
        const k4 = labVelocity(info, sc, X + dt * k3[0], Y + dt * k3[1], f);
        let nX = X + (dt / 6) * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
        let nY = Y + (dt / 6) * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
        // a finite step may end inside the hull: back onto it (the exact flow never enters)
        const c = Math.cos(sc.phi);
        const sn = Math.sin(sc.phi);
        const xi = c * (nX - sc.X) + sn * (nY - sc.Y);
        const eta = -sn * (nX - sc.X) + c * (nY - sc.Y);
        if (inside(info.a, info.b, xi, eta)) {
          const [px, py] = ontoHull(info, xi, eta);
          nX = sc.X + c * px - sn * py;
          nY = sc.Y + sn * px + c * py;
        }
        this.X[q] = Number.isFinite(nX) ? nX : X;
        this.Y[q] = Number.isFinite(nY) ? nY : Y;
      }
      this.steps++;
    }
    this.s = s;
    const stEnd = stateAt(D, s);
    const mx = 0.08 * (box.x1 - box.x0);
    const my = 0.08 * (box.y1 - box.y0);
    for (let q = 0; q < this.n; q++) {
      const X = this.X[q];
      const Y = this.Y[q];
      if (X < box.x0 - mx || X > box.x1 + mx || Y < box.y0 - my || Y > box.y1 + my) {
        this.place(info, stEnd, box, q);
      } else this.push(q);
    }
  }
}

const WORDS = {
  lab: [
    "Streamlines seen from the lab: the fluid far away is at rest,",
    "and the lines leave the hull where it pushes fluid away and end on it where it draws fluid in.",
  ],
  body: [
    "Streamlines seen from the body: the fluid streams past the saucer",
    "and the hull is itself a streamline, so no fluid crosses it.",
  ],
  differ: [
    "The two frames show different lines because they differ by the body's own velocity",
    "at each point; the fluid particles are the same.",
  ],
  colour: ["Line colour shows the fluid's speed, from grey (slow) to dark indigo (fast)."],
  stopped: ["The tracer particles are stopped because the page asks for reduced motion."],
  dots: [
    "Dots are fluid particles carried by the flow;",
    "they never enter the hull and move little once the saucer is far away.",
  ],
  outside: [
    "This hull does not hold the actuator's whole path: a robot given by its masses fixes",
    "the added masses of its hull, not where its actuator moves.",
  ],
};

const words = (...keys) => keys.map((k) => WORDS[k].join(" ")).join(" ");

/**
 * What the fluid does, in words, for the canvas's description: "" when the layer is off.
 * `layer` = {on, frame, reducedMotion}.
 */
export function fluidWords(info, layer) {
  if (!layer?.on) return "";
  if (!info.ok) return `Fluid layer on, but no flow is drawn. ${info.text || ""}`.trim();
  const parts = ["Fluid layer on.", words(layer.frame === "body" ? "body" : "lab", "differ", "colour")];
  parts.push(words(layer.reducedMotion ? "stopped" : "dots"));
  if (info.text) parts.push(info.text);
  return parts.join(" ");
}

/**
 * The note under the playback bar while the layer is on: which hull the flow is round (and
 * whether it holds the actuator's path), the frame, and why the two frames differ.
 */
export function flowNote(info, frame) {
  if (!info.ok) return info.text || "";
  const parts = [info.text];
  if (info.actuatorOutside) parts.push(words("outside"));
  parts.push(`Streamlines are seen from the ${frame === "body" ? "body" : "lab"}.`);
  parts.push(
    [
      "Seen from the lab, the fluid far away is at rest and the lines leave and reach the hull;",
      "seen from the body, the fluid streams past and the hull is a streamline.",
      "The pictures differ by the body's own velocity (U \u2212 \u03a9\u03b7, V + \u03a9\u03be)",
      "at each point; the fluid, and its particles (dots), are the same. Colour: the fluid's speed.",
    ].join(" "),
  );
  return parts.filter(Boolean).join(" ");
}
