// The picture of each lecture widget, from the widget's result (js/engine/lectures.js): the
// same content as the matplotlib figure of saucer_edu.lecture_widgets (curves, arrows, bars,
// the hull), every axis labelled with its unit or "dimensionless". Pure: returns a picture
// object that plot.js paints.

const PALETTE = {
  body: "#0072B2",
  actuator: "#D55E00",
  trail: "#009E73",
  mean: "#CC79A7",
  grey: "#999999",
};

const arrowItem = (to, color) => ({ t: "arrow", from: [0, 0], to, color, width: 2.5 });
const sample = (n, lo, hi) => Array.from({ length: n }, (_, i) => lo + ((hi - lo) * i) / (n - 1));

/** The finite values, sorted (for percentiles). */
function sortedFinite(values) {
  const v = Float64Array.from(values).filter(Number.isFinite);
  return v.sort();
}

/** Percentile q of sorted values (linear interpolation, as numpy's default). */
function percentile(v, q) {
  if (!v.length) return Number.NaN;
  const pos = (q / 100) * (v.length - 1);
  const i = Math.floor(pos);
  return i + 1 < v.length ? v[i] + (pos - i) * (v[i + 1] - v[i]) : v[i];
}

/** Streamlines on the speed, one frame ("lab" or "body"), as plots.flow_field draws it. */
function flowPanel(res, frame, n = 61) {
  const f = res.flow;
  const [a, b] = f.semiAxes;
  const L = 2.6 * Math.max(a, b);
  const psi = new Float64Array(n * n);
  const speed = new Float64Array(n * n);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const x = -L + (2 * L * i) / (n - 1);
      const y = -L + (2 * L * j) / (n - 1);
      psi[j * n + i] = f.stream(x, y, frame);
      const [u, v] = f.velocity(x, y, frame);
      speed[j * n + i] = Math.hypot(u, v);
    }
  }
  const grid = { x0: -L, x1: L, y0: -L, y1: L, nx: n, ny: n };
  const top = percentile(sortedFinite(speed), 98);
  const items = [{ t: "raster", ...grid, values: speed, vmax: Math.max(top, 1e-300) }];
  const finite = sortedFinite(psi);
  const n1 = finite.length;
  const ptp = n1 ? finite[n1 - 1] - finite[0] : 0;
  if (n1 && ptp > 1e-14 * (1 + Math.max(Math.abs(finite[0]), Math.abs(finite[n1 - 1])))) {
    const lo = percentile(finite, 1);
    const hi = percentile(finite, 99);
    const levels = sample(25, lo, hi);
    if (frame === "body") levels.push(f.stream(a, 0, "body"));
    items.push({ t: "contours", ...grid, values: psi, levels, color: "rgba(255,255,255,0.9)", width: 0.8 });
  }
  items.push({ t: "ellipse", cx: 0, cy: 0, rx: a, ry: b, fill: "#d9d9d9", stroke: "#333333", width: 1.5 });
  return {
    title: `${frame === "lab" ? "seen from the lab" : "seen from the body"}; colour: speed 0 to ${top.toPrecision(3)} m/s`,
    xlabel: "X [m]",
    ylabel: "Y [m]",
    xlim: [-L, L],
    ylim: [-L, L],
    equal: true,
    items,
  };
}

function flowPicture(res) {
  return { panels: [flowPanel(res, "lab"), flowPanel(res, "body")] };
}

function addedMassPicture(res) {
  const [a, b] = res.hull || [1.0, 1.0];
  const v = [res.lambda1, res.lambda2, res.Lambda];
  return {
    panels: [
      {
        weight: 2.2,
        title: res.hull ? "the hull these added masses imply" : "no fluid: no hull is implied (drawn round)",
        xlabel: "ξ [dimensionless, longer semi-axis = 1]",
        ylabel: "η [dimensionless]",
        xlim: [-1.3, 1.3],
        ylim: [-1.3, 1.3],
        equal: true,
        items: [
          {
            t: "ellipse",
            cx: 0,
            cy: 0,
            rx: a,
            ry: b,
            fill: "rgba(86,180,233,0.35)",
            stroke: PALETTE.body,
            width: 2,
          },
          { t: "line", x: [-1.25, 1.25], y: [0, 0], color: PALETTE.grey, width: 1, dash: [4, 3] },
          { t: "line", x: [0, 0], y: [-1.25, 1.25], color: PALETTE.grey, width: 1, dash: [4, 3] },
        ],
      },
      {
        weight: 1,
        ylabel: "λ₁, λ₂, Λ [dimensionless]",
        xlim: [-0.6, 2.6],
        ylim: [-0.35, 0.55],
        xticks: [
          [0, "λ₁"],
          [1, "λ₂"],
          [2, "Λ"],
        ],
        items: [
          { t: "bars", x: [0, 1, 2], y: v, colors: [PALETTE.body, PALETTE.body, PALETTE.actuator] },
          { t: "hline", y: 0, color: PALETTE.grey, width: 0.8 },
          {
            t: "text",
            x: 2,
            y: res.Lambda + (res.Lambda >= 0 ? 0.03 : -0.03),
            text: `${res.Lambda >= 0 ? "+" : ""}${res.Lambda.toFixed(3)}`,
            baseline: res.Lambda >= 0 ? "bottom" : "top",
          },
        ],
      },
    ],
  };
}

