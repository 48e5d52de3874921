import assert from "node:assert/strict";
import { test } from "node:test";
import { LECTURE_WIDGETS, lectureUpdate, outOfRange } from "../engine/lectures.js";
import { PICTURES } from "../lecture/pictures.js";
import { drawPicture, viridis } from "../lecture/plot.js";

/** A 2-D context that records the texts drawn (enough of the canvas API for drawPicture). */
function fakeContext() {
  const texts = [];
  const noop = () => {};
  const ctx = new Proxy(
    { texts, fillText: (t) => texts.push(t), measureText: (t) => ({ width: 7 * t.length }) },
    {
      get: (o, k) => (k in o ? o[k] : noop),
      set: (o, k, v) => {
        o[k] = v;
        return true;
      },
    },
  );
  return ctx;
}

const START = {
  flow: { U: 1, V: 0, Omega: 0, aspect: 2 },
  added_mass: { mu1: 0.5, mu2: 2 },
  tumbling: { xi0: 0.4, eta0: -0.25 },
  rail: { psi_deg: 30 },
  bessel: { phi_hat: 1 },
  epsilon: { log10_eps: -1 },
  engineering: { frequency_hz: 1, amplitude_cm: 10 },
  smooth_start_k: { k: 3 },
  drag: { c_xi: 0.05, c_eta: 0.2 },
};

test("every widget of the engine has a picture, drawn with its axis labels", () => {
  assert.deepEqual(Object.keys(PICTURES).sort(), Object.keys(LECTURE_WIDGETS).sort());
  for (const [key, values] of Object.entries(START)) {
    const out = lectureUpdate(key, [], values);
    assert.ok(out.result, key);
    const ctx = fakeContext();
    const panels = drawPicture(ctx, PICTURES[key].draw(out.result), 600, 360);
    for (const p of panels) {
      if (p.ylabel) assert.ok(ctx.texts.includes(p.ylabel), `${key}: ${p.ylabel}`);
      if (p.xlabel) assert.ok(ctx.texts.includes(p.xlabel), `${key}: ${p.xlabel}`);
      assert.ok(p.box.x1 > p.box.x0 && p.box.y1 > p.box.y0, key);
      assert.ok(p.xlim[1] > p.xlim[0] && p.ylim[1] > p.ylim[0], key);
    }
  }
});

test("equal-aspect panels keep one scale on both axes", () => {
  const out = lectureUpdate("tumbling", [], START.tumbling);
  const [p] = drawPicture(fakeContext(), PICTURES.tumbling.draw(out.result), 600, 360);
  const sx = (p.box.x1 - p.box.x0) / (p.xlim[1] - p.xlim[0]);
  const sy = (p.box.y1 - p.box.y0) / (p.ylim[1] - p.ylim[0]);
  assert.ok(Math.abs(sx / sy - 1) < 1e-12, `${sx} vs ${sy}`);
});

test("refused values get the kernel widget's message; the engine keeps working", () => {
  const s = { name: "phi_hat", label: "φ̂ [rad]", min: 0, max: 4.6 };
  assert.equal(outOfRange(s, 5), "φ̂ [rad] must be between 0 and 4.6; got 5.0");
  assert.equal(outOfRange(s, Number.NaN), "φ̂ [rad] must be between 0 and 4.6; got nan");
  assert.equal(outOfRange(s, 4.6), null);
  assert.deepEqual(lectureUpdate("bessel", [s], { phi_hat: -1 }), {
    error: "φ̂ [rad] must be between 0 and 4.6; got -1.0",
  });
  assert.deepEqual(lectureUpdate("smooth_start_k", [], { k: 4 }), {
    error: "k must be an odd integer >= 3, got 4.0",
  });
  assert.ok(lectureUpdate("bessel", [s], { phi_hat: 2 }).readout.startsWith("φ̂ = 2.000 rad"));
});

test("viridis runs from dark purple to yellow and clamps", () => {
  assert.deepEqual(viridis(0), [68, 1, 84]);
  assert.deepEqual(viridis(1), [253, 231, 37]);
  assert.deepEqual(viridis(-3), viridis(0));
  assert.deepEqual(viridis(7), viridis(1));
});
