// What the app shows for one state (pure; saucer_edu.state.evaluate, readouts, shape_panel,
// charts, most_efficient_state, and the traits the dashboard sends to the view).

import { besselJs } from "./bessel.js";
import { ENERGY_PARTS, energyBudget } from "./energy.js";
import { flowLayer } from "./flow_layer.js";
import { zigzag } from "./gaits.js";
import { exactTrajectory, linspace, simulate, trajectoryMeanVelocity } from "./motion.js";
import { mostEfficientCoefficients } from "./optimal.js";
import { DEG, formatE, formatG } from "./pyformat.js";
import { displacementPerPeriod, shapeLoop, shapeSpaceField } from "./shape.js";
import { buildGait, buildRobot, HARMONICS, replace, valueError } from "./state.js";

/** Evaluate a state: everything the readouts, the view and the panels need. */
/** Closer than this to the X axis is on it [deg] (state.evaluation.AXIS_SNAP_DEG). */
export const AXIS_SNAP_DEG = 1e-9;

/** A direction [deg] with the round-off of a vector along the X axis removed (as the core). */
export function axisSnapped(deg) {
  if (Math.abs(deg) < AXIS_SNAP_DEG) return 0.0;
  if (Math.abs(deg) > 180.0 - AXIS_SNAP_DEG) return 180.0;
  return deg;
}

export function evaluate(state) {
  if (state.values.drag_xi !== 0 || state.values.drag_eta !== 0) {
    throw valueError(
      "the drag extension (beyond the paper) is computed by the Python app only; this page shows the ideal fluid: set the drag to 0",
    );
  }
  const [robot, note] = buildRobot(state);
  const gait = buildGait(state);
  const w = state.values.omega;
  const traj = exactTrajectory(robot, gait, w, 1, 501);
  const v = gait.meanVelocity(robot, w);
  const sim = simulate(robot, gait, w, 1, 3);
  const vs = [(sim.X[2] - sim.X[0]) / sim.duration, (sim.Y[2] - sim.Y[0]) / sim.duration];
  const speed = Math.hypot(v[0], v[1]);
  const scale = Math.max(speed, 1e-300);
  const agreement = speed > 0 ? Math.hypot(vs[0] - v[0], vs[1] - v[1]) / scale : Math.hypot(vs[0], vs[1]);
  let budget = null;
  try {
    budget = energyBudget(robot, gait, w);
  } catch (e) {
    if (e.name !== "ValueError") throw e;
  }
  let inertialRadius = 0;
  for (let i = 0; i < traj.X0.length; i++)
    inertialRadius = Math.max(inertialRadius, Math.hypot(traj.X0[i], traj.Y0[i]));
  const displacement = displacementPerPeriod(robot, gait, w);
  const si = state.units === "SI";
  const dlen = Math.hypot(displacement[0], displacement[1]);
  const [flowHull, bodyVelocity] = flowLayer(robot, gait, traj); // fluid layer (issue 21)
  return {
    state,
    robot,
    gait,
    trajectory: traj,
    mean_velocity: v,
    speed,
    direction_deg: speed > 0 ? axisSnapped(Math.atan2(v[1], v[0]) * DEG) : 0.0,
    energy_ratio: gait.energyRatio(robot),
    simulated_mean_velocity: vs,
    agreement,
    inertial_radius: inertialRadius,
    note,
    displacement,
    displacement_length: dlen,
    displacement_deg:
      dlen > 0 ? axisSnapped(Math.atan2(displacement[1] + 0.0, displacement[0] + 0.0) * DEG) : 0.0,
    budget,
    kinetic_energy_ratio: budget ? budget.kinetic_energy_ratio : Number.NaN,
    length_unit: si ? "m" : "",
    velocity_unit: si ? "m/s" : "",
    flow_hull: flowHull,
    body_velocity: bodyVelocity,
  };
}

function energyText(s) {
  return Number.isFinite(s.energy_ratio) ? formatG(s.energy_ratio, 5) : "∞ (no mean motion)";
}

function displacementText(s) {
  const unit = s.length_unit ? ` ${s.length_unit}` : "";
  if (s.speed === 0) return `0${unit} (no mean motion)`;
  return `${formatG(s.displacement_length, 6)}${unit} at ${formatG(s.displacement_deg + 0.0, 4)}°`;
}