function tumblingPicture(res) {
  const p = res.path;
  const g = res.gait;
  return {
    panels: [
      {
        xlabel: "X [dimensionless]",
        ylabel: "Y [dimensionless]",
        equal: true,
        items: [
          { t: "line", x: p.X, y: p.Y, color: PALETTE.trail, width: 1.5 },
          arrowItem([30 * res.V[0], 30 * res.V[1]], PALETTE.mean),
          arrowItem([g.xi0, g.eta0], PALETTE.actuator),
          { t: "dots", x: [0], y: [0], color: "#000000", r: 3 },
        ],
        legend: [
          { label: "path, 6 periods", color: PALETTE.trail },
          { label: "30 × V̄* = 30 ωΛ(η₀, ξ₀)", color: PALETTE.mean },
          { label: "(ξ₀, η₀)", color: PALETTE.actuator },
        ],
      },
    ],
  };
}

function railPicture(res) {
  const psi = res.gait.psi;
  return {
    panels: [
      {
        xlabel: "X [dimensionless]",
        ylabel: "Y [dimensionless]",
        xlim: [-1.2, 1.2],
        ylim: [-1.2, 1.2],
        equal: true,
        items: [
          {
            t: "line",
            x: [-Math.cos(psi), Math.cos(psi)],
            y: [-Math.sin(psi), Math.sin(psi)],
            color: PALETTE.trail,
            width: 5,
            alpha: 0.6,
          },
          arrowItem([10 * res.V[0], 10 * res.V[1]], PALETTE.mean),
          { t: "dots", x: [10 * res.V_sim[0]], y: [10 * res.V_sim[1]], color: PALETTE.actuator, r: 5 },
        ],
        legend: [
          { label: "rail (body at φ = 0)", color: PALETTE.trail },
          { label: "10 × V̄* (closed form)", color: PALETTE.mean },
          { label: "10 × V̄ simulated", color: PALETTE.actuator, kind: "dot" },
        ],
        legendPos: "ll",
      },
    ],
  };
}

function besselPicture(res, phiHatMax = 4.6) {
  const opt = res.optimum;
  const here = res.robot.Lambda < 0 ? -res.along : res.along;
  return {
    panels: [
      {
        xlabel: "φ̂ [rad]",
        ylabel: "signed mean speed [dimensionless, ω = 1]",
        xlim: [-0.05 * phiHatMax, 1.05 * phiHatMax],
        items: [
          { t: "vspan", x0: Math.PI, x1: phiHatMax, color: "rgba(221,221,221,0.5)" },
          { t: "hline", y: 0, color: PALETTE.grey, width: 0.8 },
          { t: "line", x: res.curve[0], y: res.curve[1], color: PALETTE.body, width: 2 },
          { t: "vline", x: opt, color: "#000000", width: 1, dash: [2, 3] },
          { t: "dots", x: [res.gait.phi_hat], y: [here], color: PALETTE.actuator, r: 5 },
        ],
        legend: [
          { label: "ω|Λ|b₁ J₁(φ̂)", color: PALETTE.body },
          { label: `optimum φ̂* = ${opt.toFixed(4)}`, color: "#000000", dash: [2, 3] },
          { label: "this gait", color: PALETTE.actuator, kind: "dot" },
          { label: "φ̂ > π: swings past a half turn", color: "#cccccc", kind: "box" },
        ],
        legendPos: "ur",
      },
    ],
  };
}

