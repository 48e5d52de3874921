r"""Missions: five courses on the lab plane, a student's route of legs, the judge and the score.

A mission is a game screen: a course (buoys, gates, a dock) on the lab plane, a route the
student builds leg by leg, and a judge. Nothing here draws or reads widgets; the app's
mission mode (:mod:`saucer_edu.mission`) only wires these functions.

**Legs.** A student's leg (:class:`MissionLeg`) is a turn at rest followed by whole periods of
Example 3's smooth start (:class:`~saucer_edu.SmoothStart`, rail at the mission robot's
:math:`\psi`): the two building blocks of :func:`~saucer_edu.plan_route`, which both start and
end at rest with the actuator at the centroid. The legs are joined into *one*
:class:`~saucer_edu.Controls` motion (the planner's schedule, :mod:`saucer_edu.core.routes`),
so sailing a route is :func:`~saucer_edu.simulate` integrating the equations of motion from
rest at the origin with :math:`\varphi = 0`: nothing is moved by hand between legs, and total
momentum and angular momentum are zero at every instant. A zigzag or tumbling gait cannot be a
leg: it does not start from rest (its actuator or body would have to jump into motion).

**Turns.** With the actuator still at the centroid, spinning its disc turns the body the other
way on the spot (angular momentum, :math:`\Delta\varphi = -(j/J)\int\sigma\,dt`); the centroid
does not move. A turn takes one period. A straight leg then travels along a direction fixed in
the body: turning the body is what changes the direction of travel.

**Energy.** In the paper's ideal fluid nothing is dissipated. The actuator sets the body, the
fluid and itself in motion and takes that kinetic energy back when they stop: a route from
rest to rest gives back exactly what it was given. The score's energy is the kinetic energy
the actuator must *supply* along the route (and take back),

.. math::
    E = \int_0^{t_e}\max\Big(\frac{dT}{dt}, 0\Big)\,dt,

the sum of the rises of the total kinetic energy :math:`T(t)` of body, fluid and actuator
(:func:`~saucer_edu.energy.kinetic_energy`; :math:`T` depends on the controls only). It is
not a dissipated cost: an actuator that stored and reused what it takes back would need only
the largest :math:`T` along the way (:attr:`Score.peak_kinetic_energy`). Energies are per unit
span [J/m], times in seconds [s], lengths in metres [m], angles in degrees [°] where a student
types them and radians [rad] elsewhere.

**Links.** :func:`to_link` and :func:`parse_link` write and read the value of the app's
``?mission=`` parameter: the level, optionally a buoy of its own, and the route, e.g.
``2/t90,n5,z0.5`` (level 2; one leg: turn 90°, then 5 periods at :math:`\hat\zeta = 0.5`).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cache

import numpy as np
from numpy.typing import NDArray

from . import _validate as v
from . import routes as rt
from .controls import Controls
from .energy import kinetic_energy
from .gaits import Gait, SmoothStart
from .robot import Robot
from .routes import Route, plan_route
from .simulate import simulate
from .trajectory import Trajectory

Array = NDArray[np.float64]

__all__ = [
    "GAITS",
    "LEVELS",
    "Buoy",
    "Check",
    "Course",
    "Dock",
    "Gate",
    "Level",
    "MissionLeg",
    "Score",
    "Voyage",
    "judge",
    "least_energy_gait",
    "least_energy_periods",
    "level",
    "mission_robot",
    "parse_link",
    "planned_legs",
    "planner_route",
    "route_controls",
    "sail",
    "sail_route",
    "score",
    "stroke_limit",
    "to_link",
]

#: Rail slope of the mission robot [rad]: one rail for every leg (the robot's build).
PSI = 0.0
#: Frequency of every mission [rad/s].
OMEGA = 1.0
#: Most legs a route may hold.
MAX_LEGS = 20
#: Most periods of one leg, and of a whole route.
MAX_LEG_PERIODS = 100
MAX_ROUTE_PERIODS = 300
#: Longest ``?mission=`` value accepted [characters].
MAX_LINK = 1000
#: Farthest a buoy of a link may lie from the start [m].
MAX_BUOY_DISTANCE = 10.0
#: Samples per period of a sailed route (the judge looks between samples too).
SAMPLES_PER_PERIOD = 64
#: Samples per period of the kinetic energy for the score.
ENERGY_SAMPLES = 1024
#: Radius of a gate's post [m].
POST_RADIUS = 0.05
_TWO_PI = 2.0 * math.pi

#: The gaits a leg may use: (label, phi_hat [rad], k). Each is a smooth start on the
#: mission robot's rail; the app adds its own current smooth start.
GAITS: tuple[tuple[str, float, int], ...] = (
    ("smooth start, φ̂ = 1.2 rad, k = 3", 1.2, 3),
    ("smooth start, φ̂ = 0.6 rad, k = 3", 0.6, 3),
    ("smooth start, φ̂ = 1.8 rad, k = 3", 1.8, 3),
    ("smooth start, φ̂ = 1.2 rad, k = 5", 1.2, 5),
)


@cache
def mission_robot() -> Robot:
    """The robot of every mission: paper Example 6's ellipse, ``Robot.from_ellipse(
    mass_ratio=0.5, aspect=2.0)`` (semi-axes 1 m and 0.5 m, neutrally buoyant in water)."""
    return Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)


def _actuator_radius(robot: Robot) -> float:
    return math.sqrt(2.0 * robot.j / robot.m)


@cache
def _stroke(k: int) -> tuple[float, float]:
    """(largest |zeta| along the rail [m], max|sin t - sin kt / k|) for the mission robot."""
    robot = mission_robot()
    assert robot.semi_axes is not None
    return (rt.hull_stroke_limit(robot.semi_axes, PSI, _actuator_radius(robot)), rt._stroke_shape(k))


def stroke_limit(k: int = 3) -> float:
    r"""Largest :math:`|\hat\zeta|` of a leg with harmonic ``k`` that keeps the actuator's disc
    inside the mission robot's hull [m] (:func:`~saucer_edu.core.routes.hull_stroke_limit`)."""
    limit, shape = _stroke(_k("k", k))
    return limit / shape


