"""The ideal flow round the hull (core/flow.py): the kinematic condition, no circulation, the
1/r^2 decay, and the fluid's energy and impulse computed from the flow equal to the robot's own
added masses; which hull; tracers along simulated motions."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import simpson

import saucer_edu as se
from saucer_edu.core import kinematics as kin
from support import GAITS, ROBOTS

pytestmark = pytest.mark.slow  # flow fields and tracer paths at tight tolerances

#: Hulls (semi-axes along xi, eta) from the circle to slender ellipses both ways.
AXES = [(1.0, 1.0), (1.0, 0.5), (0.5, 1.0), (3.0, 1.5), (2.0, 0.2), (1.0, 0.02), (0.03, 1.5), (1.0, 0.999)]
#: Body velocities (U, V, Omega) in body axes.
MOTIONS = [
    (1.0, 0.0, 0.0),
    (0.0, 1.0, 0.0),
    (0.0, 0.0, 1.0),
    (0.3, -0.7, 1.3),
    (-2.5, 0.4, -0.6),
    (1e-3, 5.0, 20.0),
]


def _robot(a: float, b: float, rho: float = 1000.0) -> se.Robot:
    """A robot carrying the added masses of the ellipse (a, b) in a fluid of density rho."""
    rp = rho * math.pi
    return se.Robot(
        M=rp * a * b * 0.6,
        m=rp * a * b * 0.4,
        mu1=rp * b * b,
        mu2=rp * a * a,
        J_body=1.0,
        J_fluid=rp * (a * a - b * b) ** 2 / 8.0,
        j=0.1,
        semi_axes=(a, b),
    )


def _scale(flow) -> float:
    a, b = flow.semi_axes
    return abs(flow.U) + abs(flow.V) + abs(flow.Omega) * max(a, b)


CASES = [(ax, mo) for ax in AXES for mo in MOTIONS]
IDS = [f"{ax[0]}x{ax[1]}-U{mo[0]}V{mo[1]}W{mo[2]}" for ax, mo in CASES]


@pytest.mark.parametrize(("axes", "motion"), CASES, ids=IDS)
def test_normal_velocity_on_the_hull_is_the_bodys(axes, motion):
    flow = se.hull_flow(_robot(*axes), *motion)
    U, V, Om = motion
    xi, eta, nx, ny = flow.boundary(401)
    ds = np.hypot(nx, ny)
    u, v = flow.velocity(xi, eta)
    fluid = (u * nx + v * ny) / ds
    body = ((U - Om * eta) * nx + (V + Om * xi) * ny) / ds
    assert np.all(np.isfinite(fluid))
    np.testing.assert_allclose(fluid, body, rtol=0, atol=1e-10 * _scale(flow))
    # seen from the body the fluid only slides along the hull, which is a streamline
    ur, vr = flow.velocity(xi, eta, frame="body")
    np.testing.assert_allclose((ur * nx + vr * ny) / ds, 0.0, atol=1e-10 * _scale(flow))
    psi = flow.stream(xi, eta, frame="body")
    a, b = axes
    assert np.ptp(psi) <= 1e-10 * _scale(flow) * max(a, b)


@pytest.mark.parametrize(("axes", "motion"), CASES, ids=IDS)
def test_energy_and_impulse_from_the_flow_are_the_robots_added_masses(axes, motion):
    robot = _robot(*axes)
    U, V, Om = motion
    flow = se.hull_flow(robot, U, V, Om)
    T = 0.5 * (robot.mu1 * U**2 + robot.mu2 * V**2 + robot.J_fluid * Om**2)
    tol = 1e-10 * (robot.mu1 + robot.mu2 + robot.J_fluid / max(axes) ** 2) * _scale(flow) ** 2
    assert abs(flow.kinetic_energy() - T) <= tol
    np.testing.assert_allclose(
        flow.impulse(),
        [robot.mu1 * U, robot.mu2 * V],
        rtol=0,
        atol=1e-10 * (robot.mu1 + robot.mu2) * _scale(flow),
    )
    assert abs(flow.angular_impulse() - robot.J_fluid * Om) <= (
        1e-10 * (robot.mu2 + robot.mu1) * max(axes) * _scale(flow)
    )


@pytest.mark.parametrize("name", list(ROBOTS))
def test_the_library_robots_energy_and_impulse(name):
    """With each robot's own mu1, mu2, J^f (hull stored or found from the added masses)."""
    robot = ROBOTS[name]
    for U, V, Om in MOTIONS:
        flow = se.hull_flow(robot, U, V, Om)
        T = 0.5 * (robot.mu1 * U**2 + robot.mu2 * V**2 + robot.J_fluid * Om**2)
        assert flow.kinetic_energy() == pytest.approx(T, rel=1e-10, abs=1e-12)
        np.testing.assert_allclose(
            flow.impulse(),
            [robot.mu1 * U, robot.mu2 * V],
            rtol=1e-10,
            atol=1e-12 * (robot.mu1 + robot.mu2) * _scale(flow),
        )
        assert flow.angular_impulse() == pytest.approx(robot.J_fluid * Om, rel=1e-10, abs=1e-12)


