// The lecture widgets' physics and readouts in the browser (pure; no DOM).
//
// Each widget of saucer_edu.lecture_widgets is a plain function of its slider values
// (compute_flow, compute_added_mass, ...) and a readout text; this module is the same for the
// widgets the engine can compute, so that the course site runs them in the page. The Python
// functions stay the reference: tests/test_engine_lectures.py draws many random slider values
// (with the range edges) and compares every number to 1e-9 relative and every readout character
// for character.

import { besselJs } from "./bessel.js";
import { linearDrag, meanVelocityPerPeriod, periodMaps, steadyMeanVelocity } from "./drag.js";
import { hullFlow } from "./flow.js";
import { smoothStart, tumbling, zigzag } from "./gaits.js";
import { exactTrajectory, linspace, simulate, trajectoryMeanVelocity } from "./motion.js";
import { simplestOptimum } from "./optimal.js";
import { DEG, formatE, formatF, formatG, repr } from "./pyformat.js";
import { makeRobot, robotFromEllipse, robotFromLambdas } from "./robot.js";

const RAD = Math.PI / 180; // math.radians: x * (pi / 180)

function valueError(message) {
  const e = new Error(message);
  e.name = "ValueError";
  return e;
}

/** Python's format(x, "+.nf") / "+.ne" / "+.ng": a sign always. */
const plus = (s) => (s.startsWith("-") ? s : `+${s}`);
const fP = (x, n) => plus(formatF(x, n));
const eP = (x, n) => plus(formatE(x, n));

/** 0.0 where x is round-off (at most 1e-12 of scale), as lecture_widgets._snap. */
function snap(x, scale) {
  return Math.abs(x) <= 1e-12 * scale ? 0.0 : x;
}

/** core.examples.default_robot(): Example 6's ellipse, lambda1 = 2/9, lambda2 = 1/9. */
export function defaultRobot() {
  return robotFromLambdas(2 / 9, 1 / 9);
}

const simplestZigzag = (psi, phiHat, b1) => zigzag(psi, phiHat, {}, { 1: b1 });

function simMeanVelocity(robot, gait, omega) {
  return trajectoryMeanVelocity(simulate(robot, gait, omega, 1, 257));
}

// ---- the widgets ---------------------------------------------------------------------

/** Hull semi-axes (along xi, along eta) implied by mu1, mu2, the longer one 1 (or null). */
export function impliedSemiAxes(mu1, mu2, thinnest = 0.02) {
  if (mu1 === 0 && mu2 === 0) return null;
  const a = Math.sqrt(mu2);
  const b = Math.sqrt(mu1);
  const big = Math.max(a, b);
  return [Math.max(a / big, thinnest), Math.max(b / big, thinnest)];
}

/** Boundary of the hull: points and normal x arc length (core.flow.HullFlow.boundary). */
function boundary(a, b, n) {
  const out = [];
  const h = (2 * Math.PI) / n;
  for (let j = 0; j < n; j++) {
    const th = (2 * Math.PI * j) / n;
    out.push([a * Math.cos(th), b * Math.sin(th), b * Math.cos(th) * h, a * Math.sin(th) * h]);
  }
  return out;
}

function computeFlow({ U, V, Omega, aspect = 2.0, length_m = 1.0 }) {
  const robot = robotFromEllipse(0.5, aspect, length_m / 2);
  const [a, b] = robot.semi_axes;
  const density = robot.mu2 / (Math.PI * a * a);
  const flow = hullFlow(a, b, U, V, Omega);
  let T = 0;
  let Px = 0;
  let Py = 0;
  let L = 0;
  for (const [x, y, nx, ny] of boundary(a, b, 256)) {
    const phi = flow.potential(x, y);
    const [u, w] = flow.velocity(x, y);
    T += phi * (u * nx + w * ny);
    Px += phi * nx;
    Py += phi * ny;
    L += phi * (x * ny - y * nx);
  }
  return {
    robot,
    flow,
    density,
    energy: -0.5 * density * T,
    energy_added_masses: 0.5 * (robot.mu1 * U ** 2 + robot.mu2 * V ** 2 + robot.J_fluid * Omega ** 2),
    impulse: [-density * Px, -density * Py],
    angular_impulse: -density * L,
  };
}

