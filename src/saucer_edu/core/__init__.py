"""Physics of the flying/swimming saucer: numpy and scipy only.

Pure numerics for V. A. Vladimirov, *A theory of flying/swimming saucers. Exact solutions
for rectilinear locomotion*. Nothing here imports a plotting or widget library.
"""

from . import examples, kinematics
from .controls import Controls
from .gaits import (
    ExactGait,
    Gait,
    SmoothStart,
    Tumbling,
    Zigzag,
    inverse_sigma,
    zigzag_mean_velocity,
)
from .robot import Robot
from .simulate import simulate
from .trajectory import Trajectory, exact_trajectory, periodic_integral

__all__ = [
    "Controls",
    "ExactGait",
    "Gait",
    "Robot",
    "SmoothStart",
    "Trajectory",
    "Tumbling",
    "Zigzag",
    "exact_trajectory",
    "examples",
    "inverse_sigma",
    "kinematics",
    "periodic_integral",
    "simulate",
    "zigzag_mean_velocity",
]
