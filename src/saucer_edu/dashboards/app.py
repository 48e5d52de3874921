"""Widget dashboards: controls wired to :mod:`saucer_edu.core` and to the browser view.

No physics here: a callback reads the widget values into an
:class:`~saucer_edu.state.AppState` (which validates them), calls
:func:`saucer_edu.state.evaluate` once, and pushes the result to the view, the readouts
and the plots (drawn with matplotlib only while the plots panel is open, so a served
session that never opens it never imports matplotlib).
"""

from __future__ import annotations

import asyncio
import base64
import dataclasses
import html
import io
import math
import os
import time
from collections.abc import Callable

import ipywidgets as W
import numpy as np
import traitlets

from . import state as st
from .serving.kernel import page_query_string, report_callback_errors
from .view import SaucerView

__all__ = ["Dashboard", "query_string"]

#: Parameters shown per robot mode and per gait.
ROBOT_PARAMS = {
    "lambdas": ("lambda1", "lambda2"),
    "ellipse": ("mass_ratio", "aspect", "alpha"),
    "physical": ("M", "m", "mu1", "mu2", "J_body", "J_fluid", "j"),
}
GAIT_PARAMS = {
    "zigzag": ("psi", "phi_hat"),
    "tumbling": ("xi0", "eta0"),
    "smooth": ("psi", "phi_hat", "zeta_hat"),
}
FOURIER = tuple(f"{c}{n}" for c in "ab" for n in range(1, st.HARMONICS + 1))
STEPS = {"lambda1": 0.01, "lambda2": 0.01, "omega": 0.05, "psi": 0.01, "phi_hat": 0.01}

_CSS = """
<style>
.saucer-app { font-family: system-ui, sans-serif; color: #222; }
.saucer-app .saucer-title { font-size: 1.35em; font-weight: 600; margin: 4px 0; }
.saucer-app .saucer-readouts { font-variant-numeric: tabular-nums; line-height: 1.5; }
.saucer-app .saucer-readouts td { padding: 1px 6px; }
.saucer-app .saucer-readouts td.v { text-align: right; font-weight: 600; }
.saucer-app .saucer-message { color: #a00; font-weight: 600; min-height: 1.4em; }
.saucer-app .saucer-note { color: #555; font-style: italic; }
.saucer-app .saucer-caption { color: #333; max-width: 60em; }
.saucer-app .saucer-box { border: 1px solid #ddd; border-radius: 6px; padding: 6px; margin: 2px; }
.saucer-app :focus-visible { outline: 3px solid #0072B2 !important; outline-offset: 1px; }
.saucer-projector { font-size: 20px; }
.saucer-projector .widget-label, .saucer-projector .widget-readout,
.saucer-projector input, .saucer-projector button, .saucer-projector select,
.saucer-projector .saucer-readouts { font-size: 20px !important; }
.saucer-projector .widget-button, .saucer-projector .widget-toggle-button { height: 40px; }
</style>
"""


def query_string() -> str:
    """The page's URL query string when running under Voila ("" elsewhere).

    With preheated kernels (the app's settings) this waits until the kernel is handed to a
    page request, as Voila's ``get_query_string`` does
    (see :func:`saucer_edu.serving.kernel.page_query_string`).
    """
    return page_query_string()


_SHARED: dict[str, W.Widget] = {}


def _shared(key: str) -> W.Widget:
    """Layouts and styles shared by all controls: one browser model each instead of one
    per widget (a dashboard has ~30 controls; fewer models render sooner)."""
    if key not in _SHARED:
        make = {
            "slider": lambda: W.Layout(width="170px"),
            "text": lambda: W.Layout(width="80px"),
            "label": lambda: W.Layout(width="70px"),
            "slider_style": lambda: W.SliderStyle(),
            "text_style": lambda: W.widgets.widget_string.TextStyle(),
            "label_style": lambda: W.widgets.widget_string.LabelStyle(),
            "row": lambda: W.Layout(),
            "plain": lambda: W.Layout(),  # never changed: shared by boxes, texts, buttons
            "auto": lambda: W.Layout(width="auto"),
            "html_style": lambda: W.widgets.widget_string.HTMLStyle(),
            "button_style": lambda: W.ButtonStyle(),
            "toggles_style": lambda: W.ToggleButtonsStyle(button_width="95px"),
        }[key]
        _SHARED[key] = make()
    return _SHARED[key]


