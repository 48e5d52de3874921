"""The lecture widgets on the browser engine (``js/engine/lectures.js``) compute what the Python
widgets compute.

``saucer_edu.lecture_widgets`` is the reference: its ``compute_*`` functions (all physics from
``saucer_edu.core``) and each widget's readout. This test draws slider values at random (seeded),
with every range edge and the slider's start value, for every widget the engine computes
(``lecture_widgets.BROWSER_ENGINE``), computes them in Python **in this test run**, runs the
engine on the same values in one Node.js process (``js/tools/lectures_batch.mjs``) and compares:

* the readout: the same characters;
* every number behind the readout and the picture (mean velocities, simulated ones, energies,
  impulses, the tumbling path, the Bessel curve, ...): equal to ``RTOL = 1e-9`` relative to the
  size of the quantity (a component against the largest of its vector or series);
* refused values (out of range, not finite, an even ``k``, a drag too small to damp the
  momentum): the same message as the kernel's widget shows.

The drag widget (beyond the paper) gets ``DRAG_CASES`` random states: its period maps are a
second implementation of ``core.drag.period_maps`` (``js/engine/drag.js``).
"""

from __future__ import annotations

import functools
import json
import math
import random
import subprocess
from pathlib import Path

import numpy as np
import pytest

from saucer_edu import lecture_widgets as lw

pytestmark = pytest.mark.slow  # Node.js in a subprocess; simulations in both implementations

ROOT = Path(__file__).resolve().parents[1]
BATCH = ROOT / "js" / "tools" / "lectures_batch.mjs"
RTOL = 1e-9
PER_WIDGET = 60
DRAG_CASES = 220  # random (c_xi, c_eta) of the drag widget, besides its edges
SEED = 20261224

COMPUTE = {
    "flow": lw.compute_flow,
    "added_mass": lw.compute_added_mass,
    "tumbling": lw.compute_tumbling,
    "rail": lw.compute_rail,
    "bessel": lw.compute_bessel,
    "epsilon": lw.compute_epsilon,
    "engineering": lw.compute_engineering,
    "smooth_start_k": lw.compute_smooth_start_k,
    "drag": lw.compute_drag,
}


def python_numbers(key: str, r: dict) -> dict:
    """The numbers of a Python result, named as ``lectures_batch.mjs`` names the engine's."""

    def sub(a, step: int = 7) -> list[float]:
        a = np.asarray(a, float)
        idx = list(range(0, a.size, step))
        if a.size and (a.size - 1) % step:
            idx.append(a.size - 1)
        return [float(a[i]) for i in idx]

    v2 = lambda x: [float(x[0]), float(x[1])]  # noqa: E731
    if key == "flow":
        rb = r["robot"]
        return {
            "energy": r["energy"],
            "energy_added_masses": r["energy_added_masses"],
            "impulse": v2(r["impulse"]),
            "angular_impulse": r["angular_impulse"],
            "mu": [rb.mu1, rb.mu2, rb.J_fluid],
            "semi_axes": list(rb.semi_axes),
        }
    if key == "added_mass":
        return {
            "lambdas": [r["lambda1"], r["lambda2"], r["Lambda"]],
            "hull": None if r["hull"] is None else list(r["hull"]),
        }
    if key == "tumbling":
        return {"V": v2(r["V"]), "X": sub(r["path"].X), "Y": sub(r["path"].Y), "Lambda": r["robot"].Lambda}
    if key == "rail":
        return {"V": v2(r["V"]), "V_sim": v2(r["V_sim"]), "psi": r["gait"].psi}
    if key == "bessel":
        er = r["energy_ratio"]
        return {
            "V": v2(r["V"]),
            "along": r["along"],
            "speed": r["speed"],
            "energy_ratio": "inf" if math.isinf(er) else er,
            "optimum": r["optimum"].phi_hat,
            "curve_phi": sub(r["curve"][0]),
            "curve": sub(r["curve"][1]),
        }
    if key == "epsilon":
        return {k: r[k] for k in ("eps", "speed_sim", "speed_linear", "exact")}
    if key == "engineering":
        return {
            "omega": r["omega"],
            "A": r["A"],
            "r": r["r"],
            "semi_axes": [r["alpha"], r["beta"]],
            "speed": r["speed"],
            "fits": int(r["fits"]),
            "tip_speed": r["tip_speed"],
        }
    if key == "smooth_start_k":
        return {k: r[k] for k in ("k", "corrected", "printed", "simulated")}
    if key == "drag":
        return {
            "speeds": [float(x) for x in r["speeds"]],
            "steady": r["steady"],
            "ideal": r["ideal"],
            "drag": [r["drag"].xi, r["drag"].eta],
        }
    raise KeyError(key)


