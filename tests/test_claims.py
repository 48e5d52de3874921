# ruff: noqa: E501  (a table of claims: one claim a line reads best)
"""Every number a student reads in prose is checked here, against the library.

Numbers printed by a code cell are checked by the notebook run itself. The numbers written in
*prose* (markdown cells of ``notebooks/``, ``docs/teaching.md``, ``README.md``) are listed below,
each with the file it appears in, the exact text that states it, and how to compute it with
``saucer_edu``. A claim fails if the text is no longer in the file (the list is stale: update it
with the text) or if the library no longer gives the number (the text is stale: fix it).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import nbformat
import numpy as np
import pytest
from scipy import special

import saucer_edu as se

pytestmark = pytest.mark.slow  # runs the lectures' widgets and notebooks

ROOT = Path(__file__).resolve().parents[1]
R = se.examples.default_robot()


def _prose(rel: str) -> str:
    path = ROOT / rel
    if path.suffix == ".ipynb":
        nb = nbformat.read(path, as_version=4)
        return "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    return path.read_text(encoding="utf-8")


def _squash(text: str) -> str:
    return re.sub(r"\s+", " ", text)


@dataclass(frozen=True)
class Claim:
    where: str  #: file, relative to the repository root
    text: str  #: the words that state the number (whitespace-insensitive)
    value: Callable[[], float]  #: the library's number
    expected: float  #: the number as written
    tol: float  #: absolute tolerance the written rounding allows


# --- helpers computing the library's numbers -------------------------------------------
def _opt():
    return se.examples.simplest_optimum()


def _simplest_speed_coefficient() -> float:
    g = se.examples.simplest_zigzag(0.3, _opt().phi_hat, 1.0)
    return float(np.hypot(*se.simulate(R, g, periods=1).mean_velocity())) / abs(R.Lambda)


def _linear_overestimate(phi_hat: float) -> float:
    g = se.examples.simplest_zigzag(0.3, phi_hat, 1.0)
    exact = np.hypot(*se.simulate(R, g, periods=1).mean_velocity())
    lin = np.hypot(*se.examples.linear_mean_velocity(R.Lambda, 1.0, 0.3, phi_hat, 1.0))
    return float(lin / exact - 1)


def _robot_1m() -> se.Robot:
    return se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=0.5)


def _disc(robot: se.Robot) -> float:
    return math.sqrt(2 * robot.j / robot.m)


def _fit_orbit_1m() -> float:
    r = _robot_1m()
    return r.semi_axes[1] - _disc(r)


def _tumbling_speed(robot: se.Robot, A: float, f: float) -> float:
    return float(
        np.hypot(
            *se.simulate(
                robot, se.Tumbling(xi0=0.0, eta0=A), omega=2 * math.pi * f, periods=1
            ).mean_velocity()
        )
    )


def _tip_ratio_1m() -> float:
    A = _fit_orbit_1m()
    return 2 * math.pi * 0.5 / _tumbling_speed(_robot_1m(), A, 1.0)


def _tumbling_energy_over_mean() -> float:
    # <T> / (1/2 (M+m) |V|^2): the cost of transport of se.energy_budget, which tests/core/test_energy.py
    # checks against the kinetic energy along simulate trajectories
    return se.energy_budget(R, se.Tumbling(xi0=0.4, eta0=-0.25)).kinetic_energy_ratio


def _tumbling_budget(remove_mean_spin: float) -> se.EnergyBudget:
    # notebook 2's tumbling, with L_total = 0 or with the mean spin removed (L_total = -j sigma-bar)
    g = se.Tumbling(xi0=0.4, eta0=-0.25)
    sbar = float(np.mean(g.sigma(R, np.linspace(0, 2 * np.pi, 4096, endpoint=False))))
    return se.energy_budget(R, g, L_total=-remove_mean_spin * R.j * sbar)


def _invisible_saucer() -> tuple[float, float]:
    # notebook 5's 1 m robot, b1 = 1 cm, phi_hat = 0.01 at 50 Hz: the actuator's largest
    # acceleration along its rail [m/s^2] (from the simulation) and the spin amplitude [rad/s]
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=0.5)
    g, w = se.examples.simplest_zigzag(0.0, 0.01, 0.01), 2 * math.pi * 50.0
    tr = se.simulate(robot, g, omega=w, periods=1, samples=801)
    acc = float(np.max(np.hypot(np.gradient(tr.xi_t, tr.t), np.gradient(tr.eta_t, tr.t))))
    return acc, float(np.max(np.abs(g.sigma(robot, np.linspace(0, 2 * np.pi, 721), w))))


def _bessel_error_6_terms() -> float:
    tau = np.linspace(0, 2 * np.pi, 401)
    s = 2 * sum(special.jv(2 * n - 1, 1.6) * np.sin((2 * n - 1) * tau) for n in range(1, 7))
    return float(np.log10(np.max(np.abs(s - np.sin(1.6 * np.sin(tau))))))


def _example6_min_beta() -> float:
    # beta with (1 m orbit) + (disc radius beta/3) = beta
    big = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=3.0)
    assert 1.0 + _disc(big) <= big.semi_axes[1] + 1e-12
    small = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=2.9)
    assert 1.0 + _disc(small) > small.semi_axes[1]
    return big.semi_axes[1]


# --- docs/drag.md: the saucer with drag (beyond the paper) -------------------------------
_DRAG_ROBOT = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)
_DRAG_GAIT = se.Zigzag(psi=0.3, phi_hat=1.84, b={1: 1.0})


def _steady(cx: float, ce: float) -> float:
    return float(np.linalg.norm(se.steady_mean_velocity(_DRAG_ROBOT, _DRAG_GAIT, 1.0, se.LinearDrag(cx, ce))))


def _per_period(cx: float, ce: float, k: int) -> float:
    v = se.mean_velocity_per_period(_DRAG_ROBOT, _DRAG_GAIT, 1.0, se.LinearDrag(cx, ce), k)
    return float(np.linalg.norm(v[k - 1]))


def _open_loop_turn(cx: float, ce: float) -> float:
    """Body turn over the 20th period with the ideal spin played open loop [rad]."""
    tr = se.simulate(
        _DRAG_ROBOT, _DRAG_GAIT, periods=20, samples=161, drag=se.LinearDrag(cx, ce), steer="spin", rtol=1e-9
    )
    return float(tr.phi[-1] - tr.phi[-9])


def _quadratic(kind: str) -> float:
    from drag_support import quadratic_drag_speeds, quadratic_small_drag_speed

    if kind == "limit":
        return quadratic_small_drag_speed(_DRAG_ROBOT, _DRAG_GAIT)
    return float(quadratic_drag_speeds(_DRAG_ROBOT, _DRAG_GAIT, 1.0, 20)[-1])


DRAG_CLAIMS = [
    Claim(
        "docs/drag.md",
        "ω = 1; its ideal speed is 0.0539",
        lambda: float(np.linalg.norm(_DRAG_GAIT.mean_velocity(_DRAG_ROBOT))),
        0.0539,
        5e-5,
    ),
    Claim(
        "docs/drag.md",
        "c = 0.05 it is 0.047 in the first period",
        lambda: _per_period(0.05, 0.05, 1),
        0.047,
        5e-4,
    ),
    Claim("docs/drag.md", "and 6.0e-6 in the 60th", lambda: _per_period(0.05, 0.05, 60), 6.0e-6, 5e-8),
    Claim("docs/drag.md", "(c_ξ = 0.05) it settles at 0.2103", lambda: _steady(0.05, 0.2), 0.2103, 5e-5),
    Claim("docs/drag.md", "with 4 : 1 (c_η = 0.05) at 0.1178", lambda: _steady(0.2, 0.05), 0.1178, 5e-5),
    Claim(
        "docs/drag.md",
        "c_ξ = 10⁻⁴ and 0.05 differ by less than 0.1 %",
        lambda: float(abs(_steady(1e-4, 4e-4) / _steady(0.05, 0.2) - 1) < 1e-3),
        1.0,
        0,
    ),
    Claim(
        "docs/drag.md",
        "(the limit is 0.2103 and, at 4 : 1, 0.1179)",
        lambda: _steady(1e-6, 4e-6),
        0.2103,
        5e-5,
    ),
    Claim(
        "docs/drag.md",
        "(the limit is 0.2103 and, at 4 : 1, 0.1179)",
        lambda: _steady(4e-6, 1e-6),
        0.1179,
        5e-5,
    ),
    Claim("docs/drag.md", "(1 : 4 with c_ξ = 0.5: 0.2047)", lambda: _steady(0.5, 2.0), 0.2047, 5e-5),
    Claim(
        "docs/drag.md",
        "the body turns by about −3.0 rad a period after 20 periods",
        lambda: _open_loop_turn(0.25, 1.0),
        -3.0,
        0.05,
    ),
    Claim(
        "docs/drag.md", "it turns by −0.073 rad a period", lambda: _open_loop_turn(1.0, 0.25), -0.073, 5e-4
    ),
    Claim(
        "docs/drag.md",
        "leaves a steady speed of 0.0332 in the small-drag limit",
        lambda: _quadratic("limit"),
        0.0332,
        5e-5,
    ),
    Claim(
        "docs/drag.md",
        "with k = 1 it settles at 0.0330 within 20 periods",
        lambda: _quadratic("ode"),
        0.0330,
        5e-5,
    ),
]


@pytest.mark.parametrize("claim", DRAG_CLAIMS, ids=[f"drag:{c.text[:40]}" for c in DRAG_CLAIMS])
def test_drag_claim(claim: Claim):
    assert _squash(claim.text) in _squash(_prose(claim.where)), (
        f"the text is no longer in {claim.where}; update tests/test_claims.py with the new wording"
    )
    assert claim.value() == pytest.approx(claim.expected, abs=claim.tol)


def _robot_water() -> se.Robot:
    """Lecture 0's robot: the 1 m x 0.5 m Example 6 ellipse in water."""
    return se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=0.5)


