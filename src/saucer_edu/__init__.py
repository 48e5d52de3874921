"""saucer_edu: an interactive teaching app for the theory of flying/swimming saucers.

The physics lives in :mod:`saucer_edu.core` and is re-exported here::

    import saucer_edu as se
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)
    gait = se.Zigzag(psi=0.3, phi_hat=1.84, b={1: 0.5})
    gait.mean_velocity(robot, omega=1.0)
"""

from . import core
from .core import *  # noqa: F403 - the export list is written once, in core.__all__


def _version() -> str:
    """The installed distribution's version: ``pyproject.toml`` is the one place it is written."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("saucer_edu")
    except PackageNotFoundError:  # a source tree that was never installed
        return "0+unknown"


__version__ = _version()

__all__ = list(core.__all__)
