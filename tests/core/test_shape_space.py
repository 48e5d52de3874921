"""Shape space and the area rule (saucer_edu.core.shape_space) against the equations of motion.

Displacement per period four ways: the line integral round the loop, the integral over the
enclosed region (Green's theorem), the closed-form mean velocity times the period, and
numerical integration of the equations of motion (simulate) -- all equal to 1e-10.
"""

import math

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu.core import shape_space as ss
from support import GAITS, ROBOTS

pytestmark = pytest.mark.slow  # loop integrals checked against simulations

RAIL_GAITS = {k: g for k, g in GAITS.items() if not isinstance(g, se.Tumbling)}
RAIL_GAITS |= {
    "zigzag-six-terms": se.Zigzag(
        psi=2.2, phi_hat=1.9, a={2: 0.3, 4: -0.2, 6: 0.05}, b={1: 0.8, 3: 0.3, 5: -0.1}
    ),
    "zigzag-big-angle": se.Zigzag(psi=0.1, phi_hat=5.5, a={2: 0.2, 3: 0.1}, b={1: 0.3, 7: 0.2}),
}
TOL = 1e-10


def _scale(robot, gait):
    tau = np.linspace(0, 2 * np.pi, 513)
    return 2 * np.pi * abs(robot.Lambda) * float(np.max(np.abs(gait.zeta_tau(tau))))


@pytest.mark.parametrize("gait", list(RAIL_GAITS.values()), ids=list(RAIL_GAITS))
@pytest.mark.parametrize("robot", list(ROBOTS.values()), ids=list(ROBOTS))
def test_line_area_closed_form_and_simulation_agree(robot, gait):
    omega = 1.7
    line = se.displacement_line_integral(robot, gait)
    area = se.displacement_area_integral(robot, gait)
    closed = gait.mean_velocity(robot, omega) * 2 * np.pi / omega
    tr = se.simulate(robot, gait, omega=omega, periods=1, samples=65)
    sim = np.array([tr.X[-1] - tr.X[0], tr.Y[-1] - tr.Y[0]])
    s = _scale(robot, gait)
    for other in (area, closed, sim):
        assert np.max(np.abs(line - other)) <= TOL * s, (line, other)
    assert np.hypot(*line) > 1e-3 * s  # these gaits do swim


@pytest.mark.parametrize("omega", [0.3, 1.0, 2 * np.pi])
def test_displacement_per_period_does_not_depend_on_omega(omega):
    robot, gait = ROBOTS["design-doc"], RAIL_GAITS["zigzag-rich"]
    tr = se.simulate(robot, gait, omega=omega, periods=1, samples=33)
    np.testing.assert_allclose(
        [tr.X[-1], tr.Y[-1]], se.displacement_line_integral(robot, gait), rtol=0, atol=1e-12
    )


@pytest.mark.parametrize("base", [(0.0, 0.0), (0.7, -0.3), (-2.0, 1.5)])
def test_area_integral_does_not_depend_on_the_base_point(base):
    robot, gait = ROBOTS["lambdas"], RAIL_GAITS["zigzag-six-terms"]
    ref = se.displacement_line_integral(robot, gait)
    got = se.displacement_area_integral(robot, gait, base=base)
    assert np.max(np.abs(got - ref)) <= TOL * _scale(robot, gait)


@pytest.mark.parametrize("name", ["zigzag-design", "smooth-k3", "zigzag-rich", "zigzag-big-angle"])
def test_winding_grid_sums_to_the_displacement(name):
    """The region drawn on a grid (winding numbers by the crossing rule) times the field sums
    to the displacement, to the grid's first-order accuracy: Green's theorem seen directly."""
    robot, gait = ROBOTS["ellipse-SI"], RAIL_GAITS[name]
    exact = se.displacement_area_integral(robot, gait)
    errs = []
    for n in (100, 200):
        f = se.shape_space_field(robot, gait, n_phi=n, n_zeta=n, samples=4097)
        approx = np.einsum("yx,kx->k", f.winding, f.field) * f.cell_area
        errs.append(np.max(np.abs(approx - exact)))
    s = _scale(robot, gait)
    assert errs[1] < 3e-3 * s
    assert errs[1] < errs[0] or errs[1] < 1e-5 * s


