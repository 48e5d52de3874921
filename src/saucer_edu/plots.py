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
    "body": "#0072B2",
    "actuator": "#D55E00",
    "trail": "#009E73",
    "mean": "#CC79A7",
    "vstar": "#E69F00",
    "inertial": "#56B4E9",
    "axis": "#999999",
    "text": "#222222",
}


def _axes(ax: Axes | None, figsize=(6.4, 4.0)) -> tuple[Figure, Axes]:
    if ax is not None:
        return ax.figure, ax
    fig = Figure(figsize=figsize, layout="constrained")
    return fig, fig.add_subplot()


def trajectory(
    traj: core.Trajectory, ax: Axes | None = None, bodies: int = 6, units: str = "dimensionless"
) -> Figure:
    """Centroid path with snapshots of the body and actuator, and the mean-velocity arrow.

    ``units`` names the length unit on the axes ("m" for SI, "dimensionless" for the paper's
    dimensionless form, the default)."""
    fig, ax = _axes(ax)
    ax.plot(traj.X, traj.Y, color=PALETTE["trail"], lw=2, label="centroid path")
    axes = traj.robot.semi_axes or (1.0, 0.5)
    for i in np.linspace(0, len(traj.t) - 1, bodies).astype(int):
        ang = np.degrees(traj.phi[i])
        ax.add_patch(
            Ellipse(
                (traj.X[i], traj.Y[i]),
                2 * axes[0],
                2 * axes[1],
                angle=ang,
                fill=False,
                ec=PALETTE["body"],
                lw=1.2,
                alpha=0.6,
            )
        )
        x, y = core.kinematics.rotate(traj.phi[i], traj.xi[i], traj.eta[i])
        ax.plot(traj.X[i] + x, traj.Y[i] + y, "o", color=PALETTE["actuator"], ms=4)
    v = traj.mean_velocity()
    L = traj.duration
    ax.annotate(
        "",
        xy=(v[0] * L, v[1] * L),
        xytext=(0, 0),
        arrowprops=dict(arrowstyle="-|>", color=PALETTE["mean"], lw=2.5),
    )
    ax.plot([], [], color=PALETTE["mean"], lw=2.5, label="mean velocity × duration")
    ax.set_aspect("equal", adjustable="datalim")
    unit = f" [{units or 'dimensionless'}]"
    ax.set_xlabel(f"X{unit}")
    ax.set_ylabel(f"Y{unit}")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return fig


def speed_vs_phi_hat(
    robot: core.Robot, gait: core.Zigzag, omega: float = 1.0, ax: Axes | None = None, phi_max: float = 4.0
) -> Figure:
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
    ax.bar(["mean |V̄*|²", "oscillatory ⟨|Ṽ*|²⟩"], [mean2, osc2], color=[PALETTE["mean"], PALETTE["vstar"]])
    ax.set_ylabel("|V|², energy per unit mass [(m/s)² in SI]")
    ax.set_title(f"ratio = {ratio:.4g}", fontsize="medium")
    return fig


def sigma_of_tau(robot: core.Robot, gait: core.Gait, omega: float = 1.0, ax: Axes | None = None) -> Figure:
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


def _arc(
    ax: Axes,
    centre,
    radius: float,
    a0: float,
    a1: float,
    color: str,
    lw: float = 1.4,
    arrow: bool = True,
    zorder: int = 4,
) -> None:
    """Circular arc from angle ``a0`` to ``a1`` [rad] with an arrow head at ``a1``."""
    t = np.linspace(a0, a1, 60)
    x = centre[0] + radius * np.cos(t)
    y = centre[1] + radius * np.sin(t)
    ax.plot(x[:-3], y[:-3], color=color, lw=lw, solid_capstyle="round", zorder=zorder)
    if arrow:
        ax.annotate(
            "",
            xy=(x[-1], y[-1]),
            xytext=(x[-4], y[-4]),
            zorder=zorder,
            arrowprops=dict(arrowstyle="-|>", color=color, lw=lw, mutation_scale=12),
        )


def _vector(ax: Axes, start, end, color: str, lw: float = 1.6, style: str = "-|>", zorder: int = 4) -> None:
    ax.annotate(
        "",
        xy=end,
        xytext=start,
        zorder=zorder,
        arrowprops=dict(arrowstyle=style, color=color, lw=lw, mutation_scale=14, shrinkA=0, shrinkB=0),
    )


