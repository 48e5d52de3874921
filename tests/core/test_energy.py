"""The whole energy budget (core/energy.py) against the kinetic energy of the equations of
motion evaluated along simulate trajectories, for every gait family."""

import math

import numpy as np
import pytest
from scipy.integrate import simpson

import saucer_edu as se
from support import GAITS, ROBOTS, derivative_of_samples

pytestmark = pytest.mark.slow  # energy budgets by quadrature, checked against simulations

CONTROLS = {
    "controls-tumbles": se.Controls(
        xi=lambda t: 0.3 * np.cos(t) + 0.1 * np.sin(2 * t),
        eta=lambda t: 0.2 * np.sin(t),
        sigma=lambda t: 0.5 * np.cos(t) + 0.2,
        phi0=0.3,
    ),
    "controls-rail-like": se.Controls(
        xi=lambda t: 0.4 * np.sin(t),
        eta=lambda t: 0.1 * np.cos(2 * t),
        sigma=lambda t: -0.8 * np.sin(t) + 0.3 * np.cos(3 * t),
    ),
}
ALL_GAITS = GAITS | CONTROLS | {"most-efficient": se.Zigzag.most_efficient(psi=0.4, phi_hat=1.9158, terms=6)}


def _lab_energy(tr, robot, U, V, Om, xdot, ydot):
    """T from lab-frame velocities: the body's, the fluid's (in body axes), the actuator's."""
    c, s = np.cos(tr.phi), np.sin(tr.phi)
    u, w = c * U + s * V, -s * U + c * V
    return (
        0.5 * robot.M * (U**2 + V**2)
        + 0.5 * (robot.mu1 * u**2 + robot.mu2 * w**2)
        + 0.5 * (robot.J_body + robot.J_fluid) * Om**2
        + 0.5 * robot.m * (xdot**2 + ydot**2)
        + 0.5 * robot.j * (Om + tr.sigma) ** 2
    )


def _mean(y, t):
    return simpson(y, x=t) / (t[-1] - t[0])


@pytest.mark.parametrize("gait", list(ALL_GAITS.values()), ids=list(ALL_GAITS))
@pytest.mark.parametrize("robot", list(ROBOTS.values()), ids=list(ROBOTS))
def test_parts_add_up_to_the_kinetic_energy_along_a_simulation(robot, gait):
    omega = 1.3
    b = se.energy_budget(robot, gait, omega=omega)
    tr = se.simulate(robot, gait, omega=omega, periods=1, samples=4001)
    # lab positions of the actuator, differentiated without any physics
    xa = tr.X + np.cos(tr.phi) * tr.xi - np.sin(tr.phi) * tr.eta
    ya = tr.Y + np.sin(tr.phi) * tr.xi + np.cos(tr.phi) * tr.eta
    U, V = derivative_of_samples(tr.t, tr.X), derivative_of_samples(tr.t, tr.Y)
    Om = derivative_of_samples(tr.t, tr.phi)
    T_spline = _lab_energy(
        tr, robot, U, V, Om, derivative_of_samples(tr.t, xa), derivative_of_samples(tr.t, ya)
    )
    # the same with the velocities the integrator stored (eqs. uv, dotphi, matrix3)
    xd, yd = se.kinematics._actuator_rel_velocity(tr.phi, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega)
    T_stored = _lab_energy(tr, robot, tr.U, tr.V, tr.Omega, tr.U + xd, tr.V + yd)
    assert sum(b.parts().values()) == pytest.approx(b.total, rel=1e-15)
    assert b.total == pytest.approx(_mean(T_stored, tr.t), rel=1e-10)
    assert b.total == pytest.approx(_mean(T_spline, tr.t), rel=1e-7)
    # the split of the body translation, from the simulated centroid
    Vbar = tr.mean_velocity()
    np.testing.assert_allclose(b.mean_velocity, Vbar, atol=1e-10 * (1 + np.hypot(*Vbar)))
    assert b.body_translation_mean == pytest.approx(0.5 * robot.M * (Vbar @ Vbar), rel=1e-8, abs=1e-16)
    osc = 0.5 * robot.M * _mean((tr.U - Vbar[0]) ** 2 + (tr.V - Vbar[1]) ** 2, tr.t)
    assert b.body_translation_oscillating == pytest.approx(osc, rel=1e-9, abs=1e-14)
    # each part from the simulation's own velocities
    u, w = se.kinematics.rotate(-tr.phi, tr.U, tr.V)
    sim_parts = {
        "body_rotation": 0.5 * robot.J_body * tr.Omega**2,
        "fluid_added_mass": 0.5 * (robot.mu1 * u**2 + robot.mu2 * w**2),
        "fluid_added_inertia": 0.5 * robot.J_fluid * tr.Omega**2,
        "actuator_translation": 0.5 * robot.m * ((tr.U + xd) ** 2 + (tr.V + yd) ** 2),
        "actuator_spin": 0.5 * robot.j * (tr.Omega + tr.sigma) ** 2,
    }
    for k, y in sim_parts.items():
        assert getattr(b, k) == pytest.approx(_mean(y, tr.t), rel=1e-9, abs=1e-14 * b.total), k


