"""Robot parameters and derived quantities (eqs. uv0, Lambda, dotphi, Example 6)."""

import math

import numpy as np
import pytest

import saucer_edu as se


def test_derived_quantities_match_definitions(robot):
    r = robot
    M1, M2 = r.M + r.mu1, r.M + r.mu2
    assert r.lambda1 == pytest.approx(r.m / (r.m + M1), rel=1e-15)
    assert r.lambda2 == pytest.approx(r.m / (r.m + M2), rel=1e-15)
    # eq. Lambda, second form
    assert r.Lambda == pytest.approx(r.m * (r.mu1 - r.mu2) / ((r.m + M1) * (r.m + M2)), rel=1e-13, abs=1e-16)
    # eq. Lambda: delta_i = m M_i / (m + M_i)
    assert r.delta1 == pytest.approx(r.m * M1 / (r.m + M1), rel=1e-15)
    assert r.delta2 == pytest.approx(r.m * M2 / (r.m + M2), rel=1e-15)
    assert r.J == pytest.approx(r.J_body + r.J_fluid + r.j, rel=1e-15)
    assert 0 < r.lambda1 < 1 and 0 < r.lambda2 < 1


@pytest.mark.parametrize("g", [0.1, 0.5, 1.0, 3.0])
@pytest.mark.parametrize("h", [0.5, 1.0, 2.0, 5.0])
def test_from_ellipse_Lambda_formula(g, h):
    """Example 6: Lambda = g(1-h)/((1+g)(1+h)) for the neutrally buoyant ellipse."""
    r = se.Robot.from_ellipse(mass_ratio=g, aspect=h, alpha=0.7, density=997.0)
    assert r.m / r.M == pytest.approx(g, rel=1e-14)
    assert r.total_mass == pytest.approx(997.0 * math.pi * 0.7 * 0.7 / h, rel=1e-14)
    assert r.mu2 / r.mu1 == pytest.approx(h * h, rel=1e-14)
    assert r.Lambda == pytest.approx(se.examples.ellipse_Lambda(g, h), rel=1e-13, abs=1e-16)


def test_example6_Lambda_is_minus_one_ninth():
    r = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)
    assert r.Lambda == pytest.approx(-1 / 9, rel=1e-14)
    assert r.semi_axes == (1.0, 0.5)


@pytest.mark.parametrize("l1,l2", [(2 / 9, 1 / 9), (0.1, 0.3), (0.45, 0.45), (0.05, 0.9)])
def test_from_lambdas_roundtrip(l1, l2):
    r = se.Robot.from_lambdas(l1, l2)
    assert (r.lambda1, r.lambda2) == pytest.approx((l1, l2), rel=1e-13)
    assert r.total_mass == pytest.approx(1.0, rel=1e-14)
    a, b = r.semi_axes
    assert min(a, b) == pytest.approx(1.5)
    # neutral buoyancy of an ellipse: rho pi a b = M + m, with mu1 = rho pi b^2
    rho_pi = r.mu1 / b**2
    assert rho_pi * a * b == pytest.approx(r.total_mass, rel=1e-12)
    assert r.mu2 == pytest.approx(rho_pi * a * a, rel=1e-12)


def test_from_lambdas_heavier_body():
    r = se.Robot.from_lambdas(0.6, 0.5, actuator_mass=0.8)
    assert (r.lambda1, r.lambda2) == pytest.approx((0.6, 0.5), rel=1e-13)
    assert r.m == pytest.approx(0.8)


def test_set_returns_modified_copy():
    r = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)
    r2 = r.set(m=0.25)
    assert r.m == 0.5 and r2.m == 0.25 and r2.mu2 == 1.2


def test_circle_has_no_locomotion():
    """Section 2: for a circular body Lambda = 0 and X + lambda1 x = 0."""
    r = se.Robot.from_ellipse(mass_ratio=0.3, aspect=1.0)
    assert r.Lambda == 0.0
    g = se.Zigzag(psi=0.2, phi_hat=1.0, b={1: 0.3})
    tr = se.simulate(r, g, periods=1, samples=101)
    x, y = se.kinematics.rotate(tr.phi, tr.xi, tr.eta)
    np.testing.assert_allclose(tr.X + r.lambda1 * x, tr.X[0] + r.lambda1 * x[0], atol=1e-13)
    np.testing.assert_allclose(tr.Y + r.lambda1 * y, tr.Y[0] + r.lambda1 * y[0], atol=1e-13)
