// The canvas in words (pure, no DOM): how fast and which way the saucer travels, how far
// the body swings and what the actuator does, read from the arrays the kernel sent (the
// trajectory D) and the scene's traits. No physics here beyond reading the samples.

import { fmtSig } from "../shared/format.js";

const DIRECTIONS = [
  "right",
  "up and right",
  "up",
  "up and left",
  "left",
  "down and left",
  "down",
  "down and right",
];

/** Compass-like words for a direction in the lab plane (X right, Y up) [rad]. */
export function directionWords(angle) {
  const k = Math.round((((angle % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI)) / (Math.PI / 4)) % 8;
  return DIRECTIONS[k];
}

const deg = (rad) => (rad * 180) / Math.PI;

function range(a, i0, i1) {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = i0; i < i1; i++) {
    if (a[i] < lo) lo = a[i];
    if (a[i] > hi) hi = a[i];
  }
  return [lo, hi];
}

/** Index range [i0, i1) of the first period of D (all samples if shorter). */
function firstPeriod(D) {
  if (!(D.periods >= 1) || !(D.L > 0)) return [0, D.n];
  const T = D.L / D.periods;
  let i1 = 0;
  while (i1 < D.n && D.t[i1] - D.t[0] <= T * (1 + 1e-9)) i1++;
  return [0, Math.max(2, i1)];
}

/**
 * Sentences describing the motion of trajectory D with the scene's traits:
 * {travel, swing, actuator, text}. Without data: a sentence that says so.
 */
export function describe(D, scene) {
  if (!D?.ok) {
    const none = "No motion to show yet.";
    return { travel: none, swing: "", actuator: "", text: none };
  }
  const u = scene.units || "";
  const lenUnit = u ? ` ${u}` : " length units";
  const speedUnit = u ? ` ${u}/s` : " length units per unit time";
  const [Vx, Vy] = scene.meanVelocity || [0, 0];
  const speed = Math.hypot(Vx, Vy);
  let travel;
  if (!(speed > 0) || !Number.isFinite(speed)) {
    travel = "The saucer swings in place and does not travel on average.";
  } else {
    travel = `The saucer travels ${directionWords(Math.atan2(Vy, Vx))} at a mean speed of ${fmtSig(speed, 3)}${speedUnit}.`;
  }
  const [i0, i1] = firstPeriod(D);
  const net = D.phi[i1 - 1] - D.phi[i0];
  const [plo, phi] = range(D.phi, i0, i1);
  let swing;
  if (Math.abs(net) > Math.PI) {
    const turns = Math.abs(net) / (2 * Math.PI);
    swing = `The body turns ${net < 0 ? "clockwise" : "anticlockwise"}, ${fmtSig(turns, 2)} turn${Math.abs(turns - 1) < 0.05 ? "" : "s"} per period.`;
  } else {
    const amp = (phi - plo) / 2;
    swing = `The body swings ${fmtSig(deg(amp), 2)}° either way.`;
  }
  let actuator = "";
  if (D.hasActuator) {
    let zmax = 0;
    for (let i = i0; i < i1; i++) zmax = Math.max(zmax, Math.hypot(D.xi[i], D.eta[i]));
    const [slo, shi] = range(D.spin, i0, i1);
    const spinWords =
      shi - slo > 1e-9
        ? `, and its disc turns through ${fmtSig(deg(shi - slo), 2)}° relative to the body`
        : "";
    if (scene.railAngle === null || scene.railAngle === undefined) {
      actuator = `The actuator circles inside the body at up to ${fmtSig(zmax, 2)}${lenUnit} from its centre${spinWords}.`;
    } else {
      actuator = `The actuator slides along its rail, up to ${fmtSig(zmax, 2)}${lenUnit} from the centre${spinWords}.`;
    }
  }
  const text = [travel, swing, actuator].filter(Boolean).join(" ");
  return { travel, swing, actuator, text };
}
