"""The app's layout, built in small functions: each makes one part of the page and returns
its widgets; :class:`~saucer_edu.dashboards.app.Dashboard` wires them. Nothing here computes
or calls back: texts and choices come from :mod:`saucer_edu.state`, the markup from
:mod:`saucer_edu.dashboards.markup`."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import ipywidgets as W

from .. import state as st
from ..widgets.charts import ChartsView
from ..widgets.guard import name_for_messages
from ..widgets.view import SaucerView
from . import markup
from .parts import app_css, box, button, html, shared

__all__ = [
    "Choices",
    "ExportButtons",
    "Toggled",
    "best_button",
    "body",
    "centre",
    "charts_panel",
    "choices",
    "drag_box",
    "drawing_panel",
    "export_buttons",
    "fourier_tabs",
    "header",
    "left_column",
    "preset_buttons",
    "right_column",
    "title",
    "view",
]


@dataclass(frozen=True)
class Choices:
    """The app's choices that are not numbers (robot, gait, k, units, projector mode)."""

    robot_mode: W.ToggleButtons
    gait_mode: W.ToggleButtons
    k: W.Dropdown
    units: W.ToggleButtons
    projector: W.Checkbox


def choices(s: st.AppState) -> Choices:
    """The choice widgets, set to ``s`` and named in the guard's messages."""
    robot_mode = W.ToggleButtons(
        options=[("λ₁, λ₂", "lambdas"), ("ellipse (SI)", "ellipse"), ("masses", "physical")],
        value=s.robot,
        style=shared("toggles_style"),
    )
    robot_mode.add_class("saucer-robot")
    gait_mode = W.ToggleButtons(
        options=[("zigzag", "zigzag"), ("tumbling", "tumbling"), ("smooth start", "smooth")],
        value=s.gait,
        style=shared("toggles_style"),
    )
    gait_mode.add_class("saucer-gait")
    k = W.Dropdown(options=list(st.K_CHOICES), value=s.k, description="k", layout=W.Layout(width="150px"))
    k.add_class("saucer-k")
    units = W.ToggleButtons(
        options=[("dimensionless", "dimensionless"), ("SI", "SI")],
        value=s.units,
        style={"button_width": "auto"},
        tooltips=["lengths and times in the paper's units", "metres, seconds and kilograms"],
    )
    units.add_class("saucer-units")
    projector = W.Checkbox(value=s.projector, description="projector mode", indent=False)
    for w, text in (
        (robot_mode, "robot"),
        (gait_mode, "gait"),
        (k, "k"),
        (units, "units"),
        (projector, "projector mode"),
    ):
        name_for_messages(w, text)
    projector.add_class("saucer-projector-toggle")
    return Choices(robot_mode, gait_mode, k, units, projector)


def preset_buttons() -> list[W.Button]:
    """One button per preset of the paper, in lecture order (``saucer-preset-<name>``)."""
    return [
        button(
            f"saucer-preset-{name}",
            "auto",
            description=st.preset_label(name),
            tooltip=st.preset_tooltip(name),
        )
        for name in st.preset_names()
    ]


def view() -> SaucerView:
    """The animated view (with the shape-space panel)."""
    v = SaucerView(height=440)
    v.add_class("saucer-view-widget")
    return v


@dataclass(frozen=True)
class ExportButtons:
    """The export buttons (CSV, GIF, path PNG)."""

    csv: W.Button
    gif: W.Button
    png: W.Button


def export_buttons(png_periods: int) -> ExportButtons:
    """The export buttons; the PNG's tooltip says over how many periods it draws the path."""
    return ExportButtons(
        button("saucer-export-csv", "auto", description="CSV", icon="table", tooltip="trajectory as CSV"),
        button(
            "saucer-export-gif", "auto", description="GIF", icon="film", tooltip="animated GIF of one period"
        ),
        button(
            "saucer-export-png",
            "auto",
            description="path PNG",
            icon="image",
            tooltip=f"figure of the path over {png_periods} periods",
        ),
    )


def best_button() -> W.Button:
    """The button that sets the most efficient zigzag (``saucer-most-efficient``)."""
    b = button(
        "saucer-most-efficient",
        "auto",
        description="most efficient gait",
        icon="bolt",
        tooltip="set the Fourier coefficients to the zigzag that swims fastest for the "
        "same effort Σ(aₙ² + bₙ²) = 1 at this ψ and φ̂",
    )
    return name_for_messages(b, "most efficient gait")


@dataclass(frozen=True)
class Toggled:
    """A toggle button with the panel it opens in a box (the box holds the toggle, and the
    panel while the toggle is on)."""

    toggle: W.ToggleButton
    panel: W.Widget
    box: W.VBox

    def show(self, on: bool) -> None:
        """Put the panel in the box (``on``) or take it out."""
        self.box.children = [self.toggle, self.panel] if on else [self.toggle]