@cache
def _unit_step(phi_hat: float, k: int) -> Array:
    """Displacement over one period of a leg with zeta_hat = 1 at join angle 0 [m per m]."""
    return rt._unit_displacement(mission_robot(), PSI, phi_hat, k)


def _k(name: str, value: object) -> int:
    kk = v.positive_int(name, value)
    if kk < 3 or kk % 2 == 0 or kk > 9:
        raise ValueError(f"{name} must be an odd integer from 3 to 9, got {value!r}")
    return kk


# ---------------------------------------------------------------------------------------
# Legs
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class MissionLeg:
    r"""One leg of a student's route: a turn at rest, then whole periods of a smooth start.

    Attributes
    ----------
    turn : float
        Body rotation at rest before the periods [°], in [-180, 180]; 0 = no turn (a turn
        takes one period).
    periods : int
        Whole periods of the smooth start, 0 to :data:`MAX_LEG_PERIODS` (0: only the turn).
    zeta_hat : float
        Amplitude :math:`\hat\zeta` of :math:`\zeta_\tau = \hat\zeta(\cos\tau - \cos k\tau)`
        [m]; negative backs up. :math:`|\hat\zeta| \le` :func:`stroke_limit` (the actuator
        stays inside the hull).
    phi_hat : float
        Body swing :math:`\varphi = \varphi_j + \hat\varphi(\cos\tau - 1)` [rad], in [-π, π].
    k : int
        Odd harmonic, 3 to 9.

    Raises
    ------
    ValueError
        Naming the field and the value, for anything else (a leg that does nothing too).
    """

    turn: float = 0.0
    periods: int = 0
    zeta_hat: float = 0.5
    phi_hat: float = 1.2
    k: int = 3

    def __post_init__(self) -> None:
        t = v.finite("turn", self.turn)
        if not -180.0 <= t <= 180.0:
            raise ValueError(f"turn must be between -180 and 180 degrees, got {self.turn!r}")
        n: object = self.periods
        if isinstance(n, bool) or not isinstance(n, int | np.integer):
            if isinstance(n, float) and n.is_integer():
                n = int(n)
            else:
                raise ValueError(f"periods must be a whole number, got {self.periods!r}")
        assert isinstance(n, int | np.integer)
        if not 0 <= n <= MAX_LEG_PERIODS:
            raise ValueError(f"periods must be between 0 and {MAX_LEG_PERIODS}, got {self.periods!r}")
        kk = _k("k", self.k)
        ph = v.finite("phi_hat", self.phi_hat)
        if abs(ph) > math.pi:
            raise ValueError(f"phi_hat must be between -pi and pi, got {self.phi_hat!r}")
        z = v.finite("zeta_hat", self.zeta_hat)
        lim = stroke_limit(kk)
        if abs(z) > lim * (1.0 + 1e-12):
            raise ValueError(
                f"zeta_hat = {self.zeta_hat!r} takes the actuator's disc outside the hull: with "
                f"k = {kk}, |zeta_hat| must be at most {lim:.4g} m"
            )
        if n > 0 and z == 0.0:
            raise ValueError("zeta_hat must be non-zero for a leg with periods (an empty gait), got 0")
        if n == 0 and t == 0.0:
            raise ValueError("a leg must turn or run periods: turn = 0 and periods = 0 do nothing")
        if n == 0:  # a turn alone: the gait fields mean nothing, keep the defaults
            z, ph, kk = 0.5, 1.2, 3
        object.__setattr__(self, "turn", t)
        object.__setattr__(self, "periods", int(n))
        object.__setattr__(self, "zeta_hat", z)
        object.__setattr__(self, "phi_hat", ph)
        object.__setattr__(self, "k", kk)

    @property
    def gait(self) -> SmoothStart:
        """The leg's smooth start on the mission robot's rail."""
        return SmoothStart(psi=PSI, phi_hat=self.phi_hat, zeta_hat=self.zeta_hat, k=self.k)

    @property
    def total_periods(self) -> int:
        """Periods the leg takes: one for a turn, plus :attr:`periods`."""
        return (1 if self.turn != 0.0 else 0) + self.periods


