"""The remaining displayed formulas of Sections 2-4, each checked numerically.

(The closed forms of Section 3 are in test_closed_forms.py, misprints in test_errata.py.)
"""

import math

import numpy as np
import pytest
from scipy import special

import saucer_edu as se
from saucer_edu.core import kinematics as kin

rng = np.random.default_rng(11)
xi, eta, xi_t, eta_t, phi, phi_t = rng.normal(size=(6, 40))


def _A_inv(phi, a, b):
    return kin.rotate(-phi, a, b)


def test_matrix4_actuator_velocity_in_body_axes(robot):
    """eq. matrix4: A^-1 (dX/dt + dx/dt) = (u + xi_t - eta phi_t, v + eta_t + xi phi_t)."""
    U, V = kin.lab_velocity(robot, phi, xi, eta, xi_t, eta_t, phi_t)
    xdx, xdy = kin._actuator_rel_velocity(phi, xi, eta, xi_t, eta_t, phi_t)
    vd = _A_inv(phi, U + xdx, V + xdy)
    u, v = kin.body_velocity(robot, xi, eta, xi_t, eta_t, phi_t)
    np.testing.assert_allclose(vd[0], u + xi_t - eta * phi_t, atol=1e-13)
    np.testing.assert_allclose(vd[1], v + eta_t + xi * phi_t, atol=1e-13)


def test_momentum1_body_axes_form(robot):
    """eq. momentum1 with arbitrary (u, v): body-axes components of the total momentum."""
    u, v = rng.normal(size=(2, 40))
    U, V = kin.rotate(phi, u, v)
    P = _A_inv(phi, *kin.total_momentum(robot, phi, U, V, xi, eta, xi_t, eta_t, phi_t))
    m, M1, M2 = robot.m, robot.M1, robot.M2
    np.testing.assert_allclose(P[0], (m + M1) * u + m * (xi_t - eta * phi_t), atol=1e-12)
    np.testing.assert_allclose(P[1], (m + M2) * v + m * (eta_t + xi * phi_t), atol=1e-12)


def test_L3a_form_of_angular_momentum(robot):
    """eqs. L2, L3a: with P = 0, L = -M2 v xi + M1 u eta + J phi_t + j sigma."""
    sigma = rng.normal(size=40)
    U, V = kin.lab_velocity(robot, phi, xi, eta, xi_t, eta_t, phi_t)
    u, v = kin.body_velocity(robot, xi, eta, xi_t, eta_t, phi_t)
    L = kin.total_angular_momentum(robot, 0.7, -0.2, phi, U, V, xi, eta, xi_t, eta_t, phi_t, sigma)
    L3a = -robot.M2 * v * xi + robot.M1 * u * eta + robot.J * phi_t + robot.j * sigma
    np.testing.assert_allclose(L, L3a, atol=1e-12)


def test_V_tilde_matrix_form(robot):
    """eq. V-tilde: V* = omega Lambda diag(1, -1) A^-1(phi) (xi_tau, eta_tau)."""
    omega = 2.3
    a, b = _A_inv(phi, xi_t, eta_t)
    Us, Vs = kin.active_velocity(robot, phi, omega * xi_t, omega * eta_t)
    np.testing.assert_allclose(Us, omega * robot.Lambda * a, atol=1e-13)
    np.testing.assert_allclose(Vs, -omega * robot.Lambda * b, atol=1e-13)


def test_contr_funct_1_actuator_in_lab_axes():
    """eq. contr-funct-1: x = A^2(phi) (xi0, eta0) for the tumbling gait."""
    g = se.Tumbling(xi0=0.4, eta0=-0.25)
    tau = np.linspace(0, 2 * np.pi, 33)
    x, y = kin.rotate(g.phi(tau), g.xi(tau), g.eta(tau))
    x2, y2 = kin.rotate(2 * g.phi(tau), 0.4, -0.25)
    np.testing.assert_allclose([x, y], [x2, y2], atol=1e-14)


