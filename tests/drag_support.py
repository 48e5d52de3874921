"""Quadratic drag, computed independently of the library (docs/drag.md, *Quadratic drag*).

The library models a linear drag only; these two functions are the checks of what the docs say
changes with an isotropic quadratic drag F = -k |Xdot| Xdot, the body angle held to the gait's.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

import saucer_edu as se


def _body_velocity(robot: se.Robot, gait, tau, P):
    phi, pt = gait.phi(tau), gait.phi_tau(tau)
    xi, eta, xt, et = gait.xi(tau), gait.eta(tau), gait.xi_tau(tau), gait.eta_tau(tau)
    c, s = np.cos(phi), np.sin(phi)
    Pxi, Peta = c * P[0] + s * P[1], -s * P[0] + c * P[1]
    m = robot.m
    u = (Pxi - m * (xt - eta * pt)) / (m + robot.M1)
    v = (Peta - m * (et + xi * pt)) / (m + robot.M2)
    return c * u - s * v, s * u + c * v


def quadratic_small_drag_speed(robot: se.Robot, gait, n: int = 4096) -> float:
    """Small-k limit (omega = 1): constant P with zero mean force <|Xdot| Xdot> = 0."""
    tau = 2 * np.pi * np.arange(n) / n

    def mean_force(P):
        U, V = _body_velocity(robot, gait, tau, P)
        sp = np.hypot(U, V)
        return [np.mean(sp * U), np.mean(sp * V)]

    P, _, ok, msg = fsolve(mean_force, [0.0, 0.0], full_output=True, xtol=1e-12)
    assert ok == 1 or np.max(np.abs(mean_force(P))) < 1e-14, msg
    U, V = _body_velocity(robot, gait, tau, P)
    return float(np.hypot(np.mean(U), np.mean(V)))


def quadratic_drag_speeds(robot: se.Robot, gait, k: float, periods: int) -> np.ndarray:
    """Speed over each period (omega = 1) from rest, integrating dP/dt = -k |Xdot| Xdot."""

    def rhs(t, y):
        U, V = _body_velocity(robot, gait, t, y[2:])
        sp = float(np.hypot(U, V))
        return [U, V, -k * sp * U, -k * sp * V]

    te = 2 * np.pi * np.arange(periods + 1)
    sol = solve_ivp(rhs, (0, te[-1]), [0.0, 0.0, 0.0, 0.0], t_eval=te, method="DOP853", rtol=1e-9, atol=1e-12)
    return np.hypot(np.diff(sol.y[0]), np.diff(sol.y[1])) / (2 * np.pi)
