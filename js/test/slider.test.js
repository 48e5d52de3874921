import assert from "node:assert/strict";
import { test } from "node:test";
import { FINE, formatG, keyValue, PAGE, snap, valueAt, valueText } from "../slider/keys.js";

test("arrows step, Shift fine steps, PageUp/PageDown ten steps, Home/End the ends", () => {
  const r = [-5, 5, 0.01];
  assert.equal(keyValue("ArrowRight", false, 1.84, ...r), 1.85);
  assert.equal(keyValue("ArrowUp", false, 1.84, ...r), 1.85);
  assert.equal(keyValue("ArrowLeft", false, 1.84, ...r), 1.83);
  assert.equal(keyValue("ArrowDown", false, 1.84, ...r), 1.83);
  assert.equal(keyValue("ArrowRight", true, 1.84, ...r), 1.841);
  assert.equal(keyValue("ArrowLeft", true, 1.84, ...r), 1.839);
  assert.equal(keyValue("PageUp", false, 1.84, ...r), 1.94);
  assert.equal(keyValue("PageDown", false, 1.84, ...r), 1.74);
  assert.equal(keyValue("Home", false, 1.84, ...r), -5);
  assert.equal(keyValue("End", false, 1.84, ...r), 5);
  assert.equal(keyValue("a", false, 1.84, ...r), null);
  assert.equal(FINE, 10);
  assert.equal(PAGE, 10);
});

test("values stay in range and on the fine grid; repeated steps do not drift", () => {
  assert.equal(keyValue("End", false, 0, 0, 1, 0.1), 1);
  assert.equal(keyValue("ArrowRight", false, 0.99, 0, 1, 0.1), 1);
  assert.equal(keyValue("PageDown", false, 0.2, 0, 1, 0.1), 0);
  let v = 0;
  for (let i = 0; i < 300; i++) v = keyValue("ArrowRight", false, v, 0, 10, 0.01);
  assert.equal(v, 3);
  assert.equal(snap(Number.NaN, -1, 1, 0.1), -1);
  assert.equal(snap(0.123456, 0, 1, 0.01), 0.123);
});

test("pointer position maps onto the range", () => {
  assert.equal(valueAt(100, 100, 200, -1, 1, 0.01), -1);
  assert.equal(valueAt(200, 100, 200, -1, 1, 0.01), 0);
  assert.equal(valueAt(400, 100, 200, -1, 1, 0.01), 1);
  assert.equal(valueAt(10, 0, 0, 2, 3, 0.1), 2);
});

test("the spoken value has the text box's decimals, a true minus and the unit", () => {
  assert.equal(valueText(1.8399999999, 2, "rad"), "1.84 rad");
  assert.equal(valueText(-0.25, 2, ""), "\u22120.25");
});

test("the text box writes a value as Python's format(value, '.6g')", () => {
  // expected strings printed by Python 3.11: [v, format(v, ".6g")]
  const cases = [
    [0, "0"],
    [1, "1"],
    [-1, "-1"],
    [1.3, "1.3"],
    [0.7, "0.7"],
    [1.84, "1.84"],
    [1.841, "1.841"],
    [-0.35, "-0.35"],
    [0.001, "0.001"],
    [0.0001, "0.0001"],
    [0.00012345, "0.00012345"],
    [1e-5, "1e-05"],
    [-2.5e-7, "-2.5e-07"],
    [123456, "123456"],
    [1234567, "1.23457e+06"],
    [0.1 + 0.2, "0.3"],
    [2.675, "2.675"],
    [1e21, "1e+21"],
    [-0, "-0"],
    [1.23456789, "1.23457"],
    [99.99995, "99.9999"],
    [9.9999e-5, "9.9999e-05"],
    [5, "5"],
    [9.999995, "10"],
    [Number.NaN, "nan"],
    [Number.POSITIVE_INFINITY, "inf"],
  ];
  for (const [v, want] of cases) assert.equal(formatG(v), want, String(v));
  // every value of a slider's fine grid, as the app's sliders make them
  for (let i = -500; i <= 500; i++) {
    const v = snap(i / 100, -5, 5, 0.01);
    assert.equal(formatG(v), String(Number(v.toPrecision(6))), String(v));
  }
});
