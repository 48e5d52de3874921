"""Plain-language checks of user input, run before any numerics.

Every public constructor and function of :mod:`saucer_edu.core` passes its arguments
through these helpers, so bad input raises :class:`ValueError` naming the parameter and
the offending value instead of producing NaNs further down.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping

import numpy as np

ROBOT = "a saucer_edu.Robot"  #: what a ``robot`` argument must be (for :func:`instance`)
GAIT = "a saucer_edu gait (Zigzag, Tumbling, ...)"  #: what a ``gait`` argument must be


def instance(name: str, value: object, cls: type, what: str) -> None:
    """Check that ``value`` is a ``cls`` (``what`` says it in words, e.g. :data:`ROBOT`);
    ``ValueError`` naming the parameter and the value otherwise. (The classes are passed in:
    this module comes before every other core module.)"""
    if not isinstance(value, cls):
        raise ValueError(f"{name} must be {what}, got {value!r}")


def finite(name: str, value: object) -> float:
    """Return ``value`` as a finite float or raise ``ValueError`` naming ``name``."""
    if isinstance(value, bool | np.bool_):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    if not isinstance(value, numbers.Real | np.floating | np.integer):
        try:
            value = float(value)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            raise ValueError(f"{name} must be a real number, got {value!r}") from None
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return x


def positive(name: str, value: object) -> float:
    """Return ``value`` as a finite float > 0 or raise ``ValueError``."""
    x = finite(name, value)
    if x <= 0.0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    return x


def nonnegative(name: str, value: object) -> float:
    """Return ``value`` as a finite float >= 0 or raise ``ValueError``."""
    x = finite(name, value)
    if x < 0.0:
        raise ValueError(f"{name} must be non-negative, got {value!r}")
    return x


def open_unit(name: str, value: object) -> float:
    """Return ``value`` as a float strictly inside (0, 1) or raise ``ValueError``."""
    x = finite(name, value)
    if not 0.0 < x < 1.0:
        raise ValueError(f"{name} must lie strictly between 0 and 1, got {value!r}")
    return x


def positive_int(name: str, value: object) -> int:
    """Return ``value`` as an int >= 1 or raise ``ValueError``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral | np.integer):
        if isinstance(value, float | np.floating) and float(value).is_integer():
            value = int(value)
        else:
            raise ValueError(f"{name} must be a positive integer, got {value!r}")
    n = int(value)
    if n < 1:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")
    return n


#: Highest Fourier index accepted for zeta_tau; far beyond any physical gait and a guard
#: against accidental huge allocations from untrusted input.
MAX_FOURIER_INDEX = 64


def fourier(name: str, coeffs: Mapping[int, float] | None) -> dict[int, float]:
    """Validate a mapping ``{n: coefficient}`` of Fourier coefficients.

    Keys must be integers ``1 <= n <= MAX_FOURIER_INDEX`` and values finite reals.
    Zero coefficients are dropped.
    """
    if coeffs is None:
        return {}
    if not isinstance(coeffs, Mapping):
        raise ValueError(
            f"{name} must be a mapping {{n: coefficient}} with positive integer n, got {coeffs!r}"
        )
    out: dict[int, float] = {}
    for key, val in coeffs.items():
        if isinstance(key, bool) or not isinstance(key, numbers.Integral | np.integer):
            raise ValueError(f"{name}: Fourier index must be a positive integer, got {key!r}")
        n = int(key)
        if n < 1:
            raise ValueError(f"{name}: Fourier index must be a positive integer, got {key!r}")
        if n > MAX_FOURIER_INDEX:
            raise ValueError(f"{name}: Fourier index must be at most {MAX_FOURIER_INDEX}, got {key!r}")
        c = finite(f"{name}[{n}]", val)
        if c != 0.0:
            out[n] = c
    return out
