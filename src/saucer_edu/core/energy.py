r"""The whole energy budget: where the kinetic energy of a swimming saucer goes.

The paper's energy ratio (eq. ``energy``) counts only the active velocity
:math:`\mathbf V_*`. The kinetic energy of the system -- the one whose momentum and angular
momentum give the equations of motion (eqs. ``momentum``, ``L1``) -- is

.. math::
    T = \underbrace{\tfrac12 M^b|\mathbf V^b|^2}_{\text{body translation}}
      + \underbrace{\tfrac12 J^b\Omega^2}_{\text{body rotation}}
      + \underbrace{\tfrac12(\mu_1u^2 + \mu_2v^2)}_{\text{fluid, added masses}}
      + \underbrace{\tfrac12 J^f\Omega^2}_{\text{fluid, added inertia}}
      + \underbrace{\tfrac12 m|\mathbf V^d|^2}_{\text{actuator translation}}
      + \underbrace{\tfrac12 j(\Omega+\sigma)^2}_{\text{actuator spin}}

with :math:`(u, v)` the body velocity in body axes (eq. ``uv0``), :math:`\Omega = \dot\varphi`
(eq. ``dotphi``), :math:`\mathbf V^d` the actuator's velocity (eq. ``matrix4``) and
:math:`\Omega+\sigma` the actuator's absolute spin. Every term is invariant under rotation,
so :math:`T(t)` depends on the controls :math:`\xi, \eta, \sigma` only; the mean body velocity
:math:`\overline{\mathbf V}^b = \overline{\mathbf V}_*` (the inertial displacement is periodic)
needs the body angle. The mean over a period of the body translation splits into
:math:`\tfrac12 M^b|\overline{\mathbf V}^b|^2` (the useful part) and
:math:`\tfrac12 M^b\langle|\mathbf V^b - \overline{\mathbf V}^b|^2\rangle`.

**Kinetic-energy ratio.** In an ideal fluid nothing is dissipated: over a period the actuator
puts in as much work as it takes back, and no power is spent at all (this is *not* an
engineer's cost of transport, energy per unit weight and distance, which would be zero here).
What a gait needs is the energy it must keep in motion, :math:`\langle T\rangle`. We compare
it with the kinetic energy of the robot's own mass carried at the mean speed,

.. math::
    K = \frac{\langle T\rangle}{\tfrac12(M^b+m)\,|\overline{\mathbf V}^b|^2},

dimensionless (infinite when the robot does not travel). For a periodic gait :math:`K \ge 1`
(the mass centre of body and actuator moves at mean velocity :math:`\overline{\mathbf V}^b`,
and the kinetic energy of the masses alone is at least that of their centre). A rigid body
coasting at :math:`V` along a body axis carries the fluid's energy too,
:math:`\tfrac12(M^b+m+\mu_i)V^2`: its ratio is :math:`1 + \mu_i/(M^b+m)`
(:func:`coasting_ratio`), the fair yardstick for a swimmer. Energies are per unit span
[J/m] for a robot in SI units.

**The free constant of the spin.** The equations of motion contain the actuator's spin only
in the combination :math:`j\sigma - L^{\text{total}}` (eq. ``L3a``): adding a constant
:math:`c` to :math:`\sigma` and :math:`jc` to :math:`L^{\text{total}}` leaves the motion of
body, actuator centre and fluid unchanged and changes only the actuator-spin energy. The gaits
are computed with :math:`L^{\text{total}} = 0` (the paper's choice); ``energy_budget(...,
L_total=...)`` gives the budget of the same motion with another angular momentum, e.g.
:math:`L^{\text{total}} = -j\bar\sigma`, which removes the mean self-rotation
:math:`\bar\sigma` of tumbling.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _validate as v
from . import kinematics as kin
from .gaits import ExactGait, Gait
from .robot import Robot
from .simulate import simulate

Array = NDArray[np.float64]

#: The parts of :class:`EnergyBudget`, in the order charts show them, with labels.
ENERGY_PARTS: dict[str, str] = {
    "body_translation_mean": "body translation (mean)",
    "body_translation_oscillating": "body translation (oscillating)",
    "body_rotation": "body rotation",
    "fluid_added_mass": "fluid (added masses)",
    "fluid_added_inertia": "fluid (added inertia)",
    "actuator_translation": "actuator translation",
    "actuator_spin": "actuator spin",
}


def kinetic_energy_parts(
    robot: Robot,
    xi: ArrayLike,
    eta: ArrayLike,
    xi_t: ArrayLike,
    eta_t: ArrayLike,
    sigma: ArrayLike,
) -> dict[str, Array]:
    r"""Instantaneous kinetic energy of each part of the system [J/m].

    The body rate follows from the controls (eq. ``dotphi``), the body velocity from zero
    momentum (eq. ``uv0``); see the module docstring for the terms.

    Parameters
    ----------
    robot : Robot
    xi, eta : array_like
        Actuator position in body axes [m].
    xi_t, eta_t : array_like
        Its time derivatives [m/s].
    sigma : array_like
        Actuator spin relative to the body [rad/s].

    Returns
    -------
    dict of ndarray
        Keys ``body_translation``, ``body_rotation``, ``fluid_added_mass``,
        ``fluid_added_inertia``, ``actuator_translation``, ``actuator_spin`` (the body
        translation is not split into mean and oscillation here: that needs a mean).
    """
    xi, eta, xi_t, eta_t, sigma = map(np.asarray, (xi, eta, xi_t, eta_t, sigma))
    Om = kin.body_rate(robot, xi, eta, xi_t, eta_t, sigma)
    u, w = kin.body_velocity(robot, xi, eta, xi_t, eta_t, Om)
    du, dw = u + xi_t - eta * Om, w + eta_t + xi * Om  # eq. matrix4
    return {
        "body_translation": 0.5 * robot.M * (u * u + w * w),
        "body_rotation": 0.5 * robot.J_body * Om * Om,
        "fluid_added_mass": 0.5 * (robot.mu1 * u * u + robot.mu2 * w * w),
        "fluid_added_inertia": 0.5 * robot.J_fluid * Om * Om,
        "actuator_translation": 0.5 * robot.m * (du * du + dw * dw),
        "actuator_spin": 0.5 * robot.j * (Om + sigma) ** 2,
    }


def kinetic_energy(
    robot: Robot, gait: Gait, tau: ArrayLike, omega: float = 1.0, L_total: float = 0.0
) -> dict[str, Array]:
    r"""The parts of :func:`kinetic_energy_parts` along a gait, at phases ``tau`` [J/m].

    Parameters
    ----------
    robot : Robot
    gait : Gait
        Any gait (its controls only are used).
    tau : array_like
        Phases :math:`\tau = \omega t` [rad].
    omega : float
        Frequency [rad/s].
    L_total : float
        Total angular momentum of the system [kg m/s per unit span, i.e. kg m^2/s per m]:
        the same motion with the actuator spinning at :math:`\sigma + L^{\text{total}}/j`
        (see the module docstring). Default 0, the paper's choice and the gaits'.

    Returns
    -------
    dict of ndarray
        As :func:`kinetic_energy_parts`, plus ``total``.
    """
    w = v.positive("omega", omega)
    shift = v.finite("L_total", L_total) / robot.j
    t = np.asarray(tau, dtype=float)
    if not np.all(np.isfinite(t)):
        raise ValueError(f"tau must be finite, got {tau!r}")
    xi, eta, xi_t, eta_t = gait.xi(t), gait.eta(t), w * gait.xi_tau(t), w * gait.eta_tau(t)
    sigma = np.asarray(gait.sigma(robot, t, w), dtype=float)
    parts = kinetic_energy_parts(robot, xi, eta, xi_t, eta_t, sigma)
    if shift != 0.0:
        # the body's rate and velocity are those of L_total = 0 (they depend on j sigma - L
        # only); the actuator's absolute spin is Omega + sigma + L/j
        Om = kin.body_rate(robot, xi, eta, xi_t, eta_t, sigma)
        parts["actuator_spin"] = 0.5 * robot.j * (Om + sigma + shift) ** 2
    total = np.zeros(np.shape(t))
    for part in parts.values():
        total = total + part
    parts["total"] = total
    return parts


@dataclass(frozen=True)
class EnergyBudget:
    r"""Mean kinetic energy over whole periods, part by part [J/m].

    Attributes
    ----------
    body_translation_mean, body_translation_oscillating, body_rotation, fluid_added_mass, \
