r"""Small focused widgets, one idea per lecture notebook.

Each widget is a few sliders, one picture and one line of numbers, built from the library's
pieces: the numbers come from :mod:`saucer_edu.core` (closed forms and, where the lecture's
point is the agreement, :func:`saucer_edu.simulate`), the picture from matplotlib. The
callbacks only read the sliders, call one ``compute`` function and show its result; the
``compute`` functions are plain functions of the slider values, so a test can call them
directly and compare with what the widget shows.

======================  ==========  ================================================
widget                  notebook    the idea
======================  ==========  ================================================
:func:`flow`            00          moving the body moves the fluid: its energy is
                                    :math:`\tfrac12(\mu_1U^2 + \mu_2V^2 + J^f\Omega^2)`
:func:`added_mass`      01          :math:`\Lambda = \lambda_2 - \lambda_1` comes from
                                    the asymmetry of the added masses
:func:`tumbling`        02          the heading is :math:`(\eta_0, \xi_0)`, not the
                                    actuator's direction
:func:`rail`            03          the rail slope :math:`\psi` alone steers
:func:`bessel`          04          speed :math:`\propto J_1(\hat\varphi)`: an optimum and
                                    a reversal
:func:`epsilon`         05          small :math:`\hat\varphi = b_1 = \varepsilon`: speed
                                    :math:`\propto\varepsilon^2`
:func:`engineering`     06          speed :math:`= 2\pi f|\Lambda|A` and whether the
                                    actuator fits in the body
:func:`smooth_start_k`  07          the sign :math:`(-1)^{(k-1)/2}` of erratum E11
:func:`drag`            05, 06      beyond the paper: a linear drag stops the saucer
                                    (isotropic) or sets its speed (anisotropic)
======================  ==========  ================================================

Values arriving from a browser are untrusted: the sliders refuse (not clamp) values out of
range and say so in the widget's message line; the widget keeps working.
"""

from __future__ import annotations

import html
import io
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import ipywidgets as W
import numpy as np
from matplotlib.figure import Figure

from . import core, plots
from .widgets.guard import BrowserGuard

__all__ = [
    "LectureWidget",
    "Slider",
    "added_mass",
    "bessel",
    "drag",
    "engineering",
    "epsilon",
    "flow",
    "rail",
    "smooth_start_k",
    "tumbling",
]


@dataclass(frozen=True)
class Slider:
    """One control of a lecture widget.

    Parameters
    ----------
    name : str
        Keyword of the widget's ``compute`` function; the slider's CSS class is
        ``saucer-lw-<name>``.
    label : str
        Text beside the slider (symbol and unit).
    min, max, step, value : float
        Range, step and start value, in the parameter's unit.
    """

    name: str
    label: str
    min: float
    max: float
    step: float
    value: float


def out_of_range(slider: Slider, x: float) -> str | None:
    """The message for a value ``x`` the slider refuses (not finite or out of its range), or
    ``None`` for a value it takes (the browser edition, ``js/lecture/site.js``, writes the same)."""
    if math.isfinite(x) and slider.min <= x <= slider.max:
        return None
    return f"{slider.label} must be between {slider.min:g} and {slider.max:g}; got {x!r}"


def _snap(x: float, scale: float) -> float:
    """``x``, or 0.0 where it is round-off (at most 1e-12 of ``scale``): a readout then prints
    ``+0.00000``, not a sign or digits of the round-off (``-0.00000``, ``-2.3e-14``)."""
    return 0.0 if abs(x) <= 1e-12 * scale else float(x)


