"""Write the tables of docs/geometry.md from the library (every number there comes from here).

    python docs/geometry_tables.py          # rewrite the tables in docs/geometry.md
    python docs/geometry_tables.py --check  # exit 1 if the file is not current

``tests/test_docs_tables.py`` runs the check.
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np
from scipy import optimize, special

import saucer_edu as se

DOC = Path(__file__).with_name("geometry.md")
EFFORT = 1.0  # sum(a_n^2 + b_n^2): the simplest gait with b_1 = 1


def _g(x: float, digits: int = 4) -> str:
    if math.isinf(x):
        return "∞"
    return f"{x:.{digits}g}"


def _coeffs(g: se.Zigzag) -> str:
    parts = [f"a_{n}={c:.4f}" for n, c in sorted(g.a.items())]
    parts += [f"b_{n}={c:.4f}" for n, c in sorted(g.b.items())]
    return ", ".join(parts)


def table_most_efficient() -> str:
    """Side by side: the paper's simplest gait and the most efficient ones, at equal effort."""
    x1, r1 = se.best_phi_hat(1)
    x6, r6 = se.best_phi_hat(6)
    xi, ri = se.best_phi_hat(None)
    simple = se.Zigzag(psi=0.0, phi_hat=x1, b={1: 1.0})
    best6 = se.Zigzag.most_efficient(psi=0.0, phi_hat=x6, terms=6)
    So_inf = float(se.bessel_sums(xi, None)[0])
    # fewest harmonics whose optimum is within 1e-3 and 1e-6 of the all-harmonics one
    need = {}
    for tol in (1e-3, 1e-6):
        need[tol] = next(n for n in range(1, 65) if se.best_phi_hat(n)[1] - ri <= tol * ri)
    nz6 = len(best6.a) + len(best6.b)
    rows = [
        ("best φ̂ [rad]", _g(x1, 6), _g(x6, 6), _g(xi, 6)),
        ("energy ratio ⟨Ṽ*²⟩/V̄*²", _g(r1), _g(r6), _g(ri)),
        ("speed at equal effort, V̄*/(ω\\|Λ\\|)", _g(simple.W()[1]), _g(best6.W()[1]), _g(math.sqrt(So_inf))),
        (
            "speed relative to the simplest gait",
            "1",
            _g(best6.W()[1] / simple.W()[1]),
            _g(math.sqrt(So_inf) / simple.W()[1]),
        ),
        ("non-zero coefficients", "1 (b_1)", f"{nz6} ({_coeffs(best6)})", "all b_odd ∝ J_n(φ̂)"),
        (
            "highest harmonic needed (optimum within 1e-3 / 1e-6 of the limit)",
            "—",
            f"{need[1e-3]} / {need[1e-6]}",
            "—",
        ),
    ]
    head = (
        "| | simplest gait (Example 2) | most efficient, `terms=6` | most efficient, "
        "all harmonics |\n|---|---|---|---|\n"
    )
    return head + "".join(f"| {a} | {b} | {c} | {d} |\n" for a, b, c, d in rows)


def table_convergence() -> str:
    """Least energy ratio and best amplitude against the highest harmonic allowed."""
    _, ri = se.best_phi_hat(None)
    out = "| highest harmonic N | best φ̂ [rad] | least energy ratio | excess over all harmonics |\n"
    out += "|---|---|---|---|\n"
    for n in (1, 3, 5, 7, 9):
        x, r = se.best_phi_hat(n)
        out += f"| {n} | {_g(x, 6)} | {_g(r, 6)} | {_g(r - ri, 2)} |\n"
    return out


def _smooth_best_phi_hat() -> float:
    res = optimize.minimize_scalar(
        lambda x: -(special.j1(x) + special.jv(3, x)),
        bounds=(0.5, 4.0),
        method="bounded",
        options={"xatol": 1e-12},
    )
    return float(res.x)


def budget_gaits() -> dict[str, se.Gait]:
    """The four gaits compared, all at the effort <xi_tau^2 + eta_tau^2> = 1/2."""
    r = math.sqrt(EFFORT / 2.0)
    return {
        "tumbling, r = 1/√2": se.Tumbling(xi0=r, eta0=0.0),
        "simplest zigzag, b_1 = 1": se.Zigzag(psi=0.0, phi_hat=se.best_phi_hat(1)[0], b={1: 1.0}),
        "most efficient zigzag, terms=6": se.Zigzag.most_efficient(
            psi=0.0, phi_hat=se.best_phi_hat(6)[0], terms=6
        ),
        "smooth start, k = 3, ζ̂ = 1/√2": se.SmoothStart(
            psi=0.0, phi_hat=_smooth_best_phi_hat(), zeta_hat=r, k=3
        ),
    }


