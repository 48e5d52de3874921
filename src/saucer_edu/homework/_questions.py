"""The homework questions as the checker knows them: kind, tolerance, slips, hint ladder.

Nothing here computes or stores a reference answer. Numeric questions are checked against the
salted hashes of :mod:`saucer_edu.homework._table` (see :mod:`saucer_edu.homework._feedback`);
the two design questions are judged by simulating the student's gait against the targets the
question states. The messages name the *kind* of slip, never the formula a question asks the
student to derive and never a number of the answer.

The hint ladder of a question is shown after repeated wrong tries: first the concept, then the
equation label in the paper, then the step to take.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from .. import core
from . import _data
from ._feedback import DIAGNOSIS_RTOL, Slip

_GRID = 2.0 * np.pi * np.arange(4096) / 4096  # uniform grid: exact means of trig polynomials


def num(x: object) -> float:
    """A parameter as a float ("2/9" -> 0.222...)."""
    return float(Fraction(x)) if isinstance(x, str) else float(x)


def robot_of(p: Mapping) -> core.Robot:
    """The robot a question is about."""
    if "robot" in p:
        return core.Robot(**p["robot"])
    if "lambdas" in p:
        return core.Robot.from_lambdas(*(num(x) for x in p["lambdas"]))
    return core.Robot.from_ellipse(num(p["mass_ratio"]), num(p["aspect"]), alpha=num(p["alpha"]))


@dataclass(frozen=True)
class Ladder:
    """Hints after repeated wrong tries: the concept, the equation label, the step."""

    concept: str
    equation: str
    step: str

    def upto(self, level: int) -> list[str]:
        return [self.concept, self.equation, self.step][: max(0, level)]


@dataclass(frozen=True)
class Question:
    """One self-checked exercise.

    ``kind`` is "number", "vector" (two components), "function" (the answer is a function,
    evaluated at ``samples``) or "design" (the answer is a gait, judged by ``design``).
    ``rtol`` is the pass tolerance; ``slips`` are the question's own words for its modelled
    slips (labels of the hashed table; :data:`~._feedback.STANDARD` supplies the rest).
    """

    id: str
    title: str
    kind: str
    unit: str
    ladder: Ladder
    rtol: float = 1e-3
    slips: dict[str, Slip] = field(default_factory=dict)
    samples: tuple[tuple[float, float], ...] = ()
    design: Callable[[object, dict], tuple[str, str]] | None = None

    @property
    def params(self) -> dict:
        return _data.PARAMS[self.id]

    @property
    def length(self) -> int | None:
        return 2 if self.kind == "vector" else None

    @property
    def loose(self) -> float:
        """Tolerance at which slips are recognised."""
        return max(self.rtol, DIAGNOSIS_RTOL)


QUESTIONS: dict[str, Question] = {}


def _q(*args, **kwargs) -> Question:
    q = Question(*args, **kwargs)
    QUESTIONS[q.id] = q
    return q


S = Slip
_NO_FLUID = S("trap", "You left out the fluid: the body's effective mass includes a virtual mass.")
_PI = S("factor", "A π lost on the way: the ellipse's area and both of its virtual masses carry a factor π.")
_MASS_SHARE = S(
    "trap",
    "The prefactor is not the mass ratio g itself: which share of the total mass does the actuator carry?",
)

# ---- hw1: the robot and Lambda --------------------------------------------------------
_q(
    "hw1.q1",
    "λ₁ of robot R",
    "number",
    "",
    Ladder(
        "λ₁ is the actuator's share of the mass that moves along ξ, fluid included.",
        "Eq. uv0 and the definitions of M₁, M₂ just before eq. matrix1.",
        "Add up everything that moves along ξ (body, its virtual mass for ξ, actuator) and "
        "divide the actuator's mass by it.",
    ),
    slips={
        "no_fluid": _NO_FLUID,
        "no_actuator": S("trap", "The denominator holds everything that moves, the actuator as well."),
        "other_axis": S("trap", "That is λ₂: the virtual mass for motion along ξ is the other one."),
    },
)

_q(
    "hw1.q2",
    "λ₂ of robot R",
    "number",
    "",
    Ladder(
        "λ₂ is λ₁'s twin for motion along η.",
        "Eq. uv0; the paper's definition of M₂ has a misprint (erratum E1).",
        "Decide which virtual mass resists motion along η, then proceed as for λ₁.",
    ),
    slips={
        "misprint": S(
            "misprint",
            "That is λ₁: you followed the paper's misprinted definition "
            "of M₂ (erratum E1). Which virtual mass belongs to motion along η?",
        ),
        "no_fluid": _NO_FLUID,
    },
)

_q(
    "hw1.q3",
    "Λ of robot R",
    "number",
    "",
    Ladder(
        "Λ measures the asymmetry of the two effective masses: a circle has none.",
        "Eq. XYdot2 (and eq. Lambda).",
        "Take the two λ's you computed and combine them in the order of eq. XYdot2.",
    ),
    slips={
        "sign": S("sign", "The size is right but the sign is wrong: check the order of the difference."),
        "zero": S(
            "misprint",
            "A zero Λ means no body could swim. With the paper's misprinted "
            "M₂ (erratum E1), or without the virtual masses, the two λ's coincide.",
        ),
    },
)

_q(
    "hw1.q4",
    "δ₂ of robot R",
    "number",
    "kg/m",
    Ladder(
        "δ₂ is a reduced mass: the actuator against the body with its fluid along η.",
        "Eq. dotphi and the definitions after it.",
        "Multiply λ₂ by the effective mass that belongs with it.",
    ),
    slips={
        "no_fluid": S(
            "trap",
            "Your mass factor leaves out the fluid: the effective mass along η includes its virtual mass.",
        ),
        "misprint": S("misprint", "That is δ₁ (or δ₂ with the paper's misprinted M₂, erratum E1)."),
        "lambda_only": S("trap", "That is λ₂ itself, a pure number; δ₂ is a mass [kg/m]."),
    },
)

_ELLIPSE = Ladder(
    "Λ of a neutrally buoyant ellipse depends only on the mass ratio and the aspect ratio.",
    "Eq. Lambda, with the virtual masses of an ellipse (Example 6).",
    "Write both effective masses with the density and the semi-axes, factor out what they share, "
    "and express the actuator's share of the total mass through g.",
)
_q(
    "hw1.q5",
    "Λ(g, h) of a neutrally buoyant ellipse",
    "function",
    "",
    _ELLIPSE,
    slips={
        "sign": S(
            "sign",
            "The size is right but the sign is wrong: check which virtual mass "
            "goes with which axis, and the order of the difference.",
        ),
        "mass_share": _MASS_SHARE,
        "pi": _PI,
    },
    samples=tuple((g, h) for g in (0.2, 0.5, 1.0, 2.5) for h in (0.4, 1.5, 2.0, 3.5, 6.0)),
)

_q(
    "hw1.q6",
    "Λ for g = 3/10, h = 3",
    "number",
    "",
    _ELLIPSE,
    slips={
        "sign": S(
            "sign",
            "The size is right but the sign is wrong: check which virtual mass "
            "goes with which axis, and the order of the difference.",
        ),
        "mass_share": _MASS_SHARE,
        "pi": _PI,
    },
)

_q(
    "hw1.q7",
    "the aspect ratio h for Λ = −1/10, g = 1/2",
    "number",
    "",
    Ladder(
        "Invert your Λ(g, h): for Λ < 0 the body is longer along ξ.",
        "Eq. Lambda for the ellipse (exercise 5).",
        "Isolate the factor that holds h, then solve the resulting linear equation for h.",
    ),
    slips={
        "reciprocal": S(
            "trap",
            "That is the reciprocal of the aspect ratio asked for (α over "
            "β), or the sign of Λ dropped: both give it.",
        ),
        "mass_share": _MASS_SHARE,
    },
)

_q(
    "hw1.q8",
    "inertial displacement X₀ (two components)",
    "vector",
    "m",
    Ladder(
        "X₀ is the recoil of the body against the actuator, seen in the lab.",
        "Eq. XYdot1, with the rotation matrix of eq. matrix2.",
        "Form the recoil in body axes first, then rotate it into lab axes by the body's angle.",
    ),
    slips={
        "sign": S(
            "sign", "The size is right but the direction is reversed: the body recoils against the actuator."
        ),
        "lambdas_swapped": S(
            "trap",
            "λ₁ and λ₂ swapped: each one goes with the other coordinate than you might guess (eq. XYdot1).",
        ),
        "body_axes": S("frame", "That is X₀ in body axes; the question asks for lab axes."),
        "rotation_back": S("frame", "Rotated the wrong way: the rotation from body to lab axes is by +φ."),
        "deg": S(
            "units",
            "The rotation looks done with the angle in degrees where radians "
            "belong (or the reverse): numpy's cos and sin take radians.",
        ),
    },
)


# ---- hw2: zigzag ----------------------------------------------------------------------
_q(
    "hw2.q1",
    "mean velocity of the simplest zigzag (two components)",
    "vector",
    "",
    Ladder(
        "Only the part of the actuator's motion that keeps step with the rocking propels.",
        "Eq. V-sin (Example 2), a special case of eq. V-final.",
        "Evaluate the Bessel function for the rocking amplitude, multiply by the factors in "
        "front, and point the result along the rail's direction.",
    ),
    slips={
        "small_angle": S(
            "trap",
            "That is the small-angle law of Example 4; here the rocking "
            "amplitude is not small, so keep the Bessel function.",
        ),
        "swapped": S(
            "swapped",
            "Both components are right but in the wrong order: which of sin ψ and cos ψ goes with X?",
        ),
    },
)

_SIGN_JK = S(
    "bessel",
    "A sign slip in the Bessel combination: the sign an odd harmonic carries "
    "in the series of sin(φ̂ cos τ) depends on its order (erratum E11).",
)
_DROPPED = S(
    "trap",
    "That is Example 2's simplest zigzag: the cos kτ part of this gait's "
    "velocity contributes to the mean as well.",
)
_ORDER = S(
    "bessel",
    "A Bessel function of the wrong order: the orders in the combination come "
    "from the harmonics of this gait's ζ̃_τ.",
)
_q(
    "hw2.q2",
    "the φ̂ of the fastest smooth start with k = 5",
    "number",
    "rad",
    Ladder(
        "The mean speed of the smooth start is proportional to a combination of two Bessel "
        "functions of φ̂: find its first maximum.",
        "Eq. WJ (Example 3) and erratum E11; it follows from the averages of eq. V-final with "
        "the series of eq. Bessel.",
        "Differentiate the combination (scipy.special.jvp gives the derivative of each Jₙ) and "
        "find the first root of the derivative with scipy.optimize.brentq, bracketed where the "
        "speed still rises and where it falls.",
    ),
    slips={
        "zero_not_max": S(
            "bessel",
            "J and J′ mixed up: you found where the Bessel combination vanishes, not where it is largest.",
        ),
        "sign_Jk": _SIGN_JK,
        "dropped_term": _DROPPED,
        "bessel_order": _ORDER,
        "derivative_rule": S(
            "bessel",
            "A wrong derivative: Jₙ′ is not Jₙ₋₁ alone (see the "
            "recurrence relations behind scipy.special.jvp).",
        ),
        "value_not_argument": S(
            "trap",
            "That looks like the largest value of the speed's "
            "Bessel factor; the question asks for the φ̂ at which it is "
            "reached.",
        ),
        "in_pi": S("units", "This looks like φ̂ in units of π: give it in radians."),
    },
)

_q(
    "hw2.q3",
    "energy ratio of the fastest smooth start with k = 5",
    "number",
    "",
    Ladder(
        "The energy ratio compares the oscillating part of the velocity with the mean part; "
        "every harmonic of ζ̃_τ counts in its mean square.",
        "Eq. energy with Parseval's equality (erratum E4 on its bracket), and eq. WJ for the mean.",
        "Average the square of ζ̃_τ over a period with Parseval, subtract the square of the "
        "mean, divide by the square of the mean, and evaluate it at the φ̂ of exercise 2.",
    ),
    rtol=2e-4,
    slips={
        "no_parseval_half": S("trap", "Parseval: the mean of a squared cosine over a period is not 1."),
        "one_harmonic": S(
            "trap",
            "Your mean square of ζ̃_τ counts one harmonic only, as for "
            "Example 2's gait: Parseval adds every harmonic of ζ̃_τ.",
        ),
        "total": S(
            "trap",
            "That is the total mean square over the mean square; the question "
            "asks for the oscillating part only.",
        ),
        "inverse": S("trap", "The ratio upside down: the oscillating part goes on top."),
        "misprint": S(
            "misprint",
            "The paper's eq. energy misses a bracket (erratum E4): the "
            "factor in front multiplies the whole difference.",
        ),
        "sign_Jk": _SIGN_JK,
        "dropped_term": _DROPPED,
        "bessel_order": _ORDER,
        "simplest_phi": S(
            "trap",
            "Evaluated at the optimum of Example 2's simplest zigzag: "
            "this gait is fastest at its own φ̂ (exercise 2).",
        ),
        "example2": S(
            "trap", "That is the energy ratio of Example 2's simplest zigzag; this gait has its own."
        ),
    },
)

_G_LADDER = Ladder(
    "Average the actuator's velocity against the rocking: most Fourier terms average out.",
    "Eq. V-final with eq. Bessel (Jacobi–Anger); Parseval for eq. energy.",
    "Expand cos(φ̂ sin τ) and sin(φ̂ sin τ) in Bessel series and keep, term by term, only the "
    "products with a non-zero mean.",
)
_q(
    "hw2.q4",
    "(W₁, W₂) of gait G",
    "vector",
    "",
    _G_LADDER,
    slips={
        "all_terms": S(
            "trap",
            "You kept every Fourier term: only some survive the average "
            "(which parity goes with cosines, which with sines?).",
        ),
        "parity": S(
            "trap",
            "The surviving terms have the other parity: check which n survive "
            "for the cosine and for the sine coefficients.",
        ),
        "swapped": S(
            "swapped",
            "Both components are right but in the wrong order: which coefficients (cosine or sine) make W₁?",
        ),
    },
)

_q(
    "hw2.q5",
    "energy ratio of gait G",
    "number",
    "",
    _G_LADDER,
    slips={
        "no_parseval_half": S("trap", "Parseval: the mean of cos² nτ and of sin² nτ over a period is not 1."),
        "total": S(
            "trap",
            "That is the total mean square over the mean square; the question "
            "asks for the oscillating part only.",
        ),
        "all_terms": S("trap", "Your W₁, W₂ keep every Fourier term: only some survive the average."),
        "misprint": S(
            "misprint",
            "The paper's eq. energy misses a bracket (erratum E4): the "
            "factor in front multiplies the whole difference.",
        ),
    },
)

_q(
    "hw2.q6",
    "mean speed of gait G at ω = 3 rad/s",
    "number",
    "",
    _G_LADDER,
    slips={
        "sign": S("sign", "A speed is a magnitude: it cannot be negative (Λ < 0 here)."),
        "all_terms": S("trap", "Your W₁, W₂ keep every Fourier term: only some survive the average."),
    },
)


def _zigzag_constraints(gait: object, p: dict) -> tuple[str, str] | None:
    if isinstance(gait, core.Tumbling):
        return "invalid", "This exercise wants a zigzag (no tumbling): build a se.Zigzag."
    if not isinstance(gait, core.Zigzag):
        return "invalid", (
            f"Expected a gait such as se.Zigzag(psi=..., phi_hat=..., b={{1: ...}}), "
            f"got {type(gait).__name__}."
        )
    zmax = float(np.max(np.abs(gait.zeta(_GRID))))
    if zmax > num(p["max_zeta"]) * (1 + 1e-9):
        return "constraint", (
            f"The actuator travels {zmax:.4g} from the centre, more than the "
            f"allowed {num(p['max_zeta']):g}: it would leave the body."
        )
    if abs(gait.phi_hat) > num(p["max_phi_hat"]):
        return "constraint", (
            f"|φ̂| = {abs(gait.phi_hat):.4g} exceeds the allowed {num(p['max_phi_hat']):g} rad."
        )
    return None


def _simulate(gait: core.Gait, p: dict, samples: int) -> core.Trajectory:
    return core.simulate(robot_of(p), gait, omega=num(p["omega"]), periods=1, samples=samples)


def _design_velocity(gait: object, p: dict) -> tuple[str, str]:
    bad = _zigzag_constraints(gait, p)
    if bad:
        return bad
    target = np.array([num(x) for x in p["target"]])
    v = _simulate(gait, p, 257).mean_velocity()  # type: ignore[arg-type]
    tol = num(p["rtol"])
    nt = float(np.linalg.norm(target))
    say = "Simulated with your gait: "
    if np.linalg.norm(v - target) <= tol * nt:
        return "correct", (
            f"Correct: the simulated mean velocity of your gait matches the target within {tol:.0%}."
        )
    if np.linalg.norm(v + target) <= DIAGNOSIS_RTOL * nt:
        return "sign", say + (
            "your robot swims backwards. Λ < 0 here: flip the sign of the amplitude, or turn the rail by π."
        )
    if np.linalg.norm(v[::-1] - target) <= DIAGNOSIS_RTOL * nt:
        return "swapped", say + "your robot swims along the wrong axis: the rail slope ψ sets it."
    nv = float(np.linalg.norm(v))
    if nv <= 1e-9 * nt:  # zero up to round-off: its "direction" is noise
        return "wrong", say + (
            "your robot does not swim at all: every term of your gait "
            "averages out over a period. Which terms propel (eq. V-final)?"
        )
    if abs(nv - nt) <= DIAGNOSIS_RTOL * nt:
        return "direction", say + "the speed is right but the direction is not: set it with ψ."
    if nv > 0 and np.dot(v, target) / (nv * nt) > 1 - DIAGNOSIS_RTOL**2:
        more = "faster" if nv < nt else "slower"
        return "magnitude", (say + f"the direction is right; it must swim {more}: adjust the amplitude or φ̂.")
    return "wrong", say + "neither the speed nor the direction is right yet."


_q(
    "hw2.q7",
    "a zigzag with mean velocity (0.06, 0) at ω = 2",
    "design",
    "",
    Ladder(
        "For the simplest zigzag the rail slope sets the direction, the amplitude and φ̂ the speed.",
        "Eq. V-sin (Example 2).",
        "Choose ψ for the direction (mind the sign of Λ), fix an amplitude within the "
        "constraint, then solve for φ̂ with scipy.optimize.brentq.",
    ),
    design=_design_velocity,
)


def _design_efficient(gait: object, p: dict) -> tuple[str, str]:
    bad = _zigzag_constraints(gait, p)
    if bad:
        return bad
    tr = _simulate(gait, p, 2049)  # type: ignore[arg-type]
    s = float(np.hypot(*tr.mean_velocity()))
    ratio = tr.energy_ratio()
    need_s, need_r = num(p["min_speed"]), num(p["max_energy_ratio"])
    if s < need_s:
        return "wrong", (
            f"Simulated with your gait: the mean speed is {s:.4g}, below the required "
            f"{need_s:g}. Increase the amplitude or move φ̂ towards the Bessel maximum."
        )
    if not ratio <= need_r:
        return "wrong", (
            f"Simulated with your gait: the energy ratio is {ratio:.4g}, above "
            f"{need_r:g}. For a fixed mean square of ζ̃_τ, spread it over several "
            "odd sine harmonics."
        )
    return "correct", (
        f"Correct: simulated speed {s:.4g} and energy ratio {ratio:.4g}, better "
        "than the simplest zigzag can do."
    )


_q(
    "hw2.q8",
    "an efficient zigzag (energy ratio below 0.45)",
    "design",
    "",
    Ladder(
        "At a given energy cost, the mean velocity is largest when the gait's harmonics are "
        "matched to the rocking.",
        "Eq. V-final and eq. energy; the Cauchy–Schwarz inequality.",
        "For a fixed mean square of ζ̃_τ, choose the odd sine coefficients proportional to the "
        "Bessel functions of the same order, then scale them to fit the rail.",
    ),
    design=_design_efficient,
)


# ---- hw3: small amplitudes, tumbling, Example 6 --------------------------------------
_q(
    "hw3.q1",
    "linearised mean speed (Example 4)",
    "number",
    "",
    Ladder(
        "For a small rocking amplitude the Bessel function is replaced by its first term.",
        "Eq. linear-phi (Example 4).",
        "Take the exact speed of the simplest zigzag and keep the leading term of the Bessel "
        "function for a small argument.",
    ),
    rtol=2e-4,
    slips={
        "exact": S(
            "trap", "That is the exact (Bessel) speed; the question asks for the linearised law of Example 4."
        ),
        "sign": S("sign", "A speed is a magnitude: it cannot be negative (Λ < 0 here)."),
    },
)

_q(
    "hw3.q2",
    "relative error of the linear law at φ̂ = 0.45",
    "number",
    "",
    Ladder(
        "The relative error compares the linear law with the exact one: every other factor cancels.",
        "Eq. linear-phi against eq. V-sin; erratum E13 on the size of the remainder.",
        "Write both speeds, cancel what they share, and evaluate the remaining ratio with scipy.special.j1.",
    ),
    slips={
        "leading_order": S(
            "trap",
            "That is the leading-order estimate from the series of J₁; "
            "the question asks for the exact relative error.",
        ),
        "other_denominator": S(
            "trap", "Relative to the linear law: the question divides by the exact speed."
        ),
        "sign": S("sign", "The size is right but the sign is wrong: linear minus exact, in that order."),
    },
)

_q(
    "hw3.q3",
    "exponent p in |V̄*| ∝ εᵖ with three small parameters",
    "number",
    "",
    Ladder(
        "Each small quantity that multiplies the speed adds to the exponent.",
        "Eq. linear-phi and eq. Lambda for a nearly circular ellipse (Examples 4–5).",
        "Fit the slope of ln|V̄*| against ln ε from simulated speeds for ε between 10⁻³ and "
        "10⁻², and check it with a scaling argument.",
    ),
    rtol=2e-2,
    slips={
        "too_few": S(
            "trap",
            "That exponent leaves out at least one small quantity: go "
            "through the factors of the mean speed and ask how each scales with ε.",
        ),
        "sign": S("sign", "The size is right but the sign is wrong: the speed vanishes as ε does."),
    },
)

_TUMBLING = Ladder(
    "While the body tumbles, the actuator orbits it: the combination swims straight.",
    "Eqs. contr-funct-1 and V-tumbl.",
    "Write the lab position of the actuator from the gait, and read the velocity or the rate "
    "off the exact solution.",
)
_q(
    "hw3.q4",
    "mean velocity of the tumbling robot (two components)",
    "vector",
    "",
    _TUMBLING,
    slips={
        "swapped": S(
            "swapped",
            "Both components are right but in the wrong order: note "
            "which coordinate of the actuator goes with X in eq. V-tumbl.",
        )
    },
)

_q(
    "hw3.q5",
    "the actuator's orbital angular velocity in the lab",
    "number",
    "rad/s",
    _TUMBLING,
    slips={
        "body_frame": S(
            "frame",
            "That is the orbital rate relative to the body; in the lab "
            "the body's own rotation adds to it (eq. contr-funct-1).",
        ),
        "sign": S("sign", "The size is right but the sign is wrong: which way does the body turn?"),
    },
)

_q(
    "hw3.q6",
    "mean actuator spin σ̄ of the tumbling gait",
    "number",
    "rad/s",
    Ladder(
        "The actuator's spin balances the angular momentum of the tumbling body and fluid.",
        "Eq. V-tumbl (with eq. dotphi).",
        "Average the angular momentum balance over one period: along the orbit the inertia "
        "term keeps a constant mean, so work that mean out first.",
    ),
    slips={
        "no_two": S("trap", "The inertia term enters the spin with a factor you dropped (eq. V-tumbl)."),
        "nu_no_half": S(
            "factor", "Your ⟨ν⟩ is off by a factor of 2: check the mean of the inertia term over a period."
        ),
        "delta_minus": S(
            "trap",
            "δ⁻ where δ⁺ belongs: the mean of the inertia term over an orbit involves the sum of the δ's.",
        ),
        "no_inertia": S(
            "trap",
            "Your spin leaves out the inertia term: the orbiting actuator "
            "adds angular momentum that the spin must balance as well.",
        ),
        "actuator_inertia": S(
            "trap",
            "Your total moment of inertia leaves out a part: the "
            "actuator's own moment of inertia belongs in it too.",
        ),
    },
)

_EX6_CONCEPT = "Example 6 in SI units: a real robot, a real frequency."
_EX6_PAPER = "Example 6 (eqs. V-tumbl, V-sin and eq. Lambda for the ellipse); erratum E14."
_EX6 = Ladder(
    _EX6_CONCEPT,
    _EX6_PAPER,
    "Convert the frequency to an angular frequency, compute Λ of the ellipse, then the speed in m/s.",
)
_EX6_TIME = Ladder(
    _EX6_CONCEPT,
    _EX6_PAPER,
    "Find the zigzag's speed in m/s at its best rocking amplitude, then the time "
    "the distance takes at that speed.",
)
_EX6_FREQUENCY = Ladder(
    _EX6_CONCEPT,
    _EX6_PAPER,
    "The speed grows in proportion to the angular frequency: find the one "
    "that gives the wanted speed, then convert it to hertz.",
)
_q(
    "hw3.q7",
    "Example 6: speed of the 1 m robot",
    "number",
    "m/s",
    _EX6,
    slips={
        "rounded": S(
            "misprint",
            "You rounded the angular frequency per hertz as the paper "
            "does (erratum E14): use the exact conversion.",
        ),
        "sign": S("sign", "A speed is a magnitude: it cannot be negative (Λ < 0 here)."),
        "twice": S(
            "factor", "Off by a factor of 2, too large: the diameter of the orbit where its radius belongs?"
        ),
        "mass_share": _MASS_SHARE,
    },
)

_q(
    "hw3.q8",
    "Example 6: time to swim 10 m with the optimal zigzag",
    "number",
    "s",
    _EX6_TIME,
    slips={
        "tumbling": S(
            "trap",
            "That time uses the tumbling speed; the zigzag at its optimum is slower by a Bessel factor.",
        ),
        "rounded": S(
            "misprint",
            "You rounded the angular frequency per hertz as the paper "
            "does (erratum E14): use the exact conversion.",
        ),
        "sign": S("sign", "A time to cover a distance is positive."),
    },
)

_q(
    "hw3.q9",
    "Example 6: frequency for 0.5 m/s",
    "number",
    "Hz",
    _EX6_FREQUENCY,
    slips={
        "2pi_big": S(
            "units",
            "Off by a factor of 2π, too large: the question asks for f in Hz, "
            "not the angular frequency in rad/s.",
        ),
        "rounded": S(
            "misprint",
            "You rounded the angular frequency per hertz as the paper "
            "does (erratum E14): use the exact conversion.",
        ),
        "sign": S("sign", "A frequency that sets a speed is positive here."),
    },
)


def _design_mission(route: object, p: dict) -> tuple[str, str]:
    """Sail a route on a mission level (:mod:`saucer_edu.core.missions`) and judge it."""
    from ..core import missions

    lvl = missions.level(int(p["level"]))
    if isinstance(route, str):
        try:
            link = missions.parse_link(route)
        except ValueError as e:
            return "invalid", f"This link cannot be read: {e}"
        if link.level.number != lvl.number or link.buoy is not None:
            return "invalid", f"This link is for another course: the exercise is level {lvl.number}."
        legs = list(link.legs)
    elif isinstance(route, list | tuple) and all(isinstance(x, missions.MissionLeg) for x in route):
        legs = list(route)
    else:
        return "invalid", (
            "The answer must be a list of missions.MissionLeg (or a ?mission= link of the app)."
        )
    if not legs:
        return "invalid", "The route has no legs."
    most = int(p["max_legs"])
    if len(legs) > most:
        return "constraint", f"The route has {len(legs)} legs; the exercise allows {most}."
    try:
        v = missions.sail(lvl, legs)
    except ValueError as e:
        return "invalid", f"This route cannot be sailed: {e}"
    if v.passed:
        return "correct", (
            "Correct: sailed with the equations of motion, your route ends in the "
            f"dock, facing its heading, after {v.score.time:.0f} s."
        )
    failed = {c.name: c for c in v.checks if not c.passed}
    say = "Sailed with the equations of motion: "
    if set(failed) == {"heading"}:
        return "direction", say + (
            "the centroid ends in the dock but the body faces the wrong "
            "way. A turn at rest does not move the centroid."
        )
    return "wrong", say + " ".join(c.text for c in failed.values())


_q(
    "hw3.q10",
    "a mission: dock facing the dock's heading (level 4)",
    "design",
    "",
    Ladder(
        "A leg travels in a direction fixed to the body's heading; a turn at rest changes the "
        "heading and leaves the centroid where it is.",
        "Eqs. dotphi and uv0 with the actuator at the centroid; Example 3 (eq. WJ) for the "
        "step of one period.",
        "Find the direction and the length of one period's step from the smooth start's mean "
        "velocity, turn so that it points at the dock, choose the periods and an amplitude "
        "within the stroke limit, then turn to the dock's heading.",
    ),
    design=_design_mission,
)


__all__ = ["QUESTIONS", "Ladder", "Question", "num", "robot_of"]
