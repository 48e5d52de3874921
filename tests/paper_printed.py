"""Formulas exactly as the paper prints them, kept only to show that they disagree
with the equations of motion (see docs/errata.md). Never used by the library."""

from __future__ import annotations

import numpy as np

import saucer_edu as se
from saucer_edu.core import examples


def lambda2_printed(r: se.Robot) -> float:
    """Sec. 2 prints M_2 = M^b + mu_1."""
    return r.m / (r.m + r.M + r.mu1)


def sigma_phi_tilde_printed(r: se.Robot, g: se.ExactGait, tau, omega: float):
    """Eq. phi-tilde as printed: numerator d1 xi_tau eta_tau - d2 xi_tau eta_tau - j sigma/omega."""
    xt, et = g.xi_tau(tau), g.eta_tau(tau)
    xi, eta = g.xi(tau), g.eta(tau)
    den = r.delta1 * eta**2 + r.delta2 * xi**2 + r.J
    return (omega / r.j) * (r.delta1 * xt * et - r.delta2 * xt * et - g.phi_tau(tau) * den)


def V_star_UV_printed(r: se.Robot, g: se.Zigzag, tau, omega: float):
    """Eq. UV as printed: omega Lambda zeta_tau (cos(psi - phi), +sin(psi - phi))."""
    k = omega * r.Lambda * g.zeta_tau(tau)
    d = g.psi - g.phi(tau)
    return np.array([k * np.cos(d), k * np.sin(d)])


def oscillatory_energy_printed(r: se.Robot, g: se.Zigzag, omega: float) -> float:
    """Eq. energy as printed: omega^2 Lambda^2 sum(a^2+b^2)/2 - W1^2 - W2^2."""
    W1, W2 = g.W()
    return (omega * r.Lambda) ** 2 * g.mean_square_zeta_tau() - W1**2 - W2**2


def kappas_printed(r: se.Robot, psi: float) -> tuple[float, float]:
    """Eq. dotphi1 as printed: 2k1 = d^- sin 2psi, 2k2 = d^+ - d^- cos 2psi."""
    dp, dm = r.delta2 + r.delta1, r.delta2 - r.delta1
    return 0.5 * dm * np.sin(2 * psi), 0.5 * (dp - dm * np.cos(2 * psi))


def sigma_dotphi1_printed(r: se.Robot, g: se.Zigzag, tau, omega: float):
    """Eq. dotphi1 with the printed kappas."""
    k1, k2 = kappas_printed(r, g.psi)
    z = g.zeta(tau)
    return (omega / r.j) * (k1 * z * g.zeta_tau(tau) - g.phi_tau(tau) * (r.J + k2 * z * z))


def rail_psi_printed(case: str, Lambda: float, omega: float, W1: float, W2: float, psi: float):
    """Eq. rail-psi as printed (with the leading minus signs)."""
    if case == "W1=0":
        return -omega * Lambda * W2 * np.array([np.sin(psi), np.cos(psi)])
    return -omega * Lambda * W1 * np.array([np.cos(psi), -np.sin(psi)])


def sigma_sin_printed(
    r: se.Robot, tau, omega: float, psi: float, phi_hat: float, b1: float, kappas=kappas_printed
):
    """Eq. sigma-sin as printed: 2 j sigma / omega = -phi^(2J + k2 b1^2) cos tau
    + k1 b1^2 sin 2 tau + k2 b1^2 phi^ cos 3 tau."""
    k1, k2 = kappas(r, psi)
    b2 = b1 * b1
    return (
        omega
        / (2 * r.j)
        * (
            -phi_hat * (2 * r.J + k2 * b2) * np.cos(tau)
            + k1 * b2 * np.sin(2 * tau)
            + k2 * b2 * phi_hat * np.cos(3 * tau)
        )
    )


def WJ_printed(Lambda: float, omega: float, psi: float, phi_hat: float, zeta_hat: float, k: int):
    """Eq. WJ as printed: omega Lambda zeta^ (J1 - Jk) (sin psi, cos psi)."""
    s = examples.smooth_start_speed_as_printed(Lambda, omega, phi_hat, zeta_hat, k)
    return s * np.array([np.sin(psi), np.cos(psi)])


EXAMPLE2_ENERGY_RATIO_PRINTED = 0.16
