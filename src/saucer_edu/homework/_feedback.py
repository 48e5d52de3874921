"""Feedback objects and the diagnosis of a numeric answer against a reference.

The diagnosis never reports the reference value: it says *how* an answer is wrong (sign,
a factor of 2, a units slip such as Hz for rad/s or cm for m, swapped components, close but
outside the tolerance) so that the student can find the mistake.
"""

from __future__ import annotations

import html
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

#: Status of an answer. "correct" is the only passing one.
STATUSES = (
    "correct", "unanswered", "invalid", "trap", "sign", "swapped", "factor", "units", "close",
    "direction", "magnitude", "constraint", "wrong",
)

_ICONS = {"correct": "✅", "unanswered": "⏳", "close": "🟡", "invalid": "⚠️"}
_COLOURS = {"correct": "#1b7f3b", "unanswered": "#555555", "close": "#a66f00", "invalid": "#a66f00"}


@dataclass(frozen=True)
class Feedback:
    """The verdict of :func:`saucer_edu.homework.check` on one answer.

    Attributes
    ----------
    question : str
        Question id, e.g. ``"hw1.q3"``.
    status : str
        One of :data:`STATUSES`; ``"correct"`` passes.
    message : str
        What is right or wrong, in words; never contains the reference answer.
    """

    question: str
    status: str
    message: str

    @property
    def correct(self) -> bool:
        """True when the answer passes."""
        return self.status == "correct"

    def __bool__(self) -> bool:
        return self.correct

    @property
    def icon(self) -> str:
        return _ICONS.get(self.status, "❌")

    def __str__(self) -> str:
        return f"{self.icon} {self.question}: {self.message}"

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        colour = _COLOURS.get(self.status, "#b3261e")
        return (
            f'<div class="saucer-feedback" data-status="{self.status}" '
            f'style="border-left:4px solid {colour};padding:4px 10px;margin:4px 0;'
            f'font-size:1.05em"><b>{self.icon} {html.escape(self.question)}</b>: '
            f"{html.escape(self.message)}</div>"
        )


# ---------------------------------------------------------------------------------------
# Factors that betray a typical slip
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Factor:
    """A multiplicative slip: the answer equals ``value`` times the reference."""

    value: float
    status: str
    message: str


_2PI = 2.0 * math.pi

#: Named groups of factors; a question lists the groups it tests (default: all).
FACTOR_GROUPS: dict[str, tuple[Factor, ...]] = {
    "2": (
        Factor(2.0, "factor", "Off by a factor of 2: your value is twice the expected one."),
        Factor(0.5, "factor", "Off by a factor of 2: your value is half the expected one."),
    ),
    "2pi": (
        Factor(_2PI, "units", "Off by a factor of 2π (your value is 2π times too large). A units "
               "slip between frequency f [Hz] and angular frequency ω = 2πf [rad/s]?"),
        Factor(1 / _2PI, "units", "Off by a factor of 2π (your value is 2π times too small). A units "
               "slip between frequency f [Hz] and angular frequency ω = 2πf [rad/s]?"),
    ),
    "pi": (
        Factor(math.pi, "factor", "Off by a factor of π (your value is π times too large)."),
        Factor(1 / math.pi, "factor", "Off by a factor of π (your value is π times too small)."),
    ),
    "100": (
        Factor(100.0, "units", "Off by a factor of 100 — centimetres instead of metres? "
               "Give the answer in the units the question asks for."),
        Factor(0.01, "units", "Off by a factor of 1/100 — metres where centimetres were "
               "expected, or a length taken in cm? Check the units."),
    ),
    "1000": (
        Factor(1000.0, "units", "Off by a factor of 1000 — millimetres or grams instead of "
               "metres or kilograms?"),
        Factor(0.001, "units", "Off by a factor of 1/1000 — a unit prefix (milli-, kilo-) slip?"),
    ),
    "deg": (
        Factor(180 / math.pi, "units", "Off by a factor of 180/π — degrees instead of radians?"),
        Factor(math.pi / 180, "units", "Off by a factor of π/180 — radians where degrees were "
               "expected?"),
    ),
    "60": (
        Factor(60.0, "units", "Off by a factor of 60 — minutes and seconds mixed up?"),
        Factor(1 / 60, "units", "Off by a factor of 60 — minutes instead of seconds?"),
    ),
    "3.6": (
        Factor(3.6, "units", "Off by a factor of 3.6 — km/h instead of m/s?"),
        Factor(1 / 3.6, "units", "Off by a factor of 3.6 — m/s where km/h was expected?"),
    ),
}