function readoutFlow(res) {
  const r = res.robot;
  const f = res.flow;
  const big = Math.hypot(...res.impulse);
  const imp = [snap(res.impulse[0], big), snap(res.impulse[1], big)];
  const speed = Math.hypot(f.U, f.V);
  const lines = [
    `fluid kinetic energy T = ${formatG(res.energy + 0.0, 4)} J/m (from the flow on the hull); ` +
      `½(μ₁U² + μ₂V² + J^fΩ²) = ${formatG(res.energy_added_masses, 4)} J/m`,
    `μ₁ = ${formatG(r.mu1, 4)} kg/m, μ₂ = ${formatG(r.mu2, 4)} kg/m, J^f = ${formatG(r.J_fluid, 4)} kg m; ` +
      `fluid impulse (${formatG(imp[0] + 0.0, 4)}, ${formatG(imp[1] + 0.0, 4)}) kg/s per m`,
  ];
  if (speed > 0 && Math.hypot(...imp) > 0) {
    lines.push(
      `the body moves at ${formatF(Math.atan2(f.V, f.U) * DEG, 0)}° to ξ, ` +
        `the fluid's impulse points at ${formatF(Math.atan2(imp[1], imp[0]) * DEG, 0)}°`,
    );
  }
  if (res.energy === 0.0) lines.push("no fluid moves");
  return lines.join("\n");
}

function computeAddedMass({ mu1, mu2, M = 1.0, m = 0.5 }) {
  const hull = impliedSemiAxes(mu1, mu2);
  const robot = makeRobot({ M, m, mu1, mu2, J_body: 0.25, J_fluid: 0.1, j: 0.02, semi_axes: hull });
  return { robot, lambda1: robot.lambda1, lambda2: robot.lambda2, Lambda: robot.Lambda, hull };
}

function readoutAddedMass(res) {
  const [a, b] = res.hull || [1.0, 1.0];
  const { mu1, mu2 } = res.robot;
  let shape;
  if (res.hull === null) shape = "no fluid";
  else if (a === b) shape = "a circle";
  else if (Math.min(mu1, mu2) === 0) shape = `a flat plate along ${mu1 === 0 ? "ξ" : "η"}`;
  else shape = `long along ${a > b ? "ξ" : "η"}, aspect ${formatG(Math.max(a, b) / Math.min(a, b), 3)} : 1`;
  return (
    `λ1 = ${formatF(res.lambda1, 4)}, λ2 = ${formatF(res.lambda2, 4)}, ` +
    `Λ = λ2 − λ1 = ${fP(res.Lambda, 4)}; hull: ${shape}` +
    (res.Lambda === 0 ? "  (no swimming: Λ = 0)" : "")
  );
}

function computeTumbling({ xi0, eta0, omega = 1.0 }) {
  const robot = defaultRobot();
  const gait = tumbling(xi0, eta0);
  const path = exactTrajectory(robot, gait, omega, 6, 600);
  return { robot, gait, V: gait.meanVelocity(robot, omega), path };
}

function readoutTumbling(res) {
  const V = res.V;
  return (
    `V̄* = (${fP(V[0], 4)}, ${fP(V[1], 4)}), heading ${formatF(Math.atan2(V[1], V[0]) * DEG, 0)}°, ` +
    `speed ${formatF(Math.hypot(...V), 4)} (Λ = ${formatF(res.robot.Lambda, 4)}, ω = 1)`
  );
}

function computeRail({ psi_deg, phi_hat = 1.2, b1 = 1.0, omega = 1.0 }) {
  const robot = defaultRobot();
  const gait = simplestZigzag(psi_deg * RAD, phi_hat, b1);
  return {
    robot,
    gait,
    V: gait.meanVelocity(robot, omega),
    V_sim: simMeanVelocity(robot, gait, omega),
  };
}

function readoutRail(res) {
  const scale = Math.hypot(...res.V);
  const V = res.V.map((x) => snap(x, scale));
  const Vs = res.V_sim.map((x) => snap(x, scale));
  return (
    `ψ = ${formatF(res.gait.psi * DEG, 0)}°: V̄* = (${fP(V[0], 5)}, ${fP(V[1], 5)}), heading ` +
    `${formatF(Math.atan2(V[1], V[0]) * DEG, 1)}°; simulated (${fP(Vs[0], 5)}, ${fP(Vs[1], 5)})`
  );
}

/** Largest body swing of the notebook 4 widget [rad] (lecture_widgets.PHI_HAT_MAX). */
export const PHI_HAT_MAX = 4.6;

