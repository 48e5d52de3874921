"""Mission mode's widgets (saucer_edu.mission), in-process: values set as a student would, the
results compared with saucer_edu.core.missions called directly."""

from __future__ import annotations

import html
import re
import types

import numpy as np
import pytest

from saucer_edu.core import missions as ms
from saucer_edu.mission import MissionMode, split_query
from saucer_edu.widgets.mission import pack_path


def type_leg(m: MissionMode, zeta: str, periods: str, turn: str) -> None:
    m.zeta.value, m.periods.value, m.turn.value = zeta, periods, turn
    m.add_leg_from_fields()


def shown_score(m: MissionMode) -> list[tuple[float, float]]:
    time = [float(x) for x in re.findall(r"saucer-mission-time'>([\d.]+)<", m.score.value)]
    energy = [float(x) for x in re.findall(r"saucer-mission-energy'>([\d.]+)<", m.score.value)]
    return list(zip(time, energy, strict=True))


def test_the_screens_are_built_only_when_mission_mode_is_opened():
    import warnings

    import ipywidgets as W

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # Widget.widgets, to count models
        n0 = len(W.Widget.widgets)
        m = MissionMode()
        closed = len(W.Widget.widgets) - n0
        m.toggle.value = True
        opened = len(W.Widget.widgets) - n0
    assert closed <= 10 < 40 <= opened


def test_the_toggle_opens_the_level_select_and_a_level_its_course():
    m = MissionMode()
    assert m.screen.children == ()
    m.toggle.value = True
    assert m.screen.children == (m.select_screen,)
    for lvl in ms.LEVELS:
        assert lvl.goal.replace("'", "&#x27;") in m.select_text.value
    m.level_buttons[2].click()
    assert m.level.number == 3 and m.screen.children == (m.level_screen,)
    assert len(m.view.course["gates"]) == 2 and m.view.course["hull"] == [1.0, 0.5]
    m.back_button.click()
    assert m.screen.children == (m.select_screen,)
    m.toggle.value = False
    assert m.screen.children == ()


def test_a_route_typed_leg_by_leg_is_sailed_scored_and_judged_as_core_says():
    m = MissionMode()
    m.open_level(2)
    type_leg(m, "0.54", "5", "90")
    assert m.message.value == "" and m.legs == (ms.MissionLeg(turn=90, periods=5, zeta_hat=0.54),)
    m.sail_button.click()
    want = ms.sail(ms.level(2), m.legs)
    assert m.voyage.passed and want.passed
    [(t, e)] = shown_score(m)
    assert t == pytest.approx(want.score.time, abs=0.05)
    assert e == pytest.approx(want.score.energy / 1e3, abs=0.05)
    assert "passed" in m.score.value and m.view.status.startswith("Passed.")
    # the view holds the sailed trajectory, thinned at most
    rows = np.frombuffer(m.view.path, "<f8").reshape(6, m.view.path_samples)
    assert rows[1, -1] == pytest.approx(want.trajectory.X[-1]) and rows[0, 0] == 0.0
    assert 'href="?mission=2/t90,n5,z0.54"' in m.link.value
    # the lesson answers the task's question: it comes with the pass, not before
    assert html.escape(ms.level(2).lesson, quote=True) in m.score.value


def test_a_route_that_misses_says_so():
    m = MissionMode()
    m.open_level(2)
    type_leg(m, "0.54", "5", "0")  # no turn: the buoy is at 90°
    m.sail()
    assert not m.voyage.passed and "not yet" in m.score.value and "✗ Buoy 1 missed" in m.score.value
    assert m.view.status.startswith("Not yet.")
    m.plan_button.click()  # the planner's pass does not give the student the lesson
    assert m.planned.passed and "saucer-mission-lesson" not in m.score.value
    assert "spinning" not in m.goal.value  # level 2's answer is not in its goal or task


def test_plan_it_for_me_draws_the_planners_route_beside_the_students():
    m = MissionMode()
    m.open_level(4)
    type_leg(m, "0.5", "3", "0")
    m.sail()
    m.plan_button.click()
    assert m.planned.passed and m.view.plan_samples > 2 and m.view.path_samples > 2
    assert "Planner&#x27;s route: passed." in m.score.value or "Planner's route: passed." in m.score.value
    assert len(shown_score(m)) == 2
    assert "Its legs:" in m.score.value


@pytest.mark.parametrize(
    "zeta, periods, turn, words",
    [
        ("nan", "5", "0", "ζ̂ must be finite"),
        ("abc", "5", "0", "ζ̂ must be a number"),
        ("0.9", "5", "0", "outside the hull"),
        ("0.5", "2.5", "0", "periods must be a whole number"),
        ("0.5", "0", "0", "do nothing"),
        ("0.5", "5", "400", "turn must be between"),
        ("0.5", "101", "0", "periods must be between"),
    ],
)
def test_bad_input_shows_a_message_and_keeps_the_route(zeta, periods, turn, words):
    m = MissionMode()
    m.open_level(1)
    type_leg(m, "0.5", "2", "0")
    before = m.legs
    type_leg(m, zeta, periods, turn)
    assert m.legs == before
    assert "⚠" in m.message.value and words in m.message.value
    type_leg(m, "0.5", "3", "0")  # and it keeps working
    assert len(m.legs) == 2 and m.message.value == ""


def test_remove_and_clear_legs():
    m = MissionMode()
    m.open_level(1)
    for n in ("1", "2", "3"):
        type_leg(m, "0.5", n, "0")
    m.remove_choice.value = 1
    m.remove_button.click()
    assert [leg.periods for leg in m.legs] == [1, 3]
    assert [o[1] for o in m.remove_choice.options] == [0, 1]
    m.clear_button.click()
    assert m.legs == () and "No legs yet" in m.legs_html.value
    m.remove_button.click()
    assert "no leg to remove" in m.message.value
    m.sail()
    assert "no legs" in m.message.value


