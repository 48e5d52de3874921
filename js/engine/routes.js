// Routes of rectilinear legs joined at rest, in the browser (pure; saucer_edu.core.routes, the
// reference: tests/test_engine_missions.py checks this module equal to it). A route is one
// Controls motion -- turns at rest (the actuator at the centroid, its disc spinning) and
// straight legs of whole periods of Example 3's smooth start -- that `simulate` integrates
// from rest at the origin. What the mission mode needs: the stroke the hull allows, the
// displacement per period, the schedule of legs and the planner (plan_route without the
// energy budget, which the missions' score replaces).

import { smoothStart } from "./gaits.js";
import * as kin from "./kinematics.js";
import { formatG, repr } from "./pyformat.js";

export const MAX_PERIODS = 10_000;
const TWO_PI = 2.0 * Math.PI;
/** A heading change smaller than this is round-off of the headings, not a turn [rad]. */
export const TURN_ROUND_OFF = 1e-12;

function valueError(message) {
  const e = new Error(message);
  e.name = "ValueError";
  return e;
}

/** numpy.linspace(a, b, n) (the same values: a + i * step, the last exactly b). */
function linspace(a, b, n) {
  const out = new Float64Array(n);
  const step = (b - a) / (n - 1);
  for (let i = 0; i < n; i++) out[i] = a + i * step;
  out[n - 1] = b;
  return out;
}

/** Python's math.remainder(x, y) for y > 0: x - n y, n the nearest integer (ties to even). */
export function remainder(x, y) {
  const q = x / y;
  let n = Math.round(q);
  if (Math.abs(q - Math.trunc(q)) === 0.5) n = 2 * Math.round(q / 2);
  let r = x - n * y;
  // exact as the C library's for the magnitudes used here (|x| < 1e6)
  if (Math.abs(r) > y / 2) r -= Math.sign(r) * y;
  return r;
}

/** Angle in (-pi, pi] [rad] (routes._wrap). */
export function wrap(a) {
  const w = remainder(a, TWO_PI);
  return w === -Math.PI ? Math.PI : w;
}

function distanceToEllipse(px, py, a, b) {
  const th = linspace(0.0, TWO_PI, 2049);
  let i = 0;
  let best = Infinity;
  for (let n = 0; n < th.length; n++) {
    const d = Math.hypot(a * Math.cos(th[n]) - px, b * Math.sin(th[n]) - py);
    if (d < best) {
      best = d;
      i = n;
    }
  }
  let lo = th[Math.max(i - 1, 0)];
  let hi = th[Math.min(i + 1, th.length - 1)];
  for (let n = 0; n < 60; n++) {
    const m1 = hi - 0.618033988749895 * (hi - lo);
    const m2 = lo + 0.618033988749895 * (hi - lo);
    const f1 = Math.hypot(a * Math.cos(m1) - px, b * Math.sin(m1) - py);
    const f2 = Math.hypot(a * Math.cos(m2) - px, b * Math.sin(m2) - py);
    if (f1 < f2) hi = m2;
    else lo = m1;
  }
  const t = 0.5 * (lo + hi);
  return Math.min(best, Math.hypot(a * Math.cos(t) - px, b * Math.sin(t) - py));
}

/** Largest |zeta| along a rail at slope psi that keeps the actuator's disc (radius r) inside
 * the hull of semi-axes [a, b] [m] (routes.hull_stroke_limit, bisection on the distance). */
