// Beyond the paper: the saucer with a linear drag on its hull, the body angle held to the
// gait's (pure; saucer_edu.core.drag, steer="angle").
//
// The hull feels F = -C(phi) Xdot with C = A(phi) diag(c_xi, c_eta) A^T(phi) (lab axes), and
// the total momentum obeys dP/dt = F from P(0) = 0. With phi(tau) prescribed, the body velocity
// (u, v) = K^-1 (A^T P - m x_rel), K = diag(m + M1, m + M2), x_rel = (xi_t - eta phi_t,
// eta_t + xi phi_t), so
//
//   dP/dt = -B(t) P + f(t),   dX/dt = H(t) P + g(t),
//   H = A K^-1 A^T,  B = A D K^-1 A^T,  g = -A K^-1 m x_rel,  f = A D K^-1 m x_rel,
//
// linear with 2 pi / omega periodic coefficients. One period is an affine map
// P_{k+1} = Phi P_k + p, X_{k+1} - X_k = G P_k + q; it is computed once per drag and iterated.
// The method is core.drag.period_maps' (Chebyshev collocation on Lobatto panels, spectrally
// accurate for these smooth coefficients) with 8 panels of degree 16 instead of the core's 32
// of degree 24: the maps then take about 0.6 ms in Node.js, not about 6
// (benchmarks/bench_engine_drag.py), and differ from the core's by less than 1e-13 of their
// size (tests/test_engine_drag.py; from its DOP853 cross-check at rtol 1e-13 by less than 1e-11).

import { repr } from "./pyformat.js";

function valueError(message) {
  const e = new Error(message);
  e.name = "ValueError";
  return e;
}

/** Python's repr of core.LinearDrag (a frozen dataclass of floats). */
export function dragRepr(drag) {
  return `LinearDrag(xi=${repr(drag.xi)}, eta=${repr(drag.eta)}, turn=${repr(drag.turn ?? 0)})`;
}

/** core.drag.LinearDrag: the coefficients checked as the core checks them. */
export function linearDrag(xi, eta, turn = 0.0) {
  const check = (name, x) => {
    if (typeof x !== "number") throw valueError(`${name} must be a real number, got ${repr(x)}`);
    if (!Number.isFinite(x)) throw valueError(`${name} must be finite, got ${repr(x)}`);
    if (x < 0) throw valueError(`${name} must be non-negative, got ${repr(x)}`);
    return x;
  };
  return { xi: check("xi", xi), eta: check("eta", eta), turn: check("turn", turn) };
}

const lobattoCache = new Map();

/**
 * Chebyshev-Lobatto nodes on [-1, 1] (ascending) and the matrix Q taking values at them to the
 * integral from -1 at them (of the interpolating polynomial): core.drag._lobatto.
 *
 * @returns {{x: Float64Array, Q: Float64Array[]}}
 */
export function lobatto(p) {
  if (lobattoCache.has(p)) return lobattoCache.get(p);
  const n = p + 1;
  const x = new Float64Array(n);
  const theta = new Float64Array(n); // x_j = cos(theta_j)
  for (let j = 0; j < n; j++) {
    theta[j] = Math.PI - (Math.PI * j) / p;
    x[j] = -Math.cos((Math.PI * j) / p);
  }
  const T = (k, j) => Math.cos(k * theta[j]);
  const cbar = (k) => (k === 0 || k === p ? 2 : 1);
  // antiderivative of T_k, zero at -1, at node j
  const I = (k, j) => {
    let v;
    let at;
    if (k === 0) {
      v = T(1, j);
      at = -1;
    } else if (k === 1) {
      v = T(2, j) / 4;
      at = 1 / 4;
    } else {
      v = T(k + 1, j) / (2 * (k + 1)) - T(k - 1, j) / (2 * (k - 1));
      const s = k % 2 ? 1 : -1; // T_{k+-1}(-1) = (-1)^(k+1)
      at = s / (2 * (k + 1)) - s / (2 * (k - 1));
    }
    return v - at;
  };
  const Ik = Array.from({ length: n }, (_, k) => Float64Array.from({ length: n }, (_, j) => I(k, j)));
  const Q = [];
  for (let j = 0; j < n; j++) {
    const row = new Float64Array(n);
    for (let l = 0; l < n; l++) {
      let s = 0;
      // coefficient k of the interpolant of the unit vector e_l: 2 T_k(x_l) / (p cbar_k cbar_l)
      for (let k = 0; k < n; k++) s += (Ik[k][j] * 2 * T(k, l)) / (p * cbar(k) * cbar(l));
      row[l] = s;
    }
    Q.push(row);
  }
  const out = { x, Q };
  lobattoCache.set(p, out);
  return out;
}

