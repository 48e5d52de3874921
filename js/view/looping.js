// Seamless looping of the saucer view (pure, no DOM). Simulated time s >= 0 (from t0)
// runs on past the sampled span: loop k is loop 0 moved by the rigid motion G^k the body
// made during k loops, so the picture never jumps back.

import { sampleRaw } from "./trajectory.js";

/** Rigid motion G^k mapping loop 0 onto loop k: p -> R(k dphi) p + T_k (cached on D). */
export function loopTransform(D, k) {
  const cache = D.loopCache;
  if (cache.has(k)) return cache.get(k);
  const { c, s, tx, ty } = D.G;
  let kk = k > 0 ? k - 1 : k + 1;
  while (!cache.has(kk)) kk += k > 0 ? -1 : 1;
  let cur = cache.get(kk);
  while (kk !== k) {
    if (k > kk) {
      // G o G^kk
      cur = {
        c: c * cur.c - s * cur.s,
        s: s * cur.c + c * cur.s,
        tx: c * cur.tx - s * cur.ty + tx,
        ty: s * cur.tx + c * cur.ty + ty,
        ang: cur.ang + D.dphi,
      };
      kk++;
    } else {
      // G^-1 o G^kk : p -> R^-1 (p - T)
      const ux = cur.tx - tx;
      const uy = cur.ty - ty;
      cur = {
        c: c * cur.c + s * cur.s,
        s: c * cur.s - s * cur.c,
        tx: c * ux + s * uy,
        ty: -s * ux + c * uy,
        ang: cur.ang - D.dphi,
      };
      kk--;
    }
    if (cache.size < 100000) cache.set(kk, cur);
  }
  return cur;
}

/**
 * Split simulated time s (>= 0, from t0) into loop number k, time within the loop tau
 * and j, the last sample of the loop at or before tau.
 */
export function locate(D, s) {
  if (!(D.L > 0)) return { k: 0, tau: 0, j: 0 };
  const k = Math.floor((s + D.epsT) / D.L);
  let tau = s - k * D.L;
  if (tau < 0) tau = 0;
  // largest j < m with t[j] - t0 <= tau (+eps)
  const time = D.t0 + tau + D.epsT;
  let lo = 0;
  let hi = D.m; // exclusive
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (D.t[mid] <= time) lo = mid;
    else hi = mid;
  }
  return { k, tau, j: lo };
}

/** Full lab-frame state at simulated time s, with its k, tau, j and s. */
export function stateAt(D, s) {
  const { k, tau, j } = locate(D, s);
  let st;
  if (D.n === 1 || !(D.L > 0)) st = sampleRaw(D, 0, 0, 0);
  else if (j < D.m - 1) {
    const w = (D.t0 + tau - D.t[j]) / (D.t[j + 1] - D.t[j]);
    st = sampleRaw(D, j, j + 1, w);
  } else {
    // between the last sample of the loop and the first sample of the next loop
    const a = sampleRaw(D, j, j, 0);
    const b = sampleRaw(D, 0, 0, 0);
    const G = D.G;
    const bx = G.c * b.X - G.s * b.Y + G.tx;
    const by = G.s * b.X + G.c * b.Y + G.ty;
    const rot = (x, y) => [G.c * x - G.s * y, G.s * x + G.c * y];
    const [b0x, b0y] = rot(b.X0x, b.X0y);
    const [bvx, bvy] = rot(b.Vsx, b.Vsy);
    const tj = D.t[j] - D.t0;
    const w = D.L > tj ? Math.min(1, Math.max(0, (tau - tj) / (D.L - tj))) : 0;
    const L = (p, q) => p + (q - p) * w;
    st = {
      X: L(a.X, bx),
      Y: L(a.Y, by),
      phi: L(a.phi, b.phi + D.dphi),
      spin: L(a.spin, b.spin + D.dspin),
      xi: L(a.xi, b.xi),
      eta: L(a.eta, b.eta),
      X0x: L(a.X0x, b0x),
      X0y: L(a.X0y, b0y),
      Vsx: L(a.Vsx, bvx),
      Vsy: L(a.Vsy, bvy),
      Ub: L(a.Ub, b.Ub), // body axes: the same in every loop
      Vb: L(a.Vb, b.Vb),
      Om: L(a.Om, b.Om),
    };
  }
  if (k !== 0) {
    const T = loopTransform(D, k);
    const x = st.X;
    const y = st.Y;
    st.X = T.c * x - T.s * y + T.tx;
    st.Y = T.s * x + T.c * y + T.ty;
    const rx = (vx, vy) => [T.c * vx - T.s * vy, T.s * vx + T.c * vy];
    [st.X0x, st.X0y] = rx(st.X0x, st.X0y);
    [st.Vsx, st.Vsy] = rx(st.Vsx, st.Vsy);
    st.phi += k * D.dphi;
    st.spin += k * D.dspin;
  }
  st.k = k;
  st.tau = tau;
  st.j = j;
  st.s = s;
  return st;
}

/**
 * Simulated time of the next (dir > 0) or previous (dir < 0) sample from s, across loop
 * boundaries; a step back from between two samples lands on the earlier one. Never < 0.
 * Returns null when there is nothing to step through.
 */
export function stepTime(D, s, dir) {
  if (!D.ok || !(D.L > 0)) return null;
  const { k, tau, j } = locate(D, s);
  const tj = D.t[j] - D.t0;
  if (dir > 0) {
    if (j + 1 < D.m) return k * D.L + (D.t[j + 1] - D.t0);
    return (k + 1) * D.L;
  }
  if (tau > tj + D.epsT * 10) return k * D.L + tj;
  if (j > 0) return k * D.L + (D.t[j - 1] - D.t0);
  if (k > 0) return (k - 1) * D.L + (D.t[D.m - 1] - D.t0);
  return 0;
}
