"""Feedback objects, and answers looked up as salted hashes of rounded values.

No reference answer is stored in the installed package or computed by it. A maintainer script
(``homework/answers.py`` in the repository, not installed) computes every reference and every
modelled wrong answer from the equations of motion, rounds each onto a grid around it, and
writes only salted hashes of the grid cells to :mod:`saucer_edu.homework._table`, each with
the *label* of what it stands for (``"ref"``, ``"sign"``, ``"no_fluid"``, ...). Checking an
answer rounds it onto the same grids, hashes the cells and looks the labels up.

The grids
---------
An answer is a list of *items*: one number, one two-component vector, or the values of a
student's function at fixed sample points. An item is rounded in polar form: its magnitude on
a logarithmic grid (relative steps), its direction as a sign (numbers) or an angle [rad]
(vectors) on a uniform grid. A target with tolerance ``tol`` stores every cell within ``tol``
of it (in ln-magnitude and in angle), on a grid of step ``tol/3``; an answer therefore passes
if it is within ``tol`` of the reference, and may pass up to ``4/3 tol`` away. Exactly zero
(``|x| <= 1e-12``) has a cell of its own.
"""

from __future__ import annotations

import hashlib
import html
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

#: Status of an answer. "correct" is the only passing one.
STATUSES = (
    "correct",
    "unanswered",
    "invalid",
    "trap",
    "misprint",
    "sign",
    "swapped",
    "factor",
    "units",
    "bessel",
    "frame",
    "ambiguous",
    "close",
    "direction",
    "magnitude",
    "constraint",
    "wrong",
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
        What is right or wrong, in words; never contains the reference answer or the formula
        the question asks for.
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
# Tolerances
# ---------------------------------------------------------------------------------------
#: Tolerance used to *recognise* a modelled slip (a factor 2, a sign, ...): looser than the
#: pass tolerance, since an answer with a slip may also be rounded.
DIAGNOSIS_RTOL = 1e-2
#: An answer within this relative distance (but outside the pass tolerance) is "close".
CLOSE_RTOL = 5e-2
#: Grid cells per tolerance: a target stores the cells within ``tol`` on a grid of ``tol/3``.
CELLS_PER_TOL = 3
#: |x| at or below this is the "zero" cell.
ZERO = 1e-12

_SALT = b"saucer_edu.homework/v2"


# ---------------------------------------------------------------------------------------
# Rounding and hashing (shared by the checker and the maintainer script that builds the table)
# ---------------------------------------------------------------------------------------
def items_of(answer: np.ndarray, kind: str) -> list[np.ndarray]:
    """Split an answer array into items: numbers (shape ()) or two-component vectors (shape (2,)).

    ``kind`` is "number" (one item), "vector" (one item of shape (2,)) or "function" (the
    function's values at the sample points, one number each).
    """
    a = np.asarray(answer, dtype=float)
    if kind == "vector":
        return [a.reshape(2)]
    return [np.asarray(x, dtype=float) for x in np.ravel(a)]


def _polar(item: np.ndarray) -> tuple[float, float] | None:
    """(ln magnitude, direction) of an item; None for zero. Direction: ±1 or an angle [rad]."""
    if item.shape == ():
        x = float(item)
        if abs(x) <= ZERO:
            return None
        return math.log(abs(x)), 1.0 if x > 0 else -1.0
    r = float(np.hypot(item[0], item[1]))
    if r <= ZERO:
        return None
    return math.log(r), math.atan2(float(item[1]), float(item[0]))


def _angle_cells(step: float) -> int:
    return math.ceil(2 * math.pi / step)


def cell(item: np.ndarray, tol: float) -> tuple:
    """The grid cell of an item at tolerance ``tol``: ``("0",)``, or (magnitude, direction) cells."""
    polar = _polar(item)
    if polar is None:
        return ("0",)
    step = tol / CELLS_PER_TOL
    k = math.floor(polar[0] / step)
    if item.shape == ():
        return (k, int(polar[1]))
    n = _angle_cells(step)
    return (k, math.floor((polar[1] + math.pi) / (2 * math.pi / n)) % n)


def cells_near(item: np.ndarray, tol: float) -> list[tuple]:
    """Every cell within ``tol`` of an item (maintainer side: what a target stores)."""
    polar = _polar(item)
    if polar is None:
        return [("0",)]
    step = tol / CELLS_PER_TOL
    ks = range(math.floor((polar[0] - tol) / step), math.floor((polar[0] + tol) / step) + 1)
    if item.shape == ():
        return [(k, int(polar[1])) for k in ks]
    n = _angle_cells(step)
    da = 2 * math.pi / n
    lo, hi = math.floor((polar[1] - tol + math.pi) / da), math.floor((polar[1] + tol + math.pi) / da)
    return [(k, d % n) for k in ks for d in range(lo, hi + 1)]


def part_cell(item: np.ndarray, tol: float, part: str) -> tuple:
    """Only the magnitude (``part="mag"``) or the direction (``"dir"``) cell of a vector item."""
    c = cell(item, tol)
    return c if c == ("0",) else (part, c[0] if part == "mag" else c[1])


def parts_near(item: np.ndarray, tol: float, part: str) -> list[tuple]:
    out = {c if c == ("0",) else (part, c[0] if part == "mag" else c[1]) for c in cells_near(item, tol)}
    return sorted(out, key=repr)


def digest(question: str, tol: float, index: int, c: tuple) -> str:
    """Salted hash of one cell of item ``index`` of an answer to ``question``."""
    key = f"{question}|{tol!r}|{index}|{c!r}".encode()
    return hashlib.blake2b(key, key=_SALT, digest_size=6).hexdigest()


def lookup(
    table: dict[str, Sequence[str]],
    question: str,
    tol: float,
    items: Sequence[np.ndarray],
    part: str | None = None,
) -> set[str]:
    """Labels whose stored cells hold every item of the answer, at tolerance ``tol``."""
    found: set[str] | None = None
    for i, item in enumerate(items):
        c = cell(item, tol) if part is None else part_cell(item, tol, part)
        labels = set(table.get(digest(question, tol, i, c), ()))
        found = labels if found is None else found & labels
        if not found:
            return set()
    return found or set()


# ---------------------------------------------------------------------------------------
# Diagnosis from the looked-up labels
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Slip:
    """What a modelled wrong answer means to the student: a status and a message."""

    status: str
    message: str


#: Slips most questions share; a question may override any of them with its own words.
STANDARD: dict[str, Slip] = {
    "sign": Slip("sign", "The size is right but the sign is wrong."),
    "twice": Slip("factor", "Off by a factor of 2: your value is twice the expected one."),
    "half": Slip("factor", "Off by a factor of 2: your value is half the expected one."),
    "swapped": Slip("swapped", "Both components are right but in the wrong order."),
    "2pi_big": Slip(
        "units",
        "Off by a factor of 2π, too large: an angular frequency [rad/s] "
        "where a frequency [Hz] belongs, or the reverse?",
    ),
    "2pi_small": Slip(
        "units",
        "Off by a factor of 2π, too small: a frequency [Hz] taken as an "
        "angular frequency [rad/s], or the reverse?",
    ),
    "deg": Slip(
        "units",
        "This looks like an angle in degrees where radians belong (or the "
        "reverse): numpy's trigonometric and Bessel functions take radians.",
    ),
    "cm": Slip("units", "Off by a factor of 100: centimetres where metres are asked for?"),
    "kmh": Slip("units", "Off by the factor between km/h and m/s: km/h where m/s is asked for?"),
    "minutes": Slip("units", "Off by a factor of 60: minutes where seconds are asked for?"),
    "per_minute": Slip("units", "Off by a factor of 60: per minute where per second (Hz) is asked for?"),
    "percent": Slip(
        "units", "This looks like a percentage: give the plain ratio (a fraction, not per cent)."
    ),
    "bessel_order": Slip(
        "bessel", "A Bessel function of the wrong order: check which order n of Jₙ the term you need carries."
    ),
    "bessel_derivative": Slip(
        "bessel", "J and J′ mixed up: a Bessel function where its derivative belongs, or the reverse."
    ),
    "abs_Lambda": Slip(
        "sign",
        "The sign is wrong: Λ is negative for this robot; did you use |Λ| "
        "(or drop the sign) where Λ itself belongs?",
    ),
    "zeta": Slip(
        "misprint",
        "ζ̃ and ζ̃_τ mixed up: the Fourier coefficients in the velocity "
        "formula are those of the actuator's velocity ζ̃_τ, not of its position ζ̃ "
        "(the paper's Example 2 writes ζ̃ for ζ̃_τ, erratum E8).",
    ),
    "omega": Slip(
        "factor",
        "Your value fits a different ω: check that the frequency the question "
        "gives enters your answer (and with which power).",
    ),
}


def slip_of(label: str, slips: dict[str, Slip]) -> Slip:
    """The slip a label stands for; ``"x+sign"`` is slip x with the sign wrong as well."""
    base, _, extra = label.partition("+")
    s = slips.get(base) or STANDARD.get(base)
    if s is None:
        return Slip("wrong", "Not right yet.")
    if extra == "sign":
        return Slip(s.status, s.message + " The sign is wrong too.")
    return s


#: What to look at again, by the kind of slip: a coincidence names these, never a correction.
_TOPICS = {
    "sign": "the signs",
    "factor": "the factors",
    "units": "the units",
    "bessel": "the Bessel functions",
    "frame": "the axes",
    "misprint": "the paper's formulas against the errata",
    "trap": "the definitions",
    "swapped": "the order of the components",
}

#: The longest message that names a slip (the hint ladder waits for the next try).
MAX_SLIP_MESSAGE = 300


def explain(
    labels: Iterable[str], slips: dict[str, Slip], same: Sequence[Sequence[str]] = ()
) -> tuple[str, str]:
    """(status, message) of an answer that fits the modelled slips ``labels``.

    One slip: its words. Several slips that stand for one and the same wrong value (``same``
    lists such groups of labels, e.g. |Λ| for Λ and a plain sign slip): all of them, since
    correcting either gives the same answer. Several slips with different values that happen
    to lie close together: a *coincidence*. Then no slip is named, because the correction of
    one, applied to the value of another, may land on the answer; the message says that the
    value arises from more than one mistake and what to look at again, without a recipe.
    """
    labels = sorted(set(labels))
    found = [slip_of(x, slips) for x in labels]
    unique = list(dict.fromkeys(found))
    if len(unique) == 1:
        return unique[0].status, unique[0].message
    if any(set(labels) <= set(g) for g in same):
        statuses = {s.status for s in unique}
        status = statuses.pop() if len(statuses) == 1 else "ambiguous"
        body = " ".join(f"({i}) {s.message}" for i, s in enumerate(unique, 1))
        return status, f"Two typical slips give exactly this value: {body}"
    topics = list(dict.fromkeys(_TOPICS.get(s.status, "each step") for s in unique))
    where = ", ".join(topics[:-1]) + (" and " if len(topics) > 1 else "") + topics[-1]
    return "ambiguous", (
        "This value arises from more than one typical mistake, so no single "
        f"correction is safe: check {where} in your working, step by step."
    )


def _pct(x: float) -> str:
    return f"{100 * x:g}%"


def diagnose(
    table: dict[str, Sequence[str]],
    levels: Sequence[float],
    question: str,
    items: Sequence[np.ndarray],
    rtol: float,
    slips: dict[str, Slip],
    same: Sequence[Sequence[str]] = (),
) -> tuple[str, str]:
    """Classify an answer from the hashed table; return ``(status, message)``.

    Order: pass; modelled slips (see :func:`explain`; ``same`` lists the groups of labels that
    stand for one value); close; for vectors, right magnitude or right direction; wrong.
    """
    labels: set[str] = set()
    for tol in levels:
        labels |= lookup(table, question, tol, items)
    if "ref" in labels:
        return "correct", "Correct."
    mistakes = labels - {"close", "ref_loose"}
    if mistakes:
        return explain(mistakes, slips, same)
    if "close" in labels:
        return "close", (
            f"Close (within {_pct(CLOSE_RTOL)}) but not within the {_pct(rtol)} "
            "tolerance. Rounded intermediate values, or an approximation? Give at "
            "least four significant digits."
        )
    if len(items) == 1 and items[0].shape == (2,):
        loose = max(rtol, DIAGNOSIS_RTOL)
        if "ref_loose" in lookup(table, question, loose, items, part="mag"):
            return "direction", "The magnitude is right but the direction is not."
        if "ref_loose" in lookup(table, question, loose, items, part="dir"):
            return "magnitude", "The direction is right but the magnitude is not."
    return "wrong", "Not right yet."
