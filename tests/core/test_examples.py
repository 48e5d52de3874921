"""Section 4: Examples 1-6 (corrected forms) against simulation and published numbers."""

import math

import numpy as np
import pytest
from scipy import special

import saucer_edu as se
from saucer_edu import examples as ex

R = se.Robot.from_lambdas(0.3, 0.12)


@pytest.mark.parametrize("case", ex.EXAMPLE1_CASES)
def test_example1_four_classes(case):
    coeffs = {2: 0.8, 4: 0.2} if case == "W2=0" else {1: 1.0, 3: -0.4}
    g = ex.example1_gait(case, 1.6, coeffs, psi=0.8)
    W1, W2 = g.W()
    v_sim = se.simulate(R, g, omega=1.5, periods=1).mean_velocity()
    v_cf = ex.example1_mean_velocity(case, R.Lambda, 1.5, W1, W2, g.psi)
    np.testing.assert_allclose(v_cf, v_sim, atol=1e-13)
    np.testing.assert_allclose(g.mean_velocity(R, 1.5), v_sim, atol=1e-13)


def test_example1_rail_along_axis_swims_perpendicular():
    """'oscillations along one main axis lead to locomotion along the other' (sine terms)."""
    for psi, axis in ((0.0, 1), (math.pi / 2, 0)):
        v = se.simulate(R, se.Zigzag(psi=psi, phi_hat=1.0, b={1: 1.0}), periods=1).mean_velocity()
        assert abs(v[1 - axis]) < 1e-13 and abs(v[axis]) > 1e-3


def test_example2_velocity_and_optimum():
    opt = ex.simplest_optimum()
    phs = np.linspace(0.1, 3.5, 35)
    speeds = [
        np.hypot(*se.simulate(R, ex.simplest_zigzag(0.3, p, 1.0), periods=1).mean_velocity()) for p in phs
    ]
    assert phs[int(np.argmax(speeds))] == pytest.approx(opt.phi_hat, abs=0.1)
    v = se.simulate(R, ex.simplest_zigzag(0.3, opt.phi_hat, 1.0), periods=1).mean_velocity()
    assert np.hypot(*v) == pytest.approx(0.5819 * abs(R.Lambda), rel=1e-4)
    # eq. V-sin direction (sin psi, cos psi)
    np.testing.assert_allclose(
        v / np.hypot(*v) * np.sign(R.Lambda), [math.sin(0.3), math.cos(0.3)], atol=1e-12
    )


def test_example2_sigma_has_three_harmonics():
    g = ex.simplest_zigzag(0.4, 1.2, 0.8)
    tau = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    c = np.fft.rfft(ex.simplest_sigma(R, tau, 1.0, 0.4, 1.2, 0.8)) / 64
    assert np.all(np.abs(c[4:]) < 1e-12) and abs(c[0]) < 1e-12
    assert np.all(np.abs(c[1:4]) > 1e-6)
    np.testing.assert_allclose(
        ex.simplest_sigma(R, tau, 1.0, 0.4, 1.2, 0.8), g.sigma(R, tau, 1.0), rtol=1e-12
    )


def test_example2_energy_ratio_formula():
    for p in (0.5, 1.0, 1.84, 3.0):
        g = ex.simplest_zigzag(0.2, p, 0.7)
        assert g.energy_ratio(R) == pytest.approx(float(ex.simplest_energy_ratio(p)), rel=1e-12)


def test_example3_smooth_vs_impulsive_same_mean_velocity():
    """The impulsive start is the smooth one a quarter period later: same mean velocity."""
    s = ex.smooth_start(0.3, 1.2, 0.5, 3)
    i = ex.impulsive_start(0.3, 1.2, 0.5, 3)
    for g in (s, i):
        v = se.simulate(R, g, periods=1).mean_velocity()
        np.testing.assert_allclose(v, g.mean_velocity(R), atol=1e-13)
    v = s.mean_velocity(R)
    np.testing.assert_allclose(i.mean_velocity(R), v, atol=1e-15)
    assert v[0] / v[1] == pytest.approx(math.tan(0.3))
    assert np.hypot(*v) == pytest.approx(abs(R.Lambda) * 0.5 * (special.j1(1.2) + special.jv(3, 1.2)))


def test_example4_linearisation_error_is_quadratic():
    """eq. linear-phi: relative error of the linear law ~ phi^2 / 8 (J1 = x/2 - x^3/16)."""
    errs = []
    phs = np.array([0.02, 0.04, 0.08, 0.16])
    for p in phs:
        v = se.simulate(R, ex.simplest_zigzag(0.3, p, 1.0), periods=1).mean_velocity()
        lin = ex.linear_mean_velocity(R.Lambda, 1.0, 0.3, p, 1.0)
        errs.append(np.hypot(*(v - lin)) / np.hypot(*lin))
    slope = np.polyfit(np.log(phs), np.log(errs), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.02)
    np.testing.assert_allclose(errs, phs**2 / 8, rtol=0.01)


def test_example4_epsilon_squared_law():
    """phi^ ~ eps and Lambda ~ eps (nearly circular body): |V| ~ eps^2."""
    eps = np.array([0.0025, 0.005, 0.01, 0.02])
    speeds = []
    for e in eps:
        r = se.Robot.from_ellipse(mass_ratio=0.5, aspect=1 + 4 * e)
        v = se.simulate(r, ex.simplest_zigzag(0.3, e, 1.0), periods=1).mean_velocity()
        speeds.append(np.hypot(*v))
    slope = np.polyfit(np.log(eps), np.log(speeds), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.05)


