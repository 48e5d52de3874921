"""Every closed form of Section 3 against numerical integration of the equations of motion.

Tolerance: relative 1e-8 on mean velocities and energy ratios (seen: ~1e-14).
"""

import numpy as np
import pytest

import saucer_edu as se
from support import scale_of

pytestmark = pytest.mark.slow  # every closed form against the integrated equations of motion

RTOL = 1e-8


def _close(a, b, scale, rtol=RTOL):
    assert np.max(np.abs(np.asarray(a) - np.asarray(b))) <= rtol * scale, (a, b)


def test_mean_velocity_matches_simulation(robot, gait, omega):
    tr = se.simulate(robot, gait, omega=omega, periods=2)
    expected = gait.mean_velocity(robot, omega)
    scale = abs(omega * robot.Lambda) * scale_of(robot, gait)
    _close(tr.mean_velocity(), expected, scale)


def test_mean_velocity_matches_independent_ivp_solver(robot, gait):
    """The same against scipy's DOP853 on the coupled ODE (one frequency keeps it fast)."""
    omega = 1.7
    tr = se.simulate(robot, gait, omega=omega, periods=1, method="ivp")
    scale = abs(omega * robot.Lambda) * scale_of(robot, gait)
    _close(tr.mean_velocity(), gait.mean_velocity(robot, omega), scale)


def test_body_angle_follows_prescription(robot, gait, omega):
    """The spin sigma of the inverse method makes the integrated body angle the prescribed one."""
    tr = se.simulate(robot, gait, omega=omega, periods=1, samples=301)
    np.testing.assert_allclose(tr.phi, gait.phi(tr.tau), atol=1e-10)


def test_sigma_closed_form_equals_inverse_method(robot, gait, omega):
    """eqs. V-tumbl (sigma = omega(J + 2 nu)/j) and dotphi1 against eq. phi-tilde."""
    tau = np.linspace(0, 2 * np.pi, 97)
    s1 = gait.sigma(robot, tau, omega)
    s2 = gait.sigma_inverse(robot, tau, omega)
    np.testing.assert_allclose(s1, s2, rtol=1e-12, atol=1e-12 * np.max(np.abs(s2)))


def test_energy_ratio_matches_simulation(robot, gait):
    tr = se.simulate(robot, gait, omega=1.3, periods=1, samples=2049)
    assert tr.energy_ratio() == pytest.approx(gait.energy_ratio(robot), rel=RTOL, abs=1e-12)


def test_inertial_displacement_and_active_velocity(robot, gait, omega):
    """eqs. XYdot1, XYdot2 from the gait agree with those rebuilt from the simulation,
    and X - X0 - int V* is constant (eq. XYdot)."""
    tr = se.simulate(robot, gait, omega=omega, periods=1, samples=401)
    X0 = gait.inertial_displacement(robot, tr.tau)
    Vs = gait.active_velocity(robot, tr.tau, omega)
    np.testing.assert_allclose(X0, [tr.X0, tr.Y0], atol=1e-10)
    np.testing.assert_allclose(Vs, [tr.U_star, tr.V_star], atol=1e-10 * max(1.0, omega))
    ex = se.exact_trajectory(robot, gait, omega, periods=1, samples=401)
    L = scale_of(robot, gait)
    np.testing.assert_allclose(ex.X, tr.X, atol=1e-10 * L)
    np.testing.assert_allclose(ex.Y, tr.Y, atol=1e-10 * L)
    np.testing.assert_allclose(ex.spin, tr.spin, atol=1e-9 * max(1.0, np.max(np.abs(tr.spin))))


def test_tumbling_active_velocity_is_constant(robot, omega):
    """eq. V-tumbl: V* = omega Lambda (eta0, xi0) at every instant, no oscillation."""
    g = se.Tumbling(xi0=0.3, eta0=0.8)
    tr = se.simulate(robot, g, omega=omega, periods=1, samples=101)
    expected = omega * robot.Lambda * np.array([0.8, 0.3])
    np.testing.assert_allclose(tr.U_star, expected[0], atol=1e-12)
    np.testing.assert_allclose(tr.V_star, expected[1], atol=1e-12)
    # actuator orbit in the lab turns at -2 omega (eq. contr-funct-1)
    x, y = se.kinematics.rotate(tr.phi, tr.xi, tr.eta)
    ang = np.unwrap(np.arctan2(y, x))
    np.testing.assert_allclose(np.diff(ang) / np.diff(tr.t), -2 * omega, rtol=1e-9)


