// The most efficient zigzag (pure; saucer_edu.core.optimal) and the simplest optimum of
// Example 2 (saucer_edu.core.examples.simplest_optimum).
//
// For phi = phi_hat sin tau and effort sum(a_n^2 + b_n^2) = 1, Cauchy-Schwarz gives the
// least energy ratio with b_{2n-1} = J_{2n-1}(phi_hat)/sqrt(S_o) when S_o >= S_e, else
// a_{2n} = J_{2n}(phi_hat)/sqrt(S_e) (S_o, S_e: sums of J_n^2 over odd / even n <= N).

import { besselJs } from "./bessel.js";
import { formatG, reprFloat } from "./pyformat.js";

function valueError(message) {
  const e = new Error(message);
  e.name = "ValueError";
  return e;
}

/** (S_o, S_e) at phi_hat for harmonics up to N. */
export function besselSums(phiHat, N) {
  const J = besselJs(N, phiHat);
  let So = 0;
  let Se = 0;
  for (let n = 1; n <= N; n += 2) So += J[n] * J[n];
  for (let n = 2; n <= N; n += 2) Se += J[n] * J[n];
  return [So, Se];
}

/** Coefficients {a}, {b} of the most efficient zigzag (throws ValueError as the core). */
export function mostEfficientCoefficients(phiHat, terms = 6) {
  if (phiHat === 0) {
    throw valueError(
      `phi_hat must be non-zero: with a body that does not turn (phi = 0) no zigzag swims, got ${reprFloat(phiHat)}`,
    );
  }
  const N = terms;
  const [So, Se] = besselSums(phiHat, N);
  const odd = So >= Se;
  const norm = Math.sqrt(odd ? So : Se);
  if (norm < 1e-15) {
    throw valueError(
      `no zigzag with harmonics up to terms=${N} swims at phi_hat=${reprFloat(phiHat)} (a zero of every Bessel function used); change phi_hat or allow more terms`,
    );
  }
  const J = besselJs(N, phiHat);
  const coeffs = {};
  for (let n = odd ? 1 : 2; n <= N; n += 2) {
    const c = J[n] / norm;
    if (c !== 0) coeffs[n] = c;
  }
  return odd ? [{}, coeffs] : [coeffs, {}];
}

/** First maximum of J_1: phi_hat* = 1.8412 (Newton on J_1' from 1.84). */
export function simplestOptimum() {
  let x = 1.84;
  for (let i = 0; i < 20; i++) {
    const J = besselJs(2, x);
    const d1 = (J[0] - J[2]) / 2;
    const d2 = -d1 / x - (1.0 - 1.0 / x ** 2) * J[1];
    const step = d1 / d2;
    x -= step;
    if (Math.abs(step) < 1e-15) break;
  }
  return x;
}

export { formatG };
