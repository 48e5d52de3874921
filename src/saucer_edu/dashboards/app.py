"""The app: controls wired to :mod:`saucer_edu.state` and to the browser view.

No physics here: a callback reads the widget values into an
:class:`~saucer_edu.state.AppState` (which validates them), calls
:func:`saucer_edu.state.evaluate` once, and pushes the result to the view, the readouts
and the plots panel (arrays for charts drawn in the browser, sent only while the panel
is open; matplotlib only makes the exports).

Which parameters are shown where comes from the registry (:data:`saucer_edu.state.PARAMS`,
their ``groups``); what the browser may send is decided by one
:class:`~saucer_edu.dashboards.guard.BrowserGuard` for every model of the app. Serving
concerns (tracebacks of callbacks, the page's query string under Voila) are wired by the
app notebook, not here.
"""

from __future__ import annotations

import asyncio
import base64
import dataclasses
import functools
import html
import math
import sys
from collections.abc import Callable
from pathlib import Path

import ipywidgets as W
import numpy as np

from .. import state as st
from ..charts import ChartsView, pack_charts
from ..view import SaucerView, pack_shape
from . import exports as ex
from .guard import BrowserGuard
from .widgets import ParamControl, app_css, box, button, name_for_messages, shared
from .widgets import html as html_widget

__all__ = ["Dashboard"]


def _owning(method):
    """Run a public method inside the app's guard: widgets it builds are guarded too."""

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        with self.guard.owning():
            return method(self, *args, **kwargs)

    return wrapper


def _label_html(label: str) -> str:
    """A readout label that may wrap between its words but never inside its formula: from the
    first word that is not plain letters on, the label is one unbreakable ``saucer-formula``
    (``energy ratio`` | ``⟨|Ṽ*|²⟩/|V̄*|²``; ``Λ = λ₂ − λ₁`` whole)."""
    words = label.split(" ")
    plain = lambda w: w.isascii() and w.replace("-", "").isalpha()  # noqa: E731 ("kinetic-energy")
    i = next((k for k, w in enumerate(words) if not plain(w)), len(words))
    head = html.escape(" ".join(words[:i]))
    if i == len(words):
        return head
    formula = html.escape("\u00a0".join(words[i:]))
    return f"{head} <span class='saucer-formula'>{formula}</span>".lstrip()


