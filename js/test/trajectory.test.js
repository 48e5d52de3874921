import assert from "node:assert/strict";
import { test } from "node:test";
import { asFloat64 } from "../shared/buffers.js";
import { buildTrajectory, rawAtTime, unwrapped } from "../view/trajectory.js";
import { circle, circleFns, data, FIELDS, packed, swim, swimFns } from "./helpers.js";

const close = (a, b, tol, what = "") =>
  assert.ok(Math.abs(a - b) <= tol, `${what} ${a} differs from ${b} by more than ${tol}`);

test("asFloat64 reads little-endian float64 from a DataView, aligned or not", () => {
  const buf = new ArrayBuffer(8 * 3 + 4);
  const dv = new DataView(buf, 4, 24); // not 8-byte aligned: copied
  for (const [i, v] of [1.5, -2.25, 1e-300].entries()) dv.setFloat64(8 * i, v, true);
  assert.deepEqual(Array.from(asFloat64(dv)), [1.5, -2.25, 1e-300]);
  const aligned = new DataView(new ArrayBuffer(16));
  aligned.setFloat64(8, Math.PI, true);
  assert.deepEqual(Array.from(asFloat64(aligned)), [0, Math.PI]);
  assert.equal(asFloat64(null).length, 0);
  assert.equal(asFloat64("not a buffer").length, 0);
  assert.deepEqual(Array.from(asFloat64([1, 2])), [1, 2]);
});

test("unwrapped removes 2 pi jumps and keeps real motion", () => {
  const raw = [];
  for (let i = 0; i < 50; i++) raw.push(Math.atan2(Math.sin(0.4 * i), Math.cos(0.4 * i)));
  const u = unwrapped(Float64Array.from(raw));
  for (let i = 0; i < 50; i++) close(u[i], 0.4 * i, 1e-12, `sample ${i}`);
  const back = unwrapped(Float64Array.from(raw.map((v) => -v)));
  for (let i = 0; i < 50; i++) close(back[i], -0.4 * i, 1e-12, `sample ${i}`);
});

test("no data and bad data give an error, not a trajectory", () => {
  assert.deepEqual(buildTrajectory({ fields: [], nSamples: 0, frames: null, period: 1 }), {
    ok: false,
    error: "",
  });
  const short = buildTrajectory({ fields: FIELDS, nSamples: 10, frames: new DataView(new ArrayBuffer(80)) });
  assert.equal(short.ok, false);
  assert.match(short.error, /inconsistent: 10 numbers for 11 rows/);
  const noY = buildTrajectory(data(swimFns, { span: 1, n: 5, period: 1, fields: ["t", "X"] }));
  assert.equal(noY.error, 'Trajectory data has no "Y" row.');
  const frames = packed(swimFns, 1, 4, ["t", "X", "Y"]);
  frames.setFloat64(8 * 2, 0.1, true); // t = [0, 1/3, 0.1, 1]
  const back = buildTrajectory({ fields: ["t", "X", "Y"], nSamples: 4, frames, period: 1 });
  assert.equal(back.error, "Trajectory time must increase.");
});

test("whole periods are looped; one loop holds the samples with t - t0 < L", () => {
  const n = 301;
  const D = buildTrajectory(data(swimFns, { span: 3 * swim.P, n, period: swim.P }));
  assert.equal(D.ok, true);
  assert.equal(D.periods, 3);
  close(D.L, 3 * swim.P, 1e-12);
  assert.equal(D.m, n - 1); // the last sample is the first of the next loop
  // the loop's rigid motion is the translation the body made in 3 periods
  close(D.dphi, 0, 1e-12);
  close(D.G.tx, 3 * swim.P * swim.V, 1e-12);
  close(D.G.ty, 0, 1e-12);
  assert.equal(D.hasX0, true);
  assert.equal(D.hasVs, true); // rows present (zero here)
  close(D.x0max, 0.05, 1e-12);
  // fewer samples than a period: the sampled span loops
  const part = buildTrajectory(data(swimFns, { span: 0.5 * swim.P, n: 51, period: swim.P }));
  assert.equal(part.periods, 0);
  close(part.L, 0.5 * swim.P, 1e-12);
});

test("one loop of the circle is a rotation by the looped span about its centre", () => {
  const D = buildTrajectory(data(circleFns, { span: 2, n: 401, period: 1 }));
  assert.equal(D.periods, 2);
  close(D.dphi, 2, 1e-12);
  close(D.dspin, -4, 1e-12);
  // G p = R(2) (p - c) + c
  close(D.G.c, Math.cos(2), 1e-15);
  close(D.G.s, Math.sin(2), 1e-15);
  close(D.G.tx, circle.cx - (Math.cos(2) * circle.cx - Math.sin(2) * circle.cy), 1e-12);
  close(D.G.ty, circle.cy - (Math.sin(2) * circle.cx + Math.cos(2) * circle.cy), 1e-12);
  const mid = rawAtTime(D, 0.73);
  close(mid.X, circleFns.X(0.73), 2e-5, "X");
  close(mid.phi, 0.73, 1e-12, "phi");
});