/** Solve M Y = R in place (M: N x N rows, R: N rows of `c` right sides), partial pivoting. */
function solveInPlace(M, R, N, c) {
  for (let k = 0; k < N; k++) {
    let piv = k;
    let big = Math.abs(M[k][k]);
    for (let i = k + 1; i < N; i++) {
      const a = Math.abs(M[i][k]);
      if (a > big) {
        big = a;
        piv = i;
      }
    }
    if (piv !== k) {
      [M[k], M[piv]] = [M[piv], M[k]];
      [R[k], R[piv]] = [R[piv], R[k]];
    }
    const Mk = M[k];
    const Rk = R[k];
    const inv = 1 / Mk[k];
    for (let i = k + 1; i < N; i++) {
      const Mi = M[i];
      const fct = Mi[k] * inv;
      if (fct === 0) continue;
      for (let j = k + 1; j < N; j++) Mi[j] -= fct * Mk[j];
      const Ri = R[i];
      for (let r = 0; r < c; r++) Ri[r] -= fct * Rk[r];
    }
  }
  for (let k = N - 1; k >= 0; k--) {
    const Mk = M[k];
    const Rk = R[k];
    for (let j = k + 1; j < N; j++) {
      const a = Mk[j];
      if (a === 0) continue;
      const Rj = R[j];
      for (let r = 0; r < c; r++) Rk[r] -= a * Rj[r];
    }
    const inv = 1 / Mk[k];
    for (let r = 0; r < c; r++) Rk[r] *= inv;
  }
}

const mul2 = (a, b) => [
  [a[0][0] * b[0][0] + a[0][1] * b[1][0], a[0][0] * b[0][1] + a[0][1] * b[1][1]],
  [a[1][0] * b[0][0] + a[1][1] * b[1][0], a[1][0] * b[0][1] + a[1][1] * b[1][1]],
];
const apply2 = (a, v) => [a[0][0] * v[0] + a[0][1] * v[1], a[1][0] * v[0] + a[1][1] * v[1]];

/**
 * One period of the heading-held experiment as affine maps (core.drag.period_maps):
 * P_{k+1} = Phi P_k + p, X_{k+1} - X_k = G P_k + q, by collocation on `panels` Lobatto panels
 * of degree `degree` per period.
 *
 * @param {object} robot  js/engine/robot.js
 * @param {object} gait  a gait that prescribes the body angle (zigzag, smooth start, tumbling)
 * @param {number} omega  frequency [rad/s], > 0
 * @param {{xi: number, eta: number}} drag  c_xi, c_eta [kg/(m s)]
 * @returns {{Phi: number[][], p: number[], G: number[][], q: number[]}}
 */