def test_tumbling_nu_fourier_form(robot):
    g = se.Tumbling(xi0=0.4, eta0=-0.25)
    tau = np.linspace(0, 2 * np.pi, 50)
    direct = robot.delta1 * g.eta(tau) ** 2 + robot.delta2 * g.xi(tau) ** 2
    np.testing.assert_allclose(g.nu(robot, tau), direct, rtol=1e-13)


def test_zigzag_sigma_has_zero_mean(robot):
    """With phi = phi^ sin tau and single-harmonic zeta, <sigma> = 0 (text after dotphi1)."""
    g = se.Zigzag(psi=0.4, phi_hat=1.1, b={1: 0.7})
    tau = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    assert abs(np.mean(g.sigma(robot, tau, 1.0))) < 1e-12 * np.max(np.abs(g.sigma(robot, tau)))


def test_vectorised_mean_velocity_matches_scalar():
    r = se.Robot.from_lambdas(0.3, 0.1)
    psi = np.linspace(-np.pi, np.pi, 7)[:, None]
    ph = np.linspace(0, 4, 5)[None, :]
    a, b = {2: 0.3, 4: -0.1}, {1: 1.0, 3: 0.2}
    grid = se.zigzag_mean_velocity(r.Lambda, 2.0, psi, ph, a, b)
    assert grid.shape == (2, 7, 5)
    for i in range(7):
        for k in range(5):
            g = se.Zigzag(psi=float(psi[i, 0]), phi_hat=float(ph[0, k]), a=a, b=b)
            np.testing.assert_allclose(grid[:, i, k], g.mean_velocity(r, 2.0), atol=1e-16)


def test_exact_trajectory_many_periods_drift(robot, gait):
    ex = se.exact_trajectory(robot, gait, omega=2.0, periods=4, samples=2000)
    assert ex.X[0] == 0.0 and ex.Y[0] == 0.0
    np.testing.assert_allclose(
        ex.mean_velocity(), gait.mean_velocity(robot, 2.0), atol=1e-12 * scale_of(robot, gait)
    )


def test_dense_meshgrid_equals_open_grid():
    """The dense-grid path (one Bessel call per distinct phi_hat) gives the same numbers."""
    r = se.Robot.from_lambdas(0.3, 0.1)
    ph1 = np.linspace(0, 4, 40)[None, :]
    psi1 = np.linspace(-np.pi, np.pi, 40)[:, None]
    ph, psi = (x.copy() for x in np.broadcast_arrays(ph1, psi1))
    a, b = {2: 0.3}, {1: 1.0, 3: 0.2}
    dense = se.zigzag_mean_velocity(r.Lambda, 1.0, psi, ph, a, b)
    open_ = se.zigzag_mean_velocity(r.Lambda, 1.0, psi1, ph1, a, b)
    np.testing.assert_array_equal(dense, open_)
    g = se.Zigzag(psi=float(psi[7, 13]), phi_hat=float(ph[7, 13]), a=a, b=b)
    np.testing.assert_allclose(dense[:, 7, 13], g.mean_velocity(r), atol=1e-16)


def test_exact_trajectory_aligned_and_general_paths_agree(robot, gait):
    """2001 samples over 4 periods sit on a period-aligned grid (inverse-FFT path); 2000 do
    not (direct trigonometric sums). Both equal the simulation."""
    a = se.exact_trajectory(robot, gait, 1.3, periods=4, samples=2001)
    b = se.exact_trajectory(robot, gait, 1.3, periods=4, samples=2000)
    s = se.simulate(robot, gait, 1.3, periods=4, samples=2001)
    L = scale_of(robot, gait)
    np.testing.assert_allclose(a.X, s.X, atol=1e-11 * L)
    np.testing.assert_allclose(a.Y, s.Y, atol=1e-11 * L)
    np.testing.assert_allclose(a.spin, s.spin, atol=1e-10 * max(1.0, np.max(np.abs(s.spin))))
    np.testing.assert_allclose([a.X[-1], a.Y[-1]], [b.X[-1], b.Y[-1]], atol=1e-12 * L)
