"""Each misprint of the paper, shown against the equations of motion (docs/errata.md).

Every test checks both halves: the printed form disagrees with numerical integration of the
equations of motion, and the corrected form used by the library agrees with it.
"""

import math

import numpy as np
import pytest
from scipy import special

import paper_printed as printed
import saucer_edu as se
from saucer_edu.core import kinematics as kin

R = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)


def _controls_with_sigma(g, sigma_fn):
    """The gait's actuator motion with another spin sigma(tau) (so phi is integrated)."""
    return se.Controls(xi=g.xi, eta=g.eta, sigma=sigma_fn, xi_tau=g.xi_tau, eta_tau=g.eta_tau, phi0=g.phi0)


def test_E1_M2_contains_mu2():
    """Sec. 2 prints M_2 = M^b + mu_1; then lambda1 = lambda2, Lambda = 0 and no robot could
    swim, yet the integrated motion swims with Lambda = lambda2 - lambda1 built on mu_2."""
    assert printed.lambda2_printed(R) == pytest.approx(R.lambda1)  # printed: Lambda = 0
    g = se.Zigzag(psi=0.3, phi_hat=1.2, b={1: 1.0})
    v = se.simulate(R, g, periods=1).mean_velocity()
    assert np.hypot(*v) > 0.01
    np.testing.assert_allclose(v, g.mean_velocity(R), atol=1e-12)


def test_E2_phi_tilde_numerator():
    """eq. phi-tilde prints d1 xi_tau eta_tau - d2 xi_tau eta_tau; eq. dotphi gives
    d1 xi_tau eta - d2 xi eta_tau. Only the latter makes phi follow phi^ sin tau."""
    g = se.Zigzag(psi=0.7, phi_hat=1.0, b={1: 0.8}, a={2: 0.3})
    bad = se.simulate(
        R,
        _controls_with_sigma(g, lambda t: printed.sigma_phi_tilde_printed(R, g, t, 1.0)),
        periods=1,
        samples=201,
    )
    good = se.simulate(
        R, _controls_with_sigma(g, lambda t: g.sigma_inverse(R, t, 1.0)), periods=1, samples=201
    )
    assert np.max(np.abs(bad.phi - g.phi(bad.tau))) > 1e-2
    assert np.max(np.abs(good.phi - g.phi(good.tau))) < 1e-10


def test_E3_UV_sign_of_second_component():
    """eq. UV prints V* = omega Lambda zeta_tau (cos(psi - phi), +sin(psi - phi)); eq. XYdot2
    gives -sin(psi - phi)."""
    g = se.Zigzag(psi=0.4, phi_hat=1.3, b={1: 1.0})
    tr = se.simulate(R, g, omega=1.0, periods=1, samples=101)
    bad = printed.V_star_UV_printed(R, g, tr.tau, 1.0)
    assert np.max(np.abs(bad[1] - tr.V_star)) > 1e-2
    good = R.Lambda * g.zeta_tau(tr.tau) * np.array([np.cos(g.psi - tr.phi), -np.sin(g.psi - tr.phi)])
    np.testing.assert_allclose(good, [tr.U_star, tr.V_star], atol=1e-12)


def test_E4_energy_parenthesis():
    """eq. energy prints omega^2 Lambda^2 sum/2 - W1^2 - W2^2; the factor omega^2 Lambda^2
    multiplies the whole bracket."""
    g = se.Zigzag(psi=0.4, phi_hat=1.84, b={1: 1.0, 3: 0.3}, a={2: 0.2})
    omega = 3.0
    tr = se.simulate(R, g, omega=omega, periods=1, samples=4001)
    T = tr.duration
    mean = tr.mean_velocity()
    osc = np.trapezoid((tr.U_star - mean[0]) ** 2 + (tr.V_star - mean[1]) ** 2, tr.t) / T
    W1, W2 = g.W()
    corrected = (omega * R.Lambda) ** 2 * (g.mean_square_zeta_tau() - W1**2 - W2**2)
    assert osc == pytest.approx(corrected, rel=1e-9)
    assert abs(printed.oscillatory_energy_printed(R, g, omega) - osc) > 0.1 * osc


