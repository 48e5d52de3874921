"""One numeric parameter's control: :class:`ParamControl`, a slider with its number box.

Controls only wire: values are checked by the parameter's
:meth:`~saucer_edu.state.Param.parse` and everything about a parameter (label, range, step,
format) comes from its :class:`~saucer_edu.state.Param`. What the browser may send is decided
in one place, :mod:`saucer_edu.widgets.guard`.
"""

from __future__ import annotations

from collections.abc import Callable

import ipywidgets as W

from .. import state as st
from ..widgets.guard import name_for_messages
from ..widgets.slider import ParamSlider
from .parts import shared

__all__ = ["ParamControl"]


class ParamControl(W.HBox):
    """A slider with its number box for one numeric parameter, kept in step.

    The slider carries the CSS class ``saucer-<name>``, its number box
    ``saucer-<name>-text`` (drawn by the slider's own widget: a move of the slider is written
    into the box in the browser, so it costs no message from the kernel). Typed text is
    validated by :meth:`~saucer_edu.state.Param.parse` before use (:meth:`type`). Label,
    range, step and format come from ``saucer_edu.state.PARAMS[name]``.
    """

    def __init__(
        self, name: str, value: float, on_change: Callable[[], None], on_error: Callable[[str], None]
    ) -> None:
        p = st.PARAMS[name]
        slo, shi = p.slider_range
        self.name = name
        self.param = p
        spoken = p.label.split(" [")[0]
        self.slider = ParamSlider(
            value=min(max(value, slo), shi),
            min=slo,
            max=shi,
            step=p.step,
            label=spoken,
            unit=p.unit,
            # the box's label names it for screen readers (a <label for>); the CSS hides it
            # visually, since the row's label shows the same name
            box_label=f"{spoken}, typed value",
            box_class=f"saucer-{name}-text",
            text=p.format(value),
            layout=shared("slider"),
        )
        self.slider.add_class(f"saucer-{name}")
        name_for_messages(self.slider, p.label)
        label = W.Label(p.label, layout=shared("label"), style=shared("label_style"))
        super().__init__([label, self.slider], layout=shared("row"))
        self.add_class("saucer-param")
        self._value = float(value)
        self._mute = False
        self._on_change, self._on_error = on_change, on_error
        self.slider.observe(self._slid, "value")
        self.slider.on_typed(self.type)
        self.slider.on_moved(self._box_shows_value)

    @property
    def value(self) -> float:
        return self._value

    @property
    def text(self) -> str:
        """What the number box shows."""
        return self.slider.text

    def set(self, value: float) -> None:
        """Set from the program (a preset or a URL); does not fire ``on_change``."""
        self._mute = True
        try:
            self._value = float(value)
            lo, hi = self.slider.min, self.slider.max
            with self.slider.hold_sync():  # the value and the box's text in one message
                self.slider.value = min(max(self._value, lo), hi)
                self.slider.text = self.param.format(self._value)
        finally:
            self._mute = False

    def _slid(self, change) -> None:
        if self._mute:
            return
        if abs(float(change["new"]) - self._value) < 0.05 * (self.slider.step or 0.0):
            # the browser snapped a value set from code (a preset, a link) to the slider's
            # step grid: not a student's move, keep the exact value (the box shows it:
            # _box_shows_value)
            return
        try:
            self.param.parse(change["new"])
        except ValueError as e:
            self._on_error(str(e))
            self.set(self._value)
            return
        self._value = float(change["new"])
        if not self.slider.set_by_browser():  # set from code: the box follows
            self.slider.text = self.param.format(self._value)
        self._on_change()

    def _box_shows_value(self, text_sent: bool) -> None:
        """After a move from the browser: the box shows the value as the kernel writes it.
        A browser wrote it there and sent it (``text_sent``): a text that is not the value
        is put right; a client that sent no text has the box recorded as a browser's shows it."""
        shown = self.param.format(self._value)
        if not text_sent:
            self.slider.set_text_as_shown(shown)
        elif self.slider.text != shown:
            self.slider.text = shown

    def type(self, text: str) -> None:
        """What typing ``text`` into the box and pressing Enter does (the browser's message):
        a valid number moves the slider and the app; anything else leaves a message and the
        last good value in the box."""
        # the box shows what was typed: the kernel's text (sent below when it differs) is the
        # value written as the kernel writes it
        self.slider.set_text_as_shown(text)
        try:
            x = self.param.parse(text)
        except ValueError as e:
            self._on_error(str(e))
            self.set(self._value)  # keep the last good value
            return
        self.set(x)
        self._on_change()