def _scale(key: str, name: str, py: dict, values: dict[str, float]) -> float:
    """What a number is relative to: its own vector or series, a velocity to the widget's speed,
    the fluid's impulse and energy to those of the hull's motion (a component that cancels, the
    angular impulse of a motion without turning, is round-off in both implementations)."""
    x = py[name]
    size = float(np.max(np.abs(x))) if isinstance(x, list) and x else abs(float(x))
    if key == "flow":
        a = max(py["semi_axes"])
        q = abs(values["U"]) + abs(values["V"]) + abs(values["Omega"]) * a  # [m/s]
        size = max(
            size, {"impulse": 1.0, "angular_impulse": a, "energy": q}.get(name, 0.0) * max(py["mu"]) * q
        )
    if key == "rail" and name in ("V", "V_sim"):
        size = max(size, float(np.hypot(*py["V"])))
    if key == "tumbling" and name in ("X", "Y"):
        size = max(size, float(np.max(np.abs(py["X"] + py["Y"]))))
    if key == "smooth_start_k":
        size = max(abs(py["corrected"]), abs(py["printed"]))
    if key == "drag" and name in ("speeds", "steady"):
        # with c_xi = c_eta the steady speed (and the speed after many periods) is zero: the
        # round-off of either implementation is measured against the widget's speeds
        size = max(size, py["ideal"], max(py["speeds"]))
    return size


def run_engine(node: str, items: list[dict]) -> list[dict]:
    r = subprocess.run(
        [node, str(BATCH)], input=json.dumps(items), capture_output=True, text=True, cwd=ROOT, timeout=1800
    )
    assert r.returncode == 0, r.stderr[-4000:]
    out = json.loads(r.stdout)
    assert len(out) == len(items)
    return out


@functools.cache
def widget(key: str) -> lw.LectureWidget:
    return lw.BY_NAME[key]()


def slider_specs(key: str) -> list[lw.Slider]:
    return widget(key)._spec


def random_values(rng: random.Random, sliders: list[lw.Slider], n: int) -> list[dict[str, float]]:
    """Start values, every combination of range edges, then random values (some on the slider's
    step grid, as a dragged slider gives them)."""
    out = [{s.name: float(s.value) for s in sliders}]
    for i in range(2 ** len(sliders)):
        out.append({s.name: float(s.max if (i >> j) & 1 else s.min) for j, s in enumerate(sliders)})
    while len(out) < n:
        v = {}
        for s in sliders:
            x = rng.uniform(s.min, s.max)
            if rng.random() < 0.4:
                x = min(max(s.min + round((x - s.min) / s.step) * s.step, s.min), s.max)
            v[s.name] = x
        out.append(v)
    return out


def bad_values(sliders: list[lw.Slider]) -> list[dict[str, float]]:
    good = {s.name: float(s.value) for s in sliders}
    out = []
    for s in sliders:
        for x in (s.min - s.step, s.max + 1e-9 * max(abs(s.max), 1.0) + s.step, math.nan, math.inf):
            out.append(good | {s.name: float(x)})
    return out


def _json_value(x: float) -> float | str:
    return x if math.isfinite(x) else ("nan" if math.isnan(x) else ("inf" if x > 0 else "-inf"))