def test_E5_E6_kappa_signs():
    """eq. dotphi1 prints 2k1 = d^- sin 2psi and 2k2 = d^+ - d^- cos 2psi; the spin these give
    does not keep phi = phi^ sin tau. The corrected kappas do."""
    g = se.Zigzag(psi=0.5, phi_hat=1.0, b={1: 1.0})
    k1, k2 = g.kappas(R)
    p1, p2 = printed.kappas_printed(R, g.psi)
    assert k1 == pytest.approx(-p1) and k2 != pytest.approx(p2)
    dp, dm = R.delta2 + R.delta1, R.delta2 - R.delta1
    assert k2 == pytest.approx(0.5 * (dp + dm * math.cos(2 * g.psi)))
    bad = se.simulate(
        R,
        _controls_with_sigma(g, lambda t: printed.sigma_dotphi1_printed(R, g, t, 1.0)),
        periods=1,
        samples=201,
    )
    assert np.max(np.abs(bad.phi - g.phi(bad.tau))) > 1e-2
    good = se.simulate(R, g, periods=1, samples=201)
    assert np.max(np.abs(good.phi - g.phi(good.tau))) < 1e-10


@pytest.mark.parametrize("case", ["W1=0", "W2=0"])
def test_E7_rail_psi_signs(case):
    """eq. rail-psi prints a leading minus; eq. V-final (and simulation) give plus."""
    psi = 0.6
    g = se.examples.example1_gait(case, 1.9, {1: 1.0, 3: 0.2} if case == "W1=0" else {2: 1.0}, psi=psi)
    W1, W2 = g.W()
    v_sim = se.simulate(R, g, periods=1).mean_velocity()
    np.testing.assert_allclose(
        se.examples.example1_mean_velocity(case, R.Lambda, 1.0, W1, W2, psi), v_sim, atol=1e-12
    )
    np.testing.assert_allclose(printed.rail_psi_printed(case, R.Lambda, 1.0, W1, W2, psi), -v_sim, atol=1e-12)


def test_E17_example1_cosine_terms_swim_along_the_rail():
    """Example 1 over-generalised: oscillating along one body axis propels along the other for
    sine terms (W1 = 0) only; cosine terms on the same rail swim along the rail."""
    cosine = se.Zigzag(psi=0.0, phi_hat=2.0, a={2: 1.0})  # W2 = 0, rail along xi
    sine = se.Zigzag(psi=0.0, phi_hat=2.0, b={1: 1.0})  # W1 = 0, rail along xi
    for g, along in ((cosine, 0), (sine, 1)):
        v_sim = se.simulate(R, g, periods=1).mean_velocity()
        assert abs(v_sim[along]) > 1e3 * abs(v_sim[1 - along]), v_sim
        np.testing.assert_allclose(g.mean_velocity(R), v_sim, atol=1e-12)
    W1, _ = cosine.W()
    np.testing.assert_allclose(
        se.simulate(R, cosine, periods=1).mean_velocity(), R.Lambda * W1 * np.array([1.0, 0.0]), atol=1e-12
    )
    # rail along eta: again along the rail, omega Lambda W1 (0, -1)
    v_eta = se.simulate(R, se.Zigzag(psi=math.pi / 2, phi_hat=2.0, a={2: 1.0}), periods=1).mean_velocity()
    np.testing.assert_allclose(v_eta, R.Lambda * W1 * np.array([0.0, -1.0]), atol=1e-12)


def test_E18_removing_the_mean_spin_needs_minus_j_sigma_bar():
    """sigma -> sigma - sigma_bar at unchanged motion: the rebuilt L1 is -j sigma_bar, not the
    printed +j sigma_bar; the spin energy falls, the motion (and every other part) stays."""
    g = se.Tumbling(xi0=0.4, eta0=-0.25)
    tr = se.simulate(R, g, periods=1, samples=2001)
    tau = 2 * np.pi * np.arange(4096) / 4096
    sbar = float(np.mean(g.sigma(R, tau)))
    assert sbar > 1.0
    L = kin.total_angular_momentum(
        R, tr.X, tr.Y, tr.phi, tr.U, tr.V, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega, tr.sigma - sbar
    )
    np.testing.assert_allclose(L, -R.j * sbar, atol=1e-10)
    assert np.max(np.abs(L - R.j * sbar)) > R.j * sbar  # the printed sign is off by 2 j sigma_bar
    b0, b1 = se.energy_budget(R, g), se.energy_budget(R, g, L_total=-R.j * sbar)
    assert b1.actuator_spin < 0.02 * b0.actuator_spin
    assert b1.total - b1.actuator_spin == pytest.approx(b0.total - b0.actuator_spin, rel=1e-13)


