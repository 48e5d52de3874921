"""The app's building blocks: shared layouts, boxes, buttons and :class:`ParamControl`.

Controls only wire: values go to :class:`~saucer_edu.state.AppState` (which validates them)
and everything about a parameter (label, range, step, format) comes from its
:class:`~saucer_edu.state.Param`. What the browser may send to any of these widgets is
decided in one place, :mod:`saucer_edu.dashboards.guard`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import ipywidgets as W

from .. import state as st
from .slider import ParamSlider

__all__ = ["ParamControl", "app_css", "box", "button", "html", "shared"]

_CSS_FILE = Path(__file__).resolve().parents[1] / "static" / "dashboard.css"
_SHARED: dict[str, W.Widget] = {}


def app_css() -> str:
    """The app's style sheet (``static/dashboard.css``) as a ``<style>`` element."""
    return f"<style>\n{_CSS_FILE.read_text(encoding='utf8')}</style>\n"


def shared(key: str) -> W.Widget:
    """Layouts and styles shared by all controls: one browser model each instead of one
    per widget (a dashboard has ~30 controls; fewer models render sooner)."""
    if key not in _SHARED:
        make = {
            # the slider with its number box: 170 px of track, 80 px of box (slider.css)
            "slider": lambda: W.Layout(width="auto"),
            "label": lambda: W.Layout(width="70px"),
            "slider_style": lambda: W.SliderStyle(),
            "label_style": lambda: W.widgets.widget_string.LabelStyle(),
            "row": lambda: W.Layout(),
            "plain": lambda: W.Layout(),  # never changed: shared by boxes, texts, buttons
            "auto": lambda: W.Layout(width="auto"),
            "html_style": lambda: W.widgets.widget_string.HTMLStyle(),
            "button_style": lambda: W.ButtonStyle(),
            "toggles_style": lambda: W.ToggleButtonsStyle(button_width="auto"),
        }[key]
        _SHARED[key] = make()
    return _SHARED[key]


def html(value: str = "", cls: str = "") -> W.HTML:
    """An HTML widget with the shared layout and style (two models fewer)."""
    w = W.HTML(value, layout=shared("plain"), style=shared("html_style"))
    if cls:
        w.add_class(cls)
    return w


def button(cls: str, width: str = "plain", **kwargs) -> W.Button:
    """A button with the shared style and a shared layout."""
    b = W.Button(layout=shared(width), style=shared("button_style"), **kwargs)
    b.add_class(cls)
    return b


def box(kind: type, children=(), layout: W.Layout | None = None) -> W.Box:
    """A VBox/HBox of ``children`` with the shared plain layout unless ``layout`` is given."""
    return kind(list(children), layout=layout or shared("plain"))


def name_for_messages(w: W.Widget, text: str) -> W.Widget:
    """Name ``w`` in the guard's messages (``"φ̂ must be between ..."``); returns ``w``."""
    w._guard_label = text  # type: ignore[attr-defined]
    return w


class ParamControl(W.HBox):
    """A slider with its number box for one numeric parameter, kept in step.

    The slider carries the CSS class ``saucer-<name>``, its number box
    ``saucer-<name>-text`` (drawn by the slider's own widget: a move of the slider is written
    into the box in the browser, so it costs no message from the kernel). Typed text is
    validated by :class:`AppState` before use (:meth:`type`). Label, range, step and format
    come from ``saucer_edu.state.PARAMS[name]``.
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
            st.AppState().replace(**{self.name: change["new"]})  # validates the value
        except ValueError as e:
            self._on_error(str(e))
            self.set(self._value)
            return
        self._value = float(change["new"])
        if "value" not in self.slider._property_lock:  # set from code: the box follows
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
            x = st.AppState().replace(**{self.name: text})
        except ValueError as e:
            self._on_error(str(e))
            self.set(self._value)  # keep the last good value
            return
        self.set(getattr(x, self.name))
        self._on_change()
