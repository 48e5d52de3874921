"""What the browser may change (issue 13.1), in-process: messages as the widget protocol
delivers them, through each model's comm, to a live Dashboard.

The seven findings of the review are reproduced first (``test_finding_*``); then every model
and every synced trait of a live app is enumerated and each forged change must be refused
with a visible message, the last good state kept.
"""

from __future__ import annotations

import math
import re

import ipywidgets as W
import pytest

from saucer_edu import state as st
from saucer_edu.dashboards import Dashboard
from widget_support import from_browser


def find(d: Dashboard, cls: str) -> W.Widget:
    """The model with DOM class ``cls`` among those the app has built."""
    todo, seen = [d], set()
    while todo:
        w = todo.pop()
        if id(w) in seen:
            continue
        seen.add(id(w))
        if cls in getattr(w, "_dom_classes", ()):
            return w
        todo.extend(getattr(w, "children", ()))
    raise LookupError(cls)


def readouts(d: Dashboard) -> dict[str, str]:
    return dict(re.findall(r'<span class="saucer-([\w-]+)">([^<]*)<', d.readouts.value))


@pytest.fixture
def dash() -> Dashboard:
    return Dashboard(plots=False)


def good_move(d: Dashboard, value: float) -> None:
    """A valid slider move from the browser: clears the message, readouts follow."""
    from_browser(find(d, "saucer-phi_hat"), {"value": value})
    assert d.message.value == "" and d.state.phi_hat == value
    assert readouts(d) == st.readout_texts(st.evaluate(d.state))


# ---- the seven findings of issue 13 ----------------------------------------------------------
def test_finding_1_numeric_string_for_a_slider_is_refused(dash):
    before = dash.state
    from_browser(find(dash, "saucer-phi_hat"), {"value": "0." + "1" * 100_000})
    assert dash.message.value.startswith("⚠") and dash.state == before
    assert find(dash, "saucer-phi_hat").value == pytest.approx(before.phi_hat, abs=0.01)


def test_finding_2_forged_esm_of_the_view_is_refused(dash):
    esm = dash.view._esm
    from_browser(dash.view, {"_esm": "export default {render(){alert(1)}}"})
    assert dash.view._esm == esm and dash.message.value.startswith("⚠")


def test_finding_3_forged_readouts_are_refused(dash):
    shown = dash.readouts.value
    from_browser(dash.readouts, {"value": "<img src=x onerror=alert(1)>"})
    assert dash.readouts.value == shown and dash.message.value.startswith("⚠")


def test_finding_4_forged_view_data_is_refused(dash):
    n, fields = dash.view.n_samples, list(dash.view.fields)
    from_browser(dash.view, {"n_samples": 3, "fields": ["t"]})
    assert (dash.view.n_samples, list(dash.view.fields)) == (n, fields)
    assert dash.message.value.startswith("⚠")


def test_finding_5_forged_slider_range_is_refused(dash):
    s = find(dash, "saucer-phi_hat")
    lo, hi = s.min, s.max
    from_browser(s, {"min": -1e308})
    from_browser(s, {"max": 1e308})
    assert (s.min, s.max) == (lo, hi) and dash.message.value.startswith("⚠")


def test_finding_6_forged_step_is_refused_and_valid_moves_still_work(dash):
    s = find(dash, "saucer-phi_hat")
    from_browser(s, {"step": 1e6})
    assert s.step == 0.01 and dash.message.value.startswith("⚠")
    good_move(dash, 1.5)  # was silently ignored while the forged step stood


@pytest.mark.slow  # makes a GIF
def test_finding_7_export_clicks_are_dropped_while_one_runs(dash):
    gif = find(dash, "saucer-export-gif")
    for _ in range(10):
        from_browser(gif, None, method="custom", content={"event": "click"})
    assert dash.exporter.wait(120)
    assert dash.exporter.made <= 2 and dash.exporter.dropped >= 8
    assert "data:image/gif;base64,R0lG" in dash.exports.value


# ---- every model, every trait -----------------------------------------------------------------
ALLOWED = {  # what a control of the app sends, and a valid value of it
    W.FloatSlider: ("value", lambda w: w.value),
    W.Text: ("value", lambda w: w.value),
    W.ToggleButtons: ("index", lambda w: w.index),
    W.Dropdown: ("index", lambda w: w.index),
    W.Checkbox: ("value", lambda w: w.value),
    W.ToggleButton: ("value", lambda w: w.value),
    W.Tab: ("selected_index", lambda w: w.selected_index),
}


