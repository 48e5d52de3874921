// Missions in the browser (pure; saucer_edu.core.missions, the reference:
// tests/test_engine_missions.py checks this module equal to it): five courses on the lab plane,
// a student's route of legs (a turn at rest, then whole periods of a smooth start) joined into
// one Controls motion that `simulate` sails from rest, the judge, the score (the kinetic energy
// the actuator supplies and takes back; nothing is lost in the ideal fluid), the planner's route
// and the strict `?mission=` link form.

import { kineticEnergyParts } from "./energy.js";
import { smoothStart } from "./gaits.js";
import { simulate } from "./motion.js";
import { DEG, formatF, formatG, reprFloat, reprStr } from "./pyformat.js";
import { robotFromEllipse } from "./robot.js";
import {
  hullStrokeLimit,
  planRoute,
  remainder,
  schedule,
  strokeShape,
  turnControls,
  unitDisplacement,
} from "./routes.js";
import { parseQsl } from "./state.js";

export const PSI = 0.0;
export const OMEGA = 1.0;
export const MAX_LEGS = 20;
export const MAX_LEG_PERIODS = 100;
export const MAX_ROUTE_PERIODS = 300;
export const MAX_LINK = 1000;
export const MAX_BUOY_DISTANCE = 10.0;
export const SAMPLES_PER_PERIOD = 64;
export const ENERGY_SAMPLES = 1024;
export const POST_RADIUS = 0.05;
const TWO_PI = 2.0 * Math.PI;
const RAD = Math.PI / 180.0; // math.radians

/** The gaits a leg may use: [label, phi_hat [rad], k] (missions.GAITS). */
export const GAITS = [
  ["smooth start, φ̂ = 1.2 rad, k = 3", 1.2, 3],
  ["smooth start, φ̂ = 0.6 rad, k = 3", 0.6, 3],
  ["smooth start, φ̂ = 1.8 rad, k = 3", 1.8, 3],
  ["smooth start, φ̂ = 1.2 rad, k = 5", 1.2, 5],
];

function valueError(message) {
  const e = new Error(message);
  e.name = "ValueError";
  return e;
}

/** Python's repr of an int (periods, k) or a float (everything else). */
const reprInt = (n) => String(n);

function memo(f) {
  const cache = new Map();
  return (...args) => {
    const key = args.join("|");
    if (!cache.has(key)) cache.set(key, f(...args));
    return cache.get(key);
  };
}

let robotCache = null;
/** The robot of every mission: Robot.from_ellipse(mass_ratio=0.5, aspect=2.0). */
export function missionRobot() {
  if (!robotCache) robotCache = robotFromEllipse(0.5, 2.0);
  return robotCache;
}

export function actuatorRadius(robot = missionRobot()) {
  return Math.sqrt((2.0 * robot.j) / robot.m);
}

const stroke = memo((k) => [
  hullStrokeLimit(missionRobot().semi_axes, PSI, actuatorRadius()),
  strokeShape(k),
]);

function checkK(name, value) {
  if (!Number.isInteger(value) || value < 1) {
    throw valueError(
      `${name} must be a positive integer, got ${Number.isInteger(value) ? reprInt(value) : reprFloat(value)}`,
    );
  }
  if (value < 3 || value % 2 === 0 || value > 9) {
    throw valueError(`${name} must be an odd integer from 3 to 9, got ${reprInt(value)}`);
  }
  return value;
}

/** Largest |zeta_hat| of a leg with harmonic k that keeps the disc inside the hull [m]. */
export function strokeLimit(k = 3) {
  const [limit, shape] = stroke(checkK("k", k));
  return limit / shape;
}

export const unitStep = memo((phiHat, k) => unitDisplacement(missionRobot(), PSI, phiHat, k));

function finite(name, x) {
  if (typeof x !== "number") throw valueError(`${name} must be a real number, got ${reprStr(String(x))}`);
  if (!Number.isFinite(x)) throw valueError(`${name} must be finite, got ${reprFloat(x)}`);
  return x;
}

