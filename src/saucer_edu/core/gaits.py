r"""Gaits: prescribed actuator motions and the paper's exact solutions (Section 3).

Conventions (all functions of the dimensionless phase :math:`\tau = \omega t`):

* :class:`Zigzag` -- rail at slope :math:`\psi` in body axes,
  :math:`\xi = \zeta\cos\psi,\ \eta = \zeta\sin\psi`, body angle
  :math:`\varphi = \hat\varphi\sin\tau` and
  :math:`\zeta_\tau = \sum_n a_n\cos n\tau + b_n\sin n\tau`; :math:`\zeta` has zero mean
  (eq. ``solution-form``).
* :class:`SmoothStart` -- :math:`\varphi = \hat\varphi\cos\tau`,
  :math:`\zeta_\tau = \hat\zeta(\cos\tau - \cos k\tau)`, odd :math:`k \ge 3`
  (eq. ``solution-form1``); starts from rest.
* :class:`Tumbling` -- :math:`\varphi = -\tau`,
  :math:`(\xi, \eta) = \mathbb{A}(\varphi)(\xi_0, \eta_0)` (eq. ``contr-funct-1``).
* :class:`~saucer_edu.core.controls.Controls` (module ``controls``) -- any student-supplied
  :math:`\xi(\tau), \eta(\tau), \sigma(\tau)`.

:math:`\sigma` is the actuator's spin relative to the body [rad/s]. Lengths are in the
unit of the robot (m in SI), velocities in that unit times :math:`\omega` [m/s].

The exact gaits are solved by the paper's *inverse method*: the body angle is chosen and
the spin :math:`\sigma(\tau)` the actuator must perform follows from eq. ``phi-tilde``.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from . import _validate as v
from . import kinematics as kin
from .robot import Robot

Array = NDArray[np.float64]


def _tau(tau: ArrayLike) -> Array:
    t = np.asarray(tau, dtype=float)
    if not np.all(np.isfinite(t)):
        raise ValueError(f"tau must be finite, got {tau!r}")
    return t


def inverse_sigma(
    robot: Robot,
    omega: float,
    xi: ArrayLike,
    eta: ArrayLike,
    xi_tau: ArrayLike,
    eta_tau: ArrayLike,
    phi_tau: ArrayLike,
) -> Array:
    r"""Actuator spin that makes the body angle follow a prescribed :math:`\varphi(\tau)`.

    Eq. ``phi-tilde`` solved for :math:`\sigma` (with the derivatives where the equations
    of motion put them, see ``docs/errata.md``):

    .. math::
        \frac{j\sigma}{\omega} = \delta_1\xi_\tau\eta - \delta_2\xi\eta_\tau
            - \varphi_\tau\,(J + \delta_1\eta^2 + \delta_2\xi^2)

    Parameters
    ----------
    robot : Robot
    omega : float
        Frequency [rad/s].
    xi, eta : array_like
        Actuator position in body axes [m].
    xi_tau, eta_tau, phi_tau : array_like
        Derivatives with respect to :math:`\tau` [m], [m], [rad].

    Returns
    -------
    ndarray
        :math:`\sigma` [rad/s].
    """
    xi, eta, xi_tau, eta_tau, phi_tau = map(np.asarray, (xi, eta, xi_tau, eta_tau, phi_tau))
    d1, d2 = robot.delta1, robot.delta2
    return (omega / robot.j) * (
        d1 * xi_tau * eta - d2 * xi * eta_tau - phi_tau * (robot.J + d1 * eta**2 + d2 * xi**2)
    )


class Gait(ABC):
    """Common interface of all gaits. See the module docstring for conventions."""

    @abstractmethod
    def xi(self, tau: ArrayLike) -> Array:
        r"""Actuator coordinate :math:`\xi(\tau)` along the body's first axis [m]."""

    @abstractmethod
    def eta(self, tau: ArrayLike) -> Array:
        r"""Actuator coordinate :math:`\eta(\tau)` along the body's second axis [m]."""

    @abstractmethod
    def xi_tau(self, tau: ArrayLike) -> Array:
        r""":math:`d\xi/d\tau` [m]."""

    @abstractmethod
    def eta_tau(self, tau: ArrayLike) -> Array:
        r""":math:`d\eta/d\tau` [m]."""

    @abstractmethod
    def sigma(self, robot: Robot, tau: ArrayLike, omega: float = 1.0) -> Array:
        r"""Actuator spin relative to the body :math:`\sigma(\tau)` [rad/s]."""

    @property
    @abstractmethod
    def phi0(self) -> float:
        r"""Body angle at :math:`\tau = 0` [rad]; simulations start from it."""

    @property
    def exact(self) -> bool:
        """True when the body angle and the mean velocity are known in closed form."""
        return False


