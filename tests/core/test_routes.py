"""Routes (core.routes): one Controls gait from rest at the origin through waypoints.

Every check integrates the route's controls with ``simulate`` and compares with what the
planner promised; momentum and angular momentum are rebuilt from the sampled motion as in
tests/test_conservation.py (degree-9 spline derivatives of X, Y, phi, leg by leg, since the
controls are smooth on each leg and only continuous, with their first derivatives, at the
joins).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import simpson

import saucer_edu as se
from saucer_edu.core import kinematics as kin
from saucer_edu.core import routes
from support import derivative_of_samples

pytestmark = pytest.mark.slow  # plans and simulates routes

SAMPLES = 400  # per period: joins (whole periods) fall on samples


def _random_case(seed: int):
    """A robot, gait parameters and 1-4 waypoints, drawn from ``seed``."""
    rng = np.random.default_rng(seed)
    if seed % 2:
        aspect = rng.choice([rng.uniform(0.4, 0.85), rng.uniform(1.2, 3.0)])
        robot = se.Robot.from_ellipse(
            mass_ratio=rng.uniform(0.2, 2.0), aspect=aspect, alpha=rng.uniform(0.5, 2.0)
        )
    else:
        l1, l2 = rng.uniform(0.05, 0.45, size=2)
        if abs(l1 - l2) < 0.03:
            l2 = l1 + 0.05
        robot = se.Robot.from_lambdas(l1, l2)
    size = min(robot.semi_axes)
    pts = rng.uniform(-4 * size, 4 * size, size=(int(rng.integers(1, 5)), 2))
    kwargs = dict(
        omega=float(rng.choice([1.0, 2 * np.pi, 0.37])),
        tolerance=1e-3 * size,
        psi=float(rng.uniform(-np.pi, np.pi)),
        phi_hat=float(rng.uniform(0.5, 2.2)),
        k=int(rng.choice([3, 5, 7])),
    )
    return robot, pts, kwargs


CASES = list(range(8))


@pytest.fixture(scope="module", params=CASES, ids=[f"seed={s}" for s in CASES])
def case(request):
    robot, pts, kw = _random_case(request.param)
    route = se.plan_route(robot, pts, **kw)
    tr = se.simulate(
        robot, route.controls, route.omega, periods=route.periods, samples=SAMPLES * route.periods + 1
    )
    return robot, pts, kw, route, tr


def _leg_slice(leg) -> slice:
    return slice(leg.start_period * SAMPLES, (leg.start_period + leg.periods) * SAMPLES + 1)


def test_the_route_is_one_controls_gait_that_simulate_integrates(case):
    robot, pts, kw, route, tr = case
    assert isinstance(route, se.Route) and isinstance(route.controls, se.Controls)
    assert route.controls.phi0 == 0.0 and tr.X[0] == 0.0 and tr.Y[0] == 0.0
    assert route.periods == sum(leg.periods for leg in route.legs)
    assert [leg.start_period for leg in route.legs] == list(
        np.cumsum([0] + [leg.periods for leg in route.legs])[:-1]
    )
    assert tr.duration == pytest.approx(route.time, rel=1e-14)
    same = route.trajectory(samples=tr.t.size)
    assert np.array_equal(same.X, tr.X) and np.array_equal(same.phi, tr.phi)


def test_the_centroid_passes_every_waypoint_in_order(case):
    robot, pts, kw, route, tr = case
    size = min(robot.semi_axes)
    for w, t_arr in zip(pts, route.arrivals, strict=True):
        i = int(round(t_arr / tr.t[-1] * (tr.t.size - 1)))
        assert tr.t[i] == pytest.approx(t_arr, rel=1e-12, abs=1e-12)
        miss = math.hypot(tr.X[i] - w[0], tr.Y[i] - w[1])
        assert miss <= route.tolerance, (miss, route.tolerance)
        assert miss <= 1e-9 * size  # the legs end on the waypoints, not just near them
    assert np.all(np.diff(route.arrivals) >= 0)


def test_the_planners_poses_are_the_simulated_ones(case):
    robot, pts, kw, route, tr = case
    size = min(robot.semi_axes)
    for leg in route.legs:
        sl = _leg_slice(leg)
        for k, pose in ((sl.start, leg.start), (sl.stop - 1, leg.end)):
            assert tr.X[k] == pytest.approx(pose[0], abs=1e-9 * size)
            assert tr.Y[k] == pytest.approx(pose[1], abs=1e-9 * size)
            assert tr.phi[k] == pytest.approx(pose[2], abs=1e-9)


def test_everything_is_at_rest_at_the_joins(case):
    robot, pts, kw, route, tr = case
    size = min(robot.semi_axes)
    joins = [leg.start_period * SAMPLES for leg in route.legs] + [route.periods * SAMPLES]
    for k in joins:
        for name in ("xi", "eta"):
            assert abs(getattr(tr, name)[k]) <= 1e-12 * size, (name, k)
        for name in ("xi_t", "eta_t", "U", "V"):
            assert abs(getattr(tr, name)[k]) <= 1e-12 * size * route.omega, (name, k)
        assert abs(tr.sigma[k]) <= 1e-12 * np.max(np.abs(tr.sigma))
        assert abs(tr.Omega[k]) <= 1e-12 * route.omega
    # the controls and their derivatives are continuous across the joins (C^1 in xi, eta)
    c, eps = route.controls, 1e-7
    for leg in route.legs[1:]:
        tj = 2 * np.pi * leg.start_period
        for f in (c.xi, c.eta, c.xi_tau, c.eta_tau):
            assert abs(f(tj - eps) - f(tj + eps)) < 1e-6 * size
        jump = abs(c.sigma(None, tj - eps) - c.sigma(None, tj + eps))
        assert jump < 1e-5 * np.max(np.abs(tr.sigma))  # sigma: continuous, not C^1


def test_momentum_and_angular_momentum_are_zero_along_every_route(case):
    robot, pts, kw, route, tr = case
    p_scale = robot.m * np.max(np.hypot(tr.xi_t, tr.eta_t))
    # as in test_conservation, plus the moment of that momentum about the lab origin
    # (L is taken about the origin; the saucer travels several body lengths from it)
    l_scale = (
        robot.J * np.max(np.abs(tr.Omega))
        + robot.j * np.max(np.abs(tr.sigma))
        + np.max(np.hypot(tr.X, tr.Y)) * p_scale
    )
    for leg in route.legs:
        sl = _leg_slice(leg)
        t = tr.t[sl]
        U = derivative_of_samples(t, tr.X[sl])
        V = derivative_of_samples(t, tr.Y[sl])
        Om = derivative_of_samples(t, tr.phi[sl])
        args = (tr.xi[sl], tr.eta[sl], tr.xi_t[sl], tr.eta_t[sl], Om)
        P = kin.total_momentum(robot, tr.phi[sl], U, V, *args)
        L = kin.total_angular_momentum(robot, tr.X[sl], tr.Y[sl], tr.phi[sl], U, V, *args, tr.sigma[sl])
        assert np.max(np.hypot(*P)) / p_scale < 1e-10, leg.kind
        assert np.max(np.abs(L)) / l_scale < 1e-10, leg.kind


def test_the_check_sees_a_broken_route():
    """The conservation check can fail: a body angle off by 1e-6 rad breaks momentum."""
    robot, pts, kw = _random_case(0)
    route = se.plan_route(robot, pts, **kw)
    tr = se.simulate(
        robot, route.controls, route.omega, periods=route.periods, samples=SAMPLES * route.periods + 1
    )
    leg = next(leg for leg in route.legs if leg.kind == "straight")
    sl = _leg_slice(leg)
    U = derivative_of_samples(tr.t[sl], tr.X[sl])
    V = derivative_of_samples(tr.t[sl], tr.Y[sl])
    P = kin.total_momentum(
        robot, tr.phi[sl] + 1e-6, U, V, tr.xi[sl], tr.eta[sl], tr.xi_t[sl], tr.eta_t[sl], tr.Omega[sl]
    )
    assert np.max(np.hypot(*P)) / (robot.m * np.max(np.hypot(tr.xi_t, tr.eta_t))) > 1e-8


def test_the_actuator_stays_inside_the_hull(case):
    robot, pts, kw, route, tr = case
    a, b = robot.semi_axes
    r = math.sqrt(2 * robot.j / robot.m)
    limit = routes.hull_stroke_limit(robot.semi_axes, kw["psi"], r)
    stroke = np.hypot(tr.xi, tr.eta)
    assert np.max(stroke) <= limit * (1 + 1e-9)
    # the disc's edge, sampled, is inside the ellipse
    th = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    ex = tr.xi[:, None] + r * np.cos(th)[None, :]
    ey = tr.eta[:, None] + r * np.sin(th)[None, :]
    assert np.max((ex / a) ** 2 + (ey / b) ** 2) <= 1 + 1e-9


def test_turns_are_the_disc_spin_and_straight_legs_the_closed_form(case):
    robot, pts, kw, route, tr = case
    size = min(robot.semi_axes)
    for leg in route.legs:
        sl = _leg_slice(leg)
        i, j = sl.start, sl.stop - 1
        if leg.kind == "turn":
            # the actuator does not move along the rail: dphi = -(j/J) int sigma dt, no travel
            assert np.max(np.hypot(tr.xi[sl], tr.eta[sl])) <= 1e-14 * size
            dphi = tr.phi[j] - tr.phi[i]
            assert dphi == pytest.approx(-robot.j / robot.J * (tr.spin[j] - tr.spin[i]), abs=1e-10)
            assert dphi == pytest.approx(leg.turn, abs=1e-10)
            assert np.max(np.hypot(tr.X[sl] - tr.X[i], tr.Y[sl] - tr.Y[i])) <= 1e-12 * size
            assert abs(leg.turn) <= np.pi / 2 + 1e-12  # the planner backs up rather than turn more
        elif leg.kind == "straight":
            g = leg.gait
            assert isinstance(g, se.SmoothStart)
            # per period: the gait's closed-form mean velocity turned by the mean heading
            a0 = leg.start[2] - g.phi_hat
            Vb = g.mean_velocity(robot, route.omega) * 2 * np.pi / route.omega
            c, s = math.cos(a0), math.sin(a0)
            want = np.array([c * Vb[0] - s * Vb[1], s * Vb[0] + c * Vb[1]]) * leg.periods
            got = np.array([tr.X[j] - tr.X[i], tr.Y[j] - tr.Y[i]])
            assert np.allclose(got, want, atol=1e-9 * size, rtol=0)
            assert np.allclose(leg.displacement, want, atol=1e-9 * size, rtol=0)
            assert tr.phi[j] == pytest.approx(tr.phi[i], abs=1e-10)


@pytest.mark.parametrize("k", [3, 5, 7, 9])
def test_the_displacement_per_period_is_the_corrected_closed_form(k):
    """d0 by quadrature = 2 pi Lambda (J1 - (-1)^((k-1)/2) Jk) (sin psi, cos psi) (eq. WJ, corrected);
    for psi = 0 the saucer travels perpendicular to the rail (docs/routes.md)."""
    from scipy import special

    robot = se.Robot.from_lambdas(2 / 9, 1 / 9)
    for psi in (0.0, 0.4, -2.0):
        for ph in (0.3, 1.2, 2.5):
            d0 = routes._unit_displacement(robot, psi, ph, k)
            S = special.j1(ph) - (-1) ** ((k - 1) // 2) * special.jv(k, ph)
            want = 2 * np.pi * robot.Lambda * S * np.array([np.sin(psi), np.cos(psi)])
            assert np.allclose(d0, want, atol=1e-14, rtol=0), (psi, ph)
    assert abs(routes._unit_displacement(robot, 0.0, 1.2, k)[0]) < 1e-15


def _kinetic_parts(robot, tr, sl, U, V, Om) -> dict[str, np.ndarray]:
    """Kinetic energy of each part from the sampled motion (velocities from the samples)."""
    phi, xi, eta = tr.phi[sl], tr.xi[sl], tr.eta[sl]
    u, w = kin.rotate(-phi, U, V)
    x_t, y_t = kin._actuator_rel_velocity(phi, xi, eta, tr.xi_t[sl], tr.eta_t[sl], Om)
    return {
        "body_translation": 0.5 * robot.M * (U * U + V * V),
        "body_rotation": 0.5 * robot.J_body * Om * Om,
        "fluid_added_mass": 0.5 * (robot.mu1 * u * u + robot.mu2 * w * w),
        "fluid_added_inertia": 0.5 * robot.J_fluid * Om * Om,
        "actuator_translation": 0.5 * robot.m * ((U + x_t) ** 2 + (V + y_t) ** 2),
        "actuator_spin": 0.5 * robot.j * (Om + tr.sigma[sl]) ** 2,
    }


def test_the_routes_time_and_energy_are_what_the_simulation_gives(case):
    robot, pts, kw, route, tr = case
    assert route.time == pytest.approx(tr.t[-1], rel=1e-14)
    integrals: dict[str, float] = {}
    for leg in route.legs:
        sl = _leg_slice(leg)
        t = tr.t[sl]
        U = derivative_of_samples(t, tr.X[sl])
        V = derivative_of_samples(t, tr.Y[sl])
        Om = derivative_of_samples(t, tr.phi[sl])
        parts = _kinetic_parts(robot, tr, sl, U, V, Om)
        T_leg = t[-1] - t[0]
        for name, f in parts.items():
            got = simpson(f, x=t)
            integrals[name] = integrals.get(name, 0.0) + got
            ref = getattr(leg.energy, name, None)
            if ref is None:
                ref = leg.energy.body_translation_mean + leg.energy.body_translation_oscillating
            assert got / T_leg == pytest.approx(ref, rel=1e-7, abs=1e-9 * leg.energy.total)
    E = route.energy
    total = sum(integrals.values()) / route.time
    assert E.total == pytest.approx(total, rel=1e-7)
    for name in (
        "body_rotation",
        "fluid_added_mass",
        "fluid_added_inertia",
        "actuator_translation",
        "actuator_spin",
    ):
        assert getattr(E, name) == pytest.approx(integrals[name] / route.time, rel=1e-7, abs=1e-9 * E.total)
    Vbar = np.array([tr.X[-1], tr.Y[-1]]) / route.time
    assert np.allclose(E.mean_velocity, Vbar, atol=1e-10 * np.hypot(*pts[-1]) / route.time + 1e-300)
    assert E.body_translation_mean == pytest.approx(
        0.5 * robot.M * float(Vbar @ Vbar), rel=1e-8, abs=1e-12 * E.total
    )
    assert E.body_translation_mean + E.body_translation_oscillating == pytest.approx(
        integrals["body_translation"] / route.time, rel=1e-7, abs=1e-9 * E.total
    )


def test_a_route_run_backwards_returns_to_the_origin(case):
    """``route.reversed()`` retraces the path: X_r(t) = X(t_e - t) - X(t_e), phi_r(t) = phi(t_e - t)."""
    robot, pts, kw, route, tr = case
    size = min(robot.semi_axes)
    back = route.reversed()
    assert back.phi0 == pytest.approx(tr.phi[-1], abs=1e-10)
    rv = se.simulate(robot, back, route.omega, periods=route.periods, samples=tr.t.size)
    assert np.allclose(rv.X, tr.X[::-1] - tr.X[-1], atol=1e-9 * size, rtol=0)
    assert np.allclose(rv.Y, tr.Y[::-1] - tr.Y[-1], atol=1e-9 * size, rtol=0)
    assert np.allclose(rv.phi, tr.phi[::-1], atol=1e-9, rtol=0)
    # started at the route's end point, the saucer stops at the origin with phi = 0
    assert math.hypot(tr.X[-1] + rv.X[-1], tr.Y[-1] + rv.Y[-1]) <= 1e-9 * size
    assert abs(rv.phi[-1]) <= 1e-9


def test_the_independent_integrator_agrees():
    """DOP853 on the coupled state (slow in Python: a short route) gives the same path."""
    robot = se.Robot.from_lambdas(2 / 9, 1 / 9)
    route = se.plan_route(robot, [(0.8, 0.5)], omega=1.3, psi=0.4)
    a = route.trajectory(samples=20 * route.periods + 1)
    b = route.trajectory(samples=20 * route.periods + 1, method="ivp")
    size = min(robot.semi_axes)
    assert np.max(np.hypot(a.X - b.X, a.Y - b.Y)) < 1e-7 * size
    assert np.max(np.abs(a.phi - b.phi)) < 1e-7
    assert math.hypot(b.X[-1] - 0.8, b.Y[-1] - 0.5) < 1e-7 * size


def test_joins_fall_on_panel_boundaries_whatever_the_round_off():
    """13 periods at omega = 1: 4 * t_end / T rounds to just above 52, which once added a panel,
    put the join inside one and cost the integrator thousands of panels and digits."""
    robot = se.examples.default_robot()
    r = math.sqrt(2 * robot.j / robot.m)
    per_period = (
        routes.hull_stroke_limit(robot.semi_axes, 0.0, r)
        / routes._stroke_shape(3)
        * float(np.hypot(*routes._unit_displacement(robot, 0.0, 1.2, 3)))
    )
    D = 11.5 * per_period
    route = se.plan_route(robot, [(D * math.cos(0.3), D * math.sin(0.3))])
    assert route.periods == 13 and [leg.periods for leg in route.legs] == [1, 12]
    tr = route.trajectory()
    assert tr.info["panels"] % (4 * 13) == 0 and tr.info["tail"] < 1e-12
    assert math.hypot(tr.X[-1] - D * math.cos(0.3), tr.Y[-1] - D * math.sin(0.3)) < 1e-12 * D


def test_heading_tolerance_and_rest():
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)
    route = se.plan_route(robot, [(2, -1), (2.5, 1.5)], omega=1.0, tolerance=0.1, heading=1.0)
    assert route.legs[-1].kind == "turn"
    assert math.remainder(route.end[2] - 1.0, 2 * np.pi) == pytest.approx(0.0, abs=1e-12)
    tr = route.trajectory()
    assert math.remainder(tr.phi[-1] - 1.0, 2 * np.pi) == pytest.approx(0.0, abs=1e-9)
    # waypoints already within tolerance need no leg; a route with nothing to do rests
    near = se.plan_route(robot, [(0.05, 0.0), (2, -1), (2.0, -1.05)], tolerance=0.1)
    assert near.arrivals[0] == 0.0 and near.arrivals[2] == near.arrivals[1]
    assert [leg.kind for leg in near.legs] == ["turn", "straight"]
    still = se.plan_route(robot, [(0.0, 0.0)])
    assert [leg.kind for leg in still.legs] == ["rest"] and still.periods == 1
    tr = still.trajectory()
    assert np.max(np.abs(tr.X)) == 0.0 and np.max(np.abs(tr.phi)) == 0.0
    assert still.energy.total == 0.0


def test_more_stroke_means_fewer_periods_and_the_limit_is_the_hull():
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)
    r = math.sqrt(2 * robot.j / robot.m)
    a, b = robot.semi_axes
    # rail along the major axis: the disc touches the hull's end at a - r (the curvature
    # radius there, b^2/a, exceeds r), along the minor axis at b - r
    assert routes.hull_stroke_limit((a, b), 0.0, r) == pytest.approx(a - r, rel=1e-9)
    assert routes.hull_stroke_limit((a, b), np.pi / 2, r) == pytest.approx(b - r, rel=1e-9)
    far = [(6.0, 2.0)]
    full = se.plan_route(robot, far)
    half = se.plan_route(robot, far, max_stroke=0.5 * routes.hull_stroke_limit((a, b), 0.0, r))
    assert half.periods > full.periods


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"waypoints": []}, r"waypoints must hold at least one"),
        ({"waypoints": [(1.0, float("nan"))]}, r"waypoints\[0\] must be finite, got \(1\.0, nan\)"),
        ({"waypoints": [(1.0, 2.0), (float("inf"), 0.0)]}, r"waypoints\[1\] must be finite"),
        ({"waypoints": [(1.0, 2.0, 3.0)]}, r"waypoints must be a list of \(X, Y\) points"),
        ({"waypoints": "north"}, r"waypoints must be a list of \(X, Y\) points, got 'north'"),
        ({"tolerance": 0.0}, r"tolerance must be positive, got 0\.0"),
        ({"tolerance": -1}, r"tolerance must be positive, got -1"),
        ({"tolerance": float("nan")}, r"tolerance must be finite, got nan"),
        ({"omega": 0}, r"omega must be positive, got 0"),
        ({"k": 4}, r"k must be an odd integer >= 3, got 4"),
        ({"heading": float("nan")}, r"heading must be finite"),
        ({"phi_hat": 0.0}, r"phi_hat = 0\.0 gives the smooth start no mean velocity"),
        ({"max_stroke": 5.0}, r"max_stroke = 5\.0 takes the actuator's disc .* outside the hull"),
        (
            {"waypoints": [(1e6, 0.0)]},
            r"waypoints\[0\] = \(1e\+06, 0\) cannot be reached within 10000 periods",
        ),
    ],
)
def test_bad_input_is_named(kwargs, match):
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)
    args = {"waypoints": [(2.0, -1.0)], **kwargs}
    pts = args.pop("waypoints")
    with pytest.raises(ValueError, match=match):
        se.plan_route(robot, pts, **args)


def test_robots_that_cannot_do_it_say_why():
    no_hull = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)
    with pytest.raises(ValueError, match=r"robot\.semi_axes is None.*pass max_stroke"):
        se.plan_route(no_hull, [(1.0, 1.0)])
    route = se.plan_route(no_hull, [(1.0, 1.0)], max_stroke=0.3)  # with a stroke it can
    tr = route.trajectory()
    assert math.hypot(tr.X[-1] - 1.0, tr.Y[-1] - 1.0) < 1e-9
    circle = se.Robot.from_ellipse(mass_ratio=0.5, aspect=1.0)
    with pytest.raises(ValueError, match=r"waypoints\[0\] = \(1, 1\) cannot be reached: robot\.Lambda = 0"):
        se.plan_route(circle, [(1.0, 1.0)])
    with pytest.raises(ValueError, match=r"actuator_radius = 2 does not fit inside the hull"):
        se.plan_route(se.Robot.from_ellipse(), [(1.0, 1.0)], actuator_radius=2.0)
    with pytest.raises(ValueError, match=r"robot must be a saucer_edu\.Robot"):
        se.plan_route("saucer", [(1.0, 1.0)])
