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
               units: str = "") -> Figure:
    """Centroid path with snapshots of the body and actuator, and the mean-velocity arrow."""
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
    unit = f" [{units}]" if units else ""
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
    ax.set_ylabel("mean speed")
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
    ax.set_ylabel("energy per unit mass")
    ax.set_title(f"ratio = {ratio:.4g}", fontsize="medium")
    return fig


def sigma_of_tau(robot: core.Robot, gait: core.Gait, omega: float = 1.0,
                 ax: Axes | None = None) -> Figure:
    """The actuator spin σ(τ) the gait requires over one period."""
    fig, ax = _axes(ax, figsize=(5.0, 3.0))
    tau = np.linspace(0, 2 * np.pi, 400)
    ax.plot(tau, gait.sigma(robot, tau, omega), color=PALETTE["actuator"], lw=2)
    ax.set_xlabel("τ = ωt [rad]")
    ax.set_ylabel("σ [rad/s]")
    ax.set_xticks(np.pi * np.arange(0, 2.01, 0.5), ["0", "π/2", "π", "3π/2", "2π"])
    ax.grid(alpha=0.3)
    return fig