def _legs(legs: object) -> tuple[MissionLeg, ...]:
    if isinstance(legs, MissionLeg):
        legs = (legs,)
    if not isinstance(legs, Sequence) or isinstance(legs, str):
        raise ValueError(f"legs must be a list of MissionLeg, got {legs!r}")
    if not legs:
        raise ValueError("legs must hold at least one leg, got an empty route")
    if len(legs) > MAX_LEGS:
        raise ValueError(f"legs may hold at most {MAX_LEGS} legs, got {len(legs)}")
    for i, leg in enumerate(legs):
        if not isinstance(leg, MissionLeg):
            raise ValueError(f"legs[{i}] must be a MissionLeg, got {leg!r}")
    total = sum(leg.total_periods for leg in legs)
    if total > MAX_ROUTE_PERIODS:
        raise ValueError(f"the route takes {total} periods; at most {MAX_ROUTE_PERIODS} are sailed")
    return tuple(legs)


def route_controls(legs: Sequence[MissionLeg]) -> tuple[Controls, int]:
    r"""The legs as one :class:`~saucer_edu.Controls` motion from rest, and its periods.

    Built exactly as :func:`~saucer_edu.plan_route` builds its routes: turns
    :math:`\sigma = \hat\sigma(1 - \cos\tau)` with the actuator at the centroid, straight legs
    of whole periods of :class:`~saucer_edu.SmoothStart`, joined at rest on whole periods.

    Parameters
    ----------
    legs : sequence of MissionLeg

    Returns
    -------
    (Controls, int)
        The controls (``phi0 = 0``) and the route's duration in periods.
    """
    ls = _legs(legs)
    robot = mission_robot()
    sched: list[tuple[int, int, Gait]] = []
    p = 0
    for leg in ls:
        if leg.turn != 0.0:
            sched.append((p, 1, rt._turn_controls(robot, OMEGA, math.radians(leg.turn), 0.0)))
            p += 1
        if leg.periods:
            sched.append((p, leg.periods, leg.gait))
            p += leg.periods
    s = rt._Schedule(robot, OMEGA, sched)
    return Controls(xi=s.xi, eta=s.eta, sigma=s.sigma, xi_tau=s.xi_tau, eta_tau=s.eta_tau, phi0=0.0), p


# ---------------------------------------------------------------------------------------
# Courses and levels
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Buoy:
    """A buoy to reach: the centroid must come within ``radius`` of ``(x, y)`` [m]."""

    x: float
    y: float
    radius: float = 0.15


@dataclass(frozen=True)
class Gate:
    """A gate to pass: two posts ``half_width`` either side of ``(x, y)`` [m]; the centroid's
    path must cross the line between them in the ``direction`` [rad] (lab angle)."""

    x: float
    y: float
    direction: float
    half_width: float = 1.6

    @property
    def posts(self) -> Array:
        """The two posts, shape (2, 2) [m]: left then right of the crossing direction."""
        nx, ny = -math.sin(self.direction), math.cos(self.direction)
        h = self.half_width
        return np.array([[self.x + h * nx, self.y + h * ny], [self.x - h * nx, self.y - h * ny]])


@dataclass(frozen=True)
class Dock:
    """A dock: the route must end with the centroid within ``radius`` of ``(x, y)`` [m] and
    the body angle within ``tolerance`` of ``heading`` [rad]."""

    x: float
    y: float
    heading: float
    radius: float = 0.15
    tolerance: float = math.radians(10.0)


@dataclass(frozen=True)
class Course:
    """What a level puts on the lab plane: buoys (reached in order), gates (passed in
    order, after the buoys) and a dock (where the route ends)."""

    buoys: tuple[Buoy, ...] = ()
    gates: tuple[Gate, ...] = ()
    dock: Dock | None = None