def _html(value: str = "", cls: str = "") -> W.HTML:
    """An HTML widget with the shared layout and style (two models fewer)."""
    w = W.HTML(value, layout=_shared("plain"), style=_shared("html_style"))
    if cls:
        w.add_class(cls)
    return w


def _button(cls: str, width: str = "plain", **kwargs) -> W.Button:
    """A button with the shared style and a shared layout."""
    b = W.Button(layout=_shared(width), style=_shared("button_style"), **kwargs)
    b.add_class(cls)
    return b


def _box(kind: type, children=(), layout: W.Layout | None = None) -> W.Box:
    """A VBox/HBox of ``children`` with the shared plain layout unless ``layout`` is given."""
    return kind(list(children), layout=layout or _shared("plain"))


class _Guarded:
    """Mixin: a state message from the browser with a wrongly typed or invalid value is
    refused with a plain message instead of an exception in the kernel's comm handler."""

    _on_reject: Callable[[str], None] | None = None
    _label: str = ""

    def set_state(self, sync_data) -> None:
        try:
            if isinstance(sync_data, dict) and "index" in sync_data and sync_data["index"] is None:
                raise TypeError("a choice is required")  # None would mean "nothing selected"
            super().set_state(sync_data)  # type: ignore[misc]
        except (traitlets.TraitError, TypeError, ValueError):
            if self._on_reject is not None:
                self._on_reject(f"{self._label or 'a control'}: the browser sent a value "
                                "that is not allowed")
            keys = [k for k in sync_data if isinstance(k, str) and self.has_trait(k)] \
                if isinstance(sync_data, dict) else []  # type: ignore[attr-defined]
            if keys:
                self.send_state(keys)  # type: ignore[attr-defined]


def guarded(cls, on_reject: Callable[[str], None], label: str, **kwargs):
    """An instance of a guarded subclass of widget class ``cls``."""
    sub = _GUARDED.get(cls)
    if sub is None:
        sub = type(f"Guarded{cls.__name__}", (_Guarded, cls), {})
        _GUARDED[cls] = sub
    w = sub(**kwargs)
    w._on_reject, w._label = on_reject, label
    return w


_GUARDED: dict[type, type] = {}


class GuardedFloatSlider(W.FloatSlider):
    """A FloatSlider that refuses (instead of clamping) values outside its range.

    Values arriving from a browser are untrusted: the widget protocol lets a client send
    any number. A rejected value leaves the slider where it was and calls ``on_reject``
    with a plain message.
    """

    def __init__(self, *args, on_reject: Callable[[str], None] | None = None, label: str = "",
                 **kwargs) -> None:
        self._on_reject = on_reject
        self._label = label
        super().__init__(*args, **kwargs)

    def set_state(self, sync_data) -> None:
        """Apply a state message from the browser; a wrongly typed value is refused."""
        try:
            if isinstance(sync_data, dict) and isinstance(sync_data.get("value"), bool):
                raise TypeError("a slider value must be a number, not true/false")
            super().set_state(sync_data)
        except (traitlets.TraitError, TypeError, ValueError):
            if self._on_reject is not None:
                self._on_reject(f"{self._label}: the browser sent a value that is not a number")
            self.send_state("value")  # put the browser's slider back

    @traitlets.validate("value")
    def _validate_value(self, proposal):
        x = proposal["value"]
        try:
            x = float(x)
        except (TypeError, ValueError):
            x = math.nan
        if math.isfinite(x) and self.min <= x <= self.max:
            return x
        if getattr(self, "_on_reject", None) is not None:
            self._on_reject(f"{self._label} must be between {self.min:g} and {self.max:g}; "
                            f"got {proposal['value']!r}")
        return self.value


