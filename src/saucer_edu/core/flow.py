r"""The ideal flow round the elliptic hull: the fluid behind the added masses.

The body is the ellipse :math:`(\xi/\alpha)^2 + (\eta/\beta)^2 \le 1` in body axes (semi-axis
:math:`\alpha` along :math:`\xi`, :math:`\beta` along :math:`\eta`). It moves with body-axis
velocity :math:`(U, V)` and angular velocity :math:`\Omega` through an ideal fluid of density
:math:`\rho` at rest at infinity. The fluid's velocity (relative to the lab) is
:math:`\mathbf u = \nabla\phi` with a potential :math:`\phi` that is harmonic outside the hull,
decays at infinity and meets the hull's normal velocity,
:math:`\partial\phi/\partial n = (U - \Omega\eta,\ V + \Omega\xi)\cdot\mathbf n` on the hull.

**The exact solution** (Kirchhoff's; Lamb, *Hydrodynamics* §§71-72; Milne-Thomson,
*Theoretical Hydrodynamics* ch. 9). With :math:`z = \xi + i\eta` and the Joukowski map

.. math::
    z = R\left(t + \frac{k}{t}\right),\qquad R = \frac{\alpha+\beta}{2},\quad
    k = \frac{\alpha-\beta}{\alpha+\beta},

which takes :math:`|t| > 1` onto the fluid and :math:`t = e^{i\theta}` onto the hull
:math:`\xi = \alpha\cos\theta,\ \eta = \beta\sin\theta`, the complex potential is

.. math::
    w = \phi + i\psi = -\frac{U\beta + iV\alpha}{t} - \frac{i\Omega(\alpha^2-\beta^2)}{4t^2},
    \qquad u - iv = \frac{dw}{dz}.

On the hull its stream function is :math:`\psi = U\eta - V\xi - \tfrac12\Omega(\xi^2+\eta^2)`
up to a constant, which is the kinematic condition above; :math:`w` is single valued, so there
is no circulation; :math:`dw/dz = R(U\beta + iV\alpha)/z^2 + O(z^{-3})`, so the velocity decays
like :math:`1/r^2`. A circle (:math:`k = 0`) that only turns moves no fluid at all.

Conventions: the normal :math:`\mathbf n` of the hull points *out of the body, into the fluid*.
Then the fluid's kinetic energy (Green's identity) and impulse (Lamb §119) are

.. math::
    T^f = -\tfrac12\rho\oint\phi\,\frac{\partial\phi}{\partial n}\,ds
        = \tfrac12(\mu_1U^2 + \mu_2V^2 + J^f\Omega^2),\qquad
    \mathbf I^f = -\rho\oint\phi\,\mathbf n\,ds = (\mu_1U,\ \mu_2V),

with :math:`\mu_1 = \rho\pi\beta^2`, :math:`\mu_2 = \rho\pi\alpha^2`,
:math:`J^f = \rho\pi(\alpha^2-\beta^2)^2/8`; the angular impulse
:math:`-\rho\oint\phi\,(\boldsymbol\xi\times\mathbf n)\,ds = J^f\Omega`. Per unit span:
:math:`T^f` [J/m], :math:`\mathbf I^f` [kg/s].

**Which hull.** A robot built by :meth:`Robot.from_ellipse` or :meth:`Robot.from_lambdas`
stores its semi-axes, and they carry its added masses: that ellipse is used. A robot given by
its masses alone has added masses but no stated hull; three numbers :math:`\mu_1, \mu_2, J^f`
fix :math:`\rho\pi = (\mu_2-\mu_1)^2/(8J^f)`, :math:`\alpha = \sqrt{\mu_2/\rho\pi}`,
:math:`\beta = \sqrt{\mu_1/\rho\pi}`, the one ellipse whose added masses they are. When no
ellipse has them (a circle of unknown radius, :math:`\mu_1 = \mu_2` with :math:`J^f \ne 0`,
:math:`\mu_1 \ne \mu_2` with :math:`J^f = 0`, a vanishing added mass, or stored semi-axes that
do not carry the added masses) :func:`hull_of` raises :class:`ValueError` and no flow is drawn:
the flow never contradicts the robot's added masses. :attr:`Hull.source` says which hull is used.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _validate as v
from . import kinematics as kin
from .gaits import Gait
from .robot import Robot
from .simulate import simulate
from .trajectory import Trajectory, exact_trajectory

Array = NDArray[np.float64]

#: Relative tolerance with which stored semi-axes must carry the robot's added masses.
HULL_RTOL = 1e-9
#: Points with :math:`(\xi/\alpha)^2 + (\eta/\beta)^2 < 1 - \text{INSIDE\_TOL}` are inside.
INSIDE_TOL = 1e-12


@dataclass(frozen=True)
class Hull:
    r"""The elliptic hull whose flow is drawn.

    Attributes
    ----------
    semi_axes : (float, float)
        :math:`(\alpha, \beta)`, along :math:`\xi` and :math:`\eta` [m].
    density : float
        Fluid density :math:`\rho` for which this hull has the robot's added masses [kg/m^3].
    source : str
        One sentence saying which hull this is and where it comes from.
    """

    semi_axes: tuple[float, float]
    density: float
    source: str

    @property
    def added_masses(self) -> tuple[float, float, float]:
        r""":math:`(\mu_1, \mu_2, J^f) = \rho\pi(\beta^2,\ \alpha^2,\ (\alpha^2-\beta^2)^2/8)`
        [kg/m, kg/m, kg m]."""
        a, b = self.semi_axes
        rp = self.density * math.pi
        return rp * b * b, rp * a * a, rp * (a * a - b * b) ** 2 / 8.0


def _close(x: float, y: float) -> bool:
    return math.isclose(x, y, rel_tol=HULL_RTOL, abs_tol=HULL_RTOL * 1e-6 * max(abs(x), abs(y), 1e-300))


def hull_of(robot: Robot) -> Hull:
    r"""The ellipse whose added masses are the robot's (see the module's notes).

    Parameters
    ----------
    robot : Robot

    Returns
    -------
    Hull

    Raises
    ------
    ValueError
        When no ellipse has the robot's :math:`\mu_1, \mu_2, J^f` (the message says why), or
        when the robot's stored ``semi_axes`` do not carry them.
    """
    v.instance("robot", robot, Robot, v.ROBOT)
    mu1, mu2, Jf = robot.mu1, robot.mu2, robot.J_fluid
    if mu1 == 0.0 or mu2 == 0.0:
        raise ValueError(
            f"no elliptic hull has these added masses: mu1={mu1!r}, mu2={mu2!r} (a vanishing "
            "added mass is a flat plate or no fluid at all); no flow is drawn"
        )
    if robot.semi_axes is not None:
        a, b = robot.semi_axes
        rho = mu2 / (math.pi * a * a)
        want = (rho * math.pi * b * b, rho * math.pi * (a * a - b * b) ** 2 / 8.0)
        if _close(mu1, want[0]) and _close(Jf, want[1]):
            return Hull(
                (a, b),
                rho,
                f"the robot's own ellipse, semi-axes {a:.4g} along ξ and "
                f"{b:.4g} along η, in a fluid of density {rho:.4g}",
            )
        raise ValueError(
            f"the robot's semi_axes {robot.semi_axes!r} do not carry its added masses "
            f"(mu1={mu1!r}, mu2={mu2!r}, J_fluid={Jf!r}; this ellipse would need "
            f"mu1={want[0]:.6g}, J_fluid={want[1]:.6g}); no flow is drawn"
        )
    if mu1 == mu2:
        if Jf != 0.0:
            raise ValueError(
                f"mu1 = mu2 = {mu1!r} is a circle, which turns without moving fluid, but "
                f"J_fluid={Jf!r} is not 0: no ellipse has these added masses; no flow is drawn"
            )
        raise ValueError(
            f"mu1 = mu2 = {mu1!r} with J_fluid = 0 is a circle, but the added masses do not fix "
            "its radius: give the robot semi_axes; no flow is drawn"
        )
    if Jf == 0.0:
        raise ValueError(
            f"mu1={mu1!r} and mu2={mu2!r} differ, so the hull is not a circle, but J_fluid=0 "
            "belongs to a circle: no ellipse has these added masses; no flow is drawn"
        )
    rho_pi = (mu2 - mu1) ** 2 / (8.0 * Jf)
    a, b = math.sqrt(mu2 / rho_pi), math.sqrt(mu1 / rho_pi)
    return Hull(
        (a, b),
        rho_pi / math.pi,
        f"the ellipse whose added masses these are: semi-axes {a:.4g} along ξ and "
        f"{b:.4g} along η (aspect √(μ₂/μ₁) = {a / b:.4g}), fluid density "
        f"{rho_pi / math.pi:.4g}",
    )


# ---------------------------------------------------------------------------------------
# The complex potential, as array functions
# ---------------------------------------------------------------------------------------
def _t_of(a: float, b: float, z: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """The Joukowski variable t with |t| >= 1 (the fluid's root) of z = R(t + k/t)."""
    R = 0.5 * (a + b)
    s = np.sqrt(z * z - (a * a - b * b))
    s = np.where((s * np.conj(z)).real < 0.0, -s, s)  # |z + s| >= |z - s|: no cancellation
    return (z + s) / (2.0 * R)


def _inside(a: float, b: float, xi: Array, eta: Array) -> NDArray[np.bool_]:
    return (xi / a) ** 2 + (eta / b) ** 2 < 1.0 - INSIDE_TOL


def _fields(
    a: float, b: float, U: ArrayLike, V: ArrayLike, Om: ArrayLike, xi: ArrayLike, eta: ArrayLike
) -> tuple[Array, Array, Array, Array]:
    """phi, psi (lab), u, v (lab velocity, body components); NaN inside; all broadcast."""
    U, V, Om, xi, eta = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (U, V, Om, xi, eta)))
    z = xi + 1j * eta
    with np.errstate(divide="ignore", invalid="ignore"):  # t = 0 only inside the hull
        return _fields_at(a, b, U, V, Om, xi, eta, _t_of(a, b, z))


