import assert from "node:assert/strict";
import { test } from "node:test";
import { fieldsAt, hullFlow } from "../engine/flow.js";
import { THEME } from "../shared/theme.js";
import {
  flowInfo,
  flowNote,
  fluidWords,
  labVelocity,
  pushOutside,
  SPEED_EDGES,
  sampleGrid,
  speedClass,
  streamLevels,
  streamSegments,
  Tracers,
} from "../view/fluid.js";
import { SPEED_COLOURS } from "../view/fluid_draw.js";
import { stateAt } from "../view/looping.js";
import { buildTrajectory } from "../view/trajectory.js";
import { data, FIELDS, scene } from "./helpers.js";

const FLOW = [...FIELDS, "Ub", "Vb", "Omega"];

// a hull turning steadily while it moves at a constant velocity in body axes: the flow is
// steady seen from the body, so a fluid particle keeps the body frame's stream function
const steady = { a: 1.5, b: 0.75, U: 0.8, V: 0.3, Om: 0.5 };
const steadyFns = {
  phi: (t) => steady.Om * t,
  X: (t) => (steady.U * Math.sin(steady.Om * t) + steady.V * (Math.cos(steady.Om * t) - 1)) / steady.Om,
  Y: (t) => (steady.U * (1 - Math.cos(steady.Om * t)) + steady.V * Math.sin(steady.Om * t)) / steady.Om,
  Ub: () => steady.U,
  Vb: () => steady.V,
  Omega: () => steady.Om,
};
const P = 2 * Math.PI;
const steadyD = () => buildTrajectory(data(steadyFns, { span: P, n: 4001, period: P, fields: FLOW }));
const hullScene = (over = {}) =>
  scene({
    semiAxes: [steady.a, steady.b],
    flowHull: { semi_axes: [steady.a, steady.b], text: "The flow is round a test ellipse." },
    ...over,
  });

test("the engine's flow meets the hull's normal velocity and is NaN inside", () => {
  const { a, b } = steady;
  const f = hullFlow(a, b, 0.7, -1.1, 0.9);
  for (let k = 0; k < 24; k++) {
    const th = (2 * Math.PI * k) / 24 + 0.1;
    const xi = a * Math.cos(th);
    const eta = b * Math.sin(th);
    const nx = b * Math.cos(th);
    const ny = a * Math.sin(th); // outward normal (not unit)
    const [u, v] = f.velocity(xi, eta);
    const want = (0.7 - 0.9 * eta) * nx + (-1.1 + 0.9 * xi) * ny;
    assert.ok(Math.abs(u * nx + v * ny - want) < 1e-12 * (1 + Math.abs(want)), `theta ${th}`);
    // seen from the body no fluid crosses the hull
    const [ub, vb] = f.velocity(xi, eta, "body");
    assert.ok(Math.abs(ub * nx + vb * ny) < 1e-12);
  }
  assert.ok(Number.isNaN(f.potential(0.1, 0.2)));
  assert.ok(Number.isNaN(f.velocity(0, 0)[1]));
  assert.throws(() => f.stream(3, 0, "wind"), /frame must be "lab" or "body"/);
  // the continuation inside the hull agrees with the flow on it
  const out = new Float64Array(4);
  const inside = fieldsAt(a, b, 0.7, -1.1, 0.9, a * (1 - 1e-9), 0, out, true)[1];
  assert.ok(Math.abs(inside - f.stream(a, 0)) < 1e-6);
});

test("a translating circle has the textbook flow, and a turning circle moves no fluid", () => {
  const R = 0.8;
  const f = hullFlow(R, R, 1.3, 0, 0);
  const [x, y] = [1.1, -0.7];
  const r2 = x * x + y * y;
  assert.ok(Math.abs(f.potential(x, y) + (1.3 * R * R * x) / r2) < 1e-14);
  const g = hullFlow(R, R, 0, 0, 2.5);
  assert.equal(Math.abs(g.velocity(2, 1)[0]), 0);
  assert.equal(Math.abs(g.potential(2, 1)), 0);
});