def test_the_apps_current_gait_is_a_leg_only_when_it_is_a_smooth_start():
    app = types.SimpleNamespace(gait="zigzag", phi_hat=0.7, k=5)
    m = MissionMode(current_state=lambda: app)
    m.open_level(1)
    m.gait.value = len(ms.GAITS)
    type_leg(m, "0.3", "2", "0")
    assert m.legs == () and "only a smooth start joins legs at rest" in m.message.value
    app.gait = "smooth"
    type_leg(m, "0.3", "2", "0")
    assert m.legs == (ms.MissionLeg(periods=2, zeta_hat=0.3, phi_hat=0.7, k=5),)


def test_a_link_opens_the_level_and_sails_its_route():
    m = MissionMode()
    m.apply_link("5/t-34.3774677078494,n13,z0.4542107069155013,f0.6")
    assert m.level.number == 5 and len(m.legs) == 1 and m.voyage is not None
    assert m.voyage.passed, [c.text for c in m.voyage.checks]
    m.apply_link("1,x0,y-2/n10,z0.5")
    assert (m.view.course["buoys"][0]["x"], m.view.course["buoys"][0]["y"]) == (0.0, -2.0)
    assert "x0,y-2" in m.link.value


@pytest.mark.parametrize(
    "text", ["9", "1/n5,znan", "1/n5,z0.9", "1,x0.2,y0", "x" * 2000, "1/" + "/".join(["t5"] * 30)]
)
def test_a_bad_link_shows_a_message_and_changes_nothing(text):
    m = MissionMode()
    m.apply_link("2/t90,n5,z0.54")
    legs, lvl = m.legs, m.level
    m.apply_link(text)
    assert m.legs == legs and m.level is lvl
    assert "Mission link not applied" in m.message.value
    fresh = MissionMode()
    fresh.apply_link(text)
    assert fresh.toggle.value and "Mission link not applied" in fresh.message.value
    assert fresh.message in fresh.screen.children


def test_split_query_takes_the_mission_out():
    assert split_query("?preset=example1&mission=2/t90,n5,z0.5&psi=0.3") == (
        "preset=example1&psi=0.3",
        "2/t90,n5,z0.5",
    )
    assert split_query("gait=zigzag") == ("gait=zigzag", None)
    assert split_query("?a2=0.1&b1=%20x") == ("?a2=0.1&b1=%20x", None)  # untouched
    assert split_query("mission=2%2Ft90%2Cn5%2Cz0.5")[1] == "2/t90,n5,z0.5"


def test_one_message_per_sail_with_one_binary_buffer():
    m = MissionMode()
    m.open_level(1)
    type_leg(m, "0.5", "5", "0")
    sent = []
    m.view._send = lambda msg, buffers=None: sent.append((msg, buffers))
    m.sail()
    assert len(sent) == 1
    msg, buffers = sent[0]
    assert set(msg["state"]) >= {"path_samples", "status"}
    assert msg["buffer_paths"] == [["path"]] and len(buffers) == 1


def test_pack_path_thins_long_routes_and_keeps_the_ends():
    v = ms.sail(ms.level(3), [ms.MissionLeg(periods=100, zeta_hat=0.1)] * 2)
    data, n = pack_path(v.trajectory)
    assert n <= 4001
    rows = np.frombuffer(data, "<f8").reshape(6, n)
    assert rows[0, -1] == v.trajectory.t[-1] and rows[1, -1] == v.trajectory.X[-1]


# ------------------------------------------------------------------ in the app
def test_the_app_holds_mission_mode_and_a_link_opens_it():
    from saucer_edu import state as st
    from saucer_edu.dashboards import Dashboard

    d = Dashboard()
    assert d.mission in d.children and not d.mission.toggle.value
    d.apply_query("preset=ex3-smooth&mission=2/t90,n5,z0.54")
    assert d.mission.level.number == 2 and d.mission.voyage.passed
    assert d.state == st.preset_state("ex3-smooth") and d.message.value == ""
    # the app's current gait (a smooth start now) is a leg of the route
    d.mission.gait.value = len(ms.GAITS)
    type_leg(d.mission, "0.3", "2", "0")
    assert d.mission.legs[-1] == ms.MissionLeg(periods=2, zeta_hat=0.3, phi_hat=d.state.phi_hat, k=d.state.k)
    d.apply_query("mission=7")
    assert "level 7 does not exist" in d.mission.message.value and d.mission.level.number == 2


def test_the_browser_cannot_forge_the_mission_view_or_a_panel():
    from saucer_edu.dashboards import Dashboard
    from widget_support import from_browser

    d = Dashboard()
    from_browser(d.mission.toggle, {"value": True})  # a click: allowed
    assert d.mission.toggle.value and d.mission.screen.children == (d.mission.select_screen,)
    d.mission.open_level(1)
    view = d.mission.view
    course, status = dict(view.course), view.status
    from_browser(view, {"status": "forged"})
    from_browser(view, {"course": {"buoys": []}})
    assert view.status == status and view.course == course
    assert d.message.value.startswith("⚠")
    shown = d.mission.score.value
    from_browser(d.mission.score, {"value": "<img src=x onerror=alert(1)>"})
    assert d.mission.score.value == shown
    d.mission.periods.value = "3"
    d.message.value = ""
    from_browser(d.mission.periods, {"value": 7})  # a number where text belongs
    assert d.mission.periods.value == "3" and d.message.value.startswith("⚠")
    from_browser(d.mission.periods, {"value": "7"})  # text: allowed
    assert d.mission.periods.value == "7"
