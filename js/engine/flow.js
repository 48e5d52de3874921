// The ideal flow round the elliptic hull, in the browser (pure ES module, no imports, no DOM).
//
// The same formulas as saucer_edu.core.flow (the reference; tests/test_engine_flow.py checks
// this module equal to `hull_flow` to 1e-9): the hull (xi/a)^2 + (eta/b)^2 <= 1 in body axes
// moves with body-axis velocity (U, V) and angular velocity Omega through an ideal fluid at
// rest at infinity. With z = xi + i eta and the Joukowski map z = R (t + k / t),
// R = (a + b) / 2, k = (a - b) / (a + b), which takes |t| > 1 onto the fluid, the complex
// potential is
//
//   w = phi + i psi = -(U b + i V a) / t - i Omega (a^2 - b^2) / (4 t^2),   u - i v = dw/dz,
//
// phi the velocity potential (fluid velocity = grad phi), psi the stream function of the
// fluid's velocity relative to the lab; both in body-axis components at body-axis points.
// Seen from the body the stream function is psi - U eta + V xi + Omega (xi^2 + eta^2) / 2
// (constant on the hull) and the velocity is the lab one minus the rigid velocity
// (U - Omega eta, V + Omega xi). Inside the hull every field is NaN, as in the library.

/** Points with (xi/a)^2 + (eta/b)^2 < 1 - INSIDE_TOL are inside the hull (as in core.flow). */
export const INSIDE_TOL = 1e-12;

/** Is the body-axis point (xi, eta) inside the hull of semi-axes a, b? */
export function inside(a, b, xi, eta) {
  const p = xi / a;
  const q = eta / b;
  return p * p + q * q < 1 - INSIDE_TOL;
}

/**
 * Every field at one body-axis point, written into `out` (length >= 4):
 * out[0] potential phi [m^2/s], out[1] stream function psi of the lab velocity [m^2/s],
 * out[2], out[3] the fluid's lab velocity (u, v) in body-axis components [m/s].
 * NaN inside the hull unless `continued` is true: then the formulas are continued into the
 * hull (analytic up to the focal segment; the drawing clips them away), which lets level
 * lines reach the hull exactly.
 */
export function fieldsAt(a, b, U, V, Om, xi, eta, out, continued = false) {
  if (!continued && inside(a, b, xi, eta)) {
    out[0] = Number.NaN;
    out[1] = Number.NaN;
    out[2] = Number.NaN;
    out[3] = Number.NaN;
    return out;
  }
  // s = sqrt(z^2 - c2), the root with Re(s conj z) >= 0, so |z + s| >= |z - s|
  const c2 = a * a - b * b;
  const wx = xi * xi - eta * eta - c2;
  const wy = 2 * xi * eta;
  const r = Math.hypot(wx, wy);
  const h = Math.sqrt(0.5 * (Math.abs(wx) + r));
  let sx;
  let sy;
  if (h === 0) {
    sx = 0;
    sy = 0;
  } else if (wx >= 0) {
    sx = h;
    sy = wy / (2 * h);
  } else {
    sx = Math.abs(wy) / (2 * h);
    sy = wy < 0 || Object.is(wy, -0) ? -h : h;
  }
  if (sx * xi + sy * eta < 0) {
    sx = -sx;
    sy = -sy;
  }
  // t = (z + s) / (2R) and its inverse powers
  const R2 = a + b;
  const tx = (xi + sx) / R2;
  const ty = (eta + sy) / R2;
  const tt = tx * tx + ty * ty;
  const ix = tx / tt; // 1/t
  const iy = -ty / tt;
  const i2x = ix * ix - iy * iy; // 1/t^2
  const i2y = 2 * ix * iy;
  const i3x = i2x * ix - i2y * iy; // 1/t^3
  const i3y = i2x * iy + i2y * ix;
  // A = U b + i V a, B = Omega (a^2 - b^2)
  const Ax = U * b;
  const Ay = V * a;
  const B = Om * c2;
  // w = -A/t - 0.25 i B / t^2
  const phi = -(Ax * ix - Ay * iy) + 0.25 * B * i2y;
  const psi = -(Ax * iy + Ay * ix) - 0.25 * B * i2x;
  // dw/dt = A/t^2 + 0.5 i B / t^3 ; dz/dt = (a + b)/2 - (a - b)/2 / t^2
  const dwx = Ax * i2x - Ay * i2y - 0.5 * B * i3y;
  const dwy = Ax * i2y + Ay * i2x + 0.5 * B * i3x;
  const dzx = 0.5 * R2 - 0.5 * (a - b) * i2x;
  const dzy = -0.5 * (a - b) * i2y;
  const dd = dzx * dzx + dzy * dzy;
  const qx = (dwx * dzx + dwy * dzy) / dd;
  const qy = (dwy * dzx - dwx * dzy) / dd;
  out[0] = phi;
  out[1] = psi;
  out[2] = qx;
  out[3] = -qy;
  return out;
}

function checkFrame(frame) {
  if (frame !== "lab" && frame !== "body") {
    throw new RangeError(`frame must be "lab" or "body", got ${JSON.stringify(frame)}`);
  }
  return frame;
}

/**
 * The flow round the hull of semi-axes a (along xi), b (along eta) [m] for one body motion:
 * body-axis velocity U, V [m/s] and angular velocity Omega [rad/s]. Mirrors
 * saucer_edu.core.flow.HullFlow: potential(xi, eta), stream(xi, eta, frame),
 * velocity(xi, eta, frame) -> [u, v] at body-axis points (numbers), NaN inside the hull;
 * frame "lab" (default: the fluid's velocity relative to the lab) or "body" (seen from the
 * body).
 */
export function hullFlow(a, b, U, V, Omega) {
  if (!(a > 0 && b > 0 && Number.isFinite(a) && Number.isFinite(b))) {
    throw new RangeError(`semi-axes must be two positive numbers, got ${a}, ${b}`);
  }
  for (const [name, x] of [
    ["U", U],
    ["V", V],
    ["Omega", Omega],
  ]) {
    if (!Number.isFinite(x)) throw new RangeError(`${name} must be finite, got ${x}`);
  }
  const out = new Float64Array(4);
  const f = (xi, eta) => fieldsAt(a, b, U, V, Omega, xi, eta, out);
  return {
    semiAxes: [a, b],
    U,
    V,
    Omega,
    potential(xi, eta) {
      return f(xi, eta)[0];
    },
    stream(xi, eta, frame = "lab") {
      checkFrame(frame);
      const psi = f(xi, eta)[1];
      if (frame === "lab") return psi;
      return psi - U * eta + V * xi + 0.5 * Omega * (xi * xi + eta * eta);
    },
    velocity(xi, eta, frame = "lab") {
      checkFrame(frame);
      f(xi, eta);
      if (frame === "lab") return [out[2], out[3]];
      return [out[2] - (U - Omega * eta), out[3] - (V + Omega * xi)];
    },
  };
}
