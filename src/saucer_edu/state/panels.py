"""The data of the browser-drawn panels: the shape-space panel (:func:`shape_panel`) and the
plots panel's charts (:func:`charts`). Pure: numbers from :mod:`saucer_edu.core`, no widgets
(:class:`~saucer_edu.widgets.charts.ChartsView` draws what :func:`charts` returns)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import core
from .evaluation import Summary
from .readouts import displacement_text, energy_text, ke_ratio_text

PATH_PERIODS = 4  #: periods of the path chart and of the "path PNG" export
SHAPE_GRID = 64  #: cells of the shape-space panel's region along each axis
SHAPE_SAMPLES = 257  #: vertices of the loop sent to the shape-space panel


@dataclass(frozen=True)
class ShapePanel:
    """What the shape-space panel draws for one state (all from :mod:`saucer_edu.core`).

    ``loop`` is one period of :func:`core.shape_space.shape_loop`, uniform in τ from 0 to 2π
    (the panel's dot is at τ = 2π × the animation's fraction of a period); ``region`` is
    :func:`core.shape_space.shape_space_field` on a :data:`SHAPE_GRID` grid. ``message``
    is set instead when the gait has no loop (tumbling).
    """

    loop: core.shape_space.ShapeLoop | None
    region: core.shape_space.ShapeField | None
    psi: float
    displacement: np.ndarray  #: over one period, lab axes [length]
    displacement_text: str
    length_unit: str
    message: str = ""


def shape_panel(summary: Summary) -> ShapePanel:
    """The shape-space panel's data for ``summary`` (a message for gaits without a loop)."""
    s = summary
    disp = displacement_text(s)
    if not isinstance(s.gait, core.Zigzag):
        return ShapePanel(
            None,
            None,
            0.0,
            s.displacement,
            disp,
            s.length_unit,
            message=(
                "Tumbling has no loop in shape space: the body angle φ = −τ winds by −2π every "
                "period and the actuator circles instead of sliding on a rail."
            ),
        )
    loop = core.shape_space.shape_loop(s.gait, SHAPE_SAMPLES)
    region = core.shape_space.shape_space_field(
        s.robot, s.gait, n_phi=SHAPE_GRID, n_zeta=SHAPE_GRID, samples=SHAPE_SAMPLES
    )
    return ShapePanel(loop, region, float(s.gait.psi), s.displacement, disp, s.length_unit)


@dataclass(frozen=True)
class Series:
    """One series of a browser-drawn chart: ``y`` against ``x`` (bars: ``x`` unused)."""

    name: str  #: legend text
    x: np.ndarray
    y: np.ndarray
    style: str = "line"  #: "line", "point" or "bar"
    color: str = "blue"  #: an Okabe-Ito colour name (js/shared/theme.js ``OI``)


@dataclass(frozen=True)
class Chart:
    """One chart of the plots panel, drawn in the browser (:class:`saucer_edu.widgets.charts.ChartsView`).

    ``kind`` is "xy" (lines and points), "bars" (vertical bars, one per category) or
    "hbars" (horizontal bars, one per category, value axis logarithmic when ``log``).
    """

    key: str
    title: str
    xlabel: str
    ylabel: str
    series: tuple[Series, ...]
    kind: str = "xy"
    categories: tuple[str, ...] = ()
    xticks: tuple[tuple[float, str], ...] = ()
    equal: bool = False
    log: bool = False
    note: str = ""


_TAU_TICKS = tuple((k * math.pi / 2, t) for k, t in enumerate(("0", "π/2", "π", "3π/2", "2π")))


def _unit(u: str) -> str:
    return f" [{u}]" if u else " (dimensionless)"