def test_the_energy_is_the_area_integral_of_the_speed_squared():
    """-1/2 rho oint phi dphi/dn ds is 1/2 rho int |u|^2 dA: check the sign by the area integral."""
    flow = se.hull_flow(_robot(1.0, 0.5), 0.3, -0.7, 1.3)
    a, b = flow.semi_axes
    R, k = (a + b) / 2, (a - b) / (a + b)
    # in the Joukowski plane t = r e^{i th}, dA = |dz/dt|^2 r dr dth; |u|^2 |dz/dt|^2 = |dw/dt|^2
    r = np.exp(np.linspace(0.0, 12.0, 6001))
    th = 2 * np.pi * np.arange(256) / 256
    t = r[:, None] * np.exp(1j * th[None, :])
    z = R * (t + k / t)
    u, v = flow.velocity(z.real, z.imag)
    dzdt = R * (1 - k / t**2)
    integrand = (u**2 + v**2) * np.abs(dzdt) ** 2 * r[:, None] ** 2  # dr = r d(log r)
    inner = simpson(integrand, x=np.log(r), axis=0)
    T = 0.5 * flow.density * np.sum(inner) * 2 * np.pi / 256
    assert T == pytest.approx(flow.kinetic_energy(), rel=1e-9)


@pytest.mark.parametrize("axes", AXES)
def test_no_circulation_round_the_hull(axes):
    flow = se.hull_flow(_robot(*axes), 0.3, -0.7, 1.3)
    a, b = axes
    n = 2048
    th = 2 * np.pi * np.arange(n) / n
    for s in (1.0, 1.5, 4.0):  # the hull and ellipses round it
        xi, eta = s * a * np.cos(th), s * b * np.sin(th)
        u, v = flow.velocity(xi, eta)
        gamma = np.sum(u * (-s * a * np.sin(th)) + v * (s * b * np.cos(th))) * 2 * np.pi / n
        assert abs(gamma) <= 1e-10 * _scale(flow) * max(a, b), (s, gamma)


@pytest.mark.parametrize("axes", [(1.0, 0.5), (1.0, 1.0), (0.2, 2.0)])
def test_velocity_decays_like_one_over_r_squared(axes):
    a, b = axes
    U, V = 0.3, -0.7
    flow = se.hull_flow(_robot(a, b), U, V, 1.3)
    limit = (a + b) / 2 * abs(U * b + 1j * V * a)  # |dw/dz| r^2 -> R |U b + i V a|
    for ang in (0.0, 0.7, 2.0, -1.2):
        prev = None
        for r in (1e2, 1e3, 1e4):
            u, v = flow.velocity(r * math.cos(ang), r * math.sin(ang))
            err = abs(float(np.hypot(u, v)) * r * r / limit - 1.0)
            assert err < 20 * max(a, b) / r
            if prev is not None:
                assert err <= max(prev / 5, 1e-14)
            prev = err
    # turning alone, the velocity falls faster, like 1/r^3
    spin = se.hull_flow(_robot(a, b), 0.0, 0.0, 1.0)
    s1, s2 = (float(np.hypot(*spin.velocity(r, 0.3 * r))) for r in (1e2, 1e3))
    if a != b:
        assert s2 / s1 == pytest.approx(1e-3, rel=0.05)


