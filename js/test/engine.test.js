import assert from "node:assert/strict";
import { test } from "node:test";
import * as E from "../engine/index.js";

test("numbers are written as Python writes them (ties to even, repr, exponents)", () => {
  assert.equal(E.formatG(1.25, 2), "1.2");
  assert.equal(E.formatG(0.5, 1), "0.5");
  assert.equal(E.formatG(123456789, 6), "1.23457e+08");
  assert.equal(E.formatG(-0, 5), "-0");
  assert.equal(E.formatG(1e-5), "1e-05");
  assert.equal(E.formatE(5.78e-16, 2), "5.78e-16");
  assert.equal(E.formatF(0.125, 2), "0.12");
  assert.equal(E.reprFloat(1e16), "1e+16");
  assert.equal(E.reprFloat(3.0), "3.0");
  assert.equal(E.reprFloat(0.0001), "0.0001");
  assert.equal(E.reprStr("it's"), `"it's"`);
  assert.equal(E.parseFloatPy(" 1_0 "), 10);
  assert.equal(E.parseFloatPy("1e"), null);
  assert.equal(E.parseFloatPy("-Infinity"), -Infinity);
});

test("Bessel functions: the sum rule, the recurrence and known values", () => {
  for (const x of [0.3, 1.84, 5, -4.2, 12]) {
    const J = E.besselJs(60, x);
    let s = J[0];
    for (let n = 2; n <= 60; n += 2) s += 2 * J[n];
    assert.ok(Math.abs(s - 1) < 1e-14, `sum rule at ${x}`);
    for (let n = 1; n < 19; n++) assert.ok(Math.abs(J[n - 1] + J[n + 1] - ((2 * n) / x) * J[n]) < 1e-14);
  }
  assert.ok(Math.abs(E.besselJ(0, 2.404825557695773)) < 1e-15); // first zero of J_0
  assert.ok(Math.abs(E.besselJ(1, 1.8411837813406593) - 0.5818652242815963) < 1e-15);
});

test("a link opens the state the Python app would open, and writes the same link", () => {
  const s = E.fromQuery("gait=smooth&k=5&psi=%E2%88%920.5&b1=1");
  assert.equal(s.gait, "smooth");
  assert.equal(s.k, 5);
  assert.equal(s.values.psi, -0.5);
  assert.equal(E.toQuery(s), "gait=smooth&psi=-0.5&k=5");
  const p = E.fromQuery("preset=ex6-engineering");
  assert.equal(p.preset, "ex6-engineering");
  assert.equal(p.units, "SI");
  assert.equal(E.toQuery(E.fromQuery(E.toQuery(p))), E.toQuery(p));
});

test("bad input gets the app's message", () => {
  const msg = (q) => {
    try {
      E.evaluate(E.fromQuery(q));
    } catch (e) {
      return e.message;
    }
    return "";
  };
  assert.equal(msg("psi=abc"), "ψ: 'abc' is not a number");
  assert.equal(msg("omega=30"), "ω must be between 0.1 and 20, got 30");
  assert.equal(msg("k=4"), "k must be one of 3, 5, 7, 9, 11, 13, 15, got 4");
  assert.equal(msg("colour=red"), "unknown parameter 'colour'");
  assert.equal(msg("b1=0"), "all Fourier coefficients are zero: the actuator does not move");
  assert.equal(
    msg("gait=tumbling&xi0=0&eta0=0"),
    "Tumbling needs xi0 or eta0 non-zero (an empty gait), got 0, 0",
  );
  assert.match(msg("preset=nope"), /^unknown preset 'nope'; choose one of ex1-rail-xi, /);
});

test("the drag extension is declined with a message, not computed wrongly", () => {
  assert.throws(() => E.evaluate(E.fromQuery("drag_xi=0.1")), /drag extension .* Python app/);
});

test("the closed-form mean velocity equals the integrated equations of motion", () => {
  for (const q of [
    "",
    "preset=ex3-smooth",
    "gait=tumbling&omega=3",
    "robot=physical&a2=0.7&b3=-0.4&phi_hat=-2.5",
  ]) {
    const s = E.evaluate(E.fromQuery(q));
    assert.ok(s.agreement < 1e-11, `${q}: ${s.agreement}`);
    const rows = E.readoutTexts(s);
    assert.equal(rows["mean-speed"], E.formatG(s.speed, 6));
  }
});

test("zero momentum holds along the trajectory (eq. momentum, body + fluid + actuator)", () => {
  const st = E.fromQuery("a2=0.4&b1=0.8&psi=1.1");
  const [r] = E.buildRobot(st);
  const g = E.buildGait(st);
  const w = 1.7;
  for (const t of [0.3, 1.9, 4.4]) {
    const xi = g.xi(t);
    const eta = g.eta(t);
    const xiT = w * g.xiTau(t);
    const etaT = w * g.etaTau(t);
    const Om = w * g.phiTau(t);
    const [u, v] = E.bodyVelocity(r, xi, eta, xiT, etaT, Om);
    // body axes: M1 u + m (u + xi_t - eta Om) = 0, M2 v + m (v + eta_t + xi Om) = 0
    assert.ok(Math.abs(r.M1 * u + r.m * (u + xiT - eta * Om)) < 1e-14);
    assert.ok(Math.abs(r.M2 * v + r.m * (v + etaT + xi * Om)) < 1e-14);
    // the prescribed angle is what zero angular momentum gives for the gait's spin
    assert.ok(Math.abs(E.bodyRate(r, xi, eta, xiT, etaT, g.sigma(r, t, w)) - Om) < 1e-12);
  }
});

test("the most efficient gait has unit effort and the least energy ratio of its family", () => {
  const s = E.mostEfficientState(E.fromQuery("phi_hat=1.9&psi=0.3"));
  let effort = 0;
  for (let n = 1; n <= 6; n++) effort += s.values[`a${n}`] ** 2 + s.values[`b${n}`] ** 2;
  assert.ok(Math.abs(effort - 1) < 1e-14);
  const best = E.evaluate(s).energy_ratio;
  const simple = E.evaluate(E.fromQuery("phi_hat=1.9&psi=0.3")).energy_ratio;
  assert.ok(best < simple);
  assert.throws(() => E.mostEfficientState(E.fromQuery("phi_hat=0")), /phi_hat must be non-zero/);
});

test("the view's traits and the charts are complete and finite", () => {
  for (const q of ["", "preset=tumbling", "preset=ex3-smooth&units=SI", "robot=physical&mu1=0"]) {
    const s = E.evaluate(E.fromQuery(q));
    const rows = E.readouts(s);
    const v = E.viewTraits(s, rows);
    // the fluid layer's rows Ub, Vb, Omega follow when there is a hull (flow_hull.semi_axes)
    const flow = q !== "robot=physical&mu1=0";
    assert.deepEqual(v.fields, flow ? [...E.FIELDS, ...E.FLOW_FIELDS] : E.FIELDS);
    assert.equal(Array.isArray(v.flow_hull.semi_axes), flow);
    assert.ok(v.flow_hull.text.startsWith(flow ? "The flow is round " : "No flow is drawn: "));
    assert.equal(v.frames.length, v.fields.length * v.n_samples);
    assert.ok(v.frames.every(Number.isFinite));
    const [data, spec] = E.packCharts(E.charts(s));
    assert.ok(spec.length >= 3);
    assert.equal(
      data.length,
      spec.flatMap((c) => c.series).reduce((n, x) => n + x.x[1] + x.y[1], 0),
    );
  }
});
