"""The app's shape-space panel, energy and plots panels, readouts and most-efficient button:
every number sent to the browser or shown is the library's (issue 8, part 4)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu import state as st
from saucer_edu.core import energy, shape_space
from saucer_edu.dashboards import Dashboard

QUERIES = [
    "",
    "psi=0.7&phi_hat=2.4&b1=0.6&a2=0.3&b3=0.2",
    "preset=ex3-smooth",
    "preset=ex6-engineering",
    "gait=tumbling&xi0=0.3&eta0=-0.2",
    "preset=ex4-small-angle",
]


def readout(d: Dashboard, cls: str) -> str:
    m = re.search(rf'class="saucer-{cls}">([^<]*)<', d.readouts.value)
    assert m, f"no readout {cls}"
    return m.group(1)


def library(d: Dashboard):
    s = d.state
    robot, _ = s.build_robot()
    gait = s.build_gait()
    return s, robot, gait


@pytest.mark.parametrize("query", QUERIES)
def test_readouts_equal_the_library(query):
    d = Dashboard(query=query)
    assert "⚠" not in d.message.value
    s, robot, gait = library(d)
    disp = shape_space.displacement_per_period(robot, gait, s.omega)
    text = readout(d, "displacement")
    mag, deg = (float(x) for x in re.match(r"([-\d.e+]+)(?: m)? at ([-\d.e+]+)°$", text).groups())
    assert mag == pytest.approx(math.hypot(*disp), rel=1e-5)
    ang = math.degrees(math.atan2(disp[1] + 0.0, disp[0] + 0.0))
    assert deg == pytest.approx(ang, abs=0.06)
    assert (" m at " in text) == (s.units == "SI")
    cot = energy.energy_budget(robot, gait, s.omega).kinetic_energy_ratio
    assert float(readout(d, "cost-of-transport")) == pytest.approx(cot, rel=1e-4)
    # one period's displacement is the mean velocity times the period (the view's arrow)
    np.testing.assert_allclose(
        disp, gait.mean_velocity(robot, s.omega) * 2 * np.pi / s.omega, rtol=1e-9, atol=1e-12
    )


def test_readout_without_mean_motion_says_infinite():
    sm = st.evaluate(st.AppState().replace(b=(0.0,) * 6, a=(1.0,) + (0.0,) * 5))  # a_1: no area
    assert st.readout_texts(sm)["cost-of-transport"] == "∞ (no mean motion)"
    assert st.readout_texts(sm)["displacement"] == "0 (no mean motion)"
    assert abs(sm.displacement_length) < 1e-15  # the library's line integral: round-off


@pytest.mark.parametrize("query", QUERIES)
def test_shape_panel_sends_the_library_loop_and_region(query):
    d = Dashboard(query=query)
    s, robot, gait = library(d)
    info = d.view.shape_info
    disp = shape_space.displacement_per_period(robot, gait, s.omega)
    np.testing.assert_allclose(info["displacement"], disp, rtol=1e-12, atol=1e-15)
    assert info["text"] == readout(d, "displacement")
    arr = np.frombuffer(d.view.shape_frames, dtype="<f8")
    if isinstance(gait, se.Tumbling):
        assert "no loop" in info["message"] and arr.size == 0
        return
    n, nx, ny = info["n_loop"], info["n_phi"], info["n_zeta"]
    assert arr.size == 2 * n + nx * ny + 2 * nx
    loop = shape_space.shape_loop(gait, n)
    np.testing.assert_array_equal(arr[:n], loop.phi)
    np.testing.assert_array_equal(arr[n : 2 * n], loop.zeta)
    region = shape_space.shape_space_field(robot, gait, n_phi=nx, n_zeta=ny, samples=n)
    w = arr[2 * n : 2 * n + nx * ny].reshape(ny, nx)
    np.testing.assert_array_equal(w, region.winding)
    np.testing.assert_array_equal(arr[2 * n + nx * ny :].reshape(2, nx), region.field)
    # what the shaded region integrates to is the displacement, to the grid's resolution
    approx = (w[None] * region.field[:, None, :]).sum(axis=(1, 2)) * region.cell_area
    assert np.hypot(*(approx - disp)) < 0.06 * np.hypot(*disp)
    x0, x1, z0, z1 = info["extent"]
    assert x0 < loop.phi.min() and loop.phi.max() < x1 and z0 < loop.zeta.min() < loop.zeta.max() < z1


@pytest.mark.parametrize("query", QUERIES)
def test_charts_are_the_library_numbers(query):
    d = Dashboard(query=query, plots=True)
    s, robot, gait = library(d)
    c = d.charts_view.charts()
    if isinstance(gait, se.Zigzag) and not isinstance(gait, se.SmoothStart):
        line, point = c["speed"]["series"]
        V = se.core.zigzag_mean_velocity(robot.Lambda, s.omega, gait.psi, line["x"], gait.a, gait.b)
        np.testing.assert_allclose(line["y"], np.hypot(*V), rtol=1e-12)
        assert point["y"][0] == pytest.approx(np.hypot(*gait.mean_velocity(robot, s.omega)))
    else:
        path = se.core.exact_trajectory(robot, gait, s.omega, periods=st.PATH_PERIODS, samples=961)
        np.testing.assert_allclose(c["path"]["series"][0]["x"], path.X, rtol=1e-12, atol=1e-14)
        assert c["path"]["title"].endswith(f"over {st.PATH_PERIODS} periods")
    tau = c["sigma"]["series"][0]["x"]
    np.testing.assert_allclose(
        c["sigma"]["series"][0]["y"], gait.sigma(robot, tau, s.omega), rtol=1e-12, atol=1e-12
    )
    v = gait.mean_velocity(robot, s.omega)
    mean2, osc2 = c["energy-split"]["series"][0]["y"]
    assert mean2 == pytest.approx(float(v @ v), rel=1e-6)
    assert osc2 / mean2 == pytest.approx(gait.energy_ratio(robot), rel=1e-6)
    b = energy.energy_budget(robot, gait, s.omega)
    np.testing.assert_allclose(c["energy-budget"]["series"][0]["y"], list(b.parts().values()), rtol=1e-12)
    assert c["energy-budget"]["categories"] == list(energy.ENERGY_PARTS.values())
    for chart in c.values():  # every axis says what it is, with a unit or "(dimensionless)"
        for label in (chart["xlabel"], chart["ylabel"]):
            assert label == "" or "[" in label or "(dimensionless)" in label, label
    unit = "[J/m]" if s.units == "SI" else "(dimensionless)"
    assert unit in c["energy-budget"]["xlabel"]


@pytest.mark.parametrize(("psi", "phi_hat"), [(0.3, 1.84), (1.1, 0.7), (-0.4, 3.1)])
def test_most_efficient_button_sets_the_optimum_and_the_link_carries_it(psi, phi_hat):
    d = Dashboard(query=f"psi={psi}&phi_hat={phi_hat}&b1=0.4&a3=0.2")
    from widget_support import from_browser

    from_browser(d.best_button, None, method="custom", content={"event": "click"})
    best = se.Zigzag.most_efficient(psi, phi_hat, terms=st.HARMONICS)
    g = d.state.build_gait()
    for n in range(1, st.HARMONICS + 1):
        assert g.a.get(n, 0.0) == pytest.approx(best.a.get(n, 0.0), abs=1e-12)
        assert g.b.get(n, 0.0) == pytest.approx(best.b.get(n, 0.0), abs=1e-12)
    assert sum(c * c for c in (*d.state.a, *d.state.b)) == pytest.approx(1.0, abs=1e-12)
    robot, _ = d.state.build_robot()
    assert g.energy_ratio(robot) == pytest.approx(best.energy_ratio(robot), rel=1e-9)
    assert g.energy_ratio(robot) <= se.Zigzag(psi=psi, phi_hat=phi_hat, b={1: 1.0}).energy_ratio(robot)
    # the link reproduces the state: its coefficients exactly
    d2 = Dashboard(query=d.state.to_query())
    assert d2.state.a + d2.state.b == d.state.a + d.state.b
    assert f"b1={d.state.b[0]!r}" in d.readouts.value  # the share link


def test_a_chart_that_cannot_be_drawn_leaves_the_rest_of_the_app_working(monkeypatch):
    import saucer_edu.dashboards.app as app_module

    d = Dashboard(plots=True)
    before = d.charts_view.data

    def broken(charts):
        raise ValueError("a chart series contains NaN or infinite values")

    monkeypatch.setattr(app_module, "pack_charts", broken)
    d.set(phi_hat=1.3)
    assert d.message.value.startswith("⚠ The plots cannot be drawn")
    speed = f"{d.summary.speed:.6g}"
    assert speed in d.view.announce and speed in d.readouts.value  # the view and readouts moved on
    assert d.charts_view.data == before  # the last good charts stay

    def crash(charts):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(app_module, "pack_charts", crash)  # any failure, also when opened
    d.charts_toggle.value = False
    d.charts_toggle.value = True
    assert d.message.value == "⚠ The plots cannot be drawn for this state (ZeroDivisionError)."
    monkeypatch.undo()
    d.set(phi_hat=1.4)
    assert d.message.value == "" and d.charts_view.data != before


def test_most_efficient_for_phi_hat_zero_is_a_message():
    d = Dashboard(query="phi_hat=0")
    before = d.state
    d.apply_most_efficient()
    assert "phi_hat must be non-zero" in d.message.value and d.state == before


def test_the_browser_can_change_nothing_in_the_panels():
    """The guard's allow-list: the charts and the view's shape-space data are the kernel's."""
    from widget_support import from_browser

    d = Dashboard(plots=True)
    spec, info = list(d.charts_view.spec), dict(d.view.shape_info)
    from_browser(d.charts_view, {"spec": [{"key": "forged"}]})
    from_browser(d.charts_view, {"projector": True})
    from_browser(d.view, {"shape_info": {"message": "forged"}})
    assert d.charts_view.spec == spec and d.view.shape_info == info
    assert not d.charts_view.projector
    assert "not allowed" in d.message.value or "may not" in d.message.value, d.message.value


