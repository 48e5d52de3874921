// Trajectory model of the saucer view (pure, no DOM): the samples the kernel sent, angles
// unwrapped, and the rigid motion that maps one loop of whole periods onto the next.
//
// A trajectory `D` is a plain object. `D.ok` is false (with `D.error`, "" for "no data")
// when there is nothing to draw; otherwise it holds the rows (Float64Array, length n) and
//   t0, span, dt   first time, sampled span, mean sample spacing
//   L, periods     looped span: whole periods when the samples cover one, else span
//   m              samples in one loop (those with t - t0 < L)
//   G              rigid motion {c, s, tx, ty} taking the state at t0 to the state at t0 + L
//   dphi, dspin    body and actuator turn over one loop
//   rmax, vmax, x0max   largest |(xi, eta)|, |V*| and |X0| over the samples
//   Ub, Vb, Om, hasFlow the body's velocity in body axes (fluid layer; zeros without it)
// Looping itself (time -> state) is in looping.js.

import { asFloat64 } from "../shared/buffers.js";

const ZERO = (n) => new Float64Array(n);

/** Continuous copy of an angle series: jumps of more than pi are taken as wraps. */
export function unwrapped(row) {
  const out = Float64Array.from(row);
  let offset = 0;
  for (let i = 1; i < out.length; i++) {
    const d = row[i] - row[i - 1];
    if (d > Math.PI) offset -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
    else if (d < -Math.PI) offset += 2 * Math.PI * Math.round(-d / (2 * Math.PI));
    out[i] = row[i] + offset;
  }
  return out;
}

/**
 * Build the trajectory model from the widget's traits.
 *
 * @param {object} data
 * @param {string[]} data.fields  row names (trait `fields`)
 * @param {number} data.nSamples  samples per row (trait `n_samples`)
 * @param {*} data.frames  float64 LE row-major buffer (trait `frames`)
 * @param {number} data.period  period of the gait (trait `period`), simulated time
 * @returns {object} the trajectory `D` (see the top of this file)
 */
export function buildTrajectory({ fields, nSamples, frames, period }) {
  fields = fields || [];
  const n = nSamples | 0;
  if (n < 1 || fields.length === 0) return { ok: false, error: "" };
  const flat = asFloat64(frames);
  if (flat.length !== fields.length * n) {
    return {
      ok: false,
      error: `Trajectory data is inconsistent: ${flat.length} numbers for ${fields.length} rows \u00d7 ${n} samples.`,
    };
  }
  const rows = {};
  fields.forEach((name, r) => {
    rows[name] = flat.subarray(r * n, (r + 1) * n);
  });
  for (const need of ["t", "X", "Y"]) {
    if (!rows[need]) return { ok: false, error: `Trajectory data has no "${need}" row.` };
  }
  const t = rows.t;
  for (let i = 1; i < n; i++) {
    if (!(t[i] > t[i - 1])) return { ok: false, error: "Trajectory time must increase." };
  }
  const D = {
    ok: true,
    n,
    t,
    X: rows.X,
    Y: rows.Y,
    phi: rows.phi ? unwrapped(rows.phi) : ZERO(n),
    spin: rows.spin ? unwrapped(rows.spin) : ZERO(n),
    xi: rows.xi || ZERO(n),
    eta: rows.eta || ZERO(n),
    X0x: rows.X0x || ZERO(n),
    X0y: rows.X0y || ZERO(n),
    Vsx: rows.Vsx || ZERO(n),
    Vsy: rows.Vsy || ZERO(n),
    hasX0: !!(rows.X0x && rows.X0y),
    hasVs: !!(rows.Vsx && rows.Vsy),
    hasActuator: !!(rows.xi && rows.eta),
    // fluid layer: the body's velocity in body axes and its angular velocity (rows Ub, Vb,
    // Omega, saucer_edu.widgets.view.FLOW_FIELDS); unchanged by the rigid motion between loops
    Ub: rows.Ub || ZERO(n),
    Vb: rows.Vb || ZERO(n),
    Om: rows.Omega || ZERO(n),
    hasFlow: !!(rows.Ub && rows.Vb && rows.Omega),
  };
  const t0 = t[0];
  const span = n > 1 ? t[n - 1] - t0 : 0;
  const dt = n > 1 ? span / (n - 1) : 0;
  let L = span;
  let periods = 0;
  if (n > 1 && period > 0 && span + 1.01 * dt >= period) {
    periods = Math.floor((span + 1.01 * dt) / period + 1e-9);
    L = periods * period;
  }
  D.t0 = t0;
  D.span = span;
  D.dt = dt;
  D.L = L; // looped span of simulated time (whole periods when possible)
  D.periods = periods;
  D.epsT = 1e-9 * Math.max(1, Math.abs(t0), span);
  // m = number of samples belonging to one loop: those with t - t0 < L
  let m = n;
  if (n > 1) {
    const tol = 1e-6 * dt;
    while (m > 1 && t[m - 1] - t0 >= L - tol) m--;
  }
  D.m = m;
  // state at t0 + L (sample if present, else inter/extrapolation)
  const end = rawAtTime(D, t0 + L);
  const start = rawAtTime(D, t0);
  const dphi = n > 1 ? end.phi - start.phi : 0;
  D.dphi = dphi;
  D.dspin = n > 1 ? end.spin - start.spin : 0;
  const c = Math.cos(dphi);
  const s = Math.sin(dphi);
  D.G = {
    c,
    s,
    tx: end.X - (c * start.X - s * start.Y),
    ty: end.Y - (s * start.X + c * start.Y),
  };
  D.loopCache = new Map([[0, { c: 1, s: 0, tx: 0, ty: 0, ang: 0 }]]);
  // sizes used by the camera and arrows
  let rmax = 0;
  let vmax = 0;
  let x0max = 0;
  for (let i = 0; i < n; i++) {
    rmax = Math.max(rmax, Math.hypot(D.xi[i], D.eta[i]));
    if (D.hasVs) vmax = Math.max(vmax, Math.hypot(D.Vsx[i], D.Vsy[i]));
    if (D.hasX0) x0max = Math.max(x0max, Math.hypot(D.X0x[i], D.X0y[i]));
  }
  D.rmax = rmax;
  D.vmax = vmax;
  D.x0max = x0max;
  return D;
}

/** Linear inter/extrapolation of the raw (un-looped) samples at absolute time `time`. */
export function rawAtTime(D, time) {
  const { t, n } = D;
  if (n === 1) return sampleRaw(D, 0, 0, 0);
  let lo = 0;
  let hi = n - 1;
  if (time <= t[0]) hi = 1;
  else if (time >= t[n - 1]) lo = n - 2;
  else {
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid;
      else hi = mid;
    }
  }
  const j = Math.min(lo, n - 2);
  const w = (time - t[j]) / (t[j + 1] - t[j]);
  return sampleRaw(D, j, j + 1, w);
}

/** State between samples i and j, weight w of j (0 = sample i). */
export function sampleRaw(D, i, j, w) {
  const lerp = (a) => a[i] + (a[j] - a[i]) * w;
  return {
    X: lerp(D.X),
    Y: lerp(D.Y),
    phi: lerp(D.phi),
    spin: lerp(D.spin),
    xi: lerp(D.xi),
    eta: lerp(D.eta),
    X0x: lerp(D.X0x),
    X0y: lerp(D.X0y),
    Vsx: lerp(D.Vsx),
    Vsy: lerp(D.Vsy),
    Ub: lerp(D.Ub),
    Vb: lerp(D.Vb),
    Om: lerp(D.Om),
  };
}
