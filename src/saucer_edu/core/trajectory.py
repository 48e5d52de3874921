r"""Sampled motions (:class:`Trajectory`) and fast trajectories of the exact gaits.

:class:`Trajectory` holds a sampled motion, whichever way it was found (closed forms here,
numerical integration in :mod:`saucer_edu.core.simulate`).

For a gait of the inverse method everything but one integral is in closed form:
:math:`\varphi(\tau)` is prescribed, :math:`\sigma(\tau)` follows from eq. ``phi-tilde``,
:math:`\mathbf X_0` from eq. ``XYdot1`` and :math:`\mathbf V_*` from eq. ``XYdot2``. The
position is :math:`\mathbf X = \mathbf X_0(t) - \mathbf X_0(0) + \int_0^t\mathbf V_*\,dt`,
and the integral of the :math:`2\pi`-periodic :math:`\mathbf V_*` (and of :math:`\sigma`,
for the actuator's spin angle) is done spectrally: FFT on a grid refined until the
spectrum has decayed to round-off, then the Fourier series integrated term by term. No ODE
solver is involved, so a 2000-sample trajectory costs about a millisecond.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from . import _validate as v
from . import kinematics as kin
from .gaits import ExactGait
from .robot import Robot

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Trajectory:
    r"""Sampled motion of the robot.

    Attributes
    ----------
    t : ndarray
        Time [s] (dimensionless when :math:`\omega = 1` and the robot is dimensionless).
    tau : ndarray
        Phase :math:`\tau = \omega t` [rad].
    X, Y : ndarray
        Centroid position in lab axes [m]; ``X[0] = Y[0] = 0``.
    phi : ndarray
        Body angle [rad].
    xi, eta : ndarray
        Actuator position in body axes [m].
    sigma : ndarray
        Actuator spin relative to the body [rad/s].
    spin : ndarray
        Actuator rotation angle relative to the body, :math:`\int_0^t\sigma\,dt` [rad].
    X0, Y0 : ndarray
        Inertial displacement (eq. ``XYdot1``) [m].
    U_star, V_star : ndarray
        Active velocity (eq. ``XYdot2``) [m/s].
    U, V : ndarray
        Centroid velocity [m/s].
    Omega : ndarray
        Body angular velocity :math:`\dot\varphi` [rad/s].
    xi_t, eta_t : ndarray
        :math:`\dot\xi, \dot\eta` [m/s].
    omega : float
        Frequency [rad/s].
    robot : Robot
    """

    t: Array
    tau: Array
    X: Array
    Y: Array
    phi: Array
    xi: Array
    eta: Array
    sigma: Array
    spin: Array
    X0: Array
    Y0: Array
    U_star: Array
    V_star: Array
    U: Array
    V: Array
    Omega: Array
    xi_t: Array
    eta_t: Array
    omega: float
    robot: Robot
    info: dict = field(default_factory=dict)

    @property
    def duration(self) -> float:
        """Length of the sampled interval [s]."""
        return float(self.t[-1] - self.t[0])

    def mean_velocity(self) -> Array:
        r"""Mean centroid velocity :math:`(\mathbf X(t_{end}) - \mathbf X(0))/t_{end}` [m/s].

        Over whole periods this is the mean active velocity :math:`\overline{\mathbf V}_*`,
        since :math:`\mathbf X_0` is periodic.
        """
        return np.array([self.X[-1] - self.X[0], self.Y[-1] - self.Y[0]]) / self.duration

    def energy_ratio(self) -> float:
        r""":math:`\langle|\widetilde{\mathbf V}_*|^2\rangle/|\overline{\mathbf V}_*|^2` from samples.

        Time averages by the trapezoidal rule (spectrally accurate over whole periods of
        uniformly sampled periodic motion).
        """
        T = self.duration
        mu = np.trapezoid(self.U_star, self.t) / T, np.trapezoid(self.V_star, self.t) / T
        ms = np.trapezoid(self.U_star**2 + self.V_star**2, self.t) / T
        mean2 = mu[0] ** 2 + mu[1] ** 2
        return math.inf if mean2 == 0.0 else float(max(ms - mean2, 0.0) / mean2)

    def momentum(self) -> tuple[Array, Array]:
        """Total momentum rebuilt from the stored velocities (eq. ``momentum``) [kg/s]."""
        return kin.total_momentum(
            self.robot,
            self.phi,
            self.U,
            self.V,
            self.xi,
            self.eta,
            self.xi_t,
            self.eta_t,
            self.Omega,
        )

    def angular_momentum(self) -> Array:
        """Total angular momentum rebuilt from the stored state (eq. ``L1``) [kg m/s]."""
        return kin.total_angular_momentum(
            self.robot,
            self.X,
            self.Y,
            self.phi,
            self.U,
            self.V,
            self.xi,
            self.eta,
            self.xi_t,
            self.eta_t,
            self.Omega,
            self.sigma,
        )


# ---------------------------------------------------------------------------------------
# Chebyshev panel quadrature
# ---------------------------------------------------------------------------------------
def periodic_integral(
    f, tau: Array, n0: int = 64, n_max: int = 1 << 14, tol: float = 1e-14
) -> tuple[Array, Array, dict]:
    r"""Integrals :math:`\int_0^\tau f\,d\tau'` of :math:`2\pi`-periodic functions.

    Parameters
    ----------
    f : callable
        Maps a grid of :math:`\tau` (shape (N,)) to values of shape (k, N).
    tau : ndarray
        Where to evaluate the integrals [rad].
    n0, n_max : int
        Initial and largest grid size (powers of two).
    tol : float
        The grid is doubled until the upper quarter of the spectrum is below
        ``tol`` times its largest coefficient.

    Returns
    -------
    integral : ndarray
        Shape (k,) + tau.shape [unit of f times rad].
    mean : ndarray
        The means :math:`\langle f\rangle`, shape (k,).
    info : dict
        Grid size used and the spectral tail reached.
    """
    n = n0
    while True:
        grid = 2.0 * np.pi * np.arange(n) / n
        F = np.atleast_2d(f(grid))
        c = np.fft.rfft(F, axis=-1) / n
        scale = max(float(np.max(np.abs(c))), 1e-300)
        tail = float(np.max(np.abs(c[:, 3 * (n // 8) :]))) / scale
        if tail <= tol or n >= n_max:
            break
        n *= 2
    kmax = 3 * (n // 8)  # keep modes well below Nyquist; the rest is below tol
    mean = c[:, 0].real
    ks = np.arange(1, kmax)
    coef = 2.0 * c[:, 1:kmax] / (1j * ks)  # for Re[coef * (e^{ik tau} - 1)]
    t = np.ravel(tau)
    per = _uniform_per_period(t)
    if per is not None and per > 2 * kmax:
        # samples on a uniform grid aligned with the period: one inverse FFT per period
        # gives the trigonometric sum exactly, then tile (far cheaper than direct sums)
        spec = np.zeros((F.shape[0], per // 2 + 1), dtype=complex)
        spec[:, 1:kmax] = coef * (per / 2.0)
        one = np.fft.irfft(spec, n=per, axis=-1)  # sum_k Re[coef_k e^{ik tau_j}]
        reps = -(-t.size // per)
        osc = np.tile(one, reps)[:, : t.size] - np.sum(coef.real, axis=1)[:, None]
    else:
        z = np.exp(1j * t)
        powers = np.cumprod(np.broadcast_to(z, (ks.size, t.size)), axis=0)
        osc = (coef @ (powers - 1.0)).real
    out = mean[:, None] * t[None, :] + osc
    return out.reshape((F.shape[0],) + np.shape(tau)), mean, {"grid": n, "tail": tail}


def _uniform_per_period(t: Array) -> int | None:
    """Samples per period if ``t`` is ``2 pi j / per`` for j = 0, 1, ... (else None)."""
    if t.size < 3 or t[0] != 0.0:
        return None
    h = t[1] - t[0]
    per = 2.0 * np.pi / h
    p = int(round(per))
    if p < 4 or abs(per - p) > 1e-9 * p:
        return None
    if np.max(np.abs(t - h * np.arange(t.size))) > 1e-12 * max(1.0, t[-1]):
        return None
    return p


def exact_trajectory(
    robot: Robot,
    gait: ExactGait,
    omega: float = 1.0,
    periods: float = 4,
    samples: int = 2000,
) -> Trajectory:
    r"""Trajectory of an exact gait from its closed forms plus spectral quadrature.

    Parameters
    ----------
    robot : Robot
    gait : ExactGait
        :class:`~saucer_edu.Zigzag`, :class:`~saucer_edu.SmoothStart` or
        :class:`~saucer_edu.Tumbling`.
    omega : float
        Frequency [rad/s].
    periods : float
        Duration in periods [-].
    samples : int
        Number of samples, uniform in time, both ends included.

    Returns
    -------
    Trajectory
        Same fields as :func:`~saucer_edu.simulate`; ``info["method"] == "exact"``.
    """
    if not isinstance(gait, ExactGait):
        raise ValueError(
            f"exact_trajectory needs an exact gait (Zigzag, SmoothStart, Tumbling), got {gait!r};"
            " use simulate() for Controls"
        )
    w = v.positive("omega", omega)
    P = v.positive("periods", periods)
    if P > 10_000:
        raise ValueError(f"periods must be at most 10000, got {periods!r}")
    n = v.positive_int("samples", samples)
    if n < 2 or n > 2_000_000:
        raise ValueError(f"samples must be between 2 and 2000000, got {samples!r}")
    t = np.linspace(0.0, P * 2.0 * np.pi / w, n)
    tau = w * t
    phi = gait.phi(tau)
    phi_tau = gait.phi_tau(tau)
    xi, eta = gait.xi(tau), gait.eta(tau)
    xi_t, eta_t = w * gait.xi_tau(tau), w * gait.eta_tau(tau)
    sigma = gait.sigma(robot, tau, w)
    X0, Y0 = kin.inertial_displacement(robot, phi, xi, eta)
    Us, Vs = kin.active_velocity(robot, phi, xi_t, eta_t)

    def periodic(g: Array) -> Array:
        Ug, Vg = kin.active_velocity(robot, gait.phi(g), w * gait.xi_tau(g), w * gait.eta_tau(g))
        return np.stack([Ug, Vg, gait.sigma(robot, g, w)])

    ints, _, info = periodic_integral(periodic, tau)
    X0_start = kin.inertial_displacement(robot, gait.phi0, gait.xi(0.0), gait.eta(0.0))
    X = X0 - X0_start[0] + ints[0] / w
    Y = Y0 - X0_start[1] + ints[1] / w
    spin = ints[2] / w
    Om = w * phi_tau
    U, V = kin.lab_velocity(robot, phi, xi, eta, xi_t, eta_t, Om)
    return Trajectory(
        t=t,
        tau=tau,
        X=X,
        Y=Y,
        phi=phi,
        xi=xi,
        eta=eta,
        sigma=sigma,
        spin=spin,
        X0=X0,
        Y0=Y0,
        U_star=Us,
        V_star=Vs,
        U=U,
        V=V,
        Omega=Om,
        xi_t=xi_t,
        eta_t=eta_t,
        omega=w,
        robot=robot,
        info={"method": "exact", **info},
    )
