"""The readouts' texts (saucer_edu.state.readouts), formatted once from the summary."""

from __future__ import annotations

import math

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu import state as st


def test_readouts_are_formatted_once_from_the_summary():
    sm = st.evaluate(st.AppState().replace(units="SI", robot="ellipse"))
    rows = st.readouts(sm)
    keys = [k for k, *_ in rows]
    assert keys[:4] == ["mean-speed", "mean-velocity", "mean-direction", "energy-ratio"]
    texts = st.readout_texts(sm)
    assert float(texts["mean-speed"]) == pytest.approx(sm.speed, rel=1e-5)
    assert float(texts["frequency"]) == pytest.approx(sm.state.omega / (2 * math.pi), rel=1e-4)
    assert "frequency" not in st.readout_texts(st.evaluate(st.AppState()))  # SI only


def test_drag_readout_and_chart_are_the_library():
    s = st.evaluate(st.AppState().replace(drag_xi=0.05, drag_eta=0.2))
    robot, gait = s.robot, s.gait
    drag = se.LinearDrag(0.05, 0.2)
    per = np.hypot(*se.mean_velocity_per_period(robot, gait, 1.0, drag, st.DRAG_PERIODS).T)
    steady = float(np.hypot(*se.steady_mean_velocity(robot, gait, 1.0, drag)))
    assert np.allclose(s.drag_speeds, per, rtol=1e-12) and s.drag_steady == pytest.approx(steady)
    text = st.readout_texts(s)["drag-speed"]
    assert f"{per[0]:.4g} (period 1)" in text and f"{per[-1]:.4g} (60)" in text
    assert "settled" in text and f"after long times {steady:.4g}" in text
    chart = next(c for c in st.charts(s) if c.key == "drag")
    assert np.array_equal(chart.series[0].y, s.drag_speeds)
    assert chart.series[1].y[0] == pytest.approx(s.speed)
    iso = st.readout_texts(st.evaluate(st.AppState().replace(drag_xi=0.05, drag_eta=0.05)))
    assert "decaying" in iso["drag-speed"] and iso["drag-speed"].endswith("after long times 0")
    # 1 % below its long-time speed after 60 periods: still growing, not "settled"
    slow = st.readout_texts(st.evaluate(st.AppState().replace(drag_xi=0.05)))["drag-speed"]
    assert "growing" in slow and "settled" not in slow
