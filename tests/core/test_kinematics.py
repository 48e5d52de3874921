"""Identities of Section 2 (eqs. uv0 -- inertial, L3a, dotphi) checked on random states."""

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu.core import kinematics as kin

rng = np.random.default_rng(7)
N = 50
xi, eta, xi_t, eta_t, phi, phi_t, sig = rng.normal(size=(7, N))


def test_XYdot1_two_forms(robot):
    r = robot
    X0, Y0 = kin.inertial_displacement(r, phi, xi, eta)
    x, y = kin.rotate(phi, xi, eta)
    np.testing.assert_allclose(X0, -r.Lambda * xi * np.cos(phi) - r.lambda1 * x, atol=1e-14)
    np.testing.assert_allclose(Y0, -r.Lambda * xi * np.sin(phi) - r.lambda1 * y, atol=1e-14)
    # eq. inertial
    np.testing.assert_allclose(X0**2 + Y0**2, (r.lambda2 * xi) ** 2 + (r.lambda1 * eta) ** 2, rtol=1e-13)
    assert np.all(X0**2 + Y0**2 < xi**2 + eta**2)


def test_split_of_body_velocity(robot):
    """eq. XYdot: V^b = dX0/dt + V*, with dX0/dt by the chain rule."""
    r = robot
    U, V = kin.lab_velocity(r, phi, xi, eta, xi_t, eta_t, phi_t)
    h = 1e-6
    Xp = np.array(kin.inertial_displacement(r, phi + h * phi_t, xi + h * xi_t, eta + h * eta_t))
    Xm = np.array(kin.inertial_displacement(r, phi - h * phi_t, xi - h * xi_t, eta - h * eta_t))
    dX0 = (Xp - Xm) / (2 * h)
    Us, Vs = kin.active_velocity(r, phi, xi_t, eta_t)
    np.testing.assert_allclose(U, dX0[0] + Us, atol=1e-8)
    np.testing.assert_allclose(V, dX0[1] + Vs, atol=1e-8)
    np.testing.assert_allclose(Us**2 + Vs**2, r.Lambda**2 * (xi_t**2 + eta_t**2), rtol=1e-12)


def test_zero_momentum_and_angular_momentum(robot):
    """uv0 makes P = 0; dotphi makes L = 0 at X = 0 (eqs. momentum1, L3a)."""
    r = robot
    Om = kin.body_rate(r, xi, eta, xi_t, eta_t, sig)
    U, V = kin.lab_velocity(r, phi, xi, eta, xi_t, eta_t, Om)
    Px, Py = kin.total_momentum(r, phi, U, V, xi, eta, xi_t, eta_t, Om)
    scale = r.m * np.max(np.abs([xi_t, eta_t])) * (1 + np.max(np.abs(Om)))
    assert np.max(np.abs(Px)) < 1e-13 * scale and np.max(np.abs(Py)) < 1e-13 * scale
    # With P = 0 the angular momentum does not depend on the origin.
    for X, Y in [(0.0, 0.0), (3.0, -2.0)]:
        L = kin.total_angular_momentum(r, X, Y, phi, U, V, xi, eta, xi_t, eta_t, Om, sig)
        assert np.max(np.abs(L)) < 1e-12 * (r.J * np.max(np.abs(Om)) + r.j * np.max(np.abs(sig)))


def test_body_rate_depends_on_sigma_sign():
    r = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)
    assert kin.body_rate(r, 0.0, 0.0, 0.0, 0.0, 1.0) == pytest.approx(-r.j / r.J)
