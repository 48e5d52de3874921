// Gaits: the paper's exact solutions (pure; saucer_edu.core.gaits).
//
// Conventions (tau = omega t): Zigzag has phi = phi_hat sin tau and
// zeta_tau = sum a_n cos n tau + b_n sin n tau (zeta has zero mean), on a rail at slope psi:
// (xi, eta) = zeta (cos psi, sin psi). SmoothStart has phi = phi_hat cos tau and
// zeta_tau = zeta_hat (cos tau - cos k tau). Tumbling has phi = -tau and
// (xi, eta) = A(-tau)(xi0, eta0). sigma is the actuator's spin relative to the body [rad/s].

import { besselJs } from "./bessel.js";

/** Entries [n, c] of a coefficient map in Python's dict order (ascending n here). */
function entries(map) {
  return Object.entries(map)
    .map(([n, c]) => [Number(n), c])
    .filter(([, c]) => c !== 0);
}

/**
 * A zigzag gait.
 *
 * @param {number} psi  rail slope [rad]
 * @param {number} phiHat  body-angle amplitude [rad]
 * @param {Object<number, number>} a  {n: a_n} [m]
 * @param {Object<number, number>} b  {n: b_n} [m]
 */
export function zigzag(psi, phiHat, a, b) {
  const A = entries(a);
  const B = entries(b);
  const cp = Math.cos(psi);
  const sp = Math.sin(psi);
  const g = {
    kind: "zigzag",
    psi,
    phi_hat: phiHat,
    a: Object.fromEntries(A),
    b: Object.fromEntries(B),
    zetaTau(t) {
      let out = 0;
      for (const [n, c] of A) out += c * Math.cos(n * t);
      for (const [n, c] of B) out += c * Math.sin(n * t);
      return out;
    },
    zeta(t) {
      let out = 0;
      for (const [n, c] of A) out += (c / n) * Math.sin(n * t);
      for (const [n, c] of B) out -= (c / n) * Math.cos(n * t);
      return out;
    },
    xi(t) {
      return g.zeta(t) * cp;
    },
    eta(t) {
      return g.zeta(t) * sp;
    },
    xiTau(t) {
      return g.zetaTau(t) * cp;
    },
    etaTau(t) {
      return g.zetaTau(t) * sp;
    },
    phi(t) {
      return phiHat * Math.sin(t);
    },
    phiTau(t) {
      return phiHat * Math.cos(t);
    },
    /** (W1, W2) of eq. V-final [m]. */
    W() {
      const N = Math.max(0, ...A.map(([n]) => n), ...B.map(([n]) => n));
      const J = besselJs(N, phiHat);
      let W1 = 0;
      let W2 = 0;
      for (const [n, c] of A) if (n % 2 === 0) W1 += c * J[n];
      for (const [n, c] of B) if (n % 2 === 1) W2 += c * J[n];
      return [W1, W2];
    },
    meanVelocity(robot, omega) {
      const [W1, W2] = g.W();
      const k = omega * robot.Lambda;
      return [k * (W1 * cp + W2 * sp), k * (-W1 * sp + W2 * cp)];
    },
    meanSquareZetaTau() {
      let s = 0;
      for (const [, c] of A) s += c * c;
      let t = 0;
      for (const [, c] of B) t += c * c;
      return 0.5 * (s + t);
    },
    energyRatio() {
      const [W1, W2] = g.W();
      const mean2 = W1 * W1 + W2 * W2;
      const osc = Math.max(g.meanSquareZetaTau() - mean2, 0.0);
      return mean2 === 0 ? Infinity : osc / mean2;
    },
    kappas(robot) {
      const dp = robot.delta2 + robot.delta1;
      const dm = robot.delta2 - robot.delta1;
      return [-0.5 * dm * Math.sin(2 * psi), 0.5 * (dp + dm * Math.cos(2 * psi))];
    },
    sigma(robot, t, omega) {
      const [k1, k2] = g.kappas(robot);
      const z = g.zeta(t);
      return (omega / robot.j) * (k1 * z * g.zetaTau(t) - g.phiTau(t) * (robot.J + k2 * z * z));
    },
    get harmonics() {
      return Math.max(...A.map(([n]) => n), ...B.map(([n]) => n));
    },
  };
  g.phi0 = g.phi(0);
  return g;
}

/** The smooth start of Example 3 (odd k >= 3, zeta_hat != 0). */
export function smoothStart(psi, phiHat, zetaHat, k) {
  const a = { 1: zetaHat };
  a[k] = -zetaHat;
  const g = zigzag(psi, phiHat, a, {});
  g.kind = "smooth";
  g.zeta_hat = zetaHat;
  g.k = k;
  g.phi = (t) => phiHat * Math.cos(t);
  g.phiTau = (t) => -phiHat * Math.sin(t);
  const sign = ((k - 1) >> 1) % 2 ? -1.0 : 1.0;
  g.S = () => {
    const J = besselJs(k, phiHat);
    return zetaHat * (J[1] - sign * J[k]);
  };
  g.W = () => [0.0, g.S()];
  g.meanVelocity = (robot, omega) => {
    const s = omega * robot.Lambda * g.S();
    return [s * Math.sin(psi), s * Math.cos(psi)];
  };
  g.phi0 = g.phi(0);
  return g;
}

/** Tumbling (eq. contr-funct-1): the body turns at -omega. */
export function tumbling(xi0, eta0) {
  const g = {
    kind: "tumbling",
    xi0,
    eta0,
    xi: (t) => xi0 * Math.cos(t) + eta0 * Math.sin(t),
    eta: (t) => -xi0 * Math.sin(t) + eta0 * Math.cos(t),
    xiTau: (t) => g.eta(t),
    etaTau: (t) => -g.xi(t),
    phi: (t) => -t,
    phiTau: () => -1.0,
    meanVelocity: (robot, omega) => [omega * robot.Lambda * eta0, omega * robot.Lambda * xi0],
    energyRatio: () => 0.0,
    nu(robot, t) {
      const dp = robot.delta2 + robot.delta1;
      const dm = robot.delta2 - robot.delta1;
      const x = xi0;
      const y = eta0;
      return (
        ((x * x + y * y) * dp) / 2 +
        (((x * x - y * y) * dm) / 2) * Math.cos(2 * t) +
        x * y * dm * Math.sin(2 * t)
      );
    },
    sigma: (robot, t, omega) => (omega * (robot.J + 2.0 * g.nu(robot, t))) / robot.j,
  };
  g.phi0 = -0;
  return g;
}