class ParamControl(W.HBox):
    """A slider and a text box for one numeric parameter, kept in step.

    The slider carries the CSS class ``saucer-<name>``, the text box
    ``saucer-<name>-text``. Typed text is validated by :class:`AppState` before use.
    """

    def __init__(self, name: str, value: float, on_change: Callable[[], None],
                 on_error: Callable[[str], None]) -> None:
        lo, hi = st.BOUNDS[name]
        slo, shi = lo, hi
        if name in ("M", "m", "mu1", "mu2", "J_body", "J_fluid", "j"):
            slo, shi = max(lo, 0.0), 10.0  # slider covers the usual range; type beyond it
        self.name = name
        self.slider = GuardedFloatSlider(value=min(max(value, slo), shi), min=slo, max=shi,
                                         step=STEPS.get(name, 0.01), readout=False,
                                         continuous_update=True,
                                         layout=_shared("slider"), style=_shared("slider_style"),
                                         on_reject=on_error, label=st.LABELS.get(name, name))
        self.slider.add_class(f"saucer-{name}")
        self.text = guarded(W.Text, on_error, st.LABELS.get(name, name), value=f"{value:.6g}",
                            continuous_update=False, layout=_shared("text"),
                            style=_shared("text_style"))
        self.text.add_class(f"saucer-{name}-text")
        label = W.Label(st.LABELS.get(name, name), layout=_shared("label"),
                        style=_shared("label_style"))
        super().__init__([label, self.slider, self.text], layout=_shared("row"))
        self._value = float(value)
        self._mute = False
        self._on_change, self._on_error = on_change, on_error
        self.slider.observe(self._slid, "value")
        self.text.observe(self._typed, "value")

    @property
    def value(self) -> float:
        return self._value

    def set(self, value: float) -> None:
        """Set from the program (a preset or a URL); does not fire ``on_change``."""
        self._mute = True
        try:
            self._value = float(value)
            lo, hi = self.slider.min, self.slider.max
            self.slider.value = min(max(self._value, lo), hi)
            self.text.value = f"{self._value:.6g}"
        finally:
            self._mute = False

    def _slid(self, change) -> None:
        if self._mute:
            return
        if abs(float(change["new"]) - self._value) < 0.5 * (self.slider.step or 0.0):
            # the browser snapped a value set from code (a preset, a link) to the slider's
            # step grid: not a student's move, keep the exact value
            return
        try:
            x = st.AppState().replace(**{self.name: change["new"]})  # validates the value
        except ValueError as e:  # e.g. a forged out-of-range value from a client
            self._on_error(str(e))
            self.set(self._value)
            return
        del x
        self._value = float(change["new"])
        self._on_change()  # the picture first: its message leaves the kernel before the text's
        self._mute = True
        self.text.value = f"{self._value:.6g}"
        self._mute = False

    def _typed(self, change) -> None:
        if self._mute:
            return
        try:
            st.AppState().replace(**{self.name: change["new"]})
        except ValueError as e:
            self._on_error(str(e))
            self.set(self._value)  # keep the last good value
            return
        self.set(float(str(change["new"]).strip().replace("−", "-")))
        self._on_change()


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

    def __init__(self, preset: str | None = None, query: str = "", plots: bool = False,
                 **params: object) -> None:
        self._state = st.AppState()
        self._summary: st.Summary | None = None
        self._plot_handle: asyncio.TimerHandle | None = None
        self._show_plots = plots
        self._last_export = -1e9
        self._mute = False
        self._build_widgets()
        report_callback_errors(self._error)  # a raising callback shows a message, no traceback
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
        err = self._error
        self.controls = _LazyControls(self)
        for name in (*ROBOT_PARAMS[s.robot], "omega", *GAIT_PARAMS[s.gait]):
            self.controls[name]  # noqa: B018 - create what is on screen at start
        self.robot_mode = guarded(
            W.ToggleButtons, err, "robot",
            options=[("λ₁, λ₂", "lambdas"), ("ellipse (SI)", "ellipse"), ("masses", "physical")],
            value=s.robot, style=_shared("toggles_style"))
        self.robot_mode.add_class("saucer-robot")
        self.gait_mode = guarded(
            W.ToggleButtons, err, "gait",
            options=[("zigzag", "zigzag"), ("tumbling", "tumbling"), ("smooth start", "smooth")],
            value=s.gait, style=_shared("toggles_style"))
        self.gait_mode.add_class("saucer-gait")
        self.k = guarded(W.Dropdown, err, "k", options=list(st.K_CHOICES), value=s.k,
                         description="k", layout=W.Layout(width="150px"))
        self.k.add_class("saucer-k")
        self.units = guarded(W.ToggleButtons, err, "units",
                             options=[("dimensionless", "dimensionless"), ("SI", "SI")],
                             value=s.units, style={"button_width": "100px"})
        self.units.add_class("saucer-units")
        self.projector = guarded(W.Checkbox, err, "projector mode", value=s.projector,
                                 description="projector mode", indent=False)
        self.projector.add_class("saucer-projector-toggle")
        for w in (self.robot_mode, self.gait_mode, self.k, self.units):
            w.observe(lambda c: self._changed(), "value")
        self.robot_mode.observe(lambda c: self._relayout(), "value")
        self.gait_mode.observe(lambda c: self._relayout(), "value")
        self.projector.observe(self._projector, "value")

        presets = st.preset_names()
        from .core import examples

        info = examples.presets()
        self.preset_buttons = []
        for name in presets:
            b = _button(f"saucer-preset-{name}", "auto", description=name,
                        tooltip=info[name].title)
            b.on_click(lambda _b, n=name: self.apply_preset(n))
            self.preset_buttons.append(b)
        self.caption = _html(cls="saucer-caption")

        self.view = SaucerView(height=440)
        self.view.add_class("saucer-view-widget")
        self.readouts = _html(cls="saucer-readouts")
        self.message = _html(cls="saucer-message")
        self.note = _html(cls="saucer-note")
        self.share = _html(cls="saucer-share")
        self.exports = _html(cls="saucer-exports")
        self.csv_button = _button("saucer-export-csv", description="CSV", icon="table",
                                  tooltip="trajectory as CSV")
        self.gif_button = _button("saucer-export-gif", description="GIF", icon="film",
                                  tooltip="animated GIF of one period")
        self.png_button = _button("saucer-export-png", description="path PNG", icon="image",
                                  tooltip="figure of the path over 4 periods")
        self.csv_button.on_click(lambda _b: self.export("csv"))
        self.gif_button.on_click(lambda _b: self.export("gif"))
        self.png_button.on_click(lambda _b: self.export("png"))
        self.plot_image = W.Image(format="png", layout=W.Layout(width="100%", max_width="980px"))
        self.plot_image.add_class("saucer-plots")
        self.plots_toggle = guarded(
            W.ToggleButton, err, "plots", value=self._show_plots, icon="line-chart",
            description="Plots: speed vs φ̂, energy split, σ(τ)",
            tooltip="show or hide the plots (drawn in the kernel with matplotlib)",
            layout=W.Layout(width="auto", align_self="flex-start"))
        self.plots_toggle.add_class("saucer-plots-toggle")
        self.plots_toggle.observe(self._toggle_plots, "value")
        self.plots_box = _box(W.VBox, [self.plots_toggle])

        self.robot_box = _box(W.VBox)
        self.gait_box = _box(W.VBox)
        self._fourier_title = _html("Fourier coefficients of ζ_τ = Σ aₙ cos nτ + bₙ sin nτ")
        self._fourier_box: W.Tab | None = None
        left = _box(W.VBox, [
            _html("<b>Robot</b>"), self.robot_mode, self.robot_box, self.controls["omega"],
            _html("<b>Gait</b>"), self.gait_mode, self.gait_box,
        ], layout=W.Layout(width="350px"))
        left.add_class("saucer-box")
        right = _box(W.VBox, [
            _html("<b>Readouts</b>"), self.readouts, self.note, self.units, self.projector,
            _html("<b>Share and export</b>"), self.share,
            _box(W.HBox, [self.csv_button, self.gif_button, self.png_button]), self.exports,
        ], layout=W.Layout(width="300px"))
        right.add_class("saucer-box")
        centre = W.VBox([self.view, self.message], layout=W.Layout(flex="1 1 480px",
                                                                   min_width="420px"))
        header = _box(W.VBox, [
            _html(_CSS + '<div class="saucer-title">Flying/swimming saucer — '
                   'locomotion with zero momentum</div>'),
            _box(W.HBox, self.preset_buttons, layout=W.Layout(flex_flow="row wrap")),
            self.caption,
        ])
        body = W.HBox([left, centre, right], layout=W.Layout(flex_flow="row wrap",
                                                             align_items="flex-start"))
        if self._show_plots:
            self.plots_box.children = [self.plots_toggle, self.plot_image]
        super().__init__([header, body, self.plots_box])
        self.add_class("saucer-app")
        self._relayout()

    @property
    def fourier_box(self) -> W.Tab:
        """Tabs with the Fourier coefficients a_n, b_n (built when first shown; the
        controls of a tab when it is first selected)."""
        if self._fourier_box is None:
            pages = [_box(W.VBox), _box(W.VBox)]
            tab = guarded(W.Tab, self._error, "Fourier tabs", children=pages,
                          titles=("aₙ  (cos nτ)", "bₙ  (sin nτ)"), selected_index=0,
                          layout=_shared("plain"))
            tab.add_class("saucer-fourier")

            def fill(change=None) -> None:
                i = tab.selected_index
                if i in (0, 1) and not pages[i].children:
                    pages[i].children = [self.controls[f"{'ab'[i]}{n}"]
                                         for n in range(1, st.HARMONICS + 1)]

            tab.observe(fill, "selected_index")
            fill()
            self._fourier_box = tab
        return self._fourier_box

    def _relayout(self) -> None:
        self.robot_box.children = [self.controls[n] for n in ROBOT_PARAMS[self.robot_mode.value]]
        g = self.gait_mode.value
        kids: list[W.Widget] = [self.controls[n] for n in GAIT_PARAMS[g]]
        if g == "zigzag":
            kids += [self._fourier_title, self.fourier_box]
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
        vals.update(gait=self.gait_mode.value, robot=self.robot_mode.value, k=self.k.value,
                    units=self.units.value, projector=self.projector.value)
        return self._state.replace(**vals)

    def _load_state(self, s: st.AppState) -> None:
        self._mute = True
        try:
            for name, c in self.controls.items():
                c.set(_value_in(s, name))
            self.robot_mode.value = s.robot
            self.gait_mode.value = s.gait
            self.k.value = s.k
            self.units.value = s.units
            self.projector.value = s.projector
        finally:
            self._mute = False
        self._relayout()
        from .core import examples

        p = examples.presets().get(s.preset)
        self.caption.value = (f"<b>{html.escape(p.title)}.</b> {html.escape(p.description)}"
                              if p else "")

    def apply_preset(self, name: str) -> None:
        """Load one of the paper's presets (one click in the app)."""
        self._apply(lambda: st.preset_state(name))

    def apply_query(self, query: str) -> None:
        """Apply a URL query string (``preset=...`` and/or parameters); bad links show a
        message and leave the app as it is."""
        if query:
            self._apply(lambda: st.AppState.from_query(query, base=self._state),
                        "Link not applied: ")

    def set(self, **params: object) -> None:
        """Change parameters from code, e.g. ``dash.set(phi_hat=1.2)`` (validated)."""
        self._apply(lambda: self._state.replace(**params))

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

    def update(self) -> None:
        """Recompute from the current state and push to the view, readouts and plots."""
        try:
            summary = st.evaluate(self._state)
        except ValueError as e:
            self._error(str(e))
            return
        except Exception as e:  # noqa: BLE001 - the app must keep working
            self._error(f"Could not compute this state ({type(e).__name__}). "
                        "Try other values.")
            return
        self._summary = summary
        self.message.value = ""
        self._push_view(summary)
        self._push_readouts(summary)
        self.share.value = self._share_html()
        self._schedule_plots()

    def _error(self, text: str) -> None:
        self.message.value = f"⚠ {html.escape(text)}"
        self.view.message = ""  # the banner under the view carries the message

    def _push_view(self, s: st.Summary) -> None:
        tr = s.trajectory
        axes = list(s.robot.semi_axes) if s.robot.semi_axes else _axes_guess(s)
        rail = None if isinstance(s.gait, st.core.Tumbling) else float(s.gait.psi)
        Ttot = tr.duration
        self.view.set_trajectory(
            tr.t, tr.X, tr.Y, tr.phi, tr.xi, tr.eta, tr.spin, tr.X0, tr.Y0, tr.U_star,
            tr.V_star, period=2 * math.pi / s.state.omega,
            semi_axes=axes, rail_angle=rail, mean_velocity=[float(x) for x in s.mean_velocity],
            inertial_radius=s.inertial_radius, trail_time=2 * Ttot,
            actuator_radius=min(axes) / 5, units=s.length_unit, message="",
        )

    def _push_readouts(self, s: st.Summary) -> None:
        vu = f" {s.velocity_unit}" if s.velocity_unit else ""
        v = s.mean_velocity + 0.0  # no "-0" on screen
        er = "∞ (no mean motion)" if not math.isfinite(s.energy_ratio) else f"{s.energy_ratio:.5g}"
        rows = [
            ("mean speed |V̄*|", f'<span class="saucer-mean-speed">{s.speed:.6g}</span>{vu}'),
            ("mean velocity", f'<span class="saucer-mean-velocity">({v[0]:.6g}, {v[1]:.6g})'
                              f"</span>{vu}"),
            ("direction", f'<span class="saucer-mean-direction">{s.direction_deg:.5g}</span>°'),
            ("energy ratio ⟨|Ṽ*|²⟩/|V̄*|²", f'<span class="saucer-energy-ratio">{er}</span>'),
            ("λ₁", f'<span class="saucer-lambda1-value">{s.robot.lambda1:.6g}</span>'),
            ("λ₂", f'<span class="saucer-lambda2-value">{s.robot.lambda2:.6g}</span>'),
            ("Λ = λ₂ − λ₁", f'<span class="saucer-Lambda">{s.robot.Lambda:.6g}</span>'),
            ("closed form vs simulation",
             f'<span class="saucer-agreement">{s.agreement:.2e}</span> relative'),
        ]
        if s.state.units == "SI":
            rows.append(("frequency f = ω/2π",
                         f'<span class="saucer-frequency">{s.state.omega / (2 * math.pi):.5g}'
                         "</span> Hz"))
        body = "".join(f"<tr><td>{html.escape(k)}</td><td class='v'>{val}</td></tr>"
                       for k, val in rows)
        self.readouts.value = f"<table>{body}</table>"
        self.note.value = html.escape(s.note)

    def _share_html(self) -> str:
        q = html.escape(self._state.to_query(), quote=True)
        return (f'<a class="saucer-share-link" href="?{q}" target="_blank" '
                f'rel="noopener">Link to this state</a><br>'
                f'<code class="saucer-share-query" style="font-size:0.8em;word-break:break-all">'
                f"?{q}</code>")

    def _projector(self, change) -> None:
        if change["new"]:
            self.add_class("saucer-projector")
        else:
            self.remove_class("saucer-projector")
        self.view.projector = bool(change["new"])
        self._changed()

    # ------------------------------------------------------------------ plots
    def _toggle_plots(self, change) -> None:
        self._show_plots = bool(change["new"])
        if self._show_plots:
            self.render_plots()  # at once: the student asked for them
            self.plots_box.children = [self.plots_toggle, self.plot_image]
        else:
            if self._plot_handle is not None:
                self._plot_handle.cancel()
                self._plot_handle = None
            self.plots_box.children = [self.plots_toggle]

    def _schedule_plots(self) -> None:
        if not self._show_plots:
            return
        loop = _kernel_loop()
        if loop is None:
            self.render_plots()
            return
        if self._plot_handle is not None:
            self._plot_handle.cancel()
        self._plot_handle = loop.call_later(0.3, self.render_plots)  # after the burst ends

    def render_plots(self) -> None:
        """Draw speed vs φ̂, the energy split and σ(τ) for the current state."""
        s = self._summary
        if s is None or not self._show_plots:
            return
        from matplotlib.figure import Figure

        from . import plots

        big = s.state.projector
        # fixed margins: matplotlib's constrained layout took ~40 % of a redraw's CPU, and a
        # served kernel redraws after every pause of a student who keeps the panel open
        fig = Figure(figsize=(12, 3.4), dpi=80 if not big else 100)
        fig.subplots_adjust(left=0.06, right=0.99, bottom=0.17, top=0.9, wspace=0.28)
        a1, a2, a3 = fig.subplots(1, 3, width_ratios=[1.4, 0.9, 1.2])
        if isinstance(s.gait, st.core.Zigzag) and not isinstance(s.gait, st.core.SmoothStart):
            plots.speed_vs_phi_hat(s.robot, s.gait, s.state.omega, ax=a1)
            a1.set_title("mean speed vs φ̂ (eq. V-final)")
        else:
            from .core import exact_trajectory

            path = exact_trajectory(s.robot, s.gait, s.state.omega, periods=4, samples=801)
            plots.trajectory(path, ax=a1, bodies=3, units=s.length_unit)
            a1.set_title("path over 4 periods")
        plots.energy_split(s.trajectory, ax=a2)
        plots.sigma_of_tau(s.robot, s.gait, s.state.omega, ax=a3)
        a3.set_title("actuator spin σ(τ) the gait needs")
        buf = io.BytesIO()
        fig.savefig(buf, format="png")
        self.plot_image.value = buf.getvalue()

    # ------------------------------------------------------------------ export
    def export(self, kind: str) -> str:
        """Make a download link for the trajectory ("csv"), one period ("gif") or a PNG."""
        s = self._summary
        if s is None:
            return ""
        now = time.monotonic()
        if now - self._last_export < 1.0:  # a flood of clicks must not stall the kernel
            return ""
        self._last_export = now
        try:
            if kind == "csv":
                data, mime, fname = _csv(s).encode(), "text/csv", "saucer_trajectory.csv"
            elif kind == "gif":
                data, mime, fname = _gif(s), "image/gif", "saucer_period.gif"
            elif kind == "png":
                data, mime, fname = _png(s), "image/png", "saucer_path.png"
            else:
                raise ValueError(f"unknown export {kind!r}")
        except Exception as e:  # noqa: BLE001
            self._error(f"Export failed ({type(e).__name__}).")
            return ""
        b64 = base64.b64encode(data).decode()
        self.exports.value = (f'<a class="saucer-download-{kind}" download="{fname}" '
                              f'href="data:{mime};base64,{b64}">Download {fname}</a> '
                              f"({len(data) / 1024:.0f} KB)")
        return fname


