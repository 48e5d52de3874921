"""The robot: a rigid elliptic body, the fluid it carries, and an internal actuator.

Symbols follow Section 2 of the paper (eqs. ``uv0``, ``Lambda``, ``dotphi``).  Masses are
per unit span in the plane problem [kg/m in SI], moments of inertia likewise [kg m].
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from . import _validate as v


@dataclass(frozen=True)
class Robot:
    r"""Mechanical parameters of the saucer.

    Parameters
    ----------
    M : float
        Mass of the rigid body, the paper's :math:`M^b` [kg/m]. Must be > 0.
    m : float
        Mass of the actuator :math:`m` [kg/m]. Must be > 0.
    mu1, mu2 : float
        Virtual (added) masses of the fluid for motion along the body axes
        :math:`\xi` and :math:`\eta`, :math:`\mu_1, \mu_2` [kg/m]. Must be >= 0.
    J_body : float
        Moment of inertia of the body about its centroid :math:`J^b` [kg m]. >= 0.
    J_fluid : float
        Virtual moment of inertia of the fluid :math:`J^f` [kg m]. >= 0.
    j : float
        Moment of inertia of the actuator about its own centre :math:`j` [kg m]. Must be
        > 0: the actuator's spin :math:`\sigma` is the control that steers the body angle.
    semi_axes : tuple of float, optional
        Semi-axes of the elliptic body along :math:`\xi` and :math:`\eta` [m]. Geometry for
        drawing and for the flow round the hull (:func:`saucer_edu.hull_flow`, which
        requires that they carry ``mu1``, ``mu2``, ``J_fluid``); the equations of motion use
        the masses and inertias above.

    Notes
    -----
    Derived quantities (paper eqs. ``uv0``, ``Lambda``, ``dotphi``):

    .. math::
        M_i = M + \mu_i,\quad \lambda_i = \frac{m}{m + M_i},\quad
        \Lambda = \lambda_2 - \lambda_1,\quad \delta_i = \lambda_i M_i,\quad
        J = J^b + J^f + j.

    The paper prints :math:`M_2 \equiv M^b + \mu_1`; the second virtual mass belongs there
    (see ``docs/errata.md``).
    """

    M: float
    m: float
    mu1: float
    mu2: float
    J_body: float
    J_fluid: float
    j: float
    semi_axes: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "M", v.positive("M", self.M))
        object.__setattr__(self, "m", v.positive("m", self.m))
        object.__setattr__(self, "mu1", v.nonnegative("mu1", self.mu1))
        object.__setattr__(self, "mu2", v.nonnegative("mu2", self.mu2))
        object.__setattr__(self, "J_body", v.nonnegative("J_body", self.J_body))
        object.__setattr__(self, "J_fluid", v.nonnegative("J_fluid", self.J_fluid))
        object.__setattr__(self, "j", v.positive("j", self.j))
        if self.semi_axes is not None:
            try:
                a, b = self.semi_axes
            except (TypeError, ValueError):
                raise ValueError(
                    f"semi_axes must be a pair of positive lengths, got {self.semi_axes!r}"
                ) from None
            object.__setattr__(
                self, "semi_axes", (v.positive("semi_axes[0]", a), v.positive("semi_axes[1]", b))
            )

    # -- derived quantities -------------------------------------------------------------
    @property
    def M1(self) -> float:
        """Body mass plus virtual mass along :math:`\\xi`, :math:`M_1 = M + \\mu_1` [kg/m]."""
        return self.M + self.mu1

    @property
    def M2(self) -> float:
        """Body mass plus virtual mass along :math:`\\eta`, :math:`M_2 = M + \\mu_2` [kg/m]."""
        return self.M + self.mu2

    @property
    def lambda1(self) -> float:
        """:math:`\\lambda_1 = m/(m + M_1)`, dimensionless, in (0, 1) (eq. ``uv0``)."""
        return self.m / (self.m + self.M1)

    @property
    def lambda2(self) -> float:
        """:math:`\\lambda_2 = m/(m + M_2)`, dimensionless, in (0, 1) (eq. ``uv0``)."""
        return self.m / (self.m + self.M2)

    @property
    def Lambda(self) -> float:
        """:math:`\\Lambda = \\lambda_2 - \\lambda_1`, dimensionless (eqs. ``XYdot2``, ``Lambda``)."""
        return self.lambda2 - self.lambda1

    @property
    def delta1(self) -> float:
        """:math:`\\delta_1 = \\lambda_1 M_1 = m M_1/(m + M_1)` [kg/m] (eq. ``dotphi``)."""
        return self.lambda1 * self.M1

    @property
    def delta2(self) -> float:
        """:math:`\\delta_2 = \\lambda_2 M_2 = m M_2/(m + M_2)` [kg/m] (eq. ``dotphi``)."""
        return self.lambda2 * self.M2

    @property
    def J(self) -> float:
        """Total moment of inertia :math:`J = J^b + J^f + j` [kg m] (eq. ``L2``)."""
        return self.J_body + self.J_fluid + self.j

    @property
    def total_mass(self) -> float:
        """:math:`M + m` [kg/m]; the paper's mass unit in its dimensionless form."""
        return self.M + self.m

    def set(self, **changes: Any) -> Robot:
        """Return a copy with some fields changed, e.g. ``robot.set(m=0.2)``."""
        return dataclasses.replace(self, **changes)

    # -- alternative constructors ---------------------------------------------------------
    @classmethod
    def from_ellipse(
        cls,
        mass_ratio: float = 0.5,
        aspect: float = 2.0,
        *,
        alpha: float = 1.0,
        density: float = 1000.0,
        actuator_radius: float | None = None,
    ) -> Robot:
        r"""Neutrally buoyant elliptic robot of the paper's Example 6.

        Parameters
        ----------
        mass_ratio : float
            :math:`g = m/M`, actuator mass over body mass, dimensionless, > 0.
        aspect : float
            :math:`h = \alpha/\beta`, the semi-axis along :math:`\xi` over the one along
            :math:`\eta`, dimensionless, > 0 (``h > 1``: :math:`\xi` is the major axis).
        alpha : float
            Semi-axis :math:`\alpha` along :math:`\xi` [m].
        density : float
            Fluid density :math:`\rho` [kg/m^3]; 1000 is water.
        actuator_radius : float, optional
            Radius of the actuator disc [m]; default a third of the smaller semi-axis.

        Returns
        -------
        Robot
            With :math:`\mu_1 = \rho\pi\beta^2`, :math:`\mu_2 = \rho\pi\alpha^2` (virtual
            masses of an ellipse), neutral buoyancy :math:`M + m = \rho\pi\alpha\beta`, so
            that :math:`\Lambda = g(1-h)/((1+g)(1+h))` exactly.

        Notes
        -----
        Inertias (per unit span), chosen as the simplest physical model and documented
        here because the paper leaves them open: the body is a uniform elliptic lamina,
        :math:`J^b = M(\alpha^2+\beta^2)/4`; the fluid's virtual moment of inertia of an
        ellipse is :math:`J^f = \rho\pi(\alpha^2-\beta^2)^2/8` (Lamb, Hydrodynamics §72);
        the actuator is a uniform disc of radius :math:`r`, :math:`j = m r^2/2`.
        The mean speed does not depend on these; the actuator spin :math:`\sigma` does.
        """
        g = v.positive("mass_ratio", mass_ratio)
        h = v.positive("aspect", aspect)
        a = v.positive("alpha", alpha)
        rho = v.positive("density", density)
        b = a / h
        r = min(a, b) / 3.0 if actuator_radius is None else v.positive("actuator_radius", actuator_radius)
        total = rho * math.pi * a * b
        M = total / (1.0 + g)
        m = total - M
        return cls(
            M=M,
            m=m,
            mu1=rho * math.pi * b * b,
            mu2=rho * math.pi * a * a,
            J_body=M * (a * a + b * b) / 4.0,
            J_fluid=rho * math.pi * (a * a - b * b) ** 2 / 8.0,
            j=m * r * r / 2.0,
            semi_axes=(a, b),
        )

    @classmethod
    def from_lambdas(
        cls,
        lambda1: float,
        lambda2: float,
        *,
        actuator_mass: float | None = None,
        semi_minor: float = 1.5,
    ) -> Robot:
        r"""Dimensionless elliptic robot with prescribed :math:`\lambda_1, \lambda_2`.

        The paper's dimensionless form: total mass :math:`M + m = 1`, lengths in units of
        the actuator amplitude, time in units of :math:`1/\omega`.

        Parameters
        ----------
        lambda1, lambda2 : float
            Target :math:`\lambda_1, \lambda_2`, each strictly in (0, 1).
        actuator_mass : float, optional
            Actuator mass :math:`m` as a fraction of the total mass, in
            :math:`(\max(\lambda_1, \lambda_2), 1)`. Default :math:`\lambda_1 + \lambda_2`,
            the unique value for which the ellipse is neutrally buoyant (Example 6); it
            needs :math:`\lambda_1 + \lambda_2 < 1`.
        semi_minor : float
            The smaller semi-axis of the ellipse, in actuator amplitudes (so that the rail
            fits inside the body in every direction). Sets the fluid density.

        Returns
        -------
        Robot
            With :math:`\mu_i = m/\lambda_i - 1`, semi-axes
            :math:`a_\xi/a_\eta = \sqrt{\mu_2/\mu_1}`, and the inertias of
            :meth:`from_ellipse` (actuator disc radius ``semi_minor / 5``).
        """
        l1 = v.open_unit("lambda1", lambda1)
        l2 = v.open_unit("lambda2", lambda2)
        s = v.positive("semi_minor", semi_minor)
        if actuator_mass is None:
            if l1 + l2 >= 1.0:
                raise ValueError(
                    "lambda1 + lambda2 must be below 1 for a neutrally buoyant ellipse, got "
                    f"lambda1={lambda1!r}, lambda2={lambda2!r}; pass actuator_mass between "
                    f"{max(l1, l2):.6g} and 1 for a heavier body"
                )
            m = l1 + l2
        else:
            m = v.finite("actuator_mass", actuator_mass)
            if not max(l1, l2) < m < 1.0:
                raise ValueError(
                    f"actuator_mass must lie between max(lambda1, lambda2) = {max(l1, l2):.6g}"
                    f" and 1, got {actuator_mass!r}"
                )
        M = 1.0 - m
        mu1 = m / l1 - 1.0
        mu2 = m / l2 - 1.0
        # mu1 = rho pi a_eta^2, mu2 = rho pi a_xi^2; scale so that the smaller axis is s.
        rho_pi = min(mu1, mu2) / (s * s)
        a_xi = math.sqrt(mu2 / rho_pi)
        a_eta = math.sqrt(mu1 / rho_pi)
        r = s / 5.0
        return cls(
            M=M,
            m=m,
            mu1=mu1,
            mu2=mu2,
            J_body=M * (a_xi**2 + a_eta**2) / 4.0,
            J_fluid=rho_pi * (a_xi**2 - a_eta**2) ** 2 / 8.0,
            j=m * r * r / 2.0,
            semi_axes=(a_xi, a_eta),
        )