export function periodMaps(robot, gait, omega, drag, panels = 8, degree = 16) {
  if (!(Number.isFinite(omega) && omega > 0)) throw valueError(`omega must be positive, got ${repr(omega)}`);
  const { x, Q } = lobatto(degree);
  const n = degree + 1;
  const N = 2 * n;
  const h = (2 * Math.PI) / omega / panels;
  const hh = h / 2;
  const k1 = 1 / (robot.m + robot.M1);
  const k2 = 1 / (robot.m + robot.M2);
  const m = robot.m;
  const D0 = drag.xi;
  const D1 = drag.eta;
  const wts = Q[n - 1].map((w) => w * hh); // Clenshaw-Curtis
  const B = [new Float64Array(n), new Float64Array(n), new Float64Array(n), new Float64Array(n)];
  const H = [new Float64Array(n), new Float64Array(n), new Float64Array(n), new Float64Array(n)];
  const f = [new Float64Array(n), new Float64Array(n)];
  const g = [new Float64Array(n), new Float64Array(n)];
  const M = Array.from({ length: N }, () => new Float64Array(N));
  const R = Array.from({ length: N }, () => new Float64Array(3));
  let Phi = [
    [1, 0],
    [0, 1],
  ];
  let p = [0, 0];
  let G = [
    [0, 0],
    [0, 0],
  ];
  let q = [0, 0];
  for (let k = 0; k < panels; k++) {
    for (let i = 0; i < n; i++) {
      const t = (k + (x[i] + 1) / 2) * h;
      const tau = omega * t;
      const phi = gait.phi(tau);
      const phiT = omega * gait.phiTau(tau);
      const xi = gait.xi(tau);
      const eta = gait.eta(tau);
      const xiT = omega * gait.xiTau(tau);
      const etaT = omega * gait.etaTau(tau);
      const c = Math.cos(phi);
      const s = Math.sin(phi);
      // AK = A K^-1; H = AK A^T; B = AK D A^T
      const a00 = c * k1;
      const a01 = -s * k2;
      const a10 = s * k1;
      const a11 = c * k2;
      H[0][i] = a00 * c + a01 * -s;
      H[1][i] = a00 * s + a01 * c;
      H[2][i] = a10 * c + a11 * -s;
      H[3][i] = a10 * s + a11 * c;
      B[0][i] = a00 * D0 * c + a01 * D1 * -s;
      B[1][i] = a00 * D0 * s + a01 * D1 * c;
      B[2][i] = a10 * D0 * c + a11 * D1 * -s;
      B[3][i] = a10 * D0 * s + a11 * D1 * c;
      const w0 = m * (xiT - eta * phiT);
      const w1 = m * (etaT + xi * phiT);
      g[0][i] = -(a00 * w0 + a01 * w1);
      g[1][i] = -(a10 * w0 + a11 * w1);
      f[0][i] = a00 * D0 * w0 + a01 * D1 * w1;
      f[1][i] = a10 * D0 * w0 + a11 * D1 * w1;
    }
    // P_j = P0 + (h/2) sum_l Q_jl (-B_l P_l + f_l): one linear solve, three right sides
    for (let j = 0; j < n; j++) {
      const Qj = Q[j];
      const top = M[j];
      const bot = M[n + j];
      let qf0 = 0;
      let qf1 = 0;
      for (let l = 0; l < n; l++) {
        const a = hh * Qj[l];
        top[l] = a * B[0][l];
        top[n + l] = a * B[1][l];
        bot[l] = a * B[2][l];
        bot[n + l] = a * B[3][l];
        qf0 += Qj[l] * f[0][l];
        qf1 += Qj[l] * f[1][l];
      }
      top[j] += 1;
      bot[n + j] += 1;
      R[j][0] = 1;
      R[j][1] = 0;
      R[j][2] = hh * qf0;
      R[n + j][0] = 0;
      R[n + j][1] = 1;
      R[n + j][2] = hh * qf1;
    }
    solveInPlace(M, R, N, 3);
    const Px = R.slice(0, n);
    const Py = R.slice(n);
    const phiK = [
      [Px[n - 1][0], Px[n - 1][1]],
      [Py[n - 1][0], Py[n - 1][1]],
    ];
    const pK = [Px[n - 1][2], Py[n - 1][2]];
    const dX = [
      [0, 0, 0],
      [0, 0, 0],
    ];
    let kap0 = 0;
    let kap1 = 0;
    for (let l = 0; l < n; l++) {
      const w = wts[l];
      for (let c = 0; c < 3; c++) {
        dX[0][c] += w * (H[0][l] * Px[l][c] + H[1][l] * Py[l][c]);
        dX[1][c] += w * (H[2][l] * Px[l][c] + H[3][l] * Py[l][c]);
      }
      kap0 += w * g[0][l];
      kap1 += w * g[1][l];
    }
    const gam = [
      [dX[0][0], dX[0][1]],
      [dX[1][0], dX[1][1]],
    ];
    const kap = [dX[0][2] + kap0, dX[1][2] + kap1];
    const gP = mul2(gam, Phi);
    G = [
      [G[0][0] + gP[0][0], G[0][1] + gP[0][1]],
      [G[1][0] + gP[1][0], G[1][1] + gP[1][1]],
    ];
    const gp = apply2(gam, p);
    q = [q[0] + gp[0] + kap[0], q[1] + gp[1] + kap[1]];
    const pp = apply2(phiK, p);
    Phi = mul2(phiK, Phi);
    p = [pp[0] + pK[0], pp[1] + pK[1]];
  }
  return { Phi, p, G, q };
}

