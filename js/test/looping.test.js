import assert from "node:assert/strict";
import { test } from "node:test";
import { locate, loopTransform, stateAt, stepTime } from "../view/looping.js";
import { buildTrajectory } from "../view/trajectory.js";
import { circle, circleFns, data, swim, swimFns } from "./helpers.js";

const close = (a, b, tol, what = "") =>
  assert.ok(Math.abs(a - b) <= tol, `${what} ${a} differs from ${b} by more than ${tol}`);

// linear interpolation of a circle of radius R with spacing h errs by at most R h^2 / 8
const N = 401;
const circleD = () => buildTrajectory(data(circleFns, { span: 2, n: N, period: 1 }));
const H = 2 / (N - 1);
const LERP = (circle.R * H * H) / 8 + 1e-12;

test("looping continues the motion far beyond the samples (circle: stays on the exact path)", () => {
  const D = circleD();
  for (const s of [0, 0.3, 1.999, 2, 2.001, 5.3, 17.77, 123.4]) {
    const st = stateAt(D, s);
    close(st.X, circleFns.X(s), 2 * LERP, `X(${s})`);
    close(st.Y, circleFns.Y(s), 2 * LERP, `Y(${s})`);
    close(st.phi, s, 1e-9, `phi(${s})`);
    close(st.spin, -2 * s, 1e-9, `spin(${s})`);
    // body-frame actuator position repeats; lab-frame V* turns with the body
    close(st.xi, circleFns.xi(s), (0.3 * (2 * Math.PI) ** 2 * H * H) / 8 + 1e-12, `xi(${s})`);
    close(st.Vsx, circleFns.Vsx(s), 2 * LERP, `Vsx(${s})`);
    close(st.Vsy, circleFns.Vsy(s), 2 * LERP, `Vsy(${s})`);
    assert.equal(st.k, Math.floor((s + D.epsT) / D.L));
  }
});

test("looping a translation: loop k is loop 0 moved by k L V", () => {
  const D = buildTrajectory(data(swimFns, { span: swim.P, n: 1201, period: swim.P }));
  const h = swim.P / 1200;
  const tol = (((2 * Math.PI) / swim.P) ** 2 * swim.A * h * h) / 8 + 1e-12;
  for (const s of [0.5, swim.P - 1e-7, swim.P, 10.25 * swim.P, 40 * swim.P + 1]) {
    const st = stateAt(D, s);
    close(st.X, swimFns.X(s), 5 * tol, `X(${s})`);
    close(st.Y, swimFns.Y(s), 5 * tol, `Y(${s})`);
    close(st.phi, swimFns.phi(s), 1e-6, `phi(${s})`);
  }
});

test("no jump at a loop boundary", () => {
  const D = circleD();
  const e = 1e-6 * D.L;
  for (const k of [1, 2, 7]) {
    const a = stateAt(D, k * D.L - e);
    const b = stateAt(D, k * D.L + e);
    assert.ok(Math.hypot(a.X - b.X, a.Y - b.Y) < 10 * e * circle.R, `position jumps at loop ${k}`);
    assert.ok(Math.abs(a.phi - b.phi) < 10 * e, `angle jumps at loop ${k}`);
    assert.equal(b.k, a.k + 1);
  }
});

test("loop transforms compose: G^k then G^-k is the identity, past loops too", () => {
  const D = circleD();
  const T5 = loopTransform(D, 5);
  const Tm5 = loopTransform(D, -5);
  close(T5.ang, 5 * D.dphi, 1e-12);
  close(Tm5.ang, -5 * D.dphi, 1e-12);
  const p = [0.7, -1.1];
  const q = [T5.c * p[0] - T5.s * p[1] + T5.tx, T5.s * p[0] + T5.c * p[1] + T5.ty];
  const r = [Tm5.c * q[0] - Tm5.s * q[1] + Tm5.tx, Tm5.s * q[0] + Tm5.c * q[1] + Tm5.ty];
  close(r[0], p[0], 1e-12);
  close(r[1], p[1], 1e-12);
  // a virtual past loop (s < 0, used by the camera's period average) is on the circle too
  const past = stateAt(D, -0.4);
  close(past.X, circleFns.X(-0.4), 2 * LERP);
  close(past.Y, circleFns.Y(-0.4), 2 * LERP);
});

test("locate gives loop, time in loop and the last sample at or before it", () => {
  const D = circleD();
  const at = locate(D, 2 * D.L + 0.5 * H + 3 * H);
  assert.equal(at.k, 2);
  assert.equal(at.j, 3);
  close(at.tau, 3.5 * H, 1e-12);
  assert.equal(locate(D, 3 * H).j, 3); // on a sample
  assert.deepEqual(locate({ L: 0 }, 5), { k: 0, tau: 0, j: 0 });
});

test("stepping visits every sample and crosses loops both ways", () => {
  const D = buildTrajectory(data(circleFns, { span: 2, n: 11, period: 1 }));
  assert.equal(D.m, 10);
  let s = 0;
  const seen = [];
  for (let i = 0; i < 25; i++) {
    s = stepTime(D, s, +1);
    seen.push(locate(D, s).j);
  }
  assert.deepEqual(seen.slice(0, 12), [1, 2, 3, 4, 5, 6, 7, 8, 9, 0, 1, 2]);
  close(s, 25 * 0.2, 1e-12);
  for (let i = 0; i < 25; i++) s = stepTime(D, s, -1);
  close(s, 0, 1e-12);
  assert.equal(stepTime(D, 0, -1), 0); // never before t0
  assert.equal(stepTime(D, 0.3, -1), 0.2); // between samples: back to the earlier one
  assert.equal(stepTime({ ok: false }, 0, 1), null);
});