def robot_diagram(
    robot: core.Robot | None = None,
    phi: float = ROBOT_DIAGRAM_STATE["phi"],
    psi: float = ROBOT_DIAGRAM_STATE["psi"],
    zeta: float = ROBOT_DIAGRAM_STATE["zeta"],
    ax: Axes | None = None,
) -> Figure:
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
    a, b = a / max(a, b), b / max(a, b)  # drawn with unit semi-major axis
    fig, ax = _axes(ax, figsize=(7.2, 4.6))
    ink, body, act = PALETTE["text"], PALETTE["body"], PALETTE["actuator"]
    rail_c, fluid, grey = PALETTE["trail"], PALETTE["inertial"], PALETTE["axis"]
    centre = np.array([0.25, 0.0])  # the centroid O' in lab coordinates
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
    ax.text(
        *(lab0 + 0.3 * (centre - lab0) + [0.02, 0.1]),
        "O′ at (X, Y)",
        color=grey,
        fontsize=9,
        rotation=np.degrees(np.arctan2(*(centre - lab0)[::-1])),
        rotation_mode="anchor",
    )
    ax.plot([centre[0], centre[0] + 1.45], [centre[1], centre[1]], ls="--", color=grey, lw=1)
    ax.text(centre[0] + 1.5, centre[1], "x", color=grey, va="center")
    # the body and its axes
    ax.add_patch(Ellipse(centre, 2 * a, 2 * b, angle=np.degrees(phi), fc="#e8f1f8", ec=body, lw=2, zorder=1))
    for e, lab, length in ((e_xi, "ξ", 1.4), (e_eta, "η", 0.9)):
        _vector(ax, centre, centre + length * e, body, lw=1.4)
        ax.text(*(centre + (length + 0.09) * e), lab, color=body, ha="center", va="center", fontsize=14)
    ax.plot(*centre, "o", color=body, ms=4, zorder=5)
    ax.text(*(centre + 0.1 * e_xi - 0.13 * e_eta), "O′", color=body, ha="center", va="center")
    _arc(ax, centre, 0.78, 0.0, phi, ink)
    ax.text(
        *(centre + 0.86 * np.array([np.cos(phi / 2), np.sin(phi / 2)])),
        "φ",
        color=ink,
        ha="left",
        va="center",
        fontsize=14,
    )
    # the rail at slope psi in the body, and the actuator on it
    e_rail = np.cos(psi) * e_xi + np.sin(psi) * e_eta
    n_rail = np.array([-e_rail[1], e_rail[0]])
    half = a * b / np.hypot(b * np.cos(psi), a * np.sin(psi))  # half-width along the rail
    ax.plot(
        *np.transpose([centre - 0.92 * half * e_rail, centre + 0.92 * half * e_rail]),
        color=rail_c,
        lw=4,
        alpha=0.55,
        solid_capstyle="round",
        zorder=2,
    )
    ax.text(
        *(centre - 0.7 * half * e_rail - 0.11 * n_rail),
        "rail",
        color=rail_c,
        fontsize=9,
        ha="center",
        va="center",
        rotation=np.degrees(phi + psi),
        rotation_mode="anchor",
    )
    _arc(ax, centre, 0.28, phi, phi + psi, rail_c)
    mid = phi + psi / 2
    ax.text(
        *(centre + 0.38 * np.array([np.cos(mid), np.sin(mid)])),
        "ψ",
        color=rail_c,
        fontsize=14,
        ha="center",
        va="center",
    )
    P = centre + zeta * half * e_rail
    ax.add_patch(plt_circle(P, 0.085, act))
    d0, d1 = centre + 0.12 * n_rail, P + 0.12 * n_rail
    _vector(ax, d0, d1, act, lw=1.2, style="|-|")
    ax.text(*(d0 + 0.72 * (d1 - d0) + 0.09 * n_rail), "ζ", color=act, ha="center", va="center", fontsize=14)
    _arc(ax, P, 0.15, phi - 1.2, phi + 2.6, act, lw=1.4)
    ax.text(
        *(P + 0.27 * np.array([np.cos(phi + 0.5), np.sin(phi + 0.5)])),
        "σ",
        color=act,
        fontsize=14,
        ha="center",
        va="center",
    )
    ax.text(
        -1.7,
        1.3,
        "actuator: mass m, inertia j, at (ξ, η) = ζ(cos ψ, sin ψ),\nspinning at σ relative to the body",
        color=act,
        fontsize=9,
        ha="left",
        va="top",
    )
    # added masses: the fluid moved with the body along each body axis
    for e, n, reach, lab in (
        (e_xi, e_eta, a, f"μ₁ = {robot.mu1 / robot.M:.3g} M"),
        (e_eta, -e_xi, b, f"μ₂ = {robot.mu2 / robot.M:.3g} M"),
    ):
        start = centre + (reach + 0.06) * e + 0.17 * n
        _vector(ax, start, start + 0.3 * e, fluid, lw=2.4, style="<|-|>")
        ax.text(
            *(start + 0.15 * e + 0.14 * n),
            lab,
            color=fluid,
            fontsize=10,
            ha="center",
            va="center",
            rotation=np.degrees(np.arctan2(e[1], e[0])) % 180
            - (180 if np.degrees(np.arctan2(e[1], e[0])) % 180 > 90 else 0),
            rotation_mode="anchor",
        )
    ax.text(
        1.9,
        -1.17,
        "body: mass M, inertia Jᵇ about O′\nfluid: added masses μ₁, μ₂ (along ξ, η), added inertia Jᶠ",
        color=grey,
        fontsize=8.5,
        ha="right",
        va="bottom",
    )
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

    with mpl.rc_context(
        {
            "svg.fonttype": "none",
            "svg.hashsalt": "saucer-robot",
            "font.family": "DejaVu Sans",
            "font.size": 11,
        }
    ):
        fig = robot_diagram(robot)
        buf = io.StringIO()
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None}, bbox_inches="tight")
    return buf.getvalue()