function keRatioText(s) {
  const c = s.kinetic_energy_ratio;
  if (s.speed === 0) return "∞ (no mean motion)";
  if (Number.isNaN(c)) return "not known (quadrature did not converge)";
  return Number.isFinite(c) ? formatG(c, 5) : "∞ (no mean motion)";
}

/** The readouts: [[key, label, text, unit], ...] in the order shown (state.readouts). */
export function readouts(s) {
  const vu = s.velocity_unit;
  const rows = [
    ["mean-speed", "mean speed |V̄*|", formatG(s.speed, 6), vu],
    [
      "mean-velocity",
      "mean velocity",
      `(${formatG(s.mean_velocity[0] + 0.0, 6)}, ${formatG(s.mean_velocity[1] + 0.0, 6)})`,
      vu,
    ],
    ["mean-direction", "direction", formatG(s.direction_deg, 5), "°"],
    ["energy-ratio", "energy ratio ⟨|Ṽ*|²⟩/|V̄*|²", energyText(s), ""],
    ["displacement", "displacement per period", displacementText(s), ""],
    ["cost-of-transport", "kinetic-energy ratio ⟨T⟩/(½(M+m)|V̄|²)", keRatioText(s), ""],
    ["lambda1-value", "λ₁", formatG(s.robot.lambda1, 6), ""],
    ["lambda2-value", "λ₂", formatG(s.robot.lambda2, 6), ""],
    ["Lambda", "Λ = λ₂ − λ₁", formatG(s.robot.Lambda, 6), ""],
    ["agreement", "closed form vs simulation", formatE(s.agreement, 2), "relative"],
  ];
  if (s.state.units === "SI")
    rows.push(["frequency", "frequency f = ω/2π", formatG(s.state.values.omega / (2 * Math.PI), 5), "Hz"]);
  return rows;
}

/** {key: text} of the readouts. */
export function readoutTexts(s) {
  return Object.fromEntries(readouts(s).map(([k, , t]) => [k, t]));
}

/** What follows a readout's number: ° directly, other units after a space. */
export function after(unit) {
  return unit === "°" ? unit : unit ? ` ${unit}` : "";
}

/** The readouts as one sentence for the view's live region (minus signs spoken). */
export function spoken(rows) {
  return `${rows
    .map(([, l, t, u]) => `${l} ${t}${after(u)}`)
    .join("; ")
    .replaceAll("-", "\u2212")}.`;
}

export const SHAPE_GRID = 64;
export const SHAPE_SAMPLES = 257;

/** The shape-space panel's traits: {shape_frames: Float64Array, shape_info} (pack_shape). */
export function shapeTraits(s) {
  const text = displacementText(s);
  const info = {
    n_loop: 0,
    n_phi: 0,
    n_zeta: 0,
    extent: [],
    displacement: [s.displacement[0], s.displacement[1]],
    text,
    units: s.length_unit,
    message: "",
  };
  if (s.gait.kind === "tumbling") {
    info.message =
      "Tumbling has no loop in shape space: the body angle φ = −τ winds by −2π every period and the actuator circles instead of sliding on a rail.";
    return { shape_frames: new Float64Array(0), shape_info: info };
  }
  const loop = shapeLoop(s.gait, SHAPE_SAMPLES);
  const r = shapeSpaceField(s.robot, s.gait, SHAPE_GRID, SHAPE_GRID, SHAPE_SAMPLES);
  const np = r.phi.length;
  const nz = r.zeta.length;
  const hx = (r.phi[np - 1] - r.phi[0]) / (np - 1);
  const hy = (r.zeta[nz - 1] - r.zeta[0]) / (nz - 1);
  Object.assign(info, {
    n_loop: loop.phi.length,
    n_phi: np,
    n_zeta: nz,
    extent: [r.phi[0] - hx / 2, r.phi[np - 1] + hx / 2, r.zeta[0] - hy / 2, r.zeta[nz - 1] + hy / 2],
  });
  const out = new Float64Array(2 * loop.phi.length + nz * np + 2 * np);
  let o = 0;
  for (const a of [loop.phi, loop.zeta, r.winding, r.field[0], r.field[1]]) {
    for (let i = 0; i < a.length; i++) out[o++] = a[i];
  }
  return { shape_frames: out, shape_info: info, loop, region: r };
}

const TAU_TICKS = ["0", "π/2", "π", "3π/2", "2π"].map((t, k) => [(k * Math.PI) / 2, t]);
const PATH_PERIODS = 4;

function unitText(u) {
  return u ? ` [${u}]` : " (dimensionless)";
}

