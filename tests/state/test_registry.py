"""The parameter registry (saucer_edu.state.registry): everything derives from PARAMS, and
adding a parameter is adding one entry there."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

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
    c = d.param_controls["tilt"]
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
    for bad, why in (
        ("abc", "not a number"),
        (True, "not a number"),
        (None, "not a number"),
        ("1" * 65, "too long"),
        (math.inf, "finite"),
        (9.0, "between -5 and 5"),
        ([1.0], "list is not a number"),
    ):
        with pytest.raises(ValueError, match=f"φ̂.*{why}|{why}"):
            p.parse(bad)
    assert st.AppState().replace(phi_hat="1.5").phi_hat == p.parse("1.5")


@pytest.mark.parametrize("bad", ["inf", "-inf", "nan", "3.5", 3.5, float("inf"), True, "three"])
def test_k_is_an_integer_or_a_message_never_a_truncation_or_a_crash(bad: object) -> None:
    # k=inf once raised OverflowError (no message in the app), k=3.5 was silently read as 3
    with pytest.raises(ValueError, match=r"^k must be an odd integer from 3 to 15, got "):
        st.AppState().replace(k=bad)


def test_k_written_as_a_whole_float_is_that_integer() -> None:
    assert st.AppState().replace(k="5.0").k == 5