ALL_FACTORS = tuple(FACTOR_GROUPS)


@dataclass(frozen=True)
class Trap:
    """A specific wrong answer (a known misconception or a misprint of the paper).

    ``value(params)`` gives the wrong answer for the question's parameters; if the student's
    answer matches it within ``rtol`` the ``message`` is shown.
    """

    value: Callable[[dict], object]
    message: str
    rtol: float = 1e-3


# ---------------------------------------------------------------------------------------
# Diagnosis
# ---------------------------------------------------------------------------------------
#: Tolerance used to *recognise* a slip (a factor 2, a sign, ...): looser than the pass
#: tolerance, since an answer with a units slip may also be rounded.
DIAGNOSIS_RTOL = 1e-2
#: An answer within this relative distance (but outside the pass tolerance) is "close".
CLOSE_RTOL = 5e-2


def _near(a: np.ndarray, b: np.ndarray, rtol: float, atol: float = 0.0) -> bool:
    return bool(np.linalg.norm(a - b) <= atol + rtol * np.linalg.norm(b))


@dataclass(frozen=True)
class Comparison:
    """How to compare an answer with a reference (tolerances, slips to look for, hints)."""

    rtol: float = 1e-3
    atol: float = 0.0
    factors: Sequence[str] = ALL_FACTORS
    swapped: bool = False  #: look for swapped components (two-component vectors)
    vector: bool = False  #: report direction/magnitude separately
    hints: dict[str, str] = field(default_factory=dict)


def diagnose(answer: np.ndarray, reference: np.ndarray, traps: Sequence[tuple[np.ndarray, Trap]],
             how: Comparison) -> tuple[str, str]:
    """Classify ``answer`` against ``reference``; return ``(status, message)``.

    Order: pass; known traps; wrong sign; swapped components; a factor or units slip (with
    or without a sign error); close; for vectors, right direction or right magnitude; wrong.
    """
    a = np.asarray(answer, dtype=float)
    r = np.asarray(reference, dtype=float)
    if _near(a, r, how.rtol, how.atol):
        return "correct", _with_hint("Correct.", how.hints.get("correct"))
    for value, trap in traps:
        if _near(a, np.asarray(value, float), trap.rtol, how.atol):
            return "trap", trap.message
    loose = max(how.rtol, DIAGNOSIS_RTOL)
    if _near(a, -r, loose, how.atol):
        return "sign", _with_hint("The size is right but the sign is wrong.", how.hints.get("sign"))
    if how.swapped and a.shape == (2,) and _near(a[::-1], r, loose, how.atol):
        return "swapped", _with_hint("Both numbers are right but in the wrong order: the x and y "
                                     "components are swapped.", how.hints.get("swapped"))
    for group in how.factors:
        for f in FACTOR_GROUPS[group]:
            for sign, extra in ((1.0, ""), (-1.0, " The sign is wrong too.")):
                if _near(a, sign * f.value * r, loose, how.atol):
                    return f.status, _with_hint(f.message + extra, how.hints.get(group))
    if _near(a, r, CLOSE_RTOL, how.atol):
        return "close", _with_hint(
            f"Close (within {CLOSE_RTOL:.0%}) but not within the {_pct(how.rtol)} tolerance. "
            "Are you using rounded intermediate values or an approximation? Give at least four "
            "significant digits.", how.hints.get("close"))
    if how.vector and a.size >= 2 and np.linalg.norm(r) > 0 and np.linalg.norm(a) > 0:
        na, nr = np.linalg.norm(a), np.linalg.norm(r)
        cos = float(np.dot(a, r) / (na * nr))
        if abs(na - nr) <= loose * nr:
            if abs(cos) < 0.05:
                return "direction", _with_hint(
                    "The magnitude is right but the vector is perpendicular to the expected one.",
                    how.hints.get("direction"))
            return "direction", _with_hint("The magnitude is right but the direction is not.",
                                           how.hints.get("direction"))
        if cos > 1 - loose**2:
            return "magnitude", _with_hint("The direction is right but the magnitude is not.",
                                           how.hints.get("magnitude"))
    return "wrong", _with_hint("Not right yet.", how.hints.get("wrong"))


def _pct(x: float) -> str:
    return f"{x:.0e}" if x < 1e-4 else f"{100 * x:g}%"


def _with_hint(message: str, hint: str | None) -> str:
    return f"{message} Hint: {hint}" if hint else message
