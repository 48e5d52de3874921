// The app's state (pure; saucer_edu.state): the parameter registry, validation of untrusted
// values with the app's messages, the link format (?gait=...&lambda1=..., ?preset=...),
// the presets of the paper's examples, and the robot and gait a state describes.

import { smoothStart, tumbling, zigzag } from "./gaits.js";
import { simplestOptimum } from "./optimal.js";
import { formatF, formatG, parseFloatPy, reprFloat, reprStr } from "./pyformat.js";
import { makeRobot, robotFromEllipse, robotFromLambdas } from "./robot.js";

export const HARMONICS = 6;
export const K_CHOICES = [3, 5, 7, 9, 11, 13, 15];
export const GAITS = ["zigzag", "tumbling", "smooth"];
export const ROBOT_MODES = ["lambdas", "ellipse", "physical"];
export const UNITS = ["dimensionless", "SI"];
export const MAX_TEXT = 64;

/** A ValueError: the message is what the app shows. */
export function valueError(message) {
  const e = new Error(message);
  e.name = "ValueError";
  return e;
}

const SUB = "₀₁₂₃₄₅₆₇₈₉";
const BIG = [0.0, 1e4];
function P(name, label, def, bounds, opts = {}) {
  return {
    name,
    label,
    default: def,
    bounds,
    step: 0.01,
    groups: [],
    unit: "",
    url: "",
    fmt: 6,
    slider: null,
    readout: false,
    ...opts,
    key: opts.url || name,
  };
}

/** Every numeric parameter, in the order of the controls and of links (state.PARAMS). */
export const PARAMS = {};
for (const p of [
  P("lambda1", "λ₁", 2 / 9, [0.01, 0.98], { groups: ["robot:lambdas"] }),
  P("lambda2", "λ₂", 1 / 9, [0.01, 0.98], { groups: ["robot:lambdas"] }),
  P("mass_ratio", "g = m/M", 0.5, [0.05, 5.0], { groups: ["robot:ellipse"] }),
  P("aspect", "h = α/β", 2.0, [0.2, 5.0], { groups: ["robot:ellipse"] }),
  P("alpha", "α [m]", 1.5, [0.1, 10.0], { groups: ["robot:ellipse"], unit: "m" }),
  P("M", "M", 1.0, [0.01, 1e4], { groups: ["robot:physical"], unit: "kg", slider: [0.01, 10.0] }),
  P("m", "m", 0.5, [0.01, 1e4], { groups: ["robot:physical"], unit: "kg", slider: [0.01, 10.0] }),
  P("mu1", "μ₁", 0.3, BIG, { groups: ["robot:physical"], unit: "kg", slider: [0.0, 10.0] }),
  P("mu2", "μ₂", 1.2, BIG, { groups: ["robot:physical"], unit: "kg", slider: [0.0, 10.0] }),
  P("J_body", "Jᵇ", 0.2, BIG, { groups: ["robot:physical"], unit: "kg m²", slider: [0.0, 10.0] }),
  P("J_fluid", "Jᶠ", 0.1, BIG, { groups: ["robot:physical"], unit: "kg m²", slider: [0.0, 10.0] }),
  P("j", "j", 0.05, [1e-4, 1e4], { groups: ["robot:physical"], unit: "kg m²", slider: [1e-4, 10.0] }),
  P("omega", "ω", 1.0, [0.1, 20.0], { step: 0.05, groups: ["common"], unit: "rad/s" }),
  P("psi", "ψ", 0.3, [-Math.PI, Math.PI], { groups: ["gait:zigzag", "gait:smooth"], unit: "rad" }),
  P("phi_hat", "φ̂", 1.84, [-5.0, 5.0], { groups: ["gait:zigzag", "gait:smooth"], unit: "rad" }),
  P("xi0", "ξ₀", 0.4, [-2.0, 2.0], { groups: ["gait:tumbling"], unit: "m" }),
  P("eta0", "η₀", -0.25, [-2.0, 2.0], { groups: ["gait:tumbling"], unit: "m" }),
  P("zeta_hat", "ζ̂", 0.5, [-2.0, 2.0], { groups: ["gait:smooth"], unit: "m" }),
  ...["a", "b"].flatMap((c) =>
    [1, 2, 3, 4, 5, 6].map((n) =>
      P(`${c}${n}`, `${c}${SUB[n]}`, c === "b" && n === 1 ? 1.0 : 0.0, [-2.0, 2.0], {
        groups: ["fourier"],
        unit: "m",
      }),
    ),
  ),
  // beyond the paper: a linear drag on the hull; the static edition keeps the ideal fluid
  P("drag_xi", "drag c_ξ", 0.0, [0.0, 100.0], { groups: ["drag"], unit: "kg/(m s)", slider: [0.0, 0.5] }),
  P("drag_eta", "drag c_η", 0.0, [0.0, 100.0], { groups: ["drag"], unit: "kg/(m s)", slider: [0.0, 0.5] }),
])
  PARAMS[p.name] = p;