class LectureWidget(W.VBox):
    """Sliders, a picture and a readout, wired to one ``compute`` function.

    Parameters
    ----------
    title : str
        The idea, one line.
    sliders : sequence of Slider
    compute : callable
        ``compute(**values) -> dict``; the physics, all from :mod:`saucer_edu.core`.
    draw : callable
        ``draw(result, fig)``: draws ``result`` on a new matplotlib figure.
    readout : callable
        ``readout(result) -> str``: plain text, one or two lines.
    figsize : (float, float)
        Size of the matplotlib figure [inch].
    key : str, optional
        The widget's name in :data:`BY_NAME` (``"bessel"``, ...): the snapshot carries it, with
        the sliders, so that the course site can run the same widget on the browser engine
        (``js/engine/lectures.js``, ``js/lecture/``).
    """

    def __init__(
        self,
        title: str,
        sliders: list[Slider],
        compute: Callable[..., dict],
        draw: Callable[[dict, Figure], None],
        readout: Callable[[dict], str],
        figsize: tuple[float, float] = (6.4, 3.6),
        key: str | None = None,
    ) -> None:
        self._compute, self._draw, self._readout, self._figsize = compute, draw, readout, figsize
        self.key, self._title, self._spec = key, title, list(sliders)
        self.message = W.HTML(value="")
        self.message.add_class("saucer-lw-message")
        # every model of this widget is guarded: the browser may only move a slider, to a JSON
        # number within its range (saucer_edu.widgets.guard); anything else is refused here
        self.guard = BrowserGuard(self._reject)
        self.sliders: dict[str, W.FloatSlider] = {}
        with self.guard.owning():
            for s in sliders:
                w = W.FloatSlider(
                    value=s.value,
                    min=s.min,
                    max=s.max,
                    step=s.step,
                    description=s.label,
                    continuous_update=False,
                    style={"description_width": "initial"},
                    layout=W.Layout(width="340px"),
                )
                w.add_class(f"saucer-lw-{s.name}")
                w.observe(self._changed, names="value")
                self.sliders[s.name] = w
            self.image = W.Image(format="png", layout=W.Layout(max_width="100%"))
            self.image.add_class("saucer-lw-figure")
            self.text = W.HTML()
            self.text.add_class("saucer-lw-readout")
            self.result: dict[str, Any] = {}
            self._good: dict[str, float] = {}
            head = W.HTML(f"<b>{html.escape(title)}</b>")
            super().__init__(
                [
                    head,
                    W.HBox(list(self.sliders.values()), layout=W.Layout(flex_flow="row wrap")),
                    self.image,
                    self.text,
                    self.message,
                ]
            )
            self.add_class("saucer-lecture-widget")
            self.guard.add_root(self)
        self.update()

    def values(self) -> dict[str, float]:
        """The sliders' current values, by name."""
        return {k: float(w.value) for k, w in self.sliders.items()}

    def set(self, **values: float) -> None:
        """Set several sliders at once and update once (a class question's setting)."""
        unknown = set(values) - set(self.sliders)
        if unknown:
            raise ValueError(f"no slider named {sorted(unknown)}; sliders: {sorted(self.sliders)}")
        with self.hold_trait_notifications():
            for k, x in values.items():
                w = self.sliders[k]
                w.unobserve(self._changed, names="value")
                try:
                    w.value = x
                finally:
                    w.observe(self._changed, names="value")
        self.update()

    def _reject(self, text: str) -> None:
        self.message.value = f"<span style='color:#b00'>{html.escape(text)}</span>"

    def _changed(self, _change=None) -> None:
        self.update()

    def _restore(self) -> None:
        """Put every slider back to the last values that computed (browser input refused)."""
        for k, w in self.sliders.items():
            if k in self._good and w.value != self._good[k]:
                w.unobserve(self._changed, names="value")
                try:
                    w.value = self._good[k]
                finally:
                    w.observe(self._changed, names="value")

    def update(self) -> None:
        """Recompute from the sliders and redraw; an error is shown, not raised.

        Every value is checked against its slider's range here too (a value that arrives
        from the browser is untrusted); a refused value puts the sliders back.
        """
        values = self.values()
        for s in self._spec:
            refused = out_of_range(s, values[s.name])
            if refused:
                self._reject(refused)
                self._restore()
                return
        try:
            result = self._compute(**values)
        except ValueError as exc:
            self._reject(str(exc))
            self._restore()
            return
        self.message.value = ""
        self._good = values
        self.result = result
        fig = Figure(figsize=self._figsize, dpi=100, layout="constrained")
        self._draw(result, fig)
        buf = io.BytesIO()
        fig.savefig(buf, format="png")
        self.image.value = buf.getvalue()
        self.text.value = "<br>".join(html.escape(line) for line in self._readout(result).split("\n"))

    def snapshot_html(self) -> str:
        """The widget's current state as static HTML: title, slider values, picture, readout.

        Offered beside the live widget view, so that a page without a kernel (a notebook
        viewer) still shows what the widget starts with. The outer element carries the widget's
        name and sliders (``data-saucer-lecture``, JSON): on the course site a script replaces
        the snapshot by the same widget computed in the browser (``js/lecture/site.js``).
        """
        import base64
        import json

        values = ", ".join(f"{html.escape(w.description)} = {w.value:g}" for w in self.sliders.values())
        img = base64.b64encode(self.image.value).decode("ascii")
        spec = {
            "key": self.key,
            "title": self._title,
            "sliders": [
                {"name": s.name, "label": s.label, "min": s.min, "max": s.max, "step": s.step}
                | {"value": float(self.sliders[s.name].value)}
                for s in self._spec
            ],
        }
        note = "(static snapshot: run the notebook to move the sliders)"
        data = html.escape(json.dumps(spec, ensure_ascii=False), quote=True)
        return (
            f"<div class='saucer-lecture-widget-static' data-saucer-lecture=\"{data}\">"
            f"{self.children[0].value}"
            f"<div class='saucer-lw-snapshot-note'><i>{values}</i> "
            f"{note}</div>"
            f"<img src='data:image/png;base64,{img}' alt='{html.escape(self.readout)}' "
            f"style='max-width:100%;height:auto'><div>{self.text.value}</div></div>"
        )

    def _repr_mimebundle_(self, **kwargs):
        data = super()._repr_mimebundle_(**kwargs) or {}
        data["text/html"] = self.snapshot_html()
        return data

    @property
    def readout(self) -> str:
        """The readout as plain text (what the student reads under the picture)."""
        return self._readout(self.result)


