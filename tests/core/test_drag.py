"""The saucer with a linear drag (beyond the paper): equations, conservation, steady state.

Ground truth here is the equations of motion with an external force: the momentum and the
angular momentum rebuilt from the velocities (eqs. ``momentum``, ``L1``) must change by the
impulse and the angular impulse of the drag, and the kinetic energy by the work of the
actuator plus the (negative) work of the drag.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import cumulative_simpson

import saucer_edu as se
from saucer_edu.core import kinematics as kin

pytestmark = pytest.mark.slow  # integrates many periods with drag

ROBOT = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)
GAIT = se.Zigzag(psi=0.3, phi_hat=1.84, b={1: 1.0})  # Example-2 type gait: 0.0539 ideal


def _cum(f: np.ndarray, t: np.ndarray) -> np.ndarray:
    return cumulative_simpson(f, x=t, initial=0.0)


# ---- the drag object ------------------------------------------------------------------
@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"xi": -0.1, "eta": 0.1}, "xi"),
        ({"xi": 0.1, "eta": math.nan}, "eta"),
        ({"xi": 0.1, "eta": 0.1, "turn": -1.0}, "turn"),
        ({"xi": "a", "eta": 0.1}, "xi"),
    ],
)
def test_linear_drag_rejects_bad_coefficients_by_name(kwargs, name):
    with pytest.raises(ValueError, match=name):
        se.LinearDrag(**kwargs)


def test_linear_drag_is_frozen_and_its_force_is_C_of_phi_times_velocity():
    d = se.LinearDrag(xi=0.2, eta=0.05, turn=0.1)
    with pytest.raises(AttributeError):
        d.xi = 1.0  # type: ignore[misc]
    phi, U, V = 0.7, 0.3, -0.2
    A = np.array([[math.cos(phi), -math.sin(phi)], [math.sin(phi), math.cos(phi)]])
    C = A @ np.diag([0.2, 0.05]) @ A.T
    assert np.allclose(d.force(phi, U, V), -C @ [U, V], rtol=0, atol=1e-15)
    assert d.power(phi, U, V, 0.5) == pytest.approx(-(np.array([U, V]) @ C @ [U, V]) - 0.1 * 0.25)
    assert not d.isotropic and se.LinearDrag(0.1, 0.1).isotropic


# ---- simulate with drag -----------------------------------------------------------------
def test_no_drag_is_exactly_the_ideal_simulation():
    a = se.simulate(ROBOT, GAIT, periods=2)
    b = se.simulate(ROBOT, GAIT, periods=2, drag=None)
    for name in ("t", "X", "Y", "phi", "sigma", "spin", "U", "V", "Omega"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert a.info == b.info


@pytest.mark.parametrize("steer", ["angle", "spin"])
def test_zero_drag_reproduces_the_ideal_fluid(steer):
    ideal = se.simulate(ROBOT, GAIT, periods=2, samples=201)
    zero = se.simulate(ROBOT, GAIT, periods=2, samples=201, drag=se.LinearDrag(0, 0), steer=steer, rtol=1e-11)
    for name in ("X", "Y", "phi", "sigma", "U", "V", "Omega"):
        assert np.allclose(getattr(zero, name), getattr(ideal, name), rtol=0, atol=1e-8), name
    assert np.max(np.abs(zero.info["P"])) < 1e-9


def test_bad_drag_and_steer_are_refused_by_name():
    with pytest.raises(ValueError, match="drag"):
        se.simulate(ROBOT, GAIT, drag=(0.1, 0.2))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="steer"):
        se.simulate(ROBOT, GAIT, drag=se.LinearDrag(0.1, 0.1), steer="wheel")
    with pytest.raises(ValueError, match="steer"):
        se.simulate(ROBOT, GAIT, steer="angle")
    controls = se.Controls(xi=np.sin, eta=lambda t: 0 * t, sigma=np.cos)
    with pytest.raises(ValueError, match="steer='angle'"):
        se.simulate(ROBOT, controls, drag=se.LinearDrag(0.1, 0.1), steer="angle")
    with pytest.raises(ValueError, match="gait"):
        se.steady_mean_velocity(ROBOT, controls, 1.0, se.LinearDrag(0.1, 0.1))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="drag"):
        se.steady_mean_velocity(ROBOT, GAIT, 1.0, se.LinearDrag(0.0, 0.0))
    with pytest.raises(ValueError, match="periods"):
        se.mean_velocity_per_period(ROBOT, GAIT, 1.0, se.LinearDrag(0.1, 0.1), 0)


@pytest.fixture(scope="module", params=["angle", "spin"])
def dragged(request):
    drag = se.LinearDrag(xi=0.3, eta=0.08, turn=0.05)
    return se.simulate(ROBOT, GAIT, periods=3, samples=6001, drag=drag, steer=request.param, rtol=1e-11)


def test_momentum_rebuilt_from_velocities_is_the_impulse_of_the_drag(dragged):
    drag = dragged.info["drag"]
    Fx, Fy = drag.force(dragged.phi, dragged.U, dragged.V)
    Px, Py = dragged.momentum()  # eq. momentum, from the stored velocities
    scale = np.max(np.abs(Px)) + np.max(np.abs(Py))
    assert scale > 0.05  # the drag really changes the momentum
    assert np.max(np.abs(Px - _cum(Fx, dragged.t))) < 1e-6 * scale
    assert np.max(np.abs(Py - _cum(Fy, dragged.t))) < 1e-6 * scale
    assert np.allclose(np.array([Px, Py]), dragged.info["P"], rtol=0, atol=1e-9)


def test_angular_momentum_about_the_origin_changes_by_the_torque_of_the_drag(dragged):
    drag = dragged.info["drag"]
    Fx, Fy = drag.force(dragged.phi, dragged.U, dragged.V)
    torque = dragged.X * Fy - dragged.Y * Fx - drag.turn * dragged.Omega
    L = dragged.angular_momentum()  # eq. L1, about the lab origin
    assert abs(L[0]) < 1e-12
    assert np.max(np.abs(L)) > 1e-2
    assert np.max(np.abs(L - _cum(torque, dragged.t))) < 1e-6 * np.max(np.abs(L))


def test_the_torque_about_the_centroid_alone_would_be_wrong(dragged):
    """dl/dt = -c_turn phi_dot misses -(Xdot x P): the angular momentum L1 tells them apart."""
    drag = dragged.info["drag"]
    L = dragged.angular_momentum()
    naive = _cum(-drag.turn * dragged.Omega, dragged.t)
    assert np.max(np.abs(L - naive)) > 1e-2 * np.max(np.abs(L))


def _kinetic_energy(tr) -> np.ndarray:
    r = tr.robot
    u, w = kin.rotate(-tr.phi, tr.U, tr.V)
    dx, dy = kin._actuator_rel_velocity(tr.phi, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega)
    return (
        0.5 * r.M * (u * u + w * w)
        + 0.5 * (r.mu1 * u * u + r.mu2 * w * w)
        + 0.5 * (r.J_body + r.J_fluid) * tr.Omega**2
        + 0.5 * r.m * ((tr.U + dx) ** 2 + (tr.V + dy) ** 2)
        + 0.5 * r.j * (tr.Omega + tr.sigma) ** 2
    )


def _actuator_power(tr) -> np.ndarray:
    """Power of the actuator's motors: rail force times sliding speed plus torque times spin.

    The rail force on the actuator is m dV^d/dt, the motor torque j d(Omega + sigma)/dt
    (numerical derivatives, 4th order)."""
    r = tr.robot
    dx, dy = kin._actuator_rel_velocity(tr.phi, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega)

    def d(f):
        h = tr.t[1] - tr.t[0]
        g = np.gradient(f, h, edge_order=2)
        g[2:-2] = (f[:-4] - 8 * f[1:-3] + 8 * f[3:-1] - f[4:]) / (12 * h)
        return g

    fx, fy = r.m * d(tr.U + dx), r.m * d(tr.V + dy)
    sx, sy = kin.rotate(tr.phi, tr.xi_t, tr.eta_t)  # sliding velocity on the rail, lab axes
    return fx * sx + fy * sy + r.j * d(tr.Omega + tr.sigma) * tr.sigma


def test_energy_lost_is_the_work_of_the_drag(dragged):
    drag = dragged.info["drag"]
    T = _kinetic_energy(dragged)
    motors = _cum(_actuator_power(dragged), dragged.t)
    lost = -_cum(drag.power(dragged.phi, dragged.U, dragged.V, dragged.Omega), dragged.t)
    assert lost[-1] > 0.05 * np.max(T)  # a real loss, not a rounding
    balance = T - T[0] - motors + lost
    assert np.max(np.abs(balance[10:-10])) < 1e-5 * lost[-1]


def test_without_drag_the_same_balance_has_no_loss():
    tr = se.simulate(ROBOT, GAIT, periods=1, samples=4001)
    T = _kinetic_energy(tr)
    motors = _cum(_actuator_power(tr), tr.t)
    assert np.max(np.abs((T - T[0] - motors)[10:-10])) < 1e-6 * np.max(T)


def test_isotropic_drag_conserves_P_plus_cX_so_the_saucer_cannot_escape():
    c = 0.4
    tr = se.simulate(ROBOT, GAIT, periods=4, samples=801, drag=se.LinearDrag(c, c), rtol=1e-10)
    Px, Py = tr.info["P"]
    assert np.max(np.abs(Px + c * tr.X)) < 1e-8 and np.max(np.abs(Py + c * tr.Y)) < 1e-8
    assert np.allclose(se.steady_mean_velocity(ROBOT, GAIT, 1.0, se.LinearDrag(c, c)), 0.0, atol=1e-12)


# ---- per period and steady state (heading held) ------------------------------------------
@pytest.mark.parametrize(
    "drag", [se.LinearDrag(0.05, 0.2), se.LinearDrag(0.3, 0.3), se.LinearDrag(0.6, 0.1, turn=0.2)]
)
def test_speed_per_period_from_the_period_maps_is_the_simulation(drag):
    n = 6
    per = se.mean_velocity_per_period(ROBOT, GAIT, 1.0, drag, n)
    tr = se.simulate(ROBOT, GAIT, periods=n, samples=n * 8 + 1, drag=drag, rtol=1e-11)
    sim = np.diff(np.array([tr.X[::8], tr.Y[::8]]), axis=1).T / (2 * math.pi)
    assert np.allclose(per, sim, rtol=0, atol=1e-8)


@pytest.mark.parametrize(
    "gait", [se.Tumbling(xi0=0.4, eta0=-0.25), se.SmoothStart(psi=0.3, phi_hat=1.2, zeta_hat=0.5, k=3)]
)
def test_period_maps_hold_for_the_other_exact_gaits(gait):
    drag = se.LinearDrag(0.4, 0.1, turn=0.3)
    n = 4
    per = se.mean_velocity_per_period(ROBOT, gait, 1.3, drag, n)
    tr = se.simulate(ROBOT, gait, omega=1.3, periods=n, samples=n * 8 + 1, drag=drag, rtol=1e-11)
    sim = np.diff(np.array([tr.X[::8], tr.Y[::8]]), axis=1).T / (2 * math.pi / 1.3)
    assert np.allclose(per, sim, rtol=0, atol=1e-8)
    assert np.allclose(tr.phi, gait.phi(tr.tau), rtol=0, atol=1e-12)  # the heading is held


@pytest.mark.parametrize(
    ("omega", "drag"),
    [(1.0, se.LinearDrag(0.05, 0.2)), (20.0, se.LinearDrag(3.0, 0.0)), (0.1, se.LinearDrag(100.0, 100.0))],
)
def test_spectral_period_maps_equal_the_step_by_step_integration(omega, drag):
    gait = se.Zigzag(psi=0.3, phi_hat=2.5, a={2: 0.5}, b={1: 1.0, 3: -0.4})
    fast = se.period_maps(ROBOT, gait, omega, drag)
    slow = se.period_maps(ROBOT, gait, omega, drag, method="ivp")
    for a, b in zip(fast, slow, strict=True):
        assert np.allclose(a, b, rtol=0, atol=1e-9)
    with pytest.raises(ValueError, match="method"):
        se.period_maps(ROBOT, gait, omega, drag, method="euler")


def test_steady_mean_velocity_is_where_a_long_simulation_settles():
    drag = se.LinearDrag(xi=1.2, eta=0.3)  # settles in a few (M + m + mu)/c ~ 2 periods
    steady = se.steady_mean_velocity(ROBOT, GAIT, 1.0, drag)
    tr = se.simulate(ROBOT, GAIT, periods=30, samples=30 * 4 + 1, drag=drag, rtol=1e-10)
    last = np.array([tr.X[-1] - tr.X[-5], tr.Y[-1] - tr.Y[-5]]) / (2 * math.pi)
    first = np.array([tr.X[4] - tr.X[0], tr.Y[4] - tr.Y[0]]) / (2 * math.pi)
    assert np.allclose(last, steady, rtol=0, atol=1e-8)
    assert np.linalg.norm(first - steady) > 1e-3  # it did have to settle


def _small_drag_limit(robot, gait, ratio: float, n: int = 4096) -> np.ndarray:
    """The c -> 0 limit, independently: P constant, mean force <C Xdot> = 0 (trapezoid sums)."""
    tau = 2 * np.pi * np.arange(n) / n
    phi, phi_t = gait.phi(tau), gait.phi_tau(tau)
    xi, eta, xt, et = gait.xi(tau), gait.eta(tau), gait.xi_tau(tau), gait.eta_tau(tau)
    c, s = np.cos(phi), np.sin(phi)
    A = np.array([[c, -s], [s, c]]).transpose(2, 0, 1)  # (n, 2, 2)
    Kinv = np.diag([1 / (robot.m + robot.M1), 1 / (robot.m + robot.M2)])
    D = np.diag([1.0, ratio])
    w_rel = np.stack([xt - eta * phi_t, et + xi * phi_t], axis=1)  # body axes, omega = 1
    At = A.transpose(0, 2, 1)
    lhs = np.mean(A @ D @ Kinv @ At, axis=0)
    rhs = np.mean(np.einsum("nij,jk,kl,nl->ni", A, D, Kinv, robot.m * w_rel), axis=0)
    P = np.linalg.solve(lhs, rhs)
    body = np.einsum("kl,nl->nk", Kinv, np.einsum("nij,j->ni", At, P) - robot.m * w_rel)
    return np.mean(np.einsum("nij,nj->ni", A, body), axis=0)


@pytest.mark.parametrize("ratio", [4.0, 0.25])
def test_small_drag_limit_is_the_mean_force_balance_not_the_ideal_speed(ratio):
    limit = _small_drag_limit(ROBOT, GAIT, ratio)
    for c in (1e-3, 1e-4):
        steady = se.steady_mean_velocity(ROBOT, GAIT, 1.0, se.LinearDrag(c, ratio * c))
        assert np.allclose(steady, limit, rtol=0, atol=30 * c * np.linalg.norm(limit))
    ideal = GAIT.mean_velocity(ROBOT)
    assert abs(np.linalg.norm(limit) - np.linalg.norm(ideal)) > 0.05


def test_steady_speed_hardly_depends_on_the_size_of_the_drag():
    speeds = [
        np.linalg.norm(se.steady_mean_velocity(ROBOT, GAIT, 1.0, se.LinearDrag(c, 4 * c)))
        for c in (1e-4, 1e-2, 0.05)
    ]
    assert max(speeds) - min(speeds) < 1e-3 * max(speeds)


def test_isotropic_drag_stops_it_and_anisotropic_drag_settles():
    iso = np.linalg.norm(se.mean_velocity_per_period(ROBOT, GAIT, 1.0, se.LinearDrag(0.05, 0.05), 60), axis=1)
    assert iso[0] > 0.04 and iso[-1] < 1e-5 and np.all(np.diff(iso[10:]) < 0)
    ani = np.linalg.norm(se.mean_velocity_per_period(ROBOT, GAIT, 1.0, se.LinearDrag(0.05, 0.2), 60), axis=1)
    assert abs(ani[-1] - ani[-2]) < 1e-7 and ani[-1] > 3 * np.linalg.norm(GAIT.mean_velocity(ROBOT))


# ---- the independent figures, and quadratic drag (docs/drag.md) -------------------
def test_the_independent_figures_are_reproduced():
    ideal = np.linalg.norm(GAIT.mean_velocity(ROBOT))
    assert ideal == pytest.approx(0.0539, abs=5e-5)
    iso = np.linalg.norm(se.mean_velocity_per_period(ROBOT, GAIT, 1.0, se.LinearDrag(0.05, 0.05), 60), axis=1)
    assert iso[59] == pytest.approx(6.0e-6, abs=5e-8)  # the 60th period (index 59)
    assert np.linalg.norm(
        se.steady_mean_velocity(ROBOT, GAIT, 1.0, se.LinearDrag(0.05, 0.2))
    ) == pytest.approx(0.2103, abs=5e-5)  # the issue printed 0.2104 (0.21028 here)
    assert np.linalg.norm(
        se.steady_mean_velocity(ROBOT, GAIT, 1.0, se.LinearDrag(0.2, 0.05))
    ) == pytest.approx(0.1178, abs=5e-5)  # the issue printed 0.1179 (the c -> 0 limit)


def test_quadratic_isotropic_drag_does_not_stop_it():
    from drag_support import quadratic_drag_speeds, quadratic_small_drag_speed

    speeds = quadratic_drag_speeds(ROBOT, GAIT, k=1.0, periods=20)
    assert abs(speeds[-1] - speeds[-2]) < 1e-7  # settled
    assert speeds[-1] == pytest.approx(0.0330, abs=5e-5)
    limit = quadratic_small_drag_speed(ROBOT, GAIT)
    assert limit == pytest.approx(0.0332, abs=5e-5)
    assert abs(speeds[-1] - limit) < 0.01 * limit  # k = 1 is already close to the limit