// ---- legs ----------------------------------------------------------------------------------
/**
 * MissionLeg: {turn [deg], periods, zeta_hat [m], phi_hat [rad], k, total_periods, gait}, or a
 * ValueError with the core's message. `periods` and `k` are whole numbers, the rest floats.
 */
export function missionLeg({ turn = 0.0, periods = 0, zeta_hat = 0.5, phi_hat = 1.2, k = 3 } = {}) {
  const t = finite("turn", turn);
  if (!(t >= -180.0 && t <= 180.0)) {
    throw valueError(`turn must be between -180 and 180 degrees, got ${reprFloat(turn)}`);
  }
  if (typeof periods !== "number" || !Number.isInteger(periods)) {
    throw valueError(
      `periods must be a whole number, got ${typeof periods === "number" ? reprFloat(periods) : reprStr(String(periods))}`,
    );
  }
  const n = periods;
  if (!(n >= 0 && n <= MAX_LEG_PERIODS)) {
    throw valueError(`periods must be between 0 and ${MAX_LEG_PERIODS}, got ${reprInt(periods)}`);
  }
  let kk = checkK("k", k);
  let ph = finite("phi_hat", phi_hat);
  if (Math.abs(ph) > Math.PI)
    throw valueError(`phi_hat must be between -pi and pi, got ${reprFloat(phi_hat)}`);
  let z = finite("zeta_hat", zeta_hat);
  const lim = strokeLimit(kk);
  if (Math.abs(z) > lim * (1.0 + 1e-12)) {
    throw valueError(
      `zeta_hat = ${reprFloat(zeta_hat)} takes the actuator's disc outside the hull: with k = ${kk}, |zeta_hat| must be at most ${formatG(lim, 4)} m`,
    );
  }
  if (n > 0 && z === 0.0)
    throw valueError("zeta_hat must be non-zero for a leg with periods (an empty gait), got 0");
  if (n === 0 && t === 0.0)
    throw valueError("a leg must turn or run periods: turn = 0 and periods = 0 do nothing");
  if (n === 0) {
    z = 0.5;
    ph = 1.2;
    kk = 3;
  }
  return Object.freeze({
    turn: t + 0.0,
    periods: n,
    zeta_hat: z,
    phi_hat: ph,
    k: kk,
    total_periods: (t !== 0.0 ? 1 : 0) + n,
  });
}

/** The leg's smooth start on the mission robot's rail. */
export function legGait(leg) {
  return smoothStart(PSI, leg.phi_hat, leg.zeta_hat, leg.k);
}

/** missions._legs: a route's legs checked as a whole. */
export function checkLegs(legs) {
  if (!legs.length) throw valueError("legs must hold at least one leg, got an empty route");
  if (legs.length > MAX_LEGS) throw valueError(`legs may hold at most ${MAX_LEGS} legs, got ${legs.length}`);
  const total = legs.reduce((n, leg) => n + leg.total_periods, 0);
  if (total > MAX_ROUTE_PERIODS) {
    throw valueError(`the route takes ${total} periods; at most ${MAX_ROUTE_PERIODS} are sailed`);
  }
  return legs;
}

/** route_controls: the legs as one Controls motion from rest (phi0 = 0), and its periods. */
export function routeControls(legs) {
  checkLegs(legs);
  const robot = missionRobot();
  const sched = [];
  let p = 0;
  for (const leg of legs) {
    if (leg.turn !== 0.0) {
      sched.push([p, 1, turnControls(robot, OMEGA, leg.turn * RAD, 0.0)]);
      p += 1;
    }
    if (leg.periods) {
      sched.push([p, leg.periods, legGait(leg)]);
      p += leg.periods;
    }
  }
  return [schedule(robot, OMEGA, sched), p];
}