def test_every_picture_of_a_change_travels_in_one_message_of_its_widget(monkeypatch):
    """With every panel open, a slider move sends the trajectory and the shape-space panel in
    the view's one message, then the charts in the charts widget's one message (each widget
    owns the data it draws). The charts drawn are the library's."""
    import ipywidgets as W

    from widget_support import from_browser

    d = Dashboard(plots=True)
    sent: list[tuple[W.Widget, dict]] = []
    orig = W.Widget._send
    monkeypatch.setattr(
        W.Widget,
        "_send",
        lambda self, msg, buffers=None: (sent.append((self, msg)), orig(self, msg, buffers))[1],
    )
    from_browser(d.param_controls["phi_hat"].slider, {"value": 1.3})
    assert d.state.phi_hat == 1.3

    def traits(m: dict) -> set[str]:  # binary traits travel as the message's buffers
        return set(m["state"]) | {p[0] for p in m["buffer_paths"]}

    pictures = [(w, traits(m)) for w, m in sent if w in (d.view, d.charts_view)]
    assert [w for w, _ in pictures] == [d.view, d.charts_view]
    assert {"frames", "shape_frames"} <= pictures[0][1] and {"data", "spec"} <= pictures[1][1]
    c = d.charts_view.charts()
    assert c["speed"]["series"][1]["x"][0] == 1.3  # the current φ̂, marked on the sweep
    expected = st.charts(d.summary)
    assert list(c) == [x.key for x in expected]
    np.testing.assert_array_equal(c["sigma"]["series"][0]["y"], expected[2].series[0].y)
    d.charts_toggle.value = False  # closed: the charts are not sent
    sent.clear()
    from_browser(d.param_controls["phi_hat"].slider, {"value": 1.4})
    assert [m for w, m in sent if w is d.view]
    assert not [m for w, m in sent if w is d.charts_view]
