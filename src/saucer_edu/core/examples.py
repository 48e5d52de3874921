r"""The paper's Section 4 examples as functions and ready-made presets.

Every formula here is the *corrected* one (the equations of motion are the ground truth);
``docs/errata.md`` lists where the printed forms differ and the tests that show it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from . import _validate as v
from .gaits import ExactGait, SmoothStart, Tumbling, Zigzag
from .robot import Robot

Array = NDArray[np.float64]

# ---------------------------------------------------------------------------------------
# Example 1: four particular classes of zigzag locomotion (eqs. rail-0pi, rail-psi)
# ---------------------------------------------------------------------------------------
EXAMPLE1_CASES = ("psi=0", "psi=pi/2", "W1=0", "W2=0")


def example1_mean_velocity(
    case: str, Lambda: float, omega: float, W1: float = 0.0, W2: float = 0.0, psi: float = 0.0
) -> Array:
    r"""Mean velocity of Example 1's four classes (eqs. ``rail-0pi``, ``rail-psi``) [m/s].

    ========== =================================================================
    ``case``   :math:`\overline{\mathbf V}_*`
    ========== =================================================================
    "psi=0"    :math:`\omega\Lambda(W_1, W_2)` -- rail along :math:`\xi`
    "psi=pi/2" :math:`\omega\Lambda(W_2, -W_1)` -- rail along :math:`\eta`
    "W1=0"     :math:`+\omega\Lambda W_2(\sin\psi, \cos\psi)` -- all :math:`a_n = 0`
    "W2=0"     :math:`+\omega\Lambda W_1(\cos\psi, -\sin\psi)` -- all :math:`b_n = 0`
    ========== =================================================================

    The paper prints the last two with a minus sign (``docs/errata.md``).
    """
    k = v.finite("Lambda", Lambda) * v.positive("omega", omega)
    W1 = v.finite("W1", W1)
    W2 = v.finite("W2", W2)
    psi = v.finite("psi", psi)
    if case == "psi=0":
        return k * np.array([W1, W2])
    if case == "psi=pi/2":
        return k * np.array([W2, -W1])
    if case == "W1=0":
        return k * W2 * np.array([math.sin(psi), math.cos(psi)])
    if case == "W2=0":
        return k * W1 * np.array([math.cos(psi), -math.sin(psi)])
    raise ValueError(f"case must be one of {EXAMPLE1_CASES}, got {case!r}")


def example1_gait(case: str, phi_hat: float, coefficients: dict[int, float], psi: float = 0.0) -> Zigzag:
    r"""A zigzag gait of one of Example 1's classes.

    For "psi=0"/"psi=pi/2" ``coefficients`` are the :math:`b_n` (sine terms; add cosine
    terms by building :class:`Zigzag` directly); for "W1=0" they are the :math:`b_n`, for
    "W2=0" the :math:`a_n`, on a rail at ``psi`` [rad].
    """
    if case == "psi=0":
        return Zigzag(psi=0.0, phi_hat=phi_hat, b=coefficients)
    if case == "psi=pi/2":
        return Zigzag(psi=math.pi / 2, phi_hat=phi_hat, b=coefficients)
    if case == "W1=0":
        return Zigzag(psi=psi, phi_hat=phi_hat, b=coefficients)
    if case == "W2=0":
        return Zigzag(psi=psi, phi_hat=phi_hat, a=coefficients)
    raise ValueError(f"case must be one of {EXAMPLE1_CASES}, got {case!r}")


# ---------------------------------------------------------------------------------------
# Example 2: the simplest zigzag (eqs. V-sin, sigma-sin)
# ---------------------------------------------------------------------------------------
def simplest_zigzag(psi: float, phi_hat: float, b1: float) -> Zigzag:
    r"""Example 2: :math:`\zeta_\tau = b_1\sin\tau` (so :math:`\zeta = -b_1\cos\tau`)."""
    return Zigzag(psi=psi, phi_hat=phi_hat, b={1: b1})


def simplest_sigma(
    robot: Robot, tau: ArrayLike, omega: float, psi: float, phi_hat: float, b1: float
) -> Array:
    r"""Actuator spin of Example 2 in closed form (eq. ``sigma-sin``, corrected) [rad/s].

    With :math:`\zeta_\tau = b_1\sin\tau` and the corrected :math:`\kappa_{1,2}` of
    :meth:`Zigzag.kappas`:

    .. math::
        \frac{2j\sigma}{\omega} = -\hat\varphi\left(2J + \tfrac32\kappa_2 b_1^2\right)\cos\tau
            - \kappa_1 b_1^2\sin 2\tau - \tfrac12\kappa_2 b_1^2\hat\varphi\cos 3\tau
    """
    g = simplest_zigzag(psi, phi_hat, b1)
    k1, k2 = g.kappas(robot)
    t = np.asarray(tau, dtype=float)
    w = v.positive("omega", omega)
    b2 = g.b[1] ** 2
    ph = g.phi_hat
    two_j_sigma = (
        -ph * (2 * robot.J + 1.5 * k2 * b2) * np.cos(t)
        - k1 * b2 * np.sin(2 * t)
        - 0.5 * k2 * b2 * ph * np.cos(3 * t)
    )
    return w * two_j_sigma / (2 * robot.j)


@dataclass(frozen=True)
class Optimum:
    """Where the simplest zigzag is fastest (Example 2)."""

    phi_hat: float  #: first maximum of J_1 [rad]
    J1: float  #: J_1 there, the speed in units of omega |Lambda| b_1 [-]
    energy_ratio: float  #: <|V~*|^2> / |V*|^2 there [-]


def simplest_optimum() -> Optimum:
    r"""First maximum of :math:`J_1(\hat\varphi)`: :math:`\hat\varphi^* = 1.8412\ldots`.

    At it :math:`|\overline{\mathbf V}_*| = 0.5819\,\omega|\Lambda| b_1` and the energy
    ratio :math:`1/(2J_1^2) - 1 = 0.4768` (the paper prints 0.16, see ``docs/errata.md``).
    """
    # Newton on J1'(x) = 0 with J1'' = -J1'/x - (1 - 1/x^2) J1 (Bessel's equation); from
    # 1.84 it converges to round-off in 3 steps (scipy.optimize is not needed for this).
    x = 1.84
    for _ in range(20):
        d1 = float(special.jvp(1, x))
        d2 = -d1 / x - (1.0 - 1.0 / x**2) * float(special.j1(x))
        step = d1 / d2
        x -= step
        if abs(step) < 1e-15:
            break
    j1 = float(special.j1(x))
    return Optimum(phi_hat=float(x), J1=j1, energy_ratio=float(simplest_energy_ratio(x)))


def simplest_energy_ratio(phi_hat: ArrayLike) -> Array:
    r"""Energy ratio of Example 2, :math:`1/(2J_1(\hat\varphi)^2) - 1` [-]."""
    return 0.5 / special.j1(np.asarray(phi_hat, dtype=float)) ** 2 - 1.0


# ---------------------------------------------------------------------------------------
# Example 3: smooth start (eq. WJ)
# ---------------------------------------------------------------------------------------
def smooth_start(psi: float, phi_hat: float, zeta_hat: float, k: int = 3) -> SmoothStart:
    """Example 3: the zigzag that starts from the state of rest (eq. ``rest``)."""
    return SmoothStart(psi=psi, phi_hat=phi_hat, zeta_hat=zeta_hat, k=k)


def smooth_start_speed_as_printed(
    Lambda: float, omega: float, phi_hat: float, zeta_hat: float, k: int
) -> float:
    r"""Eq. ``WJ`` as the paper prints it (a misprint: erratum E11, ``docs/errata.md``).

    .. math:: \omega\Lambda\hat\zeta\,(J_1(\hat\varphi) - J_k(\hat\varphi))

    the signed speed along :math:`(\sin\psi, \cos\psi)`. The equations of motion give
    :math:`J_1 - (-1)^{(k-1)/2} J_k` (:meth:`SmoothStart.mean_velocity`): the print holds
    for :math:`k = 5, 9, 13, \dots` only. Kept for the erratum's lecture widget and its test.

    Parameters
    ----------
    Lambda : float
        :math:`\Lambda = \lambda_2 - \lambda_1`, dimensionless.
    omega : float
        Frequency [rad/s].
    phi_hat : float
        Amplitude of the body angle [rad].
    zeta_hat : float
        Amplitude of the actuator's stroke [m].
    k : int
        Odd harmonic of the smooth start, >= 3.

    Returns
    -------
    float
        The printed signed speed [m/s].
    """
    return float(omega * Lambda * zeta_hat * (special.j1(phi_hat) - special.jv(k, phi_hat)))


def impulsive_start(psi: float, phi_hat: float, zeta_hat: float, k: int = 3) -> Zigzag:
    r"""The impulsive counterpart of :func:`smooth_start`, for side-by-side comparison.

    The same motion a quarter period later, :math:`\tau \to \tau - \pi/2`: then
    :math:`\varphi = \hat\varphi\sin\tau` and
    :math:`\zeta_\tau = \hat\zeta(\sin\tau - (-1)^{(k-1)/2}\sin k\tau)`, so the robot starts
    at :math:`t = 0` with finite body rate and actuator speed (an impulsive start, allowed
    since the total momentum and angular momentum are zero). Same mean velocity.
    """
    k = v.positive_int("k", k)
    if k < 3 or k % 2 == 0:
        raise ValueError(f"k must be an odd integer >= 3, got {k!r}")
    zh = v.finite("zeta_hat", zeta_hat)
    sign = -1.0 if (k - 1) // 2 % 2 else 1.0
    return Zigzag(psi=psi, phi_hat=phi_hat, b={1: zh, k: -sign * zh})


# ---------------------------------------------------------------------------------------
# Examples 4 and 5: small amplitudes (eqs. linear-phi, Gener-linear)
# ---------------------------------------------------------------------------------------
def linear_mean_velocity(
    Lambda: float, omega: float, psi: ArrayLike, phi_hat: ArrayLike, b1: ArrayLike
) -> Array:
    r"""Linearised mean velocity (eq. ``linear-phi``) [m/s].

    .. math::
        \overline{\mathbf V}_* \approx \tfrac12\omega\Lambda b_1\hat\varphi
        \begin{bmatrix}\sin\psi\\ \cos\psi\end{bmatrix}

    Relative error :math:`O(\hat\varphi^2)` (from :math:`J_1(x) = x/2 - x^3/16 + \dots`).
    """
    psi = np.asarray(psi, dtype=float)
    s = 0.5 * omega * Lambda * np.asarray(b1, float) * np.asarray(phi_hat, float)
    return np.stack(np.broadcast_arrays(s * np.sin(psi), s * np.cos(psi)))


def linear_sigma_amplitude(robot: Robot, omega: float, phi_hat: float) -> float:
    r"""Example 5: :math:`\hat\sigma = -J\omega\hat\varphi/j` [rad/s].

    For :math:`\hat\varphi, b_1 \ll 1` the spin is :math:`\sigma \approx \hat\sigma\cos\tau`
    (the paper prints :math:`\hat\sigma\sin\tau`, see ``docs/errata.md``).
    """
    return -robot.J * v.positive("omega", omega) * v.finite("phi_hat", phi_hat) / robot.j


def linear_sigma(robot: Robot, tau: ArrayLike, omega: float, phi_hat: float) -> Array:
    r"""Linearised spin of Example 5, :math:`\hat\sigma\cos\tau` [rad/s]."""
    return linear_sigma_amplitude(robot, omega, phi_hat) * np.cos(np.asarray(tau, float))


def phi_hat_from_sigma(robot: Robot, omega: float, sigma_hat: float) -> float:
    r"""Inverse of :func:`linear_sigma_amplitude`: :math:`\hat\varphi = -j\hat\sigma/(J\omega)` [rad]."""
    return -robot.j * v.finite("sigma_hat", sigma_hat) / (robot.J * v.positive("omega", omega))


# ---------------------------------------------------------------------------------------
# Example 6: engineering estimate in SI units
# ---------------------------------------------------------------------------------------
def ellipse_Lambda(mass_ratio: ArrayLike, aspect: ArrayLike) -> Array:
    r""":math:`\Lambda = g(1-h)/((1+g)(1+h))` for the neutrally buoyant ellipse [-]."""
    g = np.asarray(mass_ratio, dtype=float)
    h = np.asarray(aspect, dtype=float)
    return g * (1 - h) / ((1 + g) * (1 + h))


@dataclass(frozen=True)
class Estimate:
    """Example 6 in SI units."""

    robot: Robot  #: the 1:2 ellipse with g = 1/2 in water
    omega: float  #: [rad/s]
    amplitude: float  #: max(|xi|, |eta|) [m]
    Lambda: float  #: [-]
    speed_tumbling: float  #: omega |Lambda| amplitude, C = 1 [m/s]
    speed_zigzag_max: float  #: J1(1.8412) omega |Lambda| amplitude, C = 0.58 [m/s]


def actuator_clearance(
    robot: Robot, gait: ExactGait, samples: int = 1024, radius: float | None = None
) -> float:
    r"""Least gap between the actuator's disc and the hull along a period [m].

    The hull is the ellipse of ``robot.semi_axes``; the disc of radius :math:`r` is centred at
    the actuator :math:`(\xi(\tau), \eta(\tau))` in body axes. Positive: the whole disc
    stays inside along the orbit; zero: it touches the hull; negative: it would cut through
    it (by that much).

    Parameters
    ----------
    robot : Robot
        With ``semi_axes`` (the hull).
    gait : ExactGait
        Its actuator path over one period is checked at ``samples`` phases.
    samples : int
        Phases per period, at least 16.
    radius : float, optional
        Disc radius [m]; default :math:`\sqrt{2j/m}`, the uniform disc of
        :meth:`Robot.from_ellipse` and :meth:`Robot.from_lambdas`.

    Returns
    -------
    float
        :math:`\min_\tau` (distance from the actuator's centre to the hull) :math:`- r` [m],
        the distance counted negative for a centre outside the hull.
    """
    if not isinstance(robot, Robot) or robot.semi_axes is None:
        raise ValueError(f"robot must be a saucer_edu.Robot with semi_axes, got {robot!r}")
    if not isinstance(gait, ExactGait):
        raise ValueError(f"gait must be an exact gait (Zigzag, SmoothStart, Tumbling), got {gait!r}")
    n = int(samples)
    if n != samples or n < 16:
        raise ValueError(f"samples must be an integer of at least 16, got {samples!r}")
    r = math.sqrt(2.0 * robot.j / robot.m) if radius is None else v.positive("radius", radius)
    a, b = robot.semi_axes
    tau = 2.0 * math.pi * np.arange(n) / n
    x, y = np.asarray(gait.xi(tau), dtype=float), np.asarray(gait.eta(tau), dtype=float)
    # nearest point of the ellipse (a cos t, b sin t): the best of 2048 samples, then Newton on
    # the stationarity condition d/dt |p(t) - (x, y)|^2 = 0
    t0 = 2.0 * math.pi * np.arange(2048) / 2048
    d2 = (a * np.cos(t0)[None, :] - x[:, None]) ** 2 + (b * np.sin(t0)[None, :] - y[:, None]) ** 2
    t = t0[np.argmin(d2, axis=1)]
    for _ in range(8):
        c, s = np.cos(t), np.sin(t)
        g = (b * b - a * a) * s * c + a * x * s - b * y * c
        dg = (b * b - a * a) * (c * c - s * s) + a * x * c + b * y * s
        t = t - np.where(np.abs(dg) > 1e-300, g / np.where(dg == 0.0, 1.0, dg), 0.0)
    dist = np.hypot(a * np.cos(t) - x, b * np.sin(t) - y)
    inside = (x / a) ** 2 + (y / b) ** 2 <= 1.0
    return float(np.min(np.where(inside, dist, -dist)) - r)


def example6(frequency_hz: float = 1.0, amplitude: float = 1.0, alpha: float = 3.0) -> Estimate:
    r"""Example 6: a neutrally buoyant ellipse, :math:`g = 1/2`, :math:`h = 2`, in water.

    Parameters
    ----------
    frequency_hz : float
        Actuator frequency [Hz]; :math:`\omega = 2\pi f` (the paper rounds 1 Hz to 6 1/s).
    amplitude : float
        Actuator amplitude :math:`\max(|\xi|, |\eta|)` [m].
    alpha : float
        Semi-axis of the body along :math:`\xi` [m] (default 3 m: a 6 m x 3 m ellipse). A
        tumbling orbit keeps the actuator's disc (radius ``alpha / 6`` for the default actuator
        of :meth:`Robot.from_ellipse`) inside the hull when ``amplitude + alpha / 6 <= alpha / 2``:
        the default is the smallest such ellipse for the paper's 1 m orbit (the disc touches the
        hull at the ends of the minor axis; :func:`actuator_clearance`). The paper's "robot of
        size 1 m" cannot carry that orbit; the speed depends on the amplitude only.
    """
    f = v.positive("frequency_hz", frequency_hz)
    A = v.positive("amplitude", amplitude)
    robot = Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=alpha, density=1000.0)
    w = 2 * math.pi * f
    base = w * abs(robot.Lambda) * A
    return Estimate(
        robot=robot,
        omega=w,
        amplitude=A,
        Lambda=robot.Lambda,
        speed_tumbling=base,
        speed_zigzag_max=simplest_optimum().J1 * base,
    )


# ---------------------------------------------------------------------------------------
# Presets for lectures and dashboards
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Preset:
    """A named state of the app: robot, gait and frequency, with a lecturer's caption."""

    name: str
    title: str
    description: str
    robot: Robot
    gait: ExactGait
    omega: float
    units: str = ""  #: "" for the paper's dimensionless form, "SI" for metres and seconds