@dataclass(frozen=True)
class Level:
    """A mission level.

    Attributes
    ----------
    number : int
        1 to 5.
    title : str
    goal : str
        The learning goal, in one line; it names what is to be found out, never the answer.
    task : str
        What the student must do, in one line.
    course : Course
    least_energy : bool
        Level 5: the route must also reach the buoy with at most :attr:`energy_target`.
    lesson : str
        What the level shows, in one line: shown once the student's own route has passed
        (it answers the task's question, so never before).
    """

    number: int
    title: str
    goal: str
    task: str
    course: Course
    least_energy: bool = False
    lesson: str = ""

    @property
    def energy_target(self) -> float | None:
        """At most this energy passes a least-energy level [J/m]: 10 % above the least that
        any gait of :data:`GAITS` needs to reach the buoy in one straight leg (any number of
        periods; :func:`least_energy_gait`). ``None`` for other levels."""
        if not self.least_energy:
            return None
        b = self.course.buoys[0]
        return 1.1 * least_energy_gait(math.hypot(b.x, b.y))[3]

    def with_buoy(self, x: float, y: float) -> Level:
        """The same level with its one buoy moved to ``(x, y)`` [m] (a lecturer's challenge).

        Raises
        ------
        ValueError
            For a level without exactly one buoy, a non-finite point, a point inside the hull
            at the start (the saucer is already there) or farther than
            :data:`MAX_BUOY_DISTANCE`.
        """
        c = self.course
        if len(c.buoys) != 1 or c.gates or c.dock:
            raise ValueError(
                f"level {self.number} has no single buoy to move (x, y apply to levels 1, 2 and 5)"
            )
        px, py = v.finite("x", x), v.finite("y", y)
        a, b = mission_robot().semi_axes or (1.0, 1.0)
        if (px / a) ** 2 + (py / b) ** 2 <= 1.0:
            raise ValueError(
                f"the buoy at (x, y) = ({x!r}, {y!r}) lies inside the hull at the "
                "start: put it outside the saucer"
            )
        if math.hypot(px, py) > MAX_BUOY_DISTANCE:
            raise ValueError(
                f"the buoy at (x, y) = ({x!r}, {y!r}) is farther than {MAX_BUOY_DISTANCE:g} m from the start"
            )
        if self.least_energy:
            least_energy_gait(math.hypot(px, py))  # reachable within the periods allowed
        buoy = Buoy(px, py, c.buoys[0].radius)
        return Level(
            self.number,
            self.title,
            self.goal,
            self.task,
            Course(buoys=(buoy,)),
            self.least_energy,
            self.lesson,
        )


def ahead() -> float:
    r"""Direction of travel of a leg of the first gait of :data:`GAITS` with
    :math:`\hat\zeta > 0` and no turn [rad] (lab angle; computed by quadrature of the active
    velocity, :mod:`saucer_edu.core.routes`): "straight ahead" of the levels."""
    _, ph, k = GAITS[0]
    d0 = _unit_step(ph, k)
    return math.atan2(d0[1], d0[0]) - ph


def _frame(u: float, w: float) -> tuple[float, float]:
    """A point ``u`` ahead and ``w`` to the left of the start [m] -> lab (x, y)."""
    th = ahead()
    c, s = math.cos(th), math.sin(th)
    return (u * c - w * s, u * s + w * c)


@cache
def _levels() -> tuple[Level, ...]:
    th = ahead()
    g1 = _frame(1.6, 0.0)
    g2 = _frame(3.4, 1.8)
    return (
        Level(
            1,
            "Straight ahead",
            "Find out what sets how far the saucer goes in a leg of whole periods.",
            "Reach the buoy straight ahead.",
            Course(buoys=(Buoy(*_frame(1.0, 0.0)),)),
            lesson="Each period of a smooth start moves the saucer by the same step, in proportion "
            "to its amplitude ζ̂: the distance sets the periods and the amplitude.",
        ),
        Level(
            2,
            "A right angle",
            "Find out how a saucer whose stroke runs along one rail changes its direction of travel.",
            "Reach the buoy at 90° to your left. What must change in the gait?",
            Course(buoys=(Buoy(*_frame(0.0, 1.0)),)),
            lesson="The direction of travel turns with the body's heading: to go at a right angle, "
            "first turn the body at rest by spinning the actuator's disc.",
        ),
        Level(
            3,
            "Two gates",
            "Find out how to join legs so that a route passes points chosen in advance.",
            "Pass through gate 1, then gate 2, without touching a post.",
            Course(gates=(Gate(*g1, th), Gate(*g2, th + math.pi / 2))),
            lesson="Legs joined at rest reach any point: plan where each leg must end.",
        ),
        Level(
            4,
            "Docking",
            "Find out whether the saucer can choose where it ends and which way it faces.",
            "End in the dock, facing the way its outline shows (within 10°).",
            Course(dock=Dock(*_frame(1.2, 0.8), heading=math.pi / 2)),
            lesson="Position and heading are set apart: a turn at rest changes the heading and "
            "leaves the centroid where it is.",
        ),
        Level(
            5,
            "Least energy",
            "Find out what a route's energy depends on.",
            "Reach the buoy with as little energy as you can: within 10 % of the least any "
            "gait of the list needs.",
            Course(buoys=(Buoy(*_frame(1.2, 0.0)),)),
            least_energy=True,
            lesson="Every period costs energy to swing the body and a larger stroke costs more: "
            "the cheapest route balances the gait's swing, its amplitude and the periods.",
        ),
    )


class _Levels(Sequence):
    """The five levels, built on first use (they need the planner's quadrature)."""

    def __getitem__(self, i):
        return _levels()[i]

    def __len__(self) -> int:
        return 5


#: The five levels, in order of rising difficulty (``LEVELS[0]`` is level 1).
LEVELS: Sequence[Level] = _Levels()