export function hullStrokeLimit([a, b], psi, r) {
  if (r >= Math.min(a, b)) {
    throw valueError(
      `actuator_radius = ${formatG(r, 6)} does not fit inside the hull with semi-axes (${formatG(a, 6)}, ${formatG(b, 6)}) even at the centroid`,
    );
  }
  const c = Math.cos(psi);
  const s = Math.sin(psi);
  let lo = 0.0;
  let hi = 1.0 / Math.hypot(c / a, s / b);
  for (let n = 0; n < 60; n++) {
    const mid = 0.5 * (lo + hi);
    if (distanceToEllipse(mid * c, mid * s, a, b) >= r) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** max over tau of |sin tau - sin k tau / k| (routes._stroke_shape). */
export function strokeShape(k) {
  const t = linspace(0.0, TWO_PI, 40001);
  let i = 0;
  let best = -Infinity;
  for (let n = 0; n < t.length; n++) {
    const g = Math.abs(Math.sin(t[n]) - Math.sin(k * t[n]) / k);
    if (g > best) {
      best = g;
      i = n;
    }
  }
  const fine = linspace(t[Math.max(i - 1, 0)], t[Math.min(i + 1, t.length - 1)], 2001);
  let m = 0;
  for (const x of fine) m = Math.max(m, Math.abs(Math.sin(x) - Math.sin(k * x) / k));
  return m;
}

/** d0: displacement over one period of the smooth start with zeta_hat = 1 at mean heading 0,
 * by the trapezoidal rule on a grid doubled until two estimates agree [m per m]. */
export function unitDisplacement(robot, psi, phiHat, k) {
  const g = smoothStart(psi, phiHat, 1.0, k);
  let n = 64;
  let prev = null;
  while (true) {
    let su = 0;
    let sv = 0;
    for (let i = 0; i < n; i++) {
      const tau = (TWO_PI * i) / n;
      const [U, V] = kin.activeVelocity(robot, g.phi(tau), g.xiTau(tau), g.etaTau(tau));
      su += U;
      sv += V;
    }
    const d = [(su * TWO_PI) / n, (sv * TWO_PI) / n];
    if (
      prev !== null &&
      Math.max(Math.abs(d[0] - prev[0]), Math.abs(d[1] - prev[1])) <=
        1e-15 * Math.max(1.0, Math.abs(d[0]), Math.abs(d[1]))
    )
      return d;
    if (n >= 1 << 14) return d;
    prev = d;
    n *= 2;
  }
}

/** One period turning the body by dphi at rest: sigma = sigma_hat (1 - cos tau) (a Controls). */
export function turnControls(robot, omega, dphi, phi0) {
  const sHat = (-robot.J * omega * dphi) / (TWO_PI * robot.j);
  const zero = () => 0.0;
  return {
    kind: "controls",
    xi: zero,
    eta: zero,
    xiTau: zero,
    etaTau: zero,
    sigma: (_robot, tau) => sHat * (1.0 - Math.cos(tau)),
    phi0,
    sigma_hat: sHat,
  };
}

/**
 * The controls of a sequence of legs [[startPeriod, periods, gait], ...], piecewise in tau and
 * at rest outside them (routes._Schedule), as a Controls gait with phi0 = 0: what `simulate`
 * and `kineticEnergyParts` take.
 */
export function schedule(robot, omega, legs) {
  const starts = legs.map(([s]) => TWO_PI * s);
  const ends = legs.map(([s, n]) => TWO_PI * (s + n));
  const gaits = legs.map(([, , g]) => g);
  const which = (tau) => {
    // searchsorted(starts, tau, side="right") - 1
    let lo = 0;
    let hi = starts.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (starts[mid] <= tau) lo = mid + 1;
      else hi = mid;
    }
    const i = lo - 1;
    if (i >= 0 && tau > ends[i]) return -1; // after the route: at rest
    return i;
  };
  const part = (name) => (tau) => {
    const i = which(tau);
    return i < 0 ? 0.0 : gaits[i][name](tau - starts[i]);
  };
  return {
    kind: "controls",
    xi: part("xi"),
    eta: part("eta"),
    xiTau: part("xiTau"),
    etaTau: part("etaTau"),
    sigma: (_robot, tau) => {
      const i = which(tau);
      return i < 0 ? 0.0 : gaits[i].sigma(robot, tau - starts[i], omega);
    },
    phi0: 0.0,
  };
}

/**
 * plan_route for a robot with a hull (the planner of the mission mode): from rest at the
 * origin through `waypoints` [[X, Y], ...] [m]. Returns {legs: [{kind, gait, start_period,
 * periods, start, end, turn}], controls, periods, arrivals [s]} (no energy budget).
 */
export function planRoute(
  robot,
  waypoints,
  { omega = 1.0, tolerance = 1e-3, psi = 0.0, phiHat = 1.2, k = 3, heading = null, maxStroke = null } = {},
) {
  const w = omega;
  const tol = tolerance;
  const r = Math.sqrt((2.0 * robot.j) / robot.m);
  if (!robot.semi_axes) {
    throw valueError(
      "robot.semi_axes is None: the hull is unknown, so the actuator's stroke cannot be bounded; give the robot semi_axes or pass max_stroke",
    );
  }
  const limit = hullStrokeLimit(robot.semi_axes, psi, r);
  let stroke = limit;
  if (maxStroke !== null) {
    stroke = maxStroke;
    if (stroke > limit) {
      throw valueError(
        `max_stroke = ${repr(maxStroke)} takes the actuator's disc (radius ${formatG(r, 6)}) outside the hull: along the rail at psi = ${formatG(psi, 6)} at most ${formatG(limit, 6)}`,
      );
    }
  }
  const zetaMax = stroke / strokeShape(k);
  const d0 = unitDisplacement(robot, psi, phiHat, k);
  const step = Math.hypot(d0[0], d0[1]);
  const alpha0 = Math.atan2(d0[1], d0[0]) - phiHat;
  const plan = [];
  let X = 0.0;
  let Y = 0.0;
  let phi = 0.0;
  const poses = [[X, Y, phi]];
  const arrive = [];
  let period = 0;
  const turnTo = (target) => {
    const dphi = wrap(target - phi);
    if (Math.abs(dphi) <= TURN_ROUND_OFF) return;
    plan.push(["turn", 1, turnControls(robot, w, dphi, phi), dphi]);
    phi = phi + dphi;
    period += 1;
    poses.push([X, Y, phi]);
  };
  waypoints.forEach(([px, py], i) => {
    const dx = px - X;
    const dy = py - Y;
    const D = Math.hypot(dx, dy);
    if (D <= tol) {
      arrive.push(period);
      return;
    }
    if (robot.Lambda === 0.0) {
      throw valueError(
        `waypoints[${i}] = (${formatG(px, 6)}, ${formatG(py, 6)}) cannot be reached: robot.Lambda = 0 (equal added masses, a circular hull), so the saucer does not travel`,
      );
    }
    if (step <= 1e-12 * Math.abs(robot.Lambda)) {
      throw valueError(
        `phi_hat = ${repr(phiHat)} gives the smooth start no mean velocity (J1 - (-1)^((k-1)/2) Jk = 0 there), so the saucer cannot travel; choose another phi_hat`,
      );
    }
    const theta = Math.atan2(dy, dx);
    const fwd = wrap(theta - alpha0 - phi);
    const back = wrap(theta + Math.PI - alpha0 - phi);
    const sign = Math.abs(fwd) <= Math.abs(back) ? 1.0 : -1.0;
    turnTo(phi + (sign > 0 ? fwd : back));
    const N = Math.max(1, Math.ceil((D / (step * zetaMax)) * (1.0 - 1e-12)));
    if (period + N > MAX_PERIODS) {
      throw valueError(
        `waypoints[${i}] = (${formatG(px, 6)}, ${formatG(py, 6)}) cannot be reached within ${MAX_PERIODS} periods: with the stroke the hull allows (|zeta| <= ${formatG(stroke, 6)} along the rail) the saucer covers at most ${formatG(step * zetaMax, 6)} per period and needs ${N} periods for this leg after ${period}`,
      );
    }
    const zh = (sign * D) / (N * step);
    plan.push(["straight", N, smoothStart(psi, phiHat, zh, k), 0.0]);
    const c = Math.cos(phi - phiHat);
    const s = Math.sin(phi - phiHat);
    X += N * zh * (c * d0[0] - s * d0[1]);
    Y += N * zh * (s * d0[0] + c * d0[1]);
    period += N;
    poses.push([X, Y, phi]);
    arrive.push(period);
  });
  if (heading !== null) turnTo(phi + wrap(heading - phi));
  if (!plan.length) {
    plan.push(["rest", 1, turnControls(robot, w, 0.0, 0.0), 0.0]);
    period = 1;
    poses.push([X, Y, phi]);
  }
  const legs = [];
  const sched = [];
  let start = 0;
  plan.forEach(([kind, n, gait, dphi], j) => {
    legs.push({
      kind,
      gait,
      start_period: start,
      periods: n,
      start: poses[j],
      end: poses[j + 1],
      turn: dphi,
    });
    sched.push([start, n, gait]);
    start += n;
  });
  return {
    legs,
    controls: schedule(robot, w, sched),
    periods: start,
    arrivals: arrive.map((p) => (p * TWO_PI) / w),
    omega: w,
  };
}
