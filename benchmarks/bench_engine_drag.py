"""Speed of the drag widget's engine (``js/engine/drag.js`` via ``js/engine/lectures.js``) in Node.js.

Run:  .venv/bin/python benchmarks/bench_engine_drag.py [CHANGES]   (default 400)

One "change" is what the course site computes when a student moves a slider of the drag widget
(lectures 5 and 6): ``lectureUpdate("drag", ...)`` -- the period maps of one period (Chebyshev
collocation, 8 panels of degree 16: 8 linear solves of size 34), 60 periods from rest, the
steady state and the readout. The values walk the slider's grid (0 to 0.5, step 0.01) as a
dragged slider sends them; the first 50 changes warm the JIT up and are not counted. Prints
the median, the 90th percentile and the largest time per change [ms], the Python core's
``compute_drag`` on the same values for comparison, and the load average (the machine may be
shared). Nothing is asserted (the target is well under one frame, 16.7 ms).
"""

from __future__ import annotations

import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def value(k: int) -> float:
    """The k-th slider value of the walk (the same as the script's)."""
    return round(50 * abs(math.sin(0.37 * k))) / 100


SCRIPT = """
import { linearDrag, periodMaps } from "./js/engine/drag.js";
import { defaultRobot, lectureUpdate } from "./js/engine/lectures.js";
import { zigzag } from "./js/engine/gaits.js";
import { simplestOptimum } from "./js/engine/optimal.js";
const n = Number(process.argv[1]);
const sliders = [
  { name: "c_xi", label: "c_ξ", min: 0, max: 0.5 },
  { name: "c_eta", label: "c_η", min: 0, max: 0.5 },
];
const value = (k) => Math.round(50 * Math.abs(Math.sin(0.37 * k))) / 100;
const times = [];
for (let k = 0; k < n + 50; k++) {
  const values = { c_xi: value(k), c_eta: value(k + 11) };
  const t0 = performance.now();
  const out = lectureUpdate("drag", sliders, values);
  const t = performance.now() - t0;
  if (out.error) throw new Error(out.error);
  if (k >= 50) times.push(t);
}
// the period maps alone, on the engine's 8 panels of degree 16 and on the core's 32 of degree 24
const robot = defaultRobot();
const gait = zigzag(0.3, simplestOptimum(), {}, { 1: 1.0 });
const maps = {};
for (const [panels, degree] of [[8, 16], [32, 24]]) {
  const t = [];
  for (let k = 0; k < 60; k++) {
    const drag = linearDrag(value(k), value(k + 11));
    const t0 = performance.now();
    periodMaps(robot, gait, 1.0, drag, panels, degree);
    if (k >= 10) t.push(performance.now() - t0);
  }
  maps[`${panels} x ${degree}`] = t;
}
process.stdout.write(JSON.stringify({ times, maps }));
"""


def main(argv: list[str]) -> int:
    n = int(argv[0]) if argv else 400
    node = shutil.which("node")
    if node is None:
        print("Node.js is not installed")
        return 1
    r = subprocess.run(
        [node, "--input-type=module", "-e", SCRIPT, str(n)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    out = json.loads(r.stdout)
    times = sorted(out["times"])
    q90 = times[int(0.9 * (len(times) - 1))]
    print(
        f"engine (node {subprocess.run([node, '--version'], capture_output=True, text=True).stdout.strip()}):"
    )
    print(f"  drag widget, one slider change: median {statistics.median(times):.2f} ms, 90% {q90:.2f} ms,")
    print(f"  max {times[-1]:.2f} ms ({len(times)} changes)")
    for name, t in out["maps"].items():
        print(f"  period maps alone, {name} (panels x degree): median {statistics.median(t):.2f} ms")

    from saucer_edu import lecture_widgets as lw

    py = []
    for k in range(min(n, 60)):
        t0 = time.perf_counter()
        lw.compute_drag(value(k), value(k + 11))
        py.append(1e3 * (time.perf_counter() - t0))
    print(f"python core compute_drag: median {statistics.median(py):.2f} ms ({len(py)} changes)")
    print("load average (1, 5, 15 min): " + ", ".join(f"{x:.2f}" for x in os.getloadavg()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