def level(number: object) -> Level:
    """Level ``number`` (1 to 5); ``ValueError`` naming the value otherwise."""
    if isinstance(number, bool) or not isinstance(number, int | np.integer):
        raise ValueError(f"level must be a whole number from 1 to {len(LEVELS)}, got {number!r}")
    if not 1 <= int(number) <= len(LEVELS):
        raise ValueError(f"level {number!r} does not exist: levels are 1 to {len(LEVELS)}")
    return LEVELS[int(number) - 1]


# ---------------------------------------------------------------------------------------
# Score and judge
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Score:
    """Time and energy of a route.

    Attributes
    ----------
    time : float
        Duration [s].
    energy : float
        Kinetic energy the actuator supplies along the route, and takes back (module
        docstring) [J/m].
    peak_kinetic_energy : float
        Largest total kinetic energy along the route [J/m].
    """

    time: float
    energy: float
    peak_kinetic_energy: float


def score(controls: Gait, periods: int) -> Score:
    r"""Time and energy of a rest-to-rest motion of the mission robot.

    :math:`T(t)` from :func:`~saucer_edu.energy.kinetic_energy` on :data:`ENERGY_SAMPLES`
    samples a period; the energy is the sum of its rises (module docstring). Refining the
    grid changes it by a relative :math:`O(h^2)` (the rises are exact between samples, only
    the peaks are cut).

    Parameters
    ----------
    controls : Gait
        A motion from rest (e.g. :func:`route_controls`, or a planner's ``route.controls``).
    periods : int
        Its duration in periods.

    Returns
    -------
    Score
    """
    P = v.positive_int("periods", periods)
    tau = np.linspace(0.0, _TWO_PI * P, ENERGY_SAMPLES * P + 1)
    T = kinetic_energy(mission_robot(), controls, tau, OMEGA)["total"]
    rises = np.diff(T)
    return Score(
        time=_TWO_PI * P / OMEGA,
        energy=float(np.sum(rises[rises > 0.0])),
        peak_kinetic_energy=float(np.max(T)),
    )


@cache
def _period_energy(phi_hat: float, k: int, zeta_hat: float) -> float:
    return score(SmoothStart(psi=PSI, phi_hat=phi_hat, zeta_hat=zeta_hat, k=k), 1).energy


@cache
def least_energy_periods(
    distance: float, phi_hat: float = GAITS[0][1], k: int = GAITS[0][2]
) -> tuple[int, float]:
    r"""The number of periods of one straight leg that covers ``distance`` for the least
    energy, and that energy [J/m].

    Every period of a straight leg starts and ends at rest, so :math:`N` periods cost
    :math:`N` times one period at :math:`\hat\zeta = D/(N|\mathbf d_0|)`. Few periods need a
    large stroke; many periods swing the body many times: the least lies between. Scans
    :math:`N` from the fewest the hull allows to :data:`MAX_LEG_PERIODS`.

    Parameters
    ----------
    distance : float
        [m], > 0.
    phi_hat : float
        [rad].
    k : int

    Returns
    -------
    (int, float)
        Periods, energy [J/m].
    """
    D = v.positive("distance", distance)
    step = float(np.hypot(*_unit_step(phi_hat, k)))
    zmax = stroke_limit(k)
    n0 = max(1, math.ceil(D / (step * zmax) * (1.0 - 1e-12)))
    if n0 > MAX_LEG_PERIODS:
        raise ValueError(f"distance = {distance!r} takes more than {MAX_LEG_PERIODS} periods")
    best = (n0, math.inf)
    for n in range(n0, MAX_LEG_PERIODS + 1):
        e = n * _period_energy(phi_hat, k, D / (n * step))
        if e < best[1]:
            best = (n, e)
        elif e > 1.5 * best[1]:  # past the least: the energy only grows from here
            break
    return best


@cache
def least_energy_gait(distance: float) -> tuple[float, int, int, float]:
    """The gait of :data:`GAITS` and the periods that cover ``distance`` in one straight leg
    for the least energy: ``(phi_hat [rad], k, periods, energy [J/m])``
    (:func:`least_energy_periods` for each gait)."""
    best: tuple[float, int, int, float] | None = None
    for _, ph, k in GAITS:
        try:
            n, e = least_energy_periods(distance, ph, k)
        except ValueError:
            continue
        if best is None or e < best[3]:
            best = (ph, k, n, e)
    if best is None:
        raise ValueError(f"distance = {distance!r} takes more than {MAX_LEG_PERIODS} periods with every gait")
    return best


@dataclass(frozen=True)
class Check:
    """One thing the judge checked: ``name`` (e.g. ``"buoy 1"``), ``passed``, ``text`` (one
    sentence for the student)."""

    name: str
    passed: bool
    text: str


def _seg_point_distance(P: Array, q: Array) -> Array:
    """Distance from point q to each segment P[i] -> P[i+1] [m], shape (n-1,)."""
    a, b = P[:-1], P[1:]
    d = b - a
    L2 = np.einsum("ij,ij->i", d, d)
    t = np.where(L2 > 0, np.einsum("ij,ij->i", q - a, d) / np.where(L2 > 0, L2, 1.0), 0.0)
    t = np.clip(t, 0.0, 1.0)
    closest = a + t[:, None] * d
    return np.hypot(*(closest - q).T)