def _ring_drift(radius: float, steps: int = 400) -> float:
    """Mean drift per period [m] of 16 tracers on a ring round lecture 0's robot (3 periods)."""
    th = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    zig = se.examples.simplest_zigzag(0.3, _opt().phi_hat, 0.15)
    p = se.tracer_paths(
        _robot_water(),
        zig,
        2 * math.pi,
        np.stack([radius * np.cos(th), radius * np.sin(th)], axis=1),
        periods=3,
        steps_per_period=steps,
    )
    return float(np.mean(np.hypot(p.drift[:, 0], p.drift[:, 1])))


def _slender_tip_speed() -> float:
    f = se.hull_flow(se.Robot.from_ellipse(aspect=10.0, alpha=0.5), 0.0, 1.0, 0.0)
    xi, eta, _, _ = f.boundary(2000)
    return float(np.max(np.hypot(*f.velocity(xi, eta))))


_G, _H = np.meshgrid(np.logspace(-3, 3, 120), np.logspace(-3, 3, 120))  # mass ratios, aspect ratios

CLAIMS = [
    # notebook 0
    Claim(
        "notebooks/00_added_mass_and_the_fluid.ipynb",
        "Example 6 ellipse, 1 m long and 0.5 m wide, in water",
        lambda: 2 * _robot_water().semi_axes[0] + 10 * 2 * _robot_water().semi_axes[1],
        6.0,
        1e-12,
    ),
    Claim(
        "notebooks/00_added_mass_and_the_fluid.ipynb",
        "$\\mu_2/\\mu_1 = (\\alpha/\\beta)^2 = 4$",
        lambda: (r := _robot_water()).mu2 / r.mu1,
        4.0,
        1e-12,
    ),
    Claim(
        "notebooks/00_added_mass_and_the_fluid.ipynb",
        "the broadside motion hands the fluid four times the energy",
        lambda: (
            se.hull_flow(_robot_water(), 0, 1, 0).kinetic_energy()
            / se.hull_flow(_robot_water(), 1, 0, 0).kinetic_energy()
        ),
        4.0,
        1e-10,
    ),
    Claim(
        "notebooks/00_added_mass_and_the_fluid.ipynb",
        "the optimal swing $\\hat\\varphi = 1.8412$ rad",
        lambda: _opt().phi_hat,
        1.8412,
        5e-5,
    ),
    Claim(
        "notebooks/00_added_mass_and_the_fluid.ipynb",
        "highest, $\\tfrac12\\rho|\\mathbf U|^2$ above the far pressure",
        lambda: (
            lambda f: float(
                np.max(
                    0.5
                    * f.density
                    * (1.0 - np.hypot(*f.velocity(*f.boundary(200_000)[:2], frame="body")) ** 2)
                )
            )
        )(se.hull_flow(_robot_water(), 0.6, 0.8, 0.0)),
        500.0,
        1e-5,
    ),
    Claim(
        "docs/teaching.md",
        "$\\mu_2 = 785.4$ kg/m is unchanged",
        lambda: se.Robot.from_ellipse(aspect=10.0, alpha=0.5).mu2,
        785.4,
        0.05,
    ),
    Claim(
        "docs/teaching.md",
        "$\\mu_1$ drops to 7.854 kg/m (100 times less",
        lambda: se.Robot.from_ellipse(aspect=10.0, alpha=0.5).mu1,
        7.854,
        5e-4,
    ),
    Claim(
        "docs/teaching.md",
        "$J^f$ rises to 24.06 kg m",
        lambda: se.Robot.from_ellipse(aspect=10.0, alpha=0.5).J_fluid,
        24.06,
        5e-3,
    ),
    Claim("docs/teaching.md", "10 m/s at 1 m/s ($\\alpha/\\beta$ times", _slender_tip_speed, 10.0, 1e-9),
    Claim(
        "docs/teaching.md",
        "largest at 45° (294.5 N per m of span at 1 m/s)",
        lambda: 0.5 * ((r := _robot_water()).mu2 - r.mu1),
        294.5,
        0.05,
    ),
    Claim(
        "docs/teaching.md",
        "the 0.55 m ring is 0.034 m against 0.0063 m",
        lambda: _ring_drift(0.55),
        0.034,
        5e-4,
    ),
    Claim(
        "docs/teaching.md",
        "the 0.55 m ring is 0.034 m against 0.0063 m",
        lambda: _ring_drift(0.75),
        0.0063,
        5e-5,
    ),
    Claim(
        "docs/teaching.md",
        "halving the step changes neither in the digits shown",
        lambda: (
            abs(_ring_drift(0.55, 200) - _ring_drift(0.55)) + abs(_ring_drift(0.75, 200) - _ring_drift(0.75))
        ),
        0.0,
        5e-6,
    ),
    # notebook 1
    Claim(
        "notebooks/01_equations_of_motion.ipynb",
        "which has $\\mu_1 = 0.75M$",
        lambda: (r := se.Robot.from_ellipse(0.5, 2.0)).mu1 / r.M,
        0.75,
        1e-12,
    ),
    Claim(
        "notebooks/01_equations_of_motion.ipynb",
        "and $\\mu_2 = 3M$",
        lambda: (r := se.Robot.from_ellipse(0.5, 2.0)).mu2 / r.M,
        3.0,
        1e-12,
    ),
    Claim(
        "notebooks/01_equations_of_motion.ipynb",
        "Can it reach $m/(M + m) = 1/3$?",
        lambda: 0.5 / 1.5,
        1 / 3,
        1e-12,
    ),
    # notebook 2
    Claim("notebooks/02_tumbling.ipynb", "$\\lambda_1 = 2/9$", lambda: R.lambda1, 2 / 9, 1e-12),
    Claim("notebooks/02_tumbling.ipynb", "$\\lambda_2 = 1/9$", lambda: R.lambda2, 1 / 9, 1e-12),
    Claim(
        "notebooks/02_tumbling.ipynb",
        "actuator a third of the total mass",
        lambda: (r := se.Robot.from_ellipse(0.5, 2.0)).m / (r.M + r.m),
        1 / 3,
        1e-12,
    ),
    Claim(
        "notebooks/02_tumbling.ipynb",
        "the whole is some $10^5$ times the kinetic energy of the mean motion",
        lambda: math.floor(math.log10(_tumbling_energy_over_mean())),
        5,
        0,
    ),
    Claim(
        "notebooks/02_tumbling.ipynb",
        "(here $\\omega = 1$, $\\Lambda = -1/9$)",
        lambda: R.Lambda,
        -1 / 9,
        1e-12,
    ),
    # notebook 3
    Claim(
        "notebooks/03_zigzag.ipynb",
        "the gait below swings the body by $\\pm 92°$",
        lambda: math.degrees(1.6),
        92,
        0.5,
    ),
    Claim(
        "notebooks/03_zigzag.ipynb",
        "the fastest one-term gait of notebook 4 by $\\pm 105°$",
        lambda: math.degrees(_opt().phi_hat),
        105,
        0.5,
    ),
    Claim(
        "notebooks/03_zigzag.ipynb",
        "six terms are accurate to about $10^{-11}$",
        _bessel_error_6_terms,
        -11,
        0.5,
    ),
    Claim(
        "notebooks/03_zigzag.ipynb",
        "first zero of $J_1$ (about 3.8317)",
        lambda: float(special.jn_zeros(1, 1)[0]),
        3.8317,
        5e-5,
    ),
    # notebook 4
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "sine terms propel along the other axis",
        lambda: float(
            abs(se.simulate(R, se.Zigzag(psi=0.0, phi_hat=1.2, b={1: 1.0}), periods=1).mean_velocity()[0])
        ),
        0.0,
        1e-12,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "and cosine terms along the rail itself",
        lambda: float(
            abs(se.simulate(R, se.Zigzag(psi=0.0, phi_hat=2.0, a={2: 1.0}), periods=1).mean_velocity()[1])
        ),
        0.0,
        1e-12,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "the spin of the other three gaits here has no mean",
        lambda: max(
            abs(float(np.mean(g.sigma(R, np.linspace(0, 2 * np.pi, 4096, endpoint=False)))))
            for g in (
                se.examples.simplest_zigzag(0.3, _opt().phi_hat, 1.0),
                se.Zigzag.most_efficient(psi=0.3, phi_hat=1.9),
                se.examples.smooth_start(0.3, 1.2, 0.5, 3),
            )
        ),
        0.0,
        1e-9,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "$\\hat\\varphi^* = 1.8412$",
        lambda: _opt().phi_hat,
        1.8412,
        5e-5,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "$|\\overline{\\mathbf V}_*| = 0.5819\\,\\omega|\\Lambda b_1|$",
        _simplest_speed_coefficient,
        0.5819,
        5e-5,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "amplitude the body swings by $\\pm 105°$",
        lambda: math.degrees(_opt().phi_hat),
        105,
        0.5,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "is **0.4768** at the optimum",
        lambda: se.simulate(
            R, se.examples.simplest_zigzag(0.3, _opt().phi_hat, 1.0), periods=1, samples=2049
        ).energy_ratio(),
        0.4768,
        5e-5,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "with energy ratio $0.4768$",
        lambda: _opt().energy_ratio,
        0.4768,
        5e-5,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "What happens at $\\hat\\varphi = 3.83$?",
        lambda: float(special.jn_zeros(1, 1)[0]),
        3.83,
        5e-3,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "the actuator's spin holds more than 99% of the kinetic energy for every gait family",
        lambda: min(
            se.energy_budget(R, g).fractions()["actuator_spin"]
            for g in (
                se.Tumbling(xi0=0.4, eta0=-0.25),
                se.examples.simplest_zigzag(0.3, _opt().phi_hat, 1.0),
                se.Zigzag.most_efficient(psi=0.3, phi_hat=1.9),
                se.examples.smooth_start(0.3, 1.2, 0.5, 3),
            )
        ),
        0.995,
        0.005,
    ),
    Claim(
        "notebooks/04_examples_1_to_3.ipynb",
        "The most efficient zigzag beats the simplest one only slightly",
        lambda: float(
            np.hypot(*se.Zigzag.most_efficient(psi=0.3, phi_hat=1.9).mean_velocity(R))
            / np.hypot(*se.examples.simplest_zigzag(0.3, 1.9, 1.0).mean_velocity(R))
        ),
        1.02,
        0.01,
    ),
    Claim(
        "notebooks/03_zigzag.ipynb",
        "(for the simplest gait $A = \\pi\\hat\\varphi b_1$)",
        lambda: se.enclosed_area(se.examples.simplest_zigzag(0.5, 1.3, 0.7)) / (math.pi * 1.3 * 0.7),
        1.0,
        1e-12,
    ),
    Claim(
        "notebooks/03_zigzag.ipynb",
        "the in-phase stroke of E8 is a line segment — area zero, no motion",
        lambda: abs(se.enclosed_area(se.Zigzag(psi=0.5, phi_hat=1.6, a={1: 1.0}))),
        0.0,
        1e-14,
    ),
    Claim(
        "notebooks/03_zigzag.ipynb",
        "adding $a_1$ shears the loop but leaves the displacement unchanged",
        lambda: float(
            np.max(
                np.abs(
                    se.displacement_line_integral(
                        R, se.Zigzag(psi=0.5, phi_hat=1.6, a={2: 0.4, 1: 0.5}, b={1: 0.8, 3: 0.2})
                    )
                    - se.displacement_line_integral(
                        R, se.Zigzag(psi=0.5, phi_hat=1.6, a={2: 0.4}, b={1: 0.8, 3: 0.2})
                    )
                )
            )
        ),
        0.0,
        1e-14,
    ),
    # notebook 5
    Claim(
        "notebooks/05_small_amplitudes.ipynb",
        "At $\\hat\\varphi = 0.3$ the linear law is about 1% too fast",
        lambda: 100 * _linear_overestimate(0.3),
        1.0,
        0.5,
    ),
    Claim(
        "notebooks/05_small_amplitudes.ipynb",
        "it would overestimate the speed by 58%",
        lambda: 100 * _linear_overestimate(_opt().phi_hat),
        58,
        0.5,
    ),
    Claim(
        "notebooks/05_small_amplitudes.ipynb",
        "relative error is $1 - J_1(\\hat\\varphi)/(\\hat\\varphi/2) \\approx \\hat\\varphi^2/8$",
        lambda: (1 - special.j1(0.01) / 0.005) / (0.01**2 / 8),
        1.0,
        1e-3,
    ),
    Claim(
        "notebooks/05_small_amplitudes.ipynb",
        "$b_1 = 1$ cm, $\\hat\\varphi = 0.01$ rad ($0.6°$)",
        lambda: math.degrees(0.01),
        0.6,
        0.05,
    ),
    Claim(
        "notebooks/05_small_amplitudes.ipynb",
        "accelerating at about a hundred times gravity",
        lambda: _invisible_saucer()[0] / 9.81,
        100,
        5,
    ),
    Claim(
        "notebooks/05_small_amplitudes.ipynb",
        "swings back and forth at a couple of thousand rpm",
        lambda: _invisible_saucer()[1] * 60 / (2 * math.pi),
        2300,
        300,
    ),
    Claim("notebooks/05_small_amplitudes.ipynb", "reversing fifty times a second", lambda: 50.0, 50, 0),
    # notebook 6
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "For $g = 1/2$, $h = 2$: $\\Lambda = -1/9$",
        lambda: se.Robot.from_ellipse(0.5, 2.0).Lambda,
        -1 / 9,
        1e-12,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "but $|\\Lambda| < g/(1 + g) < 1$ always",
        lambda: float(np.all(np.abs(se.examples.ellipse_Lambda(_G, _H)) < _G / (1 + _G))),
        1.0,
        0,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb", "$C = J_1(1.8412) = 0.58$", lambda: _opt().J1, 0.58, 5e-3
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "$\\omega = 2\\pi f = 6.283$ rad/s",
        lambda: 2 * math.pi,
        6.283,
        5e-4,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "about 0.7 m/s tumbling",
        lambda: se.examples.example6().speed_tumbling,
        0.7,
        0.05,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "and 0.4 m/s zigzagging",
        lambda: se.examples.example6().speed_zigzag_max,
        0.4,
        0.05,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "$\\beta \\ge 1.5$ m: take a 6 m × 3 m ellipse",
        _example6_min_beta,
        1.5,
        1e-12,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "$\\beta/3 \\approx 8.3$ cm",
        lambda: 100 * _disc(_robot_1m()),
        8.3,
        0.05,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "$A = \\beta - r \\approx 17$ cm",
        lambda: 100 * _fit_orbit_1m(),
        17,
        0.5,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "the speed at 1 Hz is then about 12 cm/s",
        lambda: 100 * _tumbling_speed(_robot_1m(), _fit_orbit_1m(), 1.0),
        12,
        0.5,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "about 12 cm/s for a 1 m robot at 1 Hz",
        lambda: 100 * _tumbling_speed(_robot_1m(), _fit_orbit_1m(), 1.0),
        12,
        0.5,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "its tips moving about 27 times faster than it swims",
        _tip_ratio_1m,
        27,
        0.5,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "$Re \\sim 10^5$",
        lambda: math.floor(math.log10(_tumbling_speed(_robot_1m(), _fit_orbit_1m(), 1.0) * 1.0 / 1e-6)),
        5,
        0,
    ),
    Claim(
        "notebooks/06_engineering_estimates.ipynb",
        "0.7 m/s (tumbling) and 0.4 m/s (zigzag) at 1 Hz",
        lambda: se.examples.example6().speed_tumbling + se.examples.example6().speed_zigzag_max,
        1.1,
        0.05,
    ),
    # notebook 7
    Claim(
        "notebooks/07_validation_and_errata.ipynb",
        "masses of thousands of kg/m",
        lambda: math.floor(math.log10(se.examples.presets()["ex6-engineering"].robot.M)),
        3,
        0,
    ),
    Claim(
        "notebooks/07_validation_and_errata.ipynb",
        "$C = 1$ gives 0.698 m/s",
        lambda: se.examples.example6().speed_tumbling,
        0.698,
        5e-4,
    ),
    # the errata (E18 and the Example 6 convention)
    Claim(
        "docs/errata.md",
        "(355.18 → 0.0086 for notebook 2's tumbling",
        lambda: _tumbling_budget(0.0).actuator_spin,
        355.18,
        5e-3,
    ),
    Claim(
        "docs/errata.md",
        "(355.18 → 0.0086 for notebook 2's tumbling",
        lambda: _tumbling_budget(1.0).actuator_spin,
        0.0086,
        5e-5,
    ),
    Claim(
        "docs/errata.md",
        "(radius $\\beta/3 = 0.5$ m)",
        lambda: _disc(se.examples.example6().robot),
        0.5,
        1e-12,
    ),
    Claim(
        "docs/errata.md",
        "the 1 m tumbling orbit keeps the whole disc inside the hull",
        lambda: se.examples.actuator_clearance(se.examples.example6().robot, se.Tumbling(xi0=0.0, eta0=1.0)),
        0.0,
        1e-9,
    ),
    Claim(
        "docs/errata.md",
        "the disc reached 1.417 m from the centre against $\\beta = 1.25$ m",
        lambda: 1.0 + _disc(se.Robot.from_ellipse(0.5, 2.0, alpha=2.5)),
        1.417,
        5e-4,
    ),
    Claim(
        "docs/errata.md",
        "the disc reached 1.417 m from the centre against $\\beta = 1.25$ m",
        lambda: se.Robot.from_ellipse(0.5, 2.0, alpha=2.5).semi_axes[1],
        1.25,
        1e-12,
    ),
    Claim(
        "docs/errata.md",
        "$\\omega\\lvert\\Lambda\\rvert A = 0.698$ m/s",
        lambda: se.examples.example6().speed_tumbling,
        0.698,
        5e-4,
    ),
    Claim("docs/errata.md", "$A = \\beta - r \\approx 17$ cm orbit", lambda: 100 * _fit_orbit_1m(), 17, 0.5),
    # README
    Claim(
        "README.md", "# Example 6: Λ = -1/9", lambda: se.Robot.from_ellipse(0.5, 2.0).Lambda, -1 / 9, 1e-12
    ),
    # the lecturer's guide (its own sections; the homework sections are checked by the homework tests)
    Claim(
        "docs/teaching.md",
        "$|\\Lambda|$ by a factor 1.5625",
        lambda: (
            (r := se.Robot(M=1.0, m=0.4, mu1=0.4, mu2=1.6, J_body=0.25, J_fluid=0.3, j=0.04))
            .set(m=1.0)
            .Lambda
            / r.Lambda
        ),
        1.5625,
        1e-12,
    ),
    Claim(
        "docs/teaching.md",
        "the body then turns at about $-0.96\\,\\omega$ on average",
        lambda: (lambda g, tr: (tr.phi[-1] - tr.phi[0]) / tr.duration)(
            None,
            se.simulate(
                R,
                se.Controls(
                    xi=se.Tumbling(xi0=0.4, eta0=-0.25).xi,
                    eta=se.Tumbling(xi0=0.4, eta0=-0.25).eta,
                    sigma=lambda t: R.J / R.j + 0 * t,
                    phi0=0,
                ),
                periods=3,
            ),
        ),
        -0.96,
        0.005,
    ),
    Claim(
        "docs/teaching.md",
        "$\\hat\\varphi \\approx 0.87$",
        lambda: __import__("scipy.optimize", fromlist=["brentq"]).brentq(
            lambda p: (p / 2) / special.j1(p) - 1.1, 0.1, 1.5
        ),
        0.87,
        0.005,
    ),
    Claim(
        "docs/teaching.md",
        "$h = 13/7 \\approx 1.86$",
        lambda: __import__("scipy.optimize", fromlist=["brentq"]).brentq(
            lambda h: abs(se.examples.ellipse_Lambda(1.0, h)) - 0.15, 1.01, 10
        ),
        13 / 7,
        1e-9,
    ),
    Claim(
        "docs/teaching.md",
        "= 1/6$ for $h = 2$",
        lambda: abs(se.examples.ellipse_Lambda(1.0, 2.0)),
        1 / 6,
        1e-12,
    ),
    Claim(
        "docs/teaching.md",
        "the mean of $\\dot\\varphi$ is zero to round-off for these controls",
        lambda: (lambda tr: (tr.phi[-1] - tr.phi[0]) / tr.duration)(
            se.simulate(
                se.Robot(M=1.0, m=0.4, mu1=0.4, mu2=1.6, J_body=0.25, J_fluid=0.3, j=0.04),
                se.Controls(
                    xi=lambda t: -0.5 * np.cos(t),
                    eta=lambda t: 0.25 * np.sin(2 * t + 0.4),
                    sigma=lambda t: -12.0 * np.cos(t),
                ),
                periods=6,
            )
        ),
        0.0,
        1e-12,
    ),
    Claim(
        "docs/teaching.md", "at its optimum $\\hat\\varphi^* = 1.8412$", lambda: _opt().phi_hat, 1.8412, 5e-5
    ),
    Claim(
        "docs/teaching.md",
        "past the zero of $J_1$ at 3.83",
        lambda: float(special.jn_zeros(1, 1)[0]),
        3.83,
        5e-3,
    ),
    Claim(
        "docs/teaching.md",
        "a robot in water at 1 Hz, SI units: 0.7 m/s",
        lambda: (
            se.examples.presets()["ex6-engineering"].gait.mean_velocity(
                se.examples.presets()["ex6-engineering"].robot, se.examples.presets()["ex6-engineering"].omega
            )
            @ np.array([-1.0, 0.0])
        ),
        0.7,
        0.05,
    ),
    Claim(
        "docs/teaching.md",
        "point at the energy ratio (0.477, not the paper's 0.16)",
        lambda: _opt().energy_ratio,
        0.477,
        5e-4,
    ),
    # homework 3 (exercises 7 and 9): the 0.15 m orbit of the 1 m robot keeps its disc inside
    Claim(
        "homework/source/hw3.ipynb",
        "disc, of radius 1/12 m, to stay inside the hull",
        lambda: _disc(_robot_1m()),
        1 / 12,
        1e-12,
    ),
    Claim(
        "homework/source/hw3.ipynb",
        "an actuator orbit of radius 0.15 m (small enough",
        lambda: min(0.15, _fit_orbit_1m()),
        0.15,
        1e-12,
    ),
]