def test_fluid_velocity_is_plus_the_gradient_of_the_potential_and_the_stream_function():
    flow = se.hull_flow(_robot(1.0, 0.5), 0.3, -0.7, 1.3)
    xi = np.array([1.3, -0.4, 0.2, 2.5])
    eta = np.array([0.1, 0.7, -0.9, 2.0])
    h = 1e-5
    u, v = flow.velocity(xi, eta)
    du = (flow.potential(xi + h, eta) - flow.potential(xi - h, eta)) / (2 * h)
    dv = (flow.potential(xi, eta + h) - flow.potential(xi, eta - h)) / (2 * h)
    np.testing.assert_allclose(du, u, atol=1e-8)
    np.testing.assert_allclose(dv, v, atol=1e-8)
    dpsi_eta = (flow.stream(xi, eta + h) - flow.stream(xi, eta - h)) / (2 * h)
    dpsi_xi = (flow.stream(xi + h, eta) - flow.stream(xi - h, eta)) / (2 * h)
    np.testing.assert_allclose(dpsi_eta, u, atol=1e-8)
    np.testing.assert_allclose(-dpsi_xi, v, atol=1e-8)
    # harmonic: the five-point Laplacian of phi vanishes
    h = 1e-3
    lap = (
        flow.potential(xi + h, eta)
        + flow.potential(xi - h, eta)
        + flow.potential(xi, eta + h)
        + flow.potential(xi, eta - h)
        - 4 * flow.potential(xi, eta)
    ) / h**2
    np.testing.assert_allclose(lap, 0.0, atol=1e-5)


def test_a_translating_circle_has_the_textbook_flow_and_a_turning_circle_moves_no_fluid():
    robot = _robot(1.0, 1.0)
    flow = se.hull_flow(robot, 2.0, 0.0, 0.0)
    r, th = 1.7, 0.4
    assert float(flow.potential(r * math.cos(th), r * math.sin(th))) == pytest.approx(
        -2.0 * math.cos(th) / r, rel=1e-13
    )
    spin = se.hull_flow(robot, 0.0, 0.0, 5.0)
    X, Y = np.meshgrid(np.linspace(-3, 3, 31), np.linspace(-3, 3, 31))
    u, v = spin.velocity(X, Y)
    outside = np.isfinite(u)
    assert outside.sum() > 700 and np.all(u[outside] == 0.0) and np.all(v[outside] == 0.0)
    assert spin.kinetic_energy() == 0.0 and robot.J_fluid == 0.0


def test_nan_inside_and_broadcasting():
    flow = se.hull_flow(_robot(1.0, 0.5), 1.0, 0.0, 0.0)
    xi = np.linspace(-2, 2, 9)[:, None]
    eta = np.linspace(-1, 1, 5)[None, :]
    u, v = flow.velocity(xi, eta)
    assert u.shape == v.shape == (9, 5)
    inside = (xi / 1.0) ** 2 + (eta / 0.5) ** 2 < 1
    assert np.all(np.isnan(u[inside])) and np.all(np.isfinite(u[~inside]))
    assert np.isnan(flow.potential(0.0, 0.0)) and np.isnan(flow.stream(0.5, 0.1))
    assert np.isfinite(flow.potential(1.0, 0.0))  # on the hull