#: The widgets the browser engine also computes (``js/engine/lectures.js``, tested equal to the
#: ``compute_*`` functions here by tests/test_engine_lectures.py): on the course site they run in
#: the page. That is every widget (the drag widget's period maps are ``js/engine/drag.js``).
BROWSER_ENGINE = frozenset(
    {"flow", "added_mass", "tumbling", "rail", "bessel", "epsilon", "engineering", "smooth_start_k", "drag"}
)


# ---------------------------------------------------------------------------------------
# compute functions: plain functions of the slider values, all physics from core
# ---------------------------------------------------------------------------------------
def implied_semi_axes(mu1: float, mu2: float, thinnest: float = 0.02) -> tuple[float, float] | None:
    """Semi-axes (along ξ, along η) of the elliptic hull whose added masses are ``mu1``, ``mu2``,
    scaled so that the longer one is 1 [-].

    An ellipse of semi-axes a (along ξ) and b (along η) has μ1 = ρπb², μ2 = ρπa² (Lamb §71):
    a/b = √(μ2/μ1). ``None`` when both are zero (no fluid: no hull is implied); a zero added
    mass gives a flat plate, drawn ``thinnest`` thick.
    """
    if mu1 == 0.0 and mu2 == 0.0:
        return None
    a, b = math.sqrt(mu2), math.sqrt(mu1)
    big = max(a, b)
    return (max(a / big, thinnest), max(b / big, thinnest))


def compute_flow(U: float, V: float, Omega: float, aspect: float = 2.0, length_m: float = 1.0) -> dict:
    """The flow round a neutrally buoyant ellipse in water moved by hand.

    Body velocity ``U``, ``V`` [m/s] along the body axes ξ (the long axis for ``aspect > 1``)
    and η, angular velocity ``Omega`` [rad/s]; the ellipse is ``length_m`` long along ξ with
    semi-axis ratio ``aspect``. The fluid's energy and impulse are computed from the flow on
    the hull and, beside them, from the robot's added masses.
    """
    robot = core.Robot.from_ellipse(mass_ratio=0.5, aspect=aspect, alpha=length_m / 2)
    flow = core.hull_flow(robot, U, V, Omega)
    return {
        "robot": robot,
        "flow": flow,
        "energy": flow.kinetic_energy(),
        "energy_added_masses": 0.5 * (robot.mu1 * U**2 + robot.mu2 * V**2 + robot.J_fluid * Omega**2),
        "impulse": flow.impulse(),
        "angular_impulse": flow.angular_impulse(),
    }


def compute_added_mass(mu1: float, mu2: float, M: float = 1.0, m: float = 0.5) -> dict:
    """λ1, λ2, Λ of a robot with added masses ``mu1``, ``mu2`` [kg/m], and the hull they imply."""
    hull = implied_semi_axes(mu1, mu2)
    robot = core.Robot(M=M, m=m, mu1=mu1, mu2=mu2, J_body=0.25, J_fluid=0.1, j=0.02, semi_axes=hull)
    return {
        "robot": robot,
        "lambda1": robot.lambda1,
        "lambda2": robot.lambda2,
        "Lambda": robot.Lambda,
        "hull": hull,
    }


def compute_tumbling(xi0: float, eta0: float, omega: float = 1.0) -> dict:
    """Mean velocity of tumbling (eq. ``V-tumbl``) and a path of 6 periods."""
    robot = core.examples.default_robot()
    gait = core.Tumbling(xi0=xi0, eta0=eta0)
    path = core.exact_trajectory(robot, gait, omega=omega, periods=6, samples=600)
    return {"robot": robot, "gait": gait, "V": gait.mean_velocity(robot, omega), "path": path}


def compute_rail(psi_deg: float, phi_hat: float = 1.2, b1: float = 1.0, omega: float = 1.0) -> dict:
    """Mean velocity of the simplest zigzag on a rail at ``psi_deg`` [deg], closed form and simulated."""
    robot = core.examples.default_robot()
    gait = core.examples.simplest_zigzag(math.radians(psi_deg), phi_hat, b1)
    V = gait.mean_velocity(robot, omega)
    V_sim = core.simulate(robot, gait, omega=omega, periods=1, samples=257).mean_velocity()
    return {"robot": robot, "gait": gait, "V": V, "V_sim": V_sim}