def _fields_at(
    a: float, b: float, U: Array, V: Array, Om: Array, xi: Array, eta: Array, t: NDArray[np.complex128]
) -> tuple[Array, Array, Array, Array]:
    """The complex potential w(t) and dw/dz = (dw/dt)/(dz/dt) of the module's notes."""
    A = U * b + 1j * V * a
    B = Om * (a * a - b * b)
    w = -A / t - 0.25j * B / t**2
    dw_dt = A / t**2 + 0.5j * B / t**3
    dz_dt = 0.5 * (a + b) - 0.5 * (a - b) / t**2
    q = dw_dt / dz_dt
    bad = _inside(a, b, xi, eta)
    phi, psi, u, v = (np.where(bad, np.nan, f) for f in (w.real, w.imag, q.real, -q.imag))
    return phi, psi, u, v


def _check_frame(frame: str) -> str:
    if frame not in ("lab", "body"):
        raise ValueError(f"frame must be 'lab' or 'body', got {frame!r}")
    return frame


@dataclass(frozen=True, eq=False)
class HullFlow:
    r"""The ideal flow round the hull at one instant (build it with :func:`hull_flow`).

    All methods take points :math:`(\xi, \eta)` in body axes [m] (arrays broadcast) and
    return NaN at points inside the hull (points within a relative ``INSIDE_TOL`` of the
    hull count as on it). Velocities are given in body-axis components.

    Attributes
    ----------
    U, V : float
        Body velocity along :math:`\xi, \eta` [m/s].
    Omega : float
        Body angular velocity [rad/s].
    hull : Hull
    robot : Robot
    """

    U: float
    V: float
    Omega: float
    hull: Hull
    robot: Robot

    @property
    def semi_axes(self) -> tuple[float, float]:
        r""":math:`(\alpha, \beta)` [m]."""
        return self.hull.semi_axes

    @property
    def density(self) -> float:
        r"""Fluid density :math:`\rho` [kg/m^3]."""
        return self.hull.density

    def _f(self, xi: ArrayLike, eta: ArrayLike) -> tuple[Array, Array, Array, Array]:
        a, b = self.hull.semi_axes
        return _fields(a, b, self.U, self.V, self.Omega, xi, eta)

    def potential(self, xi: ArrayLike, eta: ArrayLike) -> Array:
        r"""Velocity potential :math:`\phi` [m^2/s]; the fluid velocity is :math:`+\nabla\phi`."""
        return self._f(xi, eta)[0]

    def stream(self, xi: ArrayLike, eta: ArrayLike, frame: str = "lab") -> Array:
        r"""Stream function [m^2/s]: its level lines are streamlines.

        Parameters
        ----------
        xi, eta : array_like
            Points in body axes [m].
        frame : {"lab", "body"}
            ``"lab"``: of the fluid's velocity relative to the lab, :math:`\psi = \mathrm{Im}\,w`
            (:math:`u = \partial\psi/\partial\eta`, :math:`v = -\partial\psi/\partial\xi`).
            ``"body"``: of the velocity seen from the body,
            :math:`\psi - U\eta + V\xi + \tfrac12\Omega(\xi^2+\eta^2)`, constant on the hull
            (the hull is a streamline of the relative flow).
        """
        _check_frame(frame)
        psi = self._f(xi, eta)[1]
        if frame == "lab":
            return psi
        xi, eta = np.asarray(xi, float), np.asarray(eta, float)
        return psi - self.U * eta + self.V * xi + 0.5 * self.Omega * (xi**2 + eta**2)

    def velocity(self, xi: ArrayLike, eta: ArrayLike, frame: str = "lab") -> tuple[Array, Array]:
        r"""Fluid velocity in body-axis components [m/s].

        Parameters
        ----------
        xi, eta : array_like
            Points in body axes [m].
        frame : {"lab", "body"}
            ``"lab"`` (default): the fluid's velocity relative to the lab,
            :math:`\nabla\phi`. ``"body"``: relative to the body, i.e. minus the rigid
            velocity :math:`(U - \Omega\eta,\ V + \Omega\xi)` of the body frame at that point.

        Returns
        -------
        (u, v) : tuple of ndarray
            Components along :math:`\xi` and :math:`\eta` [m/s]; NaN inside the hull.
        """
        _check_frame(frame)
        _, _, u, w = self._f(xi, eta)
        if frame == "body":
            xi, eta = np.asarray(xi, float), np.asarray(eta, float)
            u, w = u - (self.U - self.Omega * eta), w - (self.V + self.Omega * xi)
        return u, w

    def lab_velocity(
        self, X: ArrayLike, Y: ArrayLike, centre: tuple[float, float] = (0.0, 0.0), angle: float = 0.0
    ) -> tuple[Array, Array]:
        r"""Fluid velocity relative to the lab at lab points, in lab components [m/s].

        Parameters
        ----------
        X, Y : array_like
            Points in lab axes [m].
        centre : (float, float)
            The body's centroid in the lab [m].
        angle : float
            The body angle :math:`\varphi` [rad].
        """
        xi, eta = to_body(X, Y, centre, angle)
        u, w = self.velocity(xi, eta)
        return kin.rotate(angle, u, w)

    # -- integrals over the hull, computed from the flow --------------------------------
    def boundary(self, n: int = 256) -> tuple[Array, Array, Array, Array]:
        r"""Points of the hull and its normal times arc length, by the angle :math:`\theta`.

        Returns
        -------
        (xi, eta, nx_ds, ny_ds) : tuple of ndarray
            :math:`\xi = \alpha\cos\theta_j`, :math:`\eta = \beta\sin\theta_j`,
            :math:`\theta_j = 2\pi j/n` [m], and :math:`\mathbf n\,ds/d\theta\cdot 2\pi/n`
            [m] with :math:`\mathbf n` pointing into the fluid: sums of ``f * nx_ds`` are the
            trapezoidal rule for :math:`\oint f n_\xi\,ds` (spectrally accurate).
        """
        n = v.positive_int("n", n)
        a, b = self.hull.semi_axes
        th = 2.0 * np.pi * np.arange(n) / n
        h = 2.0 * np.pi / n
        return a * np.cos(th), b * np.sin(th), b * np.cos(th) * h, a * np.sin(th) * h

    def kinetic_energy(self, n: int = 256) -> float:
        r"""Fluid kinetic energy :math:`-\tfrac12\rho\oint\phi\,\partial\phi/\partial n\,ds`
        from the flow on the hull [J/m]."""
        xi, eta, nx, ny = self.boundary(n)
        phi, _, u, w = self._f(xi, eta)
        return float(-0.5 * self.density * np.sum(phi * (u * nx + w * ny)))

    def impulse(self, n: int = 256) -> Array:
        r"""Fluid impulse :math:`-\rho\oint\phi\,\mathbf n\,ds` from the flow on the hull,
        body-axis components [kg/s]."""
        xi, eta, nx, ny = self.boundary(n)
        phi = self.potential(xi, eta)
        return -self.density * np.array([np.sum(phi * nx), np.sum(phi * ny)])

    def angular_impulse(self, n: int = 256) -> float:
        r"""Angular impulse :math:`-\rho\oint\phi\,(\xi n_\eta - \eta n_\xi)\,ds` about the
        centroid, from the flow on the hull [kg m/s]."""
        xi, eta, nx, ny = self.boundary(n)
        phi = self.potential(xi, eta)
        return float(-self.density * np.sum(phi * (xi * ny - eta * nx)))


