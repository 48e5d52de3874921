// Quadratures of the core, in the browser (pure): the spectral integral of periodic
// functions (saucer_edu.core.trajectory.periodic_integral), Chebyshev panels with
// Clenshaw-Curtis cumulative quadrature (saucer_edu.core.simulate) and composite
// Gauss-Legendre means (saucer_edu.core.energy).

/** In-place radix-2 complex FFT (forward, e^{-i...}); n a power of two. */
export function fft(re, im) {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      [re[i], re[j]] = [re[j], re[i]];
      [im[i], im[j]] = [im[j], im[i]];
    }
  }
  for (let len = 2; len <= n; len <<= 1) {
    const half = len >> 1;
    for (let k = 0; k < half; k++) {
      const ang = (-2 * Math.PI * k) / len;
      const wr = Math.cos(ang);
      const wi = Math.sin(ang);
      for (let i = k; i < n; i += len) {
        const j = i + half;
        const xr = re[j] * wr - im[j] * wi;
        const xi = re[j] * wi + im[j] * wr;
        re[j] = re[i] - xr;
        im[j] = im[i] - xi;
        re[i] += xr;
        im[i] += xi;
      }
    }
  }
}

/** Samples per period if t is 2 pi j / per for j = 0, 1, ... (else null). */
function uniformPerPeriod(t) {
  if (t.length < 3 || t[0] !== 0) return null;
  const h = t[1] - t[0];
  const per = (2 * Math.PI) / h;
  const p = Math.round(per);
  if (p < 4 || Math.abs(per - p) > 1e-9 * p) return null;
  let dev = 0;
  for (let i = 0; i < t.length; i++) dev = Math.max(dev, Math.abs(t[i] - h * i));
  if (dev > 1e-12 * Math.max(1, t[t.length - 1])) return null;
  return p;
}

/**
 * Integrals from 0 to tau of 2 pi-periodic functions (FFT on a grid doubled until the upper
 * quarter of the spectrum is below `tol`, then the series integrated term by term).
 *
 * @param {(grid: Float64Array) => Float64Array[]} f  values of k functions on a grid
 * @param {Float64Array} tau  where to evaluate [rad]
 * @returns {{integral: Float64Array[], mean: number[], grid: number, tail: number}}
 */
export function periodicIntegral(f, tau, n0 = 64, nMax = 1 << 14, tol = 1e-14) {
  let n = n0;
  let spec;
  let tail;
  while (true) {
    const grid = new Float64Array(n);
    for (let i = 0; i < n; i++) grid[i] = (2 * Math.PI * i) / n;
    const F = f(grid);
    spec = F.map((row) => {
      const re = Float64Array.from(row);
      const im = new Float64Array(n);
      fft(re, im);
      const h = n / 2 + 1;
      const cr = new Float64Array(h);
      const ci = new Float64Array(h);
      for (let k = 0; k < h; k++) {
        cr[k] = re[k] / n;
        ci[k] = im[k] / n;
      }
      return [cr, ci];
    });
    let scale = 1e-300;
    let top = 0;
    const lo = 3 * (n >> 3);
    for (const [cr, ci] of spec) {
      for (let k = 0; k < cr.length; k++) {
        const a = Math.hypot(cr[k], ci[k]);
        if (a > scale) scale = a;
        if (k >= lo && a > top) top = a;
      }
    }
    tail = top / scale;
    if (tail <= tol || n >= nMax) break;
    n *= 2;
  }
  const kmax = 3 * (n >> 3);
  const m = tau.length;
  const per = uniformPerPeriod(tau);
  const count = per !== null && per > 2 * kmax ? Math.min(per, m) : m;
  const integral = [];
  const mean = [];
  for (const [cr, ci] of spec) {
    // coef_k = 2 c_k / (i k): Re[coef (e^{ik tau} - 1)]
    const ar = new Float64Array(kmax);
    const ai = new Float64Array(kmax);
    let sumRe = 0;
    for (let k = 1; k < kmax; k++) {
      ar[k] = (2 * ci[k]) / k;
      ai[k] = (-2 * cr[k]) / k;
      sumRe += ar[k];
    }
    const osc = new Float64Array(count);
    for (let i = 0; i < count; i++) {
      const t = tau[i];
      const c1 = Math.cos(t);
      const s1 = Math.sin(t);
      let zr = c1;
      let zi = s1;
      let acc = 0;
      for (let k = 1; k < kmax; k++) {
        acc += ar[k] * zr - ai[k] * zi;
        const nr = zr * c1 - zi * s1;
        zi = zr * s1 + zi * c1;
        zr = nr;
      }
      osc[i] = acc - sumRe;
    }
    const mu = cr[0];
    const out = new Float64Array(m);
    for (let i = 0; i < m; i++) out[i] = mu * tau[i] + osc[i % count];
    integral.push(out);
    mean.push(mu);
  }
  return { integral, mean, grid: n, tail };
}

// ---- Chebyshev panels ----------------------------------------------------------------

const chebCache = new Map();