class Dashboard(W.VBox):
    """The whole saucer app: presets, robot and gait controls, animated view, readouts,
    plots, share link and export.

    Parameters
    ----------
    preset : str, optional
        Name of one of :func:`saucer_edu.core.examples.presets`.
    query : str, optional
        A URL query string (``gait=zigzag&lambda1=0.3&...``), applied after ``preset``.
    plots : bool
        Open the plots panel (speed vs φ̂, energy split, σ(τ)) at start. Closed, it costs
        nothing: matplotlib is imported and the figure drawn only once a student opens it.
    **params
        Any :class:`~saucer_edu.state.AppState` field, e.g. ``phi_hat=1.2``.
    """

    def __init__(
        self, preset: str | None = None, query: str = "", plots: bool = False, **params: object
    ) -> None:
        self._state = st.AppState()
        self._summary: st.Summary | None = None
        self._show_plots = plots
        self._mute = False
        #: the one allow-list of what the browser may change, for every model of the app
        self.guard = BrowserGuard(self._error)
        self.exporter = ex.Exporter(self._deliver_export, self._error)
        with self.guard.owning():
            self._build_widgets()
            self.guard.add_root(self)
            self._start(preset, query, params)

    def _start(self, preset: str | None, query: str, params: dict) -> None:
        startup_error = ""
        try:
            s = st.preset_state(preset) if preset else st.AppState()
            if params:
                s = s.replace(**params)
            self._state = s
        except ValueError as e:
            startup_error = str(e)
        self._load_state(self._state)
        self.update()
        if startup_error:
            self._error(startup_error)
        self.apply_query(query)

    # ------------------------------------------------------------------ widgets
    def _build_widgets(self) -> None:
        s = self._state
        self.controls = _LazyControls(self)
        for name in (
            *st.params_in(f"robot:{s.robot}"),
            *st.params_in("common"),
            *st.params_in(f"gait:{s.gait}"),
            *st.params_in("drag"),
        ):
            self.controls[name]  # noqa: B018 - create what is on screen at start
        self.robot_mode = W.ToggleButtons(
            options=[("λ₁, λ₂", "lambdas"), ("ellipse (SI)", "ellipse"), ("masses", "physical")],
            value=s.robot,
            style=shared("toggles_style"),
        )
        self.robot_mode.add_class("saucer-robot")
        self.gait_mode = W.ToggleButtons(
            options=[("zigzag", "zigzag"), ("tumbling", "tumbling"), ("smooth start", "smooth")],
            value=s.gait,
            style=shared("toggles_style"),
        )
        self.gait_mode.add_class("saucer-gait")
        self.k = W.Dropdown(
            options=list(st.K_CHOICES), value=s.k, description="k", layout=W.Layout(width="150px")
        )
        self.k.add_class("saucer-k")
        self.units = W.ToggleButtons(
            options=[("dimensionless", "dimensionless"), ("SI", "SI")],
            value=s.units,
            style={"button_width": "auto"},
            tooltips=["lengths and times in the paper's units", "metres, seconds and kilograms"],
        )
        self.units.add_class("saucer-units")
        self.projector = W.Checkbox(value=s.projector, description="projector mode", indent=False)
        for w, text in (
            (self.robot_mode, "robot"),
            (self.gait_mode, "gait"),
            (self.k, "k"),
            (self.units, "units"),
            (self.projector, "projector mode"),
        ):
            name_for_messages(w, text)
        self.projector.add_class("saucer-projector-toggle")
        for w in (self.robot_mode, self.gait_mode, self.k, self.units):
            w.observe(lambda c: self._changed(), "value")
        self.robot_mode.observe(lambda c: self._relayout(), "value")
        self.gait_mode.observe(lambda c: self._relayout(), "value")
        self.projector.observe(self._projector, "value")

        presets = st.preset_names()
        self.preset_buttons = []
        for name in presets:
            b = button(
                f"saucer-preset-{name}",
                "auto",
                description=st.preset_label(name),
                tooltip=st.preset_tooltip(name),
            )
            b.on_click(lambda _b, n=name: self.apply_preset(n))
            self.preset_buttons.append(b)
        self.caption = html_widget(cls="saucer-caption")

        self.view = SaucerView(height=440)
        self.view.add_class("saucer-view-widget")
        #: the readouts table, the robot's note and the share link: one widget, so that a
        #: change sends them in one message (the compact strip for phones is drawn by the
        #: view, from the same message as the picture)
        self.readouts = html_widget(cls="saucer-readouts")
        self.message = html_widget(cls="saucer-message")
        self.exports = html_widget(cls="saucer-exports")
        self.csv_button = button(
            "saucer-export-csv", "auto", description="CSV", icon="table", tooltip="trajectory as CSV"
        )
        self.gif_button = button(
            "saucer-export-gif", "auto", description="GIF", icon="film", tooltip="animated GIF of one period"
        )
        self.png_button = button(
            "saucer-export-png",
            "auto",
            description="path PNG",
            icon="image",
            tooltip=f"figure of the path over {ex.PNG_PERIODS} periods",
        )
        for b, kind in ((self.csv_button, "csv"), (self.gif_button, "gif"), (self.png_button, "png")):
            b.on_click(lambda _b, k=kind: self._click_export(k))
        self.best_button = button(
            "saucer-most-efficient",
            "auto",
            description="most efficient gait",
            icon="bolt",
            tooltip="set the Fourier coefficients to the zigzag that swims fastest for the "
            "same effort Σ(aₙ² + bₙ²) = 1 at this ψ and φ̂",
        )
        name_for_messages(self.best_button, "most efficient gait")
        self.best_button.on_click(lambda _b: self.apply_most_efficient())
        # the charts travel in the view's message (one message for every picture of a change)
        self.charts_view = ChartsView(source=self.view, layout=W.Layout(width="100%"))
        self.charts_view.add_class("saucer-plots")
        self.plots_toggle = name_for_messages(
            W.ToggleButton(
                value=self._show_plots,
                icon="line-chart",
                description="Plots: speed vs φ̂, energy split, σ(τ), energy budget",
                tooltip="show or hide the plots (drawn in the browser)",
                layout=W.Layout(width="auto", align_self="flex-start"),
            ),
            "plots",
        )
        self.plots_toggle.add_class("saucer-plots-toggle")
        self.plots_toggle.observe(self._toggle_plots, "value")
        self.plots_box = box(W.VBox, [self.plots_toggle])

        self.robot_box = box(W.VBox)
        self.gait_box = box(W.VBox)
        self._fourier_title = html_widget("Fourier coefficients of ζ_τ = Σ aₙ cos nτ + bₙ sin nτ")
        self._fourier_box: W.Tab | None = None
        left = box(
            W.VBox,
            [
                html_widget("<b>Robot</b>"),
                self.robot_mode,
                self.robot_box,
                *(self.controls[n] for n in st.params_in("common")),
                html_widget("<b>Gait</b>"),
                self.gait_mode,
                self.gait_box,
                self._drag_box(),
            ],
            layout=W.Layout(width="350px"),
        )
        left.add_class("saucer-box")
        right = box(
            W.VBox,
            [
                html_widget("<b>Readouts</b>"),
                self.units,
                self.projector,
                self.readouts,
                box(
                    W.HBox,
                    [self.csv_button, self.gif_button, self.png_button],
                    layout=W.Layout(flex_flow="row wrap"),
                ),
                self.exports,
            ],
            layout=W.Layout(width="330px"),
        )
        right.add_class("saucer-box")
        right.add_class("saucer-right")
        left.add_class("saucer-left")
        # at least 420 px for the view, but never wider than a phone's screen
        centre = W.VBox(
            [self.view, self.message],
            layout=W.Layout(flex="1 1 480px", min_width="min(420px, 100%)"),
        )
        centre.add_class("saucer-centre")
        title = html_widget(
            app_css() + '<h1 class="saucer-title">Flying/swimming saucer — '
            "locomotion with zero momentum</h1>",
            cls="saucer-title-box",
        )
        presets_row = box(W.HBox, self.preset_buttons, layout=W.Layout(flex_flow="row wrap"))
        self.drawing_toggle = name_for_messages(
            W.ToggleButton(
                value=False,
                icon="question-circle",
                description="What the picture shows",
                tooltip="the robot's drawing: frames, rail, ζ, φ, ψ, σ and the added masses",
                layout=shared("auto"),
            ),
            "drawing",
        )
        self.drawing_toggle.add_class("saucer-drawing-toggle")
        self.drawing = html_widget(cls="saucer-drawing")
        self.drawing_toggle.observe(self._toggle_drawing, "value")
        presets_row.add_class("saucer-presets")
        self.drawing_box = box(W.VBox, [self.drawing_toggle])
        header = box(W.VBox, [presets_row, self.caption, self.drawing_box])
        header.add_class("saucer-header")
        body = W.HBox([left, centre, right], layout=W.Layout(flex_flow="row wrap", align_items="flex-start"))
        body.add_class("saucer-body")
        self.plots_box.add_class("saucer-plots-box")
        if self._show_plots:
            self.plots_box.children = [self.plots_toggle, self.charts_view]
        super().__init__([title, header, body, self.plots_box])
        self.add_class("saucer-app")
        self._relayout()

    @property
    def fourier_box(self) -> W.Tab:
        """Tabs with the Fourier coefficients a_n, b_n (built when first shown; the
        controls of a tab when it is first selected)."""
        if self._fourier_box is None:
            with self.guard.owning():
                self._fourier_box = self._build_fourier_tabs()
        return self._fourier_box

    def _build_fourier_tabs(self) -> W.Tab:
        pages = [box(W.VBox), box(W.VBox)]
        tab = name_for_messages(
            W.Tab(
                children=pages,
                titles=("aₙ  (cos nτ)", "bₙ  (sin nτ)"),
                selected_index=0,
                layout=shared("plain"),
            ),
            "Fourier tabs",
        )
        tab.add_class("saucer-fourier")

        def fill(change=None) -> None:
            i = tab.selected_index
            if i in (0, 1) and not pages[i].children:
                pages[i].children = [self.controls[n] for n in st.params_in("fourier") if n[0] == "ab"[i]]

        tab.observe(fill, "selected_index")
        fill()
        return tab

    def _drag_box(self) -> W.VBox:
        """Beyond the paper: the drag's controls (0 = the ideal fluid, the default)."""
        drag = box(W.VBox, [
            html_widget("<b>Drag</b> <i>(beyond the paper)</i>"),
            html_widget("A linear drag on the hull, off at 0. The picture stays the ideal "
                        "fluid; the readout and the plot <i>with drag</i> show the speed over "
                        "each period from rest, the body angle held to the gait's.",
                        cls="saucer-drag-note"),
            *(self.controls[n] for n in st.params_in("drag")),
        ])
        drag.add_class("saucer-drag")
        return drag

    def _relayout(self) -> None:
        self.robot_box.children = [self.controls[n] for n in st.params_in(f"robot:{self.robot_mode.value}")]
        g = self.gait_mode.value
        kids: list[W.Widget] = [self.controls[n] for n in st.params_in(f"gait:{g}")]
        if g == "zigzag" and st.params_in("fourier"):
            kids += [self._fourier_title, self.fourier_box, self.best_button]
        elif g == "smooth":
            kids.append(self.k)
        self.gait_box.children = kids

    # ------------------------------------------------------------------ state
    @property
    def state(self) -> st.AppState:
        """The current (last good) state."""
        return self._state

    @property
    def summary(self) -> st.Summary | None:
        """What is on screen: the last successful :func:`~saucer_edu.state.evaluate`."""
        return self._summary

    def read_widgets(self) -> st.AppState:
        """Collect the widget values into a validated state (``ValueError`` if bad)."""
        vals: dict[str, object] = {n: c.value for n, c in self.controls.items()}  # built ones
        vals.update(
            gait=self.gait_mode.value,
            robot=self.robot_mode.value,
            k=self.k.value,
            units=self.units.value,
            projector=self.projector.value,
        )
        return self._state.replace(**vals)

    def _load_state(self, s: st.AppState) -> None:
        self._mute = True
        try:
            for name, c in self.controls.items():
                c.set(getattr(s, name))
            self.robot_mode.value = s.robot
            self.gait_mode.value = s.gait
            self.k.value = s.k
            self.units.value = s.units
            self.projector.value = s.projector
        finally:
            self._mute = False
        self._relayout()
        from ..core import examples

        p = examples.presets().get(s.preset)
        self.caption.value = f"<b>{html.escape(p.title)}.</b> {html.escape(p.description)}" if p else ""

    @_owning
    def apply_preset(self, name: str) -> None:
        """Load one of the paper's presets (one click in the app)."""
        self._apply(lambda: st.preset_state(name))

    @_owning
    def apply_query(self, query: str) -> None:
        """Apply a URL query string (``preset=...`` and/or parameters); bad links show a
        message and leave the app as it is."""
        if query:
            self._apply(lambda: st.AppState.from_query(query, base=self._state), "Link not applied: ")

    @_owning
    def set(self, **params: object) -> None:
        """Change parameters from code, e.g. ``dash.set(phi_hat=1.2)`` (validated)."""
        self._apply(lambda: self._state.replace(**params))

    @_owning
    def apply_most_efficient(self) -> None:
        """Set the Fourier coefficients to the most efficient zigzag for the current ψ, φ̂
        (:func:`saucer_edu.state.most_efficient_state`); the link then carries them."""
        self._apply(lambda: st.most_efficient_state(self._state), "Most efficient gait: ")

    def _apply(self, make: Callable[[], st.AppState], prefix: str = "") -> None:
        """Switch to the state ``make()`` builds, or show why it cannot be built."""
        try:
            s = make()
        except ValueError as e:
            self._error(f"{prefix}{e}")
            return
        self._state = s
        self._load_state(s)
        self.update()

    # ------------------------------------------------------------------ updates
    def _changed(self) -> None:
        if self._mute:
            return
        # Synchronous: a burst of slider steps does not queue up here, because the browser's
        # widget manager sends at most one update while the kernel is busy and merges the
        # rest into it.
        self._flush()

    def _flush(self) -> None:
        try:
            s = self.read_widgets()
        except ValueError as e:
            self._error(str(e))
            return
        self._state = _keep_preset(s, self._state)
        self.update()

    @_owning
    def update(self) -> None:
        """Recompute from the current state and push to the view, readouts and plots."""
        try:
            summary = st.evaluate(self._state)
        except ValueError as e:
            self._error(str(e))
            return
        except Exception as e:  # noqa: BLE001 - the app must keep working
            self._error(f"Could not compute this state ({type(e).__name__}). Try other values.")
            return
        self._summary = summary
        self.message.value = ""
        rows = st.readouts(summary)  # the texts: formatted in state, once
        # everything is computed first, then sent: the pictures (view, shape space, charts)
        # in one message, so the browser paints them in the same frame, then the texts
        plots = self._plots_data(summary) if self._show_plots else None
        if plots is not None:
            self.charts_view.projector = summary.state.projector
        self._push_view(summary, rows, plots)
        self._push_readouts(summary, rows)

    def show_error(self, text: str) -> None:
        """Show one plain sentence in the app's message area (e.g. from
        :func:`saucer_edu.serving.kernel.report_callback_errors`, wired by the app notebook)."""
        self._error(text)

    def _error(self, text: str) -> None:
        self.message.value = f"⚠ {html.escape(text)}"
        self.view.message = ""  # the banner under the view carries the message

    def _push_view(self, s: st.Summary, rows: list[tuple[str, str, str, str]],
                   plots: tuple[bytes, list[dict]] | None = None) -> None:
        """The view's message: trajectory, scene, phone strip, spoken readouts, the
        shape-space panel and, when ``plots`` are given, the charts (``ChartsView.source``)."""
        tr = s.trajectory
        axes = list(s.robot.semi_axes) if s.robot.semi_axes else ex._axes_guess(s)
        # fluid layer (issue 21): the flow round the hull whose added masses the robot's are,
        # computed in the browser from the body's velocity in body axes
        try:
            hull = st.core.flow.hull_of(s.robot)
            flow_hull = {"semi_axes": list(hull.semi_axes), "text": f"The flow is round {hull.source}."}
            body_velocity = st.core.flow.body_velocity(tr)
        except ValueError as e:
            why = str(e).removesuffix("; no flow is drawn")
            flow_hull, body_velocity = {"text": f"No flow is drawn: {why}."}, None
        rail = None if isinstance(s.gait, st.core.Tumbling) else float(s.gait.psi)
        Ttot = tr.duration
        self.view.set_trajectory(
            tr.t,
            tr.X,
            tr.Y,
            tr.phi,
            tr.xi,
            tr.eta,
            tr.spin,
            tr.X0,
            tr.Y0,
            tr.U_star,
            tr.V_star,
            period=2 * math.pi / s.state.omega,
            body_velocity=body_velocity,
            flow_hull=flow_hull,
            semi_axes=axes,
            rail_angle=rail,
            mean_velocity=[float(x) for x in s.mean_velocity],
            inertial_radius=s.inertial_radius,
            trail_time=2 * Ttot,
            actuator_radius=min(axes) / 5,
            units=s.length_unit,
            message="",
            announce=_spoken(rows),
            strip=[[label, f"{text}{_after(unit)}"] for key, label, text, unit in rows
                   if key in _STRIP_KEYS],
            **self._shape_traits(s),
            **({} if plots is None else {"chart_data": plots[0], "chart_spec": plots[1]}),
        )

    @staticmethod
    def _shape_traits(s: st.Summary) -> dict:
        p = st.shape_panel(s)
        if p.loop is None or p.region is None:
            frames, info = pack_shape(
                [],
                [],
                [],
                [],
                np.zeros((0, 0)),
                [],
                p.displacement,
                p.displacement_text,
                p.length_unit,
                p.message,
            )
        else:
            r = p.region
            frames, info = pack_shape(
                p.loop.phi,
                p.loop.zeta,
                r.phi,
                r.zeta,
                r.winding,
                r.field,
                p.displacement,
                p.displacement_text,
                p.length_unit,
            )
        return {"shape_frames": frames, "shape_info": info}

    def _push_readouts(self, s: st.Summary, rows: list[tuple[str, str, str, str]]) -> None:
        """The readouts table, the robot's note and the share link, in one message."""
        cells = [
            f"<tr><td>{_label_html(label)}</td><td class='v'><span "
            f'class="saucer-{html.escape(key)}">{html.escape(text)}</span>'
            f"{html.escape(_after(unit))}</td></tr>"
            for key, label, text, unit in rows
        ]
        note = f'<p class="saucer-note">{html.escape(s.note)}</p>' if s.note else ""
        self.readouts.value = (
            f"<table>{''.join(cells)}</table>{note}"
            f'<p class="saucer-share-title"><b>Share and export</b></p>'
            f'<div class="saucer-share">{self._share_html()}</div>'
        )

    def _share_html(self) -> str:
        q = html.escape(self._state.to_query(), quote=True)
        return (
            f'<a class="saucer-share-link" href="?{q}" target="_blank" '
            f'rel="noopener">Link to this state</a><br>'
            f'<code class="saucer-share-query" style="font-size:0.8em;word-break:break-all">'
            f"?{q}</code>"
        )

    def _projector(self, change) -> None:
        if change["new"]:
            self.add_class("saucer-projector")
        else:
            self.remove_class("saucer-projector")
        self.view.projector = bool(change["new"])
        self._changed()

    # ------------------------------------------------------------------ drawing
    def _toggle_drawing(self, change) -> None:
        if change["new"]:
            self.drawing.value = _drawing_html()
            self.drawing_box.children = [self.drawing_toggle, self.drawing]
        else:
            self.drawing_box.children = [self.drawing_toggle]

    # ------------------------------------------------------------------ plots
    def _toggle_plots(self, change) -> None:
        self._show_plots = bool(change["new"])
        if self._show_plots:
            self.render_plots()  # at once: the student asked for them
            self.plots_box.children = [self.plots_toggle, self.charts_view]
        else:
            self.plots_box.children = [self.plots_toggle]

    def _plots_data(self, s: st.Summary) -> tuple[bytes, list[dict]] | None:
        """The charts of ``s`` packed for the browser, or ``None`` (with a message) when they
        cannot be drawn: the view and the readouts still update."""
        try:
            return pack_charts(st.charts(s))
        except ValueError as e:
            self._error(f"The plots cannot be drawn for this state: {str(e).rstrip('.')}.")
        except Exception as e:  # noqa: BLE001 - the app must keep working
            self._error(f"The plots cannot be drawn for this state ({type(e).__name__}).")
        return None

    @_owning
    def render_plots(self) -> None:
        """Send speed vs φ̂ (or the path), the energy split, σ(τ) and the energy budget of
        the current state to the browser-drawn plots panel (:func:`saucer_edu.state.charts`)."""
        s = self._summary
        if s is None or not self._show_plots:
            return
        plots = self._plots_data(s)
        if plots is not None:
            self.charts_view.projector = s.state.projector
            self.charts_view.set_packed(*plots)  # in the view's message (its source)

    # ------------------------------------------------------------------ export
    @_owning
    def export(self, kind: str) -> str:
        """Make a download link for the trajectory ("csv"), one period ("gif") or a PNG,
        now (notebook code); "" when there is nothing to export or the click is dropped
        (see :class:`~saucer_edu.dashboards.exports.Exporter`)."""
        s = self._summary
        if s is None:
            return ""
        try:
            data = self.exporter.run(s, kind)
        except ValueError as e:
            self._error(str(e))
            return ""
        except Exception as e:  # noqa: BLE001 - the app must keep working
            self._error(f"Export failed ({type(e).__name__}).")
            return ""
        if data is None:
            return ""
        self.exports.value = ex.download_link(kind, data)
        return ex.KINDS[kind][1]

    def _click_export(self, kind: str) -> None:
        """A click on an export button: the file is made in a worker thread, the kernel
        keeps answering and later clicks are dropped while it runs."""
        s = self._summary
        if s is not None and self.exporter.start(s, kind, _kernel_loop()):
            self.exports.value = f"making {html.escape(ex.KINDS[kind][1])} …"

    def _deliver_export(self, kind: str, data: bytes, error: str) -> None:
        if error:
            self.exports.value = ""
            self._error(error)
        else:
            self.exports.value = ex.download_link(kind, data)


