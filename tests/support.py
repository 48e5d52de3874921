"""Shared robots, gaits and helpers for the validation suite."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
from scipy.interpolate import make_interp_spline

import saucer_edu as se

ROBOTS = {
    "ellipse-SI": se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0),
    "lambdas": se.Robot.from_lambdas(2 / 9, 1 / 9),
    "design-doc": se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05),
    "heavy-actuator": se.Robot(M=0.4, m=0.6, mu1=1.5, mu2=0.2, J_body=0.05, J_fluid=0.3, j=0.2),
}

GAITS = {
    "zigzag-design": se.Zigzag(psi=0.3, phi_hat=1.84, a={2: 0.1}, b={1: 0.5}),
    "zigzag-rich": se.Zigzag(
        psi=-1.1, phi_hat=2.7, a={1: 0.2, 2: -0.3, 4: 0.15}, b={1: 0.4, 2: 0.1, 3: -0.25, 5: 0.05}
    ),
    "zigzag-small": se.Zigzag(psi=0.7, phi_hat=0.05, b={1: 0.1}),
    "tumbling": se.Tumbling(xi0=0.4, eta0=-0.25),
    "smooth-k3": se.SmoothStart(psi=0.5, phi_hat=1.2, zeta_hat=0.4, k=3),
    "smooth-k5": se.SmoothStart(psi=-0.4, phi_hat=2.2, zeta_hat=0.3, k=5),
    "smooth-k7": se.SmoothStart(psi=1.3, phi_hat=0.9, zeta_hat=0.5, k=7),
}

OMEGAS = [1.0, 2 * np.pi, 0.37]


def scale_of(robot: se.Robot, gait: se.Gait) -> float:
    """A length scale of the robot's motion [m] (actuator amplitude)."""
    tau = np.linspace(0, 2 * np.pi, 257)
    return float(np.max(np.hypot(gait.xi(tau), gait.eta(tau))))


def derivative_of_samples(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Derivative of sampled data by a degree-9 interpolating spline (no physics used)."""
    return make_interp_spline(t, y, k=9).derivative()(t)


def run_node(node: str, script: str, *argv: str, stdin: str | None = None, timeout: float = 300):
    """Run the ES-module ``script`` in ``node`` from the repository root (``argv`` after it,
    ``stdin`` as its input) and return what it wrote to stdout, parsed as JSON; a failing
    script fails the test with the end of its stderr."""
    r = subprocess.run(
        [node, "--input-type=module", "-e", script, *argv],
        input=stdin,
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[1],
        timeout=timeout,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout)