def test_field_turns_with_the_body():
    """e(phi) = A(phi) e(0): the field of the region is the body-fixed direction (sin psi,
    cos psi) seen in the lab."""
    robot, g = ROBOTS["lambdas"], RAIL_GAITS["zigzag-rich"]
    f = se.shape_space_field(robot, g, n_phi=16, n_zeta=4)
    e0 = robot.Lambda * np.array([math.sin(g.psi), math.cos(g.psi)])
    np.testing.assert_allclose(f.field, se.kinematics.rotate(f.phi, e0[0], e0[1]), atol=1e-15)


def test_winding_number_signs_and_the_area_sign():
    """Counter-clockwise (phi right, zeta up) is +1 and has positive area."""
    g = se.Zigzag(psi=0.0, phi_hat=1.0, b={1: 1.0})  # phi = sin, zeta = -cos: counter-clockwise
    loop = se.shape_loop(g, 201)
    assert se.winding_number(loop.phi, loop.zeta, 0.0, 0.0) == 1
    assert se.winding_number(loop.phi[::-1], loop.zeta[::-1], 0.0, 0.0) == -1
    assert se.winding_number(loop.phi, loop.zeta, 1.5, 0.0) == 0
    assert se.enclosed_area(g) == pytest.approx(math.pi, rel=1e-14)
    assert se.enclosed_area(se.Zigzag(psi=0.0, phi_hat=1.0, b={1: -1.0})) == pytest.approx(
        -math.pi, rel=1e-14
    )
    # figure eight: two lobes of opposite orientation
    tau = np.linspace(0, 2 * np.pi, 801)[:-1]
    w = se.winding_number(np.sin(tau), np.sin(2 * tau), [0.5, -0.5], [0.2, 0.2])
    assert sorted(w.tolist()) == [-1, 1]


@pytest.mark.parametrize("phi_hat, b1", [(1.84, 0.5), (0.3, -1.2), (3.1, 2.0)])
def test_simplest_zigzag_area_is_pi_phi_hat_b1(phi_hat, b1):
    g = se.Zigzag(psi=0.4, phi_hat=phi_hat, b={1: b1})
    assert se.enclosed_area(g) == pytest.approx(math.pi * phi_hat * b1, rel=1e-13)
    assert se.loop_moment(g, 1) == pytest.approx(se.enclosed_area(g), rel=1e-14)


def test_back_and_forth_stroke_cannot_swim():
    """The literal zeta = b1 sin tau of E8 (zeta_tau = b1 cos tau): the loop is a segment run
    back and forth, encloses no area and the robot does not travel (by simulation too)."""
    robot = ROBOTS["ellipse-SI"]
    g = se.Zigzag(psi=0.3, phi_hat=1.84, a={1: 0.5})
    loop = se.shape_loop(g, 129)
    np.testing.assert_allclose(loop.zeta, 0.5 * np.sin(loop.tau), atol=1e-15)
    assert abs(se.enclosed_area(g)) < 1e-15
    assert np.max(np.abs(se.displacement_line_integral(robot, g))) < 1e-15
    assert np.max(np.abs(se.displacement_area_integral(robot, g))) < 1e-15
    tr = se.simulate(robot, g, omega=1.0, periods=1, samples=33)
    assert np.hypot(tr.X[-1], tr.Y[-1]) < 1e-12
    assert np.max(np.hypot(tr.X, tr.Y)) > 1e-2  # it moves, but comes back
    f = se.shape_space_field(robot, g, 64, 64)
    assert not np.any(f.winding)


