"""Physics of the flying/swimming saucer: numpy and scipy only.

Pure numerics for V. A. Vladimirov, *A theory of flying/swimming saucers. Exact solutions
for rectilinear locomotion*. Nothing here imports a plotting or widget library.
"""

from . import drag, energy, examples, flow, kinematics, optimal, routes, shape_space
from .controls import Controls
from .drag import LinearDrag, mean_velocity_per_period, period_maps, steady_mean_velocity
from .energy import (
    ENERGY_PARTS,
    EnergyBudget,
    energy_budget,
    kinetic_energy,
    kinetic_energy_parts,
)
from .flow import (
    FlowSeries,
    Hull,
    HullFlow,
    TracerPaths,
    flow_along,
    hull_flow,
    hull_of,
    tracer_paths,
)
from .gaits import (
    ExactGait,
    Gait,
    SmoothStart,
    Tumbling,
    Zigzag,
    inverse_sigma,
    zigzag_mean_velocity,
)
from .optimal import (
    bessel_sums,
    best_phi_hat,
    least_energy_ratio,
    most_efficient_coefficients,
)
from .robot import Robot
from .routes import Route, plan_route
from .shape_space import (
    ShapeField,
    ShapeLoop,
    area_law_displacement,
    displacement_area_integral,
    displacement_line_integral,
    displacement_per_period,
    enclosed_area,
    loop_moment,
    shape_loop,
    shape_space_field,
    winding_number,
)
from .simulate import simulate
from .trajectory import Trajectory, exact_trajectory, periodic_integral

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
    "periodic_integral",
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
