import assert from "node:assert/strict";
import { test } from "node:test";
import { decimalsFor, fmt, fmtSig, niceStep } from "../shared/format.js";
import { clampSpeed, nearestSpeed, Playback, SPEEDS, simPerWallSecond, timeText } from "../view/playback.js";
import { KEYS, keyAction } from "../view/toolbar.js";
import { buildTrajectory } from "../view/trajectory.js";
import { data, scene, swimFns } from "./helpers.js";

test("speeds: clamped to the offered range, the menu shows the nearest choice", () => {
  assert.deepEqual(SPEEDS, [0.25, 0.5, 1, 2, 4]);
  assert.equal(clampSpeed(3), 3);
  assert.equal(clampSpeed(100), 4);
  assert.equal(clampSpeed(0.01), 0.25);
  assert.equal(clampSpeed(Number.NaN), 1);
  assert.equal(clampSpeed(-2), 1);
  assert.equal(nearestSpeed(3), 4); // log scale: 3 is nearer 4 than 2
  assert.equal(nearestSpeed(2.8), 2);
  assert.equal(nearestSpeed(0.3), 0.25);
});

test("one period takes seconds_per_period of wall clock at 1x", () => {
  assert.equal(simPerWallSecond(2 * Math.PI, 4, 99), (2 * Math.PI) / 4);
  assert.equal(simPerWallSecond(6, 0, 99), 6 / 4); // unset: 4 s
  assert.equal(simPerWallSecond(0, 2, 3), 1.5); // no period: the looped span
  assert.equal(simPerWallSecond(0, 2, 0), 0.5);
});

test("time readout in periods, seconds only with units", () => {
  const D = buildTrajectory(data(swimFns, { span: 4, n: 41, period: 2 }));
  const st = { s: 3 };
  assert.equal(timeText(D, scene({ period: 2 }), st), "t = 3.00  (1.50 T)");
  assert.equal(timeText(D, scene({ period: 2, units: "m" }), st), "t = 3.00 s  (1.50 T)");
  assert.equal(timeText(D, scene({ period: 0 }), st), "t = 3.00");
  assert.equal(timeText(D, scene(), null), "t = \u2013");
});

test("number formats: true minus, no -0, round steps", () => {
  assert.equal(fmt(-1.234, 2), "\u22121.23");
  assert.equal(fmt(-0.001, 2), "0.00");
  assert.equal(fmtSig(0.012345, 2), "0.012");
  assert.equal(fmtSig(0), "0");
  assert.deepEqual([0.013, 0.3, 4, 60, 900].map(niceStep), [0.01, 0.2, 5, 50, 1000]);
  assert.equal(niceStep(-1), 1);
  assert.equal(niceStep(Number.POSITIVE_INFINITY), 1);
  assert.equal(decimalsFor(0.05), 2);
  assert.equal(decimalsFor(20), 0);
});

test("keyboard map: each key names one action", () => {
  assert.equal(keyAction(" "), "togglePlay");
  assert.equal(keyAction("ArrowLeft"), "stepBack");
  assert.equal(keyAction("Home"), "reset");
  assert.equal(keyAction("x"), null);
  const all = KEYS.flatMap((k) => k.keys);
  assert.equal(new Set(all).size, all.length);
  for (const k of KEYS) assert.ok(k.help.length > 0);
});

test("playback state: advance only while playing, keep the loop fraction on new data", () => {
  const D = buildTrajectory(data(swimFns, { span: 4, n: 41, period: 2 }));
  const p = new Playback();
  p.advance(D, 0.5, 2, 4);
  assert.equal(p.s, 0); // paused
  p.playing = true;
  assert.equal(p.setSpeed(2.2), 2); // the menu shows 2x, the rate is 2.2x
  assert.equal(p.speed, 2.2);
  p.setSpeed(2);
  p.advance(D, 0.5, 2, 4); // 0.5 s wall x 2x x (2 / 4) sim per wall second
  assert.equal(p.s, 0.5);
  p.advance({ ok: false }, 0.5, 2, 4);
  assert.equal(p.s, 0.5); // nothing to loop
  const D2 = buildTrajectory(data(swimFns, { span: 8, n: 81, period: 2 }));
  p.newData(D.L, D2);
  assert.equal(p.s, 1); // a quarter of the loop, as before
  p.jump(-3);
  assert.equal(p.s, 0);
  p.jump(2.5);
  p.newData(D2.L, { ok: false, error: "bad" });
  assert.equal(p.s, 0);
});