class ExactGait(Gait):
    """A gait of the inverse method: the body angle :math:`\\varphi(\\tau)` is prescribed."""

    @property
    def exact(self) -> bool:
        return True

    @abstractmethod
    def phi(self, tau: ArrayLike) -> Array:
        r"""Body angle :math:`\varphi(\tau)` [rad]."""

    @abstractmethod
    def phi_tau(self, tau: ArrayLike) -> Array:
        r""":math:`d\varphi/d\tau` [rad]."""

    @abstractmethod
    def mean_velocity(self, robot: Robot, omega: float = 1.0) -> Array:
        r"""Closed-form mean velocity :math:`\overline{\mathbf V}_*` in lab axes [m/s]."""

    @abstractmethod
    def energy_ratio(self, robot: Robot | None = None) -> float:
        r""":math:`\langle|\widetilde{\mathbf V}_*|^2\rangle/|\overline{\mathbf V}_*|^2`, dimensionless."""

    @property
    def phi0(self) -> float:
        return float(self.phi(0.0))

    def sigma_inverse(self, robot: Robot, tau: ArrayLike, omega: float = 1.0) -> Array:
        """Spin from the general inverse-method formula :func:`inverse_sigma` [rad/s]."""
        t = _tau(tau)
        return inverse_sigma(
            robot,
            omega,
            self.xi(t),
            self.eta(t),
            self.xi_tau(t),
            self.eta_tau(t),
            self.phi_tau(t),
        )

    def inertial_displacement(self, robot: Robot, tau: ArrayLike) -> Array:
        r"""Inertial displacement :math:`\mathbf X_0(\tau)` (eq. ``XYdot1``), shape (2, ...) [m]."""
        t = _tau(tau)
        return np.array(kin.inertial_displacement(robot, self.phi(t), self.xi(t), self.eta(t)))

    def active_velocity(self, robot: Robot, tau: ArrayLike, omega: float = 1.0) -> Array:
        r"""Active velocity :math:`\mathbf V_*(\tau)` (eq. ``XYdot2``), shape (2, ...) [m/s]."""
        t = _tau(tau)
        w = v.positive("omega", omega)
        return np.array(kin.active_velocity(robot, self.phi(t), w * self.xi_tau(t), w * self.eta_tau(t)))


# ---------------------------------------------------------------------------------------
# Zigzag (eqs. tilde, UV, dotphi1, solution-form, V-final, energy)
# ---------------------------------------------------------------------------------------
def _W(phi_hat: ArrayLike, a: Mapping[int, float], b: Mapping[int, float]) -> tuple[Array, Array]:
    r""":math:`W_1 = \sum a_{2n}J_{2n}(\hat\varphi)`, :math:`W_2 = \sum b_{2n-1}J_{2n-1}(\hat\varphi)`.

    All Bessel orders are evaluated in one vectorised call, once per distinct amplitude
    (a dense meshgrid repeats each :math:`\hat\varphi` along the :math:`\psi` axis).
    """
    ph = np.asarray(phi_hat, dtype=float)
    if ph.size > 512:
        uniq, inverse = np.unique(ph, return_inverse=True)
        if uniq.size < ph.size // 4:
            W1u, W2u = _W(uniq, a, b)
            return W1u[inverse].reshape(ph.shape), W2u[inverse].reshape(ph.shape)
    even = [(n, c) for n, c in a.items() if n % 2 == 0]
    odd = [(n, c) for n, c in b.items() if n % 2 == 1]
    orders = np.array([n for n, _ in even] + [n for n, _ in odd], dtype=float)
    if orders.size == 0:
        return np.zeros_like(ph), np.zeros_like(ph)
    Jn = special.jv(orders.reshape((-1,) + (1,) * ph.ndim), ph[None, ...])
    c1 = np.array([c for _, c in even]).reshape((-1,) + (1,) * ph.ndim)
    c2 = np.array([c for _, c in odd]).reshape((-1,) + (1,) * ph.ndim)
    W1 = np.sum(c1 * Jn[: len(even)], axis=0) if even else np.zeros_like(ph)
    W2 = np.sum(c2 * Jn[len(even) :], axis=0) if odd else np.zeros_like(ph)
    return W1, W2