/** Largest |eigenvalue| of a real 2 x 2 matrix. */
function spectralRadius2(a) {
  const tr = a[0][0] + a[1][1];
  const det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  const disc = (tr * tr) / 4 - det;
  if (disc < 0) return Math.sqrt(det);
  const r = Math.sqrt(disc);
  return Math.max(Math.abs(tr / 2 + r), Math.abs(tr / 2 - r));
}

/**
 * Mean velocity over each period from rest (core.drag.mean_velocity_per_period), from the
 * period maps `maps` (periodMaps) of frequency omega: [[Vx, Vy], ...] [m/s].
 */
export function meanVelocityPerPeriod(maps, omega, periods) {
  const notInt = typeof periods !== "number" || !Number.isInteger(periods);
  if (notInt || periods < 1) throw valueError(`periods must be a positive integer, got ${repr(periods)}`);
  if (periods > 100000) throw valueError(`periods must be at most 100000, got ${repr(periods)}`);
  const { Phi, p, G, q } = maps;
  const T = (2 * Math.PI) / omega;
  let P = [0, 0];
  const out = [];
  for (let k = 0; k < periods; k++) {
    const gp = apply2(G, P);
    out.push([(gp[0] + q[0]) / T, (gp[1] + q[1]) / T]);
    const pp = apply2(Phi, P);
    P = [pp[0] + p[0], pp[1] + p[1]];
  }
  return out;
}

/**
 * Mean velocity of the periodic state reached after long times (core.drag.steady_mean_velocity)
 * from the period maps: (G P* + q) / T with P* = (I - Phi)^-1 p [m/s]. ValueError (the core's
 * messages) without drag or when the map does not damp the momentum in every direction.
 */
export function steadyMeanVelocity(maps, omega, drag) {
  if (drag.xi + drag.eta === 0) {
    throw valueError(`drag must have c_xi + c_eta > 0 for a steady state, got ${dragRepr(drag)}`);
  }
  const { Phi, p, G, q } = maps;
  if (spectralRadius2(Phi) > 1 - 1e-9) {
    throw valueError(
      `drag=${dragRepr(drag)} does not damp the momentum in every direction along ` +
        "this gait, so there is no unique steady state",
    );
  }
  const a = 1 - Phi[0][0];
  const b = -Phi[0][1];
  const c = -Phi[1][0];
  const d = 1 - Phi[1][1];
  const det = a * d - b * c;
  const P = [(d * p[0] - b * p[1]) / det, (a * p[1] - c * p[0]) / det];
  const gp = apply2(G, P);
  const T = (2 * Math.PI) / omega;
  return [(gp[0] + q[0]) / T, (gp[1] + q[1]) / T];
}