function series(name, x, y, style = "line", color = "blue") {
  return { name, x: Float64Array.from(x), y: Float64Array.from(y), style, color };
}

function chart(key, title, xlabel, ylabel, ser, opts = {}) {
  return {
    key,
    title,
    xlabel,
    ylabel,
    series: ser,
    kind: "xy",
    categories: [],
    xticks: [],
    equal: false,
    log: false,
    note: "",
    ...opts,
  };
}

/** The plots panel (state.charts): speed vs phi_hat or the path, energy split, sigma, budget. */
export function charts(s, samples = 240) {
  const si = s.state.units === "SI";
  const g = s.gait;
  const w = s.state.values.omega;
  const out = [];
  if (g.kind === "zigzag") {
    const ph = linspace(0, Math.max(4.0, 1.25 * Math.abs(g.phi_hat)), samples);
    const A = Object.entries(g.a).map(([n, c]) => [Number(n), c]);
    const B = Object.entries(g.b).map(([n, c]) => [Number(n), c]);
    const N = Math.max(0, ...A.map(([n]) => n), ...B.map(([n]) => n));
    const k = w * s.robot.Lambda;
    const c = Math.cos(g.psi);
    const sn = Math.sin(g.psi);
    const speed = new Float64Array(samples);
    for (let i = 0; i < samples; i++) {
      const J = besselJs(N, ph[i]);
      let W1 = 0;
      let W2 = 0;
      for (const [n, a] of A) if (n % 2 === 0) W1 += a * J[n];
      for (const [n, b] of B) if (n % 2 === 1) W2 += b * J[n];
      speed[i] = Math.hypot(k * (W1 * c + W2 * sn), k * (-W1 * sn + W2 * c));
    }
    out.push(
      chart(
        "speed",
        "mean speed vs φ̂ (eq. V-final)",
        "φ̂ [rad]",
        `mean speed |V̄*|${unitText(s.velocity_unit)}`,
        [
          series("|V̄*| (Bessel series)", ph, speed),
          series("this gait", [Math.abs(g.phi_hat)], [s.speed], "point", "vermillion"),
        ],
      ),
    );
  } else {
    const path = exactTrajectory(s.robot, g, w, PATH_PERIODS, 4 * samples + 1);
    out.push(
      chart(
        "path",
        `path of the centroid over ${PATH_PERIODS} periods`,
        `X${unitText(s.length_unit)}`,
        `Y${unitText(s.length_unit)}`,
        [
          series("centroid path", path.X, path.Y, "line", "green"),
          series("start", [path.X[0]], [path.Y[0]], "point", "vermillion"),
        ],
        { equal: true },
      ),
    );
  }
  const tr = s.trajectory;
  const v = trajectoryMeanVelocity(tr);
  const mean2 = v[0] * v[0] + v[1] * v[1];
  const ratio = s.energy_ratio;
  let osc2;
  if (Number.isFinite(ratio)) osc2 = mean2 * ratio;
  else {
    let acc = 0;
    const n = tr.U_star.length - 1;
    for (let i = 0; i < n; i++) acc += tr.U_star[i] ** 2 + tr.V_star[i] ** 2;
    osc2 = acc / n;
  }
  out.push(
    chart(
      "energy-split",
      "active motion: mean and oscillating",
      "",
      `|V*|² per unit mass${unitText(si ? "m²/s²" : "")}`,
      [series("", [0, 1], [mean2, osc2], "bar", "green")],
      {
        kind: "bars",
        categories: ["mean |V̄*|²", "oscillating ⟨|Ṽ*|²⟩"],
        note: `energy ratio ${energyText(s)}`,
      },
    ),
  );
  const tau = linspace(0, 2 * Math.PI, samples);
  const sig = tau.map((t) => g.sigma(s.robot, t, w));
  out.push(
    chart(
      "sigma",
      "actuator spin σ(τ) the gait needs",
      "τ = ωt [rad]",
      `σ${si ? " [rad/s]" : " [rad per time unit]"}`,
      [series("σ(τ)", tau, sig, "line", "vermillion")],
      {
        xticks: TAU_TICKS,
      },
    ),
  );
  if (s.budget) {
    const parts = Object.values(s.budget.parts);
    out.push(
      chart(
        "energy-budget",
        "whole energy budget: mean kinetic energy",
        `mean kinetic energy${unitText(si ? "J/m" : "")}`,
        "",
        [
          series(
            "",
            parts.map((_, i) => i),
            parts,
            "bar",
            "blue",
          ),
        ],
        {
          kind: "hbars",
          categories: Object.values(ENERGY_PARTS),
          log: true,
          note: `kinetic-energy ratio ⟨T⟩/(½(M+m)|V̄|²) ${keRatioText(s)}`,
        },
      ),
    );
  }
  return out;
}

