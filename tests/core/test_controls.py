"""Student-supplied control functions (Controls) and the numerical derivative."""

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu.core.controls import derivative

R = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)


def test_derivative_accuracy():
    tau = np.linspace(0, 2 * np.pi, 101)
    for n in (1, 3, 6):
        err = np.max(np.abs(derivative(lambda t, n=n: np.sin(n * t), tau) - n * np.cos(n * tau)))
        assert err < 1e-11 * n


def test_controls_reproduce_exact_gait_without_derivatives():
    g = se.Zigzag(psi=0.3, phi_hat=1.84, a={2: 0.1}, b={1: 0.5})
    c = se.Controls(xi=g.xi, eta=g.eta, sigma=lambda t: g.sigma(R, t, 1.0), phi0=g.phi0)
    tr = se.simulate(R, c, periods=1, samples=201)
    np.testing.assert_allclose(tr.phi, g.phi(tr.tau), atol=1e-10)
    np.testing.assert_allclose(tr.mean_velocity(), g.mean_velocity(R), rtol=1e-9)
    np.testing.assert_allclose(c.mean_velocity(R), g.mean_velocity(R), rtol=1e-9)
    assert c.energy_ratio(R) == pytest.approx(g.energy_ratio(R), rel=1e-8)


def test_scalar_only_functions_work():
    import math

    c = se.Controls(xi=lambda t: 0.3 * math.cos(t), eta=lambda t: 0.2 * math.sin(2 * t), sigma=lambda t: 0.0)
    tr = se.simulate(R, c, periods=1, samples=51)
    assert np.all(np.isfinite(tr.X))


@pytest.mark.slow  # two integrators
def test_arbitrary_controls_two_integrators_agree():
    """No closed form: the Chebyshev integrator and scipy's DOP853 agree, and momenta vanish."""
    c = se.Controls(
        xi=lambda t: 0.4 * np.cos(t) + 0.1 * np.sin(3 * t),
        eta=lambda t: 0.3 * np.sin(t) ** 2,
        sigma=lambda t: 2.0 + 3.0 * np.cos(2 * t),
    )
    a = se.simulate(R, c, omega=1.3, periods=2, samples=101)
    b = se.simulate(R, c, omega=1.3, periods=2, samples=101, method="ivp")
    np.testing.assert_allclose(a.phi, b.phi, atol=1e-9)
    np.testing.assert_allclose(a.X, b.X, atol=1e-9)
    np.testing.assert_allclose(a.Y, b.Y, atol=1e-9)
    Px, Py = a.momentum()
    assert np.max(np.abs(Px)) < 1e-13 and np.max(np.abs(Py)) < 1e-13


def test_controls_fields_match_its_arguments():
    import dataclasses

    R = se.Robot.from_lambdas(2 / 9, 1 / 9)
    c = se.Controls(xi=np.cos, eta=np.sin, sigma=lambda t: 0.2 * np.cos(t))
    moved = dataclasses.replace(c, phi0=1.0)
    assert moved.phi0 == 1.0 and moved.xi_fn is np.cos and c.phi0 == 0.0
    other = dataclasses.replace(c, eta=np.cos)
    assert other.eta_fn is np.cos and other.xi_fn is np.cos
    # same controls, body turned by 1 rad at the start: the mean velocity turns with it
    v0, v1 = c.mean_velocity(R), moved.mean_velocity(R)
    rot = np.array([[np.cos(1.0), -np.sin(1.0)], [np.sin(1.0), np.cos(1.0)]])
    np.testing.assert_allclose(v1, rot @ v0, rtol=1e-8, atol=1e-12)
    with pytest.raises(ValueError, match="phi0"):
        dataclasses.replace(c, phi0=float("nan"))