@pytest.mark.parametrize("name", list(GAITS) + ["most-efficient"])
def test_exact_gaits_mean_velocity_and_kinetic_energy_ratio(name):
    robot, gait = ROBOTS["lambdas"], ALL_GAITS[name]
    b = se.energy_budget(robot, gait, omega=2.0)
    np.testing.assert_allclose(b.mean_velocity, gait.mean_velocity(robot, 2.0), atol=1e-14)
    assert b.kinetic_energy_ratio == pytest.approx(
        b.total / (0.5 * robot.total_mass * b.mean_speed**2), rel=1e-15
    )
    assert b.kinetic_energy_ratio >= 1.0
    # the masses alone: at least the kinetic energy of their centre moving at the mean speed
    masses = b.body_translation_mean + b.body_translation_oscillating + b.actuator_translation
    assert masses >= 0.5 * robot.total_mass * b.mean_speed**2 * (1 - 1e-12)


@pytest.mark.parametrize("name", ["tumbling", "smooth-k5", "zigzag-rich", "most-efficient"])
def test_energies_scale_with_omega_squared_and_cot_does_not(name):
    """Exact gaits: every velocity and the spin sigma scale with omega (Controls prescribe
    sigma in rad/s, so they do not)."""
    robot, gait = ROBOTS["design-doc"], ALL_GAITS[name]
    b1, b3 = se.energy_budget(robot, gait, 1.0), se.energy_budget(robot, gait, 3.0)
    for k, x in b1.parts().items():
        assert getattr(b3, k) == pytest.approx(9 * x, rel=1e-11, abs=1e-15), k
    assert b3.kinetic_energy_ratio == pytest.approx(b1.kinetic_energy_ratio, rel=1e-10)


def test_whole_periods_give_the_same_means():
    robot, gait = ROBOTS["heavy-actuator"], GAITS["zigzag-design"]
    b1, b3 = se.energy_budget(robot, gait, periods=1), se.energy_budget(robot, gait, periods=3)
    for k, x in b1.parts().items():
        assert getattr(b3, k) == pytest.approx(x, rel=1e-12), k


def test_tumbling_budget_in_closed_form():
    """Tumbling: V_* constant, so the mean body translation is M omega^2 Lambda^2 r^2 / 2; the
    body turns at -omega (rotation energy J^b omega^2 / 2); the spin is sigma of eq. V-tumbl."""
    robot, g, w = ROBOTS["ellipse-SI"], GAITS["tumbling"], 0.7
    b = se.energy_budget(robot, g, omega=w)
    r2 = g.xi0**2 + g.eta0**2
    assert b.body_translation_mean == pytest.approx(0.5 * robot.M * (w * robot.Lambda) ** 2 * r2, rel=1e-13)
    assert b.body_rotation == pytest.approx(0.5 * robot.J_body * w**2, rel=1e-13)
    assert b.fluid_added_inertia == pytest.approx(0.5 * robot.J_fluid * w**2, rel=1e-13)
    tau = np.linspace(0, 2 * np.pi, 4097)
    spin = 0.5 * robot.j * (g.sigma(robot, tau, w) - w) ** 2
    assert b.actuator_spin == pytest.approx(simpson(spin, x=tau) / (2 * np.pi), rel=1e-12)
    assert g.energy_ratio() == 0.0 and b.body_translation_oscillating > 0  # X0 still oscillates


