// Run the engine on a batch of states: JSON in on stdin, JSON out on stdout (one process
// for the whole batch; tests/test_engine.py compares the answers with saucer_edu.core).
//
//   input:  [{query: "gait=zigzag&psi=0.3", full: false, step: 25}, ...]
//   output: [{error: "message"} | {readouts, numbers, arrays, ..., flow}, ...]
//
// `step` subsamples every long array (every step-th value and the last); `full` sends them
// whole. Integer arrays (the winding numbers) are sent whole as a compact string.

import * as E from "../engine/index.js";

function sub(a, step) {
  const out = [];
  for (let i = 0; i < a.length; i += step) out.push(a[i]);
  if (a.length && (a.length - 1) % step) out.push(a[a.length - 1]);
  return out;
}

function one(item) {
  let state;
  try {
    state = E.fromQuery(item.query);
  } catch (e) {
    return { error: e.message, stage: "state", kind: e.name };
  }
  const step = item.full ? 1 : item.step || 25;
  let s;
  try {
    s = E.evaluate(state);
  } catch (e) {
    return { error: e.message, stage: "evaluate", kind: e.name };
  }
  const rows = E.readouts(s);
  const view = E.viewTraits(s, rows);
  const shape = E.shapeTraits(s);
  const [data, spec] = E.packCharts(E.charts(s));
  const tr = s.trajectory;
  const arrays = {};
  for (const k of ["t", "X", "Y", "phi", "xi", "eta", "sigma", "spin", "X0", "Y0", "U_star", "V_star"])
    arrays[k] = sub(tr[k], step);
  const charts = spec.map((c) => ({
    ...c,
    series: c.series.map((ser) => ({
      ...ser,
      x: sub(data.subarray(ser.x[0], ser.x[0] + ser.x[1]), step),
      y: sub(data.subarray(ser.y[0], ser.y[0] + ser.y[1]), step),
    })),
  }));
  const out = {
    query: E.toQuery(state),
    preset: state.preset,
    readouts: rows,
    note: s.note,
    numbers: {
      mean_velocity: s.mean_velocity,
      speed: s.speed,
      direction_deg: s.direction_deg,
      energy_ratio: Number.isFinite(s.energy_ratio) ? s.energy_ratio : "inf",
      simulated_mean_velocity: s.simulated_mean_velocity,
      agreement: s.agreement,
      inertial_radius: s.inertial_radius,
      displacement: s.displacement,
      lambda1: s.robot.lambda1,
      lambda2: s.robot.lambda2,
      Lambda: s.robot.Lambda,
      J: s.robot.J,
      delta1: s.robot.delta1,
      delta2: s.robot.delta2,
      budget: s.budget ? s.budget.parts : null,
      budget_mean_velocity: s.budget ? s.budget.mean_velocity : null,
      kinetic_energy_ratio: s.budget
        ? Number.isFinite(s.budget.kinetic_energy_ratio)
          ? s.budget.kinetic_energy_ratio
          : "inf"
        : null,
    },
    arrays,
    view: {
      semi_axes: view.semi_axes,
      rail_angle: view.rail_angle,
      period: view.period,
      trail_time: view.trail_time,
      actuator_radius: view.actuator_radius,
      units: view.units,
      announce: view.announce,
      strip: view.strip,
    },
    shape: {
      info: shape.shape_info,
      loop_phi: shape.loop ? sub(shape.loop.phi, step) : [],
      loop_zeta: shape.loop ? sub(shape.loop.zeta, step) : [],
      grid_phi: shape.region ? Array.from(shape.region.phi) : [],
      grid_zeta: shape.region ? Array.from(shape.region.zeta) : [],
      field: shape.region ? shape.region.field.map((f) => Array.from(f)) : [],
      winding: shape.region ? Array.from(shape.region.winding).join(",") : "",
    },
    charts,
    flow: {
      hull: s.flow_hull,
      fields: view.fields.slice(E.FIELDS.length),
      Ub: s.body_velocity ? sub(s.body_velocity[0], step) : null,
      Vb: s.body_velocity ? sub(s.body_velocity[1], step) : null,
      Omega: s.body_velocity ? sub(s.body_velocity[2], step) : null,
    },
  };
  if (item.most_efficient) {
    try {
      const m = E.mostEfficientState(state);
      out.most_efficient = {
        query: E.toQuery(m),
        a: [1, 2, 3, 4, 5, 6].map((n) => m.values[`a${n}`]),
        b: [1, 2, 3, 4, 5, 6].map((n) => m.values[`b${n}`]),
      };
    } catch (e) {
      out.most_efficient = { error: e.message };
    }
  }
  return out;
}

let text = "";
process.stdin.setEncoding("utf8");
process.stdin.on("data", (chunk) => {
  text += chunk;
});
process.stdin.on("end", () => {
  const items = JSON.parse(text);
  const t0 = process.hrtime.bigint();
  const results = items.map((item) => {
    try {
      return one(item);
    } catch (e) {
      return { error: `${e.name}: ${e.message}`, stage: "crash", kind: e.name };
    }
  });
  const ms = Number(process.hrtime.bigint() - t0) / 1e6;
  process.stdout.write(JSON.stringify({ results, ms }));
});
