// Body and actuator motion from zero momentum and angular momentum (pure): the trajectory
// of an exact gait (saucer_edu.core.exact_trajectory) and the forward integration of the
// equations of motion (saucer_edu.core.simulate, method "chebyshev").

import * as kin from "./kinematics.js";
import { cheb, chebCumint, chebInterp, chebTail, periodicIntegral } from "./quadrature.js";

function linspace(a, b, n) {
  // numpy.linspace: start + step * i, the last point exactly b
  const out = new Float64Array(n);
  const step = (b - a) / (n - 1);
  for (let i = 0; i < n; i++) out[i] = a + i * step;
  if (n > 1) out[n - 1] = b;
  return out;
}

export { linspace };

/**
 * Trajectory of an exact gait from its closed forms plus spectral quadrature
 * (X = X0(t) - X0(0) + integral of V*; spin = integral of sigma).
 *
 * @returns {Object<string, Float64Array>} t, tau, X, Y, phi, xi, eta, sigma, spin, X0, Y0,
 *   U_star, V_star (and duration)
 */
export function exactTrajectory(robot, gait, omega, periods, samples) {
  const w = omega;
  const t = linspace(0, (periods * 2 * Math.PI) / w, samples);
  const n = samples;
  const tau = new Float64Array(n);
  for (let i = 0; i < n; i++) tau[i] = w * t[i];
  const cols = {};
  for (const k of ["phi", "xi", "eta", "sigma", "X0", "Y0", "U_star", "V_star"])
    cols[k] = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const s = tau[i];
    const phi = gait.phi(s);
    const xi = gait.xi(s);
    const eta = gait.eta(s);
    cols.phi[i] = phi;
    cols.xi[i] = xi;
    cols.eta[i] = eta;
    cols.sigma[i] = gait.sigma(robot, s, w);
    const [x0, y0] = kin.inertialDisplacement(robot, phi, xi, eta);
    cols.X0[i] = x0;
    cols.Y0[i] = y0;
    const [us, vs] = kin.activeVelocity(robot, phi, w * gait.xiTau(s), w * gait.etaTau(s));
    cols.U_star[i] = us;
    cols.V_star[i] = vs;
  }
  const periodic = (g) => {
    const U = new Float64Array(g.length);
    const V = new Float64Array(g.length);
    const S = new Float64Array(g.length);
    for (let i = 0; i < g.length; i++) {
      const [a, b] = kin.activeVelocity(robot, gait.phi(g[i]), w * gait.xiTau(g[i]), w * gait.etaTau(g[i]));
      U[i] = a;
      V[i] = b;
      S[i] = gait.sigma(robot, g[i], w);
    }
    return [U, V, S];
  };
  const { integral } = periodicIntegral(periodic, tau);
  const [sx, sy] = kin.inertialDisplacement(robot, gait.phi0, gait.xi(0), gait.eta(0));
  const X = new Float64Array(n);
  const Y = new Float64Array(n);
  const spin = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    X[i] = cols.X0[i] - sx + integral[0][i] / w;
    Y[i] = cols.Y0[i] - sy + integral[1][i] / w;
    spin[i] = integral[2][i] / w;
  }
  return { t, tau, X, Y, spin, ...cols, duration: t[n - 1] - t[0], omega: w };
}

/** Mean centroid velocity (X(end) - X(0)) / duration of a trajectory [m/s]. */
export function trajectoryMeanVelocity(tr) {
  const n = tr.X.length;
  return [(tr.X[n - 1] - tr.X[0]) / tr.duration, (tr.Y[n - 1] - tr.Y[0]) / tr.duration];
}

/**
 * Integrate the equations of motion for the controls of `gait` (the core's default
 * Chebyshev method: phi, then X, by spectral cumulative quadrature on Chebyshev panels of
 * degree 32, four panels a period, doubled until the Chebyshev tails are below rtol).
 *
 * @returns {{t: Float64Array, X: Float64Array, Y: Float64Array, phi: Float64Array,
 *   spin: Float64Array, panels: number, tail: number}}
 */