def _kernel_loop() -> asyncio.AbstractEventLoop | None:
    """The running event loop when inside a Jupyter kernel, else None (scripts and tests
    update synchronously, even if some other library runs a loop in this thread)."""
    # a kernel has imported ipykernel already; importing it here would change how later
    # widgets of a plain process open their comms (ipykernel's comm manager, no kernel)
    kernelapp = sys.modules.get("ipykernel.kernelapp")
    if kernelapp is None or not kernelapp.IPKernelApp.initialized():
        return None
    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None


class _LazyControls(dict):
    """``{name: ParamControl}``, building a control the first time it is needed."""

    def __init__(self, dash: Dashboard) -> None:
        super().__init__()
        self._dash = dash

    def __missing__(self, name: str) -> ParamControl:
        if name not in st.PARAMS:
            raise KeyError(name)
        d = self._dash
        with d.guard.owning():  # built on demand (a relayout, a tab): guarded like the rest
            c = ParamControl(name, getattr(d.state, name), d._changed, d._error)
        self[name] = c
        return c


_DRAWING = Path(__file__).resolve().parents[1] / "static" / "robot.svg"
_DRAWING_WORDS = (
    "Drawing of the robot. The lab axes x, y are fixed; the body axes ξ, η turn with the "
    "elliptic body, at angle φ to the lab axes. The rail is a straight line through the "
    "body's centre at angle ψ to the ξ axis; the actuator disc sits on it at distance ζ from "
    "the centre and spins at σ relative to the body. The fluid adds masses μ₁ along ξ and μ₂ "
    "along η, and moment of inertia Jᶠ."
)


