r"""Student-supplied controls: any :math:`\xi(\tau), \eta(\tau), \sigma(\tau)`.

No closed form exists for arbitrary controls, so :class:`Controls` finds its mean velocity
and energy ratio with :func:`saucer_edu.core.simulate.simulate`; this module therefore comes
after ``simulate`` in the order of the core modules (see ``tests/test_layers.py``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _validate as v
from .gaits import Gait, _tau
from .robot import Robot
from .simulate import simulate

Array = NDArray[np.float64]

__all__ = ["Controls", "derivative"]


_FD_H = 1e-2
_FD_C = np.array([4 / 5, -1 / 5, 4 / 105, -1 / 280])


def derivative(f: Callable[[Array], ArrayLike], tau: ArrayLike) -> Array:
    r"""Derivative of a smooth function of :math:`\tau` by 8th-order central differences.

    Step :math:`h = 10^{-2}`: truncation error :math:`h^8 f^{(9)}/630`, rounding about
    :math:`5\cdot10^{-14}\max|f|`. Accurate to ~1e-12 for harmonics up to about 10.
    """
    t = _tau(tau)
    out = np.zeros_like(t)
    for i, c in enumerate(_FD_C, start=1):
        out = out + c * (_call(f, t + i * _FD_H) - _call(f, t - i * _FD_H))
    return out / _FD_H


def _call(f: Callable[[Array], ArrayLike], t: Array, name: str = "control") -> Array:
    try:
        r = f(t)
        out = np.broadcast_to(np.asarray(r, dtype=float), t.shape)
    except (TypeError, ValueError):
        out = np.array([float(f(float(x))) for x in np.ravel(t)]).reshape(t.shape)  # type: ignore[arg-type]
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{name}(tau) returned non-finite values")
    return np.array(out, dtype=float)


@dataclass(frozen=True)
class Controls(Gait):
    r"""Any control functions of :math:`\tau`, e.g. typed by a student.

    Parameters
    ----------
    xi, eta : callable
        :math:`\xi(\tau), \eta(\tau)` [m]. Vectorised numpy functions are fastest; scalar
        functions work too.
    sigma : callable
        :math:`\sigma(\tau)` [rad/s], the actuator spin relative to the body.
    xi_tau, eta_tau : callable, optional
        :math:`d\xi/d\tau, d\eta/d\tau` [m]; found by 8th-order differences when omitted.
    phi0 : float
        Body angle at :math:`\tau = 0` [rad].

    Notes
    -----
    No closed form exists for arbitrary controls: the body angle and the mean velocity come
    from :func:`saucer_edu.simulate`.

    The fields holding the functions are ``xi_fn``, ``eta_fn``, ``sigma_fn``, ``xi_tau_fn``,
    ``eta_tau_fn`` (``xi`` ... are the gait's methods); ``phi0`` is a field, so
    ``dataclasses.replace(controls, phi0=1.0)`` works.
    """

    xi_fn: Callable[[Array], ArrayLike] = field(repr=False)
    eta_fn: Callable[[Array], ArrayLike] = field(repr=False)
    sigma_fn: Callable[[Array], ArrayLike] = field(repr=False)
    xi_tau_fn: Callable[[Array], ArrayLike] | None = field(default=None, repr=False)
    eta_tau_fn: Callable[[Array], ArrayLike] | None = field(default=None, repr=False)
    phi0: float = 0.0  # a field where Gait has an abstract property

    def __init__(
        self,
        xi: Callable[[Array], ArrayLike] | None = None,
        eta: Callable[[Array], ArrayLike] | None = None,
        sigma: Callable[[Array], ArrayLike] | None = None,
        xi_tau: Callable[[Array], ArrayLike] | None = None,
        eta_tau: Callable[[Array], ArrayLike] | None = None,
        phi0: float = 0.0,
        *,
        xi_fn: Callable[[Array], ArrayLike] | None = None,
        eta_fn: Callable[[Array], ArrayLike] | None = None,
        sigma_fn: Callable[[Array], ArrayLike] | None = None,
        xi_tau_fn: Callable[[Array], ArrayLike] | None = None,
        eta_tau_fn: Callable[[Array], ArrayLike] | None = None,
    ) -> None:
        # ``xi_fn`` ... are the stored fields (``xi`` ... are the gait's methods), accepted
        # as keywords so that ``dataclasses.replace(controls, phi0=1.0)`` or
        # ``dataclasses.replace(controls, xi=f)`` work; a short name given too wins.
        xi = xi if xi is not None else xi_fn
        eta = eta if eta is not None else eta_fn
        sigma = sigma if sigma is not None else sigma_fn
        xi_tau = xi_tau if xi_tau is not None else xi_tau_fn
        eta_tau = eta_tau if eta_tau is not None else eta_tau_fn
        for name, f in (("xi", xi), ("eta", eta), ("sigma", sigma)):
            if not callable(f):
                raise ValueError(f"{name} must be a function of tau, got {f!r}")
        for name, f in (("xi_tau", xi_tau), ("eta_tau", eta_tau)):
            if f is not None and not callable(f):
                raise ValueError(f"{name} must be a function of tau or None, got {f!r}")
        object.__setattr__(self, "xi_fn", xi)
        object.__setattr__(self, "eta_fn", eta)
        object.__setattr__(self, "sigma_fn", sigma)
        object.__setattr__(self, "xi_tau_fn", xi_tau)
        object.__setattr__(self, "eta_tau_fn", eta_tau)
        object.__setattr__(self, "phi0", v.finite("phi0", phi0))
        # Fail early, in plain words, if a function cannot be evaluated.
        probe = np.linspace(0.0, 2 * np.pi, 7)
        self.xi(probe), self.eta(probe), _call(sigma, probe, "sigma")  # type: ignore[arg-type]

    def xi(self, tau: ArrayLike) -> Array:
        return _call(self.xi_fn, _tau(tau), "xi")

    def eta(self, tau: ArrayLike) -> Array:
        return _call(self.eta_fn, _tau(tau), "eta")

    def xi_tau(self, tau: ArrayLike) -> Array:
        if self.xi_tau_fn is not None:
            return _call(self.xi_tau_fn, _tau(tau), "xi_tau")
        return derivative(self.xi_fn, tau)

    def eta_tau(self, tau: ArrayLike) -> Array:
        if self.eta_tau_fn is not None:
            return _call(self.eta_tau_fn, _tau(tau), "eta_tau")
        return derivative(self.eta_fn, tau)

    def sigma(self, robot: Robot | None, tau: ArrayLike, omega: float = 1.0) -> Array:
        """The prescribed spin :math:`\\sigma(\\tau)` [rad/s] (``robot``/``omega`` unused)."""
        return _call(self.sigma_fn, _tau(tau), "sigma")

    def mean_velocity(self, robot: Robot, omega: float = 1.0, periods: int = 1) -> Array:
        """Mean velocity over ``periods`` periods, by integrating the equations of motion [m/s]."""
        return simulate(robot, self, omega=omega, periods=periods).mean_velocity()

    def energy_ratio(self, robot: Robot, omega: float = 1.0, periods: int = 1) -> float:
        """Energy ratio of the active motion over ``periods`` periods, from simulation."""
        return simulate(robot, self, omega=omega, periods=periods).energy_ratio()
