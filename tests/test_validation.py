"""Bad input raises ValueError naming the parameter and the value."""

import math

import numpy as np
import pytest

import saucer_edu as se

GOOD = dict(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)


@pytest.mark.parametrize(
    "name,value",
    [
        ("M", 0.0),
        ("M", -1.0),
        ("m", 0.0),
        ("m", math.nan),
        ("mu1", -0.1),
        ("mu2", math.inf),
        ("J_body", -1e-3),
        ("J_fluid", -2.0),
        ("j", 0.0),
        ("j", "abc"),
        ("M", None),
        ("m", True),
    ],
)
def test_robot_rejects(name, value):
    with pytest.raises(ValueError, match=name) as e:
        se.Robot(**{**GOOD, name: value})
    assert repr(value) in str(e.value)


@pytest.mark.parametrize(
    "kw",
    [dict(mass_ratio=0), dict(aspect=-2), dict(alpha=math.nan), dict(density=0), dict(actuator_radius=-1)],
)
def test_from_ellipse_rejects(kw):
    with pytest.raises(ValueError, match=next(iter(kw))):
        se.Robot.from_ellipse(**kw)


@pytest.mark.parametrize(
    "l1,l2,name",
    [
        (0.0, 0.2, "lambda1"),
        (1.0, 0.2, "lambda1"),
        (0.2, -0.1, "lambda2"),
        (0.2, 1.5, "lambda2"),
        (0.2, math.nan, "lambda2"),
        (0.6, 0.5, "lambda1 \\+"),
    ],
)
def test_from_lambdas_rejects(l1, l2, name):
    with pytest.raises(ValueError, match=name):
        se.Robot.from_lambdas(l1, l2)


def test_from_lambdas_rejects_bad_actuator_mass():
    with pytest.raises(ValueError, match="actuator_mass"):
        se.Robot.from_lambdas(0.6, 0.5, actuator_mass=0.55)


@pytest.mark.parametrize(
    "kw,name",
    [
        (dict(psi=math.nan, phi_hat=1.0, b={1: 1}), "psi"),
        (dict(psi=0.1, phi_hat=math.inf, b={1: 1}), "phi_hat"),
        (dict(psi=0.1, phi_hat=1.0, b={0: 1.0}), "b"),
        (dict(psi=0.1, phi_hat=1.0, b={-2: 1.0}), "b"),
        (dict(psi=0.1, phi_hat=1.0, a={1.5: 1.0}), "a"),
        (dict(psi=0.1, phi_hat=1.0, a={"2": 1.0}), "a"),
        (dict(psi=0.1, phi_hat=1.0, a={10**6: 1.0}), "a"),
        (dict(psi=0.1, phi_hat=1.0, b={1: math.nan}), "b\\[1\\]"),
        (dict(psi=0.1, phi_hat=1.0), "at least one"),
        (dict(psi=0.1, phi_hat=1.0, a={}, b={1: 0.0}), "at least one"),
        (dict(psi=0.1, phi_hat=1.0, b=[1.0]), "b"),
    ],
)
def test_zigzag_rejects(kw, name):
    with pytest.raises(ValueError, match=name):
        se.Zigzag(**kw)


@pytest.mark.parametrize(
    "kw,name",
    [
        (dict(k=4), "k"),
        (dict(k=1), "k"),
        (dict(k=-3), "k"),
        (dict(k=2.5), "k"),
        (dict(k=101), "k"),
        (dict(zeta_hat=0.0), "zeta_hat"),
        (dict(zeta_hat=math.nan), "zeta_hat"),
    ],
)
def test_smooth_start_rejects(kw, name):
    args = dict(psi=0.1, phi_hat=1.0, zeta_hat=0.3, k=3) | kw
    with pytest.raises(ValueError, match=name):
        se.SmoothStart(**args)


def test_tumbling_rejects():
    with pytest.raises(ValueError, match="xi0"):
        se.Tumbling(xi0=math.nan, eta0=0.1)
    with pytest.raises(ValueError, match="empty"):
        se.Tumbling(xi0=0.0, eta0=0.0)


def test_controls_rejects():
    with pytest.raises(ValueError, match="xi"):
        se.Controls(xi=1.0, eta=np.sin, sigma=np.cos)
    with pytest.raises(ValueError, match="sigma"):
        se.Controls(xi=np.sin, eta=np.sin, sigma=lambda t: np.full_like(t, np.nan))


@pytest.mark.parametrize(
    "kw,name",
    [
        (dict(omega=0.0), "omega"),
        (dict(omega=-1.0), "omega"),
        (dict(omega=math.nan), "omega"),
        (dict(periods=0), "periods"),
        (dict(periods=1e9), "periods"),
        (dict(samples=1), "samples"),
        (dict(samples=2.5), "samples"),
        (dict(method="euler"), "method"),
        (dict(rtol=0.1), "rtol"),
    ],
)
def test_simulate_rejects(kw, name):
    r = se.Robot(**GOOD)
    with pytest.raises(ValueError, match=name):
        se.simulate(r, se.Tumbling(0.1, 0.2), **kw)


def test_simulate_rejects_wrong_objects():
    r = se.Robot(**GOOD)
    with pytest.raises(ValueError, match="robot"):
        se.simulate("robot", se.Tumbling(0.1, 0.2))
    with pytest.raises(ValueError, match="gait"):
        se.simulate(r, {"psi": 1})
    with pytest.raises(ValueError, match="exact gait"):
        se.exact_trajectory(r, se.Controls(np.sin, np.cos, np.sin))


def test_mean_velocity_rejects_bad_omega():
    r = se.Robot(**GOOD)
    with pytest.raises(ValueError, match="omega"):
        se.Zigzag(psi=0.1, phi_hat=1.0, b={1: 1}).mean_velocity(r, omega=-2)
