// The equations of motion of Section 2 at one instant (pure; saucer_edu.core.kinematics).

/** Body rate from zero angular momentum (eq. dotphi) [rad/s]. */
export function bodyRate(r, xi, eta, xiT, etaT, sigma) {
  return (
    (r.delta1 * xiT * eta - r.delta2 * xi * etaT - r.j * sigma) /
    (r.J + r.delta1 * eta ** 2 + r.delta2 * xi ** 2)
  );
}

/** Body velocity in body axes from zero momentum (eq. uv0) [m/s]: [u, v]. */
export function bodyVelocity(r, xi, eta, xiT, etaT, phiT) {
  return [r.lambda1 * (eta * phiT - xiT), -r.lambda2 * (xi * phiT + etaT)];
}

/** Lab-frame centroid velocity (eq. uv) [m/s]: [U, V]. */
export function labVelocity(r, phi, xi, eta, xiT, etaT, phiT) {
  const [u, w] = bodyVelocity(r, xi, eta, xiT, etaT, phiT);
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  return [c * u - s * w, s * u + c * w];
}

/** Inertial displacement X0 (eq. XYdot1) [m]. */
export function inertialDisplacement(r, phi, xi, eta) {
  const a = r.lambda2 * xi;
  const b = r.lambda1 * eta;
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  return [-(c * a - s * b), -(s * a + c * b)];
}

/** Active velocity V* (eq. XYdot2) [m/s]. */
export function activeVelocity(r, phi, xiT, etaT) {
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  const L = r.Lambda;
  return [L * (xiT * c + etaT * s), L * (xiT * s - etaT * c)];
}
