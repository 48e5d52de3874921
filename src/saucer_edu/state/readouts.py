"""Readouts: the texts of the numbers the app shows beside the picture (pure; formatted
here once, so that the app, its tests and the load clients compare the same text)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from .evaluation import Summary
from .registry import PARAMS


@dataclass(frozen=True)
class Readout:
    """One line of the readouts: its CSS key (``saucer-<key>``), label and text.

    ``text(summary)`` gives the number as shown; ``unit(summary)`` the unit after it ("" for
    none). ``when(summary)`` says whether the line is shown at all.
    """

    key: str
    label: str
    text: Callable[[Summary], str]
    unit: Callable[[Summary], str] = lambda s: ""
    when: Callable[[Summary], bool] = lambda s: True


def energy_text(s: Summary) -> str:
    """The energy ratio ⟨|Ṽ*|²⟩/|V̄*|² as shown (∞ without mean motion)."""
    return "∞ (no mean motion)" if not math.isfinite(s.energy_ratio) else f"{s.energy_ratio:.5g}"


def displacement_text(s: Summary) -> str:
    """The displacement per period as shown: its length and direction."""
    unit = f" {s.length_unit}" if s.length_unit else ""
    if s.speed == 0.0:  # the closed form has no mean motion; the quadrature's is round-off
        return f"0{unit} (no mean motion)"
    deg = s.displacement_deg + 0.0
    return f"{s.displacement_length:.6g}{unit} at {deg:.4g}°"


def ke_ratio_text(s: Summary) -> str:
    """The kinetic-energy ratio ⟨T⟩/(½(M+m)|V̄|²) as shown."""
    c = s.kinetic_energy_ratio
    if s.speed == 0.0:  # the closed form has no mean motion (the quadrature's is round-off)
        return "∞ (no mean motion)"
    if math.isnan(c):
        return "not known (quadrature did not converge)"
    return "∞ (no mean motion)" if math.isinf(c) else f"{c:.5g}"


def drag_text(s: Summary) -> str:
    """With drag: the speed over periods 1, 10 and the last, its trend and the steady speed."""
    v = s.drag_speeds
    if v is None:
        return ""
    n = v.size
    near = s.drag_steady is not None and abs(v[-1] - s.drag_steady) <= 1e-3 * max(
        s.drag_steady, 1e-12 * float(v[0])
    )
    trend = "settled" if near else "decaying" if v[-1] < v[-2] else "growing"
    if s.drag_steady is None:
        steady = "none"
    elif s.drag_steady <= 1e-12 * max(float(v[0]), s.speed):  # isotropic drag: round-off
        steady = "0"
    else:
        steady = f"{s.drag_steady:.4g}"
    return f"{v[0]:.4g} (period 1) → {v[9]:.4g} (10) → {v[-1]:.4g} ({n}), {trend}; after long times {steady}"


def velocity_text(s: Summary) -> str:
    """The mean velocity ``(Vx, Vy)`` as shown (no ``-0``)."""
    v = s.mean_velocity + 0.0  # no "-0" on screen
    return f"({v[0]:.6g}, {v[1]:.6g})"


#: The readouts, in the order shown. Parameters with ``readout=True`` follow them.
READOUTS: tuple[Readout, ...] = (
    Readout("mean-speed", "mean speed |V̄*|", lambda s: f"{s.speed:.6g}", lambda s: s.velocity_unit),
    Readout("mean-velocity", "mean velocity", velocity_text, lambda s: s.velocity_unit),
    Readout("mean-direction", "direction", lambda s: f"{s.direction_deg:.5g}", lambda s: "°"),
    Readout("energy-ratio", "energy ratio ⟨|Ṽ*|²⟩/|V̄*|²", energy_text),
    Readout("displacement", "displacement per period", displacement_text),
    # the key (and so the CSS hook saucer-cost-of-transport) is kept for links and tests; the
    # quantity is a kinetic-energy ratio, not an engineer's cost of transport (core.energy)
    Readout("cost-of-transport", "kinetic-energy ratio ⟨T⟩/(½(M+m)|V̄|²)", ke_ratio_text),
    Readout("lambda1-value", "λ₁", lambda s: f"{s.robot.lambda1:.6g}"),
    Readout("lambda2-value", "λ₂", lambda s: f"{s.robot.lambda2:.6g}"),
    Readout("Lambda", "Λ = λ₂ − λ₁", lambda s: f"{s.robot.Lambda:.6g}"),
    Readout("agreement", "closed form vs simulation", lambda s: f"{s.agreement:.2e}", lambda s: "relative"),
    Readout(
        "frequency",
        "frequency f = ω/2π",
        lambda s: f"{s.state.omega / (2 * math.pi):.5g}",
        lambda s: "Hz",
        lambda s: s.state.units == "SI",
    ),
    Readout(
        "drag-speed",
        "with drag: speed over each period",
        drag_text,
        lambda s: s.velocity_unit,
        lambda s: s.drag_speeds is not None,
    ),
)


def readouts(summary: Summary) -> list[tuple[str, str, str, str]]:
    """``[(key, label, text, unit), ...]`` of what the readouts show for ``summary``: the
    lines of :data:`READOUTS`, then the parameters registered with ``readout=True``."""
    rows = [(r.key, r.label, r.text(summary), r.unit(summary)) for r in READOUTS if r.when(summary)]
    si = summary.state.units == "SI"
    rows += [
        (f"{p.name}-value", p.label, p.format(getattr(summary.state, p.name)), p.unit if si else "")
        for p in PARAMS.values()
        if p.readout
    ]
    return rows


def readout_texts(summary: Summary) -> dict[str, str]:
    """``{key: text}`` of :func:`readouts` (what a test or a client compares with)."""
    return {key: text for key, _, text, _ in readouts(summary)}