# ---------------------------------------------------------------------------------------
# The fluid: streamlines round the hull, one period stroke by stroke
# ---------------------------------------------------------------------------------------
def flow_field(
    flow: core.HullFlow,
    ax: Axes | None = None,
    frame: str = "lab",
    centre: tuple[float, float] = (0.0, 0.0),
    angle: float = 0.0,
    extent: float | None = None,
    n: int = 161,
    units: str = "m",
    speed_max: float | None = None,
    colorbar: bool = True,
    levels: int = 25,
) -> Figure:
    """Streamlines of the flow round the hull, on the fluid's speed in colour.

    Parameters
    ----------
    flow : HullFlow
        From :func:`saucer_edu.hull_flow`.
    frame : {"lab", "body"}
        Streamlines and speed of the fluid's velocity relative to the lab, or as seen from
        the body (for which the hull itself is a streamline).
    centre, angle : (float, float), float
        Where the body's centroid is [m] and its angle [rad]: the picture is drawn in lab axes.
    extent : float, optional
        Half-width of the picture [unit]; default 2.6 times the larger semi-axis.
    n : int
        Grid points per side.
    units : str
        Length unit for the axis labels ("m"; "" for a dimensionless robot).
    speed_max : float, optional
        Top of the colour scale [m/s]; default the grid's 98th percentile.
    """
    from matplotlib.patches import Ellipse as _Ellipse

    fig, ax = _axes(ax, figsize=(6.0, 4.6))
    a, b = flow.semi_axes
    L = 2.6 * max(a, b) if extent is None else float(extent)
    X, Y = np.meshgrid(
        np.linspace(centre[0] - L, centre[0] + L, n), np.linspace(centre[1] - L, centre[1] + L, n)
    )
    xi, eta = core.flow.to_body(X, Y, centre, angle)
    psi = flow.stream(xi, eta, frame=frame)
    u, v = flow.velocity(xi, eta, frame=frame)
    speed = np.hypot(u, v)
    top = float(np.nanpercentile(speed, 98)) if speed_max is None else float(speed_max)
    unit_v = "m/s" if units == "m" else (f"{units}/s" if units else "")
    mesh = ax.pcolormesh(
        X, Y, np.ma.masked_invalid(speed), cmap="viridis", vmin=0.0, vmax=max(top, 1e-300), shading="auto"
    )
    finite = psi[np.isfinite(psi)]
    if finite.size and np.ptp(finite) > 1e-14 * (1.0 + np.max(np.abs(finite))):
        lo, hi = np.percentile(finite, [1, 99])
        lv = np.linspace(lo, hi, levels)
        if frame == "body":  # the hull's own streamline, exactly
            on_hull = float(flow.stream(a, 0.0, frame="body"))
            lv = np.unique(np.concatenate([lv, [on_hull]]))
        ax.contour(X, Y, psi, levels=lv, colors="white", linewidths=0.8, alpha=0.9, linestyles="solid")
    ax.add_patch(
        _Ellipse(
            centre,
            2 * a,
            2 * b,
            angle=float(np.degrees(angle)),
            fc="#dddddd",
            ec=PALETTE["body"],
            lw=2,
            zorder=3,
        )
    )
    if colorbar:
        seen = "seen from the body" if frame == "body" else "in the lab"
        fig.colorbar(
            mesh, ax=ax, label=f"fluid speed {seen}" + (f" [{unit_v}]" if unit_v else ""), shrink=0.85
        )
    unit = f" [{units}]" if units else ""
    ax.set_xlabel(f"X{unit}")
    ax.set_ylabel(f"Y{unit}")
    ax.set_aspect("equal")
    ax.set_xlim(centre[0] - L, centre[0] + L)
    ax.set_ylim(centre[1] - L, centre[1] + L)
    return fig


