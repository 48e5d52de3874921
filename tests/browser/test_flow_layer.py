"""The view's fluid layer in the served app: streamlines round the hull and tracer particles.

The toggle ``saucer-flow-toggle`` (off by default) draws the layer; the frame the streamlines
are seen from (lab or body) changes the drawing; playing with the layer on sends nothing to
the kernel; reduced motion stops the tracers; axe-core finds nothing; the canvas description
says what the fluid does. Screenshots: tests/browser/output/flow_*.png.
"""

from __future__ import annotations

import math

import pytest
from test_a11y import assert_no_violations, axe_source  # noqa: F401 - fixture
from test_app import APP, READY, open_app
from waits import wait_frame_changes, wait_view_idle

pytestmark = pytest.mark.browser

FLOW_ON = "() => document.querySelector('.saucer-view').dataset.flow === 'on'"
SEGMENTS = "() => Number(document.querySelector('.saucer-view').dataset.flowSegments || 0)"
# a digest of the canvas, and how many pixels differ from the one remembered by REMEMBER
PIXELS = """() => { const c = document.querySelector('canvas.saucer-canvas');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const ref = window.__refPixels;
  let h = 0, changed = 0;
  for (let i = 0; i < d.length; i += 4) {
    h = (h * 31 + d[i] * 3 + d[i + 1] * 5 + d[i + 2] * 7) % 1000000007;
    if (ref && (Math.abs(d[i] - ref[i]) + Math.abs(d[i + 1] - ref[i + 1])
                + Math.abs(d[i + 2] - ref[i + 2]) > 30)) changed++;
  }
  return {hash: h, changed, total: d.length / 4};
}"""
REMEMBER = """() => { const c = document.querySelector('canvas.saucer-canvas');
  window.__refPixels = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; }"""
TRACERS = "() => document.querySelector('.saucer-view').saucerTracers()"


@pytest.fixture(scope="module")
def app_url(voila_server):
    return voila_server(APP)


def draws(pg) -> int:
    return int(pg.get_attribute(".saucer-view", "data-draws"))


def wait_drawn_after(pg, d0: int) -> None:
    pg.wait_for_function("(d) => Number(document.querySelector('.saucer-view').dataset.draws) > d", arg=d0)
    wait_view_idle(pg)


def turn_on(pg) -> None:
    d0 = draws(pg)
    pg.click(".saucer-flow-toggle")
    pg.wait_for_function(FLOW_ON)
    wait_drawn_after(pg, d0)


def test_the_toggle_draws_the_layer_and_the_frame_changes_it(page_factory, app_url, output_dir):
    pg = open_app(page_factory, app_url)
    toggle = pg.locator(".saucer-flow-toggle")
    assert toggle.get_attribute("aria-pressed") == "false"  # off by default
    assert pg.get_attribute(".saucer-view", "data-flow") == "off"
    assert pg.locator(".saucer-flow-frame").is_hidden()
    wait_view_idle(pg)
    off = pg.evaluate(PIXELS)
    pg.evaluate(REMEMBER)
    turn_on(pg)
    assert toggle.get_attribute("aria-pressed") == "true"
    assert pg.get_attribute(".saucer-view", "data-flow-available") == "true"
    lab = pg.evaluate(PIXELS)
    pg.locator(".saucer-view").screenshot(path=str(output_dir / "flow_lab.png"))
    assert lab["hash"] != off["hash"]
    assert lab["changed"] > 0.03 * lab["total"], lab  # streamlines and tracers
    assert pg.evaluate(SEGMENTS) > 100
    note = pg.inner_text(".saucer-flow-note")
    assert "The flow is round the robot's own ellipse, semi-axes 3 along ξ and 1.5 along η" in note
    assert "differ by the body's own velocity" in note
    assert "does not hold the actuator" not in note
    d0 = draws(pg)
    pg.select_option(".saucer-flow-frame", "body")
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.flowFrame === 'body'")
    wait_drawn_after(pg, d0)
    body = pg.evaluate(PIXELS)
    pg.locator(".saucer-view").screenshot(path=str(output_dir / "flow_body.png"))
    assert body["hash"] not in (lab["hash"], off["hash"])
    assert body["changed"] > 0.03 * body["total"], body
    # off again: the picture without the layer comes back exactly
    d0 = draws(pg)
    toggle.click()
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.flow === 'off'")
    wait_drawn_after(pg, d0)
    assert pg.evaluate(PIXELS)["hash"] == off["hash"]
    pg.assert_no_console_errors()


def test_no_kernel_messages_per_frame_while_playing_with_the_fluid(page_factory, app_url, output_dir):
    pg = open_app(page_factory, app_url)
    turn_on(pg)
    pg.click(".saucer-play")
    wait_frame_changes(pg, 0)
    n_before = len(pg.ws_frames_sent)
    d0, t0 = draws(pg), pg.evaluate(TRACERS)
    pg.wait_for_function(
        "(d) => Number(document.querySelector('.saucer-view').dataset.draws) >= d",
        arg=d0 + 100,
        timeout=60_000,
    )
    sent = pg.ws_frames_sent[n_before:]
    t1 = pg.evaluate(TRACERS)
    pg.locator(".saucer-view").screenshot(path=str(output_dir / "flow_playing.png"))
    pg.click(".saucer-play")
    assert not sent, f"{len(sent)} websocket frames sent during playback: {sent[:5]}"
    assert pg.get_attribute(".saucer-view", "data-kernel-msgs") == "0"
    # the tracers were carried along: they took steps and moved
    assert t1["n"] == t0["n"] > 50 and t1["steps"] > t0["steps"]
    moved = sum(
        math.hypot(x1 - x0, y1 - y0) > 1e-6
        for x0, y0, x1, y1 in zip(t0["X"], t0["Y"], t1["X"], t1["Y"], strict=True)
    )
    assert moved > t0["n"] // 2
    pg.assert_no_console_errors()