def _kernel_loop() -> asyncio.AbstractEventLoop | None:
    """The running event loop when inside a Jupyter kernel, else None (scripts and tests
    update synchronously, even if some other library runs a loop in this thread)."""
    try:
        from ipykernel.kernelapp import IPKernelApp
    except ImportError:  # pragma: no cover
        return None
    if not IPKernelApp.initialized():
        return None
    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None


def _value_in(s: st.AppState, name: str) -> float:
    """Value of parameter ``name`` (``a3``, ``b1`` included) in state ``s``."""
    if name[0] in "ab" and len(name) == 2:
        return getattr(s, name[0])[int(name[1]) - 1]
    return getattr(s, name)


class _LazyControls(dict):
    """``{name: ParamControl}``, building a control the first time it is needed."""

    def __init__(self, dash: Dashboard) -> None:
        super().__init__()
        self._dash = dash

    def __missing__(self, name: str) -> ParamControl:
        if name not in st.BOUNDS:
            raise KeyError(name)
        d = self._dash
        c = ParamControl(name, _value_in(d.state, name), d._changed, d._error)
        self[name] = c
        return c


def _keep_preset(new: st.AppState, old: st.AppState) -> st.AppState:
    """Keep the preset caption only while the parameters still equal the preset."""
    keep = old.preset if old.preset and new == st.preset_state(old.preset) else ""
    return dataclasses.replace(new, preset=keep)


