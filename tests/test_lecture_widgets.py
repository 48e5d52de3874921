"""The focused lecture widgets show what the library computes, and survive bad input.

Each test sets the sliders in code (as a student would drag them), then compares the
widget's numbers and readout with ``saucer_edu.core`` called directly.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu import lecture_widgets as lw
from widget_support import from_browser

pytestmark = pytest.mark.slow  # draws every lecture widget's figure


def _number_after(text: str, key: str) -> float:
    tail = text.split(key, 1)[1].strip()
    token = tail.split()[0].strip(",;():°")
    return float(token)


def test_added_mass_widget_gives_the_robots_lambdas():
    w = lw.added_mass()
    w.set(mu1=0.4, mu2=1.6)
    r = se.Robot(M=1.0, m=0.5, mu1=0.4, mu2=1.6, J_body=0.25, J_fluid=0.1, j=0.02)
    assert w.result["Lambda"] == pytest.approx(r.Lambda, rel=1e-14)
    assert _number_after(w.readout, "Λ = λ2 − λ1 =") == pytest.approx(r.Lambda, abs=1e-4)
    w.set(mu2=0.4)  # a circle: equal added masses
    assert w.result["Lambda"] == 0.0 and "no swimming" in w.readout
    assert w.image.value[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    "mu1, mu2, shape",
    [
        (0.5, 2.0, "long along ξ, aspect 2 : 1"),
        (2.0, 0.5, "long along η, aspect 2 : 1"),
        (0.8, 0.8, "a circle"),
        (0.0, 3.0, "a flat plate along ξ"),
        (0.0, 0.0, "no fluid"),
    ],
)
def test_added_mass_widget_draws_the_hull_the_added_masses_imply(mu1, mu2, shape):
    """An ellipse of semi-axes a (along xi), b (along eta) has mu1 = rho pi b^2 and
    mu2 = rho pi a^2 (Robot.from_ellipse): the drawn hull has a / b = sqrt(mu2 / mu1)."""
    w = lw.added_mass()
    w.set(mu1=mu1, mu2=mu2)
    assert shape in w.readout
    hull = w.result["hull"]
    if mu1 > 0 and mu2 > 0:
        a, b = hull
        assert max(a, b) == 1.0 and a / b == pytest.approx(math.sqrt(mu2 / mu1), rel=1e-14)
        ell = se.Robot.from_ellipse(mass_ratio=0.5, aspect=a / b)
        assert ell.mu2 / ell.mu1 == pytest.approx(mu2 / mu1, rel=1e-12)
    elif mu1 == mu2 == 0:
        assert hull is None
    assert w.image.value[:4] == b"\x89PNG"


@pytest.mark.parametrize("xi0, eta0", [(0.4, -0.25), (0.0, 0.8), (-0.6, 0.1)])
def test_tumbling_widget_heading_is_lambda_eta0_xi0(xi0, eta0):
    w = lw.tumbling()
    w.set(xi0=xi0, eta0=eta0)
    R = se.examples.default_robot()
    V = se.Tumbling(xi0=xi0, eta0=eta0).mean_velocity(R)
    assert np.allclose(w.result["V"], R.Lambda * np.array([eta0, xi0]), rtol=1e-13)
    assert _number_after(w.readout, "heading") == pytest.approx(math.degrees(math.atan2(V[1], V[0])), abs=0.5)
    # the path drawn is the library's exact trajectory: its mean velocity is V
    assert np.allclose(w.result["path"].mean_velocity(), V, atol=1e-12)


@pytest.mark.parametrize("psi_deg", [0.0, 45.0, -120.0])
def test_rail_widget_closed_form_equals_simulation(psi_deg):
    w = lw.rail()
    w.set(psi_deg=psi_deg)
    g = se.examples.simplest_zigzag(math.radians(psi_deg), 1.2, 1.0)
    R = se.examples.default_robot()
    V_sim = se.simulate(R, g, periods=1).mean_velocity()
    assert np.allclose(w.result["V"], V_sim, atol=1e-12)
    assert np.allclose(w.result["V_sim"], V_sim, atol=1e-12)


def test_bessel_widget_optimum_and_reversal():
    w = lw.bessel()
    opt = se.examples.simplest_optimum()
    w.set(phi_hat=round(opt.phi_hat, 2))
    R = se.examples.default_robot()
    g = se.examples.simplest_zigzag(0.3, round(opt.phi_hat, 2), 1.0)
    assert w.result["speed"] == pytest.approx(np.hypot(*g.mean_velocity(R)), rel=1e-14)
    assert _number_after(w.readout, "energy ratio") == pytest.approx(g.energy_ratio(), rel=1e-3)
    assert "reversed" not in w.readout
    w.set(phi_hat=4.5)  # beyond the first zero of J1 (3.8317)
    assert "reversed" in w.readout
    assert _number_after(w.readout, "swings ±") == pytest.approx(math.degrees(4.5), abs=0.5)


def test_epsilon_widget_quarter_speed_when_eps_halves():
    w = lw.epsilon()
    w.set(log10_eps=math.log10(0.02))
    s1 = w.result["speed_sim"]
    w.set(log10_eps=math.log10(0.01))
    s2 = w.result["speed_sim"]
    assert s1 / s2 == pytest.approx(4.0, rel=1e-3)
    g = se.examples.simplest_zigzag(0.3, 0.01, 0.01)
    assert s2 == pytest.approx(np.hypot(*g.mean_velocity(se.examples.default_robot())), rel=1e-9)


def test_engineering_widget_speed_and_fit():
    w = lw.engineering()
    w.set(frequency_hz=1.0, amplitude_cm=20.0)
    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=0.5)
    V = se.Tumbling(xi0=0.0, eta0=0.2).mean_velocity(robot, 2 * math.pi)
    assert w.result["speed"] == pytest.approx(np.hypot(*V), rel=1e-14)
    assert not w.result["fits"] and "does NOT fit" in w.readout  # 20 cm + 8.3 cm > 25 cm
    # the disc radius is the robot's own: j = m r^2 / 2, r = beta / 3 by default
    assert w.result["r"] == pytest.approx(robot.semi_axes[1] / 3, rel=1e-12)
    w.set(amplitude_cm=16.0)
    assert w.result["fits"]
    assert w.result["tip_speed"] == pytest.approx(2 * math.pi * 0.5)


@pytest.mark.parametrize("k, right", [(3, False), (5, True), (7, False), (9, True), (11, False)])
def test_smooth_start_widget_says_when_the_print_is_right(k, right):
    w = lw.smooth_start_k()
    w.set(k=k)
    assert w.result["corrected"] == pytest.approx(w.result["simulated"], abs=1e-12)
    assert ("is right" in w.readout) is right


def test_browser_values_are_untrusted():
    w = lw.bessel()
    before = dict(w.values()), w.readout
    from_browser(w.sliders["phi_hat"], {"value": "not a number"})
    assert "not a number" in w.message.value
    from_browser(w.sliders["phi_hat"], {"value": 1e9})
    assert "between" in w.message.value
    from_browser(w.sliders["phi_hat"], {"value": -0.5})
    assert "between" in w.message.value
    from_browser(w.sliders["phi_hat"], {"max": 1e9})  # only a slider's value may change
    assert "not allowed" in w.message.value and w.sliders["phi_hat"].max == lw.PHI_HAT_MAX
    from_browser(w.image, {"value": b"x"})  # nor anything else of the widget
    assert "not allowed" in w.message.value
    assert (w.values(), w.readout) == before  # nothing changed, still working
    w.set(phi_hat=2.0)
    assert w.message.value == "" and w.result["gait"].phi_hat == 2.0
    with pytest.raises(ValueError, match="no slider named"):
        w.set(omega=3.0)
    k = lw.smooth_start_k()
    from_browser(k.sliders["k"], {"value": 4.0})  # in range but not odd: the library refuses
    assert "k must be an odd integer" in k.message.value and k.values() == {"k": 3.0}


def test_every_lecture_has_its_widget_and_notebook_uses_it():
    from pathlib import Path

    import nbformat

    LECTURES = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))
    assert len(LECTURES) == len(lw.BY_LECTURE)
    for path in LECTURES:
        n = int(path.name[:2])
        code = "\n".join(c.source for c in nbformat.read(path, as_version=4).cells if c.cell_type == "code")
        assert f"lecture_widgets.{lw.BY_LECTURE[n].__name__}(" in code, path.name


def test_static_snapshot_for_pages_without_a_kernel():
    """Beside the live view, a widget offers its state as HTML (the course site shows it)."""
    w = lw.bessel()
    w.set(phi_hat=2.5)
    bundle = w._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    html = bundle["text/html"]
    assert "φ̂ [rad] = 2.5" in html and "data:image/png;base64," in html
    assert "energy ratio" in html and "static snapshot" in html


def test_drag_widget_shows_the_library_and_says_what_happens():
    w = lw.drag()
    robot = se.examples.default_robot()
    gait = se.examples.simplest_zigzag(0.3, se.examples.simplest_optimum().phi_hat, 1.0)
    ideal = float(np.hypot(*gait.mean_velocity(robot)))
    assert w.result["steady"] is None and "no drag" in w.readout  # starts without drag
    assert np.allclose(w.result["speeds"], ideal, rtol=1e-8)
    w.set(c_xi=0.05, c_eta=0.05)  # isotropic: it stops
    assert w.result["speeds"][-1] < 1e-4 * ideal and w.result["steady"] == pytest.approx(0, abs=1e-12)
    w.set(c_xi=0.3, c_eta=0.3)  # stopped to round-off after 60 periods: the readout says 0
    assert w.result["speeds"][-1] < 1e-12 * w.result["speeds"].max()
    assert ", 0 in period 60\n" in w.readout
    w.set(c_xi=0.05, c_eta=0.2)  # anisotropic: it drifts
    steady = np.hypot(*se.steady_mean_velocity(robot, gait, 1.0, se.LinearDrag(0.05, 0.2)))
    assert w.result["steady"] == pytest.approx(steady, rel=1e-12)
    assert _number_after(w.readout, "after long times") == pytest.approx(steady, abs=1e-4)
    per = se.mean_velocity_per_period(robot, gait, 1.0, se.LinearDrag(0.05, 0.2), lw.DRAG_PERIODS)
    assert np.allclose(w.result["speeds"], np.hypot(per[:, 0], per[:, 1]), rtol=1e-12)
    from_browser(w.sliders["c_eta"], {"value": -0.1})  # refused, still working
    assert "between" in w.message.value and w.values() == {"c_xi": 0.05, "c_eta": 0.2}


def test_flow_widget_energy_is_computed_from_the_flow_and_equals_the_added_masses():
    w = lw.flow()
    for setting in (
        {"U": 1.0, "V": 0.0, "Omega": 0.0},
        {"U": 0.0, "V": 1.0},
        {"U": 0.3, "V": -0.7, "Omega": 1.3},
        {"aspect": 3.5},
    ):
        w.set(**setting)
        v = w.values()
        r = se.Robot.from_ellipse(mass_ratio=0.5, aspect=v["aspect"], alpha=0.5)
        T = 0.5 * (r.mu1 * v["U"] ** 2 + r.mu2 * v["V"] ** 2 + r.J_fluid * v["Omega"] ** 2)
        assert w.result["energy"] == pytest.approx(T, rel=1e-10)
        assert w.result["energy"] == pytest.approx(w.result["flow"].kinetic_energy(), rel=1e-14)
        assert _number_after(w.readout, "T =") == pytest.approx(T, rel=1e-3)
        assert w.image.value[:4] == b"\x89PNG"
    w.set(U=0.0, V=0.0, Omega=1.0, aspect=1.0)  # a turning circle
    assert w.result["energy"] == 0.0 and "no fluid moves" in w.readout
    w.set(U=0.7, V=0.7, Omega=0.0, aspect=2.0)
    angle = _number_after(w.readout, "impulse points at")
    assert angle == pytest.approx(math.degrees(math.atan(4.0)), abs=0.5)
    from_browser(w.sliders["aspect"], {"value": 0.2})  # below the slider: refused, still working
    assert "between" in w.message.value and w.values()["aspect"] == 2.0


def test_flow_pictures_draw_what_the_library_computes():
    from matplotlib.figure import Figure

    from saucer_edu import plots

    robot = se.Robot.from_ellipse(mass_ratio=0.5, aspect=2.0, alpha=0.5)
    fig = Figure()
    ax = fig.add_subplot()
    plots.flow_field(se.hull_flow(robot, 1.0, 0.0, 0.0), ax=ax, frame="body")
    mesh = ax.collections[0]
    speed = mesh.get_array()
    assert np.ma.count_masked(speed) > 0  # inside the hull: no colour
    # seen from the body, the fluid is fastest beside the hull: U (1 + β/α) = 1.5 m/s exactly there
    assert 0.97 * 1.5 < float(speed.max()) <= 1.5 * (1 + 1e-12)
    circle = se.Robot.from_ellipse(mass_ratio=0.5, aspect=1.0, alpha=0.5)
    # a turning circle: no flow, no streamlines, still a picture
    plots.flow_field(se.hull_flow(circle, 0.0, 0.0, 2.0), ax=Figure().add_subplot())
    g = se.examples.simplest_zigzag(0.3, 1.84, 0.15)
    fig = plots.one_period(robot, g, omega=2 * math.pi, instants=4)
    assert len(fig.axes) == 2 * 4 + 1 + 1  # flow row, shape row, impulse, colour bar
    with pytest.raises(ValueError, match="instants"):
        plots.one_period(robot, g, instants=3)