export const CHOICES = { gait: GAITS, robot: ROBOT_MODES, k: K_CHOICES, units: UNITS };

/** Names of the parameters shown in `group`, in order. */
export function paramsIn(group) {
  return Object.values(PARAMS)
    .filter((p) => p.groups.includes(group))
    .map((p) => p.name);
}

/** Length in code points, as Python's len(str). */
function cpLength(s) {
  return [...s].length;
}

function label(name) {
  return PARAMS[name] ? PARAMS[name].label : name;
}

/** Parse one untrusted numeric value and check it against its bounds (state._num). */
export function parseNumber(name, value) {
  const lab = label(name);
  let x;
  if (typeof value === "boolean" || value === null || value === undefined) {
    throw valueError(
      `${lab}: ${value === null || value === undefined ? "None" : value ? "True" : "False"} is not a number`,
    );
  }
  if (typeof value === "string") {
    if (cpLength(value) > MAX_TEXT) throw valueError(`${lab}: the text is too long to be a number`);
    x = parseFloatPy(value.trim().replaceAll("−", "-"));
    if (x === null) throw valueError(`${lab}: ${reprStr(value)} is not a number`);
  } else if (typeof value === "number") x = value;
  else throw valueError(`${lab}: ${Array.isArray(value) ? "list" : typeof value} is not a number`);
  if (!Number.isFinite(x)) {
    throw valueError(
      `${lab} must be a finite number, got ${typeof value === "string" ? reprStr(value) : reprFloat(value)}`,
    );
  }
  const [lo, hi] = PARAMS[name].bounds;
  if (!(lo <= x && x <= hi))
    throw valueError(`${lab} must be between ${formatG(lo)} and ${formatG(hi)}, got ${formatG(x)}`);
  return x;
}

function parseChoice(name, value, choices) {
  if (typeof value === "string" && cpLength(value) > MAX_TEXT)
    throw valueError(`${name}: the text is too long`);
  let v = value;
  let shown;
  if (name === "k") {
    const f = typeof value === "number" ? value : typeof value === "string" ? parseFloatPy(value) : null;
    if (f === null || Number.isNaN(f) || typeof value === "boolean") {
      throw valueError(
        `k must be an odd integer from 3 to 15, got ${typeof value === "string" ? reprStr(value) : String(value)}`,
      );
    }
    if (!Number.isFinite(f))
      throw valueError(
        `k must be an odd integer from 3 to 15, got ${typeof value === "string" ? reprStr(value) : String(value)}`,
      );
    v = Math.trunc(f);
    shown = String(v);
  } else shown = typeof value === "string" ? reprStr(value) : String(value);
  if (!choices.includes(v)) throw valueError(`${name} must be one of ${choices.join(", ")}, got ${shown}`);
  return v;
}

function parseBool(name, value) {
  if (typeof value === "boolean") return value;
  if (typeof value === "string" && ["1", "true", "yes", "on"].includes(value.toLowerCase())) return true;
  if (typeof value === "string" && ["0", "false", "no", "off", ""].includes(value.toLowerCase()))
    return false;
  throw valueError(
    `${name} must be true or false, got ${typeof value === "string" ? reprStr(value) : String(value)}`,
  );
}

function isIdentifier(s) {
  return /^[\p{L}\p{Nl}_][\p{L}\p{Nl}\p{Mn}\p{Mc}\p{Nd}\p{Pc}]*$/u.test(s);
}

/**
 * A state: {gait, robot, k, units, projector, preset, values: {name: number}} with every
 * parameter in `values` (defaults filled in).
 */
export function defaultState() {
  const values = {};
  for (const p of Object.values(PARAMS)) values[p.name] = p.default;
  return {
    gait: "zigzag",
    robot: "lambdas",
    k: 3,
    units: "dimensionless",
    projector: false,
    preset: "",
    values,
  };
}

