r"""Routes: from the origin through any waypoints, as one rest-to-rest motion.

The paper's concluding remark on controllability: "the use of a rectilinear trajectory (or a
trajectory consisting of several rectilinear parts) allows a robot's locomotion from any point
of space to any other point". :func:`plan_route` builds such a trajectory and hands it back as
*one* :class:`~saucer_edu.Controls` gait, so that
``simulate(robot, route.controls, route.omega, periods=route.periods)`` is the route: nothing
is teleported, and total momentum and angular momentum are zero at every instant, since the
equations of motion the library integrates (eqs. ``uv0``, ``dotphi``) are those two laws.

Derivation
----------
**Rest at the joins.** The body velocity (eq. ``uv0``) and rate (eq. ``dotphi``) are linear in
the rates :math:`(\dot\xi, \dot\eta, \sigma)`:

.. math::
    u = \lambda_1(\eta\dot\varphi - \dot\xi),\quad v = -\lambda_2(\xi\dot\varphi + \dot\eta),
    \quad \dot\varphi = \frac{\delta_1\dot\xi\eta - \delta_2\xi\dot\eta - j\sigma}
                             {J + \delta_1\eta^2 + \delta_2\xi^2}.

So where :math:`\xi_\tau = \eta_\tau = \sigma = 0` the body, the fluid and the actuator are all
at rest. Legs are joined at such instants, with moreover :math:`\xi = \eta = 0` (actuator at
the centroid): then the inertial displacement :math:`\mathbf X_0 = -\mathbb A(\varphi)
(\lambda_2\xi, \lambda_1\eta)^T` (eq. ``XYdot1``) vanishes and the centroid is exactly where
the active motion has brought it.

**Straight legs** run :math:`N` whole periods of Example 3's smooth start
(:class:`~saucer_edu.SmoothStart`): rail at slope :math:`\psi`,
:math:`\zeta_\tau = \hat\zeta(\cos\tau - \cos k\tau)`, so :math:`\zeta = \hat\zeta(\sin\tau -
\sin k\tau/k)` and the body angle is made to follow :math:`\varphi = \varphi_j +
\hat\varphi(\cos\tau - 1)` by the inverse-method spin (eq. ``dotphi1``, corrected)
:math:`j\sigma/\omega = \kappa_1\zeta\zeta_\tau - \varphi_\tau(J + \kappa_2\zeta^2)`. At
:math:`\tau = 2\pi n`: :math:`\zeta = \zeta_\tau = \zeta_{\tau\tau} = 0` and
:math:`\varphi_\tau = 0`, hence :math:`\sigma = 0`: every period starts and ends at rest, with
the actuator at the centroid and the body back at its join angle :math:`\varphi_j`. The
displacement over one period is the integral of the active velocity (eq. ``XYdot2``),

.. math::
    \Delta\mathbf X = \int_0^{2\pi}\Lambda\,\mathbb A(\varphi)
        \begin{bmatrix}1&0\\0&-1\end{bmatrix}
        \begin{bmatrix}\xi_\tau\\ \eta_\tau\end{bmatrix} d\tau
      = \hat\zeta\,\mathbb A(\varphi_j - \hat\varphi)\,\mathbf d_0,

linear in :math:`\hat\zeta` and turned with the body, where :math:`\mathbf d_0` is the
displacement per period of unit amplitude at mean heading 0. The planner computes
:math:`\mathbf d_0` by quadrature of that integral (the closed form, eq. ``WJ`` corrected, is
:math:`2\pi\Lambda(J_1 - (-1)^{(k-1)/2}J_k)(\sin\psi, \cos\psi)`: perpendicular to the rail
for :math:`\psi = 0`, "sine against cosine terms" of Example 1). To cover a distance
:math:`D` it takes the fewest periods :math:`N` whose amplitude
:math:`\hat\zeta = D/(N|\mathbf d_0|)` keeps the actuator's disc inside the hull, and the join
angle :math:`\varphi_j` that points :math:`\mathbf d_0` (or :math:`-\mathbf d_0`, with
:math:`\hat\zeta < 0`, whichever needs the smaller turn) at the waypoint.

**Turns at rest.** With the actuator at the centroid and not moving along the rail
(:math:`\xi = \eta = 0`), :math:`u = v = 0` and :math:`\dot\varphi = -j\sigma/J`: spinning the
disc one way turns the body the other way on the spot, by
:math:`\Delta\varphi = -(j/J)\int\sigma\,dt`. A turn leg lasts one period with
:math:`\sigma = \hat\sigma(1 - \cos\tau)` (zero, with zero derivative, at both ends), so
:math:`\hat\sigma = -J\omega\,\Delta\varphi/(2\pi j)`.

**Smoothness.** :math:`\xi, \eta` are :math:`C^2` across the joins (position, velocity and
acceleration zero on both sides), :math:`\sigma` is continuous (zero on both sides): the forces
and torques on the actuator stay finite, :math:`\varphi` is :math:`C^1` and :math:`\mathbf X`
is :math:`C^1`. Joins fall on whole periods, hence on panel boundaries of
:func:`~saucer_edu.simulate`'s Chebyshev integrator, which sees smooth functions on every
panel.

Units: lengths in the robot's unit [m], times [s], angles [rad], energies per unit span [J/m].
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _validate as v
from . import kinematics as kin
from .controls import Controls
from .energy import EnergyBudget, energy_budget
from .gaits import Gait, SmoothStart
from .robot import Robot
from .simulate import simulate
from .trajectory import Trajectory

Array = NDArray[np.float64]

__all__ = ["Leg", "Route", "plan_route", "hull_stroke_limit"]

#: The longest route :func:`~saucer_edu.simulate` integrates, in periods.
MAX_PERIODS = 10_000
#: Most waypoints a route takes.
MAX_WAYPOINTS = 1000
_TWO_PI = 2.0 * math.pi


def _wrap(a: float) -> float:
    """Angle in (-pi, pi] [rad]."""
    w = math.remainder(a, _TWO_PI)
    return math.pi if w == -math.pi else w


# ---------------------------------------------------------------------------------------
# The actuator inside the hull
# ---------------------------------------------------------------------------------------
def _distance_to_ellipse(px: float, py: float, a: float, b: float) -> float:
    """Distance from an interior point to the ellipse x^2/a^2 + y^2/b^2 = 1 [m]."""
    th = np.linspace(0.0, _TWO_PI, 2049)
    d = np.hypot(a * np.cos(th) - px, b * np.sin(th) - py)
    i = int(np.argmin(d))
    lo, hi = th[max(i - 1, 0)], th[min(i + 1, th.size - 1)]
    for _ in range(60):  # golden-section refinement on the bracketing interval
        m1 = hi - 0.618033988749895 * (hi - lo)
        m2 = lo + 0.618033988749895 * (hi - lo)
        f1 = math.hypot(a * math.cos(m1) - px, b * math.sin(m1) - py)
        f2 = math.hypot(a * math.cos(m2) - px, b * math.sin(m2) - py)
        if f1 < f2:
            hi = m2
        else:
            lo = m1
    t = 0.5 * (lo + hi)
    return min(float(d[i]), math.hypot(a * math.cos(t) - px, b * math.sin(t) - py))


def hull_stroke_limit(semi_axes: tuple[float, float], psi: float, actuator_radius: float) -> float:
    r"""Largest :math:`|\zeta|` along a rail at slope :math:`\psi` that keeps the disc inside.

    The actuator is a disc of radius :math:`r` centred at :math:`\zeta(\cos\psi, \sin\psi)` in
    body axes; the hull is the ellipse :math:`\xi^2/a^2 + \eta^2/b^2 \le 1`. The distance from
    the disc's centre to the ellipse decreases along the rail from the centroid outward (it is
    a concave function inside a convex set, even in :math:`\zeta`), so the limit is found by
    bisection on that distance.

    Parameters
    ----------
    semi_axes : (float, float)
        :math:`(a, b)`, the semi-axes along :math:`\xi, \eta` [m].
    psi : float
        Rail slope in body axes [rad].
    actuator_radius : float
        Radius of the actuator's disc :math:`r` [m], >= 0.

    Returns
    -------
    float
        The limit [m]; 0 when the disc only just fits at the centroid.

    Raises
    ------
    ValueError
        If the disc does not fit inside the hull even at the centroid.
    """
    a, b = (v.positive("semi_axes[0]", semi_axes[0]), v.positive("semi_axes[1]", semi_axes[1]))
    r = v.nonnegative("actuator_radius", actuator_radius)
    p = v.finite("psi", psi)
    if r >= min(a, b):
        raise ValueError(
            f"actuator_radius = {r:.6g} does not fit inside the hull with semi-axes ({a:.6g}, "
            f"{b:.6g}) even at the centroid"
        )
    c, s = math.cos(p), math.sin(p)
    lo, hi = 0.0, 1.0 / math.hypot(c / a, s / b)  # hi: the rail meets the hull
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if _distance_to_ellipse(mid * c, mid * s, a, b) >= r:
            lo = mid
        else:
            hi = mid
    return lo


def _stroke_shape(k: int) -> float:
    r""":math:`\max_\tau|\sin\tau - \sin k\tau/k|`, so that :math:`\max|\zeta| = |\hat\zeta|`
    times this number (dimensionless)."""
    t = np.linspace(0.0, _TWO_PI, 40001)
    g = np.abs(np.sin(t) - np.sin(k * t) / k)
    i = int(np.argmax(g))
    lo, hi = t[max(i - 1, 0)], t[min(i + 1, t.size - 1)]
    fine = np.linspace(lo, hi, 2001)
    return float(np.max(np.abs(np.sin(fine) - np.sin(k * fine) / k)))


# ---------------------------------------------------------------------------------------
# Legs and routes
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Leg:
    r"""One part of a route, from rest to rest.

    Attributes
    ----------
    kind : {"straight", "turn", "rest"}
        ``"straight"``: :attr:`periods` periods of :class:`~saucer_edu.SmoothStart` (the
        centroid moves along a straight mean path); ``"turn"``: the actuator rests at the
        centroid and its disc spins, the body turns on the spot; ``"rest"``: nothing moves
        (a route that need not move at all).
    gait : Gait
        What the leg runs, in that gait's own convention (:math:`\tau` from 0 at the leg's
        start): the :class:`~saucer_edu.SmoothStart` of a straight leg (its
        :math:`\varphi(0) = \hat\varphi`; in the route the body angle is offset so that it
        starts at the leg's start angle), or the :class:`~saucer_edu.Controls` of a turn.
    start_period : int
        Whole periods of the route before this leg.
    periods : int
        Duration in periods :math:`2\pi/\omega`.
    start, end : (float, float, float)
        Pose :math:`(X, Y, \varphi)` at the leg's start and end, at rest [m, m, rad]. The
        planner's prediction, from the quadrature in the module docstring.
    turn : float
        Body rotation over the leg, :math:`\varphi_{end} - \varphi_{start}` [rad].
    energy : EnergyBudget
        Mean kinetic energy of each part over the leg [J/m] (:func:`~saucer_edu.energy_budget`).
    """

    kind: str
    gait: Gait = field(repr=False)
    start_period: int
    periods: int
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    turn: float
    energy: EnergyBudget = field(repr=False)

    @property
    def displacement(self) -> Array:
        """Centroid displacement over the leg, lab axes, shape (2,) [m]."""
        return np.array([self.end[0] - self.start[0], self.end[1] - self.start[1]])


@dataclass(frozen=True, eq=False)
class Route:
    r"""A planned route: one :class:`~saucer_edu.Controls` gait from rest at the origin.

    ``simulate(route.robot, route.controls, route.omega, periods=route.periods)`` is the route
    (the controls' spin is computed for :attr:`omega`; at another frequency they describe
    another motion).

    Attributes
    ----------
    robot : Robot
    omega : float
        Frequency :math:`\omega` the route was planned for [rad/s].
    waypoints : ndarray
        Shape (n, 2), lab axes [m].
    tolerance : float
        The centroid passes within this distance of every waypoint [m].
    legs : tuple of Leg
        In order; each starts and ends at rest.
    controls : Controls
        :math:`\xi(\tau), \eta(\tau), \sigma(\tau)` of the whole route, with their exact
        :math:`\tau`-derivatives; all zero (at rest) before :math:`\tau = 0` and after
        :math:`\tau = 2\pi N`, :math:`N` = ``periods``. ``controls.phi0 = 0``.
    periods : int
        Duration in periods :math:`2\pi/\omega`.
    arrivals : ndarray
        Shape (n,): the time at which the centroid reaches each waypoint (the end of its
        straight leg, or the time it was already within :attr:`tolerance`) [s].
    energy : EnergyBudget
        Mean kinetic energy of each part over the whole route [J/m]; its ``mean_velocity`` is
        the net displacement over :attr:`time`. The time integral of the kinetic energy is
        ``energy.total * time`` [J s/m].
    """

    robot: Robot
    omega: float
    waypoints: Array
    tolerance: float
    legs: tuple[Leg, ...]
    controls: Controls = field(repr=False)
    periods: int
    arrivals: Array
    energy: EnergyBudget = field(repr=False)

    @property
    def time(self) -> float:
        r"""Duration :math:`2\pi\,\text{periods}/\omega` [s]."""
        return self.periods * _TWO_PI / self.omega

    @property
    def end(self) -> tuple[float, float, float]:
        r"""Final pose :math:`(X, Y, \varphi)`, at rest [m, m, rad]."""
        return self.legs[-1].end

    def trajectory(self, samples: int | None = None, method: str = "chebyshev") -> Trajectory:
        """Integrate the route's controls: :func:`~saucer_edu.simulate` with the route's
        robot, frequency and duration (``samples`` as there)."""
        return simulate(
            self.robot, self.controls, self.omega, periods=self.periods, samples=samples, method=method
        )

    def reversed(self) -> Controls:
        r"""The route run backwards in time: controls that bring the saucer back.

        With :math:`\tau_e = 2\pi\,\text{periods}`, the reversed controls are
        :math:`\xi_r(\tau) = \xi(\tau_e - \tau)`, :math:`\eta_r(\tau) = \eta(\tau_e - \tau)`
        (so :math:`\xi_{r,\tau} = -\xi_\tau(\tau_e - \tau)`) and
        :math:`\sigma_r(\tau) = -\sigma(\tau_e - \tau)`, starting from the route's final angle.
        The equations of motion are linear in the rates :math:`(\dot\xi, \dot\eta, \sigma)`,
        so every velocity changes sign: a saucer at rest at the route's end point with its
        final heading retraces the path, :math:`\mathbf X_r(t) = \mathbf X(t_e - t)`, and
        stops at the origin with :math:`\varphi = 0`. :func:`~saucer_edu.simulate` starts at
        :math:`\mathbf X = 0`, so there the reversed run ends at
        :math:`-\mathbf X(t_e)`.

        Returns
        -------
        Controls
            With ``phi0`` the route's final body angle [rad].
        """
        c = self.controls
        te = self.periods * _TWO_PI

        def back(f: Callable[[Array], ArrayLike], sign: float) -> Callable[[Array], Array]:
            return lambda tau: sign * np.asarray(f(te - np.asarray(tau, dtype=float)), dtype=float)

        assert c.xi_tau_fn is not None and c.eta_tau_fn is not None
        return Controls(
            xi=back(c.xi_fn, 1.0),
            eta=back(c.eta_fn, 1.0),
            sigma=back(c.sigma_fn, -1.0),
            xi_tau=back(c.xi_tau_fn, -1.0),
            eta_tau=back(c.eta_tau_fn, -1.0),
            phi0=self.end[2],
        )


class _Schedule:
    """The controls of a sequence of legs, piecewise in tau (zero outside them)."""

    def __init__(self, robot: Robot, omega: float, legs: Sequence[tuple[int, int, Gait]]) -> None:
        self.robot, self.omega = robot, omega
        self.starts = np.array([_TWO_PI * s for s, _, _ in legs], dtype=float)
        self.ends = np.array([_TWO_PI * (s + n) for s, n, _ in legs], dtype=float)
        self.gaits = [g for _, _, g in legs]

    def _eval(self, name: str, tau: ArrayLike) -> Array:
        t = np.asarray(tau, dtype=float)
        flat = np.ravel(t)
        out = np.zeros_like(flat)
        i = np.searchsorted(self.starts, flat, side="right") - 1
        i[(i >= 0) & (flat > self.ends[np.maximum(i, 0)])] = -1  # after the route: at rest
        order = np.argsort(i, kind="stable")  # group the phases by leg: O(N log N), not O(N legs)
        bounds = np.searchsorted(i[order], np.arange(len(self.gaits) + 1))
        for k, g in enumerate(self.gaits):
            sel = order[bounds[k] : bounds[k + 1]]
            if sel.size == 0:
                continue
            local = flat[sel] - self.starts[k]
            if name == "sigma":
                out[sel] = g.sigma(self.robot, local, self.omega)
            else:
                out[sel] = getattr(g, name)(local)
        return out.reshape(t.shape)

    def xi(self, tau: ArrayLike) -> Array:
        return self._eval("xi", tau)

    def eta(self, tau: ArrayLike) -> Array:
        return self._eval("eta", tau)

    def xi_tau(self, tau: ArrayLike) -> Array:
        return self._eval("xi_tau", tau)

    def eta_tau(self, tau: ArrayLike) -> Array:
        return self._eval("eta_tau", tau)

    def sigma(self, tau: ArrayLike) -> Array:
        return self._eval("sigma", tau)


#: A heading change smaller than this is round-off of the headings, not a turn [rad].
_TURN_ROUND_OFF = 1e-12


def _turn_controls(robot: Robot, omega: float, dphi: float, phi0: float) -> Controls:
    r"""One period turning the body by ``dphi`` at rest: :math:`\sigma = \hat\sigma(1-\cos\tau)`."""
    s_hat = -robot.J * omega * dphi / (_TWO_PI * robot.j)

    def zero(tau: Array) -> Array:
        return np.zeros_like(np.asarray(tau, dtype=float))

    return Controls(
        xi=zero, eta=zero, sigma=lambda tau: s_hat * (1.0 - np.cos(tau)), xi_tau=zero, eta_tau=zero, phi0=phi0
    )


def _unit_displacement(robot: Robot, psi: float, phi_hat: float, k: int) -> Array:
    r""":math:`\mathbf d_0`: displacement over one period of the smooth start with
    :math:`\hat\zeta = 1` and mean heading 0, by quadrature of the active velocity [m per m].

    The trapezoidal rule on a uniform grid is spectrally accurate for this periodic integrand;
    the grid is doubled until two estimates agree to round-off."""
    g = SmoothStart(psi=psi, phi_hat=phi_hat, zeta_hat=1.0, k=k)
    n, prev = 64, None
    while True:
        tau = _TWO_PI * np.arange(n) / n
        U, V = kin.active_velocity(robot, g.phi(tau), g.xi_tau(tau), g.eta_tau(tau))
        d = np.array([np.sum(U), np.sum(V)]) * _TWO_PI / n
        if prev is not None and np.max(np.abs(d - prev)) <= 1e-15 * max(1.0, np.max(np.abs(d))):
            return d
        if n >= 1 << 14:  # pragma: no cover - the integrand is an entire function of tau
            return d
        prev, n = d, 2 * n


def _combine(robot: Robot, omega: float, legs: Sequence[Leg], displacement: Array) -> EnergyBudget:
    """The route's energy budget: the legs' means weighted by their durations [J/m]."""
    total = sum(leg.periods for leg in legs)
    names = (
        "body_rotation",
        "fluid_added_mass",
        "fluid_added_inertia",
        "actuator_translation",
        "actuator_spin",
    )
    means = {n: sum(getattr(leg.energy, n) * leg.periods for leg in legs) / total for n in names}
    body = (
        sum(
            (leg.energy.body_translation_mean + leg.energy.body_translation_oscillating) * leg.periods
            for leg in legs
        )
        / total
    )
    Vbar = displacement / (total * _TWO_PI / omega)
    mean_part = 0.5 * robot.M * float(Vbar @ Vbar)
    return EnergyBudget(
        body_translation_mean=mean_part,
        body_translation_oscillating=max(body - mean_part, 0.0),
        mean_velocity=Vbar,
        total_mass=robot.total_mass,
        omega=omega,
        periods=float(total),
        **means,
    )


def _waypoints(waypoints: object) -> Array:
    try:
        w = np.array(waypoints, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"waypoints must be a list of (X, Y) points, got {waypoints!r}") from None
    if w.size == 0:
        raise ValueError("waypoints must hold at least one (X, Y) point, got an empty list")
    if w.ndim == 1 and w.size == 2:
        w = w.reshape(1, 2)
    if w.ndim != 2 or w.shape[1] != 2:
        raise ValueError(f"waypoints must be a list of (X, Y) points, got {waypoints!r}")
    if w.shape[0] > MAX_WAYPOINTS:
        raise ValueError(f"waypoints may hold at most {MAX_WAYPOINTS} points, got {w.shape[0]}")
    bad = np.argwhere(~np.isfinite(w))
    if bad.size:
        i = int(bad[0, 0])
        raise ValueError(f"waypoints[{i}] must be finite, got {tuple(w[i].tolist())!r}")
    return w


def plan_route(
    robot: Robot,
    waypoints: ArrayLike,
    *,
    omega: float = 1.0,
    tolerance: float = 1e-3,
    psi: float = 0.0,
    phi_hat: float = 1.2,
    k: int = 3,
    heading: float | None = None,
    max_stroke: float | None = None,
    actuator_radius: float | None = None,
) -> Route:
    r"""Plan a route from rest at the origin (:math:`\varphi = 0`) through the waypoints.

    The route alternates turns at rest and straight legs of whole periods of
    :class:`~saucer_edu.SmoothStart`, joined at rest (see the module docstring for the
    derivation). Each straight leg ends with the centroid on its waypoint (to the accuracy of
    the quadrature, far inside ``tolerance``); a waypoint already within ``tolerance`` of the
    centroid needs no leg.

    Parameters
    ----------
    robot : Robot
        With ``semi_axes`` (the hull), unless ``max_stroke`` is given.
    waypoints : array_like
        Shape (n, 2): points :math:`(X, Y)` in lab axes [m], visited in order; 1 to 1000.
    omega : float
        Frequency :math:`\omega` [rad/s], > 0.
    tolerance : float
        The centroid passes within this distance of every waypoint [m], > 0.
    psi : float
        Rail slope in body axes [rad] (the robot's build: one rail for the whole route).
    phi_hat : float
        Amplitude of the body's swing during a straight leg, :math:`\varphi = \varphi_j +
        \hat\varphi(\cos\tau - 1)` [rad]; 1.2 is the app's Example 3.
    k : int
        Odd harmonic of the smooth start, >= 3.
    heading : float, optional
        Body angle to end with [rad] (a last turn at rest); default: no last turn.
    max_stroke : float, optional
        Largest :math:`|\zeta|` the actuator may reach along the rail [m]. Default: the limit
        that keeps the actuator's disc inside the hull (:func:`hull_stroke_limit`); a larger
        value than that limit is refused.
    actuator_radius : float, optional
        Radius of the actuator's disc [m]; default :math:`\sqrt{2j/m}`, the uniform disc of
        :meth:`~saucer_edu.Robot.from_ellipse` and :meth:`~saucer_edu.Robot.from_lambdas`.

    Returns
    -------
    Route

    Raises
    ------
    ValueError
        For non-finite, empty or malformed waypoints, a non-positive ``tolerance`` or
        ``omega``, bad gait parameters, a robot without a hull and no ``max_stroke``, a
        robot that cannot travel (:math:`\Lambda = 0`) or a ``phi_hat`` at which the smooth
        start does not travel, and a waypoint the route cannot reach within
        :data:`MAX_PERIODS` periods with the stroke the hull allows.

    Examples
    --------
    >>> import saucer_edu as se
    >>> robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)
    >>> route = se.plan_route(robot, [(2, -1), (2.5, 1.5)], omega=1.0, tolerance=0.1)
    >>> traj = se.simulate(robot, route.controls, 1.0, periods=route.periods)
    """
    v.instance("robot", robot, Robot, v.ROBOT)
    w = v.positive("omega", omega)
    tol = v.positive("tolerance", tolerance)
    pts = _waypoints(waypoints)
    psi_ = v.finite("psi", psi)
    ph = v.finite("phi_hat", phi_hat)
    template = SmoothStart(psi=psi_, phi_hat=ph, zeta_hat=1.0, k=k)  # validates k
    kk = template.k
    final = None if heading is None else v.finite("heading", heading)

    # the stroke the hull allows
    if actuator_radius is None:
        r = math.sqrt(2.0 * robot.j / robot.m)
    else:
        r = v.nonnegative("actuator_radius", actuator_radius)
    limit = None
    if robot.semi_axes is not None:
        limit = hull_stroke_limit(robot.semi_axes, psi_, r)
    if max_stroke is None:
        if limit is None:
            raise ValueError(
                "robot.semi_axes is None: the hull is unknown, so the actuator's stroke cannot "
                "be bounded; give the robot semi_axes or pass max_stroke"
            )
        stroke = limit
    else:
        stroke = v.positive("max_stroke", max_stroke)
        if limit is not None and stroke > limit:
            raise ValueError(
                f"max_stroke = {max_stroke!r} takes the actuator's disc (radius {r:.6g}) outside "
                f"the hull: along the rail at psi = {psi_:.6g} at most {limit:.6g}"
            )
    shape = _stroke_shape(kk)
    zeta_max = stroke / shape  # largest |zeta_hat|

    d0 = _unit_displacement(robot, psi_, ph, kk)
    step = float(np.hypot(*d0))  # displacement per period per unit zeta_hat [m/m]
    alpha0 = math.atan2(d0[1], d0[0]) - ph  # direction of d0 at join angle 0

    plan: list[tuple[str, int, Gait, float, float]] = []  # kind, periods, gait, dphi, zeta
    X, Y, phi = 0.0, 0.0, 0.0
    poses = [(X, Y, phi)]
    arrive_period = []
    period = 0

    def turn_to(target: float) -> None:
        nonlocal phi, period
        dphi = _wrap(target - phi)
        if abs(dphi) <= _TURN_ROUND_OFF:  # round-off of a heading, not a turn: no wasted period
            return
        plan.append(("turn", 1, _turn_controls(robot, w, dphi, phi), dphi, 0.0))
        phi = phi + dphi
        period += 1
        poses.append((X, Y, phi))

    for i, (px, py) in enumerate(pts):
        dx, dy = px - X, py - Y
        D = math.hypot(dx, dy)
        if D <= tol:
            arrive_period.append(period)
            continue
        if robot.Lambda == 0.0:
            raise ValueError(
                f"waypoints[{i}] = ({px:.6g}, {py:.6g}) cannot be reached: robot.Lambda = 0 "
                "(equal added masses, a circular hull), so the saucer does not travel"
            )
        if step <= 1e-12 * abs(robot.Lambda):
            raise ValueError(
                f"phi_hat = {phi_hat!r} gives the smooth start no mean velocity "
                f"(J1 - (-1)^((k-1)/2) Jk = 0 there), so the saucer cannot travel; choose "
                "another phi_hat"
            )
        theta = math.atan2(dy, dx)
        # join angle pointing +d0 (zeta_hat > 0) or -d0 (zeta_hat < 0): the smaller turn
        fwd = _wrap(theta - alpha0 - phi)
        back = _wrap(theta + math.pi - alpha0 - phi)
        sign = 1.0 if abs(fwd) <= abs(back) else -1.0
        turn_to(phi + (fwd if sign > 0 else back))
        N = max(1, math.ceil(D / (step * zeta_max) * (1.0 - 1e-12)))
        if period + N > MAX_PERIODS:
            raise ValueError(
                f"waypoints[{i}] = ({px:.6g}, {py:.6g}) cannot be reached within {MAX_PERIODS} "
                f"periods: with the stroke the hull allows (|zeta| <= {stroke:.6g} along the "
                f"rail) the saucer covers at most {step * zeta_max:.6g} per period and needs "
                f"{N} periods for this leg after {period}"
            )
        zh = sign * D / (N * step)
        gait = SmoothStart(psi=psi_, phi_hat=ph, zeta_hat=zh, k=kk)
        plan.append(("straight", N, gait, 0.0, zh))
        # the displacement the leg makes: zeta_hat A(phi - phi_hat) d0 per period
        c, s = math.cos(phi - ph), math.sin(phi - ph)
        X += N * zh * (c * d0[0] - s * d0[1])
        Y += N * zh * (s * d0[0] + c * d0[1])
        period += N
        poses.append((float(X), float(Y), phi))
        arrive_period.append(period)
    if final is not None:
        turn_to(phi + _wrap(final - phi))
    if not plan:  # nothing to do: one period at rest
        plan.append(("rest", 1, _turn_controls(robot, w, 0.0, 0.0), 0.0, 0.0))
        period = 1
        poses.append((X, Y, phi))

    legs: list[Leg] = []
    sched: list[tuple[int, int, Gait]] = []
    start = 0
    unit_turn: EnergyBudget | None = None
    for j, (kind, n, leg_gait, dphi, _zh) in enumerate(plan):
        if kind == "turn":
            # every kinetic energy of a turn is quadratic in the spin, hence in dphi
            if unit_turn is None:
                unit_turn = energy_budget(robot, _turn_controls(robot, w, 1.0, 0.0), w, 1)
            scaled: dict[str, Any] = {name: value * dphi * dphi for name, value in unit_turn.parts().items()}
            budget = dataclasses.replace(unit_turn, **scaled)
        else:
            budget = energy_budget(robot, leg_gait, omega=w, periods=1)
        disp = np.array(poses[j + 1][:2]) - np.array(poses[j][:2])
        budget = dataclasses.replace(budget, mean_velocity=disp / (n * _TWO_PI / w), periods=float(n))
        legs.append(
            Leg(
                kind=kind,
                gait=leg_gait,
                start_period=start,
                periods=n,
                start=poses[j],
                end=poses[j + 1],
                turn=dphi,
                energy=budget,
            )
        )
        sched.append((start, n, leg_gait))
        start += n
    schedule = _Schedule(robot, w, sched)
    controls = Controls(
        xi=schedule.xi,
        eta=schedule.eta,
        sigma=schedule.sigma,
        xi_tau=schedule.xi_tau,
        eta_tau=schedule.eta_tau,
        phi0=0.0,
    )
    return Route(
        robot=robot,
        omega=w,
        waypoints=pts,
        tolerance=tol,
        legs=tuple(legs),
        controls=controls,
        periods=start,
        arrivals=np.array(arrive_period, dtype=float) * _TWO_PI / w,
        energy=_combine(robot, w, legs, np.array([X, Y])),
    )
