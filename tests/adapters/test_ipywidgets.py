"""The ipywidgets internals the app relies on (``saucer_edu.adapters.ipywidgets``) still
behave as the adapter expects. When one fails after an upgrade, its message names the
installed ipywidgets version and the internal that changed: adapt that one module."""

from __future__ import annotations

import ipywidgets as W
import pytest
import traitlets

from saucer_edu.adapters import ipywidgets as internals

VERSION = f"ipywidgets {W.__version__}"


def _fail(what: str) -> str:
    return f"{VERSION}: {what} changed; adapt saucer_edu/adapters/ipywidgets.py"


class _Probe(W.DOMWidget):
    value = traitlets.Float(0.0).tag(sync=True)
    text = traitlets.Unicode("").tag(sync=True)


@pytest.fixture
def sent(monkeypatch):
    """Every message a widget sends to the browser, as ``(widget, msg)``."""
    out: list[tuple[W.Widget, dict]] = []
    orig = W.Widget._send
    monkeypatch.setattr(
        W.Widget,
        "_send",
        lambda self, msg, buffers=None: (out.append((self, msg)), orig(self, msg, buffers))[1],
    )
    return out


def test_the_adapter_names_the_version():
    assert internals.version() == W.__version__


def test_set_as_shown_sets_without_sending(sent):
    w = _Probe()
    sent.clear()
    internals.set_as_shown(w, text="1.5")
    assert w.text == "1.5", _fail("Widget._lock_property (the value is not set)")
    assert not [m for x, m in sent if x is w], _fail("Widget._lock_property (the value was sent)")
    w.text = "2"  # and afterwards a value set by code is sent again
    assert [m for x, m in sent if x is w and "text" in m.get("state", {})], _fail(
        "Widget._lock_property (the lock stays)"
    )


def test_set_by_browser_is_true_only_inside_a_browser_message():
    w = _Probe()
    seen: list[bool] = []
    w.observe(lambda c: seen.append(internals.set_by_browser(w, "value")), "value")
    w.set_state({"value": 0.5})  # what a browser's update message does
    w.value = 0.75  # code
    assert seen == [True, False], _fail("Widget._property_lock during set_state")


def test_send_echo_sends_an_echo_update(sent):
    w = _Probe()
    sent.clear()
    internals.send_echo(w, {"value": 0.5, "text": "0.5"})
    msgs = [m for x, m in sent if x is w]
    assert msgs == [{"method": "echo_update", "state": {"value": 0.5, "text": "0.5"}, "buffer_paths": []}], (
        _fail("Widget._send")
    )


def test_construction_callback_is_the_hook_set_by_the_public_api():
    before = internals.construction_callback()
    made: list[W.Widget] = []
    try:
        W.Widget.on_widget_constructed(made.append)
        assert internals.construction_callback() == made.append, _fail("Widget._widget_construction_callback")
        w = _Probe()
        assert any(x is w for x in made), _fail("the widget construction callback")
    finally:
        W.Widget.on_widget_constructed(before)


def test_handle_custom_message_reaches_the_widgets_handlers():
    b = W.Button()
    clicks: list[W.Button] = []
    b.on_click(clicks.append)
    internals.handle_custom_message(b, {"event": "click"}, [])
    assert clicks == [b], _fail("Widget._handle_custom_msg")


def test_the_front_end_protocol_is_the_one_the_adapter_speaks():
    """echo_update exists from the widget protocol 2.1 on (ipywidgets 8)."""
    major = int(W.__version__.split(".")[0])
    assert major == 8, _fail(f"the major version (the adapter speaks protocol {W.__protocol_version__})")
