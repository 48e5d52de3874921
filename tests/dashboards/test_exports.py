"""Exports that cannot be flooded (issue 13.2), in-process; the served test with busy
neighbours is tests/serving/test_untrusted.py."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu import state as st
from saucer_edu.core import shape_space
from saucer_edu.dashboards import Dashboard
from saucer_edu.dashboards import exports as ex
from widget_support import from_browser


def click(button) -> None:
    from_browser(button, None, method="custom", content={"event": "click"})


@pytest.fixture
def dash() -> Dashboard:
    return Dashboard()


@pytest.mark.slow  # makes a GIF
def test_ten_clicks_in_a_fifth_of_a_second_make_one_file_and_say_so(dash):
    for _ in range(10):
        click(dash.gif_button)
        time.sleep(0.02)
    assert dash.exporter.wait(120)
    assert dash.exporter.made == 1 and dash.exporter.dropped == 9
    assert "dropped" in dash.message.value
    assert "data:image/gif;base64,R0lG" in dash.exports.value


@pytest.mark.slow  # waits for an export
def test_the_limit_counts_from_arrival_not_from_when_an_export_ends(dash, monkeypatch):
    gate = threading.Event()
    real = ex.encode

    def slow(summary, kind):  # an export that runs until the test lets it finish
        gate.wait(30)
        return real(summary, kind)

    monkeypatch.setattr(ex, "encode", slow)
    click(dash.csv_button)
    assert dash.exporter.busy
    click(dash.png_button)  # arrives while the first runs: dropped at once
    assert dash.exporter.dropped == 1 and "being made" in dash.message.value
    gate.set()
    assert dash.exporter.wait(60) and dash.exporter.made == 1
    assert "saucer-download-csv" in dash.exports.value
    click(dash.csv_button)  # within a second of the last accepted click
    assert dash.exporter.dropped == 2 and "One export per" in dash.message.value
    dash.exporter._last -= ex.MIN_INTERVAL  # a second later
    click(dash.png_button)
    assert dash.exporter.wait(60) and dash.exporter.made == 2
    assert "saucer-download-png" in dash.exports.value


def test_a_gif_is_bounded_in_time(dash, monkeypatch):
    s = st.evaluate(st.AppState())
    with pytest.raises(ex.ExportTooSlow):
        ex._gif(s, time_limit=0.0)
    monkeypatch.setattr(ex, "GIF_TIME_LIMIT", 0.0)
    click(dash.gif_button)
    assert dash.exporter.wait(60)
    assert "took too long" in dash.message.value and dash.exporter.made == 0
    dash.param_controls["phi_hat"].slider.value = 1.2  # the app goes on
    assert dash.message.value == "" and dash.state.phi_hat == 1.2


def test_export_kinds_are_checked(dash):
    assert dash.export("zip") == ""
    assert "kind must be one of csv, gif, png" in dash.message.value
    with pytest.raises(ValueError, match="kind"):
        ex.encode(st.evaluate(st.AppState()), "zip")


@pytest.mark.slow  # makes a GIF and a PNG
def test_exports(dash):
    assert dash.export("csv") == "saucer_trajectory.csv"
    assert "data:text/csv;base64," in dash.exports.value
    dash.exporter._last = -1e9  # past the one-export-per-second limit
    assert dash.export("png") == "saucer_path.png"
    dash.exporter._last = -1e9  # past the one-export-per-second limit
    assert dash.export("gif") == "saucer_period.gif"
    assert "data:image/gif;base64,R0lG" in dash.exports.value  # GIF magic


def test_export_flood_is_rate_limited(dash):
    assert dash.export("csv")
    assert dash.export("gif") == ""  # within a second of the last export


@pytest.mark.slow  # draws a figure
def test_path_png_says_and_shows_the_same_number_of_periods():
    """Issue 9: the button said 4 periods and the file held 1."""
    d = Dashboard()
    assert f"over {ex.PNG_PERIODS} periods" in d.png_button.tooltip
    s = d.summary
    fig = ex.path_figure(s)
    X = fig.axes[0].lines[0].get_xdata()
    path = se.core.exact_trajectory(s.robot, s.gait, s.state.omega, periods=ex.PNG_PERIODS, samples=len(X))
    np.testing.assert_allclose(X, path.X)
    dx = X[-1] - X[0]
    one = shape_space.displacement_per_period(s.robot, s.gait, s.state.omega)[0]
    assert dx == pytest.approx(ex.PNG_PERIODS * one, rel=1e-6)
    assert fig.axes[0].get_title() == f"path over {ex.PNG_PERIODS} periods"
    assert ex.encode(s, "png")[:4] == b"\x89PNG"