function epsilonPicture(res) {
  const k = 0.5 * Math.abs(res.robot.Lambda);
  const e = Array.from({ length: 50 }, (_, i) => 10 ** (-3 + (3 * i) / 49));
  return {
    panels: [
      {
        xlabel: "ε = φ̂ = b₁ [dimensionless]",
        ylabel: "mean speed [dimensionless, ω = 1]",
        xlog: true,
        ylog: true,
        xlim: [10 ** -3.15, 10 ** 0.15],
        ylim: [k * 10 ** -6.3, k * 10 ** 0.3],
        items: [
          { t: "line", x: e, y: e.map((x) => k * x * x), color: PALETTE.body, width: 2 },
          { t: "dots", x: [res.eps], y: [res.speed_sim], color: PALETTE.actuator, r: 5 },
        ],
        legend: [
          { label: "½ω|Λ|ε² (linear law)", color: PALETTE.body },
          { label: "simulated", color: PALETTE.actuator, kind: "dot" },
        ],
      },
    ],
  };
}

function engineeringPicture(res) {
  return {
    panels: [
      {
        title: "in the body: orbit (dashed) and actuator disc",
        xlabel: "ξ [m]",
        ylabel: "η [m]",
        xlim: [-0.6, 0.6],
        ylim: [-0.4, 0.4],
        equal: true,
        items: [
          {
            t: "ellipse",
            cx: 0,
            cy: 0,
            rx: res.alpha,
            ry: res.beta,
            fill: "#e8f1f8",
            stroke: PALETTE.body,
            width: 2,
          },
          {
            t: "ellipse",
            cx: 0,
            cy: 0,
            rx: res.A,
            ry: res.A,
            stroke: PALETTE.actuator,
            dash: [5, 4],
            width: 1.5,
          },
          { t: "ellipse", cx: 0, cy: res.A, rx: res.r, ry: res.r, fill: PALETTE.actuator, alpha: 0.8 },
        ],
      },
    ],
  };
}

function smoothStartPicture(res) {
  return {
    panels: [
      {
        title: `k = ${res.k}`,
        ylabel: "mean velocity along (sin ψ, cos ψ) [dimensionless]",
        xlim: [-0.6, 2.6],
        xticks: [
          [0, "simulated"],
          [1, "corrected WJ"],
          [2, "printed WJ"],
        ],
        items: [
          {
            t: "bars",
            x: [0, 1, 2],
            y: [res.simulated, res.corrected, res.printed],
            colors: [PALETTE.trail, PALETTE.body, PALETTE.actuator],
          },
          { t: "hline", y: 0, color: PALETTE.grey, width: 0.8 },
        ],
      },
    ],
  };
}

function dragPicture(res) {
  const k = Array.from(res.speeds, (_, i) => i + 1);
  const speeds = Array.from(res.speeds);
  const top = Math.max(res.ideal, res.steady ?? 0, ...speeds);
  const items = [
    { t: "line", x: k, y: speeds, color: PALETTE.actuator, width: 1.5 },
    { t: "dots", x: k, y: speeds, color: PALETTE.actuator, r: 2 },
    { t: "hline", y: res.ideal, color: PALETTE.body, width: 1.5, dash: [6, 4] },
  ];
  const legend = [
    { label: "speed over each period", color: PALETTE.actuator },
    { label: "ideal fluid", color: PALETTE.body, dash: [6, 4] },
  ];
  if (res.steady !== null) {
    items.push({ t: "hline", y: res.steady, color: "#555555", width: 1.5, dash: [2, 3] });
    legend.push({ label: "after long times", color: "#555555", dash: [2, 3] });
  }
  return {
    panels: [
      {
        xlabel: "period number [dimensionless]",
        ylabel: "speed [dimensionless]",
        xlim: [1 - 0.05 * (k.length - 1), k.length + 0.05 * (k.length - 1)],
        ylim: [0, 1.4 * (top > 0 ? top : 1)], // room above for the legend
        items,
        legend,
        legendPos: "ur",
      },
    ],
  };
}

/** The picture of each widget the engine computes, with its size [CSS px]. */
export const PICTURES = {
  flow: { draw: flowPicture, size: [880, 380] },
  added_mass: { draw: addedMassPicture, size: [640, 340] },
  tumbling: { draw: tumblingPicture, size: [600, 360] },
  rail: { draw: railPicture, size: [440, 400] },
  bessel: { draw: besselPicture, size: [600, 360] },
  epsilon: { draw: epsilonPicture, size: [600, 360] },
  engineering: { draw: engineeringPicture, size: [520, 360] },
  smooth_start_k: { draw: smoothStartPicture, size: [520, 340] },
  drag: { draw: dragPicture, size: [600, 360] },
};
