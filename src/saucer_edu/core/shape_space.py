r"""Shape space and the area rule: why a robot with zero momentum travels.

For a rail gait (:class:`~saucer_edu.Zigzag`, :class:`~saucer_edu.SmoothStart`) the shape
of the robot is the pair :math:`(\varphi, \zeta)`: the body angle and the actuator's place
on the rail. One period of the gait is a closed loop in that plane. With
:math:`\xi = \zeta\cos\psi`, :math:`\eta = \zeta\sin\psi` eq. ``XYdot2`` gives

.. math::
    \mathbf V_* = \Lambda\dot\zeta\,\mathbf F(\varphi),\qquad
    \mathbf F(\varphi) = \begin{bmatrix}\cos(\psi-\varphi)\\ -\sin(\psi-\varphi)\end{bmatrix}

(the paper's eq. ``UV`` prints ``+sin``, see ``docs/errata.md`` E3). The inertial
displacement :math:`\mathbf X_0` is periodic, so the displacement over one period is a line
integral around the loop, independent of :math:`\omega` and of how fast the loop is run:

.. math::
    \Delta\mathbf X = \Lambda\oint\mathbf F(\varphi)\,d\zeta
    = \Lambda\iint w(\varphi,\zeta)\,\mathbf e(\varphi)\,d\varphi\,d\zeta,\qquad
    \mathbf e(\varphi) = \frac{d\mathbf F}{d\varphi}
    = \begin{bmatrix}\sin(\psi-\varphi)\\ \cos(\psi-\varphi)\end{bmatrix}

by Green's theorem in the plane with :math:`\varphi` horizontal and :math:`\zeta` vertical;
:math:`w` is the loop's winding number (+1 inside a counter-clockwise loop). The region's
unit field turns with the body, :math:`\mathbf e(\varphi) = \mathbb A(\varphi)\,\mathbf e(0)`
(counter-clockwise by :math:`\varphi` in the lab), and
:math:`\mathbf e(0) = (\sin\psi, \cos\psi)`.

Consequences:

* a loop that encloses no area (a back-and-forth stroke) cannot swim;
* a shear :math:`\zeta \to \zeta + g(\varphi)` keeps every integral
  :math:`\iint f(\varphi)\,dA`; for :math:`\varphi = \hat\varphi\sin\tau` the terms
  :math:`a_{2n-1}, b_{2n}` of :math:`\zeta_\tau` are such shears, which is why they leave
  the mean velocity unchanged;
* at small amplitude :math:`\varepsilon` (:math:`\varphi, \zeta = O(\varepsilon)`),
  :math:`\Delta\mathbf X = \Lambda A\,(\sin\psi, \cos\psi) + O(\varepsilon^3)` with the
  signed area :math:`A = \oint\varphi\,d\zeta`: the :math:`\varepsilon^2` law of Examples 4
  and 5. Exactly, :math:`\Delta\mathbf X\cdot\mathbf e(0) = \Lambda\oint\sin\varphi\,d\zeta
  = \Lambda A - \frac{\Lambda}{6}\oint\varphi^3 d\zeta + O(\varepsilon^6)` and
  :math:`\Delta\mathbf X\cdot\mathbf e(0)^\perp = -\frac{\Lambda}{2}\oint\varphi^2 d\zeta
  + O(\varepsilon^5)`, :math:`\mathbf e(0)^\perp = (\cos\psi, -\sin\psi)`; the second is
  zero when :math:`\zeta_\tau` has no even cosine terms, and then the whole remainder is
  :math:`O(\varepsilon^4)`.

Tumbling has no such loop: the body angle :math:`\varphi = -\tau` winds by :math:`-2\pi`
every period and the actuator circles instead of sliding on a rail, so every function here
raises :class:`ValueError` for it (its displacement per period is
:math:`2\pi\overline{\mathbf V}_*/\omega`, eq. ``V-tumbl``).

Units: :math:`\zeta` [m], :math:`\varphi` [rad], areas [m rad], displacements [m].
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _validate as v
from .gaits import Gait, Tumbling, Zigzag
from .robot import Robot
from .simulate import simulate

Array = NDArray[np.float64]

_N0 = 64
_N_MAX = 1 << 15

#: Largest body-angle amplitude [rad] the quadratures here are built for (16 turns each way);
#: larger ones raise ValueError rather than return an unconverged number.
MAX_PHI_HAT = 100.0


class ShapeLoop(NamedTuple):
    r"""One period of a rail gait sampled in shape space.

    Attributes
    ----------
    tau : ndarray
        Phase :math:`\tau = \omega t` from 0 to :math:`2\pi`, both ends included [rad].
    phi : ndarray
        Body angle :math:`\varphi(\tau)` [rad].
    zeta : ndarray
        Actuator position on the rail :math:`\zeta(\tau)` [m].
    """

    tau: Array
    phi: Array
    zeta: Array


class ShapeField(NamedTuple):
    r"""The region enclosed by a gait's loop and the field integrated over it.

    Attributes
    ----------
    phi : ndarray
        Grid of body angles, shape (n_phi,) [rad].
    zeta : ndarray
        Grid of rail positions, shape (n_zeta,) [m].
    winding : ndarray of int
        Winding number of the loop about each grid point, shape (n_zeta, n_phi): 0 outside,
        +1 inside a counter-clockwise part (:math:`\varphi` right, :math:`\zeta` up), -1
        inside a clockwise part.
    field : ndarray
        :math:`\Lambda\,\mathbf e(\varphi) = \Lambda(\sin(\psi-\varphi), \cos(\psi-\varphi))`
        in lab axes :math:`X, Y` at each grid angle, shape (2, n_phi), dimensionless. The
        displacement per period is the integral of ``winding * field`` over the plane.
    cell_area : float
        Area of one grid cell [m rad].
    """

    phi: Array
    zeta: Array
    winding: NDArray[np.int64]
    field: Array
    cell_area: float


def _rail_gait(gait: Gait) -> Zigzag:
    if isinstance(gait, Tumbling):
        raise ValueError(
            "gait must be a rail gait (Zigzag or SmoothStart); Tumbling has no closed loop in "
            "shape space: its body angle phi = -tau winds by -2 pi every period and the "
            f"actuator circles instead of sliding on a rail, got {gait!r}"
        )
    if not isinstance(gait, Zigzag):
        raise ValueError(
            f"gait must be a rail gait (Zigzag or SmoothStart) with a closed-form body angle, got {gait!r}"
        )
    if abs(gait.phi_hat) > MAX_PHI_HAT:
        raise ValueError(
            f"phi_hat must be at most {MAX_PHI_HAT:g} rad in size for the shape-space "
            f"quadratures, got {gait.phi_hat!r}"
        )
    return gait


def _periodic_mean(f: Callable[[Array], ArrayLike], scale: float) -> Array:
    """Mean over one period of a smooth :math:`2\\pi`-periodic ``f(tau)`` (shape (k, N)),
    by the trapezoidal rule on a grid doubled until two grids agree to round-off."""
    n = _N0
    grid = 2.0 * np.pi * np.arange(n) / n
    prev = np.mean(np.atleast_2d(f(grid)), axis=-1)
    while True:
        n *= 2
        grid = 2.0 * np.pi * np.arange(n) / n
        cur = np.mean(np.atleast_2d(f(grid)), axis=-1)
        if np.max(np.abs(cur - prev)) <= 1e-15 * max(scale, 1e-300):
            return cur
        if n >= _N_MAX:  # pragma: no cover - MAX_PHI_HAT and MAX_FOURIER_INDEX prevent it
            raise RuntimeError(f"periodic quadrature did not converge on {n} points")
        prev = cur


def _amplitude(g: Zigzag) -> float:
    """A size of :math:`\\zeta_\\tau` [m] for tolerances."""
    return float(sum(abs(c) for c in g.a.values()) + sum(abs(c) for c in g.b.values()))


def shape_loop(gait: Gait, samples: int = 257) -> ShapeLoop:
    r"""The closed loop :math:`(\varphi(\tau), \zeta(\tau))` of one period of a rail gait.

    Parameters
    ----------
    gait : Zigzag or SmoothStart
        A rail gait (Tumbling raises ``ValueError``: it has no loop).
    samples : int
        Number of samples, uniform in :math:`\tau\in[0, 2\pi]`, both ends included (the
        last point repeats the first), 3 to 100000.

    Returns
    -------
    ShapeLoop
        ``(tau, phi, zeta)`` arrays of shape (samples,) [rad], [rad], [m].
    """
    g = _rail_gait(gait)
    n = v.positive_int("samples", samples)
    if not 3 <= n <= 100_000:
        raise ValueError(f"samples must be between 3 and 100000, got {samples!r}")
    tau = np.linspace(0.0, 2.0 * np.pi, n)
    phi, zeta = g.phi(tau), g.zeta(tau)
    phi[-1], zeta[-1] = phi[0], zeta[0]
    return ShapeLoop(tau=tau, phi=phi, zeta=zeta)


def _unit_field(psi: float, phi: ArrayLike) -> Array:
    r""":math:`\mathbf e(\varphi) = (\sin(\psi-\varphi), \cos(\psi-\varphi))`."""
    d = psi - np.asarray(phi, dtype=float)
    return np.stack([np.sin(d), np.cos(d)])


def displacement_line_integral(robot: Robot, gait: Gait) -> Array:
    r"""Displacement over one period as the line integral around the loop [m].

    .. math::
        \Delta\mathbf X = \Lambda\oint\begin{bmatrix}\cos(\psi-\varphi)\\
        -\sin(\psi-\varphi)\end{bmatrix}d\zeta
        = \Lambda\int_0^{2\pi}\mathbf F(\varphi(\tau))\,\zeta_\tau(\tau)\,d\tau

    evaluated by the trapezoidal rule (spectrally accurate for the periodic integrand) on a
    grid refined until it has converged to round-off. Equals
    ``gait.mean_velocity(robot, omega) * 2 * pi / omega`` for every :math:`\omega`.

    Parameters
    ----------
    robot : Robot
        Supplies :math:`\Lambda`.
    gait : Zigzag or SmoothStart

    Returns
    -------
    ndarray
        :math:`(\Delta X, \Delta Y)` in lab axes, shape (2,) [m].
    """
    g = _rail_gait(gait)
    psi = g.psi

    def integrand(t: Array) -> Array:
        d = psi - g.phi(t)
        zt = g.zeta_tau(t)
        return np.stack([np.cos(d) * zt, -np.sin(d) * zt])

    return 2.0 * np.pi * robot.Lambda * _periodic_mean(integrand, _amplitude(g))


def _gauss(n: int) -> tuple[Array, Array]:
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w


def displacement_area_integral(robot: Robot, gait: Gait, base: tuple[float, float] | None = None) -> Array:
    r"""Displacement over one period as the integral over the region the loop encloses [m].

    .. math::
        \Delta\mathbf X = \Lambda\iint w(\varphi,\zeta)
        \begin{bmatrix}\sin(\psi-\varphi)\\ \cos(\psi-\varphi)\end{bmatrix}
        d\varphi\,d\zeta

    with :math:`w` the winding number of the loop (the region counted with its
    orientation; parts the loop runs round twice count twice). The region is covered by
    the cone of segments from a base point :math:`\mathbf p_0` to the loop,
    :math:`\mathbf p(s,\tau) = \mathbf p_0 + s(\boldsymbol\gamma(\tau) - \mathbf p_0)`,
    whose signed Jacobian :math:`s\,(\boldsymbol\gamma-\mathbf p_0)\times\boldsymbol\gamma'`
    counts each point :math:`w` times; the double integral is done by Gauss--Legendre in
    :math:`s` and the trapezoidal rule in :math:`\tau`. The result does not depend on the
    base point (a test checks it).

    Parameters
    ----------
    robot : Robot
        Supplies :math:`\Lambda`.
    gait : Zigzag or SmoothStart
    base : (float, float), optional
        Base point :math:`(\varphi_0, \zeta_0)` [rad], [m]; default the loop's mean.

    Returns
    -------
    ndarray
        :math:`(\Delta X, \Delta Y)` in lab axes, shape (2,) [m].
    """
    g = _rail_gait(gait)
    if base is None:
        p0 = (0.0, 0.0)  # both phi and zeta have zero mean for Zigzag and SmoothStart
    else:
        try:
            b0, b1 = base
        except (TypeError, ValueError):
            raise ValueError(f"base must be a pair (phi0, zeta0), got {base!r}") from None
        p0 = (v.finite("base[0]", b0), v.finite("base[1]", b1))
        if abs(p0[0]) > MAX_PHI_HAT:
            raise ValueError(f"base[0] must be at most {MAX_PHI_HAT:g} rad in size, got {b0!r}")
    tau = np.linspace(0.0, 2.0 * np.pi, 65)
    reach = float(np.max(np.abs(g.phi(tau) - p0[0])))
    s, ws = _gauss(24 + 2 * math.ceil(reach))  # reach <= 200: the phase varies by 200 rad
    psi = g.psi

    def integrand(t: Array) -> Array:
        dphi = g.phi(t) - p0[0]
        dzeta = g.zeta(t) - p0[1]
        jac = dphi * g.zeta_tau(t) - dzeta * g.phi_tau(t)  # (gamma - p0) x gamma'
        ph = p0[0] + s[:, None] * dphi[None, :]
        e = _unit_field(psi, ph)  # (2, n_s, n_tau)
        return np.einsum("i,kit->kt", ws * s, e) * jac

    scale = _amplitude(g) * (reach + abs(p0[1]) + 1.0)
    return 2.0 * np.pi * robot.Lambda * _periodic_mean(integrand, scale)


def enclosed_area(gait: Gait) -> float:
    r"""Signed area :math:`A = \oint\varphi\,d\zeta = \iint w\,d\varphi\,d\zeta` of the loop [m rad].

    Positive when the loop runs counter-clockwise with :math:`\varphi` horizontal and
    :math:`\zeta` vertical. For the simplest zigzag (:math:`\zeta_\tau = b_1\sin\tau`,
    :math:`\varphi = \hat\varphi\sin\tau`) it is :math:`\pi\hat\varphi b_1`.

    Parameters
    ----------
    gait : Zigzag or SmoothStart

    Returns
    -------
    float
        [m rad].
    """
    g = _rail_gait(gait)
    scale = _amplitude(g) * (abs(g.phi_hat) + 1.0)
    return float(2.0 * np.pi * _periodic_mean(lambda t: g.phi(t) * g.zeta_tau(t), scale)[0])


def loop_moment(gait: Gait, power: int) -> float:
    r"""The moment :math:`\oint\varphi^p\,d\zeta = p\iint w\,\varphi^{p-1}\,dA` [m rad^p].

    ``power=1`` is :func:`enclosed_area`; ``power=2, 3`` give the leading corrections to the
    small-amplitude area law (module docstring).

    Parameters
    ----------
    gait : Zigzag or SmoothStart
    power : int
        :math:`p \ge 1`.
    """
    g = _rail_gait(gait)
    p = v.positive_int("power", power)
    if p > 32:
        raise ValueError(f"power must be at most 32, got {power!r}")
    scale = _amplitude(g) * (abs(g.phi_hat) + 1.0) ** p
    return float(2.0 * np.pi * _periodic_mean(lambda t: g.phi(t) ** p * g.zeta_tau(t), scale)[0])


def area_law_displacement(robot: Robot, gait: Gait) -> Array:
    r"""Small-amplitude displacement per period, :math:`\Lambda A\,(\sin\psi, \cos\psi)` [m].

    The leading term of :func:`displacement_line_integral` when :math:`\varphi` and
    :math:`\zeta` are :math:`O(\varepsilon)`; the remainder is :math:`O(\varepsilon^3)`,
    perpendicular to :math:`(\sin\psi,\cos\psi)` and equal to
    :math:`-\tfrac{\Lambda}{2}\oint\varphi^2 d\zeta\,(\cos\psi, -\sin\psi)` at leading order
    (zero without even cosine terms :math:`a_{2n}`), plus :math:`O(\varepsilon^4)`.

    Parameters
    ----------
    robot : Robot
    gait : Zigzag or SmoothStart

    Returns
    -------
    ndarray
        Shape (2,) [m].
    """
    g = _rail_gait(gait)
    return robot.Lambda * enclosed_area(g) * np.array([math.sin(g.psi), math.cos(g.psi)])


def displacement_per_period(robot: Robot, gait: Gait, omega: float = 1.0) -> Array:
    r"""Displacement of the centroid over one period, for any gait [m].

    Rail gaits: :func:`displacement_line_integral` (independent of :math:`\omega`).
    Tumbling: :math:`2\pi\overline{\mathbf V}_*/\omega = 2\pi\Lambda(\eta_0, \xi_0)`
    (eq. ``V-tumbl``; independent of :math:`\omega` too). Controls: by integrating the
    equations of motion over :math:`0 \le t \le 2\pi/\omega` (:func:`~saucer_edu.simulate`;
    the spin is prescribed in rad/s, so :math:`\omega` matters).

    The magnitude is ``numpy.hypot(*d)`` and the direction, counter-clockwise from the lab
    :math:`X` axis, ``numpy.degrees(numpy.arctan2(d[1], d[0]))``.

    Parameters
    ----------
    robot : Robot
    gait : Gait
    omega : float
        Frequency [rad/s].

    Returns
    -------
    ndarray
        :math:`(\Delta X, \Delta Y)`, shape (2,) [m].
    """
    w = v.positive("omega", omega)
    if isinstance(gait, Zigzag):
        return displacement_line_integral(robot, gait)
    if isinstance(gait, Tumbling):
        return gait.mean_velocity(robot, w) * (2.0 * np.pi / w)
    v.instance("gait", gait, Gait, v.GAIT)
    tr = simulate(robot, gait, omega=w, periods=1, samples=3)
    return np.array([tr.X[-1] - tr.X[0], tr.Y[-1] - tr.Y[0]])


def winding_number(
    loop_phi: ArrayLike, loop_zeta: ArrayLike, phi: ArrayLike, zeta: ArrayLike
) -> NDArray[np.int64]:
    r"""Winding number of a closed polygon about points (crossing rule, exact integers).

    Points within :math:`10^{-9}` of the loop's size from an edge count as on that edge and
    get no crossing from it (so a stroke run back and forth encloses nothing).

    Parameters
    ----------
    loop_phi, loop_zeta : array_like
        Vertices of the closed polygon, shape (n,) [rad], [m]; it is closed from the last
        vertex to the first if they differ.
    phi, zeta : array_like
        Points, broadcast against each other [rad], [m].

    Returns
    -------
    ndarray of int
        +1 per counter-clockwise turn about the point (:math:`\varphi` right,
        :math:`\zeta` up), -1 per clockwise turn; shape of the broadcast points.

    Notes
    -----
    Each edge that crosses the horizontal line through a point (half-open in
    :math:`\zeta`) to the right of the point adds +1 going up and -1 going down. Points
    that share a :math:`\zeta` are done together: the crossings of their line are sorted
    once and counted by binary search.
    """
    x = np.asarray(loop_phi, dtype=float).ravel()
    y = np.asarray(loop_zeta, dtype=float).ravel()
    if x.shape != y.shape or x.size < 3:
        raise ValueError(
            f"loop_phi and loop_zeta must be equal-length arrays of at least 3 vertices, got "
            f"sizes {x.size} and {y.size}"
        )
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("loop_phi and loop_zeta must be finite")
    px, py = np.broadcast_arrays(np.asarray(phi, dtype=float), np.asarray(zeta, dtype=float))
    shape = px.shape
    px, py = px.ravel(), py.ravel()
    out = np.zeros(px.size, dtype=np.int64)
    rows, inverse = np.unique(py, return_inverse=True)
    step = max(1, 2_000_000 // x.size)
    for r0 in range(0, rows.size, step):
        r_idx, cut, sign = _edge_cuts(x, y, rows[r0 : r0 + step])
        bounds = np.searchsorted(r_idx, np.arange(min(step, rows.size - r0) + 1))
        for r in range(bounds.size - 1):
            c, sg = cut[bounds[r] : bounds[r + 1]], sign[bounds[r] : bounds[r + 1]]
            if c.size:
                order = np.argsort(c)
                right = np.concatenate([np.cumsum(sg[order][::-1])[::-1], [0]])
                idx = np.nonzero(inverse == r0 + r)[0]
                out[idx] = right[np.searchsorted(c[order], px[idx], side="right")]
    return out.reshape(shape)


def _edge_cuts(x: Array, y: Array, rows: Array) -> tuple[NDArray[np.int64], Array, NDArray[np.int64]]:
    """Edges of the closed polygon (x, y) crossing the lines zeta = rows (half-open rule).

    Returns the row of each crossing (ascending), the abscissa below which a point on that
    row counts the crossing (where the edge crosses, less the on-edge tolerance) and the
    sign (+1 up, -1 down)."""
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    tol = 1e-9 * max(float(np.ptp(x)), float(np.ptp(y)), 1e-300)
    up = (y[None, :] <= rows[:, None]) & (y1[None, :] > rows[:, None])
    down = (y[None, :] > rows[:, None]) & (y1[None, :] <= rows[:, None])
    r_idx, e_idx = np.nonzero(up | down)
    ax, ay, bx, by = x[e_idx], y[e_idx], x1[e_idx], y1[e_idx]
    xc = ax + (rows[r_idx] - ay) * (bx - ax) / (by - ay)
    # a point on the line at horizontal distance d from the edge is d sin(angle) from it
    cut = xc - tol * np.hypot(bx - ax, by - ay) / np.abs(by - ay)
    return r_idx, cut, np.where(up[r_idx, e_idx], 1, -1)


def _winding_grid(x: Array, y: Array, phi: Array, zeta: Array) -> NDArray[np.int64]:
    """:func:`winding_number` on the grid ``phi`` (ascending) x ``zeta``, shape
    (zeta.size, phi.size), all rows at once."""
    r_idx, cut, sign = _edge_cuts(x, y, zeta)
    # a crossing counts for the points phi_i < cut: add it at the first index not counted
    k = np.searchsorted(phi, cut, side="left")
    acc = np.zeros((zeta.size, phi.size + 1), dtype=np.int64)
    np.add.at(acc, (r_idx, k), sign)
    return np.cumsum(acc[:, ::-1], axis=1)[:, ::-1][:, 1:]


def shape_space_field(
    robot: Robot,
    gait: Gait,
    n_phi: int = 96,
    n_zeta: int = 96,
    samples: int = 1025,
    margin: float = 0.08,
) -> ShapeField:
    r"""The enclosed region on a grid and the field over it, for drawing (and for checks).

    The grid spans the loop's bounding box widened by ``margin`` of its size on each side;
    grid points are cell centres. ``sum(winding * field) * cell_area`` approximates the
    displacement per period (to the grid's resolution; the exact value is
    :func:`displacement_area_integral`).

    Parameters
    ----------
    robot : Robot
    gait : Zigzag or SmoothStart
    n_phi, n_zeta : int
        Grid size along :math:`\varphi` and :math:`\zeta`, 2 to 1024.
    samples : int
        Vertices of the loop polygon, 3 to 100000.
    margin : float
        Fraction of the loop's extent added on each side, in [0, 1].

    Returns
    -------
    ShapeField
    """
    g = _rail_gait(gait)
    nx = v.positive_int("n_phi", n_phi)
    ny = v.positive_int("n_zeta", n_zeta)
    for name, val, raw in (("n_phi", nx, n_phi), ("n_zeta", ny, n_zeta)):
        if not 2 <= val <= 1024:
            raise ValueError(f"{name} must be between 2 and 1024, got {raw!r}")
    mg = v.nonnegative("margin", margin)
    if mg > 1.0:
        raise ValueError(f"margin must be at most 1, got {margin!r}")
    loop = shape_loop(g, samples)

    def _span(a: Array) -> tuple[float, float]:
        lo, hi = float(np.min(a)), float(np.max(a))
        pad = mg * (hi - lo) if hi > lo else max(abs(lo), 1.0) * 0.1
        return lo - pad, hi + pad

    (x0, x1), (y0, y1) = _span(loop.phi), _span(loop.zeta)
    hx, hy = (x1 - x0) / nx, (y1 - y0) / ny
    phi = np.asarray(x0 + hx * (np.arange(nx) + 0.5), dtype=np.float64)
    zeta = np.asarray(y0 + hy * (np.arange(ny) + 0.5), dtype=np.float64)
    w = _winding_grid(loop.phi[:-1], loop.zeta[:-1], phi, zeta)
    field = robot.Lambda * _unit_field(g.psi, phi)
    return ShapeField(phi=phi, zeta=zeta, winding=w, field=field, cell_area=hx * hy)