def charts_panel(open_: bool) -> Toggled:
    """The plots panel: charts drawn in the browser (``saucer-plots``) and its toggle
    (``saucer-plots-toggle``)."""
    charts = ChartsView(layout=W.Layout(width="100%"))
    charts.add_class("saucer-plots")
    toggle = name_for_messages(
        W.ToggleButton(
            value=open_,
            icon="line-chart",
            description="Plots: speed vs φ̂, energy split, σ(τ), energy budget",
            tooltip="show or hide the plots (drawn in the browser)",
            layout=W.Layout(width="auto", align_self="flex-start"),
        ),
        "plots",
    )
    toggle.add_class("saucer-plots-toggle")
    t = Toggled(toggle, charts, box(W.VBox, [toggle]))
    t.box.add_class("saucer-plots-box")
    t.show(open_)
    return t


def drawing_panel() -> Toggled:
    """The robot's labelled drawing (filled in when first opened) and its toggle."""
    toggle = name_for_messages(
        W.ToggleButton(
            value=False,
            icon="question-circle",
            description="What the picture shows",
            tooltip="the robot's drawing: frames, rail, ζ, φ, ψ, σ and the added masses",
            layout=shared("auto"),
        ),
        "drawing",
    )
    toggle.add_class("saucer-drawing-toggle")
    return Toggled(toggle, html(cls="saucer-drawing"), box(W.VBox, [toggle]))


def fourier_tabs(controls: Mapping[str, W.Widget]) -> W.Tab:
    """Tabs with the Fourier coefficients aₙ, bₙ; a tab's controls are built when it is first
    selected (``controls`` builds them on demand)."""
    pages = [box(W.VBox), box(W.VBox)]
    tab = name_for_messages(
        W.Tab(
            children=pages, titles=("aₙ  (cos nτ)", "bₙ  (sin nτ)"), selected_index=0, layout=shared("plain")
        ),
        "Fourier tabs",
    )
    tab.add_class("saucer-fourier")

    def fill(change=None) -> None:
        i = tab.selected_index
        if i in (0, 1) and not pages[i].children:
            pages[i].children = [controls[n] for n in st.params_in("fourier") if n[0] == "ab"[i]]

    tab.observe(fill, "selected_index")
    fill()
    return tab


def drag_box(controls: Mapping[str, W.Widget]) -> W.VBox:
    """Beyond the paper: the drag's controls (0 = the ideal fluid, the default)."""
    drag = box(
        W.VBox,
        [
            html("<b>Drag</b> <i>(beyond the paper)</i>"),
            html(
                "A linear drag on the hull, off at 0. The picture stays the ideal "
                "fluid; the readout and the plot <i>with drag</i> show the speed over "
                "each period from rest, the body angle held to the gait's.",
                cls="saucer-drag-note",
            ),
            *(controls[n] for n in st.params_in("drag")),
        ],
    )
    drag.add_class("saucer-drag")
    return drag


def left_column(
    c: Choices, robot_box: W.Box, gait_box: W.Box, common: Sequence[W.Widget], drag: W.Widget
) -> W.VBox:
    """Robot and gait: their choices, their parameters' controls, the drag."""
    left = box(
        W.VBox,
        [
            html("<b>Robot</b>"),
            c.robot_mode,
            robot_box,
            *common,
            html("<b>Gait</b>"),
            c.gait_mode,
            gait_box,
            drag,
        ],
        layout=W.Layout(width="350px"),
    )
    left.add_class("saucer-box")
    left.add_class("saucer-left")
    return left


def right_column(c: Choices, readouts: W.HTML, exports: ExportButtons, links: W.HTML) -> W.VBox:
    """Units, projector mode, the readouts (with the share link) and the exports."""
    right = box(
        W.VBox,
        [
            html("<b>Readouts</b>"),
            c.units,
            c.projector,
            readouts,
            box(W.HBox, [exports.csv, exports.gif, exports.png], layout=W.Layout(flex_flow="row wrap")),
            links,
        ],
        layout=W.Layout(width="330px"),
    )
    right.add_class("saucer-box")
    right.add_class("saucer-right")
    return right


def centre(v: SaucerView, message: W.HTML) -> W.VBox:
    """The view and the message line under it: at least 420 px for the view, but never wider
    than a phone's screen."""
    c = W.VBox([v, message], layout=W.Layout(flex="1 1 480px", min_width="min(420px, 100%)"))
    c.add_class("saucer-centre")
    return c


def title() -> W.HTML:
    """The app's style sheet and its title."""
    return html(app_css() + markup.title(), cls="saucer-title-box")


def header(presets: Sequence[W.Button], caption: W.HTML, drawing: W.Box) -> W.VBox:
    """The preset buttons, the preset's caption and the drawing's toggle."""
    presets_row = box(W.HBox, presets, layout=W.Layout(flex_flow="row wrap"))
    presets_row.add_class("saucer-presets")
    h = box(W.VBox, [presets_row, caption, drawing])
    h.add_class("saucer-header")
    return h


def body(left: W.Widget, middle: W.Widget, right: W.Widget) -> W.HBox:
    """The three columns, wrapping on narrow screens."""
    b = W.HBox([left, middle, right], layout=W.Layout(flex_flow="row wrap", align_items="flex-start"))
    b.add_class("saucer-body")
    return b