def test_lab_helpers_rotate_consistently():
    flow = se.hull_flow(_robot(1.0, 0.5), 0.3, -0.7, 1.3)
    centre, ang = (2.0, -1.0), 0.8
    xi, eta = np.array([1.5, -0.3]), np.array([0.4, 1.1])
    X, Y = se.flow.to_lab(xi, eta, centre, ang)
    back = se.flow.to_body(X, Y, centre, ang)
    np.testing.assert_allclose(back, (xi, eta), atol=1e-14)
    uL, vL = flow.lab_velocity(X, Y, centre, ang)
    ub, vb = flow.velocity(xi, eta)
    np.testing.assert_allclose((uL, vL), kin.rotate(ang, ub, vb), atol=1e-14)


# ---- which hull ---------------------------------------------------------------------------
def test_a_robot_from_an_ellipse_uses_its_own_ellipse():
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=2.5)
    hull = se.hull_of(robot)
    assert hull.semi_axes == (2.5, 1.25) and hull.density == pytest.approx(1000.0, rel=1e-14)
    assert "own ellipse" in hull.source
    lam = se.Robot.from_lambdas(2 / 9, 1 / 9)
    assert se.hull_of(lam).semi_axes == lam.semi_axes


def test_a_robot_given_by_masses_gets_the_ellipse_whose_added_masses_they_are():
    robot = ROBOTS["design-doc"]  # mu1 = 0.3, mu2 = 1.2, J^f = 0.1, no semi-axes
    hull = se.hull_of(robot)
    a, b = hull.semi_axes
    assert a / b == pytest.approx(math.sqrt(robot.mu2 / robot.mu1), rel=1e-14)
    np.testing.assert_allclose(hull.added_masses, (robot.mu1, robot.mu2, robot.J_fluid), rtol=1e-14)
    assert "whose added masses" in hull.source
    heavy = se.hull_of(ROBOTS["heavy-actuator"])  # mu1 > mu2: the major axis is eta
    assert heavy.semi_axes[0] < heavy.semi_axes[1]


@pytest.mark.parametrize(
    ("changes", "words"),
    [
        ({"mu1": 0.5, "mu2": 0.5, "J_fluid": 0.1}, "circle"),
        ({"mu1": 0.5, "mu2": 0.5, "J_fluid": 0.0}, "radius"),
        ({"mu1": 0.3, "mu2": 1.2, "J_fluid": 0.0}, "J_fluid=0"),
        ({"mu1": 0.0}, "mu1=0.0"),
        ({"semi_axes": (1.0, 0.4)}, "semi_axes"),
    ],
)
def test_no_flow_when_no_ellipse_has_the_added_masses(changes, words):
    base = ROBOTS["design-doc"].set(**{"semi_axes": None, **changes})
    with pytest.raises(ValueError, match="no flow is drawn") as err:
        se.hull_flow(base, 1.0, 0.0, 0.0)
    assert words in str(err.value)


def test_a_circle_with_its_radius_stored_has_a_flow():
    robot = ROBOTS["design-doc"].set(mu1=0.5, mu2=0.5, J_fluid=0.0, semi_axes=(0.8, 0.8))
    flow = se.hull_flow(robot, 1.0, 0.0, 0.0)
    assert flow.density == pytest.approx(0.5 / (math.pi * 0.64), rel=1e-14)
    assert flow.kinetic_energy() == pytest.approx(0.25, rel=1e-12)


@pytest.mark.parametrize(("kwargs", "name"), [({"U": math.nan}, "U"), ({"Omega": "x"}, "Omega")])
def test_bad_velocities_name_the_parameter(kwargs, name):
    args = {"U": 1.0, "V": 0.0, "Omega": 0.0, **kwargs}
    with pytest.raises(ValueError, match=name):
        se.hull_flow(ROBOTS["ellipse-SI"], **args)


def test_bad_frame():
    flow = se.hull_flow(ROBOTS["ellipse-SI"], 1.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="frame"):
        flow.velocity(2.0, 0.0, frame="moon")


