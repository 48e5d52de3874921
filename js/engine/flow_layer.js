// What the view's fluid layer needs for a state (pure; saucer_edu.state.evaluation's
// Summary.flow_layer with core.flow.hull_of and core.flow.body_velocity): which hull the flow is
// round, the sentence that says so (or why no flow is drawn), and the body's velocity in body
// axes along the trajectory. The flow itself is js/engine/flow.js, computed by the view.

import * as kin from "./kinematics.js";
import { formatG, repr } from "./pyformat.js";

/** Relative tolerance with which stored semi-axes must carry the added masses (core.flow.HULL_RTOL). */
export const HULL_RTOL = 1e-9;

/** Python's math.isclose(x, y, rel_tol, abs_tol). */
function isclose(x, y, rel, abs) {
  if (x === y) return true;
  return Math.abs(x - y) <= Math.max(rel * Math.max(Math.abs(x), Math.abs(y)), abs);
}

function close(x, y) {
  return isclose(x, y, HULL_RTOL, HULL_RTOL * 1e-6 * Math.max(Math.abs(x), Math.abs(y), 1e-300));
}

function flowError(message) {
  const e = new Error(message);
  e.name = "ValueError";
  return e;
}

/**
 * core.flow.hull_of: the ellipse whose added masses are the robot's, {semi_axes: [a, b] [m],
 * density [kg/m^3], source (one sentence)}; a ValueError (the core's message) when none has them.
 */
export function hullOf(robot) {
  const { mu1, mu2, J_fluid: Jf } = robot;
  if (mu1 === 0.0 || mu2 === 0.0) {
    throw flowError(
      `no elliptic hull has these added masses: mu1=${repr(mu1)}, mu2=${repr(mu2)} (a vanishing added mass is a flat plate or no fluid at all); no flow is drawn`,
    );
  }
  if (robot.semi_axes) {
    const [a, b] = robot.semi_axes;
    const rho = mu2 / (Math.PI * a * a);
    const want = [rho * Math.PI * b * b, (rho * Math.PI * (a * a - b * b) ** 2) / 8.0];
    if (close(mu1, want[0]) && close(Jf, want[1])) {
      return {
        semi_axes: [a, b],
        density: rho,
        source: `the robot's own ellipse, semi-axes ${formatG(a, 4)} along ξ and ${formatG(b, 4)} along η, in a fluid of density ${formatG(rho, 4)}`,
      };
    }
    throw flowError(
      `the robot's semi_axes (${repr(a)}, ${repr(b)}) do not carry its added masses (mu1=${repr(mu1)}, mu2=${repr(mu2)}, J_fluid=${repr(Jf)}; this ellipse would need mu1=${formatG(want[0], 6)}, J_fluid=${formatG(want[1], 6)}); no flow is drawn`,
    );
  }
  if (mu1 === mu2) {
    if (Jf !== 0.0) {
      throw flowError(
        `mu1 = mu2 = ${repr(mu1)} is a circle, which turns without moving fluid, but J_fluid=${repr(Jf)} is not 0: no ellipse has these added masses; no flow is drawn`,
      );
    }
    throw flowError(
      `mu1 = mu2 = ${repr(mu1)} with J_fluid = 0 is a circle, but the added masses do not fix its radius: give the robot semi_axes; no flow is drawn`,
    );
  }
  if (Jf === 0.0) {
    throw flowError(
      `mu1=${repr(mu1)} and mu2=${repr(mu2)} differ, so the hull is not a circle, but J_fluid=0 belongs to a circle: no ellipse has these added masses; no flow is drawn`,
    );
  }
  const rhoPi = (mu2 - mu1) ** 2 / (8.0 * Jf);
  const a = Math.sqrt(mu2 / rhoPi);
  const b = Math.sqrt(mu1 / rhoPi);
  return {
    semi_axes: [a, b],
    density: rhoPi / Math.PI,
    source: `the ellipse whose added masses these are: semi-axes ${formatG(a, 4)} along ξ and ${formatG(b, 4)} along η (aspect √(μ₂/μ₁) = ${formatG(a / b, 4)}), fluid density ${formatG(rhoPi / Math.PI, 4)}`,
  };
}

/**
 * core.flow.body_velocity for the engine's exact trajectory `tr` of `gait` on `robot`:
 * [U, V, Omega], the centroid's velocity in body axes [m/s] (the lab velocity of eq. uv turned
 * by -phi, as the core computes it) and the body's angular velocity [rad/s].
 */
export function bodyVelocityAlong(robot, gait, tr) {
  const w = tr.omega;
  const n = tr.t.length;
  const U = new Float64Array(n);
  const V = new Float64Array(n);
  const Om = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const s = tr.tau[i];
    const phi = tr.phi[i];
    const om = w * gait.phiTau(s);
    const [X, Y] = kin.labVelocity(
      robot,
      phi,
      tr.xi[i],
      tr.eta[i],
      w * gait.xiTau(s),
      w * gait.etaTau(s),
      om,
    );
    const c = Math.cos(-phi);
    const sn = Math.sin(-phi);
    U[i] = c * X - sn * Y;
    V[i] = sn * X + c * Y;
    Om[i] = om;
  }
  return [U, V, Om];
}

/**
 * Summary.flow_layer: [flow_hull, body_velocity]; flow_hull is {semi_axes, text} with
 * body_velocity [U, V, Omega], or {text: why no flow is drawn} with body_velocity null.
 */
export function flowLayer(robot, gait, tr) {
  let hull;
  try {
    hull = hullOf(robot);
  } catch (e) {
    if (e.name !== "ValueError") throw e;
    const why = e.message.endsWith("; no flow is drawn")
      ? e.message.slice(0, -"; no flow is drawn".length)
      : e.message;
    return [{ text: `No flow is drawn: ${why}.` }, null];
  }
  return [
    { semi_axes: [...hull.semi_axes], text: `The flow is round ${hull.source}.` },
    bodyVelocityAlong(robot, gait, tr),
  ];
}
