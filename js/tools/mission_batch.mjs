// Run the engine's missions on a batch: JSON in on stdin, JSON out on stdout (one process for
// the whole batch; tests/test_engine_missions.py compares the answers with
// saucer_edu.core.missions).
//
//   input:  [{kind: "sail", level: 2, legs: [{turn, periods, zeta_hat, phi_hat, k}, ...]},
//            {kind: "link", text: "2/t90,n5,z0.5"}, {kind: "plan", level: 3},
//            {kind: "leg", leg: {...}}, {kind: "levels"}, ...]
//   output: [{error: "message"} | {...}, ...]

import * as M from "../engine/missions.js";

const EVERY = 16; // the trajectory: every 16th sample and the last

function sub(a) {
  const out = [];
  for (let i = 0; i < a.length; i += EVERY) out.push(a[i]);
  if (a.length && (a.length - 1) % EVERY) out.push(a[a.length - 1]);
  return out;
}

const legOut = (l) => ({
  turn: l.turn,
  periods: l.periods,
  zeta_hat: l.zeta_hat,
  phi_hat: l.phi_hat,
  k: l.k,
});

function voyage(v) {
  return {
    periods: v.periods,
    passed: v.passed,
    checks: v.checks.map((c) => [c.name, c.passed, c.text]),
    score: [v.score.time, v.score.energy, v.score.peak_kinetic_energy],
    legs: v.legs.map(legOut),
    X: sub(v.trajectory.X),
    Y: sub(v.trajectory.Y),
    phi: sub(v.trajectory.phi),
    n: v.trajectory.X.length,
  };
}

// JSON has no NaN or infinity: a leg's field may come as "nan", "inf" or "-inf"
const SPECIAL = { nan: Number.NaN, inf: Infinity, "-inf": -Infinity };
const numbers = (kw) =>
  Object.fromEntries(
    Object.entries(kw).map(([k, v]) => [k, typeof v === "string" && v in SPECIAL ? SPECIAL[v] : v]),
  );

function lvlOf(item) {
  let lvl = M.level(item.level);
  if (item.buoy) lvl = M.withBuoy(lvl, ...item.buoy);
  return lvl;
}

function one(item) {
  switch (item.kind) {
    case "leg":
      return { leg: legOut(M.missionLeg(numbers(item.leg))) };
    case "sail": {
      const legs = item.legs.map((kw) => M.missionLeg(numbers(kw)));
      const out = voyage(M.sail(lvlOf(item), legs));
      out.link = M.toLink(item.level, legs, item.buoy || null);
      return out;
    }
    case "plan": {
      const lvl = lvlOf(item);
      const route = M.plannerRoute(lvl);
      return {
        ...voyage(M.sailPlanned(lvl)),
        route_legs: route.legs.map((l) => [l.kind, l.periods, l.turn, l.start, l.end]),
        route_periods: route.periods,
        arrivals: route.arrivals,
      };
    }
    case "link": {
      const r = M.parseLink(item.text);
      return {
        level: r.level.number,
        buoys: r.level.course.buoys.map((b) => [b.x, b.y, b.radius]),
        legs: r.legs.map(legOut),
        buoy: r.buoy,
        link: M.toLink(r.level.number, r.legs, r.buoy),
      };
    }
    case "split":
      return { split: M.splitQuery(item.text) };
    case "levels":
      return {
        ahead: M.ahead(),
        stroke_limits: [3, 5, 7, 9].map((k) => M.strokeLimit(k)),
        levels: M.levels().map((l) => ({
          number: l.number,
          title: l.title,
          goal: l.goal,
          task: l.task,
          lesson: l.lesson,
          least_energy: l.least_energy,
          energy_target: M.energyTarget(l),
          buoys: l.course.buoys.map((b) => [b.x, b.y, b.radius]),
          gates: l.course.gates.map((g) => [g.x, g.y, g.direction, g.half_width, M.gatePosts(g)]),
          dock: l.course.dock
            ? [
                l.course.dock.x,
                l.course.dock.y,
                l.course.dock.heading,
                l.course.dock.radius,
                l.course.dock.tolerance,
              ]
            : null,
        })),
        least_energy: (item.distances || []).map((d) => {
          try {
            return M.leastEnergyGait(d);
          } catch (e) {
            return { error: e.message };
          }
        }),
      };
    default:
      throw new Error(`unknown kind ${item.kind}`);
  }
}

let text = "";
process.stdin.setEncoding("utf8");
process.stdin.on("data", (chunk) => {
  text += chunk;
});
process.stdin.on("end", () => {
  const items = JSON.parse(text);
  const results = items.map((item) => {
    try {
      return one(item);
    } catch (e) {
      return e.name === "ValueError"
        ? { error: e.message }
        : { error: `${e.name}: ${e.message}`, crash: true };
    }
  });
  process.stdout.write(JSON.stringify({ results }));
});