# ---- along a trajectory -------------------------------------------------------------------
@pytest.mark.parametrize("gait", ["zigzag-design", "tumbling", "smooth-k3"])
def test_fluid_impulse_along_the_motion_is_minus_the_solid_centre_of_mass_momentum(gait):
    """Zero total momentum: the fluid carries -(M + m) times the velocity of the centre of mass
    of body and actuator; over a period its mean is -(M + m) times the mean velocity."""
    robot = ROBOTS["ellipse-SI"]
    g = GAITS[gait]
    tr = se.simulate(robot, g, omega=2.0, periods=1, samples=257)
    fs = se.flow_along(tr, [2.0, 0.0], [0.0, 1.5])
    xd, yd = kin._actuator_rel_velocity(tr.phi, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega)
    Mt = robot.M + robot.m
    want = -np.stack([Mt * tr.U + robot.m * xd, Mt * tr.V + robot.m * yd], axis=1)
    np.testing.assert_allclose(fs.impulse, want, atol=1e-9 * np.max(np.abs(want)))
    mean = np.mean(fs.impulse[:-1], axis=0)  # periodic samples: the trapezoidal rule
    np.testing.assert_allclose(
        mean, -Mt * g.mean_velocity(robot, omega=2.0), atol=1e-9 * np.max(np.abs(want))
    )
    u, w = kin.rotate(-tr.phi, tr.U, tr.V)
    T = 0.5 * (robot.mu1 * u**2 + robot.mu2 * w**2 + robot.J_fluid * tr.Omega**2)
    np.testing.assert_allclose(fs.energy, T, rtol=1e-10)


def test_flow_along_body_and_lab_grids_agree():
    tr = se.simulate(ROBOTS["lambdas"], GAITS["zigzag-design"], omega=1.0, periods=1, samples=41)
    xi, eta = np.meshgrid(np.linspace(-8, 8, 7), np.linspace(-6, 6, 5))
    fb = se.flow_along(tr, xi, eta, every=4)
    assert fb.u.shape == (11, 5, 7) and fb.t.shape == (11,)
    j = 6
    fl = se.flow_along(tr, fb.X[j], fb.Y[j], frame="lab", every=4)
    np.testing.assert_allclose(fl.xi[j], xi, atol=1e-12)
    ok = np.isfinite(fb.u[j])
    np.testing.assert_allclose(fl.u[j][ok], fb.u[j][ok], atol=1e-12)
    np.testing.assert_allclose(fl.stream_body[j][ok], fb.stream_body[j][ok], atol=1e-12)
    i = fb.index[j]
    ub, vb = kin.rotate(-tr.phi[i], tr.U[i], tr.V[i])
    one = se.hull_flow(tr.robot, ub, vb, tr.Omega[i])
    np.testing.assert_allclose(fb.u_body[j][ok], one.velocity(xi, eta)[0][ok], atol=1e-13)


# ---- tracers --------------------------------------------------------------------------------
ROBOT = ROBOTS["lambdas"]
ZIG = se.Zigzag(psi=0.3, phi_hat=1.84, b={1: 1.0})


def _ends(steps, seeds, gait=ZIG, periods=1):
    tp = se.tracer_paths(ROBOT, gait, 1.0, seeds, periods, steps_per_period=steps)
    return tp, np.stack([tp.X[-1], tp.Y[-1]], axis=1)


@pytest.mark.parametrize(
    "gait",
    [
        ZIG,
        GAITS["tumbling"],
        se.Controls(
            xi=lambda t: 0.6 * np.cos(t), eta=lambda t: 0.3 * np.sin(2 * t), sigma=lambda t: 0.4 * np.cos(t)
        ),
    ],
    ids=["zigzag", "tumbling", "controls"],
)
def test_tracers_converge_in_the_step(gait):
    a, b = se.hull_of(ROBOT).semi_axes
    seeds = [[1.4 * a, 0.0], [0.0, 1.3 * b], [-1.2 * a, 1.0 * b], [2 * a, -2 * b]]
    ends = [_ends(n, seeds, gait)[1] for n in (100, 200, 400, 800)]
    diffs = [np.max(np.abs(ends[i + 1] - ends[i])) for i in range(3)]
    assert diffs[2] < 1e-6 * a
    assert diffs[1] < diffs[0] / 8 and diffs[2] < diffs[1] / 8  # fourth order: 1/16 per halving


