"""The most efficient zigzag (Zigzag.most_efficient, core/optimal.py) against scipy's
numerical optimisers and the equations of motion."""

import math

import numpy as np
import pytest
from scipy import optimize, special

import saucer_edu as se
from saucer_edu.core import optimal
from support import ROBOTS

pytestmark = pytest.mark.slow  # optimisations against scipy's BFGS


def _ratio_of(c, phi_hat, terms):
    """Energy ratio of the zigzag with coefficients c = (a_1..a_N, b_1..b_N), via Zigzag."""
    a = {n + 1: float(x) for n, x in enumerate(c[:terms])}
    b = {n + 1: float(x) for n, x in enumerate(c[terms:])}
    if not any(a.values()) and not any(b.values()):
        return 1e9
    r = se.Zigzag(psi=0.0, phi_hat=phi_hat, a=a, b=b).energy_ratio()
    return min(r, 1e9)


def _numerical_optimum(phi_hat, terms, starts=6, seed=1):
    rng = np.random.default_rng(seed)
    best = None
    for _ in range(starts):
        c0 = rng.normal(size=2 * terms)
        res = optimize.minimize(
            _ratio_of, c0, args=(phi_hat, terms), method="BFGS", options={"gtol": 1e-12, "maxiter": 5000}
        )
        if best is None or res.fun < best.fun:
            best = res
    return best


@pytest.mark.parametrize("terms", [1, 3, 6])
@pytest.mark.parametrize("phi_hat", [0.4, 1.9, 3.0, -2.5])
def test_closed_form_matches_numerical_optimiser(phi_hat, terms):
    g = se.Zigzag.most_efficient(psi=0.3, phi_hat=phi_hat, terms=terms)
    res = _numerical_optimum(phi_hat, terms)
    assert g.energy_ratio() == pytest.approx(res.fun, rel=1e-8, abs=1e-10)
    assert g.energy_ratio() <= res.fun * (1 + 1e-12)  # nothing found is better
    c = res.x / np.linalg.norm(res.x)
    mine = np.array(
        [g.a.get(n, 0.0) for n in range(1, terms + 1)] + [g.b.get(n, 0.0) for n in range(1, terms + 1)]
    )
    sign = np.sign(c @ mine)
    np.testing.assert_allclose(sign * c, mine, atol=1e-4)


@pytest.mark.parametrize("terms", [1, 3, 6])
def test_minimum_over_phi_hat_matches_joint_numerical_optimiser(terms):
    x, ratio = optimal.best_phi_hat(terms)

    def f(p):
        return _ratio_of(p[1:], p[0], terms)

    best = None
    rng = np.random.default_rng(7)
    for start in (1.2, 1.8, 2.6, 3.5):
        p0 = np.concatenate([[start], rng.normal(size=2 * terms)])
        res = optimize.minimize(f, p0, method="BFGS", options={"gtol": 1e-12, "maxiter": 8000})
        if best is None or res.fun < best.fun:
            best = res
    assert ratio == pytest.approx(best.fun, rel=1e-8)
    assert abs(best.x[0]) == pytest.approx(x, abs=1e-4)
    g = se.Zigzag.most_efficient(psi=0.0, phi_hat=x, terms=terms)
    assert g.energy_ratio() == pytest.approx(ratio, rel=1e-13)


def test_best_phi_hat_closed_forms():
    x1, r1 = optimal.best_phi_hat(1)  # the simplest gait: J_1' = 0 (Example 2)
    assert x1 == pytest.approx(float(special.jnp_zeros(1, 1)[0]), abs=1e-13)
    assert r1 == pytest.approx(1 / (2 * special.j1(x1) ** 2) - 1, rel=1e-13)
    xi, ri = optimal.best_phi_hat(None)
    assert xi == pytest.approx(float(special.jn_zeros(1, 1)[0]) / 2, rel=1e-15)
    assert ri == pytest.approx(2 / (1 - special.j0(2 * xi)) - 1, rel=1e-14)
    x40, r40 = optimal.best_phi_hat(40)
    assert x40 == pytest.approx(xi, abs=1e-10)
    assert r40 == pytest.approx(ri, rel=1e-13)
    # a finer grid everywhere below 60 finds nothing better (infinite-term closed form too)
    grid = np.linspace(1e-3, 60.0, 200_001)
    for terms in (1, 3, 6, None):
        assert np.min(optimal.least_energy_ratio(grid, terms)) >= optimal.best_phi_hat(terms)[1] - 1e-12