// ---- courses and levels ----------------------------------------------------------------------
export function gatePosts(g) {
  const nx = -Math.sin(g.direction);
  const ny = Math.cos(g.direction);
  const h = g.half_width;
  return [
    [g.x + h * nx, g.y + h * ny],
    [g.x - h * nx, g.y - h * ny],
  ];
}

const buoy = (x, y, radius = 0.15) => ({ x, y, radius });
const gate = (x, y, direction, half_width = 1.6) => ({ x, y, direction, half_width });
const dock = (x, y, heading, radius = 0.15, tolerance = 10.0 * RAD) => ({ x, y, heading, radius, tolerance });

/** Direction of travel of a leg of GAITS[0] with zeta_hat > 0 and no turn [rad]. */
export function ahead() {
  const [, ph, k] = GAITS[0];
  const d0 = unitStep(ph, k);
  return Math.atan2(d0[1], d0[0]) - ph;
}

function frame(u, w) {
  const th = ahead();
  const c = Math.cos(th);
  const s = Math.sin(th);
  return [u * c - w * s, u * s + w * c];
}

function makeLevel(number, title, goal, task, course, leastEnergy = false, lesson = "") {
  return Object.freeze({ number, title, goal, task, course, least_energy: leastEnergy, lesson });
}

let levelsCache = null;
/** The five levels, in order (LEVELS[0] is level 1). */
export function levels() {
  if (levelsCache) return levelsCache;
  const th = ahead();
  const g1 = frame(1.6, 0.0);
  const g2 = frame(3.4, 1.8);
  levelsCache = [
    makeLevel(
      1,
      "Straight ahead",
      "Find out what sets how far the saucer goes in a leg of whole periods.",
      "Reach the buoy straight ahead.",
      { buoys: [buoy(...frame(1.0, 0.0))], gates: [], dock: null },
      false,
      "Each period of a smooth start moves the saucer by the same step, in proportion to its amplitude ζ̂: the distance sets the periods and the amplitude.",
    ),
    makeLevel(
      2,
      "A right angle",
      "Find out how a saucer whose stroke runs along one rail changes its direction of travel.",
      "Reach the buoy at 90° to your left. What must change in the gait?",
      { buoys: [buoy(...frame(0.0, 1.0))], gates: [], dock: null },
      false,
      "The direction of travel turns with the body's heading: to go at a right angle, first turn the body at rest by spinning the actuator's disc.",
    ),
    makeLevel(
      3,
      "Two gates",
      "Find out how to join legs so that a route passes points chosen in advance.",
      "Pass through gate 1, then gate 2, without touching a post.",
      { buoys: [], gates: [gate(...g1, th), gate(...g2, th + Math.PI / 2)], dock: null },
      false,
      "Legs joined at rest reach any point: plan where each leg must end.",
    ),
    makeLevel(
      4,
      "Docking",
      "Find out whether the saucer can choose where it ends and which way it faces.",
      "End in the dock, facing the way its outline shows (within 10°).",
      { buoys: [], gates: [], dock: dock(...frame(1.2, 0.8), Math.PI / 2) },
      false,
      "Position and heading are set apart: a turn at rest changes the heading and leaves the centroid where it is.",
    ),
    makeLevel(
      5,
      "Least energy",
      "Find out what a route's energy depends on.",
      "Reach the buoy with as little energy as you can: within 10 % of the least any gait of the list needs.",
      { buoys: [buoy(...frame(1.2, 0.0))], gates: [], dock: null },
      true,
      "Every period costs energy to swing the body and a larger stroke costs more: the cheapest route balances the gait's swing, its amplitude and the periods.",
    ),
  ];
  return levelsCache;
}

/** Level `number` (1 to 5); a ValueError naming the value otherwise. */
export function level(number) {
  if (typeof number !== "number" || !Number.isInteger(number)) {
    const shown = typeof number === "number" ? reprFloat(number) : reprStr(String(number));
    throw valueError(`level must be a whole number from 1 to 5, got ${shown}`);
  }
  if (!(number >= 1 && number <= 5))
    throw valueError(`level ${reprInt(number)} does not exist: levels are 1 to 5`);
  return levels()[number - 1];
}