fluid_added_inertia, actuator_translation, actuator_spin : float
        The means of the parts (see :data:`ENERGY_PARTS` and the module docstring) [J/m].
    mean_velocity : ndarray
        Mean body velocity :math:`\overline{\mathbf V}^b` in lab axes, shape (2,) [m/s].
    total_mass : float
        :math:`M^b + m` [kg/m].
    omega : float
        Frequency [rad/s].
    periods : float
        Number of periods averaged over.
    L_total : float
        Total angular momentum the budget assumes [kg m^2/s per m]; 0 unless asked for.
    """

    body_translation_mean: float
    body_translation_oscillating: float
    body_rotation: float
    fluid_added_mass: float
    fluid_added_inertia: float
    actuator_translation: float
    actuator_spin: float
    mean_velocity: Array = field(repr=False)
    total_mass: float
    omega: float
    periods: float
    L_total: float = 0.0

    @property
    def total(self) -> float:
        r"""Mean total kinetic energy :math:`\langle T\rangle` [J/m]."""
        return float(sum(self.parts().values()))

    @property
    def mean_speed(self) -> float:
        r""":math:`|\overline{\mathbf V}^b|` [m/s]."""
        return float(np.hypot(*self.mean_velocity))

    @property
    def kinetic_energy_ratio(self) -> float:
        r""":math:`\langle T\rangle / (\tfrac12(M^b+m)|\overline{\mathbf V}^b|^2)`, dimensionless.

        The mean kinetic energy kept in motion over that of the robot's own mass at the mean
        speed (module docstring; compare :func:`coasting_ratio`). ``inf`` when the robot does
        not travel.
        """
        ref = 0.5 * self.total_mass * self.mean_speed**2
        return math.inf if ref == 0.0 else self.total / ref

    def parts(self) -> dict[str, float]:
        """The seven means in the order of :data:`ENERGY_PARTS` [J/m]."""
        return {k: float(getattr(self, k)) for k in ENERGY_PARTS}

    def fractions(self) -> dict[str, float]:
        """Each part as a fraction of the total, dimensionless."""
        tot = self.total
        return {k: (x / tot if tot > 0 else 0.0) for k, x in self.parts().items()}


def coasting_ratio(robot: Robot) -> tuple[float, float]:
    r"""Kinetic-energy ratio of the robot coasting as one rigid body along each body axis.

    Body and actuator locked together, moving at :math:`V` along :math:`\xi` (or
    :math:`\eta`) without turning, carry :math:`\tfrac12(M^b + m + \mu_i)V^2` with the fluid:
    over :math:`\tfrac12(M^b+m)V^2` that is :math:`1 + \mu_i/(M^b+m)`.

    Parameters
    ----------
    robot : Robot

    Returns
    -------
    tuple of float
        :math:`(1 + \mu_1/(M^b+m),\ 1 + \mu_2/(M^b+m))`, dimensionless.
    """
    v.instance("robot", robot, Robot, v.ROBOT)
    return (1.0 + robot.mu1 / robot.total_mass, 1.0 + robot.mu2 / robot.total_mass)


_GL_X, _GL_W = np.polynomial.legendre.leggauss(24)


def _mean(
    f: Callable[[Array], ArrayLike],
    t_end: float,
    rel: float = 1e-13,
    n0: int = 8,
    n_max: int = 1 << 14,
) -> Array:
    """Mean over [0, t_end] of f(t) (shape (k, N)) by composite 24-point Gauss--Legendre,
    panels doubled until two estimates agree to ``rel`` of the integrand's largest value."""

    def est(n: int) -> tuple[Array, float]:
        h = t_end / n
        t = (np.arange(n)[:, None] + (_GL_X[None, :] + 1.0) / 2.0) * h
        vals = np.atleast_2d(f(t.ravel()))
        mean = vals.reshape(vals.shape[0], n, -1) @ _GL_W / 2.0 @ np.ones(n) / n
        return mean, float(np.max(np.abs(vals)))

    n = n0
    prev, _ = est(n)
    while True:
        n *= 2
        cur, peak = est(n)
        # relative to the integrand's size, so that a mean which cancels to zero converges
        scale = max(peak, 1e-300)
        change = float(np.max(np.abs(cur - prev)))
        if change <= rel * scale:
            return cur
        if n >= n_max:
            if change <= 1e-8 * scale:  # converging, only slowly (a control with a kink)
                return cur
            raise ValueError(
                f"the energy means did not converge on {n} quadrature panels (relative change "
                f"{change / scale:.1e}): the controls must be smooth, slowly varying functions of tau"
            )
        prev = cur


