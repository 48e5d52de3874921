import assert from "node:assert/strict";
import { test } from "node:test";
import { linearDrag, meanVelocityPerPeriod, periodMaps, steadyMeanVelocity } from "../engine/drag.js";
import { zigzag } from "../engine/gaits.js";
import { lectureUpdate } from "../engine/lectures.js";
import { simplestOptimum } from "../engine/optimal.js";
import { robotFromLambdas } from "../engine/robot.js";

// tests/test_engine_lectures.py compares these with saucer_edu.core.drag; here: what the
// equations say whatever the implementation (no drag, isotropic drag, convergence).
const robot = robotFromLambdas(2 / 9, 1 / 9);
const gait = zigzag(0.3, simplestOptimum(), {}, { 1: 1.0 });
const flat = (m) => [m.Phi.flat(), m.p, m.G.flat(), m.q].flat();
const size = (v) => Math.max(...v.map(Math.abs));

test("without drag the period map is the identity and every period has the ideal speed", () => {
  const maps = periodMaps(robot, gait, 1.0, linearDrag(0, 0));
  assert.deepEqual(maps.Phi, [
    [1, 0],
    [0, 1],
  ]);
  assert.deepEqual(maps.p, [0, 0]);
  const ideal = gait.meanVelocity(robot, 1.0);
  for (const v of meanVelocityPerPeriod(maps, 1.0, 5)) {
    assert.ok(Math.abs(v[0] - ideal[0]) < 1e-12 && Math.abs(v[1] - ideal[1]) < 1e-12, `${v} vs ${ideal}`);
  }
  assert.throws(() => steadyMeanVelocity(maps, 1.0, linearDrag(0, 0)), /c_xi \+ c_eta > 0/);
});

test("with the same drag along both axes P + cX is conserved: the saucer stops", () => {
  for (const c of [0.05, 0.3]) {
    const maps = periodMaps(robot, gait, 1.0, linearDrag(c, c));
    // over one period from P_k: P_{k+1} - P_k = -c (X_{k+1} - X_k), for any P_k
    const { Phi, p, G, q } = maps;
    for (let i = 0; i < 2; i++) {
      for (let j = 0; j < 2; j++) {
        assert.ok(Math.abs(Phi[i][j] - (i === j) + c * G[i][j]) < 1e-13, `Phi, G at c=${c}`);
      }
      assert.ok(Math.abs(p[i] + c * q[i]) < 1e-13, `p, q at c=${c}`);
    }
    const steady = steadyMeanVelocity(maps, 1.0, linearDrag(c, c));
    assert.ok(Math.hypot(...steady) < 1e-13, `steady ${steady}`);
  }
});

test("the period maps converge: more panels and a higher degree change them by round-off", () => {
  for (const [a, b] of [
    [0.5, 0],
    [0.05, 0.2],
    [0.5, 0.5],
  ]) {
    const coarse = flat(periodMaps(robot, gait, 1.0, linearDrag(a, b)));
    const fine = flat(periodMaps(robot, gait, 1.0, linearDrag(a, b), 32, 24));
    const err = Math.max(...coarse.map((x, i) => Math.abs(x - fine[i])));
    assert.ok(err < 1e-13 * size(fine), `${a}, ${b}: ${err}`);
  }
});

test("the drag widget refuses what the core refuses, with the core's messages", () => {
  const sliders = [
    { name: "c_xi", label: "c_ξ", min: 0, max: 0.5 },
    { name: "c_eta", label: "c_η", min: 0, max: 0.5 },
  ];
  assert.deepEqual(lectureUpdate("drag", sliders, { c_xi: 0.6, c_eta: 0 }), {
    error: "c_ξ must be between 0 and 0.5; got 0.6",
  });
  assert.deepEqual(lectureUpdate("drag", sliders, { c_xi: 1e-12, c_eta: 0 }), {
    error:
      "drag=LinearDrag(xi=1e-12, eta=0.0, turn=0.0) does not damp the momentum in every direction along " +
      "this gait, so there is no unique steady state",
  });
  assert.throws(() => linearDrag(-0.1, 0), /xi must be non-negative, got -0.1/);
  assert.throws(
    () => meanVelocityPerPeriod(periodMaps(robot, gait, 1, linearDrag(0, 0)), 1, 0),
    /positive integer/,
  );
  const out = lectureUpdate("drag", sliders, { c_xi: 0.2, c_eta: 0.2 });
  assert.match(out.readout, /: speed 0\.\d{4} in period 1, 0 in period 60\nafter long times 0\.0000 /);
});