def _budgets() -> dict[str, tuple[se.Gait, se.EnergyBudget]]:
    robot = se.examples.default_robot()
    return {name: (g, se.energy_budget(robot, g, omega=1.0)) for name, g in budget_gaits().items()}


def table_energy() -> str:
    """Mean kinetic energy of each part, in units of (M + m) omega^2 L^2."""
    head = ["gait", "φ̂ [rad]"] + list(se.ENERGY_PARTS.values()) + ["total ⟨T⟩"]
    out = "| " + " | ".join(head) + " |\n|" + "---|" * len(head) + "\n"
    for name, (g, b) in _budgets().items():
        ph = "—" if isinstance(g, se.Tumbling) else _g(g.phi_hat, 4)
        cells = [name, ph] + [_g(x) for x in b.parts().values()] + [_g(b.total)]
        out += "| " + " | ".join(cells) + " |\n"
    return out


def mean_spin(robot: se.Robot, gait: se.Gait) -> float:
    """The mean self-rotation sigma-bar of a gait over a period [rad per time unit]."""
    tau = 2 * np.pi * np.arange(4096) / 4096
    return float(np.mean(gait.sigma(robot, tau, 1.0)))


def table_cost() -> str:
    """Speed, the paper's energy ratio, and the kinetic-energy ratio: with L_total = 0, without
    the spin part, and with the mean spin removed (L_total = -j sigma-bar)."""
    robot = se.examples.default_robot()
    head = [
        "gait",
        "mean speed V̄/(ωL)",
        "energy ratio (paper)",
        "actuator spin share",
        "kinetic-energy ratio (L = 0)",
        "without the spin part",
        "σ̄/ω",
        "kinetic-energy ratio (L = −jσ̄)",
    ]
    out = "| " + " | ".join(head) + " |\n|" + "---|" * len(head) + "\n"
    for name, (g, b) in _budgets().items():
        ref = 0.5 * b.total_mass * b.mean_speed**2
        sbar = mean_spin(robot, g)
        b_l = se.energy_budget(robot, g, L_total=-robot.j * sbar)
        cells = [
            name,
            _g(b.mean_speed),
            _g(g.energy_ratio(robot)),
            f"{100 * b.fractions()['actuator_spin']:.4g} %",
            _g(b.kinetic_energy_ratio),
            _g((b.total - b.actuator_spin) / ref),
            _g(sbar if abs(sbar) > 1e-9 * robot.J / robot.j else 0.0),
            _g(b_l.kinetic_energy_ratio),
        ]
        out += "| " + " | ".join(cells) + " |\n"
    return out


def table_robot() -> str:
    r = se.examples.default_robot()
    vals = [
        ("M", r.M),
        ("m", r.m),
        ("μ₁", r.mu1),
        ("μ₂", r.mu2),
        ("J^b", r.J_body),
        ("J^f", r.J_fluid),
        ("j", r.j),
        ("λ₁", r.lambda1),
        ("λ₂", r.lambda2),
        ("Λ", r.Lambda),
    ]
    return (
        "| "
        + " | ".join(k for k, _ in vals)
        + " |\n|"
        + "---|" * len(vals)
        + "\n| "
        + " | ".join(_g(x) for _, x in vals)
        + " |\n"
    )


TABLES = {
    "most-efficient": table_most_efficient,
    "convergence": table_convergence,
    "robot": table_robot,
    "energy": table_energy,
    "cost": table_cost,
}


def render(text: str) -> str:
    """``text`` with every ``<!-- table:NAME -->...<!-- /table -->`` block regenerated."""

    def repl(m: re.Match) -> str:
        return f"<!-- table:{m.group(1)} -->\n{TABLES[m.group(1)]()}<!-- /table -->"

    return re.sub(r"<!-- table:([a-z-]+) -->\n.*?<!-- /table -->", repl, text, flags=re.S)


def main(argv: list[str]) -> int:
    text = DOC.read_text(encoding="utf-8")
    new = render(text)
    if "--check" in argv:
        if new != text:
            print(f"{DOC.name} is not current: run python docs/geometry_tables.py")
            return 1
        return 0
    DOC.write_text(new, encoding="utf-8")
    np.set_printoptions(precision=4)
    print(new)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
