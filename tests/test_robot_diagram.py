"""The labelled robot drawing (``saucer_edu.plots.robot_diagram``) and its shipped SVG."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import matplotlib
import numpy as np
import pytest

pytestmark = pytest.mark.slow  # draws matplotlib figures

matplotlib.use("Agg")

from matplotlib.patches import Circle, Ellipse  # noqa: E402

import saucer_edu as se  # noqa: E402
from saucer_edu import plots  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def _texts(fig):
    return [t.get_text() for ax in fig.axes for t in ax.texts]


def test_every_symbol_of_the_model_is_labelled():
    text = " ".join(_texts(plots.robot_diagram()))
    for symbol in ["X", "Y", "O′", "ξ", "η", "φ", "ψ", "ζ", "σ", "μ₁", "μ₂", "rail", "Jᵇ", "Jᶠ"]:
        assert symbol in text, symbol


def test_added_mass_labels_are_the_robots():
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0)
    text = " ".join(_texts(plots.robot_diagram(robot)))
    assert f"μ₁ = {robot.mu1 / robot.M:.3g} M" in text and f"μ₂ = {robot.mu2 / robot.M:.3g} M" in text
    assert robot.mu1 / robot.M == pytest.approx(0.75) and robot.mu2 / robot.M == pytest.approx(3.0)
    other = se.Robot.from_ellipse(mass_ratio=1.0, aspect=3.0)
    assert f"μ₂ = {other.mu2 / other.M:.3g} M" in " ".join(_texts(plots.robot_diagram(other)))


@pytest.mark.parametrize("phi, psi, zeta", [(0.45, 0.75, 0.7), (-0.3, 1.2, -0.5), (1.0, 0.0, 0.9)])
def test_geometry_body_angle_rail_and_actuator(phi, psi, zeta):
    fig = plots.robot_diagram(phi=phi, psi=psi, zeta=zeta)
    ax = fig.axes[0]
    body = next(p for p in ax.patches if isinstance(p, Ellipse))
    actuator = next(p for p in ax.patches if isinstance(p, Circle))
    assert body.angle == pytest.approx(np.degrees(phi))
    a, b = body.width / 2, body.height / 2
    half = a * b / np.hypot(b * np.cos(psi), a * np.sin(psi))  # the body's half-width along the rail
    xi, eta = zeta * half * np.cos(psi), zeta * half * np.sin(psi)
    x, y = se.kinematics.rotate(phi, xi, eta)  # body axes -> lab axes
    assert np.allclose(actuator.center, np.array(body.center) + [x, y])
    # the actuator is inside the hull: (xi/a)^2 + (eta/b)^2 = zeta^2 < 1
    assert (xi / a) ** 2 + (eta / b) ** 2 == pytest.approx(zeta**2)


@pytest.mark.parametrize("kw", [{"zeta": 1.0}, {"zeta": -1.2}, {"phi": float("nan")}, {"psi": float("inf")}])
def test_bad_input_names_the_parameter(kw):
    name = next(iter(kw))
    with pytest.raises(ValueError, match=name):
        plots.robot_diagram(**kw)


def test_shipped_svg_is_current():
    res = subprocess.run(
        [sys.executable, str(ROOT / "docs" / "make_figures.py"), "--check"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert res.returncode == 0, res.stdout + res.stderr
    svg = (ROOT / "src" / "saucer_edu" / "static" / "robot.svg").read_text(encoding="utf-8")
    assert svg.startswith("<?xml") and "<text" in svg  # text stays text: searchable, scalable
    assert (ROOT / "docs" / "img" / "robot.png").stat().st_size > 10_000


def test_svg_is_reproducible():
    assert plots.robot_svg() == plots.robot_svg()