def zigzag_mean_velocity(
    Lambda: float,
    omega: float,
    psi: ArrayLike,
    phi_hat: ArrayLike,
    a: Mapping[int, float] | None = None,
    b: Mapping[int, float] | None = None,
) -> Array:
    r"""Mean velocity of zigzag locomotion, vectorised over :math:`\psi, \hat\varphi` (eq. ``V-final``).

    .. math::
        \overline{\mathbf V}_* = \omega\Lambda
        \begin{bmatrix} W_1\cos\psi + W_2\sin\psi\\ -W_1\sin\psi + W_2\cos\psi\end{bmatrix}

    Parameters
    ----------
    Lambda : float
        :math:`\Lambda = \lambda_2 - \lambda_1`, dimensionless.
    omega : float
        Frequency [rad/s].
    psi, phi_hat : array_like
        Rail slope and body-angle amplitude [rad]; broadcast against each other.
    a, b : mapping, optional
        Fourier coefficients of :math:`\zeta_\tau` [m].

    Returns
    -------
    ndarray
        Shape ``(2,) + broadcast(psi, phi_hat).shape`` [m/s].
    """
    a = v.fourier("a", a)
    b = v.fourier("b", b)
    psi = np.asarray(psi, dtype=float)
    ph = np.asarray(phi_hat, dtype=float)
    # Bessel sums on phi_hat as given, trigonometry on psi as given, then broadcast: an
    # open grid (psi[:, None], phi_hat[None, :]) costs O(n) special functions, not O(n^2).
    W1, W2 = _W(ph, a, b)
    c, s = np.cos(psi), np.sin(psi)
    k = omega * Lambda
    return np.stack(np.broadcast_arrays(k * (W1 * c + W2 * s), k * (-W1 * s + W2 * c)))