@pytest.mark.parametrize("z", [0.3, 1.84, 4.0])
def test_bessel_jacobi_anger_series(z):
    """eq. Bessel (Watson p. 22)."""
    tau = np.linspace(0, 2 * np.pi, 50)
    n = np.arange(1, 40)[:, None]
    lhs_c = np.cos(z * np.sin(tau)) - special.j0(z)
    rhs_c = 2 * np.sum(special.jv(2 * n, z) * np.cos(2 * n * tau), axis=0)
    lhs_s = np.sin(z * np.sin(tau))
    rhs_s = 2 * np.sum(special.jv(2 * n - 1, z) * np.sin((2 * n - 1) * tau), axis=0)
    np.testing.assert_allclose(lhs_c, rhs_c, atol=1e-14)
    np.testing.assert_allclose(lhs_s, rhs_s, atol=1e-14)


def test_parseval_mean_square_of_active_velocity():
    """Second equality of eq. energy: <|V*|^2> = omega^2 Lambda^2 sum(a^2 + b^2)/2."""
    r = se.Robot.from_lambdas(0.3, 0.1)
    g = se.Zigzag(psi=0.2, phi_hat=1.3, a={1: 0.3, 2: -0.4}, b={1: 0.8, 5: 0.1})
    tr = se.simulate(r, g, omega=1.7, periods=1, samples=4097)
    ms = np.trapezoid(tr.U_star**2 + tr.V_star**2, tr.t) / tr.duration
    assert ms == pytest.approx((1.7 * r.Lambda) ** 2 * g.mean_square_zeta_tau(), rel=1e-10)


def test_odd_a_and_even_b_do_not_change_the_mean():
    """Text after eq. energy: a_{2n-1} and b_{2n} leave the mean velocity unchanged."""
    r = se.Robot.from_lambdas(0.3, 0.1)
    base = se.Zigzag(psi=0.4, phi_hat=1.5, a={2: 0.5}, b={1: 1.0})
    more = se.Zigzag(psi=0.4, phi_hat=1.5, a={1: 0.7, 2: 0.5, 3: -0.2}, b={1: 1.0, 2: 0.6})
    v1 = se.simulate(r, base, periods=1).mean_velocity()
    v2 = se.simulate(r, more, periods=1).mean_velocity()
    np.testing.assert_allclose(v1, v2, atol=1e-14)
    assert more.energy_ratio() > base.energy_ratio()


def test_zigzag_direction_set_without_turning_the_body():
    """'any change of locomotion direction ... does not require any changes of the robot's
    body orientation': the same phi(tau) swims in different directions for different psi."""
    r = se.Robot.from_lambdas(0.3, 0.1)
    dirs = []
    for psi in (0.0, 0.7, 1.4):
        g = se.Zigzag(psi=psi, phi_hat=1.2, b={1: 1.0})
        v = se.simulate(r, g, periods=1).mean_velocity()
        dirs.append(math.atan2(v[1], v[0]))
    assert len({round(d, 6) for d in dirs}) == 3


def test_example5_speed_is_quadratic_in_amplitudes():
    """Example 5: phi^ ~ b1 ~ eps gives |V*| ~ eps^2 with Lambda fixed."""
    r = se.Robot.from_lambdas(0.3, 0.1)
    eps = np.array([0.005, 0.01, 0.02, 0.04])
    speeds = [
        np.hypot(*se.simulate(r, se.Zigzag(psi=0.3, phi_hat=e, b={1: e}), periods=1).mean_velocity())
        for e in eps
    ]
    assert np.polyfit(np.log(eps), np.log(speeds), 1)[0] == pytest.approx(2.0, abs=0.01)


def test_intro_claim_ten_cm_per_second():
    """Introduction: a robot of size ~1 m moves at ~10 cm/s or faster (Example 6 numbers)."""
    est = se.examples.example6()
    assert est.speed_zigzag_max > 0.1 and est.speed_tumbling > 0.1