def to_body(
    X: ArrayLike, Y: ArrayLike, centre: tuple[ArrayLike, ArrayLike] = (0.0, 0.0), angle: ArrayLike = 0.0
) -> tuple[Array, Array]:
    r"""Body-axis coordinates :math:`\mathbb A(\varphi)^{-1}(\mathbf X - \mathbf X_c)` of lab
    points [m]."""
    X, Y = np.asarray(X, float), np.asarray(Y, float)
    return kin.rotate(
        -np.asarray(angle, float), X - np.asarray(centre[0], float), Y - np.asarray(centre[1], float)
    )


def to_lab(
    xi: ArrayLike, eta: ArrayLike, centre: tuple[ArrayLike, ArrayLike] = (0.0, 0.0), angle: ArrayLike = 0.0
) -> tuple[Array, Array]:
    r"""Lab coordinates :math:`\mathbf X_c + \mathbb A(\varphi)\boldsymbol\xi` of body-axis
    points [m]."""
    x, y = kin.rotate(angle, xi, eta)
    return x + np.asarray(centre[0], float), y + np.asarray(centre[1], float)


def hull_flow(robot: Robot, U: float, V: float, Omega: float) -> HullFlow:
    r"""The ideal flow round the robot's hull for one body motion.

    Parameters
    ----------
    robot : Robot
        Its hull is :func:`hull_of` ``(robot)``.
    U, V : float
        Body velocity in *body* axes, along :math:`\xi` and :math:`\eta` [m/s]
        (a :class:`Trajectory` stores lab components: rotate by :math:`-\varphi`).
    Omega : float
        Body angular velocity :math:`\dot\varphi` [rad/s].

    Returns
    -------
    HullFlow
        With ``.potential``, ``.stream``, ``.velocity`` at body-axis points, ``.density``
        and ``.hull.source`` saying which hull is drawn.

    Raises
    ------
    ValueError
        For non-finite velocities, or a robot whose added masses belong to no ellipse.

    Examples
    --------
    >>> import saucer_edu as se
    >>> flow = se.hull_flow(se.Robot.from_ellipse(aspect=2.0), U=1.0, V=0.0, Omega=0.0)
    >>> round(flow.kinetic_energy() / (0.5 * flow.robot.mu1), 12)
    1.0
    """
    return HullFlow(v.finite("U", U), v.finite("V", V), v.finite("Omega", Omega), hull_of(robot), robot)