test("flowInfo: the hull, the reference speed, and why no flow is drawn", () => {
  const D = steadyD();
  const info = flowInfo(D, hullScene());
  assert.equal(info.ok, true);
  assert.equal(info.a, steady.a);
  assert.equal(info.actuatorOutside, false);
  const far = buildTrajectory(
    data({ ...steadyFns, xi: () => 1.6 }, { span: P, n: 11, period: P, fields: FLOW }),
  );
  assert.equal(flowInfo(far, hullScene()).actuatorOutside, true);
  assert.ok(Math.abs(info.vref - (Math.hypot(steady.U, steady.V) + steady.Om * steady.a)) < 1e-12);
  const none = flowInfo(D, scene({ flowHull: { text: "No ellipse has these added masses." } }));
  assert.equal(none.ok, false);
  assert.equal(none.offered, true);
  assert.match(none.text, /No ellipse/);
  const noRows = buildTrajectory(data(steadyFns, { span: P, n: 11, period: P }));
  assert.equal(flowInfo(noRows, hullScene()).ok, false);
  assert.equal(flowInfo(D, scene()).offered, false); // no flow_hull: no toggle
  assert.equal(speedClass(0, 1), 0);
  assert.equal(speedClass(10, 1), 4);
});

/** The view of a test: 600 x 400 px, 60 px per length unit, centred on the body. */
function view(st) {
  return { W: 600, H: 400, S: 60, cam: { x: st.X + 0.3, y: st.Y - 0.2 } };
}

for (const frame of ["lab", "body"]) {
  test(`the ${frame} frame's streamlines run along the flow of that frame`, () => {
    const D = steadyD();
    const info = flowInfo(D, hullScene());
    const st = stateAt(D, 1.234);
    const v = view(st);
    const grid = sampleGrid(info, st, frame, v, 3);
    const bins = streamSegments(grid, streamLevels(grid, frame), info.vref);
    const f = hullFlow(info.a, info.b, st.Ub, st.Vb, st.Om);
    const c = Math.cos(st.phi);
    const s = Math.sin(st.phi);
    const angles = [];
    for (const seg of bins) {
      for (let i = 0; i < seg.length; i += 4) {
        const mx = (seg[i] + seg[i + 2]) / 2;
        const my = (seg[i + 1] + seg[i + 3]) / 2;
        const X = v.cam.x + (mx - v.W / 2) / v.S;
        const Y = v.cam.y - (my - v.H / 2) / v.S;
        const xi = c * (X - st.X) + s * (Y - st.Y);
        const eta = -s * (X - st.X) + c * (Y - st.Y);
        const rMid = Math.hypot(xi / info.a, eta / info.b);
        assert.ok(rMid >= 1 - 1e-9, `a streamline piece inside the hull (r = ${rMid})`);
        if (rMid < 1.05) continue; // next to the hull: a cell's linear pieces bend less
        const [u, w] = f.velocity(xi, eta, frame);
        const ux = c * u - s * w;
        const uy = -(s * u + c * w); // canvas y points down
        const dx = seg[i + 2] - seg[i];
        const dy = seg[i + 3] - seg[i + 1];
        const L = Math.hypot(dx, dy) * Math.hypot(ux, uy);
        if (L > 0) angles.push(Math.abs(dx * uy - dy * ux) / L);
      }
    }
    assert.ok(angles.length > 500, `${angles.length} segments`);
    angles.sort((p, q) => p - q);
    const median = angles[angles.length >> 1];
    const p95 = angles[Math.floor(0.95 * angles.length)];
    assert.ok(median < 0.02 && p95 < 0.1, `median ${median}, p95 ${p95}`);
  });
}