def test_kinetic_energy_series_for_charts():
    robot, g = ROBOTS["lambdas"], GAITS["smooth-k3"]
    tau = np.linspace(0, 2 * np.pi, 129)
    k = se.kinetic_energy(robot, g, tau, omega=1.0)
    assert set(k) == {
        "body_translation",
        "body_rotation",
        "fluid_added_mass",
        "fluid_added_inertia",
        "actuator_translation",
        "actuator_spin",
        "total",
    }
    assert all(v.shape == tau.shape and np.all(v >= 0) for v in k.values())
    np.testing.assert_allclose(k["total"], sum(v for n, v in k.items() if n != "total"))
    # a smooth start starts from rest (eq. rest)
    assert k["total"][0] == pytest.approx(0.0, abs=1e-28)
    assert list(se.ENERGY_PARTS) == list(se.energy_budget(robot, g).parts())
    fr = se.energy_budget(robot, g).fractions()
    assert sum(fr.values()) == pytest.approx(1.0, rel=1e-14)


def test_no_mean_motion_gives_an_infinite_ratio():
    robot = ROBOTS["lambdas"]
    g = se.Zigzag(psi=0.3, phi_hat=1.84, a={1: 0.5})  # back and forth: no area, no travel
    b = se.energy_budget(robot, g)
    assert b.mean_speed < 1e-15
    assert math.isinf(b.kinetic_energy_ratio) or b.kinetic_energy_ratio > 1e20


@pytest.mark.parametrize("name", ["tumbling-default", "controls-tumbles"])
def test_L_total_changes_only_the_spin_energy(name):
    """The same motion with total angular momentum L: the actuator spins at sigma + L/j (eq.
    L3a), so along a simulated trajectory the rebuilt L1 is L, and only the spin part changes."""
    robot = ROBOTS["lambdas"]
    gait = {"tumbling-default": se.Tumbling(xi0=0.4, eta0=-0.25)} | CONTROLS
    g = gait[name]
    tr = se.simulate(robot, g, periods=1, samples=4001)
    c = -float(_mean(tr.sigma, tr.t))  # removes the mean self-rotation
    L = se.kinematics.total_angular_momentum(
        robot, tr.X, tr.Y, tr.phi, tr.U, tr.V, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega, tr.sigma + c
    )
    np.testing.assert_allclose(L, robot.j * c, atol=1e-12 * (1 + abs(robot.j * c)))
    b0 = se.energy_budget(robot, g)
    bl = se.energy_budget(robot, g, L_total=robot.j * c)
    assert bl.L_total == robot.j * c and b0.L_total == 0.0
    for k in se.ENERGY_PARTS:
        if k != "actuator_spin":
            assert getattr(bl, k) == getattr(b0, k), k
    spin = _mean(0.5 * robot.j * (tr.Omega + tr.sigma + c) ** 2, tr.t)
    assert bl.actuator_spin == pytest.approx(spin, rel=1e-9)


def test_coasting_ratio_is_the_rigid_body_with_its_fluid():
    """A rigid body coasting along xi (eta): T = 1/2 (M + m) V^2 + 1/2 mu_i V^2 (the fluid's
    kinetic energy of an added mass), so the ratio is 1 + mu_i / (M + m)."""
    for robot in ROBOTS.values():
        V = 0.7
        T_xi = 0.5 * (robot.M + robot.m) * V**2 + 0.5 * robot.mu1 * V**2
        T_eta = 0.5 * (robot.M + robot.m) * V**2 + 0.5 * robot.mu2 * V**2
        ref = 0.5 * robot.total_mass * V**2
        assert se.energy.coasting_ratio(robot) == pytest.approx((T_xi / ref, T_eta / ref), rel=1e-14)
    R = se.examples.default_robot()
    assert se.energy.coasting_ratio(R) == pytest.approx((1.5, 3.0), rel=1e-12)
    with pytest.raises(ValueError, match="robot must be a saucer_edu.Robot"):
        se.energy.coasting_ratio("robot")


def test_L_total_must_be_finite():
    with pytest.raises(ValueError, match="L_total must be finite, got nan"):
        se.energy_budget(ROBOTS["lambdas"], se.Tumbling(xi0=0.4, eta0=-0.25), L_total=float("nan"))


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"omega": 0.0}, "omega must be positive, got 0.0"),
        ({"omega": float("inf")}, "omega must be finite, got inf"),
        ({"periods": 0.5}, "periods must be between 1 and 1000, got 0.5"),
        ({"periods": "x"}, "periods must be a real number, got 'x'"),
    ],
)
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        se.energy_budget(ROBOTS["lambdas"], GAITS["tumbling"], **kwargs)


