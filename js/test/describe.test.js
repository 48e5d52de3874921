import assert from "node:assert/strict";
import { test } from "node:test";
import { Camera } from "../view/camera.js";
import { describe, directionWords } from "../view/describe.js";
import { buildTrajectory } from "../view/trajectory.js";
import { circleFns, data, scene, swim, swimFns } from "./helpers.js";

const swimD = () => buildTrajectory(data(swimFns, { span: swim.P, n: 401, period: swim.P }));

test("directions in words", () => {
  assert.equal(directionWords(0), "right");
  assert.equal(directionWords(Math.PI / 2), "up");
  assert.equal(directionWords(-Math.PI / 2), "down");
  assert.equal(directionWords(Math.PI), "left");
  assert.equal(directionWords((3 * Math.PI) / 4), "up and left");
  assert.equal(directionWords(-Math.PI / 4), "down and right");
});

test("the description reads speed, direction, swing and actuator from the data", () => {
  const d = describe(swimD(), scene({ meanVelocity: [0.2, 0], units: "m" }));
  assert.match(d.travel, /travels right at a mean speed of 0\.200 m\/s/);
  assert.match(d.swing, /swings 17° either way/); // 0.3 rad = 17.2°
  assert.match(d.actuator, /slides along its rail, up to 0\.21 m from the centre/); // hypot(0.2, 0.05)
});

test("the description follows the state", () => {
  const D = swimD();
  const a = describe(D, scene({ meanVelocity: [0.2, 0] })).text;
  const b = describe(D, scene({ meanVelocity: [0, -0.05] })).text;
  assert.notEqual(a, b);
  assert.match(b, /travels down at a mean speed of 0\.0500 length units per unit time/);
  assert.match(describe(D, scene({ meanVelocity: [0, 0] })).travel, /does not travel/);
  assert.match(describe(D, scene({ railAngle: null })).actuator, /circles inside the body/);
  assert.match(describe({ ok: false }, scene()).text, /No motion/);
});

test("a body that turns round is described in turns, with its sense", () => {
  const fns = { ...circleFns, phi: (t) => -t };
  const D = buildTrajectory(data(fns, { span: 2 * Math.PI, n: 401, period: 2 * Math.PI }));
  assert.match(describe(D, scene()).swing, /turns clockwise, 1\.0 turn per period/);
});

test("reduced motion: the camera jumps to a new target instead of gliding", () => {
  const D = swimD();
  const st = { s: 0, k: 0, X: 0, Y: 0, j: 0 };
  for (const instant of [false, true]) {
    const cam = new Camera();
    cam.instant = instant;
    cam.update(D, scene(), st, true, 600, 400, 0.016);
    cam.retarget();
    const far = { ...st, s: 3, X: 5, Y: 2 };
    const { moving } = cam.update(D, scene(), far, false, 600, 400, 0.016);
    assert.equal(moving, !instant);
  }
});
