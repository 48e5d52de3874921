"""The drag widget's period maps in the browser engine (``js/engine/drag.js``) against the core's.

``saucer_edu.core.drag.period_maps`` is the reference: its spectral collocation (32 panels of
degree 24) and, independent of it, DOP853 at ``rtol = 1e-13``. The engine uses the same
collocation on 8 panels of degree 16 (cheaper by about ten times); the maps Phi, p, G, q are
computed in this test run by both and compared to ``RTOL`` of their largest entry, for drags
across the slider's range, along one axis only, the same along both and none.
(``tests/test_engine_lectures.py`` compares what the widget shows: speeds, steady speed,
readout.)
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from saucer_edu import core
from saucer_edu.core import drag as core_drag
from support import run_node

pytestmark = pytest.mark.slow  # Node.js in a subprocess; DOP853 at rtol 1e-13

ROOT = Path(__file__).resolve().parents[1]
RTOL = 1e-13
DRAGS = [(0.0, 0.0), (0.5, 0.0), (0.0, 0.5), (0.5, 0.5), (0.05, 0.2), (0.01, 0.02), (0.23, 0.41)]

SCRIPT = """
import { linearDrag, periodMaps } from "./js/engine/drag.js";
import { defaultRobot } from "./js/engine/lectures.js";
import { zigzag } from "./js/engine/gaits.js";
import { simplestOptimum } from "./js/engine/optimal.js";
const drags = JSON.parse(process.argv[1]);
const robot = defaultRobot();
const gait = zigzag(0.3, simplestOptimum(), {}, { 1: 1.0 });
const flat = (m) => [m.Phi.flat(), m.p, m.G.flat(), m.q].flat();
const maps = drags.map(([a, b]) => flat(periodMaps(robot, gait, 1.0, linearDrag(a, b))));
process.stdout.write(JSON.stringify(maps));
"""


def _flat(maps) -> np.ndarray:
    Phi, p, G, q = maps
    return np.concatenate([np.ravel(Phi), p, np.ravel(G), q])


def test_engine_period_maps_equal_the_cores_spectral_and_dop853(node):
    engine = [np.array(m) for m in run_node(node, SCRIPT, json.dumps(DRAGS), timeout=600)]
    robot = core.examples.default_robot()
    gait = core.examples.simplest_zigzag(0.3, core.examples.simplest_optimum().phi_hat, 1.0)
    for (a, b), got in zip(DRAGS, engine, strict=True):
        drag = core.LinearDrag(xi=a, eta=b)
        spectral = _flat(core_drag.period_maps(robot, gait, 1.0, drag))
        ivp = _flat(core_drag.period_maps(robot, gait, 1.0, drag, method="ivp", rtol=1e-13))
        scale = float(np.max(np.abs(spectral)))
        np.testing.assert_allclose(got, spectral, rtol=0, atol=RTOL * scale, err_msg=f"{a}, {b}: spectral")
        # DOP853 is the slower, less exact of the two: 1e-11 of the size
        np.testing.assert_allclose(got, ivp, rtol=0, atol=1e-11 * scale, err_msg=f"{a}, {b}: DOP853")
