"""Total momentum and angular momentum rebuilt from simulated trajectories stay at zero.

Velocities are taken by differentiating the sampled X(t), Y(t), phi(t) (degree-9 spline),
independently of the integrator; tolerance 1e-8 of the momentum scale m * max|dx/dt|.
"""

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu.core import kinematics as kin
from support import derivative_of_samples

pytestmark = pytest.mark.slow  # momentum and angular momentum along integrated trajectories


def _rebuilt(robot, gait, omega, method):
    tr = se.simulate(robot, gait, omega=omega, periods=1, samples=1201, method=method)
    U = derivative_of_samples(tr.t, tr.X)
    V = derivative_of_samples(tr.t, tr.Y)
    Om = derivative_of_samples(tr.t, tr.phi)
    P = kin.total_momentum(robot, tr.phi, U, V, tr.xi, tr.eta, tr.xi_t, tr.eta_t, Om)
    L = kin.total_angular_momentum(
        robot, tr.X, tr.Y, tr.phi, U, V, tr.xi, tr.eta, tr.xi_t, tr.eta_t, Om, tr.sigma
    )
    p_scale = robot.m * np.max(np.hypot(tr.xi_t, tr.eta_t))
    l_scale = robot.J * np.max(np.abs(Om)) + robot.j * np.max(np.abs(tr.sigma))
    return np.max(np.abs(P)) / p_scale, np.max(np.abs(L)) / l_scale


def test_conservation_chebyshev(robot, gait, omega):
    p, ang = _rebuilt(robot, gait, omega, "chebyshev")
    assert p < 1e-8 and ang < 1e-8, (p, ang)


def test_conservation_ivp(robot, gait):
    p, ang = _rebuilt(robot, gait, 1.0, "ivp")
    assert p < 1e-8 and ang < 1e-8, (p, ang)


def test_conservation_detects_a_wrong_trajectory(robot):
    """The check can fail: shifting the body angle by 1e-3 breaks momentum conservation."""
    g = se.Zigzag(psi=0.3, phi_hat=1.0, b={1: 0.5})
    tr = se.simulate(robot, g, omega=1.0, periods=1, samples=1201)
    U = derivative_of_samples(tr.t, tr.X)
    V = derivative_of_samples(tr.t, tr.Y)
    P = kin.total_momentum(robot, tr.phi + 1e-3, U, V, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega)
    assert np.max(np.abs(P)) / (robot.m * np.max(np.hypot(tr.xi_t, tr.eta_t))) > 1e-5
