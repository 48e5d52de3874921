"""The app's small parts: its style sheet, layouts and styles shared by every control (one
browser model each), HTML boxes and buttons."""

from __future__ import annotations

from pathlib import Path

import ipywidgets as W

__all__ = ["app_css", "box", "button", "html", "shared"]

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