def compute_bessel(phi_hat: float, b1: float = 1.0, psi: float = 0.3, omega: float = 1.0) -> dict:
    """Speed and energy ratio of the simplest zigzag at ``phi_hat`` [rad] (eq. ``V-sin``)."""
    robot = core.examples.default_robot()
    gait = core.examples.simplest_zigzag(psi, phi_hat, b1)
    V = gait.mean_velocity(robot, omega)
    # the signed speed along the rail's swimming direction (sin psi, cos psi)
    direction = np.array([math.sin(psi), math.cos(psi)])
    along = float(V @ direction)
    # the curve of the picture: the same closed form over 0 <= phi_hat <= PHI_HAT_MAX, signed
    # as the picture plots it (positive for small phi_hat whatever the sign of Lambda)
    curve_phi = np.linspace(0, PHI_HAT_MAX, 400)
    Vc = core.zigzag_mean_velocity(robot.Lambda, omega, psi, curve_phi, None, {1: b1})
    curve = np.sign(robot.Lambda) * (direction @ Vc)
    return {
        "robot": robot,
        "gait": gait,
        "V": V,
        "along": along,
        "speed": float(np.hypot(*V)),
        "energy_ratio": gait.energy_ratio(robot),
        "optimum": core.examples.simplest_optimum(),
        "omega": omega,
        "b1": b1,
        "curve": (curve_phi, curve),
    }


def compute_epsilon(log10_eps: float, psi: float = 0.3, omega: float = 1.0) -> dict:
    """Example 5: φ̂ = b1 = ε; simulated speed and the linear law ½ω|Λ|ε²."""
    eps = 10.0**log10_eps
    robot = core.examples.default_robot()
    gait = core.examples.simplest_zigzag(psi, eps, eps)
    sim = float(np.hypot(*core.simulate(robot, gait, omega=omega, periods=1, samples=257).mean_velocity()))
    lin = float(np.hypot(*core.examples.linear_mean_velocity(robot.Lambda, omega, psi, eps, eps)))
    return {
        "robot": robot,
        "eps": eps,
        "speed_sim": sim,
        "speed_linear": lin,
        "exact": float(np.hypot(*gait.mean_velocity(robot, omega))),
    }


def compute_engineering(frequency_hz: float, amplitude_cm: float, length_m: float = 1.0) -> dict:
    """Tumbling speed of the neutrally buoyant 1:2 ellipse in water, and whether its actuator fits.

    The actuator is the default disc of :meth:`Robot.from_ellipse` (radius a third of the
    half-width); on a tumbling orbit of radius ``A`` it passes the narrow direction of the body,
    so its disc stays inside only if ``A + r <= beta``.
    """
    robot = core.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=length_m / 2)
    alpha, beta = robot.semi_axes
    r = math.sqrt(2.0 * robot.j / robot.m)  # the actuator disc: j = m r^2 / 2
    A = amplitude_cm / 100.0
    omega = 2 * math.pi * frequency_hz
    gait = core.Tumbling(xi0=0.0, eta0=A)
    V = gait.mean_velocity(robot, omega)
    return {
        "robot": robot,
        "omega": omega,
        "A": A,
        "r": r,
        "alpha": alpha,
        "beta": beta,
        "speed": float(np.hypot(*V)),
        "fits": A + r <= beta,
        "tip_speed": omega * alpha,
    }  # the body turns at -omega: tips at omega*alpha


def compute_smooth_start_k(k: float, phi_hat: float = 2.0, zeta_hat: float = 0.5, psi: float = 0.4) -> dict:
    """Example 3's smooth start with odd ``k``: corrected and printed ``WJ``, and simulation."""
    kk = int(round(k))
    if kk != k or kk < 3 or kk % 2 == 0:
        raise ValueError(f"k must be an odd integer >= 3, got {k!r}")
    robot = core.examples.default_robot()
    gait = core.SmoothStart(psi=psi, phi_hat=phi_hat, zeta_hat=zeta_hat, k=kk)
    direction = np.array([math.sin(psi), math.cos(psi)])
    corrected = float(gait.mean_velocity(robot) @ direction)
    printed = core.examples.smooth_start_speed_as_printed(robot.Lambda, 1.0, phi_hat, zeta_hat, kk)
    sim = float(core.simulate(robot, gait, periods=1, samples=257).mean_velocity() @ direction)
    return {"k": kk, "corrected": corrected, "printed": printed, "simulated": sim}


DRAG_PERIODS = 60  #: periods the drag widget follows from rest