test("the body frame's levels include the hull, which is a streamline there", () => {
  const D = steadyD();
  const info = flowInfo(D, hullScene());
  const st = stateAt(D, 0.5);
  const grid = sampleGrid(info, st, "body", view(st));
  const { base, step } = streamLevels(grid, "body");
  const f = hullFlow(info.a, info.b, st.Ub, st.Vb, st.Om);
  for (const th of [0.3, 1.9, 4]) {
    assert.ok(Math.abs(f.stream(info.a * Math.cos(th), info.b * Math.sin(th), "body") - base) < 1e-12);
  }
  assert.ok(step > 0);
  // a body at rest makes no flow, and no lines
  const rest = { ...st, Ub: 0, Vb: 0, Om: 0 };
  const g = sampleGrid(info, rest, "lab", view(st));
  assert.equal(streamLevels(g, "lab").step, 0);
  assert.ok(streamSegments(g, streamLevels(g, "lab"), 1).every((b) => b.length === 0));
});

const box = (st) => ({ x0: st.X - 5, x1: st.X + 5, y0: st.Y - 3.5, y1: st.Y + 3.5 });

test("tracers keep the body frame's stream function in a flow steady seen from the body", () => {
  const D = steadyD();
  const info = flowInfo(D, hullScene());
  const tr = new Tracers(7);
  const st0 = stateAt(D, 0);
  tr.sync(D, info, 0, box(st0));
  const psiB = (st, X, Y) => {
    const c = Math.cos(st.phi);
    const s = Math.sin(st.phi);
    const xi = c * (X - st.X) + s * (Y - st.Y);
    const eta = -s * (X - st.X) + c * (Y - st.Y);
    return [
      hullFlow(info.a, info.b, st.Ub, st.Vb, st.Om).stream(xi, eta, "body"),
      Math.hypot(xi / info.a, eta / info.b),
    ];
  };
  const start = Array.from({ length: tr.n }, (_, q) => psiB(st0, tr.X[q], tr.Y[q])[0]);
  const X0 = Float64Array.from(tr.X);
  // 60 frames of a second at 1x (a period takes 4 s): a big box, so nobody is placed again
  const far = { x0: -1e3, x1: 1e3, y0: -1e3, y1: 1e3 };
  let s = 0;
  for (let k = 0; k < 60; k++) {
    s += P / 4 / 60;
    tr.sync(D, info, s, far);
  }
  const st1 = stateAt(D, s);
  let worst = 0;
  let inside = 0;
  for (let q = 0; q < tr.n; q++) {
    const [p, r] = psiB(st1, tr.X[q], tr.Y[q]);
    if (r < 1 - 1e-9) inside++;
    worst = Math.max(worst, Math.abs(p - start[q]) / (1 + Math.abs(start[q])));
  }
  assert.equal(inside, 0);
  assert.ok(worst < 1e-4, `worst relative change ${worst}`);
  assert.ok(tr.steps > 0);
  assert.ok(X0.some((x, q) => Math.abs(x - tr.X[q]) > 1e-3));
});

test("a far tracer barely moves; reduced motion and a jump back", () => {
  const D = steadyD();
  const info = flowInfo(D, hullScene());
  const tr = new Tracers(3);
  const st0 = stateAt(D, 0);
  tr.sync(D, info, 0, box(st0));
  tr.X[0] = 80;
  tr.Y[0] = -60;
  tr.sync(D, info, P / 2, { x0: -1e3, x1: 1e3, y0: -1e3, y1: 1e3 });
  const moved = Math.hypot(tr.X[0] - 80, tr.Y[0] + 60);
  const [u, v] = labVelocity(info, stateAt(D, 0), 80, -60);
  assert.ok(moved < 1e-3 && Math.hypot(u, v) < 1e-3, `moved ${moved}`);
  // advance = false (reduced motion): nobody moves, however far the clock goes
  const X = Float64Array.from(tr.X);
  const steps = tr.steps;
  tr.sync(D, info, P, box(stateAt(D, P)), false);
  assert.deepEqual(Array.from(tr.X), Array.from(X));
  assert.equal(tr.steps, steps);
  // far ahead (three periods): placed afresh in the box, not carried there in a few big steps
  const before = tr.steps;
  tr.sync(D, info, 4 * P, box(stateAt(D, 4 * P)));
  assert.equal(tr.steps, before);
  const b4 = box(stateAt(D, 4 * P));
  assert.ok(Array.from(tr.X).every((x) => x >= b4.x0 && x <= b4.x1));
  // back in time: the particles are placed afresh, the same way each time
  tr.sync(D, info, 0.1, box(stateAt(D, 0.1)));
  const again = new Tracers(3);
  again.sync(D, info, 0.1, box(stateAt(D, 0.1)));
  assert.deepEqual(Array.from(tr.X), Array.from(again.X));
});

