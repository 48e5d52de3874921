"""docs/geometry.md: its tables are the library's current output, and its comparisons hold."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

import saucer_edu as se

ROOT = Path(__file__).resolve().parents[1]


def _tables():
    spec = importlib.util.spec_from_file_location("geometry_tables", ROOT / "docs" / "geometry_tables.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.slow  # recomputes the tables
def test_geometry_tables_are_current():
    mod = _tables()
    text = (ROOT / "docs" / "geometry.md").read_text(encoding="utf-8")
    assert mod.render(text) == text, "run: python docs/geometry_tables.py"
    for name in mod.TABLES:
        assert f"<!-- table:{name} -->" in text
    assert mod.main(["--check"]) == 0


def test_table_gaits_have_equal_effort():
    for g in _tables().budget_gaits().values():
        tau = 2 * np.pi * np.arange(512) / 512
        effort = np.mean(g.xi_tau(tau) ** 2 + g.eta_tau(tau) ** 2)
        assert effort == pytest.approx(0.5, rel=1e-13)


def test_the_comparisons_the_text_makes():
    mod = _tables()
    robot = se.examples.default_robot()
    b = {name.split(",")[0]: (g, bb) for name, (g, bb) in mod._budgets().items()}
    tumb, simple = b["tumbling"][1], b["simplest zigzag"][1]
    best_g, best = b["most efficient zigzag"]
    smooth = b["smooth start"][1]
    # almost all the kinetic energy is in the actuator's spin
    assert all(x.fractions()["actuator_spin"] > 0.99 for _, x in b.values())
    # tumbling: cheapest and fastest of the four
    assert tumb.kinetic_energy_ratio == min(x.kinetic_energy_ratio for _, x in b.values())
    assert tumb.mean_speed == max(x.mean_speed for _, x in b.values())
    # most efficient: smaller energy ratio, larger cost, larger phi_hat, more turning energy
    simple_g = b["simplest zigzag"][0]
    assert best_g.energy_ratio(robot) < simple_g.energy_ratio(robot)
    assert best.kinetic_energy_ratio > simple.kinetic_energy_ratio
    assert best_g.phi_hat > simple_g.phi_hat
    for k in ("body_rotation", "fluid_added_inertia", "actuator_spin"):
        assert getattr(best, k) > getattr(simple, k), k
    # the free constant L_total = -j sigma-bar: tumbling's spin is mostly its mean, the zigzags'
    # has none, so only tumbling's ratio changes (and by orders of magnitude)
    for name, (g, bb) in b.items():
        sbar = mod.mean_spin(robot, g)
        bl = se.energy_budget(robot, g, L_total=-robot.j * sbar)
        if name == "tumbling":
            assert bl.kinetic_energy_ratio < 1e-2 * bb.kinetic_energy_ratio
        else:
            assert abs(sbar) < 1e-9
            assert bl.kinetic_energy_ratio == pytest.approx(bb.kinetic_energy_ratio, rel=1e-9)
    # the coasting yardstick of the text: 1.5 along xi, 3 along eta
    assert se.energy.coasting_ratio(robot) == pytest.approx((1.5, 3.0), rel=1e-12)
    # the smooth start costs most
    assert smooth.kinetic_energy_ratio == max(x.kinetic_energy_ratio for _, x in b.values())
    # the even family wins at phi_hat = 3 with all harmonics too
    So, Se = se.bessel_sums(3.0, None)
    assert Se > So