# ---------------------------------------------------------------------------------------
# Along a trajectory
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class FlowSeries:
    r"""The flow at each chosen sample of a trajectory (from :func:`flow_along`).

    Arrays have shape ``(samples,) + points.shape``.

    Attributes
    ----------
    t : ndarray
        Times of the samples [s], shape (samples,).
    index : ndarray
        Their indices in the trajectory.
    xi, eta : ndarray
        The points in body axes [m].
    X, Y : ndarray
        The same points in lab axes [m].
    potential : ndarray
        :math:`\phi` [m^2/s].
    stream : ndarray
        Stream function of the fluid's velocity relative to the lab [m^2/s].
    stream_body : ndarray
        Stream function of the velocity seen from the body [m^2/s].
    u, v : ndarray
        Fluid velocity relative to the lab, *lab* components [m/s].
    u_body, v_body : ndarray
        The same velocity in body-axis components [m/s].
    energy : ndarray
        Fluid kinetic energy computed from the flow on the hull [J/m], shape (samples,).
    impulse : ndarray
        Fluid impulse computed from the flow on the hull, *lab* components [kg/s],
        shape (samples, 2).
    hull : Hull
    """

    t: Array
    index: NDArray[np.intp]
    xi: Array
    eta: Array
    X: Array
    Y: Array
    potential: Array
    stream: Array
    stream_body: Array
    u: Array
    v: Array
    u_body: Array
    v_body: Array
    energy: Array
    impulse: Array
    hull: Hull = field(repr=False)