def default_robot() -> Robot:
    r"""Dimensionless form of Example 6's ellipse: :math:`\lambda_1 = 2/9`, :math:`\lambda_2 = 1/9`."""
    return Robot.from_lambdas(2 / 9, 1 / 9)


def presets() -> dict[str, Preset]:
    """The paper's Examples 1-6 as one-click states, keyed by a URL-safe name."""
    return dict(_presets())


@lru_cache(maxsize=1)
def _presets() -> dict[str, Preset]:
    r = default_robot()
    opt = simplest_optimum().phi_hat
    est = example6()
    items = [
        Preset(
            "ex1-rail-xi",
            "Example 1: rail along ξ (ψ = 0)",
            "Oscillating along the ξ axis, the robot swims along the other axis: "
            "V = ωΛ(W1, W2) with W2 = b1 J1.",
            r,
            Zigzag(psi=0.0, phi_hat=1.2, b={1: 1.0}),
            1.0,
        ),
        Preset(
            "ex1-rail-eta",
            "Example 1: rail along η (ψ = π/2)",
            "Rail along η: V = ωΛ(W2, −W1), perpendicular to the rail again.",
            r,
            Zigzag(psi=math.pi / 2, phi_hat=1.2, b={1: 1.0}),
            1.0,
        ),
        Preset(
            "ex1-sine",
            "Example 1: sine terms only (W1 = 0)",
            "All a_n = 0: V = ωΛ W2 (sin ψ, cos ψ), direction set by the rail.",
            r,
            Zigzag(psi=0.6, phi_hat=1.2, b={1: 1.0, 3: 0.3}),
            1.0,
        ),
        Preset(
            "ex1-cosine",
            "Example 1: cosine terms only (W2 = 0)",
            "All b_n = 0: V = ωΛ W1 (cos ψ, −sin ψ); only even a_n propel.",
            r,
            Zigzag(psi=0.6, phi_hat=2.0, a={2: 1.0}),
            1.0,
        ),
        Preset(
            "ex2-simplest",
            "Example 2: the simplest zigzag at its optimum",
            f"ζ_τ = b1 sin τ, φ̂ = {opt:.4f}: the fastest single-harmonic gait, |V| = 0.582 ω|Λ| b1.",
            r,
            simplest_zigzag(0.3, opt, 1.0),
            1.0,
        ),
        Preset(
            "ex3-smooth",
            "Example 3: smooth start from rest",
            "φ = φ̂ cos τ, ζ_τ = ζ̂ (cos τ − cos 3τ): body, actuator and fluid all start at rest.",
            r,
            smooth_start(0.3, 1.2, 0.5, 3),
            1.0,
        ),
        Preset(
            "ex4-small-angle",
            "Example 4: small body angle",
            "φ̂ ≪ 1: V ≈ ½ ωΛ b1 φ̂ (sin ψ, cos ψ), linear in φ̂.",
            r,
            simplest_zigzag(0.3, 0.2, 1.0),
            1.0,
        ),
        Preset(
            "ex5-small-all",
            "Example 5: small angle and small amplitude",
            "φ̂, b1 ≪ 1: speed ∝ ε², spin σ ≈ σ̂ cos τ.",
            r,
            simplest_zigzag(0.3, 0.2, 0.2),
            1.0,
        ),
        Preset(
            "ex6-engineering",
            "Example 6: a robot in water, 1 Hz, 1 m",
            "Ellipse 6 m × 3 m, g = 1/2, tumbling with the paper's 1 m actuator orbit at 1 Hz "
            "(the smallest such ellipse whose actuator disc stays inside the hull; the paper's "
            "'robot of size 1 m' cannot carry this orbit): "
            f"{est.speed_tumbling:.2f} m/s.",
            est.robot,
            Tumbling(xi0=0.0, eta0=1.0),
            est.omega,
            "SI",
        ),
        Preset(
            "tumbling",
            "Tumbling locomotion",
            "φ = −τ: the actuator orbits and the robot swims at a constant "
            "V* = ωΛ(η0, ξ0) with no oscillation.",
            r,
            Tumbling(xi0=0.4, eta0=-0.25),
            1.0,
        ),
    ]
    return {p.name: p for p in items}
