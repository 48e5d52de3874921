import assert from "node:assert/strict";
import { test } from "node:test";
import {
  arrowTime,
  bodyRadius,
  Camera,
  EASE_SECONDS,
  fitBox,
  followHalfExtent,
  periodAverage,
} from "../view/camera.js";
import { stateAt } from "../view/looping.js";
import { buildTrajectory } from "../view/trajectory.js";
import { circleFns, data, scene, swim, swimFns } from "./helpers.js";

const close = (a, b, tol, what = "") =>
  assert.ok(Math.abs(a - b) <= tol, `${what} ${a} differs from ${b} by more than ${tol}`);
const swimD = () => buildTrajectory(data(swimFns, { span: swim.P, n: 1201, period: swim.P }));
const NONE = { ok: false, error: "" };

test("body radius holds the ellipse and the actuator disc", () => {
  const D = swimD(); // |(xi, eta)| <= hypot(0.2, 0.05)
  assert.equal(bodyRadius(NONE, scene({ semiAxes: [1, 0.6] })), 1);
  close(
    bodyRadius(D, scene({ semiAxes: [0.1, 0.1], actuatorRadius: 0.1 })),
    Math.hypot(0.2, 0.05) + 0.1,
    1e-6,
  );
});

test("arrows: the largest velocity is 1.1 body radii long", () => {
  const D = swimD();
  const sc = scene({ meanVelocity: [swim.V, 0] });
  close(arrowTime(D, sc) * swim.V, 1.1 * bodyRadius(D, sc), 1e-12);
  assert.equal(arrowTime(NONE, sc), 0);
});

test("the period average follows the mean motion and drops the wobble", () => {
  const D = swimD();
  for (const s of [0, 1.3, 3 * swim.P + 0.2]) {
    const [x, y] = periodAverage(D, scene({ period: swim.P }), s);
    close(x, swim.V * s, 1e-5, `x(${s})`); // 24-point midpoint rule is exact for sin, cos
    close(y, 0, 1e-5, `y(${s})`);
  }
});

test("the follow view holds the in-period oscillation and the inertial circle", () => {
  const D = swimD();
  const sc = scene({ period: swim.P, inertialRadius: 0.5 });
  const half = followHalfExtent(D, sc);
  const osc = swim.A; // |X - mean| reaches A along x
  assert.ok(half >= 1.15 * (bodyRadius(D, sc) + 0.99 * osc + 0.5 + 0.05), `half ${half}`);
  assert.ok(half <= 1.15 * (bodyRadius(D, sc) + Math.hypot(swim.A, swim.B) + 0.5 + 0.05) + 1e-9);
});

test("the whole-path box holds every centroid of the loop with the padding", () => {
  const D = buildTrajectory(data(circleFns, { span: 2, n: 401, period: 1 }));
  const sc = scene({ semiAxes: [0.2, 0.1], actuatorRadius: 0, inertialRadius: 0.1 });
  const pad = bodyRadius(D, sc) * 1.6 + 0.1;
  for (const k of [0, 3]) {
    const b = fitBox(D, sc, k);
    for (let q = 0; q <= 50; q++) {
      const st = stateAt(D, k * D.L + (q / 50) * D.L);
      assert.ok(st.X >= b.xmin + pad - 1e-9 && st.X <= b.xmax - pad + 1e-9, `x in loop ${k}`);
      assert.ok(st.Y >= b.ymin + pad - 1e-9 && st.Y <= b.ymax - pad + 1e-9, `y in loop ${k}`);
    }
  }
});

test("camera: first frame on target, a jump glides with time constant EASE_SECONDS", () => {
  const D = swimD();
  const sc = scene({ period: swim.P });
  const cam = new Camera();
  const W = 800;
  const H = 400;
  const first = cam.update(D, sc, stateAt(D, 0), true, W, H, 0);
  assert.equal(first.moving, false);
  const tgt0 = cam.target(D, sc, stateAt(D, 0), true, W, H);
  assert.equal(cam.x, tgt0.x);
  close(first.S, Math.exp(tgt0.logS), 1e-12);
  // jump far along the path: the offset decays by exp(-dt / EASE_SECONDS) per frame
  const far = stateAt(D, 20 * swim.P);
  const tgt = cam.target(D, sc, far, true, W, H);
  cam.retarget();
  const startOff = cam.x - tgt.x;
  const dt = 0.1;
  const a = cam.update(D, sc, far, true, W, H, dt);
  assert.equal(a.moving, true);
  close(cam.x - tgt.x, startOff * Math.exp(-dt / EASE_SECONDS), 1e-9);
  for (let i = 0; i < 100; i++) cam.update(D, sc, far, true, W, H, dt);
  close(cam.x, tgt.x, 1e-6);
  assert.equal(cam.update(D, sc, far, true, W, H, dt).moving, false);
});

test("camera: new data snaps when the view barely changes, glides when it does", () => {
  const D = swimD();
  const sc = scene({ period: swim.P });
  const cam = new Camera();
  const st = stateAt(D, 1);
  cam.update(D, sc, st, true, 800, 400, 0);
  const D2 = buildTrajectory(
    data({ ...swimFns, Y: (t) => swimFns.Y(t) + 1e-3 }, { span: swim.P, n: 1201, period: swim.P }),
  );
  cam.forgetSizes();
  cam.retarget("data");
  assert.equal(cam.update(D2, sc, stateAt(D2, 1), true, 800, 400, 0.016).moving, false);
  const D3 = buildTrajectory(
    data({ ...swimFns, Y: (t) => swimFns.Y(t) + 50 }, { span: swim.P, n: 1201, period: swim.P }),
  );
  cam.forgetSizes();
  cam.retarget("data");
  assert.equal(cam.update(D3, sc, stateAt(D3, 1), true, 800, 400, 0.016).moving, true);
});

test("whole-path camera centres the loop's box and moves on with the next loop", () => {
  const D = buildTrajectory(data(circleFns, { span: 2, n: 401, period: 1 }));
  const sc = scene({ period: 1 });
  const cam = new Camera();
  cam.update(D, sc, stateAt(D, 0.5), false, 600, 600, 0);
  const b = fitBox(D, sc, 0);
  close(cam.x, (b.xmin + b.xmax) / 2, 1e-12);
  // next loop: the box turns with the loop; the camera glides there
  const next = stateAt(D, D.L + 0.5);
  const r = cam.update(D, sc, next, false, 600, 600, 0.016);
  assert.equal(r.moving, true);
});