def test_shear_terms_add_no_area_and_no_displacement():
    """a_{2n-1}, b_{2n} are functions of phi = phi_hat sin tau: a shear zeta -> zeta + g(phi),
    which keeps every integral of a function of phi over the region."""
    robot = ROBOTS["heavy-actuator"]
    base = se.Zigzag(psi=0.9, phi_hat=1.6, a={2: 0.3, 4: 0.1}, b={1: 0.7, 3: -0.2})
    sheared = se.Zigzag(
        psi=0.9,
        phi_hat=1.6,
        a={1: 0.4, 2: 0.3, 3: -0.3, 4: 0.1, 5: 0.2},
        b={1: 0.7, 2: 0.25, 3: -0.2, 4: -0.15},
    )
    lb, ls = se.shape_loop(base), se.shape_loop(sheared)
    assert np.max(np.abs(lb.zeta - ls.zeta)) > 0.1  # a different loop...
    assert se.enclosed_area(sheared) == pytest.approx(se.enclosed_area(base), rel=1e-13)
    s = _scale(robot, sheared)
    for f in (se.displacement_line_integral, se.displacement_area_integral):
        assert np.max(np.abs(f(robot, sheared) - f(robot, base))) <= 1e-12 * s
    # ...and the shear is a function of phi: points with equal phi move by equal amounts
    shift = ls.zeta - lb.zeta
    t = np.array([0.3, np.pi - 0.3])  # equal phi_hat sin tau
    d = sheared.zeta(t) - base.zeta(t)
    assert d[0] == pytest.approx(d[1], abs=1e-14)
    assert np.ptp(shift) > 0.1


def _scaled(gait, eps):
    return se.Zigzag(
        psi=gait.psi,
        phi_hat=eps * gait.phi_hat,
        a={n: eps * c for n, c in gait.a.items()},
        b={n: eps * c for n, c in gait.b.items()},
    )


@pytest.mark.parametrize("with_even_cosines", [False, True])
def test_small_amplitude_area_law_and_its_remainder(with_even_cosines):
    """Delta X = Lambda A (sin psi, cos psi) + remainder. Along e0 = (sin psi, cos psi) the
    remainder is -Lambda/6 oint phi^3 dzeta + O(eps^6) = O(eps^4); across, it is
    -Lambda/2 oint phi^2 dzeta + O(eps^5): O(eps^3) with even cosine terms a_2n, else 0."""
    robot = ROBOTS["design-doc"]
    a = {2: 0.4, 3: 0.2} if with_even_cosines else {3: 0.2}
    g0 = se.Zigzag(psi=0.6, phi_hat=1.0, a=a, b={1: 1.0, 3: -0.3})
    e0 = np.array([math.sin(g0.psi), math.cos(g0.psi)])
    e0p = np.array([math.cos(g0.psi), -math.sin(g0.psi)])
    lam = robot.Lambda
    c4 = -lam / 6 * se.loop_moment(g0, 3)
    c3 = -lam / 2 * se.loop_moment(g0, 2)
    assert abs(c4) > 1e-3
    if with_even_cosines:
        assert abs(c3) > 1e-3
    else:
        assert abs(c3) < 1e-15
    for eps in (0.1, 0.05, 0.025):
        g = _scaled(g0, eps)
        exact = se.displacement_line_integral(robot, g)
        tr = se.simulate(robot, g, omega=1.0, periods=1, samples=17)
        assert np.max(np.abs(exact - [tr.X[-1], tr.Y[-1]])) < 1e-13
        law = se.area_law_displacement(robot, g)
        assert se.enclosed_area(g) == pytest.approx(eps**2 * se.enclosed_area(g0), rel=1e-13)
        rem = exact - law
        along = rem @ e0 / (c4 * eps**4)
        assert abs(along - 1) < 2 * eps**2, (eps, along)
        if with_even_cosines:
            across = rem @ e0p / (c3 * eps**3)
            assert abs(across - 1) < 2 * eps**2, (eps, across)
        else:
            assert abs(rem @ e0p) < 1e-16 + 0.2 * eps**5
            assert np.hypot(*rem) < 2 * abs(c4) * eps**4