@dataclass(frozen=True)
class Zigzag(ExactGait):
    r"""Zigzag locomotion without tumbling (eqs. ``tilde``, ``solution-form``).

    Parameters
    ----------
    psi : float
        Slope of the internal rail in body axes [rad].
    phi_hat : float
        Amplitude of the body angle, :math:`\varphi = \hat\varphi\sin\tau` [rad].
    a, b : mapping {n: coefficient}
        Fourier coefficients of :math:`\zeta_\tau = \sum a_n\cos n\tau + b_n\sin n\tau`
        [m] (n positive integers; at least one non-zero coefficient).
    """

    psi: float
    phi_hat: float
    a: Mapping[int, float] = field(default_factory=dict)
    b: Mapping[int, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "psi", v.finite("psi", self.psi))
        object.__setattr__(self, "phi_hat", v.finite("phi_hat", self.phi_hat))
        a = v.fourier("a", self.a)
        b = v.fourier("b", self.b)
        if not a and not b:
            raise ValueError(
                f"Zigzag needs at least one non-zero Fourier coefficient, got a={self.a!r}, b={self.b!r}"
            )
        object.__setattr__(self, "a", a)
        object.__setattr__(self, "b", b)

    @classmethod
    def most_efficient(cls, psi: float, phi_hat: float, terms: int = 6) -> Zigzag:
        r"""The zigzag with the least energy ratio for :math:`\varphi = \hat\varphi\sin\tau`.

        Among all :math:`\zeta_\tau` with harmonics up to ``terms`` and the effort of the
        simplest gait with :math:`b_1 = 1`, :math:`\sum(a_n^2 + b_n^2) = 1`, the one that
        swims fastest, hence with the least
        :math:`\langle|\widetilde{\mathbf V}_*|^2\rangle/|\overline{\mathbf V}_*|^2
        = 1/(2(W_1^2+W_2^2)) - 1`. By Cauchy--Schwarz,
        :math:`b_{2n-1} \propto J_{2n-1}(\hat\varphi)` or (when
        :math:`\sum J_{2n}^2 > \sum J_{2n-1}^2`) :math:`a_{2n} \propto J_{2n}(\hat\varphi)`;
        see :mod:`saucer_edu.core.optimal` and ``docs/geometry.md``.

        Parameters
        ----------
        psi : float
            Rail slope [rad].
        phi_hat : float
            Body-angle amplitude [rad], non-zero.
        terms : int
            Highest harmonic allowed, 1 to 64 (``terms=1`` gives the simplest gait).

        Returns
        -------
        Zigzag
        """
        from .optimal import most_efficient_coefficients

        a, b = most_efficient_coefficients(phi_hat, terms)
        return cls(psi=psi, phi_hat=phi_hat, a=a, b=b)

    # zeta and its derivative -----------------------------------------------------------
    def zeta_tau(self, tau: ArrayLike) -> Array:
        r""":math:`\zeta_\tau(\tau)` [m]."""
        t = _tau(tau)
        out = np.zeros_like(t)
        for n, c in self.a.items():
            out = out + c * np.cos(n * t)
        for n, c in self.b.items():
            out = out + c * np.sin(n * t)
        return out

    def zeta(self, tau: ArrayLike) -> Array:
        r""":math:`\zeta(\tau) = \sum (a_n\sin n\tau - b_n\cos n\tau)/n`, zero mean [m]."""
        t = _tau(tau)
        out = np.zeros_like(t)
        for n, c in self.a.items():
            out = out + (c / n) * np.sin(n * t)
        for n, c in self.b.items():
            out = out - (c / n) * np.cos(n * t)
        return out

    def xi(self, tau: ArrayLike) -> Array:
        return self.zeta(tau) * math.cos(self.psi)

    def eta(self, tau: ArrayLike) -> Array:
        return self.zeta(tau) * math.sin(self.psi)

    def xi_tau(self, tau: ArrayLike) -> Array:
        return self.zeta_tau(tau) * math.cos(self.psi)

    def eta_tau(self, tau: ArrayLike) -> Array:
        return self.zeta_tau(tau) * math.sin(self.psi)

    def phi(self, tau: ArrayLike) -> Array:
        return self.phi_hat * np.sin(_tau(tau))

    def phi_tau(self, tau: ArrayLike) -> Array:
        return self.phi_hat * np.cos(_tau(tau))

    @property
    def harmonics(self) -> int:
        """Highest Fourier index present in :math:`\\zeta_\\tau`."""
        return max([*self.a, *self.b])

    # closed forms ----------------------------------------------------------------------
    def W(self) -> tuple[float, float]:
        r"""The sums :math:`(W_1, W_2)` of eq. ``V-final`` [m]."""
        W1, W2 = _W(self.phi_hat, self.a, self.b)
        return float(W1), float(W2)

    def mean_velocity(self, robot: Robot, omega: float = 1.0) -> Array:
        r"""Closed-form :math:`\overline{\mathbf V}_*` (eq. ``V-final``) [m/s]."""
        w = v.positive("omega", omega)
        return zigzag_mean_velocity(robot.Lambda, w, self.psi, self.phi_hat, self.a, self.b)

    def mean_square_zeta_tau(self) -> float:
        r""":math:`\langle\zeta_\tau^2\rangle = \sum (a_n^2 + b_n^2)/2` by Parseval [m^2]."""
        return 0.5 * (sum(c * c for c in self.a.values()) + sum(c * c for c in self.b.values()))

    def energy_ratio(self, robot: Robot | None = None) -> float:
        r"""Oscillatory over mean kinetic energy of active motion (eq. ``energy``).

        .. math::
            \frac{\langle|\widetilde{\mathbf V}_*|^2\rangle}{|\overline{\mathbf V}_*|^2}
            = \frac{\sum(a_n^2+b_n^2)/2 - W_1^2 - W_2^2}{W_1^2 + W_2^2}

        Independent of the robot and of :math:`\omega`; ``inf`` when there is no mean
        motion.
        """
        W1, W2 = self.W()
        mean2 = W1 * W1 + W2 * W2
        osc = max(self.mean_square_zeta_tau() - mean2, 0.0)
        return math.inf if mean2 == 0.0 else osc / mean2

    def kappas(self, robot: Robot) -> tuple[float, float]:
        r"""The coefficients :math:`(\kappa_1, \kappa_2)` of eq. ``dotphi1`` (corrected) [kg/m].

        :math:`2\kappa_1 = -\delta^-\sin 2\psi`, :math:`2\kappa_2 = \delta^+ + \delta^-\cos 2\psi`,
        :math:`\delta^\pm = \delta_2 \pm \delta_1`. The paper prints both with the other
        sign (``docs/errata.md``).
        """
        dp = robot.delta2 + robot.delta1
        dm = robot.delta2 - robot.delta1
        return -0.5 * dm * math.sin(2 * self.psi), 0.5 * (dp + dm * math.cos(2 * self.psi))

    def sigma(self, robot: Robot, tau: ArrayLike, omega: float = 1.0) -> Array:
        r"""Spin the actuator must perform (eq. ``dotphi1``, corrected) [rad/s].

        .. math::
            j\sigma/\omega = \kappa_1\zeta\zeta_\tau - \varphi_\tau(J + \kappa_2\zeta^2)
        """
        w = v.positive("omega", omega)
        t = _tau(tau)
        k1, k2 = self.kappas(robot)
        z = self.zeta(t)
        return (w / robot.j) * (k1 * z * self.zeta_tau(t) - self.phi_tau(t) * (robot.J + k2 * z * z))