def test_E8_example2_zeta_is_the_derivative():
    """Examples 2, 4, 5 print zeta(tau) = b1 sin tau, but eq. V-sin needs zeta_tau = b1 sin tau:
    the literal zeta = b1 sin tau has zeta_tau = b1 cos tau, W1 = W2 = 0 and does not swim."""
    psi, ph, b1 = 0.3, 1.84, 1.0
    literal = se.Controls(
        xi=lambda t: b1 * np.sin(t) * np.cos(psi),
        eta=lambda t: b1 * np.sin(t) * np.sin(psi),
        sigma=lambda t: se.inverse_sigma(
            R,
            1.0,
            b1 * np.sin(t) * np.cos(psi),
            b1 * np.sin(t) * np.sin(psi),
            b1 * np.cos(t) * np.cos(psi),
            b1 * np.cos(t) * np.sin(psi),
            ph * np.cos(t),
        ),
    )
    v_lit = se.simulate(R, literal, periods=1).mean_velocity()
    assert np.hypot(*v_lit) < 1e-12
    v_vsin = R.Lambda * b1 * special.j1(ph) * np.array([np.sin(psi), np.cos(psi)])
    v_sim = se.simulate(R, se.examples.simplest_zigzag(psi, ph, b1), periods=1).mean_velocity()
    np.testing.assert_allclose(v_sim, v_vsin, atol=1e-13)


@pytest.mark.parametrize("psi", [0.0, 0.5, 1.2])
def test_E9_sigma_sin(psi):
    """eq. sigma-sin: neither with the printed nor with the corrected kappas does the printed
    spin keep phi = phi^ sin tau; the corrected formula equals the inverse method."""
    ph, b1 = 1.5, 0.9
    g = se.examples.simplest_zigzag(psi, ph, b1)
    tau = np.linspace(0, 2 * np.pi, 101)
    corrected = se.examples.simplest_sigma(R, tau, 1.0, psi, ph, b1)
    np.testing.assert_allclose(corrected, g.sigma_inverse(R, tau, 1.0), rtol=1e-12, atol=1e-12)
    for kap in (printed.kappas_printed, lambda r, p: g.kappas(r)):
        bad_sigma = printed.sigma_sin_printed(R, tau, 1.0, psi, ph, b1, kap)
        assert np.max(np.abs(bad_sigma - corrected)) > 1e-2 * np.max(np.abs(corrected))
    bad = se.simulate(
        R,
        _controls_with_sigma(g, lambda t: printed.sigma_sin_printed(R, t, 1.0, psi, ph, b1)),
        periods=1,
        samples=201,
    )
    assert np.max(np.abs(bad.phi - g.phi(bad.tau))) > 1e-3


def test_E10_example2_energy_ratio_number():
    """Example 2 prints 'about 0.16' for 1/(2 J1^2) - 1 at phi^ = 1.84; it is 0.4768."""
    opt = se.examples.simplest_optimum()
    assert opt.phi_hat == pytest.approx(1.8411837813, abs=1e-9)
    assert opt.J1 == pytest.approx(0.5818652242, abs=1e-9)
    assert opt.energy_ratio == pytest.approx(0.47681, abs=1e-5)
    g = se.examples.simplest_zigzag(0.3, opt.phi_hat, 1.0)
    tr = se.simulate(R, g, periods=1, samples=2049)
    assert tr.energy_ratio() == pytest.approx(opt.energy_ratio, rel=1e-9)
    assert abs(tr.energy_ratio() - printed.EXAMPLE2_ENERGY_RATIO_PRINTED) > 0.3


@pytest.mark.parametrize("k", [3, 5, 7, 9])
def test_E11_WJ_sign_of_Jk(k):
    """eq. WJ prints J1 - Jk; the equations give J1 - (-1)^((k-1)/2) Jk (J1 + J3 for k = 3)."""
    psi, ph, zh = 0.4, 2.0, 0.5
    g = se.SmoothStart(psi=psi, phi_hat=ph, zeta_hat=zh, k=k)
    v_sim = se.simulate(R, g, periods=1).mean_velocity()
    np.testing.assert_allclose(g.mean_velocity(R), v_sim, atol=1e-13)
    bad = printed.WJ_printed(R.Lambda, 1.0, psi, ph, zh, k)
    if (k - 1) // 2 % 2 == 1:  # k = 3, 7, ...: printed sign wrong
        assert np.max(np.abs(bad - v_sim)) > 1e-9  # simulation error is ~1e-16
    else:  # k = 5, 9, ...: printed form happens to be right
        np.testing.assert_allclose(bad, v_sim, atol=1e-13)