/** pack_charts: the charts as [data (Float64Array), spec] (what ChartsView sends). */
export function packCharts(list) {
  const chunks = [];
  let offset = 0;
  const put = (a) => {
    for (const x of a)
      if (!Number.isFinite(x)) throw valueError("a chart series contains NaN or infinite values");
    chunks.push(a);
    offset += a.length;
    return [offset - a.length, a.length];
  };
  const spec = list.map((c) => ({
    key: c.key,
    title: c.title,
    xlabel: c.xlabel,
    ylabel: c.ylabel,
    kind: c.kind,
    categories: [...c.categories],
    xticks: c.xticks.map(([v, t]) => [v, t]),
    equal: c.equal,
    log: c.log,
    note: c.note,
    series: c.series.map((s) => ({ name: s.name, style: s.style, color: s.color, x: put(s.x), y: put(s.y) })),
  }));
  const data = new Float64Array(offset);
  let o = 0;
  for (const a of chunks) {
    data.set(a, o);
    o += a.length;
  }
  return [data, spec];
}

/** state.most_efficient_state: the zigzag of least energy ratio at this psi, phi_hat. */
export function mostEfficientState(state) {
  const [a, b] = mostEfficientCoefficients(state.values.phi_hat, HARMONICS);
  zigzag(state.values.psi, state.values.phi_hat, a, b);
  const seq = (m) => Array.from({ length: HARMONICS }, (_, i) => m[i + 1] ?? 0.0);
  return {
    ...replace(
      state,
      new Map([
        ["gait", "zigzag"],
        ["a", seq(a)],
        ["b", seq(b)],
      ]),
    ),
    preset: "",
  };
}

/** The semi-axes the view draws: the robot's, or a guess from the actuator's reach. */
export function viewAxes(s) {
  if (s.robot.semi_axes) return [...s.robot.semi_axes];
  const tau = linspace(0, 2 * Math.PI, 64);
  let r = 0;
  for (const t of tau) r = Math.max(r, Math.hypot(s.gait.xi(t), s.gait.eta(t)));
  return [1.6 * r, 1.0 * r];
}

export const FIELDS = ["t", "X", "Y", "phi", "xi", "eta", "spin", "X0x", "X0y", "Vsx", "Vsy"];
/** The fluid layer's rows after FIELDS (saucer_edu.widgets.view.FLOW_FIELDS). */
export const FLOW_FIELDS = ["Ub", "Vb", "Omega"];
const STRIP_KEYS = ["mean-speed", "mean-direction", "energy-ratio"];

/** The traits the dashboard sets on the view for a summary (Dashboard._push_view). */
export function viewTraits(s, rows) {
  const tr = s.trajectory;
  const n = tr.t.length;
  const src = [tr.t, tr.X, tr.Y, tr.phi, tr.xi, tr.eta, tr.spin, tr.X0, tr.Y0, tr.U_star, tr.V_star];
  const fields = [...FIELDS];
  if (s.body_velocity) {
    src.push(...s.body_velocity);
    fields.push(...FLOW_FIELDS);
  }
  const frames = new Float64Array(src.length * n);
  src.forEach((a, r) => {
    frames.set(a, r * n);
  });
  const axes = viewAxes(s);
  const shape = shapeTraits(s);
  return {
    frames,
    fields,
    n_samples: n,
    period: (2 * Math.PI) / s.state.values.omega,
    semi_axes: axes,
    rail_angle: s.gait.kind === "tumbling" ? null : s.gait.psi,
    mean_velocity: [s.mean_velocity[0], s.mean_velocity[1]],
    inertial_radius: s.inertial_radius,
    trail_time: 2 * tr.duration,
    actuator_radius: Math.min(...axes) / 5,
    units: s.length_unit,
    message: "",
    announce: spoken(rows),
    strip: rows.filter(([k]) => STRIP_KEYS.includes(k)).map(([, l, t, u]) => [l, `${t}${after(u)}`]),
    shape_frames: shape.shape_frames,
    shape_info: shape.shape_info,
    flow_hull: s.flow_hull,
  };
}