def test_search_range_is_enough():
    """Beyond phi_hat = 60 neither Bessel sum can reach J_1(1.84)^2, whatever the terms."""
    x = np.linspace(60.0, 400.0, 40_001)
    bound = (1 + np.abs(special.j0(2 * x))) / 4
    assert np.max(bound) < 0.27 < special.j1(1.84) ** 2
    for terms in (6, 64, None):
        So, Se = optimal.bessel_sums(x, terms)
        assert np.all(So <= bound + 1e-15) and np.all(Se <= bound + 1e-15)


@pytest.mark.parametrize("terms", [24, 40, 64])
@pytest.mark.parametrize("phi_hat", [0.7, 1.9, 4.2])
def test_infinite_sums_are_the_limit(phi_hat, terms):
    So, Se = optimal.bessel_sums(phi_hat, terms)
    Soi, Sei = optimal.bessel_sums(phi_hat, None)
    assert So == pytest.approx(Soi, abs=1e-15)
    assert Se == pytest.approx(Sei, abs=1e-15)


@pytest.mark.parametrize("phi_hat", [1.9, 3.0, 5.3, -1.1])
def test_normalised_effort_and_direction(phi_hat):
    robot = ROBOTS["design-doc"]
    g = se.Zigzag.most_efficient(psi=0.7, phi_hat=phi_hat, terms=6)
    assert sum(c * c for c in [*g.a.values(), *g.b.values()]) == pytest.approx(1.0, rel=1e-14)
    assert g.mean_square_zeta_tau() == pytest.approx(0.5, rel=1e-14)
    So, Se = (float(s) for s in optimal.bessel_sums(phi_hat, 6))
    W1, W2 = g.W()
    if So >= Se:
        assert not g.a and all(n % 2 == 1 for n in g.b)
        assert W2 == pytest.approx(math.sqrt(So), rel=1e-13) and W1 == 0
        direction = np.array([math.sin(g.psi), math.cos(g.psi)])
    else:
        assert not g.b and all(n % 2 == 0 for n in g.a)
        assert W1 == pytest.approx(math.sqrt(Se), rel=1e-13) and W2 == 0
        direction = np.array([math.cos(g.psi), -math.sin(g.psi)])
    V = g.mean_velocity(robot, 1.0)
    np.testing.assert_allclose(V, robot.Lambda * math.sqrt(max(So, Se)) * direction, atol=1e-14)


def test_even_family_wins_at_some_amplitudes():
    """At phi_hat = 3 the even cosines beat the odd sines: the optimum swims across."""
    So, Se = optimal.bessel_sums(3.0, 6)
    assert Se > So
    g = se.Zigzag.most_efficient(psi=0.0, phi_hat=3.0)
    assert g.a and not g.b


def test_most_efficient_against_simulation():
    robot = ROBOTS["ellipse-SI"]
    g = se.Zigzag.most_efficient(psi=0.3, phi_hat=optimal.best_phi_hat(6)[0], terms=6)
    tr = se.simulate(robot, g, omega=2.0, periods=1, samples=2049)
    assert tr.energy_ratio() == pytest.approx(g.energy_ratio(), rel=1e-8)
    np.testing.assert_allclose(
        tr.mean_velocity(), g.mean_velocity(robot, 2.0), atol=1e-10 * abs(robot.Lambda) * 2.0
    )


def test_one_term_is_the_simplest_gait():
    g = se.Zigzag.most_efficient(psi=0.2, phi_hat=1.84, terms=1)
    assert g.b == {1: 1.0} and not g.a
    g = se.Zigzag.most_efficient(psi=0.2, phi_hat=-1.84, terms=1)
    assert g.b == {1: -1.0}


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"phi_hat": 0.0}, "phi_hat must be non-zero"),
        ({"phi_hat": float("nan")}, "phi_hat must be finite, got nan"),
        ({"phi_hat": 1.0, "terms": 0}, "terms must be a positive integer, got 0"),
        ({"phi_hat": 1.0, "terms": 65}, "terms must be at most 64, got 65"),
        ({"phi_hat": 1.0, "terms": 2.5}, "terms must be a positive integer, got 2.5"),
        ({"phi_hat": float(special.jn_zeros(1, 1)[0]), "terms": 1}, "no zigzag with harmonics"),
    ],
)
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        se.Zigzag.most_efficient(psi=0.0, **kwargs)
