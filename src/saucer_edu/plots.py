"""Static matplotlib figures: trajectories, speed versus phi_hat, energy split, sigma(tau).

Everything plotted is computed by :mod:`saucer_edu.core`; this module only draws.
Colours are the Okabe-Ito palette, readable by colour-blind viewers.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Ellipse

from . import core

#: Okabe-Ito colour-blind-safe palette.
PALETTE = {
    "body": "#0072B2", "actuator": "#D55E00", "trail": "#009E73", "mean": "#CC79A7",
    "vstar": "#E69F00", "inertial": "#56B4E9", "axis": "#999999", "text": "#222222",
}


def _axes(ax: Axes | None, figsize=(6.4, 4.0)) -> tuple[Figure, Axes]:
    if ax is not None:
        return ax.figure, ax
    fig = Figure(figsize=figsize, layout="constrained")
    return fig, fig.add_subplot()


def trajectory(traj: core.Trajectory, ax: Axes | None = None, bodies: int = 6,
               units: str = "dimensionless") -> Figure:
    """Centroid path with snapshots of the body and actuator, and the mean-velocity arrow.

    ``units`` names the length unit on the axes ("m" for SI, "dimensionless" for the paper's
    dimensionless form, the default)."""
    fig, ax = _axes(ax)
    ax.plot(traj.X, traj.Y, color=PALETTE["trail"], lw=2, label="centroid path")
    axes = traj.robot.semi_axes or (1.0, 0.5)
    for i in np.linspace(0, len(traj.t) - 1, bodies).astype(int):
        ang = np.degrees(traj.phi[i])
        ax.add_patch(Ellipse((traj.X[i], traj.Y[i]), 2 * axes[0], 2 * axes[1], angle=ang,
                             fill=False, ec=PALETTE["body"], lw=1.2, alpha=0.6))
        x, y = core.kinematics.rotate(traj.phi[i], traj.xi[i], traj.eta[i])
        ax.plot(traj.X[i] + x, traj.Y[i] + y, "o", color=PALETTE["actuator"], ms=4)
    v = traj.mean_velocity()
    L = traj.duration
    ax.annotate("", xy=(v[0] * L, v[1] * L), xytext=(0, 0),
                arrowprops=dict(arrowstyle="-|>", color=PALETTE["mean"], lw=2.5))
    ax.plot([], [], color=PALETTE["mean"], lw=2.5, label="mean velocity × duration")
    ax.set_aspect("equal", adjustable="datalim")
    unit = f" [{units or 'dimensionless'}]"
    ax.set_xlabel(f"X{unit}")
    ax.set_ylabel(f"Y{unit}")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return fig


def speed_vs_phi_hat(robot: core.Robot, gait: core.Zigzag, omega: float = 1.0,
                     ax: Axes | None = None, phi_max: float = 4.0) -> Figure:
    """Mean speed versus the body-angle amplitude (eq. ``V-final``), current point marked."""
    fig, ax = _axes(ax)
    ph = np.linspace(0.0, phi_max, 400)
    V = core.zigzag_mean_velocity(robot.Lambda, omega, gait.psi, ph, gait.a, gait.b)
    ax.plot(ph, np.hypot(V[0], V[1]), color=PALETTE["body"], lw=2, label="|V̄*| (Bessel series)")
    cur = np.hypot(*gait.mean_velocity(robot, omega))
    ax.plot([gait.phi_hat], [cur], "o", color=PALETTE["actuator"], ms=8, label="current gait")
    ax.set_xlabel("φ̂ [rad]")
    ax.set_ylabel("mean speed [length unit × ω; m/s in SI]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    return fig


def energy_split(traj: core.Trajectory, ax: Axes | None = None) -> Figure:
    """Kinetic energy of the active motion split into mean and oscillatory parts."""
    fig, ax = _axes(ax, figsize=(4.0, 3.0))
    v = traj.mean_velocity()
    mean2 = float(v @ v)
    ratio = traj.energy_ratio()
    osc2 = mean2 * ratio if np.isfinite(ratio) else float(np.mean(traj.U_star**2 + traj.V_star**2))
    ax.bar(["mean |V̄*|²", "oscillatory ⟨|Ṽ*|²⟩"], [mean2, osc2],
           color=[PALETTE["mean"], PALETTE["vstar"]])
    ax.set_ylabel("|V|², energy per unit mass [(m/s)² in SI]")
    ax.set_title(f"ratio = {ratio:.4g}", fontsize="medium")
    return fig


def sigma_of_tau(robot: core.Robot, gait: core.Gait, omega: float = 1.0,
                 ax: Axes | None = None) -> Figure:
    """The actuator spin σ(τ) the gait requires over one period."""
    fig, ax = _axes(ax, figsize=(5.0, 3.0))
    tau = np.linspace(0, 2 * np.pi, 400)
    ax.plot(tau, gait.sigma(robot, tau, omega), color=PALETTE["actuator"], lw=2)
    ax.set_xlabel("τ = ωt [rad]")
    ax.set_ylabel("σ [rad/s; rad per time unit 1/ω if dimensionless]")
    ax.set_xticks(np.pi * np.arange(0, 2.01, 0.5), ["0", "π/2", "π", "3π/2", "2π"])
    ax.grid(alpha=0.3)
    return fig


# ---------------------------------------------------------------------------------------
# The robot, labelled: frames, rail, actuator, angles and added masses
# ---------------------------------------------------------------------------------------
#: The state drawn by :func:`robot_diagram` by default: body angle, rail slope [rad] and the
#: actuator's distance along the rail as a fraction of the semi-axis along the rail [-].
ROBOT_DIAGRAM_STATE = {"phi": 0.45, "psi": 0.75, "zeta": 0.7}


def _arc(ax: Axes, centre, radius: float, a0: float, a1: float, color: str, lw: float = 1.4,
         arrow: bool = True, zorder: int = 4) -> None:
    """Circular arc from angle ``a0`` to ``a1`` [rad] with an arrow head at ``a1``."""
    t = np.linspace(a0, a1, 60)
    x = centre[0] + radius * np.cos(t)
    y = centre[1] + radius * np.sin(t)
    ax.plot(x[:-3], y[:-3], color=color, lw=lw, solid_capstyle="round", zorder=zorder)
    if arrow:
        ax.annotate("", xy=(x[-1], y[-1]), xytext=(x[-4], y[-4]), zorder=zorder,
                    arrowprops=dict(arrowstyle="-|>", color=color, lw=lw, mutation_scale=12))


def _vector(ax: Axes, start, end, color: str, lw: float = 1.6, style: str = "-|>",
            zorder: int = 4) -> None:
    ax.annotate("", xy=end, xytext=start, zorder=zorder,
                arrowprops=dict(arrowstyle=style, color=color, lw=lw, mutation_scale=14,
                                shrinkA=0, shrinkB=0))


def robot_diagram(robot: core.Robot | None = None, phi: float = ROBOT_DIAGRAM_STATE["phi"],
                  psi: float = ROBOT_DIAGRAM_STATE["psi"], zeta: float = ROBOT_DIAGRAM_STATE["zeta"],
                  ax: Axes | None = None) -> Figure:
    r"""A labelled drawing of the robot: the picture the paper's figure leaves out.

    Shows the lab axes :math:`OXY`, the body axes :math:`O'\xi\eta` turned by the body angle
    :math:`\varphi`, the internal rail at slope :math:`\psi` to :math:`\xi`, the actuator disc
    at distance :math:`\zeta` along the rail, so that :math:`(\xi, \eta) = \zeta(\cos\psi,
    \sin\psi)`, its spin :math:`\sigma` relative to the body, and the added masses
    :math:`\mu_1, \mu_2` of the fluid for motion along :math:`\xi` and :math:`\eta`.

    Parameters
    ----------
    robot : Robot, optional
        Gives the body's semi-axes and the added masses printed in the labels; default the
        paper's Example 6 ellipse, ``Robot.from_ellipse(0.5, 2.0)``.
    phi : float
        Body angle :math:`\varphi` drawn [rad].
    psi : float
        Rail slope :math:`\psi` in the body [rad].
    zeta : float
        Actuator position along the rail, as a fraction of the body's half-width along the
        rail [-], in (-1, 1).
    ax : Axes, optional
        Where to draw; a new 7.2 × 4.6 in figure otherwise.

    Returns
    -------
    Figure
    """
    for name, val in (("phi", phi), ("psi", psi), ("zeta", zeta)):
        if not np.isfinite(val):
            raise ValueError(f"{name} must be a finite number, got {val!r}")
    if not -1.0 < zeta < 1.0:
        raise ValueError(f"zeta must be a fraction in (-1, 1) of the body's half-width, got {zeta!r}")
    robot = core.Robot.from_ellipse(0.5, 2.0) if robot is None else robot
    a, b = robot.semi_axes or (1.0, 0.5)
    a, b = a / max(a, b), b / max(a, b)                # drawn with unit semi-major axis
    fig, ax = _axes(ax, figsize=(7.2, 4.6))
    ink, body, act = PALETTE["text"], PALETTE["body"], PALETTE["actuator"]
    rail_c, fluid, grey = PALETTE["trail"], PALETTE["inertial"], PALETTE["axis"]
    centre = np.array([0.25, 0.0])                          # the centroid O' in lab coordinates
    e_xi = np.array([np.cos(phi), np.sin(phi)])
    e_eta = np.array([-np.sin(phi), np.cos(phi)])
    # lab frame OXY (from a corner), the centroid's position and the translating axis O'x
    lab0 = np.array([-1.55, -1.05])
    _vector(ax, lab0, lab0 + [0.55, 0], ink)
    _vector(ax, lab0, lab0 + [0, 0.55], ink)
    ax.text(*(lab0 + [0.6, -0.02]), "X", ha="left", va="center", color=ink)
    ax.text(*(lab0 + [0.0, 0.62]), "Y", ha="center", va="bottom", color=ink)
    ax.text(*(lab0 + [-0.05, -0.05]), "O", ha="right", va="top", color=ink)
    _vector(ax, lab0, centre, grey, lw=1.0)
    ax.text(*(lab0 + 0.3 * (centre - lab0) + [0.02, 0.1]), "O′ at (X, Y)", color=grey, fontsize=9,
            rotation=np.degrees(np.arctan2(*(centre - lab0)[::-1])), rotation_mode="anchor")
    ax.plot([centre[0], centre[0] + 1.45], [centre[1], centre[1]], ls="--", color=grey, lw=1)
    ax.text(centre[0] + 1.5, centre[1], "x", color=grey, va="center")
    # the body and its axes
    ax.add_patch(Ellipse(centre, 2 * a, 2 * b, angle=np.degrees(phi), fc="#e8f1f8", ec=body, lw=2,
                         zorder=1))
    for e, lab, length in ((e_xi, "ξ", 1.4), (e_eta, "η", 0.9)):
        _vector(ax, centre, centre + length * e, body, lw=1.4)
        ax.text(*(centre + (length + 0.09) * e), lab, color=body, ha="center", va="center", fontsize=14)
    ax.plot(*centre, "o", color=body, ms=4, zorder=5)
    ax.text(*(centre + 0.1 * e_xi - 0.13 * e_eta), "O′", color=body, ha="center", va="center")
    _arc(ax, centre, 0.78, 0.0, phi, ink)
    ax.text(*(centre + 0.86 * np.array([np.cos(phi / 2), np.sin(phi / 2)])), "φ", color=ink,
            ha="left", va="center", fontsize=14)
    # the rail at slope psi in the body, and the actuator on it
    e_rail = np.cos(psi) * e_xi + np.sin(psi) * e_eta
    n_rail = np.array([-e_rail[1], e_rail[0]])
    half = a * b / np.hypot(b * np.cos(psi), a * np.sin(psi))    # half-width along the rail
    ax.plot(*np.transpose([centre - 0.92 * half * e_rail, centre + 0.92 * half * e_rail]), color=rail_c,
            lw=4, alpha=0.55, solid_capstyle="round", zorder=2)
    ax.text(*(centre - 0.7 * half * e_rail - 0.11 * n_rail), "rail", color=rail_c, fontsize=9,
            ha="center", va="center", rotation=np.degrees(phi + psi), rotation_mode="anchor")
    _arc(ax, centre, 0.28, phi, phi + psi, rail_c)
    mid = phi + psi / 2
    ax.text(*(centre + 0.38 * np.array([np.cos(mid), np.sin(mid)])), "ψ", color=rail_c, fontsize=14,
            ha="center", va="center")
    P = centre + zeta * half * e_rail
    ax.add_patch(plt_circle(P, 0.085, act))
    d0, d1 = centre + 0.12 * n_rail, P + 0.12 * n_rail
    _vector(ax, d0, d1, act, lw=1.2, style="|-|")
    ax.text(*(d0 + 0.72 * (d1 - d0) + 0.09 * n_rail), "ζ", color=act, ha="center", va="center", fontsize=14)
    _arc(ax, P, 0.15, phi - 1.2, phi + 2.6, act, lw=1.4)
    ax.text(*(P + 0.27 * np.array([np.cos(phi + 0.5), np.sin(phi + 0.5)])), "σ", color=act,
            fontsize=14, ha="center", va="center")
    ax.text(-1.7, 1.3, "actuator: mass m, inertia j, at (ξ, η) = ζ(cos ψ, sin ψ),\n"
            "spinning at σ relative to the body", color=act, fontsize=9, ha="left", va="top")
    # added masses: the fluid moved with the body along each body axis
    for e, n, reach, lab in ((e_xi, e_eta, a, f"μ₁ = {robot.mu1 / robot.M:.3g} M"),
                             (e_eta, -e_xi, b, f"μ₂ = {robot.mu2 / robot.M:.3g} M")):
        start = centre + (reach + 0.06) * e + 0.17 * n
        _vector(ax, start, start + 0.3 * e, fluid, lw=2.4, style="<|-|>")
        ax.text(*(start + 0.15 * e + 0.14 * n), lab, color=fluid, fontsize=10, ha="center",
                va="center", rotation=np.degrees(np.arctan2(e[1], e[0])) % 180 - (
                    180 if np.degrees(np.arctan2(e[1], e[0])) % 180 > 90 else 0),
                rotation_mode="anchor")
    ax.text(1.9, -1.17, "body: mass M, inertia Jᵇ about O′\n"
            "fluid: added masses μ₁, μ₂ (along ξ, η), added inertia Jᶠ",
            color=grey, fontsize=8.5, ha="right", va="bottom")
    ax.set_xlim(-1.75, 1.95)
    ax.set_ylim(-1.2, 1.35)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig


def plt_circle(centre, radius: float, color: str):
    """A filled disc patch (the actuator)."""
    from matplotlib.patches import Circle

    return Circle(centre, radius, fc=color, ec="white", lw=1.5, zorder=6)


def robot_svg(robot: core.Robot | None = None) -> str:
    """The default :func:`robot_diagram` as SVG text, byte-for-byte reproducible.

    Text stays text (``svg.fonttype = "none"``), no date and a fixed id salt, so that the
    committed ``static/robot.svg`` can be checked against this function.
    """
    import io

    import matplotlib as mpl

    with mpl.rc_context({"svg.fonttype": "none", "svg.hashsalt": "saucer-robot",
                         "font.family": "DejaVu Sans", "font.size": 11}):
        fig = robot_diagram(robot)
        buf = io.StringIO()
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None}, bbox_inches="tight")
    return buf.getvalue()