def test_tracers_never_enter_the_hull():
    a, b = se.hull_of(ROBOT).semi_axes
    th = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    seeds = np.stack([1.05 * a * np.cos(th), 1.05 * b * np.sin(th)], axis=1)
    tp = se.tracer_paths(ROBOT, ZIG, 1.0, seeds, 2, steps_per_period=400)
    tr = tp.trajectory
    xi, eta = se.flow.to_body(tp.X, tp.Y, (tr.X[:, None], tr.Y[:, None]), tr.phi[:, None])
    assert np.min((xi / a) ** 2 + (eta / b) ** 2) >= 1.0 - 1e-10
    assert tp.t.shape == tr.t.shape == (801,)


def test_a_far_tracer_barely_moves():
    a, b = se.hull_of(ROBOT).semi_axes
    D = 60.0 * a
    tp, end = _ends(200, [[D, 0.0], [0.0, -D], [1.5 * a, 0.0]])
    moved = np.hypot(end[:, 0] - tp.X[0], end[:, 1] - tp.Y[0])
    excursion = np.max(np.hypot(tp.X - tp.X[0], tp.Y - tp.Y[0]), axis=0)
    tr = tp.trajectory
    ub, vb = kin.rotate(-tr.phi, tr.U, tr.V)
    far = (a + b) / 2 * np.max(np.abs(ub * b + 1j * vb * a))  # |u| r^2 at large r
    bound = 1.2 * far / (D - np.max(np.hypot(tr.X, tr.Y)) - a) ** 2 * tr.duration
    assert np.all(excursion[:2] < bound)
    assert np.all(moved[:2] < 1e-3 * moved[2])
    assert np.all(np.abs(tp.drift[:2]) < 1e-3 * np.max(np.abs(tp.drift[2])))


def test_tracer_seeds_are_checked():
    with pytest.raises(ValueError, match="outside the hull"):
        se.tracer_paths(ROBOT, ZIG, 1.0, [[0.0, 0.0]], 1)
    with pytest.raises(ValueError, match="seeds"):
        se.tracer_paths(ROBOT, ZIG, 1.0, [[1.0, 2.0, 3.0]], 1)
    with pytest.raises(ValueError, match="steps_per_period"):
        se.tracer_paths(ROBOT, ZIG, 1.0, [[10.0, 0.0]], 1, steps_per_period=4)
    with pytest.raises(ValueError, match="no flow is drawn"):
        se.tracer_paths(ROBOTS["design-doc"].set(J_fluid=0.0), ZIG, 1.0, [[10.0, 0.0]], 1)


# ---- for the view's fluid layer ----------------------------------------------------------
def test_body_velocity_is_the_lab_velocity_turned_into_body_axes():
    robot = se.Robot.from_ellipse(aspect=2.5)
    tr = se.simulate(robot, se.Zigzag(psi=0.3, phi_hat=1.2, b={1: 0.5}), omega=1.3, periods=1, samples=101)
    U, V, Om = se.flow.body_velocity(tr)
    back = kin.rotate(tr.phi, U, V)
    np.testing.assert_allclose(back[0], tr.U, rtol=0, atol=1e-14)
    np.testing.assert_allclose(back[1], tr.V, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(Om, tr.Omega)
    # the same motion turned by an angle has the same body velocity
    assert np.hypot(U, V) == pytest.approx(np.hypot(tr.U, tr.V), rel=1e-13)
    with pytest.raises(ValueError, match="trajectory"):
        se.flow.body_velocity("not a trajectory")
