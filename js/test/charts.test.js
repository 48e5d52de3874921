import assert from "node:assert/strict";
import { test } from "node:test";
import { describeChart, extent, linearTicks, logTicks, readCharts } from "../charts/spec.js";

const buf = (xs) => new Float64Array(xs).buffer;

test("readCharts slices the buffer as the spec says", () => {
  const spec = [
    {
      key: "sigma",
      title: "σ(τ)",
      xlabel: "τ [rad]",
      ylabel: "σ [rad/s]",
      kind: "xy",
      series: [{ name: "σ", style: "line", color: "vermillion", x: [0, 3], y: [3, 3] }],
    },
  ];
  const { charts, errors } = readCharts(spec, buf([0, 1, 2, 5, 6, 7]));
  assert.deepEqual(errors, []);
  assert.equal(charts.length, 1);
  assert.deepEqual(Array.from(charts[0].series[0].x), [0, 1, 2]);
  assert.deepEqual(Array.from(charts[0].series[0].y), [5, 6, 7]);
});

test("readCharts drops a chart whose slice falls outside the data or is not finite", () => {
  const bad = [{ key: "a", series: [{ x: [0, 2], y: [2, 9] }] }];
  const r = readCharts(bad, buf([0, 1, 2, 3]));
  assert.equal(r.charts.length, 0);
  assert.match(r.errors[0], /^a: slice outside the data/);
  const nan = readCharts([{ key: "b", series: [{ x: [0, 1], y: [1, 1] }] }], buf([0, Number.NaN]));
  assert.equal(nan.charts.length, 0);
  assert.deepEqual(readCharts(null, null), { charts: [], errors: [] });
  assert.deepEqual(readCharts("nonsense", null).errors, ["bad chart list"]);
});

test("linear ticks are round and cover the range; log ticks are decades", () => {
  const t = linearTicks(0.013, 0.87, 5);
  assert.ok(t.lo <= 0.013 && t.hi >= 0.87);
  assert.deepEqual(
    t.ticks.map((x) => x[1]),
    ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"],
  );
  const l = logTicks(1.4e-3, 637);
  assert.equal(l.lo, 1e-3);
  assert.equal(l.hi, 1e3);
  assert.equal(l.ticks[0][1], "10\u207B\u00B3");
  assert.deepEqual(extent([[2, 2]]), [1.8, 2.2]);
});

test("describeChart names the axes with their units and the values of bars", () => {
  const { charts } = readCharts(
    [
      {
        key: "e",
        title: "budget",
        xlabel: "mean kinetic energy [J/m]",
        kind: "hbars",
        categories: ["spin", "body"],
        series: [{ style: "bar", x: [0, 2], y: [2, 2] }],
      },
    ],
    buf([0, 1, 637.5, 0.0139]),
  );
  assert.equal(describeChart(charts[0]), "budget; mean kinetic energy [J/m]: spin 638, body 0.0139.");
});