def test_printed_UV_sign_gives_a_loop_integral_that_disagrees_with_simulation():
    """E3: with the printed +sin(psi - phi) the line integral misses the simulated displacement."""
    robot, g = ROBOTS["ellipse-SI"], RAIL_GAITS["zigzag-design"]
    tau = 2 * np.pi * np.arange(256) / 256
    zt = g.zeta_tau(tau)
    d = g.psi - g.phi(tau)
    printed = 2 * np.pi * robot.Lambda * np.array([np.mean(np.cos(d) * zt), np.mean(np.sin(d) * zt)])
    tr = se.simulate(robot, g, omega=1.0, periods=1, samples=17)
    sim = np.array([tr.X[-1], tr.Y[-1]])
    assert np.max(np.abs(printed - sim)) > 1e-2
    np.testing.assert_allclose(se.displacement_line_integral(robot, g), sim, atol=1e-12)


def test_shape_loop_is_closed_and_follows_the_gait():
    g = RAIL_GAITS["smooth-k5"]
    loop = se.shape_loop(g, 101)
    assert loop.tau[0] == 0 and loop.tau[-1] == pytest.approx(2 * np.pi)
    assert loop.phi[0] == loop.phi[-1] and loop.zeta[0] == loop.zeta[-1]
    np.testing.assert_allclose(loop.phi, g.phi(loop.tau), atol=1e-15)
    np.testing.assert_allclose(loop.zeta, g.zeta(loop.tau), atol=1e-15)


@pytest.mark.parametrize("fn", [se.shape_loop, se.enclosed_area])
def test_tumbling_and_controls_have_no_loop(fn):
    with pytest.raises(ValueError, match="Tumbling has no closed loop"):
        fn(GAITS["tumbling"])
    c = se.Controls(xi=np.sin, eta=np.cos, sigma=lambda t: 0 * t)
    with pytest.raises(ValueError, match="rail gait"):
        fn(c)


def test_tumbling_refused_by_displacement_functions():
    for fn in (
        se.displacement_line_integral,
        se.displacement_area_integral,
        se.area_law_displacement,
        se.shape_space_field,
    ):
        with pytest.raises(ValueError, match="phi = -tau winds"):
            fn(ROBOTS["lambdas"], GAITS["tumbling"])


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"n_phi": 1}, "n_phi must be between 2 and 1024, got 1"),
        ({"n_zeta": 5000}, "n_zeta must be between 2 and 1024, got 5000"),
        ({"n_phi": 2.5}, "n_phi must be a positive integer, got 2.5"),
        ({"margin": -0.1}, "margin must be non-negative, got -0.1"),
        ({"margin": 3}, "margin must be at most 1, got 3"),
        ({"samples": 2}, "samples must be between 3 and 100000, got 2"),
    ],
)
def test_bad_field_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        se.shape_space_field(ROBOTS["lambdas"], RAIL_GAITS["zigzag-design"], **kwargs)


def test_bad_other_arguments():
    g = RAIL_GAITS["zigzag-design"]
    with pytest.raises(ValueError, match="base must be a pair"):
        se.displacement_area_integral(ROBOTS["lambdas"], g, base=1.0)
    with pytest.raises(ValueError, match=r"base\[1\] must be finite, got nan"):
        se.displacement_area_integral(ROBOTS["lambdas"], g, base=(0.0, float("nan")))
    with pytest.raises(ValueError, match="power must be a positive integer, got 0"):
        se.loop_moment(g, 0)
    with pytest.raises(ValueError, match="at least 3 vertices"):
        se.winding_number([0, 1], [0, 1], 0, 0)
    with pytest.raises(ValueError, match="must be finite"):
        se.winding_number([0, 1, np.inf], [0, 1, 0], 0, 0)
    with pytest.raises(ValueError, match="samples must be a positive integer"):
        se.shape_loop(g, "many")


def _winding_by_angles(x, y, px, py):
    """Brute force: total turning of the vector from the point to the loop, over 2 pi."""
    ang = np.arctan2(y[None, None, :] - py[:, None, None], x[None, None, :] - px[None, :, None])
    d = np.diff(np.concatenate([ang, ang[..., :1]], axis=-1), axis=-1)
    return np.rint(((d + np.pi) % (2 * np.pi) - np.pi).sum(-1) / (2 * np.pi)).astype(int)


