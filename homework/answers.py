"""Reference answers and modelled mistakes of the homework: the maintainer's side of the checker.

This module lives in the repository next to ``build.py`` and is **not installed**: the installed
checker holds only salted hashes of rounded values (``saucer_edu.homework._table``), which
``build.py`` writes from what this module computes. Each reference is computed from the
question's parameters by the library, with the equations of motion (``simulate``) wherever the
answer is a property of the motion. Each modelled mistake is the answer a student gets with one
typical slip (a sign, a factor of 2, degrees for radians, the wrong Bessel order, J for J′, ζ
for ζ_τ, |Λ| for Λ, a misprint of the paper, a unit), computed the same way with that slip.

    answers = compute("hw2.q1")        # Answers(reference, mistakes={label: Target, ...})
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize, special

from saucer_edu import core
from saucer_edu.core import examples
from saucer_edu.homework import _data, _feedback
from saucer_edu.homework._questions import QUESTIONS, num, robot_of

_GRID = 2.0 * np.pi * np.arange(4096) / 4096


@dataclass(frozen=True)
class Target:
    """A modelled wrong answer and the tolerance [relative] at which it is recognised."""

    value: np.ndarray
    tol: float | None = None  # None: the question's loose tolerance


@dataclass
class Answers:
    reference: np.ndarray
    mistakes: dict[str, Target] = field(default_factory=dict)

    def add(self, label: str, value: object, tol: float | None = None) -> None:
        self.mistakes[label] = Target(np.asarray(value, dtype=float), tol)

    def standard(self, *, sign: bool = True, factors: tuple[str, ...] = ("twice", "half")) -> None:
        """Sign, factors of 2 (each also with the sign wrong)."""
        r = self.reference
        scale = {
            "twice": 2.0,
            "half": 0.5,
            "2pi_big": 2 * math.pi,
            "2pi_small": 1 / (2 * math.pi),
            "cm": 100.0,
            "kmh": 3.6,
            "minutes": 1 / 60,
            "per_minute": 60.0,
            "percent": 100.0,
        }
        if sign:
            self.add("sign", -r)
        for f in factors:
            self.add(f, scale[f] * r)
            if sign:
                self.add(f + "+sign", -scale[f] * r)


_COMPUTE: dict[str, Callable[[dict], Answers]] = {}


def _answers(qid: str):
    def deco(f: Callable[[dict], Answers]) -> Callable[[dict], Answers]:
        _COMPUTE[qid] = f
        return f

    return deco


def compute(question: str) -> Answers:
    """Reference and modelled mistakes of one numeric question."""
    return _COMPUTE[question](_data.PARAMS[question])


def reference(question: str) -> np.ndarray:
    """The reference answer of a numeric question (maintainers and tests only)."""
    return compute(question).reference


def mean_velocity(robot: core.Robot, gait: core.Gait, omega: float) -> np.ndarray:
    """Mean velocity from the equations of motion (one period of :func:`simulate`)."""
    return core.simulate(robot, gait, omega=omega, periods=1, samples=257).mean_velocity()


def speed(robot: core.Robot, gait: core.Gait, omega: float) -> float:
    return float(np.hypot(*mean_velocity(robot, gait, omega)))


def coeffs(d: dict | None) -> dict[int, float]:
    return {int(k): num(v) for k, v in (d or {}).items()}


def zigzag_of(p: dict) -> core.Zigzag:
    return core.Zigzag(
        psi=num(p["psi"]), phi_hat=num(p["phi_hat"]), a=coeffs(p.get("a")), b=coeffs(p.get("b"))
    )


# ---- hw1 --------------------------------------------------------------------------------
def _lam(m: float, *masses: float) -> float:
    return m / (m + sum(masses))


@_answers("hw1.q1")
def _hw1_q1(p: dict) -> Answers:
    r = robot_of(p)
    a = Answers(np.asarray(r.lambda1))
    a.standard()
    a.add("no_fluid", _lam(r.m, r.M))
    a.add("no_actuator", r.m / (r.M + r.mu1))
    a.add("other_axis", r.lambda2)
    return a


@_answers("hw1.q2")
def _hw1_q2(p: dict) -> Answers:
    r = robot_of(p)
    a = Answers(np.asarray(r.lambda2))
    a.standard()
    a.add("misprint", _lam(r.m, r.M, r.mu1))  # M2 = M^b + mu1 as printed (E1)
    a.add("no_fluid", _lam(r.m, r.M))
    return a


@_answers("hw1.q3")
def _hw1_q3(p: dict) -> Answers:
    r = robot_of(p)
    a = Answers(np.asarray(r.Lambda))
    a.standard()
    a.add("zero", r.lambda1 - _lam(r.m, r.M, r.mu1))  # misprinted M2, or no fluid: exactly 0
    return a


@_answers("hw1.q4")
def _hw1_q4(p: dict) -> Answers:
    r = robot_of(p)
    a = Answers(np.asarray(r.delta2))
    a.standard()
    a.add("no_fluid", r.lambda2 * r.M)
    a.add("misprint", _lam(r.m, r.M, r.mu1) * (r.M + r.mu1))
    a.add("lambda_only", r.lambda2)
    return a


def _ellipse_mistakes(a: Answers, g: np.ndarray, h: np.ndarray) -> None:
    a.standard()
    a.add("mass_share", g * (1 - h) / (1 + h))  # g where m/(M + m) belongs
    # virtual masses written without their π (rho beta^2, rho alpha^2), the area with it:
    # in units of rho beta^2, M + m = pi h, mu1 = 1, mu2 = h^2
    share = g / (1 + g)
    a.add("pi", share * (np.pi / (np.pi + h) - np.pi * h / (np.pi * h + 1)))


@_answers("hw1.q5")
def _hw1_q5(p: dict) -> Answers:
    g, h = (np.array(x) for x in zip(*QUESTIONS["hw1.q5"].samples, strict=True))
    a = Answers(np.array([core.Robot.from_ellipse(gi, hi).Lambda for gi, hi in zip(g, h, strict=True)]))
    _ellipse_mistakes(a, g, h)
    return a


@_answers("hw1.q6")
def _hw1_q6(p: dict) -> Answers:
    g, h = num(p["g"]), num(p["h"])
    a = Answers(np.asarray(core.Robot.from_ellipse(g, h).Lambda))
    _ellipse_mistakes(a, np.asarray(g), np.asarray(h))
    return a


@_answers("hw1.q7")
def _hw1_q7(p: dict) -> Answers:
    g, lam = num(p["g"]), num(p["Lambda"])
    h = optimize.brentq(lambda x: core.Robot.from_ellipse(g, x).Lambda - lam, 1.0 + 1e-9, 1e3)
    a = Answers(np.asarray(h))
    a.standard()
    a.add("reciprocal", 1.0 / h)
    c = abs(lam) / g  # g where m/(M + m) belongs
    a.add("mass_share", (1 + c) / (1 - c))
    return a


@_answers("hw1.q8")
def _hw1_q8(p: dict) -> Answers:
    r, phi, xi, eta = robot_of(p), num(p["phi"]), num(p["xi"]), num(p["eta"])

    def x0(angle: float, u: float, v: float) -> np.ndarray:
        return -np.array(core.kinematics.rotate(angle, u, v), dtype=float)

    ref = np.array(core.kinematics.inertial_displacement(r, phi, xi, eta), dtype=float)
    a = Answers(ref)
    a.standard()
    a.add("swapped", ref[::-1])
    a.add("lambdas_swapped", x0(phi, r.lambda1 * xi, r.lambda2 * eta))
    a.add("body_axes", -np.array([r.lambda2 * xi, r.lambda1 * eta]))
    a.add("rotation_back", x0(-phi, r.lambda2 * xi, r.lambda1 * eta))
    a.add("deg", x0(math.radians(phi), r.lambda2 * xi, r.lambda1 * eta))  # calculator in degrees
    a.add("deg_fed", x0(math.degrees(phi), r.lambda2 * xi, r.lambda1 * eta))  # degrees into cos
    return a


# ---- hw2 --------------------------------------------------------------------------------
def _simplest(
    psi: float,
    phi_hat: float,
    b1: float,
    lam: float,
    w: float,
    *,
    order: int = 1,
    derivative: bool = False,
    deg: str = "",
) -> np.ndarray:
    """ωΛb₁J(φ̂)(sin ψ, cos ψ) with one slip: the Bessel order, J′ for J, angles in degrees.

    ``deg``: "mode"/"fed" for ψ (a calculator in degrees; degrees fed to numpy), "phi_mode" /
    "phi_fed" for the rocking amplitude φ̂ inside the Bessel function.
    """
    if deg == "mode":
        psi = math.radians(psi)
    elif deg == "fed":
        psi = math.degrees(psi)
    elif deg == "phi_mode":
        phi_hat = math.radians(phi_hat)
    elif deg == "phi_fed":
        phi_hat = math.degrees(phi_hat)
    j = special.jvp(order, phi_hat) if derivative else special.jv(order, phi_hat)
    return w * lam * b1 * j * np.array([math.sin(psi), math.cos(psi)])


@_answers("hw2.q1")
def _hw2_q1(p: dict) -> Answers:
    r, psi, ph, b1, w = robot_of(p), num(p["psi"]), num(p["phi_hat"]), coeffs(p["b"])[1], num(p["omega"])
    ref = mean_velocity(r, zigzag_of(p), w)
    a = Answers(ref)
    a.standard()
    a.mistakes["abs_Lambda"] = a.mistakes["sign"]  # |Λ| for Λ gives exactly the sign slip
    a.add("swapped", ref[::-1])
    a.add("small_angle", examples.linear_mean_velocity(r.Lambda, w, psi, ph, b1))
    for n in (0, 2):
        a.add(f"bessel_order_{n}", _simplest(psi, ph, b1, r.Lambda, w, order=n))
    a.add("bessel_derivative", _simplest(psi, ph, b1, r.Lambda, w, derivative=True))
    a.add("deg", _simplest(psi, ph, b1, r.Lambda, w, deg="mode"))
    a.add("deg_fed", _simplest(psi, ph, b1, r.Lambda, w, deg="fed"))
    a.add("deg_phi_mode", _simplest(psi, ph, b1, r.Lambda, w, deg="phi_mode"))
    a.add("deg_phi_fed", _simplest(psi, ph, b1, r.Lambda, w, deg="phi_fed"))
    # zeta for zeta_tau (erratum E8): zeta~ = b1 sin tau taken literally has a1 = -b1 in zeta_tau
    literal = core.Zigzag(psi=psi, phi_hat=ph, a={1: b1})
    a.add("zeta", mean_velocity(r, literal, w))
    return a


def _first_root(f: Callable[[float], float], lo: float, hi: float) -> float:
    x = np.linspace(lo, hi, 2001)
    y = np.array([f(t) for t in x])
    i = int(np.flatnonzero(np.sign(y[:-1]) != np.sign(y[1:]))[0])
    return optimize.brentq(f, x[i], x[i + 1], xtol=1e-14)


def _phi_star() -> float:
    """First maximum of J₁, found by maximising the simulated speed's closed form J₁."""
    return _first_root(lambda x: special.jvp(1, x), 0.5, 3.0)


