"""One parameter's control (saucer_edu.dashboards.param_control): the slider and its number
box in step, typed text parsed by the parameter, messages for bad values."""

from __future__ import annotations

import pytest
from dashboard_support import check_against_core, typed

from saucer_edu import state as st
from saucer_edu.dashboards import Dashboard
from widget_support import from_browser


def test_text_entry(dash):
    typed(dash.param_controls["phi_hat"], "0.75")
    assert dash.state.phi_hat == 0.75
    assert dash.param_controls["phi_hat"].slider.value == 0.75
    assert dash.param_controls["phi_hat"].text == "0.75"
    check_against_core(dash)


def test_a_slider_move_costs_no_message_for_its_box_and_typing_is_answered(dash, monkeypatch):
    """The number box is drawn by the slider's widget: a move in the browser is written into
    the box there and sent with the value (nothing is sent back for the slider); a typed
    text is answered with the value and the box's text where they differ from what the box
    shows, in one message, also a refused one; a value the slider cannot reach stays in the
    box."""
    import ipywidgets as W

    c = dash.param_controls["phi_hat"]
    sent: list[dict] = []
    orig = W.Widget._send
    monkeypatch.setattr(
        W.Widget,
        "_send",
        lambda self, msg, buffers=None: (
            sent.append(msg) if self is c.slider else None,
            orig(self, msg, buffers),
        )[1],
    )
    from_browser(c.slider, {"value": 1.3, "text": "1.3"})  # as the browser sends a move
    assert dash.state.phi_hat == 1.3 and c.text == "1.3" and sent == []
    from_browser(c.slider, {"value": 1.35})  # a client that sends no text: none is needed
    assert dash.state.phi_hat == 1.35 and c.text == "1.35" and sent == []
    from_browser(c.slider, {"value": 1.3, "text": "9"})  # a text that is not the value
    assert dash.state.phi_hat == 1.3 and [m["state"] for m in sent] == [{"text": "1.3"}]
    sent.clear()
    typed(c, "1.25")
    assert [m["state"] for m in sent] == [{"value": 1.25}]  # the box already shows "1.25"
    sent.clear()
    typed(c, "1.250")  # the same value, written otherwise: the box is corrected
    assert [m["state"] for m in sent] == [{"text": "1.25"}] and dash.state.phi_hat == 1.25
    sent.clear()
    typed(c, "abc")
    assert "not a number" in dash.message.value and dash.state.phi_hat == 1.25
    assert [m["state"] for m in sent] == [{"text": "1.25"}]  # the box shows the value again
    sent.clear()
    dash.apply_preset(st.preset_names()[1])  # the kernel sets it: value and text together
    assert [sorted(m["state"]) for m in sent] == [["text", "value"]]
    for forged in ({"typed": "1"}, {"event": "click"}, "1.2", None):
        dash.message.value = ""
        from_browser(c.slider, None, method="custom", content=forged)
        assert "not allowed" in dash.message.value, forged
    dash.message.value = ""
    from_browser(c.slider, {"text": 5})
    assert "not text" in dash.message.value
    # a value beyond the slider's range: the thumb at the end, the box shows the value
    d = Dashboard(query="robot=physical")
    m = d.param_controls["M"]
    typed(m, "100")
    assert d.state.M == 100 and m.slider.value == m.slider.max < 100 and m.text == "100"


@pytest.mark.parametrize(
    "text,needle",
    [
        ("abc", "not a number"),
        ("nan", "finite"),
        ("1e400", "finite"),
        ("99", "between"),
        ("x" * 10_000, "too long"),
    ],
)
def test_bad_text_shows_message_and_keeps_state(dash, text, needle):
    before = dash.state
    typed(dash.param_controls["phi_hat"], text)
    assert needle in dash.message.value
    assert dash.state == before
    assert dash.param_controls["phi_hat"].text == f"{before.phi_hat:.6g}"
    dash.param_controls["phi_hat"].slider.value = 1.0  # keeps working
    assert dash.message.value == "" and dash.state.phi_hat == 1.0
    check_against_core(dash)


def test_forged_out_of_range_slider_value_is_rejected(dash):
    """The widget protocol lets a client set any value; the kernel checks it."""
    before = dash.state
    from_browser(dash.param_controls["lambda1"].slider, {"value": 5.0})
    assert dash.state.lambda1 == before.lambda1
    assert "between" in dash.message.value
    assert dash.param_controls["lambda1"].slider.value == pytest.approx(before.lambda1)
    for bad in (float("nan"), None, "abc", [1, 2]):
        from_browser(dash.param_controls["phi_hat"].slider, {"value": bad})
        assert dash.state.phi_hat == before.phi_hat
    dash.param_controls["phi_hat"].slider.value = 1.5  # still works
    assert dash.state.phi_hat == 1.5 and dash.message.value == ""


def test_huge_text_is_refused(dash):
    typed(dash.param_controls["psi"], "9" * 1_000_000)
    assert "too long" in dash.message.value
    check_against_core(dash)


def test_a_move_whose_box_text_is_not_its_value_is_put_right(dash):
    """A client that sends a move with some other text (the same value, a megabyte of text)
    does not leave that text as the box's: the box shows the value."""
    c = dash.param_controls["phi_hat"]
    from_browser(c.slider, {"value": c.slider.value, "text": "x" * 100_000})
    assert c.text == f"{dash.state.phi_hat:.6g}"
