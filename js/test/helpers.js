// Synthetic trajectories for the unit tests, packed as the kernel packs them
// (saucer_edu.widgets.view.pack_frames: float64 little-endian, row-major).

export const FIELDS = ["t", "X", "Y", "phi", "xi", "eta", "spin", "X0x", "X0y", "Vsx", "Vsy"];

/** Pack {field: function of t} sampled at n points of [0, span] into a DataView. */
export function packed(fns, span, n, fields = FIELDS) {
  const buf = new ArrayBuffer(8 * fields.length * n);
  const dv = new DataView(buf);
  fields.forEach((name, r) => {
    for (let i = 0; i < n; i++) {
      const t = (span * i) / (n - 1);
      const v = name === "t" ? t : fns[name] ? fns[name](t) : 0;
      dv.setFloat64(8 * (r * n + i), v, true);
    }
  });
  return dv;
}

/**
 * A saucer turning on a circle: centroid c + R e^{i t}, body angle phi = t. One period P
 * is a rigid rotation by P about c, so the looped trajectory must stay on the circle.
 */
export const circle = { cx: 0.4, cy: -0.2, R: 1.5 };
export const circleFns = {
  X: (t) => circle.cx + circle.R * Math.cos(t),
  Y: (t) => circle.cy + circle.R * Math.sin(t),
  phi: (t) => t,
  xi: (t) => 0.3 * Math.cos(2 * Math.PI * t), // the gait repeats each period P = 1
  eta: () => 0,
  spin: (t) => -2 * t,
  Vsx: (t) => -circle.R * Math.sin(t),
  Vsy: (t) => circle.R * Math.cos(t),
};

/** A saucer swimming along x at mean speed V, wobbling with period P (pure translation per loop). */
export const swim = { V: 0.2, A: 0.3, B: 0.1, P: 2 * Math.PI };
export const swimFns = {
  X: (t) => swim.V * t + swim.A * Math.sin((2 * Math.PI * t) / swim.P),
  Y: (t) => swim.B * Math.sin((4 * Math.PI * t) / swim.P),
  phi: (t) => 0.3 * Math.sin((2 * Math.PI * t) / swim.P),
  xi: (t) => 0.2 * Math.sin((2 * Math.PI * t) / swim.P),
  eta: () => 0.05,
  X0x: (t) => 0.05 * Math.cos((2 * Math.PI * t) / swim.P),
  X0y: (t) => 0.05 * Math.sin((2 * Math.PI * t) / swim.P),
};

/** The traits buildTrajectory takes. */
export function data(fns, { span, n, period, fields = FIELDS }) {
  return { fields, nSamples: n, frames: packed(fns, span, n, fields), period };
}

/** Defaults of readScene (saucer_edu.widgets.view.SaucerView's traits). */
export function scene(over = {}) {
  return {
    semiAxes: [1, 0.6],
    actuatorRadius: 0.1,
    railAngle: 0,
    meanVelocity: [0, 0],
    inertialRadius: 0,
    period: 2 * Math.PI,
    trailTime: 2 * Math.PI,
    secondsPerPeriod: 4,
    units: "",
    projector: false,
    ...over,
  };
}
