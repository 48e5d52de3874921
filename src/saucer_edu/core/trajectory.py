r"""Fast trajectories of the exact gaits, for dashboards and animation.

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

import numpy as np
from numpy.typing import NDArray

from . import _validate as v
from . import kinematics as kin
from .gaits import ExactGait
from .robot import Robot
from .simulate import Trajectory

Array = NDArray[np.float64]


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
        tail = float(np.max(np.abs(c[:, 3 * (n // 8):]))) / scale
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
        t=t, tau=tau, X=X, Y=Y, phi=phi, xi=xi, eta=eta, sigma=sigma, spin=spin, X0=X0, Y0=Y0,
        U_star=Us, V_star=Vs, U=U, V=V, Omega=Om, xi_t=xi_t, eta_t=eta_t, omega=w, robot=robot,
        info={"method": "exact", **info},
    )