def charts(summary: Summary, samples: int = 240) -> list[Chart]:
    """The plots panel for ``summary``: speed vs φ̂ (zigzag; the path over 4 periods for
    other gaits), the energy split of the active motion, σ(τ) and the whole energy budget.
    Every number comes from :mod:`saucer_edu.core`."""
    s = summary
    si = s.state.units == "SI"
    out: list[Chart] = []
    g = s.gait
    if isinstance(g, core.Zigzag) and not isinstance(g, core.SmoothStart):
        ph = np.linspace(0.0, max(4.0, 1.25 * abs(g.phi_hat)), samples)
        V = core.zigzag_mean_velocity(s.robot.Lambda, s.state.omega, g.psi, ph, g.a, g.b)
        out.append(
            Chart(
                "speed",
                "mean speed vs φ̂ (eq. V-final)",
                "φ̂ [rad]",
                "mean speed |V̄*|" + _unit(s.velocity_unit),
                (
                    Series("|V̄*| (Bessel series)", ph, np.hypot(V[0], V[1])),
                    Series(
                        "this gait", np.array([abs(g.phi_hat)]), np.array([s.speed]), "point", "vermillion"
                    ),
                ),
            )
        )
    else:
        path = core.exact_trajectory(s.robot, g, s.state.omega, periods=PATH_PERIODS, samples=4 * samples + 1)
        out.append(
            Chart(
                "path",
                f"path of the centroid over {PATH_PERIODS} periods",
                "X" + _unit(s.length_unit),
                "Y" + _unit(s.length_unit),
                (
                    Series("centroid path", path.X, path.Y, color="green"),
                    Series("start", path.X[:1], path.Y[:1], "point", "vermillion"),
                ),
                equal=True,
            )
        )
    tr = s.trajectory
    v = tr.mean_velocity()
    mean2 = float(v @ v)
    ratio = s.energy_ratio
    osc2 = (
        mean2 * ratio if math.isfinite(ratio) else float(np.mean(tr.U_star[:-1] ** 2 + tr.V_star[:-1] ** 2))
    )
    vu = "m²/s²" if si else ""
    out.append(
        Chart(
            "energy-split",
            "active motion: mean and oscillating",
            "",
            "|V*|² per unit mass" + _unit(vu),
            (Series("", np.arange(2.0), np.array([mean2, osc2]), "bar", "green"),),
            kind="bars",
            categories=("mean |V̄*|²", "oscillating ⟨|Ṽ*|²⟩"),
            note=f"energy ratio {energy_text(s)}",
        )
    )
    tau = np.linspace(0.0, 2 * math.pi, samples)
    out.append(
        Chart(
            "sigma",
            "actuator spin σ(τ) the gait needs",
            "τ = ωt [rad]",
            "σ" + (" [rad/s]" if si else " [rad per time unit]"),
            (
                Series(
                    "σ(τ)",
                    tau,
                    np.asarray(g.sigma(s.robot, tau, s.state.omega), dtype=float),
                    color="vermillion",
                ),
            ),
            xticks=_TAU_TICKS,
        )
    )
    if s.drag_speeds is not None:
        k = np.arange(1.0, s.drag_speeds.size + 1)
        ends = np.array([1.0, float(s.drag_speeds.size)])
        lines = [
            Series("with drag", k, s.drag_speeds, color="vermillion"),
            Series("ideal fluid", ends, np.full(2, s.speed), color="blue"),
        ]
        if s.drag_steady is not None:
            lines.append(Series("after long times", ends, np.full(2, s.drag_steady), color="green"))
        out.append(
            Chart(
                "drag",
                "with drag (beyond the paper): speed over each period from rest",
                "period number [dimensionless]",
                "speed over the period" + _unit(s.velocity_unit),
                tuple(lines),
                note=f"c_ξ = {s.state.drag_xi:g}, c_η = {s.state.drag_eta:g}; body angle held",
            )
        )
    if s.budget is not None:
        parts = s.budget.parts()
        out.append(
            Chart(
                "energy-budget",
                "whole energy budget: mean kinetic energy",
                "mean kinetic energy" + _unit("J/m" if si else ""),
                "",
                (Series("", np.arange(float(len(parts))), np.array(list(parts.values())), "bar", "blue"),),
                kind="hbars",
                categories=tuple(core.energy.ENERGY_PARTS.values()),
                log=True,
                note=f"kinetic-energy ratio ⟨T⟩/(½(M+m)|V̄|²) {ke_ratio_text(s)}",
            )
        )
    return out