def test_E12_example5_sigma_phase():
    """eq. Gener-linear prints sigma~ = sigma^ sin tau; with phi = phi^ sin tau the linearised
    spin is sigma^ cos tau, sigma^ = -J omega phi^ / j."""
    ph, b1, omega = 0.02, 0.02, 2.0
    g = se.examples.simplest_zigzag(0.3, ph, b1)
    s_hat = se.examples.linear_sigma_amplitude(R, omega, ph)
    assert se.examples.phi_hat_from_sigma(R, omega, s_hat) == pytest.approx(ph)
    cos_ctrl = _controls_with_sigma(g, lambda t: s_hat * np.cos(t))
    sin_ctrl = _controls_with_sigma(g, lambda t: s_hat * np.sin(t))
    good = se.simulate(R, cos_ctrl, omega=omega, periods=1, samples=201)
    bad = se.simulate(R, sin_ctrl, omega=omega, periods=1, samples=201)
    # phi error of the linearisation is O(b1^2) relative; the printed phase is O(1) wrong.
    assert np.max(np.abs(good.phi - g.phi(good.tau))) < 5e-3 * ph
    assert np.max(np.abs(bad.phi - g.phi(bad.tau))) > 0.5 * ph
    v_lin = se.examples.linear_mean_velocity(R.Lambda, omega, 0.3, ph, b1)
    np.testing.assert_allclose(good.mean_velocity(), v_lin, rtol=1e-3)


def test_E13_bessel_small_argument_remainder():
    """Example 4 writes J_n(x) = (x/2)^n/n! + O(x^2); the remainder is O(x^(n+2))."""
    for n in (1, 2, 3):
        x = np.array([1e-2, 2e-2, 4e-2])
        rem = special.jv(n, x) - (x / 2) ** n / math.factorial(n)
        ratio = rem / x ** (n + 2)
        np.testing.assert_allclose(ratio, -1 / (2 ** (n + 2) * math.factorial(n + 1)), rtol=1e-3)


def test_E14_example6_numbers():
    """Example 6: Lambda = -1/9 holds; '1 Hz = 6 1/s' rounds 2 pi, so the C = 1 estimate
    0.6 m/s is 0.70 m/s with the paper's own Lambda, and 0.41 m/s for the optimal zigzag."""
    est = se.examples.example6()
    assert est.Lambda == pytest.approx(-1 / 9)
    assert est.speed_tumbling == pytest.approx(2 * np.pi / 9, rel=1e-12)
    assert est.speed_tumbling == pytest.approx(0.698, abs=1e-3)
    assert est.speed_zigzag_max == pytest.approx(0.406, abs=1e-3)
    g = se.Tumbling(xi0=0.0, eta0=1.0)
    v = se.simulate(est.robot, g, omega=est.omega, periods=1).mean_velocity()
    assert np.hypot(*v) == pytest.approx(est.speed_tumbling, rel=1e-10)


def test_example3_starts_from_rest():
    """eq. rest: U = V = xi_t = eta_t = phi_t = sigma = 0 at t = 0 for the smooth start (a
    claim of the paper that holds), but not for the impulsive zigzag."""
    g = se.SmoothStart(psi=0.3, phi_hat=1.2, zeta_hat=0.5, k=3)
    tr = se.simulate(R, g, periods=1, samples=101)
    for q in (tr.U, tr.V, tr.xi_t, tr.eta_t, tr.Omega, tr.sigma):
        assert abs(q[0]) < 1e-13
    imp = se.simulate(R, se.examples.impulsive_start(0.3, 1.2, 0.5, 3), periods=1, samples=101)
    assert abs(imp.Omega[0]) > 0.1
    P = kin.total_momentum(R, tr.phi, tr.U, tr.V, tr.xi, tr.eta, tr.xi_t, tr.eta_t, tr.Omega)
    assert np.max(np.abs(P)) < 1e-13
