// The robot: body, fluid and actuator (pure; saucer_edu.core.robot).
//
// Masses per unit span [kg/m], inertias [kg m]; derived quantities of eqs. uv0, Lambda, dotphi:
// M_i = M + mu_i, lambda_i = m/(m + M_i), Lambda = lambda_2 - lambda_1, delta_i = lambda_i M_i,
// J = J_body + J_fluid + j.

/** A robot from its masses and inertias (already validated by the caller). */
export function makeRobot({ M, m, mu1, mu2, J_body, J_fluid, j, semi_axes = null }) {
  const M1 = M + mu1;
  const M2 = M + mu2;
  const lambda1 = m / (m + M1);
  const lambda2 = m / (m + M2);
  return {
    M,
    m,
    mu1,
    mu2,
    J_body,
    J_fluid,
    j,
    semi_axes,
    M1,
    M2,
    lambda1,
    lambda2,
    Lambda: lambda2 - lambda1,
    delta1: lambda1 * M1,
    delta2: lambda2 * M2,
    J: J_body + J_fluid + j,
    total_mass: M + m,
  };
}

/** Robot.from_ellipse: the neutrally buoyant ellipse of the paper's Example 6. */
export function robotFromEllipse(g, h, alpha = 1.0, density = 1000.0) {
  const a = alpha;
  const b = a / h;
  const r = Math.min(a, b) / 3.0;
  const total = density * Math.PI * a * b;
  const M = total / (1.0 + g);
  const m = total - M;
  return makeRobot({
    M,
    m,
    mu1: density * Math.PI * b * b,
    mu2: density * Math.PI * a * a,
    J_body: (M * (a * a + b * b)) / 4.0,
    J_fluid: (density * Math.PI * (a * a - b * b) ** 2) / 8.0,
    j: (m * r * r) / 2.0,
    semi_axes: [a, b],
  });
}

/** Robot.from_lambdas: the dimensionless ellipse with these lambda's (M + m = 1). */
export function robotFromLambdas(l1, l2, actuatorMass = null, semiMinor = 1.5) {
  const m = actuatorMass === null ? l1 + l2 : actuatorMass;
  const M = 1.0 - m;
  const mu1 = m / l1 - 1.0;
  const mu2 = m / l2 - 1.0;
  const s = semiMinor;
  const rhoPi = Math.min(mu1, mu2) / (s * s);
  const aXi = Math.sqrt(mu2 / rhoPi);
  const aEta = Math.sqrt(mu1 / rhoPi);
  const r = s / 5.0;
  return makeRobot({
    M,
    m,
    mu1,
    mu2,
    J_body: (M * (aXi ** 2 + aEta ** 2)) / 4.0,
    J_fluid: (rhoPi * (aXi ** 2 - aEta ** 2) ** 2) / 8.0,
    j: (m * r * r) / 2.0,
    semi_axes: [aXi, aEta],
  });
}
