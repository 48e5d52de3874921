"""The app: controls wired to :mod:`saucer_edu.state` and to the browser view.

No physics here: a callback reads the widget values into an
:class:`~saucer_edu.state.AppState` (which validates them), calls
:func:`saucer_edu.state.evaluate` once, and pushes the result to the view, the readouts
and the plots panel (arrays for charts drawn in the browser, sent only while the panel
is open; matplotlib only makes the exports).

Which parameters are shown where comes from the registry (:data:`saucer_edu.state.PARAMS`,
their ``groups``); what the browser may send is decided by one
:class:`~saucer_edu.widgets.guard.BrowserGuard` for every model of the app. Serving
concerns (tracebacks of callbacks, the page's query string under Voila) are wired by the
app notebook, not here.
"""

from __future__ import annotations

import asyncio
import dataclasses
import functools
import html
import math
import sys
from collections.abc import Callable

import ipywidgets as W
import numpy as np

from .. import state as st
from ..adapters.ipykernel import held_wakeups
from ..mission import MissionMode, split_query
from ..widgets.charts import pack_charts
from ..widgets.guard import BrowserGuard
from ..widgets.view import pack_shape
from . import exports as ex
from . import layout, markup
from .param_control import ParamControl
from .parts import box
from .parts import html as html_widget

__all__ = ["Dashboard"]


def _owning(method):
    """Run a public method inside the app's guard: widgets it builds are guarded too."""

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        with self.guard.owning():
            return method(self, *args, **kwargs)

    return wrapper