def _crossings(P: Array, gate: Gate) -> NDArray[np.intp]:
    """Indices i of path segments P[i] -> P[i+1] that cross the gate's line between its posts
    in its direction."""
    p0, p1 = gate.posts
    a, b = P[:-1], P[1:]
    n = np.array([math.cos(gate.direction), math.sin(gate.direction)])
    sa = (a - (p0 + p1) / 2) @ n
    sb = (b - (p0 + p1) / 2) @ n
    forward = (sa < 0.0) & (sb >= 0.0)
    t = np.where(forward, sa / np.where(sa - sb != 0, sa - sb, 1.0), 0.0)
    x = a + t[:, None] * (b - a)
    along = (x - p0) @ (p1 - p0) / float((p1 - p0) @ (p1 - p0))
    return np.flatnonzero(forward & (along >= 0.0) & (along <= 1.0))


def _post_hits(tr: Trajectory, posts: Array) -> bool:
    """Does any post touch the hull at any sample?"""
    a, b = mission_robot().semi_axes or (1.0, 1.0)
    c, s = np.cos(tr.phi), np.sin(tr.phi)
    for px, py in posts:
        dx, dy = px - tr.X, py - tr.Y
        xi, eta = c * dx + s * dy, -s * dx + c * dy
        if np.any((xi / (a + POST_RADIUS)) ** 2 + (eta / (b + POST_RADIUS)) ** 2 <= 1.0):
            return True
    return False


def judge(lvl: Level, tr: Trajectory, sc: Score) -> tuple[Check, ...]:
    """What a sailed route achieved on a level's course, check by check.

    Buoys: the centroid's path (straight between samples) comes within the buoy's radius, in
    order. Gates: the path crosses the line between the posts in the gate's direction, in
    order, and no post touches the hull (at any sample). Dock: the route ends (at rest) with
    the centroid within the dock's radius and the body angle within its tolerance. Least
    energy: the score's energy is at most the level's target.

    Parameters
    ----------
    lvl : Level
    tr : Trajectory
        The sailed route (:func:`sail`).
    sc : Score
        Its score.

    Returns
    -------
    tuple of Check
    """
    P = np.column_stack([tr.X, tr.Y])
    checks: list[Check] = []
    c = lvl.course
    after = 0
    for i, b in enumerate(c.buoys, start=1):
        d = _seg_point_distance(P[after:], np.array([b.x, b.y]))
        hit = np.flatnonzero(d <= b.radius)
        if hit.size:
            after += int(hit[0])
            t = float(tr.t[min(after + 1, tr.t.size - 1)])
            checks.append(Check(f"buoy {i}", True, f"Buoy {i} reached after {t:.0f} s."))
        else:
            checks.append(
                Check(
                    f"buoy {i}",
                    False,
                    f"Buoy {i} missed: the closest the centroid "
                    f"came was {float(d.min()):.2f} m (it must come within "
                    f"{b.radius:.2f} m).",
                )
            )
            after = P.shape[0] - 1
    for i, g in enumerate(c.gates, start=1):
        cross = _crossings(P, g)
        cross = cross[cross >= after]
        if cross.size:
            after = int(cross[0])
            checks.append(Check(f"gate {i}", True, f"Gate {i} passed after {float(tr.t[after + 1]):.0f} s."))
        else:
            checks.append(
                Check(
                    f"gate {i}",
                    False,
                    f"Gate {i} not passed"
                    + (" after the one before" if i > 1 else "")
                    + ": the path must cross the line between its posts, going "
                    "the way its arrow points.",
                )
            )
            after = P.shape[0] - 1
    if c.gates:
        posts = np.vstack([g.posts for g in c.gates])
        touched = _post_hits(tr, posts)
        checks.append(
            Check("posts", not touched, "A post touched the hull." if touched else "No post touched.")
        )
    if c.dock is not None:
        dk = c.dock
        dist = math.hypot(tr.X[-1] - dk.x, tr.Y[-1] - dk.y)
        off = abs(math.remainder(float(tr.phi[-1]) - dk.heading, _TWO_PI))
        checks.append(
            Check(
                "dock",
                dist <= dk.radius,
                f"The route ends {dist:.2f} m from the dock (within {dk.radius:.2f} m passes).",
            )
        )
        checks.append(
            Check(
                "heading",
                off <= dk.tolerance,
                f"The body ends {math.degrees(off):.0f}° off the dock's heading "
                f"(within {math.degrees(dk.tolerance):.0f}° passes).",
            )
        )
    target = lvl.energy_target
    if target is not None:
        ok = sc.energy <= target
        checks.append(
            Check(
                "energy",
                ok,
                f"Energy {sc.energy:.4g} J/m "
                + ("is" if ok else "is more than")
                + f" the target {target:.4g} J/m.",
            )
        )
    return tuple(checks)


