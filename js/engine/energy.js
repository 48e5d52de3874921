// The whole energy budget (pure; saucer_edu.core.energy): mean kinetic energy of each part.

import * as kin from "./kinematics.js";
import { gaussLegendre } from "./quadrature.js";

/** The parts of the budget, in the order charts show them, with labels. */
export const ENERGY_PARTS = {
  body_translation_mean: "body translation (mean)",
  body_translation_oscillating: "body translation (oscillating)",
  body_rotation: "body rotation",
  fluid_added_mass: "fluid (added masses)",
  fluid_added_inertia: "fluid (added inertia)",
  actuator_translation: "actuator translation",
  actuator_spin: "actuator spin",
};

const RAW = [
  "body_translation",
  "body_rotation",
  "fluid_added_mass",
  "fluid_added_inertia",
  "actuator_translation",
  "actuator_spin",
];

/** Instantaneous kinetic energy of each part at phase tau [J/m], in the order of RAW. */
export function kineticEnergyParts(robot, gait, tau, omega) {
  const xi = gait.xi(tau);
  const eta = gait.eta(tau);
  const xiT = omega * gait.xiTau(tau);
  const etaT = omega * gait.etaTau(tau);
  const sigma = gait.sigma(robot, tau, omega);
  const Om = kin.bodyRate(robot, xi, eta, xiT, etaT, sigma);
  const [u, w] = kin.bodyVelocity(robot, xi, eta, xiT, etaT, Om);
  const du = u + xiT - eta * Om;
  const dw = w + etaT + xi * Om;
  return [
    0.5 * robot.M * (u * u + w * w),
    0.5 * robot.J_body * Om * Om,
    0.5 * (robot.mu1 * u * u + robot.mu2 * w * w),
    0.5 * robot.J_fluid * Om * Om,
    0.5 * robot.m * (du * du + dw * dw),
    0.5 * robot.j * (Om + sigma) ** 2,
  ];
}

/** Mean over [0, tEnd] of f(t) (k values) by composite 24-point Gauss-Legendre, panels
 * doubled until two estimates agree to `rel` of the integrand's largest value. Throws an
 * Error (message as the core's) when it does not converge. */
export function gaussMean(f, tEnd, k, rel = 1e-13, n0 = 8, nMax = 1 << 14) {
  const { x, w } = gaussLegendre(24);
  const est = (n) => {
    const h = tEnd / n;
    const mean = new Float64Array(k);
    let peak = 0;
    for (let p = 0; p < n; p++) {
      const acc = new Float64Array(k);
      for (let q = 0; q < 24; q++) {
        const vals = f((p + (x[q] + 1) / 2) * h);
        for (let i = 0; i < k; i++) {
          acc[i] += (vals[i] * w[q]) / 2;
          const a = Math.abs(vals[i]);
          if (a > peak) peak = a;
        }
      }
      for (let i = 0; i < k; i++) mean[i] += acc[i];
    }
    for (let i = 0; i < k; i++) mean[i] /= n;
    return [mean, peak];
  };
  let n = n0;
  let [prev] = est(n);
  while (true) {
    n *= 2;
    const [cur, peak] = est(n);
    const scale = Math.max(peak, 1e-300);
    let change = 0;
    for (let i = 0; i < k; i++) change = Math.max(change, Math.abs(cur[i] - prev[i]));
    if (change <= rel * scale) return cur;
    if (n >= nMax) {
      if (change <= 1e-8 * scale) return cur;
      const e = new Error(
        `the energy means did not converge on ${n} quadrature panels (relative change ${(change / scale).toExponential(1)}): the controls must be smooth, slowly varying functions of tau`,
      );
      e.name = "ValueError";
      throw e;
    }
    prev = cur;
  }
}

/**
 * energy_budget(robot, gait, omega) over one period, L_total = 0 (the app's budget).
 *
 * @returns {{parts: Object<string, number>, total: number, mean_velocity: number[],
 *   mean_speed: number, kinetic_energy_ratio: number}}
 */
export function energyBudget(robot, gait, omega, periods = 1) {
  const means = gaussMean((t) => kineticEnergyParts(robot, gait, t, omega), 2 * Math.PI * periods, 6);
  const lab = (t) => {
    const Om = omega * gait.phiTau(t);
    return kin.labVelocity(
      robot,
      gait.phi(t),
      gait.xi(t),
      gait.eta(t),
      omega * gait.xiTau(t),
      omega * gait.etaTau(t),
      Om,
    );
  };
  const Vbar = gaussMean(lab, 2 * Math.PI * periods, 2, 1e-14);
  const meanPart = 0.5 * robot.M * (Vbar[0] * Vbar[0] + Vbar[1] * Vbar[1]);
  const raw = Object.fromEntries(RAW.map((k, i) => [k, means[i]]));
  const parts = {
    body_translation_mean: meanPart,
    body_translation_oscillating: Math.max(raw.body_translation - meanPart, 0),
    body_rotation: raw.body_rotation,
    fluid_added_mass: raw.fluid_added_mass,
    fluid_added_inertia: raw.fluid_added_inertia,
    actuator_translation: raw.actuator_translation,
    actuator_spin: raw.actuator_spin,
  };
  let total = 0;
  for (const v of Object.values(parts)) total += v;
  const speed = Math.hypot(Vbar[0], Vbar[1]);
  const ref = 0.5 * robot.total_mass * speed ** 2;
  return {
    parts,
    total,
    mean_velocity: [Vbar[0], Vbar[1]],
    mean_speed: speed,
    kinetic_energy_ratio: ref === 0 ? Infinity : total / ref,
  };
}