function computeBessel({ phi_hat, b1 = 1.0, psi = 0.3, omega = 1.0 }) {
  const robot = defaultRobot();
  const gait = simplestZigzag(psi, phi_hat, b1);
  const V = gait.meanVelocity(robot, omega);
  const d = [Math.sin(psi), Math.cos(psi)];
  const along = V[0] * d[0] + V[1] * d[1];
  const curvePhi = linspace(0, PHI_HAT_MAX, 400);
  const curve = new Float64Array(curvePhi.length);
  const sgn = Math.sign(robot.Lambda);
  const cp = Math.cos(psi);
  const sp = Math.sin(psi);
  for (let i = 0; i < curvePhi.length; i++) {
    // core.zigzag_mean_velocity with b = {1: b1}: omega Lambda b1 J1(phi_hat) (sin psi, cos psi)
    const W2 = b1 * besselJs(1, curvePhi[i])[1];
    const k = omega * robot.Lambda;
    const vx = k * (0 * cp + W2 * sp);
    const vy = k * (-0 * sp + W2 * cp);
    curve[i] = sgn * (d[0] * vx + d[1] * vy);
  }
  return {
    robot,
    gait,
    V,
    along,
    speed: Math.hypot(...V),
    energy_ratio: gait.energyRatio(robot),
    optimum: simplestOptimum(),
    omega,
    b1,
    curve: [curvePhi, curve],
  };
}

function readoutBessel(res) {
  const backwards = res.along * res.robot.Lambda < 0;
  const ph = res.gait.phi_hat;
  const over = ph > Math.PI ? " — past a half turn each way: it rocks over, no longer a gentle zigzag" : "";
  return (
    `φ̂ = ${formatF(ph, 3)} rad (body swings ±${formatF(ph * DEG, 0)}°${over}): ` +
    `speed ${formatF(res.speed, 5)}${backwards ? " — reversed" : ""}, ` +
    `energy ratio ${formatG(res.energy_ratio, 4)}`
  );
}

function computeEpsilon({ log10_eps, psi = 0.3, omega = 1.0 }) {
  const eps = 10.0 ** log10_eps;
  const robot = defaultRobot();
  const gait = simplestZigzag(psi, eps, eps);
  const sim = Math.hypot(...simMeanVelocity(robot, gait, omega));
  // core.examples.linear_mean_velocity: (1/2) omega Lambda b1 phi_hat (sin psi, cos psi)
  const s = 0.5 * omega * robot.Lambda * eps * eps;
  const lin = Math.hypot(s * Math.sin(psi), s * Math.cos(psi));
  return {
    robot,
    eps,
    speed_sim: sim,
    speed_linear: lin,
    exact: Math.hypot(...gait.meanVelocity(robot, omega)),
  };
}

function readoutEpsilon(res) {
  return (
    `ε = ${formatG(res.eps, 4)}: simulated ${formatE(res.speed_sim, 4)}, ½ω|Λ|ε² = ` +
    `${formatE(res.speed_linear, 4)} (ratio ${formatF(res.speed_sim / res.speed_linear, 4)})`
  );
}

function computeEngineering({ frequency_hz, amplitude_cm, length_m = 1.0 }) {
  const robot = robotFromEllipse(0.5, 2.0, length_m / 2);
  const [alpha, beta] = robot.semi_axes;
  const r = Math.sqrt((2.0 * robot.j) / robot.m);
  const A = amplitude_cm / 100.0;
  const omega = 2 * Math.PI * frequency_hz;
  const V = tumbling(0.0, A).meanVelocity(robot, omega);
  return {
    robot,
    omega,
    A,
    r,
    alpha,
    beta,
    speed: Math.hypot(...V),
    fits: A + r <= beta,
    tip_speed: omega * alpha,
  };
}

function readoutEngineering(res) {
  const fit = res.fits
    ? "fits"
    : `does NOT fit: disc edge at ${formatF(100 * (res.A + res.r), 1)} cm > β = ` +
      `${formatF(100 * res.beta, 1)} cm`;
  return (
    `speed ${formatF(100 * res.speed, 1)} cm/s; actuator disc (r = ${formatF(100 * res.r, 1)} cm) ` +
    `${fit}\nbody tips move at ${formatF(res.tip_speed, 2)} m/s ` +
    `(${formatF(res.tip_speed / res.speed, 0)}× the swimming speed)`
  );
}

function computeSmoothStartK({ k, phi_hat = 2.0, zeta_hat = 0.5, psi = 0.4 }) {
  // Python's round() of a float: half to even
  const fl = Math.floor(k);
  const kk = k - fl === 0.5 ? (fl % 2 === 0 ? fl : fl + 1) : Math.round(k);
  if (kk !== k || kk < 3 || kk % 2 === 0) {
    throw valueError(`k must be an odd integer >= 3, got ${repr(k)}`);
  }
  const robot = defaultRobot();
  const gait = smoothStart(psi, phi_hat, zeta_hat, kk);
  const d = [Math.sin(psi), Math.cos(psi)];
  const V = gait.meanVelocity(robot, 1.0);
  const J = besselJs(kk, phi_hat);
  // core.examples.smooth_start_speed_as_printed: omega Lambda zeta_hat (J1 - Jk)
  const printed = 1.0 * robot.Lambda * zeta_hat * (J[1] - J[kk]);
  const Vs = simMeanVelocity(robot, gait, 1.0);
  return {
    k: kk,
    corrected: V[0] * d[0] + V[1] * d[1],
    printed,
    simulated: Vs[0] * d[0] + Vs[1] * d[1],
  };
}