def flow_along(
    trajectory: Trajectory, x: ArrayLike, y: ArrayLike, *, frame: str = "body", every: int = 1
) -> FlowSeries:
    r"""The flow round the hull at samples of a trajectory, at fixed points.

    Parameters
    ----------
    trajectory : Trajectory
        From :func:`~saucer_edu.simulate` or :func:`~saucer_edu.core.exact_trajectory`.
    x, y : array_like
        The points [m], broadcast together.
    frame : {"body", "lab"}
        ``"body"``: ``x, y`` are body-axis points :math:`(\xi, \eta)` (a grid that moves
        with the body); ``"lab"``: they are lab points :math:`(X, Y)` (a grid at rest).
    every : int
        Use every ``every``-th sample of the trajectory.

    Returns
    -------
    FlowSeries
    """
    if not isinstance(trajectory, Trajectory):
        raise ValueError(f"trajectory must be a saucer_edu Trajectory, got {trajectory!r}")
    _check_frame(frame)
    k = v.positive_int("every", every)
    hull = hull_of(trajectory.robot)
    a, b = hull.semi_axes
    idx = np.arange(0, trajectory.t.size, k)
    x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
    ext = (slice(None),) + (None,) * x.ndim
    phi1 = trajectory.phi[idx]
    Ub1, Vb1 = kin.rotate(-phi1, trajectory.U[idx], trajectory.V[idx])
    Om1 = trajectory.Omega[idx]
    phi, Ub, Vb, Om = phi1[ext], Ub1[ext], Vb1[ext], Om1[ext]
    Xc, Yc = trajectory.X[idx][ext], trajectory.Y[idx][ext]
    shape = idx.shape + x.shape
    if frame == "body":
        xi, eta = np.broadcast_to(x, shape), np.broadcast_to(y, shape)
        X, Y = to_lab(xi, eta, (Xc, Yc), phi)
    else:
        X, Y = np.broadcast_to(x, shape), np.broadcast_to(y, shape)
        xi, eta = to_body(X, Y, (Xc, Yc), phi)
    pot, psi, ub, vb = _fields(a, b, Ub, Vb, Om, xi, eta)
    psi_body = psi - Ub * eta + Vb * xi + 0.5 * Om * (xi**2 + eta**2)
    u, w = kin.rotate(phi, ub, vb)
    energy = np.empty(idx.size)
    impulse = np.empty((idx.size, 2))
    for j in range(idx.size):
        f = HullFlow(float(Ub1[j]), float(Vb1[j]), float(Om1[j]), hull, trajectory.robot)
        energy[j] = f.kinetic_energy()
        impulse[j] = kin.rotate(phi1[j], *f.impulse())
    return FlowSeries(
        t=trajectory.t[idx],
        index=idx,
        xi=np.array(xi),
        eta=np.array(eta),
        X=np.array(X),
        Y=np.array(Y),
        potential=pot,
        stream=psi,
        stream_body=psi_body,
        u=u,
        v=w,
        u_body=ub,
        v_body=vb,
        energy=energy,
        impulse=impulse,
        hull=hull,
    )