/** At most this energy passes a least-energy level [J/m] (Level.energy_target); null otherwise. */
export function energyTarget(lvl) {
  if (!lvl.least_energy) return null;
  const b = lvl.course.buoys[0];
  return 1.1 * leastEnergyGait(Math.hypot(b.x, b.y))[3];
}

/** Level.with_buoy: the same level with its one buoy moved to (x, y) [m]. */
export function withBuoy(lvl, x, y) {
  const c = lvl.course;
  if (c.buoys.length !== 1 || c.gates.length || c.dock) {
    throw valueError(`level ${lvl.number} has no single buoy to move (x, y apply to levels 1, 2 and 5)`);
  }
  const px = finite("x", x);
  const py = finite("y", y);
  const [a, b] = missionRobot().semi_axes;
  if ((px / a) ** 2 + (py / b) ** 2 <= 1.0) {
    throw valueError(
      `the buoy at (x, y) = (${reprFloat(x)}, ${reprFloat(y)}) lies inside the hull at the start: put it outside the saucer`,
    );
  }
  if (Math.hypot(px, py) > MAX_BUOY_DISTANCE) {
    throw valueError(
      `the buoy at (x, y) = (${reprFloat(x)}, ${reprFloat(y)}) is farther than ${formatG(MAX_BUOY_DISTANCE)} m from the start`,
    );
  }
  if (lvl.least_energy) leastEnergyGait(Math.hypot(px, py));
  return makeLevel(
    lvl.number,
    lvl.title,
    lvl.goal,
    lvl.task,
    { buoys: [buoy(px, py, c.buoys[0].radius)], gates: [], dock: null },
    lvl.least_energy,
    lvl.lesson,
  );
}

// ---- score and judge -------------------------------------------------------------------------
/** Time [s], the energy the actuator supplies (the sum of the rises of T) and the peak of T
 * [J/m] of a rest-to-rest motion of the mission robot over `periods` periods. */
export function score(controls, periods) {
  const P = periods;
  const n = ENERGY_SAMPLES * P + 1;
  const robot = missionRobot();
  const end = TWO_PI * P;
  const step = end / (n - 1);
  let energy = 0;
  let peak = -Infinity;
  let prev = 0;
  for (let i = 0; i < n; i++) {
    const tau = i === n - 1 ? end : i * step;
    const parts = kineticEnergyParts(robot, controls, tau, OMEGA);
    let T = 0;
    for (const x of parts) T += x;
    if (i > 0 && T - prev > 0.0) energy += T - prev;
    if (T > peak) peak = T;
    prev = T;
  }
  return { time: (TWO_PI * P) / OMEGA, energy, peak_kinetic_energy: peak };
}

const periodEnergy = memo((phiHat, k, zetaHat) => score(smoothStart(PSI, phiHat, zetaHat, k), 1).energy);

/** least_energy_periods: [periods, energy [J/m]] of one straight leg covering `distance`. */
export function leastEnergyPeriods(distance, phiHat = GAITS[0][1], k = GAITS[0][2]) {
  const D = distance;
  if (!(D > 0)) throw valueError(`distance must be positive, got ${reprFloat(distance)}`);
  const s = unitStep(phiHat, k);
  const step = Math.hypot(s[0], s[1]);
  const zmax = strokeLimit(k);
  const n0 = Math.max(1, Math.ceil((D / (step * zmax)) * (1.0 - 1e-12)));
  if (n0 > MAX_LEG_PERIODS)
    throw valueError(`distance = ${reprFloat(distance)} takes more than ${MAX_LEG_PERIODS} periods`);
  let best = [n0, Infinity];
  for (let n = n0; n <= MAX_LEG_PERIODS; n++) {
    const e = n * periodEnergy(phiHat, k, D / (n * step));
    if (e < best[1]) best = [n, e];
    else if (e > 1.5 * best[1]) break;
  }
  return best;
}