# ---------------------------------------------------------------------------------------
# Smooth start (Example 3, eqs. solution-form1, WJ)
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SmoothStart(Zigzag):
    r"""Zigzag that starts from rest (Example 3, eq. ``solution-form1``).

    :math:`\varphi = \hat\varphi\cos\tau`, :math:`\zeta_\tau = \hat\zeta(\cos\tau - \cos k\tau)`.

    Parameters
    ----------
    psi : float
        Rail slope [rad].
    phi_hat : float
        Body-angle amplitude [rad].
    zeta_hat : float
        Amplitude :math:`\hat\zeta` [m], non-zero.
    k : int
        Odd integer >= 3.
    """

    zeta_hat: float = 0.0
    k: int = 3
    a: Mapping[int, float] = field(default_factory=dict, init=False)
    b: Mapping[int, float] = field(default_factory=dict, init=False)

    def __init__(self, psi: float, phi_hat: float, zeta_hat: float, k: int = 3) -> None:
        zh = v.finite("zeta_hat", zeta_hat)
        if zh == 0.0:
            raise ValueError(f"zeta_hat must be non-zero (an empty gait), got {zeta_hat!r}")
        kk = v.positive_int("k", k)
        if kk < 3 or kk % 2 == 0:
            raise ValueError(f"k must be an odd integer >= 3, got {k!r}")
        if kk > v.MAX_FOURIER_INDEX:
            raise ValueError(f"k must be at most {v.MAX_FOURIER_INDEX}, got {k!r}")
        object.__setattr__(self, "zeta_hat", zh)
        object.__setattr__(self, "k", kk)
        object.__setattr__(self, "psi", v.finite("psi", psi))
        object.__setattr__(self, "phi_hat", v.finite("phi_hat", phi_hat))
        object.__setattr__(self, "a", {1: zh, kk: -zh})
        object.__setattr__(self, "b", {})

    def __post_init__(self) -> None:  # validation done in __init__
        pass

    def phi(self, tau: ArrayLike) -> Array:
        return self.phi_hat * np.cos(_tau(tau))

    def phi_tau(self, tau: ArrayLike) -> Array:
        return -self.phi_hat * np.sin(_tau(tau))

    def S(self) -> float:
        r""":math:`\langle\zeta_\tau\sin\varphi\rangle = \hat\zeta(J_1 - (-1)^{(k-1)/2}J_k)` [m]."""
        sign = -1.0 if (self.k - 1) // 2 % 2 else 1.0
        return self.zeta_hat * float(special.j1(self.phi_hat) - sign * special.jv(self.k, self.phi_hat))

    def W(self) -> tuple[float, float]:
        r"""For :math:`\varphi = \hat\varphi\cos\tau` the sums become :math:`(0, S)`."""
        return 0.0, self.S()

    def mean_velocity(self, robot: Robot, omega: float = 1.0) -> Array:
        r"""Closed-form mean velocity (eq. ``WJ``, corrected) [m/s].

        .. math::
            \overline{\mathbf V}_* = \omega\Lambda\hat\zeta\,(J_1 - (-1)^{(k-1)/2}J_k)
            \begin{bmatrix}\sin\psi\\ \cos\psi\end{bmatrix}

        The paper prints :math:`J_1 - J_k`, right only for :math:`k = 5, 9, 13, \dots`.
        """
        w = v.positive("omega", omega)
        s = w * robot.Lambda * self.S()
        return np.array([s * math.sin(self.psi), s * math.cos(self.psi)])