/** A validated copy of `state` with some parameters changed (AppState.replace). */
export function replace(state, changes) {
  const out = { ...state, values: { ...state.values } };
  const items = changes instanceof Map ? [...changes] : Object.entries(changes);
  for (const [key, value] of items) {
    if (typeof key !== "string" || cpLength(key) > MAX_TEXT) throw valueError("unknown parameter");
    if (key === "a" || key === "b") {
      if (!Array.isArray(value) || value.length !== HARMONICS)
        throw valueError(`${key} must hold ${HARMONICS} coefficients`);
      value.forEach((c, i) => {
        out.values[`${key}${i + 1}`] = parseNumber(`${key}${i + 1}`, c);
      });
    } else if (key in PARAMS) out.values[key] = parseNumber(key, value);
    else if (key in CHOICES) out[key] = parseChoice(key, value, CHOICES[key]);
    else if (key === "projector") out.projector = parseBool(key, value);
    else if (key === "preset") out.preset = [...String(value)].slice(0, MAX_TEXT).join("");
    else {
      const shown = isIdentifier(key) ? key : reprStr(key);
      throw valueError(`unknown parameter ${reprStr(shown)}`);
    }
  }
  return out;
}

/** Do two states show the same (AppState equality: the preset name aside)? */
export function sameState(s, t) {
  if (
    s.gait !== t.gait ||
    s.robot !== t.robot ||
    s.k !== t.k ||
    s.units !== t.units ||
    s.projector !== t.projector
  )
    return false;
  return Object.keys(PARAMS).every((n) => s.values[n] === t.values[n]);
}

/** AppState.from_mapping: ``preset`` first, the other keys override it. */
export function fromMapping(values, base = null) {
  let state = base || defaultState();
  const rest = new Map(values instanceof Map ? values : Object.entries(values));
  if (rest.has("preset")) {
    state = presetState(String(rest.get("preset")));
    rest.delete("preset");
  }
  return replace(state, rest);
}

/** urllib.parse.parse_qsl(q, keep_blank_values=True). */
export function parseQsl(q) {
  const out = [];
  for (const part of q.split("&")) {
    if (!part) continue;
    const i = part.indexOf("=");
    const [k, v] = i >= 0 ? [part.slice(0, i), part.slice(i + 1)] : [part, ""];
    const dec = (s) => {
      const t = s.replaceAll("+", " ");
      try {
        return decodeURIComponent(t);
      } catch {
        return unquoteReplace(t);
      }
    };
    out.push([dec(k), dec(v)]);
  }
  return out;
}

/** Percent-decoding with U+FFFD for bad UTF-8, as Python's unquote(errors="replace"). */
function unquoteReplace(s) {
  const bytes = [];
  for (let i = 0; i < s.length; i++) {
    if (s[i] === "%" && /^[0-9a-fA-F]{2}$/.test(s.slice(i + 1, i + 3))) {
      bytes.push(Number.parseInt(s.slice(i + 1, i + 3), 16));
      i += 2;
    } else for (const b of new TextEncoder().encode(s[i])) bytes.push(b);
  }
  return new TextDecoder("utf-8", { fatal: false }).decode(new Uint8Array(bytes));
}

/** AppState.from_query: a link's query string; parameters not in it keep `base`'s values. */
export function fromQuery(query, base = null) {
  if (query.length > 4096) throw valueError("the link is too long");
  const q = query.startsWith("?") ? query.slice(1) : query;
  const byKey = Object.fromEntries(Object.values(PARAMS).map((p) => [p.key, p.name]));
  const pairs = new Map();
  for (const [k, v] of parseQsl(q)) {
    const name = k in PARAMS ? k : (byKey[k] ?? k);
    pairs.set(name, v); // dict(pairs): the first place, the last value
  }
  return fromMapping(pairs, base);
}

function same(x, y) {
  return Math.abs(x - y) <= Math.max(1e-9 * Math.max(Math.abs(x), Math.abs(y)), 1e-12);
}