/** least_energy_gait: [phi_hat, k, periods, energy] of the cheapest one-leg route. */
export const leastEnergyGait = memo((distance) => {
  let best = null;
  for (const [, ph, k] of GAITS) {
    let r;
    try {
      r = leastEnergyPeriods(distance, ph, k);
    } catch (e) {
      if (e.name === "ValueError") continue;
      throw e;
    }
    if (best === null || r[1] < best[3]) best = [ph, k, r[0], r[1]];
  }
  if (best === null) {
    throw valueError(
      `distance = ${reprFloat(distance)} takes more than ${MAX_LEG_PERIODS} periods with every gait`,
    );
  }
  return best;
});

function segPointDistance(X, Y, from, qx, qy) {
  const out = [];
  for (let i = from; i < X.length - 1; i++) {
    const ax = X[i];
    const ay = Y[i];
    const dx = X[i + 1] - ax;
    const dy = Y[i + 1] - ay;
    const L2 = dx * dx + dy * dy;
    let t = L2 > 0 ? ((qx - ax) * dx + (qy - ay) * dy) / L2 : 0.0;
    t = Math.min(Math.max(t, 0.0), 1.0);
    out.push(Math.hypot(ax + t * dx - qx, ay + t * dy - qy));
  }
  return out;
}

function crossings(X, Y, g) {
  const [p0, p1] = gatePosts(g);
  const nx = Math.cos(g.direction);
  const ny = Math.sin(g.direction);
  const mx = (p0[0] + p1[0]) / 2;
  const my = (p0[1] + p1[1]) / 2;
  const ex = p1[0] - p0[0];
  const ey = p1[1] - p0[1];
  const E2 = ex * ex + ey * ey;
  const out = [];
  for (let i = 0; i < X.length - 1; i++) {
    const sa = (X[i] - mx) * nx + (Y[i] - my) * ny;
    const sb = (X[i + 1] - mx) * nx + (Y[i + 1] - my) * ny;
    if (!(sa < 0.0 && sb >= 0.0)) continue;
    const t = sa / (sa - sb !== 0 ? sa - sb : 1.0);
    const x = X[i] + t * (X[i + 1] - X[i]);
    const y = Y[i] + t * (Y[i + 1] - Y[i]);
    const along = ((x - p0[0]) * ex + (y - p0[1]) * ey) / E2;
    if (along >= 0.0 && along <= 1.0) out.push(i);
  }
  return out;
}

function postHits(tr, posts) {
  const [a, b] = missionRobot().semi_axes;
  for (const [px, py] of posts) {
    for (let i = 0; i < tr.X.length; i++) {
      const c = Math.cos(tr.phi[i]);
      const s = Math.sin(tr.phi[i]);
      const dx = px - tr.X[i];
      const dy = py - tr.Y[i];
      const xi = c * dx + s * dy;
      const eta = -s * dx + c * dy;
      if ((xi / (a + POST_RADIUS)) ** 2 + (eta / (b + POST_RADIUS)) ** 2 <= 1.0) return true;
    }
  }
  return false;
}

const check = (name, passed, text) => ({ name, passed, text });