# hw2 q2-q3: the smooth start of Example 3 with k = 5 (eqs. solution-form1, WJ). The lectures
# solve Example 2's optimum (J1 alone) and docs/geometry.md tabulates the k = 3 smooth start at
# its optimum; k = 5 is left to the homework. phi = phi_hat cos tau, zeta_tau = zeta_hat (cos tau - cos k tau):
#   <zeta_tau sin phi> = zeta_hat (J1 - (-1)^((k-1)/2) Jk)   (sin(z cos t) = 2 sum (-1)^m J_2m+1 cos(2m+1)t)
#   <zeta_tau cos phi> = 0                                    (cos(z cos t) has even harmonics only)
#   <zeta_tau^2> = zeta_hat^2 (1/2 + 1/2)                     (Parseval)
# so |mean velocity| = omega |Lambda zeta_hat S(phi_hat)| and the energy ratio is 1/S^2 - 1.
def _smooth_speed_factor(phi_hat: float, k: int, sign: float | None = None) -> float:
    """S(φ̂) = J₁(φ̂) − sign·J_k(φ̂); sign defaults to the true (−1)^((k−1)/2) (erratum E11)."""
    s = (-1.0) ** ((k - 1) // 2) if sign is None else sign
    return float(special.j1(phi_hat) - s * special.jv(k, phi_hat))


def _smooth_argmax(k: int, sign: float | None = None) -> float:
    """First maximum of S(φ̂) > 0: the first root of S′ (Jₙ′ from scipy.special.jvp)."""
    s = (-1.0) ** ((k - 1) // 2) if sign is None else sign
    return _first_root(lambda x: special.jvp(1, x) - s * special.jvp(k, x), 0.5, 3.5)


def _smooth_gait(p: dict, phi_hat: float) -> core.SmoothStart:
    return examples.smooth_start(num(p["psi"]), phi_hat, num(p["zeta_hat"]), int(p["k"]))


def _smooth_phi_star(p: dict) -> float:
    """φ̂ of the fastest smooth start, checked against the simulated mean speed.

    The closed form S(φ̂) of eq. WJ (corrected, E11) is compared with :func:`simulate` at the
    maximum, and the vertex of a parabola through simulated speeds at φ̂* and φ̂* ± h must
    lie at φ̂*: the equations of motion, not the closed form, decide where the maximum is.
    """
    k, r, w = int(p["k"]), robot_of(p), num(p["omega"])
    ref = _smooth_argmax(k)
    h = 0.05
    s = [speed(r, _smooth_gait(p, ref + d), w) for d in (-h, 0.0, h)]
    closed = w * abs(r.Lambda * num(p["zeta_hat"]) * _smooth_speed_factor(ref, k))
    assert abs(s[1] - closed) <= 1e-8 * closed, (s[1], closed)
    vertex = ref + h * (s[0] - s[2]) / (2 * (s[0] - 2 * s[1] + s[2]))
    assert abs(vertex - ref) < 1e-3 * h, (vertex, ref)  # O(h^2) of the cubic term
    return ref


@_answers("hw2.q2")
def _hw2_q2(p: dict) -> Answers:
    k = int(p["k"])
    ref = _smooth_phi_star(p)
    wrong = -((-1.0) ** ((k - 1) // 2))
    a = Answers(np.asarray(ref))
    a.standard(sign=False)
    a.add("deg", math.degrees(ref))
    a.add("in_pi", ref / math.pi)
    a.add("value_not_argument", _smooth_speed_factor(ref, k))  # S(φ̂*) for φ̂*
    # J for J': where the combination vanishes instead of where it peaks
    a.add("zero_not_max", _first_root(lambda x: _smooth_speed_factor(x, k), 1.0, 6.0))
    # the sign in front of J_k (the paper's print is right for k = 5; E11 applied where it is not)
    a.add("sign_Jk", _smooth_argmax(k, wrong))
    a.add("dropped_term", _phi_star())  # J1 alone: Example 2's optimum
    # wrong orders: the k = 3 smooth start (printed and corrected signs), k - 1
    a.add("bessel_order_3p", _smooth_argmax(3, -1.0))
    a.add("bessel_order_3m", _smooth_argmax(3, 1.0))
    a.add("bessel_order_4", _smooth_argmax(4, 1.0))
    # Jn' taken as J(n-1) alone: J0 - (-1)^((k-1)/2) J(k-1) = 0
    s = (-1.0) ** ((k - 1) // 2)
    a.add("derivative_rule", _first_root(lambda x: special.j0(x) - s * special.jv(k - 1, x), 0.5, 4.0))
    return a


@_answers("hw2.q3")
def _hw2_q3(p: dict) -> Answers:
    k, r, w = int(p["k"]), robot_of(p), num(p["omega"])
    ph = _smooth_phi_star(p)
    tr = core.simulate(r, _smooth_gait(p, ph), omega=w, periods=1, samples=2049)
    ref = float(tr.energy_ratio())
    S = _smooth_speed_factor(ph, k)
    assert abs(ref - (1 / S**2 - 1)) < 1e-9 * ref, (ref, 1 / S**2 - 1)  # Parseval, closed form
    a = Answers(np.asarray(ref))
    a.standard(sign=False)
    a.add("no_parseval_half", 2 / S**2 - 1)  # <cos^2> taken as 1
    a.add("one_harmonic", 1 / (2 * S**2) - 1)  # <zeta_tau^2> of one harmonic (Example 2's)
    a.add("total", 1 / S**2)
    a.add("inverse", 1 / ref)
    # eq. energy as printed (E4): omega^2 Lambda^2 multiplies only the first term
    lam2 = (w * r.Lambda) ** 2
    a.add(
        "misprint",
        (lam2 * num(p["zeta_hat"]) ** 2 - (num(p["zeta_hat"]) * S) ** 2)
        / (lam2 * (num(p["zeta_hat"]) * S) ** 2),
    )
    wrong = -((-1.0) ** ((k - 1) // 2))
    a.add("sign_Jk", 1 / _smooth_speed_factor(_smooth_argmax(k, wrong), k, wrong) ** 2 - 1)
    p1 = _phi_star()
    a.add("dropped_term", 1 / float(special.j1(p1)) ** 2 - 1)
    a.add("simplest_phi", 1 / _smooth_speed_factor(p1, k) ** 2 - 1)  # Example 2's φ̂ reused
    a.add("example2", 1 / (2 * float(special.j1(p1)) ** 2) - 1)  # Example 2's ratio copied
    x3 = _smooth_argmax(3, -1.0)
    a.add("bessel_order_3", 1 / _smooth_speed_factor(x3, 3, -1.0) ** 2 - 1)
    x3m = _smooth_argmax(3, 1.0)  # J1 - J3 at its maximum
    a.add("bessel_order_3m", 1 / _smooth_speed_factor(x3m, 3, 1.0) ** 2 - 1)
    a.add("bessel_order_3m_at", 1 / _smooth_speed_factor(ph, 3, 1.0) ** 2 - 1)  # at φ̂* itself
    x4 = _smooth_argmax(4, 1.0)
    a.add("bessel_order_4", 1 / _smooth_speed_factor(x4, 4, 1.0) ** 2 - 1)
    return a


def _W(p: dict, *, keep: Callable[[str, int], bool], source: str = "zeta_tau") -> np.ndarray:
    """(W₁, W₂) = (Σ aₙJₙ, Σ bₙJₙ) over the kept terms, from ζ_τ's (or, slip, ζ's) coefficients."""
    ph, a, b = num(p["phi_hat"]), coeffs(p.get("a")), coeffs(p.get("b"))
    if source == "zeta":  # zeta = Σ (aₙ sin nτ − bₙ cos nτ)/n: its own cosine/sine coefficients
        a, b = {n: -c / n for n, c in b.items()}, {n: c / n for n, c in a.items()}
    return np.array(
        [
            sum(c * special.jv(n, ph) for n, c in a.items() if keep("a", n)),
            sum(c * special.jv(n, ph) for n, c in b.items() if keep("b", n)),
        ]
    )


def _surviving(kind: str, n: int) -> bool:
    return n % 2 == (0 if kind == "a" else 1)


@_answers("hw2.q4")
def _hw2_q4(p: dict) -> Answers:
    g = zigzag_of(p)
    zt, ph = g.zeta_tau(_GRID), g.phi(_GRID)
    ref = np.array([np.mean(zt * np.cos(ph)), np.mean(zt * np.sin(ph))])  # the averages of V-final
    a = Answers(ref)
    a.standard()
    a.add("swapped", ref[::-1])
    a.add("all_terms", _W(p, keep=lambda k, n: True))
    a.add("parity", _W(p, keep=lambda k, n: not _surviving(k, n)))
    a.add("zeta", _W(p, keep=_surviving, source="zeta"))
    return a


def _ratio(p: dict, W: np.ndarray, *, half: bool = True, subtract: bool = True) -> float:
    ms = sum(c**2 for c in coeffs(p.get("a")).values()) + sum(c**2 for c in coeffs(p.get("b")).values())
    ms = ms / 2 if half else ms
    w2 = float(W @ W)
    return ((ms - w2) if subtract else ms) / w2


@_answers("hw2.q5")
def _hw2_q5(p: dict) -> Answers:
    ref = core.simulate(robot_of(p), zigzag_of(p), periods=1, samples=2049).energy_ratio()
    W = _W(p, keep=_surviving)
    a = Answers(np.asarray(ref))
    a.standard(sign=False)
    a.add("no_parseval_half", _ratio(p, W, half=False))
    a.add("total", _ratio(p, W, subtract=False))
    a.add("all_terms", _ratio(p, _W(p, keep=lambda k, n: True)))
    # eq. energy as printed (E4): ω²Λ² multiplies only the first term
    r = robot_of(p)
    printed = (_ratio(p, W, subtract=False) * float(W @ W) * r.Lambda**2 - float(W @ W)) / (
        r.Lambda**2 * float(W @ W)
    )
    a.add("misprint", printed)
    return a


@_answers("hw2.q6")
def _hw2_q6(p: dict) -> Answers:
    r, w = robot_of(p), num(p["omega"])
    a = Answers(np.asarray(speed(r, zigzag_of(p), w)))
    a.standard(factors=("twice", "half", "2pi_big", "2pi_small"))
    a.add("omega", a.reference / w)
    a.add("omega_squared", a.reference * w)
    a.add("all_terms", w * abs(r.Lambda) * float(np.hypot(*_W(p, keep=lambda k, n: True))))
    return a


# ---- hw3 --------------------------------------------------------------------------------
@_answers("hw3.q1")
def _hw3_q1(p: dict) -> Answers:
    r, w, psi, ph, b1 = robot_of(p), num(p["omega"]), num(p["psi"]), num(p["phi_hat"]), num(p["b1"])
    lin = float(np.hypot(*examples.linear_mean_velocity(r.Lambda, w, psi, ph, b1)))
    a = Answers(np.asarray(lin))
    a.standard()
    a.add("exact", speed(r, examples.simplest_zigzag(psi, ph, b1), w), tol=1e-5)
    return a


@_answers("hw3.q2")
def _hw3_q2(p: dict) -> Answers:
    x = num(p["phi_hat"])
    r = core.Robot.from_lambdas(0.25, 0.125)  # any robot: the ratio does not depend on it
    exact = speed(r, examples.simplest_zigzag(0.0, x, 1.0), 1.0)
    lin = float(np.hypot(*examples.linear_mean_velocity(r.Lambda, 1.0, 0.0, x, 1.0)))
    a = Answers(np.asarray((lin - exact) / exact))
    a.standard(factors=("twice", "half", "percent"))
    a.add("leading_order", x**2 / 8, tol=1e-4)
    a.add("other_denominator", (lin - exact) / lin, tol=1e-4)
    return a


def _fitted_exponent(p: dict) -> float:
    eps = np.logspace(-3, -2, 5)
    speeds = []
    for e in eps:
        robot = core.Robot.from_ellipse(num(p["mass_ratio"]), 1 + 2 * e)
        speeds.append(speed(robot, examples.simplest_zigzag(0.3, e, e), 1.0))
    return float(np.polyfit(np.log(eps), np.log(speeds), 1)[0])


@_answers("hw3.q3")
def _hw3_q3(p: dict) -> Answers:
    fit = _fitted_exponent(p)
    ref = round(fit)  # the scaling law's integer exponent, from simulated speeds
    assert abs(fit - ref) < 0.02, fit
    a = Answers(np.asarray(float(ref)))
    a.add("sign", -float(ref))
    for k in range(1, ref):
        a.add(f"too_few_{k}", float(k), tol=2e-2)
    return a


def _tumbling_of(p: dict) -> core.Tumbling:
    return core.Tumbling(xi0=num(p["xi0"]), eta0=num(p["eta0"]))


@_answers("hw3.q4")
def _hw3_q4(p: dict) -> Answers:
    r, w = robot_of(p), num(p["omega"])
    ref = mean_velocity(r, _tumbling_of(p), w)
    a = Answers(ref)
    a.standard(factors=("twice", "half", "2pi_big", "2pi_small"))
    a.mistakes["abs_Lambda"] = a.mistakes["sign"]
    a.add("swapped", ref[::-1])
    a.add("omega", ref / w)
    return a


@_answers("hw3.q5")
def _hw3_q5(p: dict) -> Answers:
    g, w = _tumbling_of(p), num(p["omega"])
    tau = np.linspace(0.0, 2 * np.pi, 2001)
    x, y = core.kinematics.rotate(g.phi(tau), g.xi(tau), g.eta(tau))
    ang = np.unwrap(np.arctan2(y, x))
    ref = float((ang[-1] - ang[0]) / (2 * np.pi / w))
    a = Answers(np.asarray(ref))
    a.standard(factors=("2pi_big", "2pi_small"))
    body = float(np.mean(np.diff(np.unwrap(np.arctan2(g.eta(tau), g.xi(tau)))))) / (tau[1] - tau[0]) * w
    a.add("body_frame", body)
    a.add("body_frame+sign", -body)
    return a


@_answers("hw3.q6")
def _hw3_q6(p: dict) -> Answers:
    r, g, w = robot_of(p), _tumbling_of(p), num(p["omega"])
    tr = core.simulate(r, g, omega=w, periods=1, samples=257)
    a = Answers(np.asarray(float(tr.spin[-1] / tr.duration)))
    a.standard()
    rho2 = num(p["xi0"]) ** 2 + num(p["eta0"]) ** 2
    nu0 = rho2 * (r.delta2 + r.delta1) / 2
    a.add("no_two", w * (r.J + nu0) / r.j)
    a.add("nu_no_half", w * (r.J + 2 * 2 * nu0) / r.j)
    a.add("delta_minus", w * (r.J + rho2 * (r.delta2 - r.delta1)) / r.j)
    a.add("no_inertia", w * r.J / r.j)  # the inertia term left out
    a.add("actuator_inertia", w * (r.J_body + r.J_fluid + 2 * nu0) / r.j)  # J^b + J^f for J
    a.add("omega", a.reference / w)
    return a


def _si_robot(p: dict) -> core.Robot:
    return core.Robot.from_ellipse(num(p["mass_ratio"]), num(p["aspect"]), alpha=num(p["alpha"]))


@_answers("hw3.q7")
def _hw3_q7(p: dict) -> Answers:
    r, f, A = _si_robot(p), num(p["frequency_hz"]), num(p["radius"])
    v = speed(r, core.Tumbling(xi0=0.0, eta0=A), 2 * math.pi * f)
    a = Answers(np.asarray(v))
    a.standard(factors=("twice", "half", "2pi_small", "cm", "kmh"))
    a.add("rounded", v * 6.0 / (2 * math.pi))
    g, h = num(p["mass_ratio"]), num(p["aspect"])
    a.add("mass_share", v * abs(g * (1 - h) / (1 + h)) / abs(r.Lambda))
    return a


def _zigzag_time(p: dict, omega: float) -> float:
    g = examples.simplest_zigzag(0.0, _phi_star(), num(p["b1"]))
    return num(p["distance"]) / speed(_si_robot(p), g, omega)


@_answers("hw3.q8")
def _hw3_q8(p: dict) -> Answers:
    f = num(p["frequency_hz"])
    t = _zigzag_time(p, 2 * math.pi * f)
    a = Answers(np.asarray(t))
    a.standard(factors=("twice", "half", "2pi_big", "minutes"))
    tumbling = num(p["distance"]) / speed(
        _si_robot(p), core.Tumbling(xi0=0.0, eta0=num(p["b1"])), 2 * math.pi * f
    )
    a.add("tumbling", tumbling)
    a.add("rounded", t * 2 * math.pi / 6.0)
    return a


@_answers("hw3.q9")
def _hw3_q9(p: dict) -> Answers:
    per_omega = speed(_si_robot(p), core.Tumbling(xi0=0.0, eta0=num(p["radius"])), 1.0)
    f = num(p["speed"]) / per_omega / (2 * math.pi)
    a = Answers(np.asarray(f))
    a.standard(factors=("twice", "half", "2pi_big", "2pi_small", "per_minute"))
    a.add("rounded", f * 2 * math.pi / 6.0)
    return a


# ---------------------------------------------------------------------------------------
# The hashed table
# ---------------------------------------------------------------------------------------
NUMERIC = [q for q in QUESTIONS.values() if q.kind != "design"]


def _label_of(label: str) -> str:
    """Table label: variants of one slip ("bessel_order_2", "deg_fed") share its message."""
    base, _, extra = label.partition("+")
    for prefix in ("bessel_order", "deg", "too_few", "omega"):
        if base.startswith(prefix):
            base = prefix
    return base + ("+" + extra if extra else "")


def same_value_groups(question: str) -> tuple[tuple[str, ...], ...]:
    """Groups of table labels whose modelled wrong answers are one and the same value.

    Naming every slip of such a group is safe (correcting any of them gives the answer);
    labels that are found together without being in one group are a coincidence, and the
    checker then names none of them (:func:`saucer_edu.homework._feedback.explain`).
    """
    ans = compute(question)
    groups: list[tuple[np.ndarray, set[str]]] = []
    for label, t in ans.mistakes.items():
        for value, members in groups:
            if value.shape == t.value.shape and np.allclose(value, t.value, rtol=1e-12, atol=0):
                members.add(_label_of(label))
                break
        else:
            groups.append((t.value, {_label_of(label)}))
    return tuple(tuple(sorted(m)) for _, m in groups if len(m) > 1)


def table_of(question: str) -> tuple[tuple[float, ...], dict[str, tuple[str, ...]]]:
    """(levels, {digest: labels}) of one question, checked for clashes with the reference."""
    q = QUESTIONS[question]
    ans = compute(question)
    items = _feedback.items_of(ans.reference, q.kind)
    entries: dict[str, set[str]] = {}

    def store(label: str, value: np.ndarray, tol: float, part: str | None = None) -> None:
        for i, item in enumerate(_feedback.items_of(value, q.kind)):
            cells = _feedback.cells_near(item, tol) if part is None else _feedback.parts_near(item, tol, part)
            for c in cells:
                entries.setdefault(_feedback.digest(question, tol, i, c), set()).add(label)

    levels = {q.rtol, _feedback.CLOSE_RTOL}
    store("ref", ans.reference, q.rtol)
    store("close", ans.reference, _feedback.CLOSE_RTOL)
    if q.kind == "vector":
        levels.add(q.loose)
        for part in ("mag", "dir"):
            store("ref_loose", ans.reference, q.loose, part)
    rn = float(np.linalg.norm(ans.reference))
    for label, t in ans.mistakes.items():
        # never wider than a fifth of the mistake's distance from the reference: an answer a
        # little off the reference is "close", not a slip that happens to lie near it
        dist = float(np.linalg.norm(t.value - ans.reference)) / rn
        tol = min(t.tol or q.loose, float(f"{dist / 5:.0e}"))
        levels.add(tol)
        store(_label_of(label), t.value, tol)
    table = {k: tuple(sorted(v)) for k, v in sorted(entries.items())}
    lv = tuple(sorted(levels))
    # no modelled mistake may pass, and the reference may not look like a mistake
    for label, t in ans.mistakes.items():
        found = set()
        for tol in lv:
            found |= _feedback.lookup(table, question, tol, _feedback.items_of(t.value, q.kind))
        if "ref" in found:
            raise AssertionError(f"{question}: mistake {label!r} passes as correct")
    found = set()
    for tol in lv:
        found |= _feedback.lookup(table, question, tol, items)
    if found - {"ref", "close"}:
        raise AssertionError(f"{question}: the reference looks like {found - {'ref', 'close'}}")
    return lv, table


def render_table() -> str:
    """The text of ``src/saucer_edu/homework/_table.py``."""
    lines = [
        '"""Salted hashes of the rounded reference answers and modelled mistakes (generated).',
        "",
        "Written by ``python homework/build.py`` from ``homework/answers.py``; do not edit.",
        "See :mod:`saucer_edu.homework._feedback` for how a value becomes a hash.",
        '"""',
        "",
        "LEVELS: dict[str, tuple[float, ...]] = {",
    ]
    tables = {q.id: table_of(q.id) for q in NUMERIC}
    for qid, (lv, _) in tables.items():
        lines.append(f"    {qid!r}: {lv!r},")
    lines += [
        "}",
        "",
        "#: Labels that stand for one and the same wrong value (all are named).",
        "SAME: dict[str, tuple[tuple[str, ...], ...]] = {",
    ]
    for qid in tables:
        groups = same_value_groups(qid)
        if groups:
            lines.append(f"    {qid!r}: {groups!r},")
    lines += ["}", "", "TABLE: dict[str, dict[str, tuple[str, ...]]] = {"]
    for qid, (_, table) in tables.items():
        lines.append(f"    {qid!r}: {{")
        for k, v in table.items():
            lines.append(f"        {k!r}: {v!r},")
        lines.append("    },")
    lines.append("}")
    return "\n".join(lines) + "\n"
