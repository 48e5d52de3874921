r"""The equations of motion of Section 2, as pure array functions.

All functions broadcast over numpy arrays. Time derivatives are with respect to
dimensional time :math:`t` [s]; positions in [m]; angles in [rad].

These are the ground truth of the library: every closed form is tested against a
numerical integration of :func:`body_rate` and :func:`lab_velocity`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .robot import Robot

Array = NDArray[np.float64]


def body_rate(
    robot: Robot,
    xi: ArrayLike,
    eta: ArrayLike,
    xi_t: ArrayLike,
    eta_t: ArrayLike,
    sigma: ArrayLike,
) -> Array:
    r"""Body angular velocity from conservation of angular momentum (eq. ``dotphi``).

    .. math::
        \dot\varphi = \Omega = \frac{\delta_1\dot\xi\eta - \delta_2\xi\dot\eta - j\sigma}
                                    {J + \delta_1\eta^2 + \delta_2\xi^2}

    Parameters
    ----------
    robot : Robot
    xi, eta : array_like
        Actuator position in body axes [m].
    xi_t, eta_t : array_like
        Its time derivatives :math:`\dot\xi, \dot\eta` [m/s].
    sigma : array_like
        Actuator spin relative to the body [rad/s].

    Returns
    -------
    ndarray
        :math:`\dot\varphi` [rad/s].
    """
    xi, eta, xi_t, eta_t, sigma = map(np.asarray, (xi, eta, xi_t, eta_t, sigma))
    d1, d2 = robot.delta1, robot.delta2
    return (d1 * xi_t * eta - d2 * xi * eta_t - robot.j * sigma) / (robot.J + d1 * eta**2 + d2 * xi**2)


def body_velocity(
    robot: Robot,
    xi: ArrayLike,
    eta: ArrayLike,
    xi_t: ArrayLike,
    eta_t: ArrayLike,
    phi_t: ArrayLike,
) -> tuple[Array, Array]:
    r"""Body velocity in body axes from zero total momentum (eq. ``uv0``).

    .. math::
        u = \lambda_1(\eta\dot\varphi - \dot\xi),\qquad
        v = -\lambda_2(\xi\dot\varphi + \dot\eta)

    Returns
    -------
    (u, v) : tuple of ndarray
        Components along :math:`\xi, \eta` [m/s].
    """
    xi, eta, xi_t, eta_t, phi_t = map(np.asarray, (xi, eta, xi_t, eta_t, phi_t))
    return robot.lambda1 * (eta * phi_t - xi_t), -robot.lambda2 * (xi * phi_t + eta_t)


def rotate(phi: ArrayLike, a: ArrayLike, b: ArrayLike) -> tuple[Array, Array]:
    r"""Apply the rotation matrix :math:`\mathbb{A}(\varphi)` of eq. ``matrix2`` to (a, b)."""
    phi, a, b = map(np.asarray, (phi, a, b))
    c, s = np.cos(phi), np.sin(phi)
    return c * a - s * b, s * a + c * b


def lab_velocity(
    robot: Robot,
    phi: ArrayLike,
    xi: ArrayLike,
    eta: ArrayLike,
    xi_t: ArrayLike,
    eta_t: ArrayLike,
    phi_t: ArrayLike,
) -> tuple[Array, Array]:
    r"""Centroid velocity :math:`(U, V) = \dot{\mathbf X}` in lab axes (eq. ``uv``) [m/s]."""
    u, w = body_velocity(robot, xi, eta, xi_t, eta_t, phi_t)
    return rotate(phi, u, w)


def inertial_displacement(robot: Robot, phi: ArrayLike, xi: ArrayLike, eta: ArrayLike) -> tuple[Array, Array]:
    r"""Inertial displacement :math:`\mathbf X_0` (eq. ``XYdot1``) [m].

    .. math::
        \mathbf X_0 = -\mathbb{A}(\varphi)\begin{bmatrix}\lambda_2\xi\\ \lambda_1\eta\end{bmatrix}
    """
    phi, xi, eta = map(np.asarray, (phi, xi, eta))
    x0, y0 = rotate(phi, robot.lambda2 * xi, robot.lambda1 * eta)
    return -x0, -y0


def active_velocity(robot: Robot, phi: ArrayLike, xi_t: ArrayLike, eta_t: ArrayLike) -> tuple[Array, Array]:
    r"""Velocity of active motion :math:`\mathbf V_*` (eq. ``XYdot2``) [m/s].

    .. math::
        \mathbf V_* = \Lambda\begin{bmatrix}\dot\xi\cos\varphi + \dot\eta\sin\varphi\\
                                           \dot\xi\sin\varphi - \dot\eta\cos\varphi\end{bmatrix}
    """
    phi, xi_t, eta_t = map(np.asarray, (phi, xi_t, eta_t))
    c, s = np.cos(phi), np.sin(phi)
    lam = robot.Lambda
    return lam * (xi_t * c + eta_t * s), lam * (xi_t * s - eta_t * c)


def total_momentum(
    robot: Robot,
    phi: ArrayLike,
    U: ArrayLike,
    V: ArrayLike,
    xi: ArrayLike,
    eta: ArrayLike,
    xi_t: ArrayLike,
    eta_t: ArrayLike,
    phi_t: ArrayLike,
) -> tuple[Array, Array]:
    r"""Total momentum of body, fluid and actuator in lab axes (eq. ``momentum``) [kg/s].

    :math:`\mathbf P = \mathbb{A}(M_1u, M_2v)^T + m(\dot{\mathbf X} + \dot{\mathbf x})`,
    with :math:`(u, v) = \mathbb{A}^{-1}(U, V)`. Zero along every swimming motion.
    """
    phi, U, V = map(np.asarray, (phi, U, V))
    u, w = rotate(-phi, U, V)
    pbx, pby = rotate(phi, robot.M1 * u, robot.M2 * w)
    xdx, xdy = _actuator_rel_velocity(phi, xi, eta, xi_t, eta_t, phi_t)
    return pbx + robot.m * (U + xdx), pby + robot.m * (V + xdy)


def total_angular_momentum(
    robot: Robot,
    X: ArrayLike,
    Y: ArrayLike,
    phi: ArrayLike,
    U: ArrayLike,
    V: ArrayLike,
    xi: ArrayLike,
    eta: ArrayLike,
    xi_t: ArrayLike,
    eta_t: ArrayLike,
    phi_t: ArrayLike,
    sigma: ArrayLike,
) -> Array:
    r"""Total angular momentum about the lab origin (eq. ``L1``) [kg m/s].

    .. math::
        L = (\mathbf X\times\mathbf P^{bf})_z + ((\mathbf X+\mathbf x)\times\mathbf P^d)_z
            + J^{bf}\dot\varphi + j(\sigma + \dot\varphi)
    """
    X, Y, phi, U, V = map(np.asarray, (X, Y, phi, U, V))
    sigma, phi_t = np.asarray(sigma), np.asarray(phi_t)
    u, w = rotate(-phi, U, V)
    pbx, pby = rotate(phi, robot.M1 * u, robot.M2 * w)
    xdx, xdy = _actuator_rel_velocity(phi, xi, eta, xi_t, eta_t, phi_t)
    pdx, pdy = robot.m * (U + xdx), robot.m * (V + xdy)
    x, y = rotate(phi, xi, eta)
    J_bf = robot.J_body + robot.J_fluid
    return X * pby - Y * pbx + (X + x) * pdy - (Y + y) * pdx + J_bf * phi_t + robot.j * (sigma + phi_t)


def _actuator_rel_velocity(
    phi: ArrayLike,
    xi: ArrayLike,
    eta: ArrayLike,
    xi_t: ArrayLike,
    eta_t: ArrayLike,
    phi_t: ArrayLike,
) -> tuple[Array, Array]:
    r"""Actuator velocity relative to the centroid, lab axes (eq. ``matrix3``) [m/s].

    :math:`\dot{\mathbf x} = \mathbb{A}\dot{\boldsymbol\xi} + \dot\varphi\mathbb{A}'\boldsymbol\xi`.
    """
    phi_t = np.asarray(phi_t)
    xi, eta = np.asarray(xi), np.asarray(eta)
    return rotate(phi, np.asarray(xi_t) - phi_t * eta, np.asarray(eta_t) + phi_t * xi)