# ---------------------------------------------------------------------------------------
# Sailing
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Voyage:
    """A route sailed on a level: the motion, its score and the judge's checks.

    Attributes
    ----------
    level : Level
    legs : tuple of MissionLeg
        The route (the planner's as legs, for :func:`planner_route`).
    controls : Controls
        The whole motion.
    periods : int
    trajectory : Trajectory
        :func:`~saucer_edu.simulate` of :attr:`controls`, :data:`SAMPLES_PER_PERIOD` a period.
    score : Score
    checks : tuple of Check
    """

    level: Level
    legs: tuple[MissionLeg, ...]
    controls: Controls = field(repr=False)
    periods: int
    trajectory: Trajectory = field(repr=False)
    score: Score
    checks: tuple[Check, ...]

    @property
    def passed(self) -> bool:
        """Every check passed."""
        return all(c.passed for c in self.checks)


def sail_route(lvl: Level, legs: Sequence[MissionLeg], controls: Gait, periods: int) -> Voyage:
    """Integrate ``controls`` for ``periods`` periods, score and judge them on ``lvl``."""
    tr = simulate(mission_robot(), controls, OMEGA, periods=periods, samples=SAMPLES_PER_PERIOD * periods + 1)
    sc = score(controls, periods)
    return Voyage(
        level=lvl,
        legs=tuple(legs),
        controls=controls,  # type: ignore[arg-type]
        periods=periods,
        trajectory=tr,
        score=sc,
        checks=judge(lvl, tr, sc),
    )


def sail(lvl: Level, legs: Sequence[MissionLeg]) -> Voyage:
    """Sail a student's route on a level: :func:`route_controls`, then
    :func:`~saucer_edu.simulate` from rest at the origin, :func:`score` and :func:`judge`."""
    if not isinstance(lvl, Level):
        raise ValueError(f"lvl must be a mission Level, got {lvl!r}")
    controls, periods = route_controls(legs)
    return sail_route(lvl, _legs(legs), controls, periods)


def _planner_waypoints(
    lvl: Level,
) -> tuple[list[tuple[float, float]], float | None, float | None, float, int]:
    """Waypoints, final heading, max stroke, phi_hat and k for the planner on ``lvl``."""
    c = lvl.course
    pts: list[tuple[float, float]] = [(b.x, b.y) for b in c.buoys]
    for g in c.gates:  # a little before and after the gate's middle, along its direction
        n = (math.cos(g.direction), math.sin(g.direction))
        s = 0.4
        pts += [(g.x - s * n[0], g.y - s * n[1]), (g.x + s * n[0], g.y + s * n[1])]
    heading = None
    if c.dock is not None:
        pts.append((c.dock.x, c.dock.y))
        heading = c.dock.heading
    stroke = None
    _, ph, k = GAITS[0]
    if lvl.least_energy:
        b = c.buoys[0]
        D = math.hypot(b.x, b.y)
        ph, k, periods, _ = least_energy_gait(D)
        step = float(np.hypot(*_unit_step(ph, k)))
        stroke = D / (periods * step) * _stroke(k)[1] * (1.0 + 1e-9)
    return pts, heading, stroke, ph, k


def planner_route(lvl: Level) -> Route:
    """The planner's route for a level ("plan it for me"): :func:`~saucer_edu.plan_route`
    through the buoys, just before and after each gate's middle and to the dock (with its
    heading), with the first gait of :data:`GAITS`; on a least-energy level with the gait and
    the stroke that make its leg the cheapest (:func:`least_energy_gait`)."""
    pts, heading, stroke, ph, k = _planner_waypoints(lvl)
    robot = mission_robot()
    return plan_route(
        robot, pts, omega=OMEGA, tolerance=1e-3, psi=PSI, phi_hat=ph, k=k, heading=heading, max_stroke=stroke
    )


def planned_legs(route: Route) -> tuple[MissionLeg, ...]:
    """A planner's route written as mission legs (a turn followed by its straight leg is one
    leg), so that a student can see it, change it and sail it."""
    out: list[MissionLeg] = []
    turn = 0.0
    for leg in route.legs:
        if leg.kind == "turn":
            if turn != 0.0:  # two turns in a row: the first one is a leg of its own
                out.append(MissionLeg(turn=turn, periods=0))
            turn = math.degrees(leg.turn)
        elif leg.kind == "straight":
            g = leg.gait
            assert isinstance(g, SmoothStart)
            out.append(
                MissionLeg(turn=turn, periods=leg.periods, zeta_hat=g.zeta_hat, phi_hat=g.phi_hat, k=g.k)
            )
            turn = 0.0
    if turn != 0.0:
        out.append(MissionLeg(turn=turn, periods=0))
    return tuple(out)


# ---------------------------------------------------------------------------------------
# Links
# ---------------------------------------------------------------------------------------
_NUMBER = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d{1,3})?$")
_LEG_KEYS = {"t": "turn", "n": "periods", "z": "zeta_hat", "f": "phi_hat", "k": "k"}


def _num(where: str, text: str) -> float:
    if not _NUMBER.match(text):
        raise ValueError(f"{where} must be a number, got {text!r}")
    x = float(text)
    if not math.isfinite(x):
        raise ValueError(f"{where} must be finite, got {text!r}")
    return x