@pytest.mark.parametrize("seed", range(6))
def test_winding_numbers_grid_points_and_angle_sum_agree(seed):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, 400)[:-1]
    turns = 2 if seed == 0 else 1  # seed 0: a loop run round twice
    x = np.cos(turns * t) + 0.5 * rng.normal() * np.sin(2 * t + rng.normal())
    y = np.sin(rng.integers(1, 4) * turns * t + rng.normal()) + 0.4 * rng.normal() * np.cos(3 * t)
    gx, gy = np.linspace(-2, 2, 41), np.linspace(-2, 2, 37)
    brute = _winding_by_angles(x, y, gx, gy)
    np.testing.assert_array_equal(se.winding_number(x, y, gx[None, :], gy[:, None]), brute)
    np.testing.assert_array_equal(ss._winding_grid(x, y, gx, gy), brute)
    if seed == 0:
        assert brute.max() == 2


@pytest.mark.parametrize("name", ["zigzag-design", "smooth-k3", "tumbling", "controls"])
def test_displacement_per_period_for_every_gait_family(name):
    robot, omega = ROBOTS["design-doc"], 1.4
    gait = (
        se.Controls(
            xi=lambda t: 0.3 * np.cos(t), eta=lambda t: 0.2 * np.sin(2 * t), sigma=lambda t: 0.4 * np.cos(t)
        )
        if name == "controls"
        else GAITS[name]
    )
    d = se.displacement_per_period(robot, gait, omega)
    tr = se.simulate(robot, gait, omega=omega, periods=1, samples=33, method="ivp")
    np.testing.assert_allclose(d, [tr.X[-1], tr.Y[-1]], rtol=0, atol=1e-9)
    assert np.hypot(*d) > 1e-4
    if name == "tumbling":
        np.testing.assert_allclose(d, 2 * np.pi * robot.Lambda * np.array([gait.eta0, gait.xi0]), atol=1e-15)
    with pytest.raises(ValueError, match="omega must be positive"):
        se.displacement_per_period(robot, gait, 0.0)


def test_large_amplitudes_converge_or_are_refused():
    robot = ROBOTS["lambdas"]
    g = se.Zigzag(psi=0.2, phi_hat=100.0, a={2: 0.1, 64: 0.02}, b={1: 0.3, 63: -0.05})
    line = se.displacement_line_integral(robot, g)
    closed = g.mean_velocity(robot, 1.0) * 2 * np.pi
    s = _scale(robot, g)
    assert np.max(np.abs(line - closed)) <= TOL * s
    assert np.max(np.abs(se.displacement_area_integral(robot, g, base=(-100.0, 1.0)) - line)) <= TOL * s
    with pytest.raises(ValueError, match="phi_hat must be at most 100 rad in size"):
        se.enclosed_area(se.Zigzag(psi=0.0, phi_hat=-100.5, b={1: 1.0}))
    with pytest.raises(ValueError, match=r"base\[0\] must be at most 100 rad"):
        se.displacement_area_integral(robot, g, base=(101.0, 0.0))


@pytest.mark.parametrize("k", [3, 5, 7])
def test_smooth_start_area_and_its_small_amplitude_speed(k):
    """phi = phi_hat cos tau, zeta_tau = zeta_hat (cos tau - cos k tau): A = pi phi_hat zeta_hat,
    so at small amplitude V = omega Lambda zeta_hat phi_hat / 2 (sin psi, cos psi), the first
    term of eq. WJ (J_1 ~ phi_hat / 2)."""
    g = se.SmoothStart(psi=0.4, phi_hat=0.02, zeta_hat=0.03, k=k)
    assert se.enclosed_area(g) == pytest.approx(np.pi * 0.02 * 0.03, rel=1e-13)
    robot = ROBOTS["lambdas"]
    law = se.area_law_displacement(robot, g) / (2 * np.pi)
    np.testing.assert_allclose(law, g.mean_velocity(robot, 1.0), rtol=1e-3)