def compute_drag(c_xi: float, c_eta: float, periods: int = DRAG_PERIODS) -> dict:
    """Beyond the paper: Example 2's fastest simplest zigzag with a linear drag on the hull.

    The body angle is held to the gait's (``steer="angle"``, see :mod:`saucer_edu.core.drag`);
    the speed of each period from rest, and that of the periodic state reached after long times.
    """
    robot = core.examples.default_robot()
    gait = core.examples.simplest_zigzag(0.3, core.examples.simplest_optimum().phi_hat, 1.0)
    drag = core.LinearDrag(xi=c_xi, eta=c_eta)
    per = core.mean_velocity_per_period(robot, gait, 1.0, drag, periods)
    steady = float(np.hypot(*core.steady_mean_velocity(robot, gait, 1.0, drag))) if c_xi + c_eta > 0 else None
    return {
        "robot": robot,
        "gait": gait,
        "drag": drag,
        "speeds": np.hypot(per[:, 0], per[:, 1]),
        "steady": steady,
        "ideal": float(np.hypot(*gait.mean_velocity(robot))),
    }


# ---------------------------------------------------------------------------------------
# the widgets
# ---------------------------------------------------------------------------------------
def _arrow(ax, v, color, label):
    ax.annotate("", xy=v, xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color=color, lw=2.5))
    ax.plot([], [], color=color, lw=2.5, label=label)


def flow(U: float = 1.0, V: float = 0.0, Omega: float = 0.0, aspect: float = 2.0) -> LectureWidget:
    """Notebook 0: move and turn the ellipse by hand; see the streamlines and the fluid's energy."""

    def draw(res, fig):
        ax1, ax2 = fig.subplots(1, 2)
        plots.flow_field(res["flow"], ax=ax1, frame="lab", n=121)
        ax1.set_title("seen from the lab", fontsize="medium")
        plots.flow_field(res["flow"], ax=ax2, frame="body", n=121)
        ax2.set_title("seen from the body", fontsize="medium")

    def readout(res):
        r, f = res["robot"], res["flow"]
        big = math.hypot(*res["impulse"])
        imp = (_snap(res["impulse"][0], big), _snap(res["impulse"][1], big))
        speed = math.hypot(f.U, f.V)
        lines = [
            f"fluid kinetic energy T = {res['energy'] + 0.0:.4g} J/m (from the flow on the hull); "
            f"½(μ₁U² + μ₂V² + J^fΩ²) = {res['energy_added_masses']:.4g} J/m",
            f"μ₁ = {r.mu1:.4g} kg/m, μ₂ = {r.mu2:.4g} kg/m, J^f = {r.J_fluid:.4g} kg m; "
            f"fluid impulse ({imp[0] + 0.0:.4g}, {imp[1] + 0.0:.4g}) kg/s per m",
        ]
        if speed > 0 and math.hypot(*imp) > 0:
            lines.append(
                f"the body moves at {math.degrees(math.atan2(f.V, f.U)):.0f}° to ξ, "
                f"the fluid's impulse points at {math.degrees(math.atan2(imp[1], imp[0])):.0f}°"
            )
        if res["energy"] == 0.0:
            lines.append("no fluid moves")
        return "\n".join(lines)

    return LectureWidget(
        "Move and turn the ellipse: the fluid it moves (1 m long, in water)",
        [
            Slider("U", "U [m/s] (along ξ)", -1.0, 1.0, 0.05, U),
            Slider("V", "V [m/s] (along η)", -1.0, 1.0, 0.05, V),
            Slider("Omega", "Ω [rad/s]", -3.0, 3.0, 0.1, Omega),
            Slider("aspect", "aspect α/β", 1.0, 4.0, 0.1, aspect),
        ],
        compute_flow,
        draw,
        readout,
        figsize=(10.0, 4.0),
        key="flow",
    )


def added_mass(mu1: float = 0.5, mu2: float = 2.0) -> LectureWidget:
    """Notebook 1: the added masses set Λ; equal added masses (a circle) give Λ = 0."""

    def draw(res, fig):
        grid = fig.add_gridspec(1, 2, width_ratios=(3.2, 1))
        ax = fig.add_subplot(grid[0])
        robot = res["robot"] if res["hull"] is not None else res["robot"].set(semi_axes=(1.0, 1.0))
        plots.robot_diagram(robot, ax=ax)
        ax.set_title(
            "the hull these added masses imply"
            if res["hull"] is not None
            else "no fluid: no hull is implied (drawn round)",
            fontsize=9,
        )
        bars = fig.add_subplot(grid[1])
        vals = [res["lambda1"], res["lambda2"], res["Lambda"]]
        bars.bar(
            [0, 1, 2], vals, color=[plots.PALETTE["body"], plots.PALETTE["body"], plots.PALETTE["actuator"]]
        )
        bars.axhline(0, color="#999", lw=0.8)
        bars.set_xticks([0, 1, 2], ["λ₁", "λ₂", "Λ"])
        bars.set(ylim=(-0.35, 0.55), ylabel="λ₁, λ₂, Λ [dimensionless]")
        bars.text(
            2,
            res["Lambda"] + (0.03 if res["Lambda"] >= 0 else -0.03),
            f"{res['Lambda']:+.3f}",
            ha="center",
            va="bottom" if res["Lambda"] >= 0 else "top",
            fontsize=8,
        )
        bars.grid(alpha=0.3, axis="y")

    def readout(res):
        a, b = res["hull"] or (1.0, 1.0)
        mu1, mu2 = res["robot"].mu1, res["robot"].mu2
        shape = (
            "no fluid"
            if res["hull"] is None
            else "a circle"
            if a == b
            else f"a flat plate along {'ξ' if mu1 == 0 else 'η'}"
            if min(mu1, mu2) == 0
            else f"long along {'ξ' if a > b else 'η'}, aspect {max(a, b) / min(a, b):.3g} : 1"
        )
        return (
            f"λ1 = {res['lambda1']:.4f}, λ2 = {res['lambda2']:.4f}, "
            f"Λ = λ2 − λ1 = {res['Lambda']:+.4f}; hull: {shape}"
            + ("  (no swimming: Λ = 0)" if res["Lambda"] == 0 else "")
        )

    return LectureWidget(
        "Added masses, the hull they imply, and Λ (M = 1, m = 0.5)",
        [
            Slider("mu1", "μ₁ (along ξ)", 0.0, 3.0, 0.05, mu1),
            Slider("mu2", "μ₂ (along η)", 0.0, 3.0, 0.05, mu2),
        ],
        compute_added_mass,
        draw,
        readout,
        figsize=(7.0, 3.8),
        key="added_mass",
    )


