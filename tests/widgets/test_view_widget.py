"""Kernel-side tests of SaucerView (no browser needed)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import traitlets

from saucer_edu.widgets.view import FIELDS, FLOW_FIELDS, SaucerView, pack_frames, unpack_frames


def series(n=50):
    t = np.linspace(0.0, 2 * np.pi, n)
    return {
        "t": t,
        "X": 0.1 * t,
        "Y": np.sin(t),
        "phi": 0.3 * np.sin(t),
        "xi": np.cos(t),
        "eta": 0.5 * np.cos(t),
        "spin": t,
        "X0x": 0.01 * np.cos(t),
        "X0y": 0.01 * np.sin(t),
        "Vsx": np.full(n, 0.1),
        "Vsy": np.cos(t),
    }


def test_pack_layout_is_little_endian_row_major():
    rows = [np.arange(3.0), np.arange(3.0) + 10]
    raw = pack_frames(rows)
    assert len(raw) == 6 * 8
    assert np.array_equal(np.frombuffer(raw, "<f8"), [0, 1, 2, 10, 11, 12])
    back = unpack_frames(raw, ["a", "b"], 3)
    assert np.array_equal(back["b"], rows[1])
    with pytest.raises(ValueError, match="expected"):
        unpack_frames(raw, ["a", "b"], 4)


def test_set_trajectory_is_one_message_with_one_binary_buffer():
    view = SaucerView()
    messages = []
    view._send = lambda msg, buffers=None: messages.append((msg, buffers))  # capture the wire
    s = series()
    view.set_trajectory(*[s[f] for f in FIELDS], period=2.0, mean_velocity=[0.1, 0.0])
    assert len(messages) == 1
    msg, buffers = messages[0]
    assert msg["method"] == "update"
    assert {"fields", "n_samples", "period", "mean_velocity"} <= set(msg["state"])
    assert msg["buffer_paths"] == [["frames"]]
    assert len(buffers) == 1 and bytes(buffers[0]) == view.frames
    assert view.fields == list(FIELDS)
    assert view.n_samples == 50
    assert isinstance(view.frames, bytes) and len(view.frames) == len(FIELDS) * 50 * 8
    back = view.trajectory()
    for name in FIELDS:
        assert np.array_equal(back[name], s[name]), name
    view.clear()
    assert view.n_samples == 0 and view.trajectory() == {}


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ({"X": np.zeros(49)}, "X has 49 samples"),
        ({"Y": np.full(50, np.nan)}, "Y contains NaN"),
        ({"t": np.zeros(50)}, "strictly increasing"),
        ({"phi": np.zeros((50, 1))}, "one-dimensional"),
    ],
)
def test_set_trajectory_rejects_bad_series(change, match):
    s = series() | change
    with pytest.raises(ValueError, match=match):
        SaucerView().set_trajectory(*[s[f] for f in FIELDS], period=1.0)


def test_set_trajectory_rejects_unknown_traits():
    s = series()
    with pytest.raises(TypeError, match="nonsense"):
        SaucerView().set_trajectory(*[s[f] for f in FIELDS], period=1.0, nonsense=3)


def test_trait_validation():
    view = SaucerView()
    view.speed = 10
    assert view.speed == 4.0
    view.speed = 0.01
    assert view.speed == 0.25
    view.rail_angle = None  # orbit mode
    assert view.rail_angle is None
    with pytest.raises(traitlets.TraitError):
        view.semi_axes = [1.0, -1.0]
    with pytest.raises(traitlets.TraitError):
        view.period = 0.0
    with pytest.raises(traitlets.TraitError):
        view.trail_time = math.inf


def test_static_assets_ship_with_the_module():
    view = SaucerView()
    # an ES module with a default export (esbuild writes it as `export { x as default }`)
    assert re.search(r"export default|export \{[^}]*\bas default\b", view._esm)
    assert "requestAnimationFrame" in view._esm
    assert ".saucer-view" in view._css
    # playback never writes to the kernel: the ESM has no model.set / save_changes calls
    assert "model.set(" not in view._esm
    assert "save_changes(" not in view._esm


def test_bad_shape_data_is_refused_by_pack_shape():
    from saucer_edu.widgets.view import pack_shape

    with pytest.raises(ValueError, match="inconsistent sizes"):
        pack_shape([0, 1, 2], [0, 1], [0, 1], [0, 1], np.zeros((2, 2)), np.zeros((2, 2)), [0, 0])
    with pytest.raises(ValueError, match="NaN"):
        pack_shape([0, np.nan, 2], [0, 1, 0], [0, 1], [0, 1], np.zeros((2, 2)), np.zeros((2, 2)), [0, 0])


# ---- the fluid layer's rows (issue 21): the body's velocity in body axes ------------------
def test_the_fluid_layers_rows_and_hull_come_in_the_one_message():
    view = SaucerView()
    messages = []
    view._send = lambda msg, buffers=None: messages.append((msg, buffers))
    n = 40
    t = np.linspace(0, 1, n)
    rows = [t] + [np.sin(k * t) for k in range(1, len(FIELDS))]
    vel = (np.cos(t), np.sin(t), 0.5 + t)
    view.set_trajectory(
        *rows,
        period=1.0,
        body_velocity=vel,
        flow_hull={"semi_axes": [1.0, 0.5], "text": "The flow is round it."},
    )
    assert len(messages) == 1 and "flow_hull" in messages[0][0]["state"]
    assert view.fields == [*FIELDS, *FLOW_FIELDS]
    back = view.trajectory()
    for name, row in zip(FLOW_FIELDS, vel, strict=True):
        np.testing.assert_array_equal(back[name], row)
    with pytest.raises(ValueError, match="body_velocity Vb"):
        view.set_trajectory(*rows, period=1.0, body_velocity=(vel[0], vel[1][:-1], vel[2]))
    with pytest.raises(ValueError, match="body_velocity Omega"):
        view.set_trajectory(*rows, period=1.0, body_velocity=(vel[0], vel[1], vel[2] * np.nan))
    view.set_trajectory(*rows, period=1.0)  # without: the rows are gone
    assert view.fields == list(FIELDS)
