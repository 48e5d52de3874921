r"""The forward problem: integrate the equations of motion for given controls.

Given :math:`\xi(\tau), \eta(\tau), \sigma(\tau)` this integrates

.. math::
    \dot\varphi = \Omega(t)\ \text{(eq. ``dotphi``)},\qquad
    \dot{\mathbf X} = \mathbb{A}(\varphi)\,(u, v)^T\ \text{(eqs. ``uv0``, ``uv``)}

numerically from :math:`\mathbf X(0) = 0`, :math:`\varphi(0) = \varphi_0`. It never uses a
gait's closed-form body angle or mean velocity; exact gaits only supply the spin
:math:`\sigma(\tau)` of the inverse method, as a control input.

Two integrators are offered:

``"chebyshev"`` (default)
    The right-hand side of ``dotphi`` does not depend on the state and that of ``uv``
    depends on :math:`\varphi` only, so the system is integrated stage by stage: first
    :math:`\varphi`, then :math:`\mathbf X`, each by spectral (Clenshaw--Curtis) cumulative
    quadrature on Chebyshev panels, refined until the Chebyshev tails fall below ``rtol``.
``"ivp"``
    :func:`scipy.integrate.solve_ivp` (DOP853) on the coupled state
    :math:`(\varphi, X, Y, \text{spin})`: slower, independent, used as a cross-check.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.polynomial import chebyshev as C
from numpy.typing import NDArray

from . import _validate as v
from . import kinematics as kin
from .drag import LinearDrag, check_steer, simulate_drag
from .gaits import Gait
from .robot import Robot
from .trajectory import Trajectory

Array = NDArray[np.float64]


@lru_cache(maxsize=8)
def _cheb(p: int) -> tuple[Array, Array, Array, Array]:
    """Chebyshev-Lobatto nodes on [-1, 1] (ascending), value->coefficient matrix,
    cumulative-integral matrix (values -> integral from -1 at the nodes), barycentric weights."""
    x = -np.cos(np.pi * np.arange(p + 1) / p)
    V = C.chebvander(x, p)
    Vinv = np.linalg.inv(V)
    Iv = np.empty((p + 1, p + 1))
    for k in range(p + 1):
        e = np.zeros(p + 1)
        e[k] = 1.0
        Iv[:, k] = C.chebval(x, C.chebint(e, lbnd=-1.0))
    Q = Iv @ Vinv
    w = (-1.0) ** np.arange(p + 1)
    w[0] *= 0.5
    w[-1] *= 0.5
    return x, Vinv, Q, w  # type: ignore[return-value]  # all float64


def _tail(F: Array, Vinv: Array, ref: float = 0.0) -> float:
    """Size of the last Chebyshev coefficients of each panel's values ``F``, relative to
    the largest coefficient or to ``ref`` (the size of the terms that make up ``F``, so that
    a function that cancels to round-off does not demand endless refinement)."""
    c = F @ Vinv.T
    scale = max(float(np.max(np.abs(c))), ref, 1e-300)
    return float(np.max(np.abs(c[..., -4:]))) / scale


def _cumint(F: Array, Q: Array, h: float, start: float = 0.0) -> Array:
    """Cumulative integral of panel values ``F`` (panels, nodes) from the left end."""
    G = (F @ Q.T) * (h / 2.0)
    offsets = np.concatenate([[0.0], np.cumsum(G[:, -1])[:-1]])
    return G + offsets[:, None] + start


def _interp(F: Array, x: Array, w: Array, panel: Array, s: Array) -> Array:
    """Barycentric interpolation of panel values ``F`` at local coords ``s`` in ``panel``."""
    d = s[:, None] - x[None, :]
    exact = np.isclose(d, 0.0, atol=1e-14, rtol=0.0)
    d[exact] = 1.0
    k = w[None, :] / d
    vals = F[panel]
    out = np.sum(k * vals, axis=1) / np.sum(k, axis=1)
    hit = exact.any(axis=1)
    if hit.any():
        out[hit] = vals[hit][exact[hit]]
    return out


def _sample_times(periods: float, omega: float, samples: int) -> Array:
    return np.linspace(0.0, periods * 2.0 * np.pi / omega, samples)


def _controls(gait: Gait, robot: Robot, tau: Array, omega: float) -> tuple[Array, ...]:
    xi, eta = gait.xi(tau), gait.eta(tau)
    xi_t, eta_t = omega * gait.xi_tau(tau), omega * gait.eta_tau(tau)
    sigma = gait.sigma(robot, tau, omega)
    return xi, eta, xi_t, eta_t, sigma


def _simulate_chebyshev(
    robot: Robot,
    gait: Gait,
    omega: float,
    t_end: float,
    t_out: Array,
    rtol: float,
    degree: int = 32,
    max_panels: int = 8192,
) -> dict[str, Any]:
    x, Vinv, Q, w = _cheb(degree)
    T = 2.0 * np.pi / omega
    # four panels a period, so that whole periods fall on panel boundaries (a route joins its
    # legs there); the round-off in t_end / T must not add a panel
    n = max(2, int(math.ceil(4 * t_end / T * (1.0 - 1e-12))))
    while True:
        h = t_end / n
        tn = (np.arange(n)[:, None] + (x[None, :] + 1.0) / 2.0) * h
        xi, eta, xi_t, eta_t, sigma = _controls(gait, robot, omega * tn, omega)
        Om = kin.body_rate(robot, xi, eta, xi_t, eta_t, sigma)
        phi = _cumint(Om, Q, h, gait.phi0)
        U, V = kin.lab_velocity(robot, phi, xi, eta, xi_t, eta_t, Om)
        d1, d2 = robot.delta1, robot.delta2
        om_ref = float(
            np.max((np.abs(d1 * xi_t * eta) + np.abs(d2 * xi * eta_t) + robot.j * np.abs(sigma)) / robot.J)
        )
        uv_ref = float(np.max(np.abs(xi_t) + np.abs(eta_t) + np.abs(Om) * (np.abs(xi) + np.abs(eta))))
        tail = max(
            _tail(Om, Vinv, 1e-3 * om_ref),
            _tail(U, Vinv, 1e-3 * uv_ref),
            _tail(V, Vinv, 1e-3 * uv_ref),
            _tail(sigma, Vinv),
        )
        if tail <= rtol or 2 * n > max_panels:
            break
        n *= 2
    X = _cumint(U, Q, h)
    Y = _cumint(V, Q, h)
    spin = _cumint(sigma, Q, h)
    panel = np.minimum((t_out / h).astype(int), n - 1)
    s = 2.0 * (t_out - panel * h) / h - 1.0
    out: dict[str, Any] = {
        name: _interp(F, x, w, panel, s) for name, F in (("X", X), ("Y", Y), ("phi", phi), ("spin", spin))
    }
    out["info"] = {
        "method": "chebyshev",
        "panels": n,
        "degree": degree,
        "tail": tail,
        "evaluations": n * (degree + 1),
    }
    return out


def _simulate_ivp(
    robot: Robot, gait: Gait, omega: float, t_end: float, t_out: Array, rtol: float
) -> dict[str, Any]:
    def rhs(t: float, y: Array) -> Array:
        tau = np.array(omega * t)
        xi, eta, xi_t, eta_t, sigma = _controls(gait, robot, tau, omega)
        Om = kin.body_rate(robot, xi, eta, xi_t, eta_t, sigma)
        U, V = kin.lab_velocity(robot, y[0], xi, eta, xi_t, eta_t, Om)
        return np.array([Om, U, V, sigma], dtype=float)

    from scipy.integrate import solve_ivp  # here: a served app never needs it (~8 MiB)

    scale = 1.0 + max(
        float(np.max(np.abs(gait.xi(omega * t_out)))), float(np.max(np.abs(gait.eta(omega * t_out))))
    )
    sol = solve_ivp(
        rhs,
        (0.0, t_end),
        [gait.phi0, 0.0, 0.0, 0.0],
        method="DOP853",
        t_eval=t_out,
        rtol=rtol,
        atol=rtol * 1e-2 * scale,
    )
    if not sol.success:  # pragma: no cover - DOP853 on smooth controls does not fail
        raise RuntimeError(f"integration failed: {sol.message}")
    return {
        "phi": sol.y[0],
        "X": sol.y[1],
        "Y": sol.y[2],
        "spin": sol.y[3],
        "info": {"method": "ivp", "evaluations": sol.nfev},
    }


def simulate(
    robot: Robot,
    gait: Gait,
    omega: float = 1.0,
    periods: float = 1,
    samples: int | None = None,
    *,
    method: str = "chebyshev",
    rtol: float = 1e-12,
    drag: LinearDrag | None = None,
    steer: str | None = None,
) -> Trajectory:
    r"""Integrate the equations of motion for the controls of ``gait``.

    Parameters
    ----------
    robot : Robot
    gait : Gait
        Supplies :math:`\xi(\tau), \eta(\tau)`, their derivatives, :math:`\sigma(\tau)`
        and the starting angle :math:`\varphi(0)`.
    omega : float
        Frequency :math:`\omega` [rad/s], > 0.
    periods : float
        Duration in periods :math:`2\pi/\omega`, > 0.
    samples : int, optional
        Number of output samples, uniform in time, both ends included
        (default ``200 * periods + 1``).
    method : {"chebyshev", "ivp"}
        Integrator (see module docstring).
    rtol : float
        Relative accuracy target, in (0, 1e-3].
    drag : LinearDrag, optional
        A linear drag on the hull (beyond the paper; :mod:`saucer_edu.core.drag`). Then the
        total momentum obeys :math:`d\mathbf P/dt = -\mathbb C(\varphi)\dot{\mathbf X}`
        from :math:`\mathbf P(0) = 0` and the angular momentum about the centroid
        :math:`d\ell/dt = -c_\varphi\dot\varphi - (\dot{\mathbf X}\times\mathbf P)_z`; the
        system no longer separates into stages, so it is integrated by DOP853 whatever
        ``method`` says. ``None`` (default): the ideal fluid, exactly as without the argument.
    steer : {"angle", "spin"}, optional
        With drag only: ``"angle"`` holds the body angle to the gait's :math:`\varphi(\tau)`
        (the spin is what that takes; default for Zigzag, SmoothStart, Tumbling), ``"spin"``
        plays the gait's ideal-fluid spin :math:`\sigma(\tau)` as it is and lets
        :math:`\varphi` follow (default, and the only choice, for Controls).

    Returns
    -------
    Trajectory
        With :math:`\mathbf X(0) = 0` and :math:`\varphi(0)` = ``gait.phi0``. With drag,
        ``info`` holds ``"P"`` (momentum, shape (2, samples)), ``"ell"`` (angular momentum
        about the centroid), ``"drag"`` and ``"steer"``; ``X0``, ``U_star``, ``V_star`` are
        then the kinematic formulas of eqs. ``XYdot1``, ``XYdot2`` only (with
        :math:`\mathbf P \ne 0` the velocity is no longer :math:`\dot{\mathbf X}_0 + \mathbf V_*`).

    Raises
    ------
    ValueError
        For a non-positive or non-finite ``omega``/``periods``, too few samples, an
        unknown method or a bad ``rtol``, ``drag`` or ``steer``.
    """
    v.instance("robot", robot, Robot, v.ROBOT)
    v.instance("gait", gait, Gait, v.GAIT)
    w = v.positive("omega", omega)
    P = v.positive("periods", periods)
    if P > 10_000:
        raise ValueError(f"periods must be at most 10000, got {periods!r}")
    n = int(200 * P) + 1 if samples is None else v.positive_int("samples", samples)
    if n < 2 or n > 2_000_000:
        raise ValueError(f"samples must be between 2 and 2000000, got {samples!r}")
    tol = v.positive("rtol", rtol)
    if tol > 1e-3:
        raise ValueError(f"rtol must be at most 1e-3, got {rtol!r}")
    t_end = P * 2.0 * np.pi / w
    t = _sample_times(P, w, n)
    if method not in ("chebyshev", "ivp"):
        raise ValueError(f"method must be 'chebyshev' or 'ivp', got {method!r}")
    if drag is not None:
        if not isinstance(drag, LinearDrag):
            raise ValueError(f"drag must be a saucer_edu.LinearDrag or None, got {drag!r}")
        return simulate_drag(robot, gait, w, t, drag, check_steer(gait, steer), max(tol, 1e-13))
    if steer is not None:
        raise ValueError(f"steer is for simulations with drag, got steer={steer!r} and no drag")
    if method == "chebyshev":
        res = _simulate_chebyshev(robot, gait, w, t_end, t, max(tol, 1e-15))
    else:
        res = _simulate_ivp(robot, gait, w, t_end, t, max(tol, 1e-13))
    tau = w * t
    xi, eta, xi_t, eta_t, sigma = _controls(gait, robot, tau, w)
    phi = res["phi"]
    Om = kin.body_rate(robot, xi, eta, xi_t, eta_t, sigma)
    U, V = kin.lab_velocity(robot, phi, xi, eta, xi_t, eta_t, Om)
    X0, Y0 = kin.inertial_displacement(robot, phi, xi, eta)
    Us, Vs = kin.active_velocity(robot, phi, xi_t, eta_t)
    return Trajectory(
        t=t,
        tau=tau,
        X=res["X"],
        Y=res["Y"],
        phi=phi,
        xi=xi,
        eta=eta,
        sigma=sigma,
        spin=res["spin"],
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
        info=res["info"],
    )