/** judge: what a sailed route achieved on the level's course, check by check. */
export function judge(lvl, tr, sc) {
  const n = tr.X.length;
  const checks = [];
  const c = lvl.course;
  let after = 0;
  c.buoys.forEach((b, j) => {
    const i = j + 1;
    const d = segPointDistance(tr.X, tr.Y, after, b.x, b.y);
    const hit = d.findIndex((x) => x <= b.radius);
    if (hit >= 0) {
      after += hit;
      const t = tr.t[Math.min(after + 1, n - 1)];
      checks.push(check(`buoy ${i}`, true, `Buoy ${i} reached after ${formatF(t, 0)} s.`));
    } else {
      const closest = Math.min(...d);
      checks.push(
        check(
          `buoy ${i}`,
          false,
          `Buoy ${i} missed: the closest the centroid came was ${formatF(closest, 2)} m (it must come within ${formatF(b.radius, 2)} m).`,
        ),
      );
      after = n - 1;
    }
  });
  c.gates.forEach((g, j) => {
    const i = j + 1;
    const cross = crossings(tr.X, tr.Y, g).filter((x) => x >= after);
    if (cross.length) {
      after = cross[0];
      checks.push(check(`gate ${i}`, true, `Gate ${i} passed after ${formatF(tr.t[after + 1], 0)} s.`));
    } else {
      checks.push(
        check(
          `gate ${i}`,
          false,
          `Gate ${i} not passed${i > 1 ? " after the one before" : ""}: the path must cross the line between its posts, going the way its arrow points.`,
        ),
      );
      after = n - 1;
    }
  });
  if (c.gates.length) {
    const touched = postHits(tr, c.gates.flatMap(gatePosts));
    checks.push(check("posts", !touched, touched ? "A post touched the hull." : "No post touched."));
  }
  if (c.dock) {
    const dk = c.dock;
    const dist = Math.hypot(tr.X[n - 1] - dk.x, tr.Y[n - 1] - dk.y);
    const off = Math.abs(remainder(tr.phi[n - 1] - dk.heading, TWO_PI));
    checks.push(
      check(
        "dock",
        dist <= dk.radius,
        `The route ends ${formatF(dist, 2)} m from the dock (within ${formatF(dk.radius, 2)} m passes).`,
      ),
    );
    checks.push(
      check(
        "heading",
        off <= dk.tolerance,
        `The body ends ${formatF(off * DEG, 0)}° off the dock's heading (within ${formatF(dk.tolerance * DEG, 0)}° passes).`,
      ),
    );
  }
  const target = energyTarget(lvl);
  if (target !== null) {
    const ok = sc.energy <= target;
    checks.push(
      check(
        "energy",
        ok,
        `Energy ${formatG(sc.energy, 4)} J/m ${ok ? "is" : "is more than"} the target ${formatG(target, 4)} J/m.`,
      ),
    );
  }
  return checks;
}

// ---- sailing ---------------------------------------------------------------------------------
/** sail_route: integrate `controls` for `periods` periods, score and judge them on `lvl`. */
export function sailRoute(lvl, legs, controls, periods) {
  const tr = simulate(missionRobot(), controls, OMEGA, periods, SAMPLES_PER_PERIOD * periods + 1);
  const sc = score(controls, periods);
  const checks = judge(lvl, tr, sc);
  return {
    level: lvl,
    legs: [...legs],
    controls,
    periods,
    trajectory: tr,
    score: sc,
    checks,
    passed: checks.every((c) => c.passed),
  };
}

/** sail: a student's route on a level (route_controls, simulate from rest, score, judge). */
export function sail(lvl, legs) {
  const [controls, periods] = routeControls(legs);
  return sailRoute(lvl, legs, controls, periods);
}

function plannerWaypoints(lvl) {
  const c = lvl.course;
  const pts = c.buoys.map((b) => [b.x, b.y]);
  for (const g of c.gates) {
    const n = [Math.cos(g.direction), Math.sin(g.direction)];
    const s = 0.4;
    pts.push([g.x - s * n[0], g.y - s * n[1]], [g.x + s * n[0], g.y + s * n[1]]);
  }
  let heading = null;
  if (c.dock) {
    pts.push([c.dock.x, c.dock.y]);
    heading = c.dock.heading;
  }
  let strokeMax = null;
  let [, ph, k] = GAITS[0];
  if (lvl.least_energy) {
    const b = c.buoys[0];
    const D = Math.hypot(b.x, b.y);
    let periods;
    [ph, k, periods] = leastEnergyGait(D);
    const u = unitStep(ph, k);
    strokeMax = (D / (periods * Math.hypot(u[0], u[1]))) * stroke(k)[1] * (1.0 + 1e-9);
  }
  return [pts, heading, strokeMax, ph, k];
}