def tumbling(xi0: float = 0.4, eta0: float = -0.25) -> LectureWidget:
    """Notebook 2: tumbling swims along ωΛ(η0, ξ0)."""

    def draw(res, fig):
        ax = fig.add_subplot()
        p = res["path"]
        ax.plot(p.X, p.Y, color=plots.PALETTE["trail"], lw=1.5, label="path, 6 periods")
        _arrow(ax, 30 * res["V"], plots.PALETTE["mean"], "30 × V̄* = 30 ωΛ(η₀, ξ₀)")
        g = res["gait"]
        _arrow(ax, (g.xi0, g.eta0), plots.PALETTE["actuator"], "(ξ₀, η₀)")
        ax.plot([0], [0], "ko", ms=4)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set(xlabel="X [dimensionless]", ylabel="Y [dimensionless]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")

    def readout(res):
        V = res["V"]
        return (
            f"V̄* = ({V[0]:+.4f}, {V[1]:+.4f}), heading {math.degrees(math.atan2(V[1], V[0])):.0f}°, "
            f"speed {np.hypot(*V):.4f} (Λ = {res['robot'].Lambda:.4f}, ω = 1)"
        )

    return LectureWidget(
        "Tumbling: where does the robot go from offset (ξ₀, η₀)?",
        [Slider("xi0", "ξ₀", -1.0, 1.0, 0.05, xi0), Slider("eta0", "η₀", -1.0, 1.0, 0.05, eta0)],
        compute_tumbling,
        draw,
        readout,
        key="tumbling",
    )


def rail(psi_deg: float = 30.0) -> LectureWidget:
    """Notebook 3: with sine terms only, the rail slope ψ alone sets the direction."""

    def draw(res, fig):
        ax = fig.add_subplot()
        psi = res["gait"].psi
        ax.plot(
            [-math.cos(psi), math.cos(psi)],
            [-math.sin(psi), math.sin(psi)],
            color=plots.PALETTE["trail"],
            lw=5,
            alpha=0.6,
            label="rail (body at φ = 0)",
        )
        _arrow(ax, 10 * res["V"], plots.PALETTE["mean"], "10 × V̄* (closed form)")
        ax.plot(*(10 * res["V_sim"]), "o", color=plots.PALETTE["actuator"], label="10 × V̄ simulated")
        ax.set(
            aspect="equal",
            xlim=(-1.2, 1.2),
            ylim=(-1.2, 1.2),
            xlabel="X [dimensionless]",
            ylabel="Y [dimensionless]",
        )
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower left")

    def readout(res):
        scale = math.hypot(*res["V"])
        V = [_snap(x, scale) for x in res["V"]]
        Vs = [_snap(x, scale) for x in res["V_sim"]]
        return (
            f"ψ = {math.degrees(res['gait'].psi):.0f}°: V̄* = ({V[0]:+.5f}, {V[1]:+.5f}), heading "
            f"{math.degrees(math.atan2(V[1], V[0])):.1f}°; simulated ({Vs[0]:+.5f}, {Vs[1]:+.5f})"
        )

    return LectureWidget(
        "Zigzag on a rail at slope ψ: ζ_τ = sin τ, φ = 1.2 sin τ",
        [Slider("psi_deg", "ψ [deg]", -180.0, 180.0, 5.0, psi_deg)],
        compute_rail,
        draw,
        readout,
        figsize=(4.6, 4.0),
        key="rail",
    )


#: Largest body swing of the notebook 4 widget [rad]: just past the questions' 4.5 (the second
#: lobe of J1, a reversed swimmer); beyond pi the body already swings past a half turn each way.
PHI_HAT_MAX = 4.6


