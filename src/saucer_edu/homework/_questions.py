"""The homework questions: what each answer is compared with, and the feedback for slips.

Reference answers are computed here, at check time, from the question parameters in
:mod:`saucer_edu.homework._data` by calling the library (the equations of motion where
possible: :func:`saucer_edu.simulate`), so that they are written down nowhere. Only values the
library cannot produce are stored, encoded.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np
from scipy import optimize, special

from .. import core
from ..core import examples
from . import _codec, _data
from ._feedback import ALL_FACTORS, Comparison, Trap

_GRID = 2.0 * np.pi * np.arange(4096) / 4096  # uniform grid: exact means of trig polynomials


# ---------------------------------------------------------------------------------------
# Parameter helpers
# ---------------------------------------------------------------------------------------
def num(x: object) -> float:
    """A parameter as a float ("2/9" -> 0.222...)."""
    return float(Fraction(x)) if isinstance(x, str) else float(x)


def coeffs(d: Mapping[str, object] | None) -> dict[int, float]:
    return {int(k): num(v) for k, v in (d or {}).items()}


def robot_of(p: Mapping) -> core.Robot:
    if "robot" in p:
        return core.Robot(**p["robot"])
    if "lambdas" in p:
        return core.Robot.from_lambdas(*(num(x) for x in p["lambdas"]))
    return core.Robot.from_ellipse(num(p["mass_ratio"]), num(p["aspect"]), alpha=num(p["alpha"]))


def zigzag_of(p: Mapping) -> core.Zigzag:
    return core.Zigzag(psi=num(p["psi"]), phi_hat=num(p["phi_hat"]), a=coeffs(p.get("a")),
                       b=coeffs(p.get("b")))


def params(question: str) -> dict:
    return _data.PARAMS[question]


def stored(question: str) -> object:
    return _codec.decode(question, _data.ENCODED[question])


def mean_velocity(robot: core.Robot, gait: core.Gait, omega: float) -> np.ndarray:
    """Mean velocity from the equations of motion (one period of :func:`simulate`)."""
    return core.simulate(robot, gait, omega=omega, periods=1, samples=257).mean_velocity()


def speed(robot: core.Robot, gait: core.Gait, omega: float) -> float:
    return float(np.hypot(*mean_velocity(robot, gait, omega)))


# ---------------------------------------------------------------------------------------
# Questions
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Question:
    """One self-checked exercise.

    ``kind`` is "number", "vector", "function" (the answer is a function, evaluated at
    ``samples(params)``) or "design" (the answer is a gait, judged by ``design``).
    """

    id: str
    title: str
    kind: str
    unit: str
    reference: Callable[[dict], object] | None = None
    how: Comparison = field(default_factory=Comparison)
    traps: tuple[Trap, ...] = ()
    evaluate: Callable[[object, dict], np.ndarray] | None = None  # function kind
    design: Callable[[object, dict], tuple[str, str]] | None = None  # design kind
    length: int | None = None  # expected number of components (vector kind)

    @property
    def params(self) -> dict:
        return params(self.id)


QUESTIONS: dict[str, Question] = {}


def _q(*args, **kwargs) -> Question:
    q = Question(*args, **kwargs)
    QUESTIONS[q.id] = q
    return q


# ---- hw1: the robot and Lambda --------------------------------------------------------
def _r1(p: dict) -> core.Robot:
    return robot_of(p)


_q("hw1.q1", "λ₁ of robot R", "number", "",
   lambda p: _r1(p).lambda1,
   Comparison(hints={"wrong": "λ₁ = m/(m + M₁) with M₁ = M + μ₁ (eq. uv0)."}),
   traps=(
       Trap(lambda p: _r1(p).m / (_r1(p).m + _r1(p).M),
            "You left out the fluid: M₁ = M + μ₁ includes the virtual mass μ₁."),
       Trap(lambda p: _r1(p).m / _r1(p).M1,
            "The denominator is m + M₁, the mass of everything that moves (eq. uv0)."),
   ))

_q("hw1.q2", "λ₂ of robot R", "number", "",
   lambda p: _r1(p).lambda2,
   Comparison(hints={"wrong": "λ₂ = m/(m + M₂) with M₂ = M + μ₂."}),
   traps=(
       Trap(lambda p: _r1(p).lambda1,
            "That is λ₁. The paper misprints M₂ ≡ M^b + μ₁ (erratum E1); the second virtual "
            "mass μ₂ belongs in M₂ = M + μ₂."),
       Trap(lambda p: _r1(p).m / (_r1(p).m + _r1(p).M),
            "You left out the fluid: M₂ = M + μ₂ includes the virtual mass μ₂."),
   ))

_q("hw1.q3", "Λ of robot R", "number", "",
   lambda p: _r1(p).Lambda,
   Comparison(hints={"sign": "Λ = λ₂ − λ₁ (eq. XYdot2), in this order.",
                     "wrong": "Λ = λ₂ − λ₁ = m(μ₁ − μ₂)/((m + M₁)(m + M₂)) (eq. Lambda)."}))

_q("hw1.q4", "δ₂ of robot R", "number", "kg/m",
   lambda p: _r1(p).delta2,
   Comparison(hints={"wrong": "δ₂ = λ₂M₂ = mM₂/(m + M₂) (eq. dotphi)."}),
   traps=(Trap(lambda p: _r1(p).lambda2 * _r1(p).M,
               "M₂ = M + μ₂, not M: the fluid's virtual mass counts."),))


def _q5_samples(p: dict) -> list[tuple[float, float]]:
    return [(g, h) for g in p["g"] for h in p["h"] if h != 1.0]


def _q5_reference(p: dict) -> np.ndarray:
    return np.array([core.Robot.from_ellipse(g, h).Lambda for g, h in _q5_samples(p)])


def _call_each(f: object, p: dict) -> np.ndarray:
    return np.array([float(f(g, h)) for g, h in _q5_samples(p)])  # type: ignore[operator]


_q("hw1.q5", "Λ(g, h) of a neutrally buoyant ellipse", "function", "",
   _q5_reference,
   Comparison(factors=("2", "pi"), hints={
       "sign": "Check the order λ₂ − λ₁ and that h = α/β, with μ₁ = ρπβ² the virtual mass along ξ "
               "(the α axis).",
       "wrong": "Write λᵢ = m/(m + M + μᵢ), use M + m = ρπαβ and μ₁ = ρπβ², μ₂ = ρπα², then "
                "express m/(M + m) through g.",
   }),
   traps=(
       Trap(lambda p: np.array([(1 - h) / (1 + h) * g for g, h in _q5_samples(p)]),
            "The mass factor is m/(M + m) = g/(1 + g), not g."),
       Trap(lambda p: np.array([(1 - h) / (1 + h) for _g, h in _q5_samples(p)]),
            "Your Λ does not depend on g: the mass factor m/(M + m) = g/(1 + g) is missing."),
   ),
   evaluate=_call_each)

_q("hw1.q6", "Λ for g = 3/10, h = 3", "number", "",
   lambda p: core.Robot.from_ellipse(num(p["g"]), num(p["h"])).Lambda,
   Comparison(hints={"sign": "For h = α/β > 1 the body is longer along ξ, μ₂ > μ₁ and Λ < 0."}),
   traps=(Trap(lambda p: num(p["g"]) * (1 - num(p["h"])) / (1 + num(p["h"])),
               "The mass factor is m/(M + m) = g/(1 + g), not g."),))


def _q7_reference(p: dict) -> float:
    g, target = num(p["g"]), num(p["Lambda"])
    return optimize.brentq(lambda h: core.Robot.from_ellipse(g, h).Lambda - target, 1.0 + 1e-9,
                           1e3, xtol=1e-14)


_q("hw1.q7", "aspect ratio h for Λ = −1/10 at g = 1/2", "number", "",
   _q7_reference,
   Comparison(factors=("2",), hints={
       "wrong": "Solve g(1 − h)/((1 + g)(1 + h)) = Λ for h.",
   }),
   traps=(Trap(lambda p: 1.0 / _q7_reference(p),
               "That is β/α. The question uses h = α/β, which exceeds 1 when Λ < 0."),))


def _q8_reference(p: dict) -> np.ndarray:
    return np.array(core.kinematics.inertial_displacement(
        _r1(p), num(p["phi"]), num(p["xi"]), num(p["eta"])), dtype=float)


_q("hw1.q8", "inertial displacement X₀ (two components)", "vector", "m",
   _q8_reference,
   Comparison(swapped=True, vector=True, hints={
       "sign": "X₀ = −A(φ)(λ₂ξ, λ₁η): the body recoils against the actuator.",
       "direction": "Rotate (λ₂ξ, λ₁η) by A(φ), the rotation matrix of eq. matrix2.",
   }),
   traps=(
       Trap(lambda p: -np.array(core.kinematics.rotate(num(p["phi"]), _r1(p).lambda1 * num(p["xi"]),
                                                       _r1(p).lambda2 * num(p["eta"]))),
            "λ₂ multiplies ξ and λ₁ multiplies η in eq. XYdot1 (the other way round than you "
            "might guess)."),
       Trap(lambda p: -np.array([_r1(p).lambda2 * num(p["xi"]), _r1(p).lambda1 * num(p["eta"])]),
            "That is X₀ in body axes; the question asks for lab axes: apply A(φ)."),
   ),
   length=2)


# ---- hw2: zigzag ----------------------------------------------------------------------
def _hw2_W_numeric(p: dict) -> np.ndarray:
    """(W1, W2) as the averages <zeta_tau cos phi>, <zeta_tau sin phi> (eq. V-final)."""
    g = zigzag_of(p)
    zt, ph = g.zeta_tau(_GRID), g.phi(_GRID)
    return np.array([np.mean(zt * np.cos(ph)), np.mean(zt * np.sin(ph))])


def _hw2_W_all_terms(p: dict) -> np.ndarray:
    ph = num(p["phi_hat"])
    return np.array([sum(c * special.jv(n, ph) for n, c in coeffs(p.get("a")).items()),
                     sum(c * special.jv(n, ph) for n, c in coeffs(p.get("b")).items())])


def _q1_hw2(p: dict) -> np.ndarray:
    return mean_velocity(robot_of(p), zigzag_of(p), num(p["omega"]))


def _q1_hw2_linear(p: dict) -> np.ndarray:
    r = robot_of(p)
    return examples.linear_mean_velocity(r.Lambda, num(p["omega"]), num(p["psi"]),
                                         num(p["phi_hat"]), coeffs(p["b"])[1])


_q("hw2.q1", "mean velocity of the simplest zigzag (two components)", "vector", "",
   _q1_hw2,
   Comparison(swapped=True, vector=True, hints={
       "sign": "Λ < 0 for this robot; V̄* = ωΛb₁J₁(φ̂)(sin ψ, cos ψ) (eq. V-sin).",
       "swapped": "The direction is (sin ψ, cos ψ), not (cos ψ, sin ψ).",
       "wrong": "V̄* = ωΛb₁J₁(φ̂)(sin ψ, cos ψ) (eq. V-sin), with J₁ from scipy.special.j1.",
   }),
   traps=(Trap(_q1_hw2_linear, "That is the small-angle formula of Example 4; φ̂ = 1.2 is not "
               "small, use the Bessel function J₁(φ̂)."),),
   length=2)

_q("hw2.q2", "the φ̂ of the fastest simplest zigzag", "number", "rad",
   lambda p: examples.simplest_optimum().phi_hat,
   Comparison(rtol=1e-3, factors=("deg", "2", "pi"), hints={
       "wrong": "Maximise J₁(φ̂): solve J₁'(φ̂) = 0 (scipy.special.jvp) near φ̂ ≈ 2.",
   }))


def _opt_J1(p: dict) -> float:
    return examples.simplest_optimum().J1


_q("hw2.q3", "energy ratio of the fastest simplest zigzag", "number", "",
   lambda p: examples.simplest_optimum().energy_ratio,
   Comparison(factors=("2",), hints={
       "wrong": "⟨|Ṽ*|²⟩/|V̄*|² = 1/(2J₁²) − 1 at the optimum φ̂.",
   }),
   traps=(
       Trap(lambda p: 0.16, "0.16 is the number printed in the paper, and it is a misprint "
            "(erratum E10). Evaluate 1/(2J₁²) − 1 yourself at the optimum."),
       Trap(lambda p: 1 / _opt_J1(p) ** 2 - 1, "Parseval: ⟨sin²τ⟩ = 1/2, so "
            "⟨|V*|²⟩ = ω²Λ²b₁²/2 (eq. energy)."),
       Trap(lambda p: 1 / (2 * _opt_J1(p) ** 2), "That is ⟨|V*|²⟩/|V̄*|², the total; subtract the "
            "mean part to get the oscillatory one."),
   ))

_q("hw2.q4", "(W₁, W₂) of gait G", "vector", "",
   _hw2_W_numeric,
   Comparison(swapped=True, factors=("2",), hints={
       "wrong": "W₁ = Σ a₂ₙJ₂ₙ(φ̂) (even cosine terms), W₂ = Σ b₂ₙ₋₁J₂ₙ₋₁(φ̂) (odd sine terms) "
                "(eq. V-final).",
   }),
   traps=(Trap(_hw2_W_all_terms, "Only even a's and odd b's survive the average: odd aₙ and even "
               "bₙ are orthogonal to cos(φ̂ sin τ) and sin(φ̂ sin τ) (eq. Bessel)."),),
   length=2)


def _q5_hw2(p: dict) -> float:
    return core.simulate(robot_of(p), zigzag_of(p), periods=1, samples=2049).energy_ratio()


def _q5_hw2_no_half(p: dict) -> float:
    g = zigzag_of(p)
    W1, W2 = g.W()
    return (2 * g.mean_square_zeta_tau() - W1**2 - W2**2) / (W1**2 + W2**2)


_q("hw2.q5", "energy ratio of gait G", "number", "",
   _q5_hw2,
   Comparison(factors=("2",), hints={
       "wrong": "(Σ(aₙ² + bₙ²)/2 − W₁² − W₂²)/(W₁² + W₂²) (eq. energy, with the bracket).",
   }),
   traps=(Trap(_q5_hw2_no_half, "Parseval: the mean of cos²nτ and sin²nτ is 1/2, so "
               "⟨ζ_τ²⟩ = Σ(aₙ² + bₙ²)/2."),))

_q("hw2.q6", "mean speed of gait G at ω = 3 rad/s", "number", "",
   lambda p: speed(robot_of(p), zigzag_of(p), num(p["omega"])),
   Comparison(hints={"wrong": "|V̄*| = ω|Λ|√(W₁² + W₂²); the direction ψ does not matter."}))


def _zigzag_constraints(gait: object, p: dict) -> tuple[str, str] | None:
    if isinstance(gait, core.Tumbling):
        return "invalid", "This exercise wants a zigzag (no tumbling): build a se.Zigzag."
    if not isinstance(gait, core.Zigzag):
        return "invalid", (f"Expected a gait such as se.Zigzag(psi=..., phi_hat=..., b={{1: ...}}), "
                           f"got {type(gait).__name__}.")
    zmax = float(np.max(np.abs(gait.zeta(_GRID))))
    if zmax > num(p["max_zeta"]) * (1 + 1e-9):
        return "constraint", (f"The actuator travels {zmax:.4g} from the centre, more than the "
                              f"allowed {num(p['max_zeta']):g}: it would leave the body.")
    if abs(gait.phi_hat) > num(p["max_phi_hat"]):
        return "constraint", (f"|φ̂| = {abs(gait.phi_hat):.4g} exceeds the allowed "
                              f"{num(p['max_phi_hat']):g} rad.")
    return None


def _design_velocity(gait: object, p: dict) -> tuple[str, str]:
    bad = _zigzag_constraints(gait, p)
    if bad:
        return bad
    target = np.array([num(x) for x in p["target"]])
    v = mean_velocity(robot_of(p), gait, num(p["omega"]))  # type: ignore[arg-type]
    tol = num(p["rtol"])
    from ._feedback import diagnose

    status, message = diagnose(v, target, (), Comparison(
        rtol=tol, factors=("2", "2pi"), swapped=True, vector=True, hints={
            "sign": "Your robot swims backwards: Λ < 0 here, so flip the sign of b₁ or turn the "
                    "rail by π.",
            "swapped": "Your robot swims along the wrong axis; V̄* ∝ (sin ψ, cos ψ).",
            "direction": "Set the direction with ψ: V̄* ∝ (sin ψ, cos ψ).",
            "magnitude": "Adjust b₁ or φ̂ to change the speed ω|Λ||b₁J₁(φ̂)|.",
            "2pi": "ω is given in rad/s.",
        }))
    if status == "correct":
        return status, ("Correct: the simulated mean velocity of your gait matches the target "
                        "within 1%.")
    return status, "Simulated with your gait: " + message[0].lower() + message[1:]


_q("hw2.q7", "a zigzag with mean velocity (0.06, 0) at ω = 2", "design", "",
   design=_design_velocity)


def _design_efficient(gait: object, p: dict) -> tuple[str, str]:
    bad = _zigzag_constraints(gait, p)
    if bad:
        return bad
    tr = core.simulate(robot_of(p), gait, omega=num(p["omega"]), periods=1, samples=2049)  # type: ignore[arg-type]
    s = float(np.hypot(*tr.mean_velocity()))
    ratio = tr.energy_ratio()
    need_s, need_r = num(p["min_speed"]), num(p["max_energy_ratio"])
    if s < need_s:
        return "wrong", (f"Simulated with your gait: the mean speed is {s:.4g}, below the required "
                         f"{need_s:g}. Increase the amplitude or move φ̂ towards the Bessel maximum.")
    if not ratio <= need_r:
        return "wrong", (f"Simulated with your gait: the energy ratio is {ratio:.4g}, above "
                         f"{need_r:g}. Hint: for a fixed ⟨ζ_τ²⟩, W₂ = Σ b₂ₙ₋₁J₂ₙ₋₁ is largest "
                         "when the bₙ are proportional to the Jₙ(φ̂) (Cauchy–Schwarz).")
    return "correct", (f"Correct: simulated speed {s:.4g} and energy ratio {ratio:.4g} — better "
                       "than the simplest zigzag can do.")


_q("hw2.q8", "an efficient zigzag (energy ratio below 0.45)", "design", "",
   design=_design_efficient)


# ---- hw3: small amplitudes, tumbling, Example 6 --------------------------------------
def _lin_speed(p: dict) -> float:
    r = robot_of(p)
    v = examples.linear_mean_velocity(r.Lambda, num(p["omega"]), num(p["psi"]), num(p["phi_hat"]),
                                      num(p["b1"]))
    return float(np.hypot(*v))


def _exact_speed(p: dict) -> float:
    g = examples.simplest_zigzag(num(p["psi"]), num(p["phi_hat"]), num(p["b1"]))
    return speed(robot_of(p), g, num(p["omega"]))


_q("hw3.q1", "linearised mean speed (Example 4)", "number", "",
   _lin_speed,
   Comparison(rtol=2e-4, hints={"wrong": "|V̄*| ≈ ½ω|Λ|b₁φ̂ (eq. linear-phi)."}),
   traps=(Trap(_exact_speed, "That is the exact (Bessel) speed; the question asks for the "
               "linearised formula of Example 4.", rtol=1e-5),))


def _rel_err(p: dict) -> float:
    x = num(p["phi_hat"])
    r = core.Robot.from_lambdas(0.25, 0.125)  # any robot: the ratio does not depend on it
    exact = speed(r, examples.simplest_zigzag(0.0, x, 1.0), 1.0)
    lin = float(np.hypot(*examples.linear_mean_velocity(r.Lambda, 1.0, 0.0, x, 1.0)))
    return (lin - exact) / exact


_q("hw3.q2", "relative error of the linear law at φ̂ = 0.3", "number", "",
   _rel_err,
   Comparison(rtol=1e-3, hints={"wrong": "(½φ̂ − J₁(φ̂))/J₁(φ̂): the linear law over the exact one, "
                                         "minus one."}),
   traps=(Trap(lambda p: num(p["phi_hat"]) ** 2 / 8, "That is the leading-order estimate φ̂²/8 "
               "from J₁(x) = x/2 − x³/16 + …; the question asks for the exact relative error.",
               rtol=1e-4),))

_q("hw3.q3", "exponent p in |V̄*| ∝ εᵖ with three small parameters", "number", "",
   lambda p: stored("hw3.q3"),
   Comparison(rtol=2e-2, factors=(), hints={"wrong": "Fit the slope of log|V̄*| against log ε for "
                                                     "ε between 10⁻³ and 10⁻²."}),
   traps=(
       Trap(lambda p: 2.0, "That is the exponent with two small parameters (Examples 4 and 5). "
            "Here φ̂, b₁ and Λ are all of order ε.", rtol=2e-2),
       Trap(lambda p: 1.0, "That is the slope when only φ̂ is small (Example 4 with b₁ and Λ "
            "fixed).", rtol=2e-2),
   ))


def _tumbling_of(p: dict) -> core.Tumbling:
    return core.Tumbling(xi0=num(p["xi0"]), eta0=num(p["eta0"]))


_q("hw3.q4", "mean velocity of the tumbling robot (two components)", "vector", "",
   lambda p: mean_velocity(robot_of(p), _tumbling_of(p), num(p["omega"])),
   Comparison(swapped=True, vector=True, hints={
       "swapped": "V* = ωΛ(η₀, ξ₀) (eq. V-tumbl): note the order.",
       "sign": "Λ < 0 for this robot.",
       "wrong": "V* = ωΛ(η₀, ξ₀) (eq. V-tumbl).",
   }),
   length=2)


def _lab_orbit_rate(p: dict) -> float:
    """Mean rate of the actuator's polar angle in the lab, from the gait's own functions."""
    g, w = _tumbling_of(p), num(p["omega"])
    tau = np.linspace(0.0, 2 * np.pi, 2001)
    x, y = core.kinematics.rotate(g.phi(tau), g.xi(tau), g.eta(tau))
    ang = np.unwrap(np.arctan2(y, x))
    return float((ang[-1] - ang[0]) / (2 * np.pi / w))


_q("hw3.q5", "the actuator's orbital angular velocity in the lab", "number", "rad/s",
   _lab_orbit_rate,
   Comparison(factors=("2", "2pi"), hints={
       "sign": "The body turns clockwise, φ = −τ, and the actuator orbits the same way.",
       "2": "In the lab the actuator's orbit adds to the body's own rotation.",
   }),
   traps=(Trap(lambda p: -num(p["omega"]), "−ω is the orbital rate relative to the body, "
               "σ^orb; in the lab the body's rotation −ω adds to it (eq. contr-funct-1)."),))


def _mean_spin(p: dict) -> float:
    tr = core.simulate(robot_of(p), _tumbling_of(p), omega=num(p["omega"]), periods=1, samples=257)
    return float(tr.spin[-1] / tr.duration)


def _mean_spin_no_two(p: dict) -> float:
    r, g, w = robot_of(p), _tumbling_of(p), num(p["omega"])
    nu0 = float(np.mean(g.nu(r, _GRID)))
    return w * (r.J + nu0) / r.j


_q("hw3.q6", "mean actuator spin σ̄ of the tumbling gait", "number", "rad/s",
   _mean_spin,
   Comparison(hints={"wrong": "σ = ω(J + 2ν(τ))/j with ⟨ν⟩ = ν₀ = (ξ₀² + η₀²)δ⁺/2 (eq. V-tumbl)."}),
   traps=(Trap(_mean_spin_no_two, "σ = ω(J + 2ν)/j: the inertia term ν enters twice (eq. "
               "V-tumbl)."),))


def _si_robot(p: dict) -> core.Robot:
    return core.Robot.from_ellipse(num(p["mass_ratio"]), num(p["aspect"]), alpha=num(p["alpha"]))


def _ex6_speed(p: dict) -> float:
    w = 2 * math.pi * num(p["frequency_hz"])
    return speed(_si_robot(p), core.Tumbling(xi0=0.0, eta0=num(p["radius"])), w)


def _ex6_speed_rounded(p: dict) -> float:
    return _ex6_speed(p) * 6.0 / (2 * math.pi)


_q("hw3.q7", "Example 6: speed of the 1 m robot", "number", "m/s",
   _ex6_speed,
   Comparison(hints={"wrong": "|V*| = ω|Λ|A with ω = 2πf and Λ = g(1 − h)/((1 + g)(1 + h))."}),
   traps=(Trap(_ex6_speed_rounded, "You rounded ω to 6 s⁻¹ per hertz as the paper does; use "
               "ω = 2πf (erratum E14)."),))


def _ex6_time(p: dict) -> float:
    w = 2 * math.pi * num(p["frequency_hz"])
    g = examples.simplest_zigzag(0.0, examples.simplest_optimum().phi_hat, num(p["b1"]))
    return num(p["distance"]) / speed(_si_robot(p), g, w)


def _ex6_time_tumbling(p: dict) -> float:
    return _ex6_time(p) * examples.simplest_optimum().J1


_q("hw3.q8", "Example 6: time to swim 10 m with the optimal zigzag", "number", "s",
   _ex6_time,
   Comparison(hints={"wrong": "t = distance/|V̄*| with |V̄*| = ω|Λ|b₁J₁(φ̂*), φ̂* ≈ 1.84."}),
   traps=(Trap(_ex6_time_tumbling, "That time uses the tumbling speed ω|Λ|b₁; the zigzag is "
               "slower by the factor J₁(φ̂*)."),))


def _ex6_frequency(p: dict) -> float:
    per_omega = speed(_si_robot(p), core.Tumbling(xi0=0.0, eta0=num(p["radius"])), 1.0)
    return num(p["speed"]) / per_omega / (2 * math.pi)


_q("hw3.q9", "Example 6: frequency for 0.5 m/s", "number", "Hz",
   _ex6_frequency,
   Comparison(hints={"2pi": "The question asks for f in Hz; ω = 2πf is in rad/s.",
                     "wrong": "Solve ω|Λ|A = V for ω, then f = ω/(2π)."}))


def reference(question: str) -> object:
    """The reference answer of a numeric question (for tests and instructors)."""
    q = QUESTIONS[question]
    if q.reference is None:
        raise ValueError(f"{question} is a design question: it has no single reference answer")
    return q.reference(q.params)


__all__ = ["ALL_FACTORS", "QUESTIONS", "Question", "reference"]
