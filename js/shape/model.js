// The shape-space panel's data (pure, no DOM): the loop (phi(tau), zeta(tau)) of one
// period, the winding number of the loop on a grid, the field's lab direction per grid
// column, and the displacement per period, all computed by saucer_edu.core and sent by the
// kernel once per change (SaucerView traits shape_frames, shape_info).

import { asFloat64 } from "../shared/buffers.js";

const MAX = 1 << 20;

/**
 * Check the kernel's shape data (untrusted) and slice it.
 * @returns {{ok: boolean, message: string, ...}}
 */
export function readShape(info, frames) {
  const none = { ok: false, message: "", text: "" };
  if (!info || typeof info !== "object" || !Object.keys(info).length) return none;
  const message = typeof info.message === "string" ? info.message.slice(0, 400) : "";
  const text = typeof info.text === "string" ? info.text.slice(0, 120) : "";
  const units = typeof info.units === "string" ? info.units.slice(0, 8) : "";
  const disp = Array.isArray(info.displacement) ? info.displacement.map(Number) : [0, 0];
  const base = {
    ok: false,
    message,
    text,
    units,
    disp: disp.length === 2 && disp.every(Number.isFinite) ? disp : [0, 0],
  };
  if (message) return base;
  const n = info.n_loop | 0;
  const nx = info.n_phi | 0;
  const ny = info.n_zeta | 0;
  const ext = Array.isArray(info.extent) ? info.extent.map(Number) : [];
  const arr = asFloat64(frames);
  const need = 2 * n + nx * ny + 2 * nx;
  if (n < 3 || nx < 2 || ny < 2 || need > MAX || arr.length !== need)
    return { ...base, message: "The shape-space data did not arrive whole." };
  if (ext.length !== 4 || !ext.every(Number.isFinite) || !(ext[1] > ext[0]) || !(ext[3] > ext[2]))
    return { ...base, message: "The shape-space data did not arrive whole." };
  for (let i = 0; i < need; i++)
    if (!Number.isFinite(arr[i])) return { ...base, message: "The shape-space data did not arrive whole." };
  return {
    ...base,
    ok: true,
    n,
    nx,
    ny,
    phi: arr.subarray(0, n),
    zeta: arr.subarray(n, 2 * n),
    winding: arr.subarray(2 * n, 2 * n + nx * ny),
    fx: arr.subarray(2 * n + nx * ny, 2 * n + nx * ny + nx),
    fy: arr.subarray(2 * n + nx * ny + nx, need),
    extent: ext,
  };
}

/** Fraction of a period at simulated time t (period > 0): in [0, 1). */
export function phaseFraction(t, period) {
  if (!(period > 0) || !Number.isFinite(t)) return 0;
  const f = (t / period) % 1;
  return f < 0 ? f + 1 : f;
}

/**
 * The point of the loop at fraction `frac` of the period (tau = 2 pi frac), by linear
 * interpolation between the loop's samples (uniform in tau, both ends included).
 */
export function pointAt(S, frac) {
  const f = Math.min(1, Math.max(0, frac));
  const x = f * (S.n - 1);
  const i = Math.min(S.n - 2, Math.floor(x));
  const u = x - i;
  return {
    tau: 2 * Math.PI * f,
    phi: S.phi[i] + u * (S.phi[i + 1] - S.phi[i]),
    zeta: S.zeta[i] + u * (S.zeta[i + 1] - S.zeta[i]),
  };
}

/**
 * Colour of the field direction at angle `a` [rad, lab, counter-clockwise from X]: a
 * cyclic blend of four Okabe-Ito colours (east blue, north green, west orange, south
 * purple), as [r, g, b].
 */
export function directionColour(a) {
  const C = [
    [0, 114, 178],
    [0, 158, 115],
    [230, 159, 0],
    [204, 121, 167],
  ];
  let q = (a / (Math.PI / 2)) % 4;
  if (q < 0) q += 4;
  const i = Math.floor(q) % 4;
  const u = q - Math.floor(q);
  const A = C[i];
  const B = C[(i + 1) % 4];
  return [0, 1, 2].map((k) => Math.round(A[k] + u * (B[k] - A[k])));
}

/** A sentence for screen readers: what the panel shows now. */
export function describeShape(S) {
  if (!S.message && !S.ok) return "Shape space: no data.";
  if (!S.ok) return `Shape space: ${S.message}`;
  return (
    "Shape space: the gait's loop of body angle φ (horizontal, rad) against the actuator's " +
    "place ζ on the rail (vertical), the enclosed region shaded by the direction of the field, " +
    `a dot moving round the loop with the animation; displacement per period ${S.text}.`
  );
}
