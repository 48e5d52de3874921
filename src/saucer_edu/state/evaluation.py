"""Evaluation: what the app shows for one state, computed once by :mod:`saucer_edu.core`
(:func:`evaluate` returns a :class:`Summary`)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from .. import core
from .app_state import AppState

#: An angle closer than this to the X axis is on it [deg]: the round-off of a vector along the
#: axis (a few 1e-15°) is not printed as a direction.
AXIS_SNAP_DEG = 1e-9


def axis_snapped(deg: float) -> float:
    """A direction [deg] with the round-off of a vector along the X axis removed.

    Parameters
    ----------
    deg : float
        Angle counter-clockwise from the lab X axis, in (-180, 180] [deg].

    Returns
    -------
    float
        0 within :data:`AXIS_SNAP_DEG` of 0, 180 within it of ±180, else ``deg`` [deg].
    """
    if abs(deg) < AXIS_SNAP_DEG:
        return 0.0
    if abs(deg) > 180.0 - AXIS_SNAP_DEG:
        return 180.0
    return deg


@dataclass(frozen=True, eq=False)
class Summary:
    """Everything the dashboard shows for one state, computed by :mod:`saucer_edu.core`."""

    state: AppState
    robot: core.Robot
    gait: core.ExactGait
    trajectory: core.Trajectory  #: exact gait over ``periods`` periods (closed forms + quadrature)
    mean_velocity: np.ndarray  #: closed form [length/time]
    speed: float
    direction_deg: float  #: angle of the mean velocity from the X axis [deg]
    energy_ratio: float  #: <|V~*|^2> / |V*|^2
    simulated_mean_velocity: np.ndarray  #: from integrating the equations of motion
    agreement: float  #: |closed form - simulation| / |closed form|
    inertial_radius: float  #: max |X0| over the period
    note: str = ""
    #: displacement of the centroid over one period (:func:`core.shape_space.displacement_per_period`)
    displacement: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(2))
    #: the whole kinetic-energy budget (:func:`core.energy.energy_budget`); None if it failed
    budget: core.energy.EnergyBudget | None = None
    #: with drag (beyond the paper): the speed over each of :data:`DRAG_PERIODS` periods from
    #: rest, body angle held (:func:`core.drag.mean_velocity_per_period`); None without drag
    drag_speeds: np.ndarray | None = None
    #: with drag: the speed after long times (:func:`core.steady_mean_velocity`); None if none
    drag_steady: float | None = None

    @property
    def drag(self) -> core.LinearDrag | None:
        """The drag of the state (None for the ideal fluid)."""
        return _drag_of(self.state)

    @property
    def displacement_length(self) -> float:
        """:math:`|\\Delta\\mathbf X|` over one period [length]."""
        return float(np.hypot(*self.displacement))

    @property
    def displacement_deg(self) -> float:
        """Direction of the displacement, counter-clockwise from the lab X axis [deg]
        (0 when there is none)."""
        d = self.displacement + 0.0  # no "-0": a displacement along -X is at 180°
        return (
            axis_snapped(float(np.degrees(np.arctan2(d[1], d[0])))) if self.displacement_length > 0 else 0.0
        )

    @property
    def kinetic_energy_ratio(self) -> float:
        """:attr:`core.energy.EnergyBudget.kinetic_energy_ratio`, dimensionless (nan if unknown)."""
        return self.budget.kinetic_energy_ratio if self.budget is not None else math.nan

    def over(self, periods: int, samples: int) -> core.Trajectory:
        """The exact trajectory of this state over ``periods`` periods, ``samples`` samples
        (:func:`core.exact_trajectory`; the exports)."""
        return core.exact_trajectory(
            self.robot, self.gait, self.state.omega, periods=periods, samples=samples
        )

    @property
    def drawn_semi_axes(self) -> tuple[float, float]:
        """Semi-axes of the body as drawn [length]: the robot's own, or, for a robot given by
        its masses alone (no shape), an ellipse 1.6 × 1 times the actuator's reach."""
        if self.robot.semi_axes:
            return (float(self.robot.semi_axes[0]), float(self.robot.semi_axes[1]))
        tau = np.linspace(0, 2 * np.pi, 64)
        r = float(np.max(np.hypot(self.gait.xi(tau), self.gait.eta(tau))))
        return (1.6 * r, 1.0 * r)

    @property
    def rail_angle(self) -> float | None:
        """Slope ψ of the actuator's rail in body axes [rad]; None when the actuator circles
        (tumbling) instead of sliding on a rail."""
        return float(self.gait.psi) if isinstance(self.gait, core.Zigzag) else None

    # ---- fluid layer of the view (issue 21) -------------------------------------------------
    @property
    def flow_layer(self) -> tuple[dict, tuple[np.ndarray, np.ndarray, np.ndarray] | None]:
        """What the view's fluid layer needs, ``(flow_hull, body_velocity)``: the hull whose
        added masses the robot's are (:func:`core.flow.hull_of`) as ``{"semi_axes": [α, β],
        "text": which hull}`` and the body's velocity in body axes along the trajectory
        (:func:`core.flow.body_velocity`, [length/time], [rad/time]); when no ellipse has the
        robot's added masses, ``({"text": why no flow is drawn}, None)``."""
        try:
            hull = core.flow.hull_of(self.robot)
        except ValueError as e:
            why = str(e).removesuffix("; no flow is drawn")
            return {"text": f"No flow is drawn: {why}."}, None
        return (
            {"semi_axes": list(hull.semi_axes), "text": f"The flow is round {hull.source}."},
            core.flow.body_velocity(self.trajectory),
        )

    @property
    def length_unit(self) -> str:
        return "m" if self.state.units == "SI" else ""

    @property
    def velocity_unit(self) -> str:
        return "m/s" if self.state.units == "SI" else ""


