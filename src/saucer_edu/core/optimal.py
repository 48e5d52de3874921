r"""The most efficient zigzag: least energy ratio for a given body-angle amplitude.

For :math:`\varphi = \hat\varphi\sin\tau` and
:math:`\zeta_\tau = \sum_{n\le N} a_n\cos n\tau + b_n\sin n\tau` (eqs. ``solution-form``,
``V-final``, ``energy``, corrected E4)

.. math::
    \frac{\langle|\widetilde{\mathbf V}_*|^2\rangle}{|\overline{\mathbf V}_*|^2}
    = \frac{\tfrac12\sum_n(a_n^2+b_n^2)}{W_1^2+W_2^2} - 1,\qquad
    W_1 = \sum_n a_{2n}J_{2n}(\hat\varphi),\quad W_2 = \sum_n b_{2n-1}J_{2n-1}(\hat\varphi).

It does not change when all coefficients are scaled, so fix the effort
:math:`\sum_n(a_n^2+b_n^2) = 1` (that of the simplest gait with :math:`b_1 = 1`) and
maximise :math:`W_1^2 + W_2^2`. With :math:`\boldsymbol\alpha = (J_2, J_4, \dots)`,
:math:`\boldsymbol\beta = (J_1, J_3, \dots)` (orders up to :math:`N`) and
:math:`\mathbf a_e = (a_2, a_4, \dots)`, :math:`\mathbf b_o = (b_1, b_3, \dots)`, the
Cauchy--Schwarz inequality gives

.. math::
    W_1^2 + W_2^2 \le |\boldsymbol\alpha|^2|\mathbf a_e|^2 + |\boldsymbol\beta|^2|\mathbf b_o|^2
    \le \max(|\boldsymbol\alpha|^2, |\boldsymbol\beta|^2)

with equality for :math:`\mathbf b_o = \boldsymbol\beta/|\boldsymbol\beta|` (all other
coefficients zero) when :math:`|\boldsymbol\beta| \ge |\boldsymbol\alpha|`, else
:math:`\mathbf a_e = \boldsymbol\alpha/|\boldsymbol\alpha|`. The least energy ratio is

.. math::
    \frac{1}{2\max(S_o, S_e)} - 1,\qquad S_o = \sum_{n\ \mathrm{odd}\le N} J_n^2(\hat\varphi),\quad
    S_e = \sum_{n\ \mathrm{even},\,2\le n\le N} J_n^2(\hat\varphi).

For :math:`N\to\infty`, from eq. ``Bessel`` and Parseval,
:math:`S_o = (1 - J_0(2\hat\varphi))/4` and
:math:`S_e = (1 + J_0(2\hat\varphi))/4 - J_0^2(\hat\varphi)/2`; :math:`S_o` is largest at
:math:`2\hat\varphi = j_{1,1}` (the first zero of :math:`J_1`, where :math:`J_0` is least),
:math:`\hat\varphi^* = j_{1,1}/2 \approx 1.916`. The odd family swims along
:math:`(\sin\psi, \cos\psi)`, the even one along :math:`(\cos\psi, -\sin\psi)`
(eq. ``V-final``).

The derivation and tables are in ``docs/geometry.md``.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import special

from . import _validate as v

#: Upper end of the search for the best amplitude [rad]: beyond it neither sum exceeds
#: (1 + |J_0(2x)|)/4 < 0.27, below J_1(1.84)^2 = 0.3386 <= S_o (checked by a test).
_SEARCH_MAX = 60.0


def _terms(terms: int | None) -> int | None:
    if terms is None:
        return None
    n = v.positive_int("terms", terms)
    if n > v.MAX_FOURIER_INDEX:
        raise ValueError(f"terms must be at most {v.MAX_FOURIER_INDEX}, got {terms!r}")
    return n


def bessel_sums(phi_hat: float | np.ndarray, terms: int | None = 6) -> tuple[np.ndarray, np.ndarray]:
    r"""The Bessel sums :math:`S_o` (odd orders up to :math:`N`) and :math:`S_e` (even, 2 to N).

    :math:`S_o = J_1^2 + J_3^2 + \dots`, :math:`S_e = J_2^2 + J_4^2 + \dots` at
    :math:`\hat\varphi`.

    Parameters
    ----------
    phi_hat : float or ndarray
        Body-angle amplitude :math:`\hat\varphi` [rad].
    terms : int or None
        Highest harmonic :math:`N` of :math:`\zeta_\tau`; ``None`` for all harmonics (the
        closed forms of the module docstring).

    Returns
    -------
    (S_o, S_e) : tuple of ndarray
        Dimensionless, shape of ``phi_hat``.
    """
    N = _terms(terms)
    x = np.asarray(phi_hat, dtype=float)
    if N is None:
        j0 = special.j0(x)
        return (1.0 - special.j0(2.0 * x)) / 4.0, (1.0 + special.j0(2.0 * x)) / 4.0 - j0 * j0 / 2.0
    n = np.arange(1, N + 1).reshape((-1,) + (1,) * x.ndim)
    J2 = special.jv(n, x[None, ...]) ** 2
    return np.sum(J2[0::2], axis=0), np.sum(J2[1::2], axis=0)


def most_efficient_coefficients(phi_hat: float, terms: int = 6) -> tuple[dict[int, float], dict[int, float]]:
    r"""Fourier coefficients of the most efficient zigzag for :math:`\varphi = \hat\varphi\sin\tau`.

    Parameters
    ----------
    phi_hat : float
        Body-angle amplitude :math:`\hat\varphi` [rad], non-zero.
    terms : int
        Highest harmonic :math:`N` allowed in :math:`\zeta_\tau`, 1 to 64.

    Returns
    -------
    (a, b) : tuple of dict
        :math:`\{n: a_n\}, \{n: b_n\}` [in units of the effort: :math:`\sum a_n^2+b_n^2 = 1`].
        Either :math:`b_{2n-1} = J_{2n-1}(\hat\varphi)/\sqrt{S_o}` (``a`` empty) or, when
        :math:`S_e > S_o`, :math:`a_{2n} = J_{2n}(\hat\varphi)/\sqrt{S_e}` (``b`` empty).
        The mean velocity then points along :math:`+W`: :math:`W_2 = \sqrt{S_o}` or
        :math:`W_1 = \sqrt{S_e}`.
    """
    ph = v.finite("phi_hat", phi_hat)
    N = _terms(terms)
    if N is None:
        raise ValueError(f"terms must be a positive integer, got {terms!r}")
    if ph == 0.0:
        raise ValueError(
            "phi_hat must be non-zero: with a body that does not turn (phi = 0) no zigzag swims,"
            f" got {phi_hat!r}"
        )
    So, Se = (float(s) for s in bessel_sums(ph, N))
    odd = So >= Se
    orders = range(1, N + 1, 2) if odd else range(2, N + 1, 2)
    norm = math.sqrt(So if odd else Se)
    if norm < 1e-15:  # terms=1 at a zero of J_1: the best speed is round-off
        raise ValueError(
            f"no zigzag with harmonics up to terms={N} swims at phi_hat={phi_hat!r} (a zero of "
            "every Bessel function used); change phi_hat or allow more terms"
        )
    coeffs = {n: float(special.jv(n, ph)) / norm for n in orders}
    coeffs = {n: c for n, c in coeffs.items() if c != 0.0}
    return ({}, coeffs) if odd else (coeffs, {})


def least_energy_ratio(phi_hat: float | np.ndarray, terms: int | None = 6) -> np.ndarray:
    r"""Least energy ratio :math:`1/(2\max(S_o, S_e)) - 1` at amplitude :math:`\hat\varphi`.

    Parameters
    ----------
    phi_hat : float or ndarray
        Body-angle amplitude [rad].
    terms : int or None
        Highest harmonic :math:`N`; ``None`` for all harmonics.

    Returns
    -------
    ndarray
        Dimensionless, ``inf`` where no gait swims (:math:`\hat\varphi = 0`).
    """
    So, Se = bessel_sums(phi_hat, terms)
    S = np.maximum(So, Se)
    with np.errstate(divide="ignore"):
        return np.where(S > 0.0, 0.5 / np.where(S > 0.0, S, 1.0) - 1.0, np.inf)


def _dS(x: float, N: int, parity: int) -> float:
    """d/dx of the sum of J_n(x)^2 over n = parity, parity + 2, ... <= N."""
    n = np.arange(parity, N + 1, 2)
    return float(np.sum(special.jv(n, x) * (special.jv(n - 1, x) - special.jv(n + 1, x))))


def best_phi_hat(terms: int | None = 6) -> tuple[float, float]:
    r"""The amplitude :math:`\hat\varphi > 0` with the least energy ratio, and that ratio.

    Parameters
    ----------
    terms : int or None
        Highest harmonic :math:`N`; ``None`` for all harmonics, where the answer is
        :math:`\hat\varphi^* = j_{1,1}/2` and :math:`1/(2S_o) - 1` with
        :math:`S_o = (1 - J_0(j_{1,1}))/4`.

    Returns
    -------
    (phi_hat, ratio) : tuple of float
        [rad], dimensionless.

    Notes
    -----
    For finite :math:`N` the maximum of :math:`\max(S_o, S_e)` is bracketed on a fine
    grid over :math:`(0, 60]` and located by Brent's method on the derivative
    :math:`\sum 2J_nJ_n' = \sum J_n(J_{n-1} - J_{n+1})`.
    """
    from scipy.optimize import brentq

    N = _terms(terms)
    if N is None:
        x = float(special.jn_zeros(1, 1)[0]) / 2.0
        return x, float(least_energy_ratio(x, None))
    grid = np.linspace(1e-3, _SEARCH_MAX, 12001)
    So, Se = bessel_sums(grid, N)
    best = None
    for parity, S in ((1, So), (2, Se)):
        if parity > N:
            continue
        i = int(np.argmax(S))
        lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
        x = brentq(_dS, lo, hi, args=(N, parity), xtol=1e-15, rtol=1e-15)
        val = float(np.sum(special.jv(np.arange(parity, N + 1, 2), x) ** 2))
        if best is None or val > best[1]:
            best = (x, val)
    assert best is not None
    return float(best[0]), 0.5 / best[1] - 1.0