def test_example5_linear_spin_reproduces_linear_speed():
    ph, b1 = 0.01, 0.01
    g = ex.simplest_zigzag(0.3, ph, b1)
    tau = np.linspace(0, 2 * np.pi, 50)
    np.testing.assert_allclose(
        ex.linear_sigma(R, tau, 1.0, ph),
        g.sigma(R, tau, 1.0),
        rtol=2e-4,
        atol=1e-4 * abs(ex.linear_sigma_amplitude(R, 1, ph)),
    )


def test_example6_si_numbers():
    est = ex.example6()
    assert est.omega == pytest.approx(2 * math.pi)
    assert est.robot.semi_axes == (3.0, 1.5)
    assert est.robot.total_mass == pytest.approx(1000 * math.pi * 3.0 * 1.5)
    assert min(est.robot.semi_axes) > est.amplitude  # a 1 m orbit fits inside the hull
    tr = se.simulate(est.robot, se.Zigzag(psi=0.0, phi_hat=1.8412, b={1: 1.0}), omega=est.omega, periods=1)
    assert np.hypot(*tr.mean_velocity()) == pytest.approx(est.speed_zigzag_max, rel=1e-6)


def test_presets_are_consistent():
    ps = ex.presets()
    assert {"ex1-rail-xi", "ex2-simplest", "ex3-smooth", "ex6-engineering", "tumbling"} <= set(ps)
    for p in ps.values():
        tr = se.exact_trajectory(p.robot, p.gait, p.omega, periods=1, samples=257)
        np.testing.assert_allclose(
            tr.mean_velocity(), p.gait.mean_velocity(p.robot, p.omega), atol=1e-12 * max(1.0, p.omega)
        )


def test_example2_optimum_is_the_first_zero_of_J1_prime_to_round_off():
    """The Newton iteration of ``simplest_optimum`` (no scipy.optimize in a served kernel)
    against scipy's tabulated zero of J1' and a bracketing root finder."""
    from scipy import optimize, special

    opt = ex.simplest_optimum()
    assert opt.phi_hat == pytest.approx(float(special.jnp_zeros(1, 1)[0]), rel=1e-15)
    assert opt.phi_hat == pytest.approx(
        optimize.brentq(lambda z: special.jvp(1, z), 1.0, 3.0, xtol=1e-15), rel=1e-15
    )
    assert abs(special.jvp(1, opt.phi_hat)) < 1e-15
    assert opt.J1 == pytest.approx(0.5818652, abs=1e-7)


def test_example6_robot_carries_its_orbit_and_the_paper_size_does_not():
    """``example6``'s 6 m x 3 m hull keeps the whole actuator disc inside along the paper's 1 m
    orbit (touching at the ends of the minor axis); the earlier 5 m x 2.5 m hull, and any
    smaller one, does not. The speed is the paper's, whatever the size."""
    est = se.examples.example6()
    alpha, beta = est.robot.semi_axes
    disc = math.sqrt(2 * est.robot.j / est.robot.m)  # a uniform disc: j = m r^2 / 2
    assert disc == pytest.approx(alpha / 6, rel=1e-12)
    orbit = se.Tumbling(xi0=0.0, eta0=est.amplitude)
    assert est.amplitude + disc == pytest.approx(beta, rel=1e-12)
    assert se.examples.actuator_clearance(est.robot, orbit) == pytest.approx(0.0, abs=1e-12)
    small = se.examples.example6(alpha=2.5)
    gap = se.examples.actuator_clearance(small.robot, orbit)
    assert gap == pytest.approx(1.25 - 1.0 - 2.5 / 6, abs=1e-12)
    assert small.speed_tumbling == pytest.approx(est.speed_tumbling, rel=1e-12)
    caption = se.examples.presets()["ex6-engineering"].description
    assert "actuator disc stays inside the hull" in caption


@pytest.mark.parametrize("name", list(se.examples.presets()))
def test_every_preset_is_a_robot_that_can_be_built(name):
    """The actuator's disc stays inside the hull along the preset's whole orbit."""
    p = se.examples.presets()[name]
    size = max(p.robot.semi_axes)
    assert se.examples.actuator_clearance(p.robot, p.gait) >= -1e-12 * size, name


@pytest.mark.slow  # a dense boundary
def test_actuator_clearance_against_a_dense_boundary():
    """The nearest-point computation against brute force over 200 000 boundary points, and a
    disc that leaves the hull counts negative."""
    robot = se.Robot.from_ellipse(0.5, 2.0, alpha=1.0)
    a, b = robot.semi_axes
    t = np.linspace(0, 2 * np.pi, 200_000, endpoint=False)
    for g in (se.Zigzag(psi=0.7, phi_hat=1.2, b={1: 0.2, 3: 0.05}), se.Tumbling(xi0=0.1, eta0=-0.2)):
        tau = 2 * np.pi * np.arange(256) / 256
        x, y = g.xi(tau), g.eta(tau)
        brute = min(
            float(np.min(np.hypot(a * np.cos(t) - xi, b * np.sin(t) - yi)))
            for xi, yi in zip(x, y, strict=True)
        )
        r = math.sqrt(2 * robot.j / robot.m)
        gap = se.examples.actuator_clearance(robot, g, samples=256)
        assert gap == pytest.approx(brute - r, abs=1e-9)
    assert se.examples.actuator_clearance(robot, se.Tumbling(xi0=0.0, eta0=0.6)) < 0
    with pytest.raises(ValueError, match="samples must be an integer of at least 16, got 3"):
        se.examples.actuator_clearance(robot, se.Tumbling(xi0=0.0, eta0=0.1), samples=3)