# ---------------------------------------------------------------------------------------
# Tumbling (eqs. contr-funct-1, V-tumbl)
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Tumbling(ExactGait):
    r"""Tumbling locomotion (eq. ``contr-funct-1``): the body turns at :math:`-\omega`.

    The actuator sits at :math:`(\xi,\eta) = \mathbb{A}(-\tau)(\xi_0, \eta_0)`: it orbits
    the centroid at :math:`-\omega` in body axes, :math:`-2\omega` in the lab.

    Parameters
    ----------
    xi0, eta0 : float
        Actuator position at :math:`\tau = 0` [m]; not both zero.
    """

    xi0: float
    eta0: float

    def __post_init__(self) -> None:
        x = v.finite("xi0", self.xi0)
        y = v.finite("eta0", self.eta0)
        if x == 0.0 and y == 0.0:
            raise ValueError("Tumbling needs xi0 or eta0 non-zero (an empty gait), got 0, 0")
        object.__setattr__(self, "xi0", x)
        object.__setattr__(self, "eta0", y)

    @property
    def radius(self) -> float:
        """Orbit radius :math:`\\sqrt{\\xi_0^2 + \\eta_0^2}` [m]."""
        return math.hypot(self.xi0, self.eta0)

    def xi(self, tau: ArrayLike) -> Array:
        t = _tau(tau)
        return self.xi0 * np.cos(t) + self.eta0 * np.sin(t)

    def eta(self, tau: ArrayLike) -> Array:
        t = _tau(tau)
        return -self.xi0 * np.sin(t) + self.eta0 * np.cos(t)

    def xi_tau(self, tau: ArrayLike) -> Array:
        return self.eta(tau)

    def eta_tau(self, tau: ArrayLike) -> Array:
        return -self.xi(tau)

    def phi(self, tau: ArrayLike) -> Array:
        return -_tau(tau)

    def phi_tau(self, tau: ArrayLike) -> Array:
        return -np.ones_like(_tau(tau))

    def mean_velocity(self, robot: Robot, omega: float = 1.0) -> Array:
        r""":math:`\mathbf V_* = \omega\Lambda(\eta_0, \xi_0)`, constant (eq. ``V-tumbl``) [m/s]."""
        w = v.positive("omega", omega)
        return w * robot.Lambda * np.array([self.eta0, self.xi0])

    def energy_ratio(self, robot: Robot | None = None) -> float:
        """Zero: :math:`\\mathbf V_*` has no oscillating part (eq. ``V-tumbl``)."""
        return 0.0

    def nu(self, robot: Robot, tau: ArrayLike) -> Array:
        r"""Inertia term of eq. ``V-tumbl`` [kg m].

        :math:`\nu = \delta_1\eta^2 + \delta_2\xi^2 = \nu_0 + \nu_1\cos 2\tau + \nu_2\sin 2\tau`.
        """
        t = _tau(tau)
        dp = robot.delta2 + robot.delta1
        dm = robot.delta2 - robot.delta1
        x, y = self.xi0, self.eta0
        return (
            (x * x + y * y) * dp / 2 + (x * x - y * y) * dm / 2 * np.cos(2 * t) + (x * y * dm * np.sin(2 * t))
        )

    def sigma(self, robot: Robot, tau: ArrayLike, omega: float = 1.0) -> Array:
        r""":math:`\sigma = \omega(J + 2\nu(\tau))/j` (eq. ``V-tumbl``) [rad/s]."""
        w = v.positive("omega", omega)
        return w * (robot.J + 2.0 * self.nu(robot, tau)) / robot.j