test("the words say what the fluid does, in each frame and with reduced motion", () => {
  const info = flowInfo(steadyD(), hullScene());
  assert.equal(fluidWords(info, { on: false }), "");
  const lab = fluidWords(info, { on: true, frame: "lab" });
  assert.match(lab, /seen from the lab: the fluid far away is at rest/);
  assert.match(lab, /Dots are fluid particles/);
  assert.match(lab, /test ellipse/);
  const body = fluidWords(info, { on: true, frame: "body", reducedMotion: true });
  assert.match(body, /hull is itself a streamline/);
  assert.match(body, /stopped because the page asks for reduced motion/);
  const none = fluidWords({ ok: false, text: "No ellipse has these added masses." }, { on: true });
  assert.match(none, /no flow is drawn\. No ellipse/);
});

test("pieces are cut exactly at the hull: none enters it", () => {
  // the unit circle at the canvas origin, 10 px per unit, turned by 30 degrees
  const e = { cx: 0, cy: 0, S: 10, c: Math.cos(0.5), s: Math.sin(0.5), a: 1, b: 1 };
  const seg = [];
  pushOutside(seg, e, -20, 0, 20, 0); // a chord through the centre: two pieces
  assert.equal(seg.length, 8);
  for (const x of [seg[2], seg[4]]) assert.ok(Math.abs(Math.abs(x) - 10) < 1e-9);
  seg.length = 0;
  pushOutside(seg, e, -3, 1, 4, -2); // inside: nothing
  assert.equal(seg.length, 0);
  pushOutside(seg, e, 5, 0, 15, 0); // from inside out: the outer part
  assert.deepEqual(
    seg.map((x) => Math.round(x * 1e9) / 1e9),
    [10, 0, 15, 0],
  );
  seg.length = 0;
  pushOutside(seg, e, 20, -20, 20, 20); // a miss: the whole piece
  assert.deepEqual(seg, [20, -20, 20, 20]);
});

test("every streamline colour stands out from the background by 3:1 or more (WCAG 1.4.11)", () => {
  const lum = (hex) => {
    const c = [1, 3, 5].map((i) => Number.parseInt(hex.slice(i, i + 2), 16) / 255);
    const l = c.map((x) => (x <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4));
    return 0.2126 * l[0] + 0.7152 * l[1] + 0.0722 * l[2];
  };
  const bg = lum(THEME.bg);
  assert.equal(SPEED_COLOURS.length, SPEED_EDGES.length);
  for (const c of SPEED_COLOURS) assert.ok((bg + 0.05) / (lum(c) + 0.05) >= 3, c);
});

test("the note says which hull, whether it holds the actuator, and why the frames differ", () => {
  const info = flowInfo(steadyD(), hullScene());
  const note = flowNote(info, "body");
  assert.match(note, /^The flow is round a test ellipse\. Streamlines are seen from the body\./);
  assert.match(note, /differ by the body's own velocity \(U \u2212 \u03a9\u03b7, V \+ \u03a9\u03be\)/);
  assert.doesNotMatch(note, /does not hold/);
  assert.match(
    flowNote({ ...info, actuatorOutside: true }, "lab"),
    /does not hold the actuator's whole path/,
  );
  assert.equal(flowNote({ ok: false, text: "No flow is drawn: why." }, "lab"), "No flow is drawn: why.");
});