def bessel(phi_hat: float = 1.0) -> LectureWidget:
    """Notebook 4: the simplest zigzag's speed ω|Λ|b1 J1(φ̂), its optimum and its reversal."""

    def draw(res, fig):
        ax = fig.add_subplot()
        ax.plot(*res["curve"], color=plots.PALETTE["body"], lw=2, label="ω|Λ|b₁ J₁(φ̂)")
        opt = res["optimum"]
        ax.axvline(opt.phi_hat, color="k", ls=":", lw=1, label=f"optimum φ̂* = {opt.phi_hat:.4f}")
        ax.plot(
            [res["gait"].phi_hat],
            [-res["along"] if res["robot"].Lambda < 0 else res["along"]],
            "o",
            color=plots.PALETTE["actuator"],
            ms=9,
            label="this gait",
        )
        ax.axhline(0, color="#999", lw=0.8)
        ax.axvspan(
            math.pi, PHI_HAT_MAX, color="#ddd", alpha=0.5, lw=0, label="φ̂ > π: swings past a half turn"
        )
        ax.set(xlabel="φ̂ [rad]", ylabel="signed mean speed [dimensionless, ω = 1]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")

    def readout(res):
        backwards = res["along"] * res["robot"].Lambda < 0
        over = (
            " — past a half turn each way: it rocks over, no longer a gentle zigzag"
            if res["gait"].phi_hat > math.pi
            else ""
        )
        swing = math.degrees(res["gait"].phi_hat)
        return (
            f"φ̂ = {res['gait'].phi_hat:.3f} rad (body swings ±{swing:.0f}°{over}): "
            f"speed {res['speed']:.5f}{' — reversed' if backwards else ''}, "
            f"energy ratio {res['energy_ratio']:.4g}"
        )

    return LectureWidget(
        "Example 2: the simplest zigzag's speed against its rocking φ̂",
        [Slider("phi_hat", "φ̂ [rad]", 0.0, PHI_HAT_MAX, 0.01, phi_hat)],
        compute_bessel,
        draw,
        readout,
        key="bessel",
    )


def epsilon(log10_eps: float = -1.0) -> LectureWidget:
    """Notebook 5: φ̂ = b1 = ε; the simulated speed on the ε² line."""

    def draw(res, fig):
        ax = fig.add_subplot()
        e = np.logspace(-3, 0, 50)
        k = 0.5 * abs(res["robot"].Lambda)
        ax.loglog(e, k * e**2, color=plots.PALETTE["body"], lw=2, label="½ω|Λ|ε² (linear law)")
        ax.loglog(
            [res["eps"]], [res["speed_sim"]], "o", color=plots.PALETTE["actuator"], ms=9, label="simulated"
        )
        ax.set(xlabel="ε = φ̂ = b₁ [dimensionless]", ylabel="mean speed [dimensionless, ω = 1]")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="upper left")

    def readout(res):
        return (
            f"ε = {res['eps']:.4g}: simulated {res['speed_sim']:.4e}, ½ω|Λ|ε² = "
            f"{res['speed_linear']:.4e} (ratio {res['speed_sim'] / res['speed_linear']:.4f})"
        )

    return LectureWidget(
        "Example 5: speed against the amplitude ε = φ̂ = b₁",
        [Slider("log10_eps", "log₁₀ ε", -3.0, 0.0, 0.05, log10_eps)],
        compute_epsilon,
        draw,
        readout,
        key="epsilon",
    )


def engineering(frequency_hz: float = 1.0, amplitude_cm: float = 10.0) -> LectureWidget:
    """Notebook 6: a 1 m tumbling robot in water: speed, and does the actuator fit?"""

    def draw(res, fig):
        from matplotlib.patches import Circle, Ellipse

        ax = fig.add_subplot()
        a, b, A, r = res["alpha"], res["beta"], res["A"], res["r"]
        ax.add_patch(Ellipse((0, 0), 2 * a, 2 * b, fc="#e8f1f8", ec=plots.PALETTE["body"], lw=2))
        ax.add_patch(Circle((0, 0), A, fill=False, ls="--", ec=plots.PALETTE["actuator"]))
        ax.add_patch(Circle((0, A), r, fc=plots.PALETTE["actuator"], alpha=0.8))
        ax.set(aspect="equal", xlim=(-0.6, 0.6), ylim=(-0.4, 0.4), xlabel="ξ [m]", ylabel="η [m]")
        ax.set_title("in the body: orbit (dashed) and actuator disc", fontsize=9)
        ax.grid(alpha=0.3)

    def readout(res):
        fit = (
            "fits"
            if res["fits"]
            else f"does NOT fit: disc edge at {100 * (res['A'] + res['r']):.1f} cm > β = "
            f"{100 * res['beta']:.1f} cm"
        )
        return (
            f"speed {100 * res['speed']:.1f} cm/s; actuator disc (r = {100 * res['r']:.1f} cm) "
            f"{fit}\nbody tips move at {res['tip_speed']:.2f} m/s "
            f"({res['tip_speed'] / res['speed']:.0f}× the swimming speed)"
        )

    return LectureWidget(
        "Example 6: a 1 m × 0.5 m robot tumbling in water",
        [
            Slider("frequency_hz", "f [Hz]", 0.1, 5.0, 0.1, frequency_hz),
            Slider("amplitude_cm", "A [cm]", 1.0, 30.0, 0.5, amplitude_cm),
        ],
        compute_engineering,
        draw,
        readout,
        figsize=(5.2, 3.6),
        key="engineering",
    )