/** quote_plus of urllib.parse.urlencode. */
function quotePlus(s) {
  return encodeURIComponent(s)
    .replace(/[!'()*]/g, (c) => `%${c.charCodeAt(0).toString(16).toUpperCase()}`)
    .replaceAll("%20", "+");
}

/** AppState.to_query: what differs from the defaults, plus the gait. */
export function toQuery(state) {
  const d = defaultState();
  const items = [["gait", state.gait]];
  if (state.robot !== d.robot) items.push(["robot", state.robot]);
  for (const p of Object.values(PARAMS)) {
    const v = state.values[p.name];
    if (!same(v, p.default)) items.push([p.key, reprFloat(v + 0.0)]);
  }
  if (state.k !== d.k) items.push(["k", String(state.k)]);
  if (state.units !== d.units) items.push(["units", state.units]);
  if (state.projector !== d.projector) items.push(["projector", state.projector ? "1" : "0"]);
  return items.map(([k, v]) => `${quotePlus(k)}=${quotePlus(v)}`).join("&");
}

/** The robot of a state and a note for the student ("" when there is nothing to say). */
export function buildRobot(state) {
  const v = state.values;
  if (state.robot === "lambdas") {
    if (v.lambda1 + v.lambda2 < 1.0) return [robotFromLambdas(v.lambda1, v.lambda2), ""];
    const m = 0.5 * (Math.max(v.lambda1, v.lambda2) + 1.0);
    return [
      robotFromLambdas(v.lambda1, v.lambda2, m),
      `λ₁ + λ₂ ≥ 1: no neutrally buoyant ellipse has these λ; showing a heavier body with actuator mass ${formatG(m, 3)} of the total.`,
    ];
  }
  if (state.robot === "ellipse") return [robotFromEllipse(v.mass_ratio, v.aspect, v.alpha), ""];
  return [
    makeRobot({ M: v.M, m: v.m, mu1: v.mu1, mu2: v.mu2, J_body: v.J_body, J_fluid: v.J_fluid, j: v.j }),
    "",
  ];
}

/** The gait of a state (ValueError for an empty gait, as the core says it). */
export function buildGait(state) {
  const v = state.values;
  if (state.gait === "tumbling") {
    if (v.xi0 === 0 && v.eta0 === 0)
      throw valueError("Tumbling needs xi0 or eta0 non-zero (an empty gait), got 0, 0");
    return tumbling(v.xi0, v.eta0);
  }
  if (state.gait === "smooth") {
    if (v.zeta_hat === 0)
      throw valueError(`zeta_hat must be non-zero (an empty gait), got ${reprFloat(v.zeta_hat)}`);
    return smoothStart(v.psi, v.phi_hat, v.zeta_hat, state.k);
  }
  const a = {};
  const b = {};
  for (let n = 1; n <= HARMONICS; n++) {
    if (v[`a${n}`]) a[n] = v[`a${n}`];
    if (v[`b${n}`]) b[n] = v[`b${n}`];
  }
  if (!Object.keys(a).length && !Object.keys(b).length)
    throw valueError("all Fourier coefficients are zero: the actuator does not move");
  return zigzag(v.psi, v.phi_hat, a, b);
}

// ---- presets (saucer_edu.core.examples.presets) -----------------------------------------

/** What the preset buttons say. */
export const PRESET_LABELS = {
  "ex1-rail-xi": "Ex. 1 · rail along ξ",
  "ex1-rail-eta": "Ex. 1 · rail along η",
  "ex1-sine": "Ex. 1 · sine terms only",
  "ex1-cosine": "Ex. 1 · cosine terms only",
  "ex2-simplest": "Ex. 2 · simplest zigzag",
  "ex3-smooth": "Ex. 3 · smooth start",
  "ex4-small-angle": "Ex. 4 · small body angle",
  "ex5-small-all": "Ex. 5 · small angle and stroke",
  "ex6-engineering": "Ex. 6 · robot in water",
  tumbling: "Tumbling",
};

let presetCache = null;

/** The paper's examples: {name: {title, description, robot, gait: {...}, omega, units}}. */
export function presets() {
  if (presetCache) return presetCache;
  const r = robotFromLambdas(2 / 9, 1 / 9);
  const opt = simplestOptimum();
  const e6 = robotFromEllipse(0.5, 2.0, 3.0, 1000.0);
  const w6 = 2 * Math.PI * 1.0;
  const speed6 = w6 * Math.abs(e6.Lambda) * 1.0;
  const zz = (psi, phiHat, a, b) => ({ kind: "zigzag", psi, phi_hat: phiHat, a, b });
  const items = [
    [
      "ex1-rail-xi",
      "Example 1: rail along ξ (ψ = 0)",
      "Oscillating along the ξ axis, the robot swims along the other axis: V = ωΛ(W1, W2) with W2 = b1 J1.",
      r,
      zz(0.0, 1.2, {}, { 1: 1.0 }),
      1.0,
    ],
    [
      "ex1-rail-eta",
      "Example 1: rail along η (ψ = π/2)",
      "Rail along η: V = ωΛ(W2, −W1), perpendicular to the rail again.",
      r,
      zz(Math.PI / 2, 1.2, {}, { 1: 1.0 }),
      1.0,
    ],
    [
      "ex1-sine",
      "Example 1: sine terms only (W1 = 0)",
      "All a_n = 0: V = ωΛ W2 (sin ψ, cos ψ), direction set by the rail.",
      r,
      zz(0.6, 1.2, {}, { 1: 1.0, 3: 0.3 }),
      1.0,
    ],
    [
      "ex1-cosine",
      "Example 1: cosine terms only (W2 = 0)",
      "All b_n = 0: V = ωΛ W1 (cos ψ, −sin ψ); only even a_n propel.",
      r,
      zz(0.6, 2.0, { 2: 1.0 }, {}),
      1.0,
    ],
    [
      "ex2-simplest",
      "Example 2: the simplest zigzag at its optimum",
      `ζ_τ = b1 sin τ, φ̂ = ${formatF(opt, 4)}: the fastest single-harmonic gait, |V| = 0.582 ω|Λ| b1.`,
      r,
      zz(0.3, opt, {}, { 1: 1.0 }),
      1.0,
    ],
    [
      "ex3-smooth",
      "Example 3: smooth start from rest",
      "φ = φ̂ cos τ, ζ_τ = ζ̂ (cos τ − cos 3τ): body, actuator and fluid all start at rest.",
      r,
      { kind: "smooth", psi: 0.3, phi_hat: 1.2, zeta_hat: 0.5, k: 3 },
      1.0,
    ],
    [
      "ex4-small-angle",
      "Example 4: small body angle",
      "φ̂ ≪ 1: V ≈ ½ ωΛ b1 φ̂ (sin ψ, cos ψ), linear in φ̂.",
      r,
      zz(0.3, 0.2, {}, { 1: 1.0 }),
      1.0,
    ],
    [
      "ex5-small-all",
      "Example 5: small angle and small amplitude",
      "φ̂, b1 ≪ 1: speed ∝ ε², spin σ ≈ σ̂ cos τ.",
      r,
      zz(0.3, 0.2, {}, { 1: 0.2 }),
      1.0,
    ],
    [
      "ex6-engineering",
      "Example 6: a robot in water, 1 Hz, 1 m",
      `Ellipse 6 m × 3 m, g = 1/2, tumbling with the paper's 1 m actuator orbit at 1 Hz (the smallest such ellipse whose actuator disc stays inside the hull; the paper's 'robot of size 1 m' cannot carry this orbit): ${formatF(speed6, 2)} m/s.`,
      e6,
      { kind: "tumbling", xi0: 0.0, eta0: 1.0 },
      w6,
      "SI",
    ],
    [
      "tumbling",
      "Tumbling locomotion",
      "φ = −τ: the actuator orbits and the robot swims at a constant V* = ωΛ(η0, ξ0) with no oscillation.",
      r,
      { kind: "tumbling", xi0: 0.4, eta0: -0.25 },
      1.0,
    ],
  ];
  presetCache = Object.fromEntries(
    items.map(([name, title, description, robot, gait, omega, units = ""]) => [
      name,
      { name, title, description, robot, gait, omega, units },
    ]),
  );
  return presetCache;
}

/** The state of one preset (ValueError naming the choices for an unknown name). */
export function presetState(name) {
  const ps = presets();
  if (!Object.hasOwn(ps, name)) {
    const chars = [...name];
    const shown = chars.length <= MAX_TEXT ? name : `${chars.slice(0, MAX_TEXT).join("")}…`;
    throw valueError(`unknown preset ${reprStr(shown)}; choose one of ${Object.keys(ps).join(", ")}`);
  }
  const p = ps[name];
  const r = p.robot;
  const g = p.gait;
  const s = { omega: p.omega, units: p.units === "SI" ? "SI" : "dimensionless" };
  if (p.units === "SI") {
    const [aXi, aEta] = r.semi_axes;
    Object.assign(s, { robot: "ellipse", mass_ratio: r.m / r.M, aspect: aXi / aEta, alpha: aXi });
  } else Object.assign(s, { robot: "lambdas", lambda1: r.lambda1, lambda2: r.lambda2 });
  if (g.kind === "tumbling") Object.assign(s, { gait: "tumbling", xi0: g.xi0, eta0: g.eta0 });
  else if (g.kind === "smooth")
    Object.assign(s, { gait: "smooth", psi: g.psi, phi_hat: g.phi_hat, zeta_hat: g.zeta_hat, k: g.k });
  else {
    const a = [];
    const b = [];
    for (let n = 1; n <= HARMONICS; n++) {
      a.push(g.a[n] ?? 0.0);
      b.push(g.b[n] ?? 0.0);
    }
    Object.assign(s, { gait: "zigzag", psi: g.psi, phi_hat: g.phi_hat, a, b });
  }
  return { ...replace(defaultState(), s), preset: name };
}
