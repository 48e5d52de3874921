"""The app's state (``saucer_edu.state``): the parameter registry and what derives from it."""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hs

import saucer_edu as se
from saucer_edu import state as st


def test_everything_derives_from_the_registry():
    from saucer_edu.state.registry import STATE_NAMES

    d = st.AppState()
    keys = [p.key for p in st.PARAMS.values()]
    assert len(set(keys)) == len(keys), "two parameters share a URL key"
    for n, p in st.PARAMS.items():
        assert n == p.name and n.isidentifier() and n not in st.CHOICES and n not in STATE_NAMES
        lo, hi = p.bounds
        assert lo <= p.default <= hi and getattr(d, n) == p.default, n
        slo, shi = p.slider_range
        assert lo <= slo < shi <= hi, n
        assert p.groups, f"{n} is shown nowhere"
    assert d.a == (0.0,) * st.HARMONICS and d.b == (1.0,) + (0.0,) * (st.HARMONICS - 1)
    assert d.to_query() == "gait=zigzag"
    groups = {g for p in st.PARAMS.values() for g in p.groups}
    assert groups == {"common", "fourier", "drag"} | {f"robot:{m}" for m in st.ROBOT_MODES} | {
        f"gait:{g}" for g in st.GAITS
    }


@pytest.mark.parametrize("name", list(st.PARAMS))
def test_every_parameter_is_validated_against_its_bounds(name):
    p = st.PARAMS[name]
    lo, hi = p.bounds
    assert getattr(st.AppState().replace(**{name: hi}), name) == hi
    for bad in (hi + 1.0, lo - 1.0, math.nan, "x", None, True):
        with pytest.raises(ValueError, match=re.escape(p.label)):
            st.AppState().replace(**{name: bad})


def _states():
    nums = {n: hs.floats(*p.bounds, allow_nan=False) for n, p in st.PARAMS.items()}
    return hs.builds(
        lambda changes, gait, robot, k, units, proj: st.AppState().replace(
            gait=gait, robot=robot, k=k, units=units, projector=proj, **changes
        ),
        hs.fixed_dictionaries({}, optional=nums),
        hs.sampled_from(st.GAITS),
        hs.sampled_from(st.ROBOT_MODES),
        hs.sampled_from(st.K_CHOICES),
        hs.sampled_from(st.UNITS),
        hs.booleans(),
    )


@settings(max_examples=60, deadline=None)
@given(_states())
def test_a_link_reproduces_the_state_exactly(s):
    back = st.AppState.from_query(s.to_query())
    assert (back.gait, back.robot, back.k, back.units, back.projector) == (
        s.gait,
        s.robot,
        s.k,
        s.units,
        s.projector,
    )
    for n, p in st.PARAMS.items():
        x = getattr(s, n)
        if math.isclose(x, p.default, rel_tol=1e-9, abs_tol=1e-12):  # left out of links
            assert getattr(back, n) == p.default, n
        else:
            assert getattr(back, n) == x, n  # exactly: what the student saw, not 6 digits of it


def test_a_link_keeps_a_value_that_six_digits_would_change():
    """lambda1 typed as 0.1111111111111111 equals lambda2 (a circle: Lambda = 0, no swimming);
    six digits in the link would make Lambda = 1.1e-7 and a robot that swims."""
    s = st.AppState().replace(lambda1=0.1111111111111111, lambda2=0.1111111111111111)
    back = st.AppState.from_query(s.to_query())
    assert back == s
    assert st.evaluate(back).speed == st.evaluate(s).speed == 0.0


def test_states_are_values():
    s = st.AppState().replace(phi_hat=1.2, b3=0.5)
    assert s == st.AppState().replace(b3=0.5).replace(phi_hat=1.2)
    assert s.replace(phi_hat=1.84) == st.AppState().replace(b3=0.5)  # back to the default
    assert dataclasses.replace(s, preset="ex1-sine") == s  # the preset caption is not compared
    assert s["b3"] == 0.5 and s["gait"] == "zigzag" and s.b[2] == 0.5
    with pytest.raises(AttributeError):
        s.no_such_parameter  # noqa: B018
    with pytest.raises(ValueError, match="unknown parameter 'nope'"):
        s.replace(nope=1)


def test_readouts_are_formatted_once_from_the_summary():
    sm = st.evaluate(st.AppState().replace(units="SI", robot="ellipse"))
    rows = st.readouts(sm)
    keys = [k for k, *_ in rows]
    assert keys[:4] == ["mean-speed", "mean-velocity", "mean-direction", "energy-ratio"]
    texts = st.readout_texts(sm)
    assert float(texts["mean-speed"]) == pytest.approx(sm.speed, rel=1e-5)
    assert float(texts["frequency"]) == pytest.approx(sm.state.omega / (2 * math.pi), rel=1e-4)
    assert "frequency" not in st.readout_texts(st.evaluate(st.AppState()))  # SI only