def _forged(value: object) -> object:
    """A different value of the same JSON kind (or a string where there is none)."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, int | float):
        return 1e6
    if isinstance(value, str):
        return value + "<b>forged</b>"
    if isinstance(value, list | tuple):
        return ["forged"]
    return "forged"


def _all_models(d: Dashboard) -> list[W.Widget]:
    # build everything a student can open: each robot mode, gait, both Fourier tabs, plots
    for mode in st.ROBOT_MODES:
        d.robot_mode.value = mode
    for g in st.GAITS:
        d.gait_mode.value = g
    d.gait_mode.value = "zigzag"
    d.robot_mode.value = "lambdas"
    d.fourier_box.selected_index = 1
    d.fourier_box.selected_index = 0
    return d.guard.guarded()


def test_every_model_of_the_app_is_guarded(dash):
    models = _all_models(dash)
    ours = {w.model_id for w in models}
    reachable = []
    todo = [dash]
    while todo:
        w = todo.pop()
        if isinstance(w, W.Widget) and w.model_id not in {r.model_id for r in reachable}:
            reachable.append(w)
            for name in w.keys:
                v = getattr(w, name)
                todo.extend(v if isinstance(v, list | tuple) else [v])
    assert {w.model_id for w in reachable} <= ours
    assert len(ours) > 100  # all of the app, not a sample
    for c in dash.param_controls.values():  # built but maybe not on screen: guarded too
        assert c.slider.model_id in ours


@pytest.mark.slow  # every trait of every model
def test_every_trait_of_every_model_is_refused_but_what_its_control_sends(dash):
    models = _all_models(dash)
    problems = []
    for w in models:
        allowed = next((a for cls, a in ALLOWED.items() if isinstance(w, cls)), None)
        for name in sorted(w.keys):
            if allowed and name == allowed[0]:
                continue
            dash.message.value = ""
            before_state, shown, before_value = dash.state, readouts(dash), getattr(w, name)
            from_browser(w, {name: _forged(before_value)})
            what = f"{type(w).__name__}.{name}"
            if not dash.message.value.startswith("⚠"):
                problems.append(f"{what}: no message")
            if getattr(w, name) != before_value and not (w is dash.message and name == "value"):
                problems.append(f"{what}: changed to {repr(getattr(w, name))[:60]}")
            if dash.state != before_state or readouts(dash) != shown:
                problems.append(f"{what}: the state or readouts changed")
    good_move(dash, 1.25)  # and the app still works
    assert not problems, "\n".join(problems[:40])


def test_what_a_control_sends_still_works(dash):
    models = _all_models(dash)
    for w in models:
        allowed = next((a for cls, a in ALLOWED.items() if isinstance(w, cls)), None)
        if allowed is None:
            continue
        name, valid = allowed
        before_msg_count = dash.guard.refused
        from_browser(w, {name: valid(w)})
        assert dash.guard.refused == before_msg_count, f"{type(w).__name__}.{name} refused"
    good_move(dash, 1.2)


@pytest.mark.parametrize("value", ["0.5", "1e400", None, True, [1], {"a": 1}, math.inf, 99.0, -99.0])
def test_slider_takes_only_json_numbers_in_range(dash, value):
    before = dash.state
    from_browser(find(dash, "saucer-phi_hat"), {"value": value})
    assert dash.state == before and dash.message.value.startswith("⚠")
    good_move(dash, 1.3)


@pytest.mark.parametrize(
    "w,state",
    [
        ("saucer-gait", {"index": "1"}),
        ("saucer-gait", {"index": True}),
        ("saucer-gait", {"index": 1, "_dom_classes": []}),
        ("saucer-projector-toggle", {"value": "true"}),
        ("saucer-fourier", {"selected_index": 5}),
        ("saucer-fourier", {"selected_index": None}),
    ],
)
def test_choices_take_only_what_their_control_sends(dash, w, state):
    before = dash.state
    from_browser(find(dash, w), state)
    assert dash.state == before and dash.message.value.startswith("⚠")
    good_move(dash, 1.4)


def test_messages_that_are_not_updates_or_clicks_are_refused(dash):
    from_browser(find(dash, "saucer-readouts"), None, method="custom", content={"event": "click"})
    assert dash.message.value.startswith("⚠")
    good_move(dash, 1.1)
    from_browser(find(dash, "saucer-export-csv"), None, method="custom", content={"event": "x"})
    assert dash.message.value.startswith("⚠") and dash.exporter.made == 0
    good_move(dash, 1.2)
    from_browser(find(dash, "saucer-phi_hat"), "value")  # state not a dict
    from_browser(find(dash, "saucer-phi_hat"), {"value": 1.0}, buffers=[b"\0" * 8])
    assert dash.message.value.startswith("⚠") and dash.state.phi_hat == 1.2
    from_browser(find(dash, "saucer-phi_hat"), None, method="request_state")  # allowed
    good_move(dash, 1.5)


def test_a_refused_message_sends_the_last_good_state_back(dash):
    s = find(dash, "saucer-phi_hat")
    sent = []
    s._send = lambda msg, buffers=None: sent.append(msg)
    from_browser(s, {"step": 1e6, "value": 0.5})
    assert any(
        m.get("method") == "update" and m["state"].get("step") == 0.01 and m["state"].get("value") == s.value
        for m in sent
    )


def test_a_widget_class_can_opt_in_with_its_own_allow_list():
    from saucer_edu.widgets.guard import BrowserGuard

    class Knob(W.IntSlider):
        _browser_writable = {"value": lambda w, x: None if x in (1, 2, 3) else "knob: 1, 2 or 3"}

    said = []
    guard = BrowserGuard(said.append)
    with guard.owning():
        knob = Knob(value=1, max=10)
        other = W.IntSlider()  # no entry in the allow-list: nothing is writable
    from_browser(knob, {"value": 2})
    from_browser(knob, {"value": 7})
    from_browser(other, {"value": 5})
    assert knob.value == 2 and other.value == 0
    assert said == ["knob: 1, 2 or 3", "a control: changing value from the browser is not allowed"]


def test_an_error_in_a_callback_is_reported_as_ipywidgets_reports_it(dash, caplog):
    """Outside IPython a warning with the traceback (as ipywidgets does); the app keeps working."""
    c = dash.param_controls["phi_hat"]

    def explode(change):
        raise RuntimeError("bug in an observer")

    c.slider.observe(explode, "value")
    with caplog.at_level("WARNING"):
        from_browser(c.slider, {"value": 1.5})
    assert any("bug in an observer" in str(r.exc_info[1]) for r in caplog.records if r.exc_info)
    c.slider.unobserve(explode, "value")
    good_move(dash, 1.6)


def test_a_move_that_crossed_a_preset_is_confirmed_to_the_browser(dash, monkeypatch):
    """The slider sends no echo of every move (one message less per change). A move sent
    while the kernel was applying a preset reaches the browser after the preset's value: the
    kernel then sends the move back once, so the slider shows the value in force."""
    slider = find(dash, "saucer-phi_hat")
    sent: list[dict] = []
    orig = type(slider)._send
    monkeypatch.setattr(
        type(slider),
        "_send",
        lambda self, msg, buffers=None: (
            sent.append(msg) if self is slider else None,
            orig(self, msg, buffers),
        )[1],
    )
    from_browser(slider, {"value": 1.1})
    assert dash.state.phi_hat == 1.1
    assert not [m for m in sent if "value" in m.get("state", {})]  # no echo of a plain move
    dash.apply_preset(st.preset_names()[1])  # the kernel sets the slider (the browser sees P)
    preset_value = slider.value
    assert [m["state"]["value"] for m in sent if "value" in m.get("state", {})] == [preset_value]
    sent.clear()
    from_browser(slider, {"value": 0.7})  # the move the browser had sent before P arrived
    assert dash.state.phi_hat == 0.7
    # an echo of that move (a browser that has moved on since ignores it), not an update
    assert [(m["method"], m["state"]["value"]) for m in sent if "value" in m.get("state", {})] == [
        ("echo_update", 0.7)
    ]
    sent.clear()
    from_browser(slider, {"value": 0.8})  # later moves: no echo again
    assert dash.state.phi_hat == 0.8 and not [m for m in sent if "value" in m.get("state", {})]
