"""Helpers of the dashboard tests: the readouts as shown, compared with saucer_edu.core."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu.dashboards import Dashboard
from saucer_edu.widgets.view import unpack_frames
from widget_support import from_browser


def readout(d: Dashboard, cls: str) -> str:
    m = re.search(rf'class="{cls}">([^<]*)<', d.readouts.value)
    assert m, f"no readout {cls}"
    return m.group(1)


def numbers(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"[-+]?\d*\.?\d+(?:e[-+]?\d+)?", text)]


def check_against_core(d: Dashboard) -> None:
    s = d.state
    robot, _ = s.build_robot()
    gait = s.build_gait()
    v = gait.mean_velocity(robot, s.omega)
    assert float(readout(d, "saucer-mean-speed")) == pytest.approx(np.hypot(*v), rel=1e-5)
    np.testing.assert_allclose(numbers(readout(d, "saucer-mean-velocity")), v, rtol=1e-5, atol=1e-12)
    er = gait.energy_ratio(robot)
    shown = readout(d, "saucer-energy-ratio")
    if math.isfinite(er):
        assert float(shown) == pytest.approx(er, rel=1e-4)
    assert float(readout(d, "saucer-Lambda")) == pytest.approx(robot.Lambda, rel=1e-5)
    assert float(readout(d, "saucer-agreement")) < 1e-8
    # the view received the trajectory of this state
    data = unpack_frames(d.view.frames, d.view.fields, d.view.n_samples)
    ref = se.exact_trajectory(robot, gait, s.omega, periods=1, samples=501)
    np.testing.assert_allclose(data["X"], ref.X, atol=1e-12)
    np.testing.assert_allclose(data["phi"], ref.phi, atol=1e-12)
    assert d.view.mean_velocity == pytest.approx(list(v), abs=1e-15)


def typed(control, text: str) -> None:
    """The message the browser sends when a student types ``text`` into the box (Enter)."""
    from_browser(control.slider, {"text": text})
