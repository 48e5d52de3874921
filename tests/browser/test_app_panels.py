"""The app's shape-space, plots and energy panels in Chromium (issue 8, part 4).

The dot in shape space follows the view's own clock; the readouts equal the library for
several states; the most-efficient button sets the optimum; each panel is drawn in the
browser (no kernel message per frame) and screenshotted for a person to look at
(tests/browser/output/panel_*.png).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_app import APP, open_app
from waits import wait_frame_changes, wait_view_idle

import saucer_edu as se
from saucer_edu import state as st
from saucer_edu.core import energy, shape_space

pytestmark = pytest.mark.browser

STATES = [
    "",
    "psi=0.7&phi_hat=2.4&b1=0.6&a2=0.3&b3=0.2",
    "preset=ex6-engineering",
    "gait=tumbling&xi0=0.3&eta0=-0.2",
]


@pytest.fixture(scope="module")
def app_url(voila_server):
    return voila_server(APP)


def shape_data(pg) -> dict:
    return pg.evaluate("""() => ({...document.querySelector('.saucer-shape-space').dataset,
        simTime: document.querySelector('.saucer-view').dataset.simTime,
        frame: document.querySelector('.saucer-view').dataset.frame,
        kernelMsgs: document.querySelector('.saucer-view').dataset.kernelMsgs})""")


def test_readouts_and_panels_equal_the_library(page_factory, app_url, output_dir):
    for i, query in enumerate(STATES):
        pg = open_app(page_factory, app_url, query)
        s = st.AppState.from_query(query) if query else st.AppState()
        texts = st.readout_texts(st.evaluate(s))
        robot, _ = s.build_robot()
        gait = s.build_gait()
        d = shape_space.displacement_per_period(robot, gait, s.omega)
        shown = pg.inner_text(".saucer-displacement")
        assert shown == texts["displacement"]
        assert float(shown.split()[0]) == pytest.approx(math.hypot(*d), rel=1e-5)
        assert shown.endswith(f"at {math.degrees(math.atan2(d[1] + 0.0, d[0] + 0.0)):.4g}°")
        cot = energy.energy_budget(robot, gait, s.omega).kinetic_energy_ratio
        assert float(pg.inner_text(".saucer-cost-of-transport")) == pytest.approx(cot, rel=1e-4)
        panel = pg.locator(".saucer-shape-space")
        assert panel.is_visible()
        canvas = pg.locator(".saucer-shape-canvas")
        assert canvas.get_attribute("role") == "img"
        label = canvas.get_attribute("aria-label")
        if isinstance(gait, se.Tumbling):
            assert "no loop" in label
        else:
            assert "Shape space" in label and texts["displacement"] in label
        pg.wait_for_function("() => Number(document.querySelector('.saucer-shape-space').dataset.draws) > 0")
        panel.screenshot(path=str(output_dir / f"panel_shape_space_{i}.png"))
        pg.locator(".saucer-plots-toggle").click()
        pg.wait_for_function(
            "() => { const c = document.querySelector('.saucer-charts');"
            " return c && Number(c.dataset.draws) > 0 &&"
            " c.dataset.charts.includes('energy-budget'); }",
            timeout=30_000,
        )
        for c in pg.locator(".saucer-chart").all():
            assert c.get_attribute("role") == "img" and len(c.get_attribute("aria-label")) > 30
        pg.locator(".saucer-charts").screenshot(path=str(output_dir / f"panel_plots_{i}.png"))
        pg.assert_no_console_errors()
        pg.close()


def test_the_dot_follows_playback(page_factory, app_url):
    pg = open_app(page_factory, app_url)
    s = st.AppState()
    gait = s.build_gait()
    period = 2 * math.pi / s.omega
    pg.locator(".saucer-play").click()
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.playing === 'true'")
    seen = []
    for _ in range(8):  # eight different frames of the animation
        wait_frame_changes(pg, int(seen[-1]["frame"]) if seen else 0)
        x = shape_data(pg)
        seen.append(x)
    pg.locator(".saucer-play").click()
    fracs = [float(x["frac"]) for x in seen]
    assert len({round(f, 4) for f in fracs}) >= 6, fracs  # it moves
    for x in seen:
        # the panel is drawn in the view's frame: same simulated time, same phase
        frac = (float(x["simTime"]) / period) % 1.0
        assert float(x["frac"]) == pytest.approx(frac, abs=1e-9) or abs(float(x["frac"]) - frac) > 0.999
        tau = float(x["tau"])
        assert tau == pytest.approx(2 * math.pi * float(x["frac"]), abs=1e-9)
        # the dot sits on the library's loop at that phase (linear between 257 samples)
        assert float(x["phi"]) == pytest.approx(float(gait.phi(tau)), abs=2e-3)
        assert float(x["zeta"]) == pytest.approx(float(gait.zeta(tau)), abs=2e-3)
        assert x["kernelMsgs"] == "0"  # playback sends nothing to the kernel
    # a step moves the dot with the view
    pg.locator(".saucer-step").click()
    wait_view_idle(pg)  # the step is drawn, the panel with it
    x = shape_data(pg)
    assert float(x["frac"]) == pytest.approx((float(x["simTime"]) / period) % 1.0, abs=1e-9)


@pytest.mark.parametrize(("psi", "phi_hat"), [(0.3, 1.84), (1.1, 0.7)])
def test_most_efficient_button_sets_the_optimum(page_factory, app_url, psi, phi_hat):
    pg = open_app(page_factory, app_url, f"psi={psi}&phi_hat={phi_hat}&b1=0.4&a3=0.2")
    pg.locator(".saucer-most-efficient").click()
    best = se.Zigzag.most_efficient(psi, phi_hat, terms=st.HARMONICS)
    robot, _ = st.AppState().build_robot()
    er = best.energy_ratio(robot)
    pg.wait_for_function(
        """(v) => { const e = document.querySelector('.saucer-energy-ratio');
        return e && Math.abs(Number(e.textContent) - v) <= 1e-4 * Math.abs(v); }""",
        arg=er,
        timeout=20_000,
    )
    query = pg.inner_text(".saucer-share-query").lstrip("?")
    shown = st.AppState.from_query(query)
    coeffs = np.array(shown.a + shown.b)
    want = np.array([best.a.get(n, 0.0) for n in range(1, 7)] + [best.b.get(n, 0.0) for n in range(1, 7)])
    np.testing.assert_allclose(coeffs, want, rtol=1e-5, atol=1e-6)
    speed = float(np.hypot(*best.mean_velocity(robot, 1.0)))
    assert float(pg.inner_text(".saucer-mean-speed")) == pytest.approx(speed, rel=1e-5)
    pg.assert_no_console_errors()


def test_panels_fit_a_phone(page_factory, app_url, output_dir):
    pg = page_factory(viewport={"width": 390, "height": 844})
    pg.goto(app_url)
    pg.wait_for_function(
        "() => { const v = document.querySelector('.saucer-view');"
        " return v && Number(v.dataset.draws) > 0; }",
        timeout=90_000,
    )
    pg.locator(".saucer-plots-toggle").click()
    pg.wait_for_function(
        "() => Number(document.querySelector('.saucer-charts')?.dataset.draws) > 0", timeout=30_000
    )
    for sel in (".saucer-shape-space", ".saucer-charts", ".saucer-chart"):
        box = pg.locator(sel).first.bounding_box()
        assert box["x"] >= -1 and box["x"] + box["width"] <= 391, (sel, box)
    pg.locator(".saucer-shape-space").screenshot(path=str(output_dir / "panel_shape_space_phone.png"))


def test_projector_mode_enlarges_the_panels(page_factory, app_url, output_dir):
    pg = open_app(page_factory, app_url)
    pg.locator(".saucer-plots-toggle").click()
    pg.wait_for_function(
        "() => Number(document.querySelector('.saucer-charts')?.dataset.draws) > 0", timeout=30_000
    )
    h0 = pg.locator(".saucer-chart").first.bounding_box()["height"]
    s0 = pg.locator(".saucer-shape-canvas").bounding_box()["height"]
    pg.locator(".saucer-projector-toggle input").check()
    pg.wait_for_function(
        "() => document.querySelector('.saucer-charts').classList.contains('saucer-projector')",
        timeout=20_000,
    )
    # the panels grow (a condition: their new size is laid out on the next frames)
    pg.wait_for_function(
        """([h0, s0]) =>
        document.querySelector('.saucer-chart').getBoundingClientRect().height > h0
        && document.querySelector('.saucer-shape-canvas').getBoundingClientRect().height > s0""",
        arg=[h0, s0],
        timeout=20_000,
    )
    wait_view_idle(pg)
    pg.locator(".saucer-charts").screenshot(path=str(output_dir / "panel_plots_projector.png"))
    pg.locator(".saucer-shape-space").screenshot(path=str(output_dir / "panel_shape_space_projector.png"))
    pg.assert_no_console_errors()