def actuator_in_lab(trajectory: core.Trajectory) -> tuple[np.ndarray, np.ndarray]:
    """Lab coordinates ``(x, y)`` of the actuator's centre along ``trajectory`` [length]: the
    centroid plus the body-frame position ``(ξ, η)`` turned by the body angle φ."""
    x, y = core.kinematics.rotate(trajectory.phi, trajectory.xi, trajectory.eta)
    return trajectory.X + x, trajectory.Y + y


DRAG_PERIODS = 60  #: periods from rest the drag readout and chart follow


def _drag_of(state: AppState) -> core.LinearDrag | None:
    if state.drag_xi == 0.0 and state.drag_eta == 0.0:
        return None
    return core.LinearDrag(xi=state.drag_xi, eta=state.drag_eta)


def _with_drag(
    robot: core.Robot, gait: core.ExactGait, omega: float, drag: core.LinearDrag | None
) -> tuple[np.ndarray | None, float | None]:
    if drag is None:
        return None, None
    per = core.mean_velocity_per_period(robot, gait, omega, drag, DRAG_PERIODS)
    try:
        steady: float | None = float(np.hypot(*core.steady_mean_velocity(robot, gait, omega, drag)))
    except ValueError:  # the drag does not damp every direction along this gait
        steady = None
    return np.hypot(per[:, 0], per[:, 1]), steady


def evaluate(state: AppState, periods: int = 1, samples: int = 501) -> Summary:
    """Compute what the dashboard shows for ``state`` (``ValueError`` for bad input).

    The view gets one period (it continues the motion over later periods by the rigid
    motion of the body over one period), sampled on a period-aligned grid so that the
    quadrature is one inverse FFT.
    """
    robot, note = state.build_robot()
    gait = state.build_gait()
    w = state.omega
    traj = core.exact_trajectory(robot, gait, w, periods=periods, samples=samples)
    v = gait.mean_velocity(robot, w)
    sim = core.simulate(robot, gait, w, periods=1, samples=3)
    vs = sim.mean_velocity()
    speed = float(np.hypot(*v))
    scale = max(speed, 1e-300)
    agreement = float(np.hypot(*(vs - v))) / scale if speed > 0 else float(np.hypot(*vs))
    try:
        budget: core.energy.EnergyBudget | None = core.energy.energy_budget(robot, gait, w)
    except ValueError:  # a quadrature that does not converge: the readout says "not known"
        budget = None
    drag_speeds, drag_steady = _with_drag(robot, gait, w, _drag_of(state))
    return Summary(
        state=state,
        robot=robot,
        gait=gait,
        trajectory=traj,
        mean_velocity=v,
        speed=speed,
        direction_deg=axis_snapped(float(np.degrees(np.arctan2(v[1], v[0])))) if speed > 0 else 0.0,
        energy_ratio=gait.energy_ratio(robot),
        simulated_mean_velocity=vs,
        agreement=agreement,
        inertial_radius=float(np.max(np.hypot(traj.X0, traj.Y0))),
        note=note,
        displacement=np.asarray(core.shape_space.displacement_per_period(robot, gait, w), dtype=float),
        budget=budget,
        drag_speeds=drag_speeds,
        drag_steady=drag_steady,
    )