class Dashboard(W.VBox):
    """The whole saucer app: presets, robot and gait controls, animated view, readouts,
    plots, share link and export.

    Parameters
    ----------
    preset : str, optional
        Name of one of the paper's presets (:func:`saucer_edu.state.preset_names`).
    query : str, optional
        A URL query string (``gait=zigzag&lambda1=0.3&...``), applied after ``preset``.
    plots : bool
        Open the plots panel at start: speed vs φ̂, energy split, σ(τ), drawn in the browser
        as charts (:attr:`charts_view`; matplotlib's figures are :mod:`saucer_edu.plots`'s).
        Closed, it costs nothing: the charts are computed and sent only while it is open.
    **params
        Any :class:`~saucer_edu.state.AppState` field, e.g. ``phi_hat=1.2``.
    """

    def __init__(
        self, preset: str | None = None, query: str = "", plots: bool = False, **params: object
    ) -> None:
        self._state = st.AppState()
        self._summary: st.Summary | None = None
        self._show_charts = plots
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
        self.param_controls = _LazyControls(self)
        for name in (
            *st.params_in(f"robot:{s.robot}"),
            *st.params_in("common"),
            *st.params_in(f"gait:{s.gait}"),
            *st.params_in("drag"),
        ):
            self.param_controls[name]  # noqa: B018 - create what is on screen at start
        c = layout.choices(s)
        self.robot_mode, self.gait_mode, self.k = c.robot_mode, c.gait_mode, c.k
        self.units, self.projector = c.units, c.projector
        self.preset_buttons = layout.preset_buttons()
        self.caption = html_widget(cls="saucer-caption")
        self.view = layout.view()
        #: the readouts table, the robot's note and the share link: one widget, so that a
        #: change sends them in one message (the compact strip for phones is drawn by the
        #: view, from the same message as the picture)
        self.readouts = html_widget(cls="saucer-readouts")
        self.message = html_widget(cls="saucer-message")
        self.exports = html_widget(cls="saucer-exports")
        buttons = layout.export_buttons(ex.PNG_PERIODS)
        self.csv_button, self.gif_button, self.png_button = buttons.csv, buttons.gif, buttons.png
        self.best_button = layout.best_button()
        charts = layout.charts_panel(self._show_charts)
        self._charts = charts
        self.charts_view, self.charts_toggle, self.charts_box = charts.panel, charts.toggle, charts.box
        drawing = layout.drawing_panel()
        self._drawing = drawing
        self.drawing_toggle, self.drawing, self.drawing_box = drawing.toggle, drawing.panel, drawing.box
        self.robot_box = box(W.VBox)
        self.gait_box = box(W.VBox)
        self._fourier_title = html_widget("Fourier coefficients of ζ_τ = Σ aₙ cos nτ + bₙ sin nτ")
        self._fourier_box: W.Tab | None = None
        left = layout.left_column(
            c,
            self.robot_box,
            self.gait_box,
            [self.param_controls[n] for n in st.params_in("common")],
            layout.drag_box(self.param_controls),
        )
        right = layout.right_column(c, self.readouts, buttons, self.exports)
        #: mission mode (saucer_edu.mission): its toggle under the app, its screens once opened
        self.mission = MissionMode(current_state=lambda: self._state)
        super().__init__(
            [
                layout.title(),
                layout.header(self.preset_buttons, self.caption, self.drawing_box),
                layout.body(left, layout.centre(self.view, self.message), right),
                self.mission,
                self.charts_box,
            ]
        )
        self.add_class("saucer-app")
        self._wire(buttons)
        self._relayout()

    def _wire(self, buttons: layout.ExportButtons) -> None:
        """The callbacks: every control of the app to what it changes."""
        for w in (self.robot_mode, self.gait_mode, self.k, self.units):
            w.observe(lambda c: self._changed(), "value")
        self.robot_mode.observe(lambda c: self._relayout(), "value")
        self.gait_mode.observe(lambda c: self._relayout(), "value")
        self.projector.observe(self._projector, "value")
        for name, b in zip(st.preset_names(), self.preset_buttons, strict=True):
            b.on_click(lambda _b, n=name: self.apply_preset(n))
        for b, kind in ((buttons.csv, "csv"), (buttons.gif, "gif"), (buttons.png, "png")):
            b.on_click(lambda _b, k=kind: self._click_export(k))
        self.best_button.on_click(lambda _b: self.apply_most_efficient())
        self.charts_toggle.observe(self._toggle_charts, "value")
        self.drawing_toggle.observe(self._toggle_drawing, "value")

    @property
    def fourier_box(self) -> W.Tab:
        """Tabs with the Fourier coefficients a_n, b_n (built when first shown; the
        controls of a tab when it is first selected)."""
        if self._fourier_box is None:
            with self.guard.owning():
                self._fourier_box = layout.fourier_tabs(self.param_controls)
        return self._fourier_box

    def _relayout(self) -> None:
        self.robot_box.children = [
            self.param_controls[n] for n in st.params_in(f"robot:{self.robot_mode.value}")
        ]
        g = self.gait_mode.value
        kids: list[W.Widget] = [self.param_controls[n] for n in st.params_in(f"gait:{g}")]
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
        vals: dict[str, object] = {n: c.value for n, c in self.param_controls.items()}  # built ones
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
            for name, c in self.param_controls.items():
                c.set(getattr(s, name))
            self.robot_mode.value = s.robot
            self.gait_mode.value = s.gait
            self.k.value = s.k
            self.units.value = s.units
            self.projector.value = s.projector
        finally:
            self._mute = False
        self._relayout()
        self.caption.value = markup.caption(st.preset_caption(s.preset))

    @_owning
    def apply_preset(self, name: str) -> None:
        """Load one of the paper's presets (one click in the app)."""
        self._apply(lambda: st.preset_state(name))

    @_owning
    def apply_query(self, query: str) -> None:
        """Apply a URL query string (``preset=...`` and/or parameters); bad links show a
        message and leave the app as it is. A ``mission=`` parameter opens mission mode
        (:meth:`~saucer_edu.mission.MissionMode.apply_link`)."""
        query, mission = split_query(query)
        if mission is not None:
            self.mission.apply_link(mission)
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
        # everything is computed first, then sent: the view with the shape-space panel (one
        # message), the charts (their widget's one message), then the texts
        charts = self._charts_data(summary) if self._show_charts else None
        # one hand-over to the kernel's sending thread for all of them: the charts' message
        # leaves with the view's, and the browser paints both in one frame
        with held_wakeups():
            self._push_view(summary, rows)
            if charts is not None:
                self.charts_view.set_packed(*charts, projector=summary.state.projector)
            self._push_readouts(summary, rows)

    def show_error(self, text: str) -> None:
        """Show one plain sentence in the app's message area (e.g. from
        :func:`saucer_edu.serving.kernel.report_callback_errors`, wired by the app notebook)."""
        self._error(text)

    def _error(self, text: str) -> None:
        self.message.value = markup.error(text)
        self.view.message = ""  # the banner under the view carries the message

    def _push_view(self, s: st.Summary, rows: list[tuple[str, str, str, str]]) -> None:
        """The view's message: trajectory, scene, phone strip, spoken readouts and the
        shape-space panel."""
        tr = s.trajectory
        axes = list(s.drawn_semi_axes)
        flow_hull, body_velocity = s.flow_layer  # fluid layer (issue 21)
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
            rail_angle=s.rail_angle,
            mean_velocity=[float(x) for x in s.mean_velocity],
            inertial_radius=s.inertial_radius,
            trail_time=2 * Ttot,
            actuator_radius=min(axes) / 5,
            units=s.length_unit,
            message="",
            announce=markup.spoken(rows),
            strip=[
                [label, f"{text}{markup.after(unit)}"]
                for key, label, text, unit in rows
                if key in _STRIP_KEYS
            ],
            **self._shape_traits(s),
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
        self.readouts.value = markup.readouts(rows, s.note, self._state.to_query())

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
            self.drawing.value = markup.drawing()
        self._drawing.show(bool(change["new"]))

    # ------------------------------------------------------------------ charts (the plots panel)
    def _toggle_charts(self, change) -> None:
        self._show_charts = bool(change["new"])
        if self._show_charts:
            self.render_charts()  # at once: the student asked for them
        self._charts.show(self._show_charts)

    def _charts_data(self, s: st.Summary) -> tuple[bytes, list[dict]] | None:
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
    def render_charts(self) -> None:
        """Send speed vs φ̂ (or the path), the energy split, σ(τ) and the energy budget of
        the current state to the browser-drawn plots panel (:func:`saucer_edu.state.charts`)."""
        s = self._summary
        if s is None or not self._show_charts:
            return
        charts = self._charts_data(s)
        if charts is not None:
            self.charts_view.set_packed(*charts, projector=s.state.projector)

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


#: readouts shown in the compact strip over the view on phones and tablets
_STRIP_KEYS = ("mean-speed", "mean-direction", "energy-ratio")


def _keep_preset(new: st.AppState, old: st.AppState) -> st.AppState:
    """Keep the preset caption only while the parameters still equal the preset."""
    keep = old.preset if old.preset and new == st.preset_state(old.preset) else ""
    return dataclasses.replace(new, preset=keep)