def one_period(
    robot: core.Robot,
    gait: core.Zigzag,
    omega: float = 1.0,
    instants: int = 6,
    units: str = "m",
    fig: Figure | None = None,
) -> Figure:
    r"""One period of a rail gait stroke by stroke: small multiples and the fluid's impulse.

    Top row: at ``instants`` equally spaced phases, the body and its actuator in the lab with
    the streamlines of the flow (relative to the lab) on its speed; middle row: the point on
    the shape-space loop :math:`(\varphi, \zeta)`; bottom: the fluid's impulse computed from the
    flow (:func:`saucer_edu.flow_along`), its mean over the period and
    :math:`-(M+m)\overline{\mathbf V}_*`.
    """
    if instants < 4:
        raise ValueError(f"instants must be at least 4, got {instants!r}")
    per = 24 * instants
    tr = core.exact_trajectory(robot, gait, omega, periods=1, samples=per + 1)
    fs = core.flow_along(tr, 0.0, 0.0)
    a, b = fs.hull.semi_axes
    loop = core.shape_loop(gait)
    idx = np.arange(instants) * (per // instants)
    speeds = []
    for i in idx:
        ub, vb = core.kinematics.rotate(-tr.phi[i], tr.U[i], tr.V[i])
        speeds.append(np.hypot(ub, vb) + abs(tr.Omega[i]) * max(a, b))
    top = 0.6 * float(max(speeds))
    fig = fig or Figure(figsize=(2.3 * instants, 7.6), layout="constrained")
    gs = fig.add_gridspec(3, instants, height_ratios=[1.15, 0.8, 0.9])
    cx, cy = 0.5 * (tr.X.min() + tr.X.max()), 0.5 * (tr.Y.min() + tr.Y.max())
    L = 1.6 * max(a, b) + 0.5 * max(np.ptp(tr.X), np.ptp(tr.Y))
    unit = f" [{units}]" if units else ""
    for j, i in enumerate(idx):
        ax = fig.add_subplot(gs[0, j])
        ub, vb = core.kinematics.rotate(-tr.phi[i], tr.U[i], tr.V[i])
        fl = core.hull_flow(robot, ub, vb, tr.Omega[i])
        flow_field(
            fl,
            ax=ax,
            centre=(tr.X[i], tr.Y[i]),
            angle=tr.phi[i],
            extent=L,
            n=121,
            units=units,
            speed_max=top,
            colorbar=False,
            levels=15,
        )
        ax.set_xlim(cx - L, cx + L)
        ax.set_ylim(cy - L, cy + L)
        # the rail and the actuator
        c, s = np.cos(gait.psi), np.sin(gait.psi)
        z = np.array([loop.zeta.min(), loop.zeta.max()])
        rx, ry = core.flow.to_lab(z * c, z * s, (tr.X[i], tr.Y[i]), tr.phi[i])
        ax.plot(rx, ry, color=PALETTE["axis"], lw=1.5, zorder=4)
        x, y = core.flow.to_lab(tr.xi[i], tr.eta[i], (tr.X[i], tr.Y[i]), tr.phi[i])
        ax.plot([x], [y], "o", color=PALETTE["actuator"], ms=7, mec="white", zorder=5)
        ax.plot(tr.X[: i + 1], tr.Y[: i + 1], color=PALETTE["trail"], lw=1.5, zorder=4)
        ax.set_title(f"t = {j}/{instants} of a period", fontsize="small")
        ax.set_xlabel(f"X{unit}", fontsize="small")
        ax.set_ylabel(f"Y{unit}", fontsize="small")
        ax.tick_params(labelsize="x-small")
        sx = fig.add_subplot(gs[1, j])
        sx.plot(loop.phi, loop.zeta, color=PALETTE["axis"], lw=1.5)
        k = int(round(tr.tau[i] / (2 * np.pi) * (loop.tau.size - 1)))
        sx.plot([loop.phi[k]], [loop.zeta[k]], "o", color=PALETTE["actuator"], ms=7)
        sx.set_xlabel("φ [rad]", fontsize="small")
        sx.set_ylabel(f"ζ{unit}", fontsize="small")
        sx.tick_params(labelsize="x-small")
        sx.grid(alpha=0.3)
    ix = fig.add_subplot(gs[2, :])
    p = tr.tau / (2 * np.pi)
    mean = np.mean(fs.impulse[:-1], axis=0)
    target = -(robot.M + robot.m) * gait.mean_velocity(robot, omega)
    for k, (name, col) in enumerate((("X", PALETTE["body"]), ("Y", PALETTE["actuator"]))):
        ix.plot(p, fs.impulse[:, k], color=col, lw=2, label=f"fluid impulse, {name} (from the flow)")
        ix.axhline(mean[k], color=col, ls=":", lw=1.5, label=f"its mean, {name}")
        ix.plot([0, 1], [target[k]] * 2, color=col, ls=(0, (6, 4)), lw=1, label=f"−(M+m)V̄, {name}")
    for i in idx:
        ix.axvline(p[i], color=PALETTE["axis"], lw=0.8)
    unit_i = " [kg/s per m of span]" if units == "m" else ""
    ix.set_xlabel("τ/2π (one period) [dimensionless]")
    ix.set_ylabel(f"fluid impulse{unit_i}")
    ix.grid(alpha=0.3)
    ix.legend(fontsize="x-small", ncol=3, loc="best")
    fig.colorbar(
        ax.collections[0],
        ax=fig.axes[::2][:instants],
        shrink=0.8,
        label="fluid speed in the lab" + (f" [{units}/s]" if units else ""),
    )
    return fig


def tracers(paths: core.TracerPaths, ax: Axes | None = None, units: str = "m") -> Figure:
    """Tracer paths in the lab over the simulated motion, the body at the start and the end."""
    from matplotlib.patches import Ellipse as _Ellipse

    fig, ax = _axes(ax, figsize=(6.4, 4.6))
    tr = paths.trajectory
    a, b = paths.hull.semi_axes
    for k, i in enumerate((0, tr.t.size - 1)):
        ax.add_patch(
            _Ellipse(
                (tr.X[i], tr.Y[i]),
                2 * a,
                2 * b,
                angle=float(np.degrees(tr.phi[i])),
                fill=False,
                ec=PALETTE["body"],
                lw=1.5,
                ls="--" if k == 0 else "-",
            )
        )
    ax.plot(paths.X, paths.Y, color=PALETTE["inertial"], lw=0.9)
    ax.plot(paths.X[0], paths.Y[0], "o", color=PALETTE["text"], ms=3, label="tracers at the start")
    ax.plot(paths.X[-1], paths.Y[-1], "o", color=PALETTE["actuator"], ms=3, label="at the end")
    ax.plot(tr.X, tr.Y, color=PALETTE["trail"], lw=2, label="body's centroid")
    unit = f" [{units}]" if units else ""
    ax.set_xlabel(f"X{unit}")
    ax.set_ylabel(f"Y{unit}")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small", loc="best")
    return fig
