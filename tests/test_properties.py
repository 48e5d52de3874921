"""Property-based checks over random robots and Fourier coefficients (hypothesis)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import saucer_edu as se

pytestmark = pytest.mark.slow  # hypothesis: many simulations

pos = st.floats(0.05, 5.0)
nonneg = st.floats(0.0, 5.0)
robots = st.builds(
    se.Robot, M=pos, m=pos, mu1=nonneg, mu2=nonneg, J_body=nonneg, J_fluid=nonneg, j=st.floats(0.01, 2.0)
)
coef = st.floats(-1.0, 1.0).filter(lambda c: abs(c) > 1e-3)
fourier = st.dictionaries(st.integers(1, 6), coef, min_size=1, max_size=4)


@settings(max_examples=40, deadline=None)
@given(
    robot=robots,
    psi=st.floats(-np.pi, np.pi),
    phi_hat=st.floats(-3.0, 3.0),
    a=fourier,
    b=fourier,
    omega=st.floats(0.2, 8.0),
)
def test_zigzag_closed_forms_vs_simulation(robot, psi, phi_hat, a, b, omega):
    g = se.Zigzag(psi=psi, phi_hat=phi_hat, a=a, b=b)
    tr = se.simulate(robot, g, omega=omega, periods=1, samples=513)
    amp = sum(abs(c) for c in (*a.values(), *b.values()))
    scale = abs(omega * robot.Lambda) * amp + 1e-6 * omega * amp  # floor: round-off of X0
    assert np.max(np.abs(tr.mean_velocity() - g.mean_velocity(robot, omega))) <= 1e-8 * scale
    assert np.max(np.abs(tr.phi - g.phi(tr.tau))) <= 1e-9 * (1 + abs(phi_hat))
    if robot.Lambda != 0 and np.hypot(*g.mean_velocity(robot, omega)) > 1e-3 * scale:
        assert abs(tr.energy_ratio() - g.energy_ratio(robot)) <= 1e-6 * (1 + g.energy_ratio())
    Px, Py = tr.momentum()
    assert np.max(np.abs(Px)) + np.max(np.abs(Py)) <= 1e-11 * robot.m * omega * amp * 10


@settings(max_examples=30, deadline=None)
@given(robot=robots, xi0=st.floats(-2, 2), eta0=st.floats(-2, 2), omega=st.floats(0.2, 8.0))
def test_tumbling_vs_simulation(robot, xi0, eta0, omega):
    if abs(xi0) + abs(eta0) < 1e-3:
        return
    g = se.Tumbling(xi0=xi0, eta0=eta0)
    tr = se.simulate(robot, g, omega=omega, periods=1, samples=257)
    scale = (abs(omega * robot.Lambda) + 1e-6 * omega) * np.hypot(xi0, eta0)
    assert np.max(np.abs(tr.mean_velocity() - g.mean_velocity(robot, omega))) <= 1e-8 * scale
    np.testing.assert_allclose(tr.phi, -tr.tau, atol=1e-9 * (1 + tr.tau[-1]))


@settings(max_examples=25, deadline=None)
@given(
    robot=robots,
    psi=st.floats(-np.pi, np.pi),
    phi_hat=st.floats(-3.0, 3.0),
    zeta_hat=coef,
    k=st.sampled_from([3, 5, 7, 9, 11]),
)
def test_smooth_start_vs_simulation(robot, psi, phi_hat, zeta_hat, k):
    g = se.SmoothStart(psi=psi, phi_hat=phi_hat, zeta_hat=zeta_hat, k=k)
    tr = se.simulate(robot, g, omega=1.0, periods=1, samples=513)
    scale = (abs(robot.Lambda) + 1e-6) * abs(zeta_hat) * 2
    assert np.max(np.abs(tr.mean_velocity() - g.mean_velocity(robot))) <= 1e-8 * scale