def smooth_start_k(k: float = 3) -> LectureWidget:
    """Notebook 7: erratum E11 — printed J1 − Jk against the corrected J1 − (−1)^((k−1)/2) Jk."""

    def draw(res, fig):
        ax = fig.add_subplot()
        names = ["simulated", "corrected WJ", "printed WJ"]
        vals = [res["simulated"], res["corrected"], res["printed"]]
        ax.bar(names, vals, color=[plots.PALETTE["trail"], plots.PALETTE["body"], plots.PALETTE["actuator"]])
        ax.axhline(0, color="#999", lw=0.8)
        ax.set(ylabel="mean velocity along (sin ψ, cos ψ) [dimensionless]", title=f"k = {res['k']}")
        ax.grid(alpha=0.3, axis="y")

    def readout(res):
        # the simulation agrees with the corrected form to ~1e-16; 1e-12 separates right from wrong
        miss = res["printed"] - res["simulated"]
        ok = abs(miss) <= 1e-12
        off = "off by less than 1e-12" if ok else f"off by {miss:+.1e}"
        return (
            f"k = {res['k']}: simulated {res['simulated']:+.6f}, corrected {res['corrected']:+.6f}, "
            f"printed {res['printed']:+.6f} ({off}) — the print is "
            f"{'right' if ok else 'wrong'} for this k"
        )

    return LectureWidget(
        "Erratum E11: for which k is the printed WJ right?",
        [Slider("k", "k (odd)", 3, 11, 2, k)],
        compute_smooth_start_k,
        draw,
        readout,
        figsize=(5.2, 3.4),
        key="smooth_start_k",
    )


def drag(c_xi: float = 0.0, c_eta: float = 0.0) -> LectureWidget:
    """Notebooks 5 and 6 (beyond the paper): speed per period with a linear drag."""

    def draw(res, fig):
        ax = fig.add_subplot()
        k = np.arange(1, res["speeds"].size + 1)
        ax.plot(k, res["speeds"], "o-", ms=3, color=plots.PALETTE["actuator"], label="speed over each period")
        ax.axhline(res["ideal"], color=plots.PALETTE["body"], ls="--", label="ideal fluid")
        if res["steady"] is not None:
            ax.axhline(res["steady"], color="#555", ls=":", label="after long times")
        ax.set(xlabel="period number [dimensionless]", ylabel="speed [dimensionless]", ylim=(0, None))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")

    def readout(res):
        s = res["speeds"]
        if res["steady"] is None:
            return f"no drag: the ideal speed {res['ideal']:.4f} in every period"
        # with c_ξ = c_η the speed decays to round-off (~1e-17): print 0, not its digits
        last = _snap(s[-1], float(np.max(s)))
        return (
            f"c_ξ = {res['drag'].xi:g}, c_η = {res['drag'].eta:g}: speed {s[0]:.4f} in period 1, "
            f"{last:.3g} in period {s.size}\nafter long times {res['steady']:.4f} "
            f"(ideal fluid {res['ideal']:.4f})"
        )

    return LectureWidget(
        "Beyond the paper: a linear drag on the hull",
        [Slider("c_xi", "c_ξ", 0.0, 0.5, 0.01, c_xi), Slider("c_eta", "c_η", 0.0, 0.5, 0.01, c_eta)],
        compute_drag,
        draw,
        readout,
        key="drag",
    )


#: Every lecture widget, by name (the ``key`` its snapshot carries).
BY_NAME: Mapping[str, Callable[..., LectureWidget]] = {
    "flow": flow,
    "added_mass": added_mass,
    "tumbling": tumbling,
    "rail": rail,
    "bessel": bessel,
    "epsilon": epsilon,
    "engineering": engineering,
    "smooth_start_k": smooth_start_k,
    "drag": drag,
}

#: The widget of each lecture notebook, by notebook number.
BY_LECTURE: Mapping[int, Callable[..., LectureWidget]] = {
    0: flow,
    1: added_mass,
    2: tumbling,
    3: rail,
    4: bessel,
    5: epsilon,
    6: engineering,
    7: smooth_start_k,
}