def _axes_guess(s: st.Summary) -> list[float]:
    tau = np.linspace(0, 2 * np.pi, 64)
    r = float(np.max(np.hypot(s.gait.xi(tau), s.gait.eta(tau))))
    return [1.6 * r, 1.0 * r]


def _csv(s: st.Summary, periods: int = 4, samples: int = 2001) -> str:
    from .core import exact_trajectory

    tr = exact_trajectory(s.robot, s.gait, s.state.omega, periods=periods, samples=samples)
    cols = ["t", "tau", "X", "Y", "phi", "xi", "eta", "sigma", "spin", "X0", "Y0", "U_star",
            "V_star"]
    arr = np.column_stack([getattr(tr, c) for c in cols])
    buf = io.StringIO()
    buf.write(f"# saucer_edu trajectory; state: {s.state.to_query()}\n")
    np.savetxt(buf, arr, delimiter=",", header=",".join(cols), comments="", fmt="%.10g")
    return buf.getvalue()


def _png(s: st.Summary) -> bytes:
    from . import plots

    fig = plots.trajectory(s.trajectory, units=s.length_unit)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120)
    return buf.getvalue()


def _gif(s: st.Summary, frames: int = 40) -> bytes:
    """One period as an animated GIF (matplotlib + Pillow)."""
    import tempfile

    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.figure import Figure
    from matplotlib.patches import Ellipse

    from . import plots
    from .core import exact_trajectory, kinematics

    tr = exact_trajectory(s.robot, s.gait, s.state.omega, periods=1, samples=frames + 1)
    axes = s.robot.semi_axes or tuple(_axes_guess(s))
    fig = Figure(figsize=(4, 4), dpi=80)
    ax = fig.add_subplot()
    pad = max(axes) * 1.3
    ax.set_xlim(tr.X.min() - pad, tr.X.max() + pad)
    ax.set_ylim(tr.Y.min() - pad, tr.Y.max() + pad)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    body = Ellipse((0, 0), 2 * axes[0], 2 * axes[1], fill=False, ec=plots.PALETTE["body"], lw=2)
    ax.add_patch(body)
    (trail,) = ax.plot([], [], color=plots.PALETTE["trail"], lw=2)
    (act,) = ax.plot([], [], "o", color=plots.PALETTE["actuator"], ms=8)

    def draw(i: int):
        body.set_center((tr.X[i], tr.Y[i]))
        body.set_angle(np.degrees(tr.phi[i]))
        trail.set_data(tr.X[: i + 1], tr.Y[: i + 1])
        x, y = kinematics.rotate(tr.phi[i], tr.xi[i], tr.eta[i])
        act.set_data([tr.X[i] + x], [tr.Y[i] + y])
        return body, trail, act

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "saucer.gif")
        anim.save(path, writer=PillowWriter(fps=20))
        with open(path, "rb") as fh:
            return fh.read()
