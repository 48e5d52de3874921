r"""Beyond the paper: the saucer with a linear drag on its hull.

The paper's fluid is ideal: no external force acts, the total momentum and angular momentum
stay zero, and the equations of motion follow from that (eqs. ``momentum``, ``L1``). This
module adds a *model* of the missing friction -- a model of a model -- and keeps everything
else: the added masses :math:`\mu_1, \mu_2, J^f` of the ideal flow, and a force and a torque
on the hull

.. math::
    \mathbf F = -\mathbb C(\varphi)\,\dot{\mathbf X},\qquad
    \mathbb C(\varphi) = \mathbb A(\varphi)
        \begin{bmatrix}c_\xi & 0\\ 0 & c_\eta\end{bmatrix}\mathbb A^{T}(\varphi),\qquad
    T_c = -c_\varphi\,\dot\varphi ,

the force acting through the centroid (for an ellipse, symmetric about both axes, a linear
drag couples neither translation to rotation nor one axis to the other) and :math:`T_c` a
torque about the centroid. All coefficients are per unit span.

Equations of motion with drag
-----------------------------
*Momentum.* The total momentum (eq. ``momentum``) obeys
:math:`d\mathbf P/dt = \mathbf F` from :math:`\mathbf P(0) = 0`. In body axes
(:math:`\mathbf P = \mathbb A(P_\xi, P_\eta)^T`) eq. ``momentum1`` solved for the body velocity
gives, instead of eq. ``uv0``,

.. math::
    u = \frac{P_\xi - m(\dot\xi - \eta\dot\varphi)}{m + M_1},\qquad
    v = \frac{P_\eta - m(\dot\eta + \xi\dot\varphi)}{m + M_2}.

*Angular momentum.* Eq. ``L1`` is the angular momentum about the lab origin :math:`O`; it
changes by the torque about :math:`O`, :math:`dL_O/dt = (\mathbf X\times\mathbf F)_z +
T_c`. Write :math:`L_O = (\mathbf X\times\mathbf P)_z + \ell`, with :math:`\ell` the angular
momentum about the (moving) centroid. Then

.. math::
    \frac{d\ell}{dt} = T_c - (\dot{\mathbf X}\times\mathbf P)_z ,

*not* :math:`T_c` alone: the centroid moves and :math:`\mathbf P \ne 0`. Substituting
:math:`\mathbf P^d = \mathbf P - \mathbf P^{bf}` and the :math:`u, v` above into eq. ``L1``
(the steps of eqs. ``L2``, ``L3a``, now keeping :math:`\mathbf P`) gives

.. math::
    \ell = (J + \delta_1\eta^2 + \delta_2\xi^2)\,\dot\varphi
           - \delta_1\eta\dot\xi + \delta_2\xi\dot\eta + j\sigma
           + \lambda_2\xi P_\eta - \lambda_1\eta P_\xi ,

which for :math:`\mathbf P = 0`, :math:`\ell = 0` is eq. ``dotphi``.

What the drag experiment prescribes
-----------------------------------
The actuator controls :math:`\xi(\tau), \eta(\tau)` and the spin :math:`\sigma`. With drag the
ideal spin no longer gives the gait's body angle, so there are two experiments (``steer``):

``"angle"``
    The body angle is held to the gait's :math:`\varphi(\tau)` (the paper's inverse method,
    applied to the equations with drag: the spin is solved from the :math:`\ell` equation at
    each instant -- a robot with a heading controller). The gait's geometry is unchanged, so
    the speed compares like for like with the ideal one; the momentum equation is then
    *linear* in :math:`\mathbf P` with :math:`2\pi`-periodic coefficients, and its periodic
    solution gives the long-time mean velocity exactly (:func:`steady_mean_velocity`).
    The rotational drag only changes the spin needed, not the motion.
``"spin"``
    The gait's spin :math:`\sigma(\tau)` of the ideal fluid is played as it is (open loop) and
    :math:`\varphi` follows from the :math:`\ell` equation: the drag then also turns the body,
    slowly, and the path bends (the result depends on :math:`c_\varphi`).

References
----------
V. A. Vladimirov, *A theory of flying/swimming saucers* (eqs. ``momentum``--``dotphi``);
H. Lamb, *Hydrodynamics*, §§ 117--124 (impulse of a body in an ideal fluid).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import _validate as v
from . import kinematics as kin
from .gaits import ExactGait, Gait
from .robot import Robot
from .trajectory import Trajectory

Array = NDArray[np.float64]

STEERS = ("angle", "spin")


@dataclass(frozen=True)
class LinearDrag:
    r"""A linear drag on the hull (beyond the paper; see :mod:`saucer_edu.core.drag`).

    Parameters
    ----------
    xi : float
        :math:`c_\xi`, force per unit velocity along the body axis :math:`\xi`, per unit
        span [kg/(m s)]; >= 0.
    eta : float
        :math:`c_\eta`, the same along :math:`\eta` [kg/(m s)]; >= 0.
    turn : float
        :math:`c_\varphi`, torque per unit angular velocity about the centroid, per unit
        span [kg m/s]; >= 0.

    Notes
    -----
    The force is :math:`\mathbf F = -\mathbb A(\varphi)\,\mathrm{diag}(c_\xi, c_\eta)
    \,\mathbb A^T(\varphi)\dot{\mathbf X}` and the torque :math:`-c_\varphi\dot\varphi`. A
    linear (Stokes-like) law is a model: at the large Reynolds numbers of a robot in water
    the drag grows nearly with the square of the speed (see ``docs/drag.md``).
    """

    xi: float
    eta: float
    turn: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "xi", v.nonnegative("xi", self.xi))
        object.__setattr__(self, "eta", v.nonnegative("eta", self.eta))
        object.__setattr__(self, "turn", v.nonnegative("turn", self.turn))

    @property
    def isotropic(self) -> bool:
        r"""True when :math:`c_\xi = c_\eta` (the force is then :math:`-c\dot{\mathbf X}`)."""
        return self.xi == self.eta

    def force(self, phi: Any, U: Any, V: Any) -> tuple[Array, Array]:
        r"""Drag force :math:`\mathbf F = -\mathbb C(\varphi)\dot{\mathbf X}` in lab axes [N/m].

        Parameters
        ----------
        phi : array_like
            Body angle [rad].
        U, V : array_like
            Centroid velocity in lab axes [m/s].
        """
        u, w = kin.rotate(-np.asarray(phi), U, V)
        return kin.rotate(phi, -self.xi * u, -self.eta * w)

    def power(self, phi: Any, U: Any, V: Any, Omega: Any) -> Array:
        r"""Power of the drag :math:`\mathbf F\cdot\dot{\mathbf X} - c_\varphi\dot\varphi^2`
        (<= 0) [W/m]."""
        u, w = kin.rotate(-np.asarray(phi), U, V)
        return -(self.xi * u * u + self.eta * w * w + self.turn * np.asarray(Omega) ** 2)


def check_steer(gait: Gait, steer: str | None) -> str:
    """The experiment to run: ``steer`` checked, or the default for ``gait``."""
    if steer is None:
        return "angle" if isinstance(gait, ExactGait) else "spin"
    if steer not in STEERS:
        raise ValueError(f"steer must be 'angle' or 'spin', got {steer!r}")
    if steer == "angle" and not isinstance(gait, ExactGait):
        raise ValueError(
            f"steer='angle' needs a gait that prescribes the body angle (Zigzag,"
            f" SmoothStart, Tumbling), got {gait!r}; use steer='spin'"
        )
    return steer


def _state(robot: Robot, drag: LinearDrag, phi, phi_t, xi, eta, xi_t, eta_t, Px, Py):
    """Body velocity (u, v), lab velocity (U, V) and drag force for given momentum."""
    c, s = np.cos(phi), np.sin(phi)
    Pxi, Peta = c * Px + s * Py, -s * Px + c * Py
    m = robot.m
    u = (Pxi - m * (xi_t - eta * phi_t)) / (m + robot.M1)
    w = (Peta - m * (eta_t + xi * phi_t)) / (m + robot.M2)
    U, V = c * u - s * w, s * u + c * w
    fu, fw = -drag.xi * u, -drag.eta * w
    return Pxi, Peta, U, V, c * fu - s * fw, s * fu + c * fw


def _ell_terms(robot: Robot, xi, eta, xi_t, eta_t, Pxi, Peta):
    r"""The part of :math:`\ell` without :math:`\dot\varphi` and :math:`j\sigma`, and the
    coefficient of :math:`\dot\varphi`."""
    d1, d2 = robot.delta1, robot.delta2
    rest = -d1 * eta * xi_t + d2 * xi * eta_t + robot.lambda2 * xi * Peta - robot.lambda1 * eta * Pxi
    return rest, robot.J + d1 * eta**2 + d2 * xi**2


def _rhs(robot: Robot, gait: Gait, omega: float, drag: LinearDrag, steer: str):
    """Right-hand side of the state (phi, X, Y, Px, Py, ell, spin)."""

    def rhs(t: float, y: Array) -> Array:
        tau = omega * t
        xi, eta = float(gait.xi(tau)), float(gait.eta(tau))
        xi_t, eta_t = omega * float(gait.xi_tau(tau)), omega * float(gait.eta_tau(tau))
        phi, _, _, Px, Py, ell, _ = y
        c, s = math.cos(phi), math.sin(phi)
        Pxi, Peta = c * Px + s * Py, -s * Px + c * Py
        rest, coef = _ell_terms(robot, xi, eta, xi_t, eta_t, Pxi, Peta)
        if steer == "angle":
            phi_t = omega * float(gait.phi_tau(tau))  # type: ignore[attr-defined]
            sigma = (ell - rest - coef * phi_t) / robot.j
        else:
            sigma = float(gait.sigma(robot, tau, omega))
            phi_t = (ell - rest - robot.j * sigma) / coef
        _, _, U, V, Fx, Fy = _state(robot, drag, phi, phi_t, xi, eta, xi_t, eta_t, Px, Py)
        ell_t = -drag.turn * phi_t - (U * Py - V * Px)
        return np.array([phi_t, U, V, Fx, Fy, ell_t, sigma])

    return rhs


def simulate_drag(
    robot: Robot,
    gait: Gait,
    omega: float,
    t_out: Array,
    drag: LinearDrag,
    steer: str,
    rtol: float,
) -> Trajectory:
    r"""Integrate the equations of motion with drag (called by :func:`~saucer_edu.simulate`).

    DOP853 on the state :math:`(\varphi, X, Y, P_X, P_Y, \ell, \int\sigma)`, from
    :math:`\mathbf X = \mathbf P = 0`, :math:`\ell = 0`, :math:`\varphi(0)` = ``gait.phi0``.
    """
    from scipy.integrate import solve_ivp  # here: a served app never needs it

    tau = omega * t_out
    xi, eta = gait.xi(tau), gait.eta(tau)
    xi_t, eta_t = omega * gait.xi_tau(tau), omega * gait.eta_tau(tau)
    scale = 1.0 + float(np.max(np.abs(xi))) + float(np.max(np.abs(eta)))
    y0 = [gait.phi0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    atol = (
        rtol
        * 1e-2
        * scale
        * np.array([1.0, 1.0, 1.0, robot.total_mass, robot.total_mass, robot.J, 1.0 / robot.j])
    )
    sol = solve_ivp(
        _rhs(robot, gait, omega, drag, steer),
        (0.0, float(t_out[-1])),
        y0,
        method="DOP853",
        t_eval=t_out,
        rtol=rtol,
        atol=atol,
    )
    if not sol.success:  # pragma: no cover - DOP853 on smooth controls does not fail
        raise RuntimeError(f"integration failed: {sol.message}")
    phi, X, Y, Px, Py, ell, spin = sol.y
    if steer == "angle":
        phi = gait.phi(tau)  # type: ignore[attr-defined]
        Om = omega * gait.phi_tau(tau)  # type: ignore[attr-defined]
        Pxi, Peta, U, V, _, _ = _state(robot, drag, phi, Om, xi, eta, xi_t, eta_t, Px, Py)
        rest, coef = _ell_terms(robot, xi, eta, xi_t, eta_t, Pxi, Peta)
        sigma = (ell - rest - coef * Om) / robot.j
    else:
        sigma = gait.sigma(robot, tau, omega)
        c, s = np.cos(phi), np.sin(phi)
        rest, coef = _ell_terms(robot, xi, eta, xi_t, eta_t, c * Px + s * Py, -s * Px + c * Py)
        Om = (ell - rest - robot.j * sigma) / coef
        _, _, U, V, _, _ = _state(robot, drag, phi, Om, xi, eta, xi_t, eta_t, Px, Py)
    X0, Y0 = kin.inertial_displacement(robot, phi, xi, eta)
    Us, Vs = kin.active_velocity(robot, phi, xi_t, eta_t)
    return Trajectory(
        t=t_out,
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
        omega=omega,
        robot=robot,
        info={
            "method": "ivp",
            "evaluations": sol.nfev,
            "drag": drag,
            "steer": steer,
            "P": np.array([Px, Py]),
            "ell": ell,
        },
    )


# ---------------------------------------------------------------------------------------
# The heading-held experiment: a linear system with periodic coefficients
# ---------------------------------------------------------------------------------------
def _check(robot: Robot, gait: Gait, omega: float, drag: LinearDrag) -> float:
    v.instance("robot", robot, Robot, v.ROBOT)
    if not isinstance(gait, ExactGait):
        raise ValueError(f"gait must prescribe the body angle (Zigzag, SmoothStart, Tumbling), got {gait!r}")
    if not isinstance(drag, LinearDrag):
        raise ValueError(f"drag must be a saucer_edu.LinearDrag, got {drag!r}")
    return v.positive("omega", omega)


@lru_cache(maxsize=4)
def _lobatto(p: int) -> tuple[Array, Array]:
    """Chebyshev-Lobatto nodes on [-1, 1] (ascending) and the matrix taking values at them
    to the integral from -1 at them (spectral cumulative quadrature)."""
    from numpy.polynomial import chebyshev as C

    x = -np.cos(np.pi * np.arange(p + 1) / p)
    Vinv = np.linalg.inv(C.chebvander(x, p))
    Iv = np.stack([C.chebval(x, C.chebint(np.eye(p + 1)[k], lbnd=-1.0)) for k in range(p + 1)], axis=1)
    return x, Iv @ Vinv


def _coefficients(robot: Robot, gait: ExactGait, omega: float, drag: LinearDrag, t: Array):
    r"""dP/dt = -B P + f and dX/dt = H P + g at times ``t`` (body angle held)."""
    tau = omega * t
    phi, phi_t = gait.phi(tau), omega * gait.phi_tau(tau)
    xi, eta = gait.xi(tau), gait.eta(tau)
    xi_t, eta_t = omega * gait.xi_tau(tau), omega * gait.eta_tau(tau)
    c, s = np.cos(phi), np.sin(phi)
    A = np.array([[c, -s], [s, c]])  # (2, 2, ...)
    k1, k2 = 1.0 / (robot.m + robot.M1), 1.0 / (robot.m + robot.M2)
    AK = np.array([[c * k1, -s * k2], [s * k1, c * k2]])  # A K^-1
    H = np.einsum("ij...,kj...->ik...", AK, A)  # A K^-1 A^T
    D = np.array([drag.xi, drag.eta]).reshape((1, 2) + (1,) * np.ndim(t))
    B = np.einsum("ij...,kj...->ik...", AK * D, A)  # A D K^-1 A^T
    w = robot.m * np.array([xi_t - eta * phi_t, eta_t + xi * phi_t])  # m x_rel, body axes
    g = -np.einsum("ij...,j...->i...", AK, w)
    f = np.einsum("ij...,j...->i...", AK * D, w)
    return B, f, H, g


def _period_maps_spectral(robot, gait, omega, drag, panels: int = 32, degree: int = 24):
    """Chebyshev collocation of the linear system on ``panels`` panels of one period."""
    x, Q = _lobatto(degree)
    T = 2.0 * math.pi / omega
    h = T / panels
    t = (np.arange(panels)[:, None] + (x[None, :] + 1.0) / 2.0) * h  # (panels, nodes)
    B, f, H, g = _coefficients(robot, gait, omega, drag, t)
    n = degree + 1
    eye = np.eye(2 * n)
    Phi, p, G, q = np.eye(2), np.zeros(2), np.zeros((2, 2)), np.zeros(2)
    wts = Q[-1] * (h / 2.0)  # Clenshaw-Curtis
    for k in range(panels):
        # P_j = P0 + (h/2) sum_l Q_jl (-B_l P_l + f_l): one linear solve, three right sides
        M = eye + (h / 2.0) * np.block([[Q * B[0, 0, k], Q * B[0, 1, k]], [Q * B[1, 0, k], Q * B[1, 1, k]]])
        rhs = np.zeros((2 * n, 3))
        rhs[:n, 0] = 1.0
        rhs[n:, 1] = 1.0
        rhs[:, 2] = (h / 2.0) * np.concatenate([Q @ f[0, k], Q @ f[1, k]])
        Y = np.linalg.solve(M, rhs)
        Px, Py = Y[:n], Y[n:]  # (nodes, 3)
        phi_k = np.array([[Px[-1, 0], Px[-1, 1]], [Py[-1, 0], Py[-1, 1]]])
        p_k = np.array([Px[-1, 2], Py[-1, 2]])
        Xd = H[:, 0, k][:, :, None] * Px[None] + H[:, 1, k][:, :, None] * Py[None]  # (2, n, 3)
        dX = np.einsum("n,inc->ic", wts, Xd)
        gam, kap = dX[:, :2], dX[:, 2] + np.array([wts @ g[0, k], wts @ g[1, k]])
        G = G + gam @ Phi
        q = q + gam @ p + kap
        Phi, p = phi_k @ Phi, phi_k @ p + p_k
    return Phi, p, G, q


def period_maps(
    robot: Robot,
    gait: ExactGait,
    omega: float,
    drag: LinearDrag,
    *,
    method: str = "spectral",
    rtol: float = 1e-11,
) -> tuple[Array, Array, Array, Array]:
    r"""One period of the heading-held experiment as affine maps.

    With :math:`\varphi(\tau)` prescribed, :math:`d\mathbf P/dt = \mathbf F` is linear in
    :math:`\mathbf P` with :math:`2\pi`-periodic coefficients, and so is
    :math:`\dot{\mathbf X}`. Over the period starting at :math:`t_k = kT`,

    .. math::
        \mathbf P_{k+1} = \Phi\,\mathbf P_k + \mathbf p,\qquad
        \mathbf X_{k+1} - \mathbf X_k = G\,\mathbf P_k + \mathbf q .

    Parameters
    ----------
    robot : Robot
    gait : ExactGait
    omega : float
        Frequency [rad/s].
    drag : LinearDrag
    method : {"spectral", "ivp"}
        ``"spectral"``: Chebyshev collocation on 32 panels of degree 24 (a few milliseconds);
        ``"ivp"``: DOP853 at ``rtol`` (slow, independent; the cross-check).
    rtol : float
        Accuracy of ``"ivp"``.

    Returns
    -------
    Phi, p, G, q : ndarray
        Shapes (2, 2), (2,), (2, 2), (2,): :math:`\Phi` dimensionless, ``p`` a momentum
        per unit span [kg/s], ``G`` [m s/kg], ``q`` [m].
    """
    w = _check(robot, gait, omega, drag)
    if method == "spectral":
        return _period_maps_spectral(robot, gait, w, drag)
    if method != "ivp":
        raise ValueError(f"method must be 'spectral' or 'ivp', got {method!r}")
    from scipy.integrate import solve_ivp

    def rhs(t: float, y: Array) -> Array:
        tau = w * t
        xi, eta = float(gait.xi(tau)), float(gait.eta(tau))
        xi_t, eta_t = w * float(gait.xi_tau(tau)), w * float(gait.eta_tau(tau))
        phi, phi_t = float(gait.phi(tau)), w * float(gait.phi_tau(tau))
        Y = y.reshape(3, 4)
        _, _, U, V, Fx, Fy = _state(robot, drag, phi, phi_t, xi, eta, xi_t, eta_t, Y[:, 0], Y[:, 1])
        return np.stack([Fx, Fy, U, V], axis=1).ravel()

    y0 = np.zeros((3, 4))
    y0[1, 0] = 1.0
    y0[2, 1] = 1.0
    T = 2.0 * math.pi / w
    sol = solve_ivp(rhs, (0.0, T), y0.ravel(), method="DOP853", rtol=rtol, atol=rtol * 1e-3)
    end = sol.y[:, -1].reshape(3, 4)
    p, q = end[0, :2], end[0, 2:]
    Phi = (end[1:, :2] - p).T
    G = (end[1:, 2:] - q).T
    return Phi, p, G, q


def mean_velocity_per_period(
    robot: Robot, gait: ExactGait, omega: float, drag: LinearDrag, periods: int
) -> Array:
    r"""Mean velocity over each period, from rest, with the body angle held (``steer="angle"``).

    Exact up to the integration of one period (:func:`period_maps`): the momentum at the
    start of period :math:`k` is :math:`\mathbf P_k = \sum_{i<k}\Phi^i\mathbf p`.

    Parameters
    ----------
    robot : Robot
    gait : ExactGait
    omega : float
        Frequency [rad/s].
    drag : LinearDrag
    periods : int
        Number of periods, 1 to 100000.

    Returns
    -------
    ndarray
        Shape (periods, 2): :math:`(\mathbf X_{k+1} - \mathbf X_k)/T` in lab axes [m/s].
    """
    n = v.positive_int("periods", periods)
    if n > 100_000:
        raise ValueError(f"periods must be at most 100000, got {periods!r}")
    Phi, p, G, q = period_maps(robot, gait, omega, drag)
    P = np.zeros(2)
    out = np.empty((n, 2))
    T = 2.0 * math.pi / float(omega)
    for k in range(n):
        out[k] = (G @ P + q) / T
        P = Phi @ P + p
    return out


def steady_mean_velocity(robot: Robot, gait: ExactGait, omega: float, drag: LinearDrag) -> Array:
    r"""Mean velocity of the periodic state reached after long times with drag [m/s].

    The body angle is held to the gait's :math:`\varphi(\tau)` (``steer="angle"``, see the
    module docstring). The periodic momentum is the fixed point of the period map,
    :math:`\mathbf P^* = (I - \Phi)^{-1}\mathbf p`, and the mean velocity
    :math:`(G\mathbf P^* + \mathbf q)/T` (:func:`period_maps`). Any start approaches it like
    :math:`\Phi^k`, i.e. in a few times :math:`(M + m + \mu)/c`.

    Parameters
    ----------
    robot : Robot
    gait : ExactGait
        Zigzag, SmoothStart or Tumbling (a gait that prescribes the body angle).
    omega : float
        Frequency [rad/s], > 0.
    drag : LinearDrag
        With :math:`c_\xi + c_\eta > 0`.

    Returns
    -------
    ndarray
        Shape (2,), lab axes [m/s].

    Notes
    -----
    With isotropic drag :math:`d\mathbf P/dt = -c\,\dot{\mathbf X}`, so
    :math:`\mathbf P + c\mathbf X` is constant: the periodic state has a periodic position and
    the result is zero. With :math:`c_\xi \ne c_\eta` it is not zero, and as the drag goes to
    zero at a fixed ratio it tends to a limit fixed by the mean force balance
    :math:`\langle\mathbb C\dot{\mathbf X}\rangle = 0` -- not the ideal-fluid speed.
    """
    w = _check(robot, gait, omega, drag)
    if drag.xi + drag.eta == 0.0:
        raise ValueError(f"drag must have c_xi + c_eta > 0 for a steady state, got {drag!r}")
    Phi, p, G, q = period_maps(robot, gait, w, drag)
    if float(np.max(np.abs(np.linalg.eigvals(Phi)))) > 1.0 - 1e-9:
        raise ValueError(
            f"drag={drag!r} does not damp the momentum in every direction along "
            "this gait, so there is no unique steady state"
        )
    P = np.linalg.solve(np.eye(2) - Phi, p)
    return (G @ P + q) / (2.0 * math.pi / w)
