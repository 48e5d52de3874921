"""saucer_edu: an interactive teaching app for the theory of flying/swimming saucers.

The physics lives in :mod:`saucer_edu.core` and is re-exported here::

    import saucer_edu as se
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)
    gait = se.Zigzag(psi=0.3, phi_hat=1.84, b={1: 0.5})
    gait.mean_velocity(robot, omega=1.0)
"""

from .core import (
    ENERGY_PARTS,
    Controls,
    EnergyBudget,
    ExactGait,
    FlowSeries,
    Gait,
    Hull,
    HullFlow,
    LinearDrag,
    Robot,
    Route,
    ShapeField,
    ShapeLoop,
    SmoothStart,
    TracerPaths,
    Trajectory,
    Tumbling,
    Zigzag,
    area_law_displacement,
    bessel_sums,
    best_phi_hat,
    displacement_area_integral,
    displacement_line_integral,
    displacement_per_period,
    drag,
    enclosed_area,
    energy,
    energy_budget,
    exact_trajectory,
    examples,
    flow,
    flow_along,
    hull_flow,
    hull_of,
    inverse_sigma,
    kinematics,
    kinetic_energy,
    kinetic_energy_parts,
    least_energy_ratio,
    loop_moment,
    mean_velocity_per_period,
    most_efficient_coefficients,
    optimal,
    period_maps,
    plan_route,
    routes,
    shape_loop,
    shape_space,
    shape_space_field,
    simulate,
    steady_mean_velocity,
    tracer_paths,
    winding_number,
    zigzag_mean_velocity,
)


def _version() -> str:
    """The installed distribution's version: ``pyproject.toml`` is the one place it is written."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("saucer_edu")
    except PackageNotFoundError:  # a source tree that was never installed
        return "0+unknown"


__version__ = _version()

__all__ = [
    "Controls",
    "ENERGY_PARTS",
    "EnergyBudget",
    "ExactGait",
    "FlowSeries",
    "Gait",
    "LinearDrag",
    "Hull",
    "HullFlow",
    "Robot",
    "Route",
    "ShapeField",
    "ShapeLoop",
    "SmoothStart",
    "TracerPaths",
    "Trajectory",
    "Tumbling",
    "Zigzag",
    "area_law_displacement",
    "bessel_sums",
    "best_phi_hat",
    "displacement_area_integral",
    "displacement_line_integral",
    "displacement_per_period",
    "drag",
    "enclosed_area",
    "energy",
    "energy_budget",
    "exact_trajectory",
    "examples",
    "flow",
    "flow_along",
    "hull_flow",
    "hull_of",
    "inverse_sigma",
    "kinematics",
    "kinetic_energy",
    "kinetic_energy_parts",
    "least_energy_ratio",
    "loop_moment",
    "mean_velocity_per_period",
    "most_efficient_coefficients",
    "optimal",
    "period_maps",
    "plan_route",
    "routes",
    "shape_loop",
    "shape_space",
    "shape_space_field",
    "simulate",
    "steady_mean_velocity",
    "tracer_paths",
    "winding_number",
    "zigzag_mean_velocity",
]