# ---------------------------------------------------------------------------------------
# Tracers: fluid particles carried by the flow
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class TracerPaths:
    r"""Fluid particles carried by the flow along a simulated motion (:func:`tracer_paths`).

    Attributes
    ----------
    t : ndarray
        Times [s], shape (steps + 1,).
    X, Y : ndarray
        Tracer positions in lab axes [m], shape (steps + 1, seeds).
    drift : ndarray
        Mean displacement per period, :math:`(\mathbf X(t_{end}) - \mathbf X(0))/\text{periods}`
        [m], shape (seeds, 2).
    trajectory : Trajectory
        The body's motion at the same times.
    corrections : int
        How many times a finite step put a tracer inside the hull and it was placed back on
        the hull (the exact flow never carries fluid into the body; 0 away from the hull).
    hull : Hull
    """

    t: Array
    X: Array
    Y: Array
    drift: Array
    trajectory: Trajectory
    corrections: int
    hull: Hull = field(repr=False)


def _project_out(a: float, b: float, xi: Array, eta: Array) -> tuple[Array, Array, NDArray[np.bool_]]:
    q = np.sqrt((xi / a) ** 2 + (eta / b) ** 2)
    bad = q < 1.0
    s = np.where(bad, (1.0 + 4.0 * INSIDE_TOL) / np.where(bad, q, 1.0), 1.0)
    return xi * s, eta * s, bad