def energy_budget(
    robot: Robot, gait: Gait, omega: float = 1.0, periods: float = 1, L_total: float = 0.0
) -> EnergyBudget:
    r"""Mean kinetic energy of each part over ``periods`` periods, and the kinetic-energy ratio.

    The means are integrals in :math:`\tau` by composite Gauss--Legendre quadrature refined
    to round-off (no ODE solver: :math:`T` depends on the controls only). The mean body
    velocity comes from the gait's body angle for an exact gait, and from
    :func:`~saucer_edu.simulate` for :class:`~saucer_edu.Controls`.

    Parameters
    ----------
    robot : Robot
    gait : Gait
        Any gait: Zigzag, SmoothStart, Tumbling or Controls.
    omega : float
        Frequency [rad/s].
    periods : float
        Number of periods :math:`2\pi/\omega` to average over, 1 to 1000 (whole periods for
        periodic gaits; any one period gives the same numbers).
    L_total : float
        Total angular momentum [kg m^2/s per m]: the budget of the same motion with the
        actuator spinning at :math:`\sigma + L^{\text{total}}/j` (module docstring). Default 0,
        the choice every gait and the app's budget make.

    Returns
    -------
    EnergyBudget
    """
    v.instance("robot", robot, Robot, v.ROBOT)
    v.instance("gait", gait, Gait, v.GAIT)
    w = v.positive("omega", omega)
    P = v.positive("periods", periods)
    if not 1.0 <= P <= 1000.0:
        raise ValueError(f"periods must be between 1 and 1000, got {periods!r}")
    L = v.finite("L_total", L_total)
    names = list(kinetic_energy_parts(robot, 0.0, 0.0, 0.0, 0.0, 0.0))

    def parts_at(t: Array) -> Array:
        p = kinetic_energy(robot, gait, t, w, L)
        return np.stack([p[k] for k in names])

    means = dict(zip(names, _mean(parts_at, 2.0 * np.pi * P), strict=True))
    if isinstance(gait, ExactGait):

        def lab_velocity(t: Array) -> Array:
            Om = w * gait.phi_tau(t)
            return np.stack(
                kin.lab_velocity(
                    robot, gait.phi(t), gait.xi(t), gait.eta(t), w * gait.xi_tau(t), w * gait.eta_tau(t), Om
                )
            )

        Vbar = _mean(lab_velocity, 2.0 * np.pi * P, rel=1e-14)
    else:
        Vbar = simulate(robot, gait, omega=w, periods=P, samples=3).mean_velocity()
    mean_part = 0.5 * robot.M * float(Vbar @ Vbar)
    return EnergyBudget(
        body_translation_mean=mean_part,
        body_translation_oscillating=max(float(means["body_translation"]) - mean_part, 0.0),
        body_rotation=float(means["body_rotation"]),
        fluid_added_mass=float(means["fluid_added_mass"]),
        fluid_added_inertia=float(means["fluid_added_inertia"]),
        actuator_translation=float(means["actuator_translation"]),
        actuator_spin=float(means["actuator_spin"]),
        mean_velocity=np.asarray(Vbar, dtype=float),
        total_mass=robot.total_mass,
        omega=w,
        periods=P,
        L_total=L,
    )
