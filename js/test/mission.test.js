import assert from "node:assert/strict";
import { test } from "node:test";
import { bounds, describeMission, duration, poseAt, readCourse, readPath } from "../mission/course.js";

const COURSE = {
  title: "Level 3",
  buoys: [{ x: 1, y: 2, radius: 0.15 }],
  gates: [
    {
      x: 3,
      y: 0,
      direction: Math.PI / 2,
      posts: [
        [1.4, 0],
        [4.6, 0],
      ],
    },
  ],
  dock: { x: -2, y: 1, heading: Math.PI, radius: 0.15 },
  hull: [1, 0.5],
  actuator_radius: 0.17,
  post_radius: 0.05,
};

function path(n = 5) {
  const rows = [[], [], [], [], [], []];
  for (let i = 0; i < n; i++) {
    rows[0].push(i); // t
    rows[1].push(2 * i); // X
    rows[2].push(-i); // Y
    rows[3].push(0.1 * i); // phi
    rows[4].push(0); // xi
    rows[5].push(0); // eta
  }
  return new Float64Array(rows.flat()).buffer;
}

test("readCourse keeps a good course and refuses a bad one with a reason", () => {
  const C = readCourse(COURSE);
  assert.ok(C.ok);
  assert.equal(C.course.gates[0].posts.length, 2);
  assert.deepEqual(C.course.dock, { x: -2, y: 1, heading: Math.PI, radius: 0.15 });
  for (const bad of [
    null,
    { ...COURSE, hull: [1] },
    { ...COURSE, buoys: [{ x: Number.NaN, y: 0, radius: 1 }] },
    { ...COURSE, gates: [{ x: 0, y: 0, direction: 0, posts: [[0, 0]] }] },
    { ...COURSE, dock: { x: 0, y: 0, heading: "north", radius: 1 } },
  ]) {
    const r = readCourse(bad);
    assert.equal(r.ok, false);
    assert.ok(r.error.length > 0);
  }
});

test("readPath slices the rows and refuses a short, NaN or unordered buffer", () => {
  const P = readPath(path(), 5);
  assert.ok(P.ok);
  assert.deepEqual(Array.from(P.X), [0, 2, 4, 6, 8]);
  assert.equal(duration(P), 4);
  assert.equal(readPath(path(), 6).ok, false);
  assert.equal(readPath(path(), 2.5).ok, false);
  const nan = new Float64Array(path());
  nan[7] = Number.NaN;
  assert.equal(readPath(nan.buffer, 5).ok, false);
  const back = new Float64Array(path());
  back[2] = 0.5;
  assert.equal(readPath(back.buffer, 5).ok, false);
  assert.deepEqual(readPath(new ArrayBuffer(0), 0), { ok: true, n: 0 });
});

test("poseAt interpolates between samples and clamps at the ends", () => {
  const P = readPath(path(), 5);
  const p = poseAt(P, 1.5);
  assert.ok(Math.abs(p.X - 3) < 1e-12 && Math.abs(p.Y + 1.5) < 1e-12 && Math.abs(p.phi - 0.15) < 1e-12);
  assert.equal(p.i, 1);
  assert.equal(poseAt(P, -1).X, 0);
  assert.equal(poseAt(P, 99).X, 8);
  assert.equal(poseAt({ ok: true, n: 0 }, 1), null);
});

test("bounds hold the course, the path and the hull around them", () => {
  const C = readCourse(COURSE).course;
  const [x0, x1, y0, y1] = bounds(C, [readPath(path(), 5)]);
  assert.ok(x0 <= -3 && x1 >= 9 && y0 <= -5 && y1 >= 2.15);
});

test("describeMission names every part of the course and where each route ends", () => {
  const C = readCourse(COURSE).course;
  const text = describeMission(C, readPath(path(), 5), { ok: true, n: 0 });
  assert.match(text, /buoy 1 at \(1\.00, 2\.00\) m/);
  assert.match(text, /gate 1 centred at \(3\.00, 0\.00\) m, crossed towards 90°/);
  assert.match(text, /dock at \(\u22122\.00, 1\.00\) m facing 180°/);
  assert.match(text, /Your route takes 4 s and ends at \(8\.00, \u22124\.00\) m/);
  assert.doesNotMatch(text, /planner/);
  assert.equal(describeMission(null), "Mission course: not loaded.");
});