# ---- adding a parameter touches one place ------------------------------------------------
@pytest.fixture
def new_param():
    p = st.Param(
        "tilt",
        "θ_test",
        0.25,
        (-1.0, 1.0),
        step=0.05,
        groups=("gait:zigzag",),
        unit="rad",
        url="th",
        fmt=".4g",
        readout=True,
    )
    with pytest.MonkeyPatch.context() as mp:  # adding a parameter is adding one entry
        mp.setitem(st.PARAMS, "tilt", p)
        yield p
    assert "tilt" not in st.PARAMS


def test_a_registered_parameter_is_validated_linked_controlled_and_read_out(new_param):
    from saucer_edu.dashboards import Dashboard
    from widget_support import from_browser

    # validation
    assert st.AppState().tilt == 0.25
    assert st.AppState().replace(tilt=-0.5).tilt == -0.5
    with pytest.raises(ValueError, match="θ_test must be between -1 and 1"):
        st.AppState().replace(tilt=3)
    # the URL form, under its own key
    s = st.AppState().replace(tilt=0.75)
    assert "th=0.75" in s.to_query() and st.AppState.from_query(s.to_query()) == s
    assert st.AppState.from_query("th=-0.125").tilt == -0.125
    # a control in its group, with its label, range and step; the readouts show its value
    d = Dashboard(query="th=0.5")
    c = d.controls["tilt"]
    assert c in d.gait_box.children and "saucer-tilt" in c.slider._dom_classes
    assert (c.slider.min, c.slider.max, c.slider.step) == (-1.0, 1.0, 0.05)
    assert c.children[0].value == "θ_test" and c.text == "0.5"
    assert 'class="saucer-tilt-value">0.5<' in d.readouts.value
    # a student moves it (through the browser's message, past the guard)
    from_browser(c.slider, {"value": -0.35})
    assert d.state.tilt == -0.35 and d.message.value == ""
    assert 'class="saucer-tilt-value">-0.35<' in d.readouts.value
    assert "th=-0.35" in d.readouts.value  # the share link
    from_browser(c.slider, {"value": 7.0})
    assert "θ_test must be between -1 and 1" in d.message.value and d.state.tilt == -0.35
    d.gait_mode.value = "tumbling"  # not a tumbling parameter: not shown there
    assert c not in d.gait_box.children


def test_one_value_is_parsed_by_its_parameter():
    p = st.PARAMS["phi_hat"]
    assert p.parse("1.5") == 1.5 and p.parse(" −0.25 ") == -0.25 and p.parse(np.float32(2)) == 2.0
    for bad, why in (("abc", "not a number"), (True, "not a number"), (None, "not a number"),
                     ("1" * 65, "too long"), (math.inf, "finite"), (9.0, "between -5 and 5"),
                     ([1.0], "list is not a number")):
        with pytest.raises(ValueError, match=f"φ̂.*{why}|{why}"):
            p.parse(bad)
    assert st.AppState().replace(phi_hat="1.5").phi_hat == p.parse("1.5")


def test_every_preset_has_a_plain_name_and_a_one_line_tooltip():
    names = st.preset_names()
    assert set(st.PRESET_LABELS) == set(names)
    for n in names:
        label, tip = st.preset_label(n), st.preset_tooltip(n)
        assert label != n and "-" not in label  # not the URL identifier
        assert len(label) <= 32 and "\n" not in tip and len(tip) <= 80
    assert st.preset_label("ex2-simplest") == "Ex. 2 · simplest zigzag"
    assert len(set(map(st.preset_label, names))) == len(names)


# ---- drag (beyond the paper) --------------------------------------------------------------
def test_drag_is_off_by_default_and_old_links_still_mean_the_ideal_fluid():
    d = st.AppState()
    assert d.drag_xi == 0.0 and d.drag_eta == 0.0
    s = st.evaluate(d)
    assert s.drag is None and s.drag_speeds is None and s.drag_steady is None
    assert "drag-speed" not in st.readout_texts(s)
    assert "drag" not in [c.key for c in st.charts(s)]
    old = "gait=zigzag&psi=0.3&phi_hat=1.84&b1=1&omega=1"      # a link from before the control
    assert st.AppState.from_query(old).drag_xi == 0.0
    assert st.AppState.from_query(old).to_query() == st.AppState.from_query(old + "&drag_xi=0").to_query()


def test_drag_state_round_trips_and_is_validated():
    s = st.AppState().replace(drag_xi=0.05, drag_eta=0.2)
    assert s.to_query() == "gait=zigzag&drag_xi=0.05&drag_eta=0.2"
    assert st.AppState.from_query(s.to_query()) == s
    for bad in (-0.1, "x", math.inf):
        with pytest.raises(ValueError, match="drag c_ξ"):
            s.replace(drag_xi=bad)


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