function readoutSmoothStartK(res) {
  const miss = res.printed - res.simulated;
  const ok = Math.abs(miss) <= 1e-12;
  const off = ok ? "off by less than 1e-12" : `off by ${eP(miss, 1)}`;
  return (
    `k = ${res.k}: simulated ${fP(res.simulated, 6)}, corrected ${fP(res.corrected, 6)}, ` +
    `printed ${fP(res.printed, 6)} (${off}) — the print is ` +
    `${ok ? "right" : "wrong"} for this k`
  );
}

/** Periods the drag widget follows from rest (lecture_widgets.DRAG_PERIODS). */
export const DRAG_PERIODS = 60;

function computeDrag({ c_xi, c_eta, periods = DRAG_PERIODS }) {
  // Example 2's fastest simplest zigzag, the body angle held to the gait's (steer="angle")
  const robot = defaultRobot();
  const gait = simplestZigzag(0.3, simplestOptimum(), 1.0);
  const drag = linearDrag(c_xi, c_eta);
  const maps = periodMaps(robot, gait, 1.0, drag);
  const per = meanVelocityPerPeriod(maps, 1.0, periods);
  const steady = c_xi + c_eta > 0 ? Math.hypot(...steadyMeanVelocity(maps, 1.0, drag)) : null;
  return {
    robot,
    gait,
    drag,
    speeds: Float64Array.from(per, ([x, y]) => Math.hypot(x, y)),
    steady,
    ideal: Math.hypot(...gait.meanVelocity(robot, 1.0)),
  };
}

function readoutDrag(res) {
  const s = res.speeds;
  if (res.steady === null) return `no drag: the ideal speed ${formatF(res.ideal, 4)} in every period`;
  const last = snap(s[s.length - 1], Math.max(...s));
  return (
    `c_ξ = ${formatG(res.drag.xi)}, c_η = ${formatG(res.drag.eta)}: speed ${formatF(s[0], 4)} in period 1, ` +
    `${formatG(last, 3)} in period ${s.length}\nafter long times ${formatF(res.steady, 4)} ` +
    `(ideal fluid ${formatF(res.ideal, 4)})`
  );
}

/** The widgets the engine computes, by the name their snapshot carries. */
export const LECTURE_WIDGETS = {
  flow: { compute: computeFlow, readout: readoutFlow },
  added_mass: { compute: computeAddedMass, readout: readoutAddedMass },
  tumbling: { compute: computeTumbling, readout: readoutTumbling },
  rail: { compute: computeRail, readout: readoutRail },
  bessel: { compute: computeBessel, readout: readoutBessel },
  epsilon: { compute: computeEpsilon, readout: readoutEpsilon },
  engineering: { compute: computeEngineering, readout: readoutEngineering },
  smooth_start_k: { compute: computeSmoothStartK, readout: readoutSmoothStartK },
  drag: { compute: computeDrag, readout: readoutDrag },
};

/**
 * The message for a slider value the widget refuses (lecture_widgets.out_of_range), or null.
 *
 * @param {{label: string, min: number, max: number}} slider
 */
export function outOfRange(slider, x) {
  if (Number.isFinite(x) && slider.min <= x && x <= slider.max) return null;
  return `${slider.label} must be between ${formatG(slider.min)} and ${formatG(slider.max)}; got ${repr(x)}`;
}

/**
 * One update of a lecture widget, as LectureWidget.update: check every slider value, compute,
 * write the readout. Returns {result, readout} or {error} (the message the widget shows).
 *
 * @param {string} key  the widget's name
 * @param {Array<{name: string, label: string, min: number, max: number}>} sliders
 * @param {Object<string, number>} values
 */
export function lectureUpdate(key, sliders, values) {
  const w = LECTURE_WIDGETS[key];
  if (!w) throw new RangeError(`no lecture widget ${JSON.stringify(key)} in the engine`);
  for (const s of sliders) {
    const refused = outOfRange(s, values[s.name]);
    if (refused) return { error: refused };
  }
  let result;
  try {
    result = w.compute(values);
  } catch (e) {
    if (e.name === "ValueError") return { error: e.message };
    throw e;
  }
  return { result, readout: w.readout(result) };
}