def _fmt(x: float) -> str:
    """Shortest text that reads back as ``x`` (``repr``), without a trailing ``.0``."""
    r = repr(float(x))
    return r[:-2] if r.endswith(".0") else r


def to_link(number: int, legs: Sequence[MissionLeg] = (), buoy: tuple[float, float] | None = None) -> str:
    """The ``?mission=`` value for a level, an optional buoy of its own and a route.

    Grammar: ``LEVEL[,xX,yY][/LEG]...``, a leg ``tTURN,nPERIODS,zZETA_HAT,fPHI_HAT,kK``
    (fields equal to :class:`MissionLeg`'s defaults are left out; turn in degrees). Numbers
    are written so that they read back exactly (:func:`parse_link` inverts this).
    """
    lvl = level(number)
    head = str(lvl.number)
    if buoy is not None:
        lvl.with_buoy(*buoy)
        head += f",x{_fmt(buoy[0])},y{_fmt(buoy[1])}"
    parts = [head]
    d = MissionLeg(turn=1.0)
    for leg in _legs(legs) if legs else ():
        f = []
        if leg.turn != 0.0:
            f.append(f"t{_fmt(leg.turn)}")
        if leg.periods:
            f.append(f"n{leg.periods}")
            f.append(f"z{_fmt(leg.zeta_hat)}")
            if leg.phi_hat != d.phi_hat:
                f.append(f"f{_fmt(leg.phi_hat)}")
            if leg.k != d.k:
                f.append(f"k{leg.k}")
        parts.append(",".join(f))
    return "/".join(parts)


@dataclass(frozen=True)
class MissionLink:
    """What a ``?mission=`` value says: the level (with its buoy moved if the link says so)
    and the route (possibly empty)."""

    level: Level
    legs: tuple[MissionLeg, ...]
    buoy: tuple[float, float] | None = None


def parse_link(text: object) -> MissionLink:
    """Read a ``?mission=`` value strictly (:func:`to_link` writes them).

    Raises
    ------
    ValueError
        Naming the parameter and the value: not text, longer than :data:`MAX_LINK`, a level
        that does not exist, an unknown or repeated field, a number that is not a plain
        finite decimal (no NaN), a leg :class:`MissionLeg` refuses (the actuator outside the
        hull, ...), more than :data:`MAX_LEGS` legs or :data:`MAX_ROUTE_PERIODS` periods, a
        buoy inside the hull.
    """
    if not isinstance(text, str):
        raise ValueError(f"mission must be text, got {text!r}")
    if len(text) > MAX_LINK:
        raise ValueError(f"mission is {len(text)} characters long; at most {MAX_LINK} are read")
    parts = text.split("/")
    if len(parts) - 1 > MAX_LEGS:
        raise ValueError(f"mission holds {len(parts) - 1} legs; at most {MAX_LEGS} are allowed")
    head = parts[0].split(",")
    if not re.fullmatch(r"\d{1,3}", head[0]):
        raise ValueError(f"mission level must be a whole number from 1 to {len(LEVELS)}, got {head[0]!r}")
    lvl = level(int(head[0]))
    buoy = None
    if len(head) > 1:
        fields = {}
        for tok in head[1:]:
            if not tok or tok[0] not in "xy" or tok[0] in fields:
                raise ValueError(
                    f"mission level field {tok!r} is unknown or repeated (x and y place the buoy)"
                )
            fields[tok[0]] = _num(f"mission buoy {tok[0]}", tok[1:])
        if set(fields) != {"x", "y"}:
            raise ValueError(f"mission buoy needs both x and y, got {parts[0]!r}")
        buoy = (fields["x"], fields["y"])
        try:
            lvl = lvl.with_buoy(*buoy)
        except ValueError as e:
            raise ValueError(f"mission buoy: {e}") from None
    legs = []
    for i, part in enumerate(parts[1:]):
        where = f"mission leg {i + 1}"
        kw: dict[str, float | int] = {}
        for tok in part.split(","):
            if not tok or tok[0] not in _LEG_KEYS:
                raise ValueError(f"{where}: unknown field {tok!r} (fields are t, n, z, f, k)")
            name = _LEG_KEYS[tok[0]]
            if name in kw:
                raise ValueError(f"{where}: field {tok[0]!r} is repeated in {part!r}")
            x = _num(f"{where} {name}", tok[1:])
            if name in ("periods", "k"):
                if not x.is_integer() or abs(x) > 10**6:
                    raise ValueError(f"{where} {name} must be a whole number, got {tok[1:]!r}")
                x = int(x)
            kw[name] = x
        try:
            legs.append(MissionLeg(**kw))  # type: ignore[arg-type]
        except ValueError as e:
            raise ValueError(f"{where}: {e}") from None
    if legs:
        try:
            _legs(legs)
        except ValueError as e:
            raise ValueError(f"mission route: {e}") from None
    return MissionLink(level=lvl, legs=tuple(legs), buoy=buoy)