/** Chebyshev-Lobatto nodes on [-1, 1] (ascending), value -> coefficient matrix, cumulative
 * integral matrix (values -> integral from -1 at the nodes), barycentric weights. */
export function cheb(p) {
  if (chebCache.has(p)) return chebCache.get(p);
  const x = new Float64Array(p + 1);
  const theta = new Float64Array(p + 1);
  for (let j = 0; j <= p; j++) {
    theta[j] = Math.PI - (Math.PI * j) / p; // x_j = cos(theta_j) = -cos(pi j / p)
    x[j] = -Math.cos((Math.PI * j) / p);
  }
  const T = (k, j) => Math.cos(k * theta[j]);
  // Vinv[k][j]: coefficient k from the value at node j (discrete orthogonality)
  const Vinv = [];
  for (let k = 0; k <= p; k++) {
    const row = new Float64Array(p + 1);
    const gk = k === 0 || k === p ? 2 : 1;
    for (let j = 0; j <= p; j++) {
      const hj = j === 0 || j === p ? 0.5 : 1;
      row[j] = ((2 / p) * hj * T(k, j)) / gk;
    }
    Vinv.push(row);
  }
  // Iv[j][k] = integral of T_k from -1 to x_j
  const Tn = (n, j) => Math.cos(n * theta[j]);
  const Iv = [];
  for (let j = 0; j <= p; j++) {
    const row = new Float64Array(p + 1);
    for (let k = 0; k <= p; k++) {
      if (k === 0) row[k] = x[j] + 1;
      else if (k === 1) row[k] = (x[j] * x[j] - 1) / 2;
      else {
        const at = (Tn(k + 1, j) / (k + 1) - Tn(k - 1, j) / (k - 1)) / 2;
        const s1 = (k + 1) % 2 ? -1 : 1;
        const s2 = (k - 1) % 2 ? -1 : 1;
        row[k] = at - (s1 / (k + 1) - s2 / (k - 1)) / 2;
      }
    }
    Iv.push(row);
  }
  const Q = [];
  for (let j = 0; j <= p; j++) {
    const row = new Float64Array(p + 1);
    for (let i = 0; i <= p; i++) {
      let s = 0;
      for (let k = 0; k <= p; k++) s += Iv[j][k] * Vinv[k][i];
      row[i] = s;
    }
    Q.push(row);
  }
  const w = new Float64Array(p + 1);
  for (let j = 0; j <= p; j++) w[j] = j % 2 ? -1 : 1;
  w[0] *= 0.5;
  w[p] *= 0.5;
  const out = { x, Vinv, Q, w };
  chebCache.set(p, out);
  return out;
}

/** Size of the last four Chebyshev coefficients of each panel (rows of F), relative to the
 * largest coefficient or to `ref`. */
export function chebTail(F, Vinv, ref = 0) {
  const p = Vinv.length - 1;
  let big = 0;
  let last = 0;
  for (const panel of F) {
    for (let k = 0; k <= p; k++) {
      let c = 0;
      for (let j = 0; j <= p; j++) c += Vinv[k][j] * panel[j];
      const a = Math.abs(c);
      if (a > big) big = a;
      if (k > p - 4 && a > last) last = a;
    }
  }
  return last / Math.max(big, ref, 1e-300);
}

/** Cumulative integral of panel values F (panels x nodes) from the left end. */
export function chebCumint(F, Q, h, start = 0) {
  const p = Q.length - 1;
  const out = [];
  let offset = start;
  for (const panel of F) {
    const G = new Float64Array(p + 1);
    for (let j = 0; j <= p; j++) {
      let s = 0;
      for (let i = 0; i <= p; i++) s += Q[j][i] * panel[i];
      G[j] = s * (h / 2) + offset;
    }
    offset = G[p];
    out.push(G);
  }
  return out;
}

/** Barycentric interpolation of the values of one panel at local coordinate s. */
export function chebInterp(vals, x, w, s) {
  let num = 0;
  let den = 0;
  for (let j = 0; j < x.length; j++) {
    const d = s - x[j];
    if (Math.abs(d) <= 1e-14) return vals[j];
    const k = w[j] / d;
    num += k * vals[j];
    den += k;
  }
  return num / den;
}

// ---- Gauss-Legendre -------------------------------------------------------------------

const glCache = new Map();

/** Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n). */
export function gaussLegendre(n) {
  if (glCache.has(n)) return glCache.get(n);
  const x = new Float64Array(n);
  const w = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let z = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let dp = 0;
    for (let it = 0; it < 100; it++) {
      let p0 = 1;
      let p1 = z;
      for (let k = 2; k <= n; k++) {
        const p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = (n * (z * p1 - p0)) / (z * z - 1);
      const dz = p1 / dp;
      z -= dz;
      if (Math.abs(dz) < 1e-16) break;
    }
    let p0 = 1;
    let p1 = z;
    for (let k = 2; k <= n; k++) {
      const p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = (n * (z * p1 - p0)) / (z * z - 1);
    x[n - 1 - i] = z;
    w[n - 1 - i] = 2 / ((1 - z * z) * dp * dp);
  }
  const out = { x, w };
  glCache.set(n, out);
  return out;
}