export function simulate(
  robot,
  gait,
  omega,
  periods = 1,
  samples = null,
  rtol = 1e-12,
  degree = 32,
  maxPanels = 8192,
) {
  const w = omega;
  const nOut = samples === null ? Math.floor(200 * periods) + 1 : samples;
  const tEnd = (periods * 2 * Math.PI) / w;
  const tOut = linspace(0, tEnd, nOut);
  const tol = Math.max(rtol, 1e-15);
  const { x, Vinv, Q, w: bw } = cheb(degree);
  const T = (2 * Math.PI) / w;
  let n = Math.max(2, Math.ceil(((4 * tEnd) / T) * (1 - 1e-12)));
  let h;
  let Om;
  let phi;
  let U;
  let V;
  let sig;
  let tail;
  while (true) {
    h = tEnd / n;
    Om = [];
    U = [];
    V = [];
    sig = [];
    const ctl = [];
    let omRef = 0;
    let uvRef = 0;
    for (let p = 0; p < n; p++) {
      const om = new Float64Array(degree + 1);
      const sg = new Float64Array(degree + 1);
      const c = [];
      for (let j = 0; j <= degree; j++) {
        const tn = (p + (x[j] + 1) / 2) * h;
        const s = w * tn;
        const xi = gait.xi(s);
        const eta = gait.eta(s);
        const xiT = w * gait.xiTau(s);
        const etaT = w * gait.etaTau(s);
        const sigma = gait.sigma(robot, s, w);
        om[j] = kin.bodyRate(robot, xi, eta, xiT, etaT, sigma);
        sg[j] = sigma;
        c.push([xi, eta, xiT, etaT]);
        omRef = Math.max(
          omRef,
          (Math.abs(robot.delta1 * xiT * eta) +
            Math.abs(robot.delta2 * xi * etaT) +
            robot.j * Math.abs(sigma)) /
            robot.J,
        );
        uvRef = Math.max(
          uvRef,
          Math.abs(xiT) + Math.abs(etaT) + Math.abs(om[j]) * (Math.abs(xi) + Math.abs(eta)),
        );
      }
      Om.push(om);
      sig.push(sg);
      ctl.push(c);
    }
    phi = chebCumint(Om, Q, h, gait.phi0);
    for (let p = 0; p < n; p++) {
      const u = new Float64Array(degree + 1);
      const v = new Float64Array(degree + 1);
      for (let j = 0; j <= degree; j++) {
        const [xi, eta, xiT, etaT] = ctl[p][j];
        const [a, b] = kin.labVelocity(robot, phi[p][j], xi, eta, xiT, etaT, Om[p][j]);
        u[j] = a;
        v[j] = b;
      }
      U.push(u);
      V.push(v);
    }
    tail = Math.max(
      chebTail(Om, Vinv, 1e-3 * omRef),
      chebTail(U, Vinv, 1e-3 * uvRef),
      chebTail(V, Vinv, 1e-3 * uvRef),
      chebTail(sig, Vinv),
    );
    if (tail <= tol || 2 * n > maxPanels) break;
    n *= 2;
  }
  const X = chebCumint(U, Q, h);
  const Y = chebCumint(V, Q, h);
  const spin = chebCumint(sig, Q, h);
  const out = {
    t: tOut,
    X: new Float64Array(nOut),
    Y: new Float64Array(nOut),
    phi: new Float64Array(nOut),
    spin: new Float64Array(nOut),
    panels: n,
    tail,
  };
  for (let i = 0; i < nOut; i++) {
    const panel = Math.min(Math.trunc(tOut[i] / h), n - 1);
    const s = (2 * (tOut[i] - panel * h)) / h - 1;
    out.X[i] = chebInterp(X[panel], x, bw, s);
    out.Y[i] = chebInterp(Y[panel], x, bw, s);
    out.phi[i] = chebInterp(phi[panel], x, bw, s);
    out.spin[i] = chebInterp(spin[panel], x, bw, s);
  }
  out.duration = tOut[nOut - 1] - tOut[0];
  return out;
}