def test_the_tracers_run_on_the_views_own_clock(page_factory, app_url):
    """On Playwright's fake clock: the tracers are where the view's simulated time is, at
    every speed (the animation's clock drives them; nothing else does)."""
    pg = page_factory(viewport={"width": 1400, "height": 1000})
    pg.clock.install()
    pg.goto(app_url)
    pg.wait_for_function(READY, timeout=240_000)
    turn_on(pg)
    pg.clock.pause_at(pg.evaluate("Date.now()") + 1000)
    root = pg.locator(".saucer-view")
    pg.click(".saucer-play")
    seen = []
    for speed in ("1", "4"):
        pg.select_option(".saucer-speed", speed)
        pg.clock.run_for(1500)
        t = pg.evaluate(TRACERS)
        sim = float(root.get_attribute("data-sim-time"))
        assert t["s"] == pytest.approx(sim, abs=1e-12), (t["s"], sim)
        seen.append((sim, t["steps"]))
    pg.click(".saucer-play")
    pg.clock.run_for(100)
    assert seen[1][0] > seen[0][0] > 0 and seen[1][1] > seen[0][1] > 0, seen
    t = pg.evaluate(TRACERS)
    pg.clock.run_for(1500)  # paused: the clock runs, the tracers stay
    assert pg.evaluate(TRACERS) == t
    pg.assert_no_console_errors()


def test_reduced_motion_stops_the_tracers(page_factory, app_url):
    pg = open_app(page_factory, app_url, reduced_motion="reduce")
    assert pg.get_attribute(".saucer-view", "data-reduced-motion") == "true"
    wait_view_idle(pg)
    turn_on(pg)
    label = pg.get_attribute(".saucer-canvas", "aria-label")
    assert "tracer particles are stopped because the page asks for reduced motion" in label
    t0 = pg.evaluate(TRACERS)
    pg.click(".saucer-play")  # the student may still play by hand: the body moves, not the dots
    f0 = int(pg.get_attribute(".saucer-view", "data-frame"))
    wait_frame_changes(pg, f0)
    d0 = draws(pg)
    pg.wait_for_function(
        "(d) => Number(document.querySelector('.saucer-view').dataset.draws) >= d",
        arg=d0 + 20,
        timeout=60_000,
    )
    pg.click(".saucer-play")
    t1 = pg.evaluate(TRACERS)
    assert t1["steps"] == t0["steps"] == 0
    assert t1["X"] == t0["X"] and t1["Y"] == t0["Y"]
    assert pg.evaluate(SEGMENTS) > 100  # the streamlines are still drawn
    pg.assert_no_console_errors()


def test_keyboard_description_and_axe(page_factory, app_url, axe_source):  # noqa: F811
    pg = open_app(page_factory, app_url)
    toggle = pg.locator(".saucer-flow-toggle")
    assert toggle.evaluate("(b) => b.tagName") == "BUTTON"
    assert "Fluid" in toggle.inner_text()  # its accessible name
    before = pg.get_attribute(".saucer-canvas", "aria-label")
    assert "Fluid layer" not in before
    toggle.focus()
    pg.keyboard.press("Enter")
    pg.wait_for_function(FLOW_ON)
    label = pg.get_attribute(".saucer-canvas", "aria-label")
    assert "Fluid layer on. Streamlines seen from the lab" in label
    assert "Dots are fluid particles carried by the flow" in label
    assert "The flow is round the robot's own ellipse" in label
    wait_view_idle(pg)
    assert_no_violations(pg, axe_source, "fluid layer on")
    # the frame menu by keyboard, then the canvas key w turns the layer off
    pg.focus(".saucer-flow-frame")
    pg.keyboard.press("ArrowDown")
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.flowFrame === 'body'")
    assert "Streamlines seen from the body" in pg.get_attribute(".saucer-canvas", "aria-label")
    pg.focus(".saucer-canvas")
    pg.keyboard.press("w")
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.flow === 'off'")
    assert toggle.get_attribute("aria-pressed") == "false"
    pg.keyboard.press("?")
    pg.wait_for_selector("dialog.saucer-help[open]")
    assert "show or hide the fluid" in pg.inner_text("dialog.saucer-help")
    pg.keyboard.press("Escape")
    pg.assert_no_console_errors()


def test_a_robot_given_by_masses_draws_its_flow_round_the_ellipse_of_its_added_masses(
    page_factory, app_url, output_dir
):
    pg = open_app(page_factory, app_url, query="robot=physical")
    turn_on(pg)
    note = pg.inner_text(".saucer-flow-note")
    assert "the ellipse whose added masses these are: semi-axes 1.089 along ξ and 0.5443 along η" in note
    assert "This hull does not hold the actuator's whole path" in note
    assert pg.evaluate(SEGMENTS) > 100
    pg.locator(".saucer-view").screenshot(path=str(output_dir / "flow_masses.png"))
    pg.assert_no_console_errors()