@pytest.fixture(scope="module")
def cases() -> list[tuple[str, dict[str, float]]]:
    rng = random.Random(SEED)
    out = []
    for key in sorted(lw.BROWSER_ENGINE):
        sl = slider_specs(key)
        n = {"smooth_start_k": 5, "drag": DRAG_CASES}.get(key, PER_WIDGET)
        vals = random_values(rng, sl, n) if key != "smooth_start_k" else [{"k": k} for k in (3, 5, 7, 9, 11)]
        if key == "smooth_start_k":  # values the slider's range takes but the physics refuses
            vals += [{"k": 4.0}, {"k": 6.5}, {"k": 3.0000001}]
        if key == "drag":  # the same drag along both axes, one axis only, drags near zero
            # (below c ~ 1e-4 the steady state, (I - Phi)^-1 p with I - Phi ~ c, magnifies the
            # round-off of either implementation past 1e-9: 2e-9 apart at c_xi = 1e-6)
            vals += [{"c_xi": c, "c_eta": c} for c in (0.01, 0.05, 0.2, 0.37, 0.5)]
            vals += [{"c_xi": 0.0, "c_eta": c} for c in (1e-4, 1e-3, 0.01, 0.5)]
            vals += [{"c_xi": c, "c_eta": 0.0} for c in (1e-4, 1e-3, 0.01, 0.5)]
            vals += [{"c_xi": 1e-4, "c_eta": 4e-4}, {"c_xi": 0.5, "c_eta": 0.49}]
            # too small to damp the momentum within the core's tolerance: refused by both
            vals += [{"c_xi": 1e-12, "c_eta": 0.0}, {"c_xi": 3e-13, "c_eta": 2e-13}]
        out += [(key, v) for v in vals + bad_values(sl)]
    return out


def python_answer(key: str, values: dict[str, float]) -> dict:
    for s in slider_specs(key):
        refused = lw.out_of_range(s, values[s.name])
        if refused:
            return {"error": refused}
    try:
        res = COMPUTE[key](**values)
    except ValueError as exc:
        return {"error": str(exc)}
    return {"readout": widget(key)._readout(res), "numbers": python_numbers(key, res)}


def test_the_engine_computes_every_widget_the_python_module_lists(node):
    out = run_engine(node, [{"key": "nothing", "sliders": [], "values": {}}])
    assert "crash" in out[0] and "no lecture widget" in out[0]["crash"]
    text = (ROOT / "js" / "engine" / "lectures.js").read_text(encoding="utf-8")
    block = text[text.index("export const LECTURE_WIDGETS") :].split("};", 1)[0]
    assert set(lw.BROWSER_ENGINE) == set(re_keys(block))
    assert set(lw.BROWSER_ENGINE) == set(lw.BY_NAME)  # every lecture widget runs in the page


def re_keys(block: str) -> list[str]:
    import re

    return re.findall(r"^\s+(\w+): \{ compute", block, flags=re.M)


def test_engine_equals_python_on_random_slider_values(node, cases):
    items = [
        {
            "key": key,
            "sliders": [
                {"name": s.name, "label": s.label, "min": s.min, "max": s.max} for s in slider_specs(key)
            ],
            "values": {k: _json_value(x) for k, x in v.items()},
        }
        for key, v in cases
    ]
    js = run_engine(node, items)
    counts: dict[str, int] = {}
    refused = 0
    for (key, values), got in zip(cases, js, strict=True):
        want = python_answer(key, values)
        where = f"{key} {values}"
        assert "crash" not in got, f"{where}: {got['crash']}"
        if "error" in want:
            assert got.get("error") == want["error"], where
            refused += 1
            continue
        assert "error" not in got, f"{where}: the engine refused: {got['error']}"
        assert got["readout"] == want["readout"], where
        assert set(got["numbers"]) == set(want["numbers"]), where
        for name, w in want["numbers"].items():
            g = got["numbers"][name]
            if w is None or isinstance(w, str):
                assert g == w, f"{where}: {name}"
                continue
            tol = RTOL * _scale(key, name, want["numbers"], values) + 1e-300
            np.testing.assert_allclose(
                np.asarray(g, float), np.asarray(w, float), rtol=0, atol=tol, err_msg=f"{where}: {name}"
            )
        counts[key] = counts.get(key, 0) + 1
    assert set(counts) == set(lw.BROWSER_ENGINE)
    assert min(counts.values()) >= 5 and sum(counts.values()) >= 7 * PER_WIDGET
    assert counts["drag"] >= DRAG_CASES
    assert refused >= 4 * len(lw.BROWSER_ENGINE)