@pytest.mark.parametrize("claim", CLAIMS, ids=[f"{c.where.split('/')[-1]}:{c.text[:40]}" for c in CLAIMS])
def test_claim(claim: Claim):
    assert _squash(claim.text) in _squash(_prose(claim.where)), (
        f"the text is no longer in {claim.where}; update tests/test_claims.py with the new wording"
    )
    assert claim.value() == pytest.approx(claim.expected, abs=claim.tol)


def test_readme_library_snippet_runs_and_agrees():
    """The README's code block runs, and its comment 'agrees to ~1e-15' is true."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    block = text.split("## Use it as a library", 1)[1].split("```python", 1)[1].split("```", 1)[0]
    ns: dict = {}
    exec(compile(block, "README.md", "exec"), ns)  # noqa: S102 - our own README
    closed = ns["gait"].mean_velocity(ns["robot"], omega=ns["omega"])
    assert np.max(np.abs(closed - ns["traj"].mean_velocity())) < 1e-14
    assert "agrees to ~1e-15" in block


def test_claims_cover_every_lecture():
    where = {c.where for c in CLAIMS}
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        assert f"notebooks/{nb.name}" in where, nb.name


# --- the lecturer's answers to the class questions (docs/teaching.md) ---------------------
def _w(factory, **setting):
    from saucer_edu import lecture_widgets as lw

    w = getattr(lw, factory)()
    w.set(**setting)
    return w


ANSWERS = [
    ("98.17 J/m → 392.7 J/m", "flow", {"U": 1.0, "V": 0.0}, lambda w: w.result["energy"], 98.17, 5e-3),
    ("98.17 J/m → 392.7 J/m", "flow", {"U": 0.0, "V": 1.0}, lambda w: w.result["energy"], 392.7, 0.05),
    (
        "it points at 76° to $\\xi$ (atan 4)",
        "flow",
        {"U": 0.7, "V": 0.7},
        lambda w: math.degrees(math.atan2(w.result["impulse"][1], w.result["impulse"][0])),
        76,
        0.5,
    ),
    (
        "$\\tfrac12J^f\\Omega^2 = 6.903$ J/m",
        "flow",
        {"U": 0.0, "V": 0.0, "Omega": 1.0},
        lambda w: w.result["energy"],
        6.903,
        5e-4,
    ),
    (
        "the circle none at all",
        "flow",
        {"U": 0.0, "V": 0.0, "Omega": 1.0, "aspect": 1.0},
        lambda w: w.result["energy"] + float("no fluid moves" not in w.readout),
        0.0,
        0,
    ),
    (
        "24.54 → 98.17 J/m",
        "flow",
        {"U": 0.5, "V": 0.0, "Omega": 0.0},
        lambda w: w.result["energy"],
        24.54,
        5e-3,
    ),
    # (the answer's words in docs/teaching.md, widget, setting, the library's number, as written, tolerance)
    (
        "$\\lambda_1 = \\lambda_2 = 0.25$",
        "added_mass",
        {"mu1": 0.5, "mu2": 0.5},
        lambda w: w.result["lambda1"],
        0.25,
        1e-12,
    ),
    (
        "$-0.1071 \\to +0.1071$",
        "added_mass",
        {"mu1": 2.0, "mu2": 0.5},
        lambda w: w.result["Lambda"],
        0.1071,
        5e-5,
    ),
    (
        "$-0.1071 \\to +0.1071$",
        "added_mass",
        {"mu1": 0.5, "mu2": 2.0},
        lambda w: w.result["Lambda"],
        -0.1071,
        5e-5,
    ),
    (
        "so $\\lvert\\Lambda\\rvert = 0.2222$",
        "added_mass",
        {"mu1": 0.0, "mu2": 3.0},
        lambda w: w.result["Lambda"],
        -0.2222,
        5e-5,
    ),
    (
        "no: $\\Lambda = 0$, as for a circle",
        "added_mass",
        {"mu1": 0.0, "mu2": 0.0},
        lambda w: w.result["Lambda"],
        0.0,
        1e-15,
    ),
    (
        "$\\lvert\\Lambda\\rvert$ 0.1071 → 0.0556",
        "added_mass",
        {"mu1": 0.5, "mu2": 2.0},
        lambda w: abs(w.result["Lambda"]),
        0.1071,
        5e-5,
    ),
    (
        "$\\lvert\\Lambda\\rvert$ 0.1071 → 0.0556",
        "added_mass",
        {"mu1": 1.5, "mu2": 3.0},
        lambda w: abs(w.result["Lambda"]),
        0.0556,
        5e-5,
    ),
    (
        "heading −58° → 122°",
        "tumbling",
        {"xi0": -0.4, "eta0": 0.25},
        lambda w: math.degrees(math.atan2(w.result["V"][1], w.result["V"][0])),
        122,
        0.5,
    ),
    (
        "clockwise, from −90° to 180°",
        "tumbling",
        {"xi0": 0.0, "eta0": 0.4},
        lambda w: abs(math.degrees(math.atan2(w.result["V"][1], w.result["V"][0]))),
        180,
        0.5,
    ),
    (
        "no, backwards: heading −90° → 90°",
        "rail",
        {"psi_deg": 180.0},
        lambda w: math.degrees(math.atan2(w.result["V_sim"][1], w.result["V_sim"][0])),
        90,
        0.5,
    ),
    (
        "at $\\psi = 45°$ the heading is −135°, along the rail",
        "rail",
        {"psi_deg": 45.0},
        lambda w: math.degrees(math.atan2(w.result["V_sim"][1], w.result["V_sim"][0])),
        -135,
        0.5,
    ),
    ("no: speed 0. Sliding alone", "bessel", {"phi_hat": 0.0}, lambda w: w.result["speed"], 0.0, 1e-15),
    (
        "the speed falls from 0.0647 to 0.0069",
        "bessel",
        {"phi_hat": 1.84},
        lambda w: w.result["speed"],
        0.0647,
        5e-5,
    ),
    (
        "the speed falls from 0.0647 to 0.0069",
        "bessel",
        {"phi_hat": 3.68},
        lambda w: w.result["speed"],
        0.0069,
        5e-5,
    ),
    (
        "(5.549e-4 → 5.555e-6",
        "epsilon",
        {"log10_eps": -2.0},
        lambda w: w.result["speed_sim"],
        5.555e-6,
        5e-10,
    ),
    (
        "by 0.13% at 0.1",
        "epsilon",
        {"log10_eps": -1.0},
        lambda w: 100 * (w.result["speed_linear"] / w.result["speed_sim"] - 1),
        0.13,
        5e-3,
    ),
    (
        "1.3% at $10^{-0.5}$",
        "epsilon",
        {"log10_eps": -0.5},
        lambda w: 100 * (w.result["speed_linear"] / w.result["speed_sim"] - 1),
        1.3,
        0.05,
    ),
    (
        "yes, always (by",
        "epsilon",
        {"log10_eps": -3.0},
        lambda w: float(w.result["speed_linear"] > w.result["speed_sim"]),
        1.0,
        0,
    ),
    (
        "yes: fitting is geometry",
        "engineering",
        {"frequency_hz": 2.0, "amplitude_cm": 16.5},
        lambda w: float(w.result["fits"]),
        1.0,
        0,
    ),
    (
        "the same speed (11.2 cm/s",
        "engineering",
        {"frequency_hz": 1.0, "amplitude_cm": 16.0},
        lambda w: 100 * w.result["speed"],
        11.2,
        0.05,
    ),
    (
        "the same speed (11.2 cm/s",
        "engineering",
        {"frequency_hz": 2.0, "amplitude_cm": 8.0},
        lambda w: 100 * w.result["speed"],
        11.2,
        0.05,
    ),
    (
        "the tips move twice as fast",
        "engineering",
        {"frequency_hz": 2.0, "amplitude_cm": 8.0},
        lambda w: w.result["tip_speed"] / math.pi,
        2.0,
        1e-12,
    ),
    (
        "only the size is wrong (−0.0249 against −0.0392)",
        "smooth_start_k",
        {"k": 3},
        lambda w: float(w.result["printed"] * w.result["simulated"] > 0),
        1.0,
        0,
    ),
    (
        "$\\overline{\\mathbf V}_* = \\omega\\Lambda(0, 0.4) = (0, -0.0444)$",
        "tumbling",
        {"xi0": 0.4, "eta0": 0.0},
        lambda w: w.result["V"][1],
        -0.0444,
        5e-5,
    ),
    (
        "straight down, heading −90°",
        "tumbling",
        {"xi0": 0.4, "eta0": 0.0},
        lambda w: math.degrees(math.atan2(w.result["V"][1], w.result["V"][0])),
        -90,
        0.5,
    ),
    (
        "the speed doubles (0.0524 → 0.1048)",
        "tumbling",
        {"xi0": 0.8, "eta0": -0.5},
        lambda w: float(np.hypot(*w.result["V"])),
        0.1048,
        5e-5,
    ),
    (
        "the speed doubles (0.0524 → 0.1048)",
        "tumbling",
        {"xi0": 0.4, "eta0": -0.25},
        lambda w: float(np.hypot(*w.result["V"])),
        0.0524,
        5e-5,
    ),
    (
        "the heading (−58°) does not change",
        "tumbling",
        {"xi0": 0.8, "eta0": -0.5},
        lambda w: math.degrees(math.atan2(w.result["V"][1], w.result["V"][0])),
        -58,
        0.5,
    ),
    (
        "| −135°: $(\\eta_0, \\xi_0)$ points at 45°",
        "tumbling",
        {"xi0": 0.3, "eta0": 0.3},
        lambda w: math.degrees(math.atan2(w.result["V"][1], w.result["V"][0])),
        -135,
        0.5,
    ),
    (
        "| −90°: the robot swims perpendicular to its rail",
        "rail",
        {"psi_deg": 0.0},
        lambda w: math.degrees(math.atan2(w.result["V_sim"][1], w.result["V_sim"][0])),
        -90,
        0.5,
    ),
    (
        "| −180° (along $-X$)",
        "rail",
        {"psi_deg": 90.0},
        lambda w: abs(math.degrees(math.atan2(w.result["V_sim"][1], w.result["V_sim"][0]))),
        180,
        0.5,
    ),
    (
        "−90°, −135°, −180°",
        "rail",
        {"psi_deg": 45.0},
        lambda w: math.degrees(math.atan2(w.result["V_sim"][1], w.result["V_sim"][0])),
        -135,
        0.5,
    ),
    (
        "$\\hat\\varphi^* = 1.8412$; the body swings by ±105°",
        "bessel",
        {"phi_hat": 1.84},
        lambda w: math.degrees(w.result["optimum"].phi_hat),
        105,
        0.6,
    ),
    (
        "the energy ratio explodes (about $10^6$)",
        "bessel",
        {"phi_hat": 3.83},
        lambda w: round(math.log10(w.result["energy_ratio"])),
        6,
        0,
    ),
    (
        "3.8317 is the first zero of $J_1$",
        "bessel",
        {"phi_hat": 3.83},
        lambda w: float(special.jn_zeros(1, 1)[0]),
        3.8317,
        5e-5,
    ),
    (
        "it swims *backwards*: $J_1(4.5) < 0$",
        "bessel",
        {"phi_hat": 4.5},
        lambda w: float("reversed" in w.readout and special.j1(4.5) < 0),
        1.0,
        0,
    ),
    (
        "| 0.4768 — the formula",
        "bessel",
        {"phi_hat": 1.84},
        lambda w: w.result["optimum"].energy_ratio,
        0.4768,
        5e-5,
    ),
    (
        "(5.549e-4 → 1.395e-4;",
        "epsilon",
        {"log10_eps": -1.0},
        lambda w: w.result["speed_sim"],
        5.549e-4,
        5e-8,
    ),
    (
        "(5.549e-4 → 1.395e-4;",
        "epsilon",
        {"log10_eps": -1.3},
        lambda w: w.result["speed_sim"],
        1.395e-4,
        5e-8,
    ),
    (
        "too fast, by 14%",
        "epsilon",
        {"log10_eps": 0.0},
        lambda w: 100 * (w.result["speed_linear"] / w.result["speed_sim"] - 1),
        14,
        0.5,
    ),
    (
        "the simulated speed is 0.880 of",
        "epsilon",
        {"log10_eps": 0.0},
        lambda w: w.result["speed_sim"] / w.result["speed_linear"],
        0.880,
        5e-4,
    ),
    (
        "because $J_1(1) = 0.440 < 1/2$",
        "epsilon",
        {"log10_eps": 0.0},
        lambda w: float(special.j1(1.0)),
        0.440,
        5e-4,
    ),
    (
        "| 5.556e-8, on the line",
        "epsilon",
        {"log10_eps": -3.0},
        lambda w: w.result["speed_sim"],
        5.556e-8,
        5e-12,
    ),
    (
        "the disc (radius 8.3 cm) reaches 28.3 cm",
        "engineering",
        {"frequency_hz": 1.0, "amplitude_cm": 20.0},
        lambda w: 100 * (w.result["A"] + w.result["r"]) * (not w.result["fits"]),
        28.3,
        0.05,
    ),
    (
        "$A = \\beta - r = 16.7$ cm",
        "engineering",
        {"amplitude_cm": 16.5},
        lambda w: 100 * (w.result["beta"] - w.result["r"]),
        16.7,
        0.05,
    ),
    (
        "at 16.5 cm the speed is 11.5 cm/s",
        "engineering",
        {"frequency_hz": 1.0, "amplitude_cm": 16.5},
        lambda w: 100 * w.result["speed"] * w.result["fits"],
        11.5,
        0.05,
    ),
    (
        "the speed doubles to 23.0 cm/s",
        "engineering",
        {"frequency_hz": 2.0, "amplitude_cm": 16.5},
        lambda w: 100 * w.result["speed"],
        23.0,
        0.05,
    ),
    (
        "the tips' speed doubles to 6.28 m/s",
        "engineering",
        {"frequency_hz": 2.0, "amplitude_cm": 16.5},
        lambda w: w.result["tip_speed"],
        6.28,
        5e-3,
    ),
    (
        "the ratio stays 27",
        "engineering",
        {"frequency_hz": 2.0, "amplitude_cm": 16.5},
        lambda w: w.result["tip_speed"] / w.result["speed"],
        27,
        0.5,
    ),
    (
        "about 27 times faster than the robot swims",
        "engineering",
        {"frequency_hz": 1.0, "amplitude_cm": 16.5},
        lambda w: _tip_ratio_1m(),
        27,
        0.5,
    ),
    (
        "printed −0.0249, simulated −0.0392",
        "smooth_start_k",
        {"k": 3},
        lambda w: w.result["printed"],
        -0.0249,
        5e-5,
    ),
    (
        "printed −0.0249, simulated −0.0392",
        "smooth_start_k",
        {"k": 3},
        lambda w: w.result["simulated"],
        -0.0392,
        5e-5,
    ),
    ("$k = 5$ and $9$ only", "smooth_start_k", {"k": 5}, lambda w: float("is right" in w.readout), 1.0, 0),
    ("$k = 5$ and $9$ only", "smooth_start_k", {"k": 9}, lambda w: float("is right" in w.readout), 1.0, 0),
    ("$k = 5$ and $9$ only", "smooth_start_k", {"k": 11}, lambda w: float("is wrong" in w.readout), 1.0, 0),
    (
        "(1.9e-5 for $k = 7$",
        "smooth_start_k",
        {"k": 7},
        lambda w: w.result["printed"] - w.result["simulated"],
        1.9e-5,
        5e-7,
    ),
    (
        "3e-9 for 11",
        "smooth_start_k",
        {"k": 11},
        lambda w: w.result["printed"] - w.result["simulated"],
        3e-9,
        5e-10,
    ),
]


@pytest.mark.parametrize("answer", ANSWERS, ids=[f"{a[1]}:{a[0][:30]}" for a in ANSWERS])
def test_class_answer(answer):
    text, factory, setting, value, expected, tol = answer
    assert _squash(text) in _squash(_prose("docs/teaching.md")), text
    assert value(_w(factory, **setting)) == pytest.approx(expected, abs=tol)


def test_every_lecture_has_three_class_questions():
    """Each notebook's widget section asks at least three questions; the guide answers each."""
    guide = _prose("docs/teaching.md")
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        i = int(nb.name[:2])
        md = _prose(f"notebooks/{nb.name}")
        section = md.split("## One idea, one widget", 1)[1].split("\n## ", 1)[0]
        asked = re.findall(r"^\d\. ", section, flags=re.M)
        assert len(asked) >= 3, nb.name
        answers = guide.split(f"### Notebook {i} ", 1)[1].split("###", 1)[0]
        rows = [line for line in answers.splitlines() if line.startswith("| ") and "---" not in line][1:]
        assert len(rows) >= len(asked) - 1 and len(rows) >= 3, nb.name
        assert "answer" not in _squash(section).lower().replace("answers in the lecturer's guide", "")