def test_bad_objects():
    with pytest.raises(ValueError, match="robot must be a saucer_edu.Robot"):
        se.energy_budget("robot", GAITS["tumbling"])
    with pytest.raises(ValueError, match="gait must be a saucer_edu gait"):
        se.energy_budget(ROBOTS["lambdas"], {"b": 1})
    with pytest.raises(ValueError, match="tau must be finite"):
        se.kinetic_energy(ROBOTS["lambdas"], GAITS["tumbling"], [0.0, np.nan])


@pytest.mark.parametrize("name", ["tumbling", "zigzag-design", "smooth-k3", "most-efficient"])
def test_spin_energy_is_proportional_to_one_over_j(name):
    """Inverse-method gaits: j (Omega + sigma) does not depend on j (eq. phi-tilde with
    J = J^bf + j), so the spin part is exactly proportional to 1/j and nothing else moves."""
    robot, gait = ROBOTS["design-doc"], ALL_GAITS[name]
    b1 = se.energy_budget(robot, gait, 1.0)
    b4 = se.energy_budget(robot.set(j=4 * robot.j), gait, 1.0)
    assert b4.actuator_spin == pytest.approx(b1.actuator_spin / 4, rel=1e-12)
    for k in se.ENERGY_PARTS:
        if k != "actuator_spin":
            assert getattr(b4, k) == pytest.approx(getattr(b1, k), rel=1e-12, abs=1e-16), k


def test_the_energy_is_the_one_whose_momenta_give_the_equations_of_motion():
    """The kinetic energy checked above (lab form, _lab_energy) has, as derivatives with respect
    to the body's velocity (U, V) and rate Omega, the total momentum (eq. momentum) and the
    angular momentum about the centroid (eq. L1 with X = 0) that the library conserves -- at
    any velocities, not only zero-momentum ones. T is quadratic, so central differences are
    exact up to round-off."""
    robot = ROBOTS["heavy-actuator"]
    rng = np.random.default_rng(3)

    class _S:  # the fields _lab_energy reads
        pass

    for _ in range(5):
        phi, xi, eta, xi_t, eta_t, sigma, U, V, Om = rng.normal(size=9)
        tr = _S()
        tr.phi, tr.sigma = np.array(phi), np.array(sigma)

        def T(U, V, Om, tr=tr, c=(phi, xi, eta, xi_t, eta_t)):
            xd, yd = se.kinematics._actuator_rel_velocity(*c, Om)
            return _lab_energy(tr, robot, U, V, Om, U + xd, V + yd)

        h = 1e-3
        dU = (T(U + h, V, Om) - T(U - h, V, Om)) / (2 * h)
        dV = (T(U, V + h, Om) - T(U, V - h, Om)) / (2 * h)
        dO = (T(U, V, Om + h) - T(U, V, Om - h)) / (2 * h)
        P = se.kinematics.total_momentum(robot, phi, U, V, xi, eta, xi_t, eta_t, Om)
        L = se.kinematics.total_angular_momentum(robot, 0.0, 0.0, phi, U, V, xi, eta, xi_t, eta_t, Om, sigma)
        np.testing.assert_allclose([dU, dV, dO], [P[0], P[1], L], rtol=1e-9, atol=1e-11)


def test_rough_controls_are_refused_in_plain_words():
    """The quadrature guard: an integrand that never settles (noise) gives no number; a spin
    that merely jumps is integrated to about 1e-10 and accepted."""
    from saucer_edu.core import energy

    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="controls must be smooth, slowly varying functions of tau"):
        energy._mean(lambda t: rng.random((1, t.size)), 2 * np.pi)
    jump = se.Controls(
        xi=lambda t: 0.3 * np.sin(t), eta=lambda t: 0.1 + 0 * t, sigma=lambda t: 0.5 + np.sign(np.sin(t - 1))
    )
    b = se.energy_budget(ROBOTS["lambdas"], jump)
    tr = se.simulate(ROBOTS["lambdas"], jump, omega=1.0, periods=1, samples=400_001)
    T = _lab_energy(
        tr,
        ROBOTS["lambdas"],
        tr.U,
        tr.V,
        tr.Omega,
        *(
            np.array(se.kinematics._actuator_rel_velocity(tr.phi, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega))
            + np.array([tr.U, tr.V])
        ),
    )
    assert b.total == pytest.approx(np.trapezoid(T, tr.t) / tr.duration, rel=1e-8)