def _drawing_html() -> str:
    """The robot's drawing (``static/robot.svg``) with its description in words."""
    words = html.escape(_DRAWING_WORDS)
    if not _DRAWING.is_file():
        return f"<p>{words}</p><p><i>(The drawing itself is not installed.)</i></p>"
    data = base64.b64encode(_DRAWING.read_bytes()).decode("ascii")
    return (
        f'<figure style="margin:0"><img src="data:image/svg+xml;base64,{data}" alt="{words}" '
        f'style="max-width:100%;height:auto;max-height:60vh"><figcaption>{words}</figcaption>'
        "</figure>"
    )


#: readouts shown in the compact strip over the view on phones and tablets
_STRIP_KEYS = ("mean-speed", "mean-direction", "energy-ratio")


def _after(unit: str) -> str:
    """What follows a readout's number: ``°`` directly, other units after a space."""
    return unit if unit in ("°",) else f" {unit}" if unit else ""


def _spoken(rows: list[tuple[str, str, str, str]]) -> str:
    """The readouts as one sentence for the view's live region (minus signs spoken)."""
    return "; ".join(f"{label} {text}{_after(unit)}" for _k, label, text, unit in rows).replace(
        "-", "\u2212") + "."


def _keep_preset(new: st.AppState, old: st.AppState) -> st.AppState:
    """Keep the preset caption only while the parameters still equal the preset."""
    keep = old.preset if old.preset and new == st.preset_state(old.preset) else ""
    return dataclasses.replace(new, preset=keep)
