"""An accessible slider for one parameter (the app's sliders).

A WAI-ARIA slider drawn in the browser (``static/slider.js``): it is named by the
parameter's label and speaks its value with the unit; arrows step, Shift + arrows make fine
steps (a tenth of a step), PageUp/PageDown ten steps, Home/End go to the ends; mouse, pen and
touch drag the thumb. ipywidgets' own slider has no accessible name and no fine steps.

The slider may carry its number box (``box_label``), which shows :attr:`text`; the browser
keeps ``text`` equal to what the box shows. A move is written into the box by the browser
itself (as Python's ``format(value, ".6g")``) and sent as ``{value, text}``, so it costs no
message from the kernel; a typed text arrives as ``{text}`` alone (:meth:`on_typed`), and the
kernel answers with the value and the box's text where they differ from what it was sent.

What the browser may send is declared here for :mod:`saucer_edu.widgets.guard`:
``value``, a JSON number within ``[min, max]``, and ``text``, a string (the app parses it).
"""

from __future__ import annotations

import math
from pathlib import Path

import anywidget
import traitlets

from ..adapters import ipywidgets as internals
from .guard import slider_value, text_value

__all__ = ["ParamSlider", "decimals_for"]

_STATIC = Path(__file__).resolve().parents[1] / "static"


def decimals_for(step: float) -> int:
    """Decimals that show a fine step (``step / 10``) of a slider.

    Parameters
    ----------
    step : float
        Slider step [unit of the parameter].

    Returns
    -------
    int
        Number of decimals, 0 to 10.
    """
    if not (math.isfinite(step) and step > 0):
        raise ValueError(f"step must be finite and > 0, got {step!r}")
    return int(min(10, max(0, math.ceil(-math.log10(step / 10) - 1e-9))))


class ParamSlider(anywidget.AnyWidget):
    """A slider with ``value`` in ``[min, max]`` on a grid of ``step / 10``.

    Parameters
    ----------
    value, min, max, step : float
        Value, range and (coarse) step [unit of the parameter].
    label : str
        Accessible name (the parameter's label, e.g. ``"φ̂"``).
    unit : str
        Unit spoken after the value (``"rad"``).
    tooltip : str
        One line shown on hover.
    box_label : str
        Accessible name of the number box beside the slider; ``""``: no box.
    box_class : str
        CSS class of the box (the app's ``saucer-<name>-text``).
    text : str
        What the box shows (the browser keeps it so).
    """

    _esm = _STATIC / "slider.js"
    _css = _STATIC / "slider.css"
    #: the guard's allow-list: the browser may send ``value`` (a number in range), nothing else
    _browser_writable = {"value": slider_value, "text": text_value}

    #: no echo of every move (one message less per change): the browser shows its own move,
    #: and the kernel sends a value when it sets one itself (a preset) — and once more after
    #: the next move from the browser, which may have crossed that value on the way
    #: (see :meth:`set_state`)
    value = traitlets.Float(0.0).tag(sync=True, echo_update=False)
    min = traitlets.Float(0.0).tag(sync=True)
    max = traitlets.Float(1.0).tag(sync=True)
    step = traitlets.Float(0.01).tag(sync=True)
    label = traitlets.Unicode("").tag(sync=True)
    unit = traitlets.Unicode("").tag(sync=True)
    decimals = traitlets.Int(3).tag(sync=True)
    tooltip = traitlets.Unicode("").tag(sync=True)
    box_label = traitlets.Unicode("").tag(sync=True)
    box_class = traitlets.Unicode("").tag(sync=True)
    text = traitlets.Unicode("").tag(sync=True, echo_update=False)

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        if not (math.isfinite(self.min) and math.isfinite(self.max) and self.min < self.max):
            raise ValueError(f"min and max must be finite with min < max, got {self.min!r}, {self.max!r}")
        self.decimals = decimals_for(self.step)
        self._kernel_moved = False
        self.observe(self._note_kernel_move, "value")
        self._typed_callbacks: list = []
        self._moved_callbacks: list = []

    def on_typed(self, callback) -> None:
        """Call ``callback(text)`` when the student has typed ``text`` into the box (the
        browser sent ``text`` without a ``value``)."""
        self._typed_callbacks.append(callback)

    def on_moved(self, callback) -> None:
        """Call ``callback(text_sent)`` after a move from the browser (a message with a
        ``value``), once it is applied; ``text_sent``: the box's text came with it
        (``{value, text}``, as the browser sends a move). The owner may put the box right."""
        self._moved_callbacks.append(callback)

    def set_by_browser(self) -> bool:
        """True while the value is being set by a move from the browser (observers of
        ``value`` can tell a student's move from a value set by code)."""
        return internals.set_by_browser(self, "value")

    def set_text_as_shown(self, text: str) -> None:
        """Record ``text`` as the box's text without sending it (the browser shows it)."""
        internals.set_as_shown(self, text=text)

    def _note_kernel_move(self, change) -> None:
        if not internals.set_by_browser(self, "value"):  # set by the kernel
            self._kernel_moved = True

    def set_state(self, sync_data) -> None:
        """Apply a move from the browser. After the kernel has set the value itself, the
        next move is echoed once: had it been sent before the kernel's value arrived, the
        browser would now show the kernel's value while the kernel holds the move. It is an
        ``echo_update`` answering that move, so a browser that has moved on since ignores it
        (ipywidgets' front end matches an echo with the last message it sent)."""
        typed = isinstance(sync_data, dict) and "text" in sync_data and "value" not in sync_data
        moved = isinstance(sync_data, dict) and "value" in sync_data
        super().set_state(sync_data)
        if isinstance(sync_data, dict) and "value" in sync_data and self._kernel_moved:
            self._kernel_moved = False
            echo = {k: sync_data[k] for k in ("value", "text") if k in sync_data}
            internals.send_echo(self, echo)
        if typed:
            for cb in self._typed_callbacks:
                cb(self.text)
        if moved:
            for cb in self._moved_callbacks:
                cb("text" in sync_data)

    @traitlets.validate("value")
    def _clamp(self, proposal):
        v = float(proposal["value"])
        if not math.isfinite(v):
            raise traitlets.TraitError(f"value must be finite, got {v!r}")
        return min(max(v, self.min), self.max)
