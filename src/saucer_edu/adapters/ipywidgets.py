"""ipywidgets' private internals, in one place (tested against ipywidgets 8.1).

The app needs four things ipywidgets has no public API for:

* to record a trait's value as the browser already shows it, without sending it back
  (:func:`set_as_shown`; ``Widget._lock_property``);
* to tell whether a trait is being set by a message from the browser right now
  (:func:`set_by_browser`; ``Widget._property_lock``);
* to answer a message from the browser with an ``echo_update`` of its own, as ipywidgets
  does for traits that echo (:func:`send_echo`; ``Widget._send``);
* to chain the hook called when a widget is constructed and to hand a custom message on to
  the widget's handlers (:func:`construction_callback`, :func:`handle_custom_message`;
  ``Widget._widget_construction_callback``, ``Widget._handle_custom_msg``).

``tests/adapters/test_ipywidgets.py`` checks each of them against the installed version
and names that version when one has changed.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import ipywidgets as W

__all__ = [
    "construction_callback",
    "handle_custom_message",
    "send_echo",
    "set_as_shown",
    "set_by_browser",
    "version",
]


def version() -> str:
    """The installed ipywidgets version (what a failing adapter test names)."""
    return str(W.__version__)


@contextmanager
def _locked(widget: W.Widget, **json_values: Any) -> Iterator[None]:
    with widget._lock_property(**json_values):
        yield


def set_as_shown(widget: W.Widget, **json_values: Any) -> None:
    """Set traits to values the browser shows already, without sending them to it.

    Parameters
    ----------
    widget : ipywidgets.Widget
        The widget.
    **json_values
        ``trait=value``; each value as it is on the wire (JSON: str, number, bool).
    """
    with _locked(widget, **json_values):
        for name, value in json_values.items():
            setattr(widget, name, value)


def set_by_browser(widget: W.Widget, name: str) -> bool:
    """True while trait ``name`` of ``widget`` is being set by a message from the browser
    (inside ``set_state``: observers of the trait can tell a student's move from code)."""
    return name in widget._property_lock


def send_echo(widget: W.Widget, state: dict[str, Any]) -> None:
    """Send ``state`` (JSON values, no buffers) to the browser as an ``echo_update``: the
    browser's widget manager takes it as the answer to the message it sent last for those
    traits, and ignores it if it has sent a newer one since."""
    widget._send({"method": "echo_update", "state": state, "buffer_paths": []})


def construction_callback() -> Callable[[W.Widget], None] | None:
    """The hook ipywidgets calls with each widget constructed (set with the public
    ``Widget.on_widget_constructed``), so that a new hook can call the one before it."""
    return W.Widget._widget_construction_callback


def handle_custom_message(widget: W.Widget, content: Any, buffers: list) -> None:
    """Hand a custom message from the browser to the widget's ``on_msg`` handlers (what
    the widget's comm would have done; a button's click)."""
    widget._handle_custom_msg(content, buffers)