def tracer_paths(
    robot: Robot,
    gait: Gait,
    omega: float,
    seeds: ArrayLike,
    periods: float = 1,
    *,
    steps_per_period: int = 400,
) -> TracerPaths:
    r"""Fluid particles carried by the ideal flow round the swimming robot, in the lab.

    Each tracer obeys :math:`\dot{\mathbf X}_p = \mathbf u(\mathbf X_p, t)`, the fluid's lab
    velocity of :func:`hull_flow` for the body's state at time :math:`t` (the body from
    :func:`~saucer_edu.simulate`, or the exact trajectory for an exact gait), integrated by the
    classical fourth-order Runge-Kutta method with a fixed step.

    Parameters
    ----------
    robot : Robot
    gait : Gait
    omega : float
        Frequency [rad/s].
    seeds : array_like
        Starting lab positions at :math:`t = 0`, shape (n, 2) or (2,) [m]; outside the hull
        (at :math:`t = 0` the body's centroid is at the origin, turned by ``gait.phi0``).
    periods : float
        Duration in periods :math:`2\pi/\omega`, > 0.
    steps_per_period : int
        Runge-Kutta steps per period (the error falls like its fourth power).

    Returns
    -------
    TracerPaths
    """
    w = v.positive("omega", omega)
    P = v.positive("periods", periods)
    if P > 1000:
        raise ValueError(f"periods must be at most 1000, got {periods!r}")
    N = v.positive_int("steps_per_period", steps_per_period)
    if N < 8:
        raise ValueError(f"steps_per_period must be at least 8, got {steps_per_period!r}")
    hull = hull_of(robot)
    a, b = hull.semi_axes
    try:
        S = np.array(seeds, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"seeds must be lab positions of shape (n, 2), got {seeds!r}") from None
    if S.ndim == 1:
        S = S[None, :]
    if S.ndim != 2 or S.shape[1] != 2 or S.shape[0] == 0 or not np.all(np.isfinite(S)):
        raise ValueError(f"seeds must be finite lab positions of shape (n, 2), got {seeds!r}")
    if S.shape[0] > 10_000:
        raise ValueError(f"seeds must be at most 10000 points, got {S.shape[0]}")
    steps = max(1, int(round(N * P)))
    samples = 2 * steps + 1
    if getattr(gait, "exact", False):
        tr = exact_trajectory(robot, gait, w, periods=P, samples=samples)  # type: ignore[arg-type]
    else:
        tr = simulate(robot, gait, w, periods=P, samples=samples)
    xi0, eta0 = to_body(S[:, 0], S[:, 1], (tr.X[0], tr.Y[0]), tr.phi[0])
    if np.any(_inside(a, b, xi0, eta0)):
        raise ValueError(
            f"seeds must lie outside the hull at t = 0; {int(np.sum(_inside(a, b, xi0, eta0)))}"
            " of them are inside it"
        )
    Ub, Vb = kin.rotate(-tr.phi, tr.U, tr.V)
    corrections = 0

    def vel(i: int, X: Array, Y: Array) -> tuple[Array, Array]:
        xi, eta = to_body(X, Y, (tr.X[i], tr.Y[i]), tr.phi[i])
        xi, eta, _ = _project_out(a, b, xi, eta)
        _, _, u, wv = _fields(a, b, Ub[i], Vb[i], tr.Omega[i], xi, eta)
        return kin.rotate(tr.phi[i], u, wv)

    h = tr.t[2] - tr.t[0]
    Xs = np.empty((steps + 1, S.shape[0]))
    Ys = np.empty_like(Xs)
    Xs[0], Ys[0] = S[:, 0], S[:, 1]
    X, Y = S[:, 0].copy(), S[:, 1].copy()
    for n in range(steps):
        i = 2 * n
        k1 = vel(i, X, Y)
        k2 = vel(i + 1, X + 0.5 * h * k1[0], Y + 0.5 * h * k1[1])
        k3 = vel(i + 1, X + 0.5 * h * k2[0], Y + 0.5 * h * k2[1])
        k4 = vel(i + 2, X + h * k3[0], Y + h * k3[1])
        X = X + h / 6.0 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        Y = Y + h / 6.0 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        xi, eta = to_body(X, Y, (tr.X[i + 2], tr.Y[i + 2]), tr.phi[i + 2])
        if np.any(_inside(a, b, xi, eta)):
            xi, eta, bad = _project_out(a, b, xi, eta)
            corrections += int(np.sum(bad))
            X, Y = to_lab(xi, eta, (tr.X[i + 2], tr.Y[i + 2]), tr.phi[i + 2])
        Xs[n + 1], Ys[n + 1] = X, Y
    arrays = {
        f.name: getattr(tr, f.name)[::2]
        for f in dataclasses.fields(tr)
        if isinstance(getattr(tr, f.name), np.ndarray)
    }
    body = dataclasses.replace(tr, **arrays)
    drift = np.stack([Xs[-1] - Xs[0], Ys[-1] - Ys[0]], axis=1) / P
    return TracerPaths(t=body.t, X=Xs, Y=Ys, drift=drift, trajectory=body, corrections=corrections, hull=hull)


# ---------------------------------------------------------------------------------------
# For drawing the flow elsewhere (the app's fluid layer computes the flow in the browser)
# ---------------------------------------------------------------------------------------
def body_velocity(trajectory: Trajectory) -> tuple[Array, Array, Array]:
    r"""The body's motion at each sample in the form :func:`hull_flow` takes it.

    Parameters
    ----------
    trajectory : Trajectory

    Returns
    -------
    (U, V, Omega) : tuple of ndarray
        Centroid velocity in *body* axes, along :math:`\xi` and :math:`\eta` [m/s]
        (the trajectory's lab components rotated by :math:`-\varphi`), and the angular
        velocity :math:`\dot\varphi` [rad/s]; these do not change when the whole motion is
        turned or moved, so a drawing may repeat them period after period.
    """
    if not isinstance(trajectory, Trajectory):
        raise ValueError(f"trajectory must be a saucer_edu Trajectory, got {trajectory!r}")
    U, V = kin.rotate(-trajectory.phi, trajectory.U, trajectory.V)
    return np.asarray(U, float), np.asarray(V, float), np.asarray(trajectory.Omega, float)