/** planner_route: the planner's route for a level ("plan it for me"). */
export function plannerRoute(lvl) {
  const [pts, heading, strokeMax, ph, k] = plannerWaypoints(lvl);
  return planRoute(missionRobot(), pts, {
    omega: OMEGA,
    tolerance: 1e-3,
    psi: PSI,
    phiHat: ph,
    k,
    heading,
    maxStroke: strokeMax,
  });
}

/** planned_legs: a planner's route as mission legs (a turn and its straight leg are one leg). */
export function plannedLegs(route) {
  const out = [];
  let turn = 0.0;
  for (const leg of route.legs) {
    if (leg.kind === "turn") {
      if (turn !== 0.0) out.push(missionLeg({ turn, periods: 0 }));
      turn = leg.turn * DEG;
    } else if (leg.kind === "straight") {
      const g = leg.gait;
      out.push(missionLeg({ turn, periods: leg.periods, zeta_hat: g.zeta_hat, phi_hat: g.phi_hat, k: g.k }));
      turn = 0.0;
    }
  }
  if (turn !== 0.0) out.push(missionLeg({ turn, periods: 0 }));
  return out;
}

/** "Plan it for me": the planner's route sailed on the level, as legs. */
export function sailPlanned(lvl) {
  const route = plannerRoute(lvl);
  const legs = plannedLegs(route);
  return sailRoute(lvl, legs, route.controls, route.periods);
}

// ---- links -----------------------------------------------------------------------------------
/** Python's `$`: the end, or just before a newline at the end; \d: any decimal digit. */
const NUMBER = /^[+-]?(\p{Nd}+(\.\p{Nd}*)?|\.\p{Nd}+)([eE][+-]?\p{Nd}{1,3})?\n?$/u;
const LEG_KEYS = { t: "turn", n: "periods", z: "zeta_hat", f: "phi_hat", k: "k" };

/** Unicode decimal digits as ASCII (Python's float() and int() read every script's digits). */
function asciiDigits(text) {
  return text.replace(/\p{Nd}/gu, (ch) => {
    let c = ch.codePointAt(0);
    let zero = c;
    while (/\p{Nd}/u.test(String.fromCodePoint(zero - 1))) zero--;
    c -= zero;
    return String(c % 10);
  });
}

function num(where, text) {
  if (!NUMBER.test(text)) throw valueError(`${where} must be a number, got ${reprStr(text)}`);
  const x = Number(asciiDigits(text).trim());
  if (!Number.isFinite(x)) throw valueError(`${where} must be finite, got ${reprStr(text)}`);
  return x;
}

/** Shortest text that reads back as x, without a trailing ".0". */
function fmt(x) {
  const r = reprFloat(x);
  return r.endsWith(".0") ? r.slice(0, -2) : r;
}

/** to_link: the `?mission=` value for a level, an optional buoy [x, y] and a route. */
export function toLink(number, legs = [], buoyAt = null) {
  const lvl = level(number);
  let head = String(lvl.number);
  if (buoyAt !== null) {
    withBuoy(lvl, ...buoyAt);
    head += `,x${fmt(buoyAt[0])},y${fmt(buoyAt[1])}`;
  }
  const parts = [head];
  if (legs.length) checkLegs(legs);
  for (const leg of legs) {
    const f = [];
    if (leg.turn !== 0.0) f.push(`t${fmt(leg.turn)}`);
    if (leg.periods) {
      f.push(`n${leg.periods}`, `z${fmt(leg.zeta_hat)}`);
      if (leg.phi_hat !== 1.2) f.push(`f${fmt(leg.phi_hat)}`);
      if (leg.k !== 3) f.push(`k${leg.k}`);
    }
    parts.push(f.join(","));
  }
  return parts.join("/");
}

