import assert from "node:assert/strict";
import { test } from "node:test";
import { describeShape, directionColour, phaseFraction, pointAt, readShape } from "../shape/model.js";

function sample(n = 5, nx = 2, ny = 2) {
  const tau = Array.from({ length: n }, (_, i) => (2 * Math.PI * i) / (n - 1));
  const phi = tau.map((t) => Math.sin(t));
  const zeta = tau.map((t) => -Math.cos(t));
  const w = new Array(nx * ny).fill(1);
  const fx = new Array(nx).fill(0);
  const fy = new Array(nx).fill(1);
  const frames = new Float64Array([...phi, ...zeta, ...w, ...fx, ...fy]).buffer;
  const info = {
    n_loop: n,
    n_phi: nx,
    n_zeta: ny,
    extent: [-1, 1, -1, 1],
    displacement: [0, 0.5],
    text: "0.5 at 90°",
  };
  return { info, frames };
}

test("readShape slices loop, winding and field; rejects a short buffer", () => {
  const { info, frames } = sample();
  const S = readShape(info, frames);
  assert.ok(S.ok);
  assert.equal(S.phi.length, 5);
  assert.deepEqual(Array.from(S.fy), [1, 1]);
  const bad = readShape({ ...info, n_loop: 6 }, frames);
  assert.ok(!bad.ok);
  assert.match(bad.message, /did not arrive whole/);
  assert.equal(readShape({}, null).ok, false);
  const tumbling = readShape({ message: "no loop" }, new ArrayBuffer(0));
  assert.equal(tumbling.message, "no loop");
  assert.match(describeShape(tumbling), /no loop/);
});

test("the dot is at tau = 2 pi frac on the loop, and the phase follows the clock", () => {
  const S = readShape(...Object.values(sample(401)));
  for (const f of [0, 0.1, 0.25, 0.5, 0.9]) {
    const p = pointAt(S, f);
    assert.ok(Math.abs(p.tau - 2 * Math.PI * f) < 1e-12);
    assert.ok(Math.abs(p.phi - Math.sin(p.tau)) < 1e-3);
    assert.ok(Math.abs(p.zeta + Math.cos(p.tau)) < 1e-3);
  }
  assert.ok(Math.abs(phaseFraction(7.5, 2) - 0.75) < 1e-12);
  assert.equal(phaseFraction(-0.5, 2), 0.75);
  assert.equal(phaseFraction(1, 0), 0);
});

test("direction colours are cyclic and distinct by quadrant", () => {
  assert.deepEqual(directionColour(0), directionColour(2 * Math.PI));
  assert.notDeepEqual(directionColour(0), directionColour(Math.PI));
  assert.deepEqual(directionColour(Math.PI / 2), [0, 158, 115]);
});
