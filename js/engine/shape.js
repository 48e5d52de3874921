// Shape space and the area rule (pure; saucer_edu.core.shape_space): the loop
// (phi(tau), zeta(tau)) of a rail gait, the displacement per period as a line integral
// around it, the region it encloses (winding numbers on a grid) and the field over it.

import { linspace } from "./motion.js";

/** Mean over one period of a smooth periodic f(tau) (k values), trapezoidal rule on a grid
 * doubled from 64 points until two grids agree to 1e-15 of `scale`. */
function periodicMean(f, k, scale) {
  const mean = (n) => {
    const acc = new Float64Array(k);
    for (let i = 0; i < n; i++) {
      const v = f((2 * Math.PI * i) / n);
      for (let q = 0; q < k; q++) acc[q] += v[q];
    }
    for (let q = 0; q < k; q++) acc[q] /= n;
    return acc;
  };
  let n = 64;
  let prev = mean(n);
  while (true) {
    n *= 2;
    const cur = mean(n);
    let d = 0;
    for (let q = 0; q < k; q++) d = Math.max(d, Math.abs(cur[q] - prev[q]));
    if (d <= 1e-15 * Math.max(scale, 1e-300)) return cur;
    if (n >= 1 << 15) throw new Error(`periodic quadrature did not converge on ${n} points`);
    prev = cur;
  }
}

function amplitude(g) {
  let s = 0;
  for (const c of Object.values(g.a)) s += Math.abs(c);
  for (const c of Object.values(g.b)) s += Math.abs(c);
  return s;
}

/** One period of the loop, `samples` points uniform in tau, the last repeating the first. */
export function shapeLoop(g, samples = 257) {
  const tau = linspace(0, 2 * Math.PI, samples);
  const phi = new Float64Array(samples);
  const zeta = new Float64Array(samples);
  for (let i = 0; i < samples; i++) {
    phi[i] = g.phi(tau[i]);
    zeta[i] = g.zeta(tau[i]);
  }
  phi[samples - 1] = phi[0];
  zeta[samples - 1] = zeta[0];
  return { tau, phi, zeta };
}

/** Displacement over one period, Lambda times the loop integral of F(phi) d zeta [m]. */
export function displacementLineIntegral(robot, g) {
  const psi = g.psi;
  const m = periodicMean(
    (t) => {
      const d = psi - g.phi(t);
      const zt = g.zetaTau(t);
      return [Math.cos(d) * zt, -Math.sin(d) * zt];
    },
    2,
    amplitude(g),
  );
  return [2 * Math.PI * robot.Lambda * m[0], 2 * Math.PI * robot.Lambda * m[1]];
}

/** Displacement of the centroid over one period, any gait of the app [m]. */
export function displacementPerPeriod(robot, g, omega) {
  if (g.kind === "tumbling") {
    const v = g.meanVelocity(robot, omega);
    const T = (2 * Math.PI) / omega;
    return [v[0] * T, v[1] * T];
  }
  return displacementLineIntegral(robot, g);
}

/** Crossings of the closed polygon (x, y) with the line zeta = row (half-open rule):
 * [cut, sign] pairs, cut = where the edge crosses less the on-edge tolerance. */
function edgeCuts(x, y, row, tol) {
  const out = [];
  const n = x.length;
  for (let e = 0; e < n; e++) {
    const ax = x[e];
    const ay = y[e];
    const bx = x[(e + 1) % n];
    const by = y[(e + 1) % n];
    const up = ay <= row && by > row;
    const down = ay > row && by <= row;
    if (!up && !down) continue;
    const xc = ax + ((row - ay) * (bx - ax)) / (by - ay);
    const cut = xc - (tol * Math.hypot(bx - ax, by - ay)) / Math.abs(by - ay);
    out.push([cut, up ? 1 : -1]);
  }
  return out;
}

function ptp(a) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of a) {
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  return hi - lo;
}

/**
 * The region the loop encloses on an n_phi x n_zeta grid of cell centres (the loop's box
 * widened by `margin` each side) and the field Lambda e(phi) = Lambda (sin(psi - phi),
 * cos(psi - phi)) at each grid angle.
 *
 * @returns {{phi: Float64Array, zeta: Float64Array, winding: Int32Array, field: Float64Array[],
 *   cell_area: number}} winding is row-major (n_zeta rows of n_phi)
 */
export function shapeSpaceField(robot, g, nPhi = 96, nZeta = 96, samples = 1025, margin = 0.08) {
  const loop = shapeLoop(g, samples);
  const span = (a) => {
    let lo = Infinity;
    let hi = -Infinity;
    for (const v of a) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    const pad = hi > lo ? margin * (hi - lo) : Math.max(Math.abs(lo), 1.0) * 0.1;
    return [lo - pad, hi + pad];
  };
  const [x0, x1] = span(loop.phi);
  const [y0, y1] = span(loop.zeta);
  const hx = (x1 - x0) / nPhi;
  const hy = (y1 - y0) / nZeta;
  const phi = new Float64Array(nPhi);
  const zeta = new Float64Array(nZeta);
  for (let i = 0; i < nPhi; i++) phi[i] = x0 + hx * (i + 0.5);
  for (let i = 0; i < nZeta; i++) zeta[i] = y0 + hy * (i + 0.5);
  const px = loop.phi.subarray(0, samples - 1);
  const py = loop.zeta.subarray(0, samples - 1);
  const tol = 1e-9 * Math.max(ptp(px), ptp(py), 1e-300);
  const winding = new Int32Array(nZeta * nPhi);
  for (let r = 0; r < nZeta; r++) {
    const acc = new Int32Array(nPhi + 1);
    for (const [cut, sign] of edgeCuts(px, py, zeta[r], tol)) {
      // searchsorted(phi, cut, "left"): the number of grid angles below cut
      let lo = 0;
      let hi = nPhi;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (phi[mid] < cut) lo = mid + 1;
        else hi = mid;
      }
      acc[lo] += sign;
    }
    // a point counts the crossings at or right of it: suffix sums, shifted by one
    let s = 0;
    for (let i = nPhi; i >= 1; i--) {
      s += acc[i];
      winding[r * nPhi + i - 1] = s;
    }
  }
  const f0 = new Float64Array(nPhi);
  const f1 = new Float64Array(nPhi);
  for (let i = 0; i < nPhi; i++) {
    const d = g.psi - phi[i];
    f0[i] = robot.Lambda * Math.sin(d);
    f1[i] = robot.Lambda * Math.cos(d);
  }
  return { phi, zeta, winding, field: [f0, f1], cell_area: hx * hy };
}