/** parse_link: {level, legs, buoy} of a `?mission=` value, read strictly (the core's messages). */
export function parseLink(text) {
  if (typeof text !== "string") throw valueError(`mission must be text, got ${String(text)}`);
  const length = [...text].length;
  if (length > MAX_LINK)
    throw valueError(`mission is ${length} characters long; at most ${MAX_LINK} are read`);
  const parts = text.split("/");
  if (parts.length - 1 > MAX_LEGS) {
    throw valueError(`mission holds ${parts.length - 1} legs; at most ${MAX_LEGS} are allowed`);
  }
  const head = parts[0].split(",");
  if (!/^\p{Nd}{1,3}$/u.test(head[0])) {
    throw valueError(`mission level must be a whole number from 1 to 5, got ${reprStr(head[0])}`);
  }
  let lvl = level(Number(asciiDigits(head[0])));
  let buoyAt = null;
  if (head.length > 1) {
    const fields = {};
    for (const tok of head.slice(1)) {
      const key = tok ? String.fromCodePoint(tok.codePointAt(0)) : "";
      if (!tok || !(key === "x" || key === "y") || key in fields) {
        throw valueError(
          `mission level field ${reprStr(tok)} is unknown or repeated (x and y place the buoy)`,
        );
      }
      fields[key] = num(`mission buoy ${key}`, tok.slice(1));
    }
    if (!("x" in fields && "y" in fields)) {
      throw valueError(`mission buoy needs both x and y, got ${reprStr(parts[0])}`);
    }
    buoyAt = [fields.x, fields.y];
    try {
      lvl = withBuoy(lvl, ...buoyAt);
    } catch (e) {
      if (e.name !== "ValueError") throw e;
      throw valueError(`mission buoy: ${e.message}`);
    }
  }
  const legs = [];
  parts.slice(1).forEach((part, i) => {
    const where = `mission leg ${i + 1}`;
    const kw = {};
    for (const tok of part.split(",")) {
      const key = tok ? String.fromCodePoint(tok.codePointAt(0)) : "";
      if (!tok || !(key in LEG_KEYS)) {
        throw valueError(`${where}: unknown field ${reprStr(tok)} (fields are t, n, z, f, k)`);
      }
      const name = LEG_KEYS[key];
      if (name in kw) throw valueError(`${where}: field ${reprStr(key)} is repeated in ${reprStr(part)}`);
      let x = num(`${where} ${name}`, tok.slice(1));
      if (name === "periods" || name === "k") {
        if (!Number.isInteger(x) || Math.abs(x) > 10 ** 6) {
          throw valueError(`${where} ${name} must be a whole number, got ${reprStr(tok.slice(1))}`);
        }
        x = Math.trunc(x) + 0;
      }
      kw[name] = x;
    }
    try {
      legs.push(missionLeg(kw));
    } catch (e) {
      if (e.name !== "ValueError") throw e;
      throw valueError(`${where}: ${e.message}`);
    }
  });
  if (legs.length) {
    try {
      checkLegs(legs);
    } catch (e) {
      throw valueError(`mission route: ${e.message}`);
    }
  }
  return { level: lvl, legs, buoy: buoyAt };
}

/** mission.split_query: [the query without its mission parameter, the mission value or null]. */
export function splitQuery(query) {
  const q = query.startsWith("?") ? query.slice(1) : query;
  if (!q.includes("mission")) return [query, null];
  const pairs = parseQsl(q);
  const rest = pairs.filter(([k]) => k !== "mission");
  const found = pairs.find(([k]) => k === "mission");
  const enc = (s) =>
    encodeURIComponent(s)
      .replace(/%2F/g, "/")
      .replace(/%2C/g, ",")
      .replace(/%3A/g, ":")
      .replaceAll("%20", "+");
  return [rest.map(([k, v]) => `${enc(k)}=${enc(v)}`).join("&"), found ? found[1] : null];
}
