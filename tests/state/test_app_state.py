"""The app's state (``saucer_edu.state.app_state``): validated values, links, presets."""

from __future__ import annotations

import dataclasses
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as hs

from saucer_edu import state as st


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


# ---- adding a parameter touches one place ------------------------------------------------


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
    old = "gait=zigzag&psi=0.3&phi_hat=1.84&b1=1&omega=1"  # a link from before the control
    assert st.AppState.from_query(old).drag_xi == 0.0
    assert st.AppState.from_query(old).to_query() == st.AppState.from_query(old + "&drag_xi=0").to_query()


def test_drag_state_round_trips_and_is_validated():
    s = st.AppState().replace(drag_xi=0.05, drag_eta=0.2)
    assert s.to_query() == "gait=zigzag&drag_xi=0.05&drag_eta=0.2"
    assert st.AppState.from_query(s.to_query()) == s
    for bad in (-0.1, "x", math.inf):
        with pytest.raises(ValueError, match="drag c_ξ"):
            s.replace(drag_xi=bad)
