"""SaucerView served by Voila, driven in headless Chromium.

Run: ``python -m pytest tests/browser -x -q``. Screenshots go to ``tests/browser/output/``.

Every wait is a condition (a frame has changed, the view is idle). Where a test needs time
itself to pass -- the playback rate, frames per animation frame -- the page runs on
Playwright's fake clock (``page.clock``), advanced by exact amounts, so the result does not
depend on how loaded the machine is. The frame rate on real time is a benchmark
(``benchmarks/bench_app.py``), not a test.
"""

from __future__ import annotations

import math

import pytest
from waits import wait_frame_changes, wait_playing, wait_view_idle

try:
    from playwright.sync_api import expect
except ImportError:  # the `browser` fixture skips (or, in CI, fails) with a clear reason
    expect = None

pytestmark = pytest.mark.browser

NOTEBOOK = "tests/browser/view_demo.ipynb"
TWO_PI = 2 * math.pi
# demo notebook: 2000 samples over 4 periods of 2*pi, endpoint included
N_SAMPLES = 2000
SAMPLES_PER_LOOP = N_SAMPLES - 1
# SaucerView default: one period takes 4 s of wall-clock time at 1x
SIM_PER_WALL_S = TWO_PI / 4.0

# the demo notebook shows two views: the zigzag (rail) one first, the tumbling one second
READY_JS = """() => {
  const views = document.querySelectorAll('.saucer-view');
  return views.length === 2 && [...views].every(
    (e) => Number(e.dataset.nSamples) > 0 && Number(e.dataset.draws) > 0);
}"""

PIXELS_JS = """(root) => {
  const c = root.querySelector("canvas.saucer-canvas");
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const near = (i, r, g, b, tol) =>
    Math.abs(d[i] - r) <= tol && Math.abs(d[i + 1] - g) <= tol && Math.abs(d[i + 2] - b) <= tol;
  let total = 0, ink = 0, blue = 0, orange = 0, green = 0, vermillion = 0;
  for (let i = 0; i < d.length; i += 4) {
    total++;
    if (!near(i, 246, 249, 252, 12)) ink++;
    if (near(i, 0, 114, 178, 40)) blue++;
    if (near(i, 230, 159, 0, 40)) orange++;
    if (near(i, 0, 158, 115, 40)) green++;
    if (near(i, 213, 94, 0, 40)) vermillion++;
  }
  return {w: c.width, h: c.height, total, ink, blue, orange, green, vermillion};
}"""

FAKE_RUN_MS = 2000  # fake-clock time a rate is measured over [ms]
FAKE_FRAME_MS = 16  # Playwright's fake clock runs an animation frame every 16 ms


@pytest.fixture(scope="module")
def demo_url(voila_server):
    return voila_server(NOTEBOOK)


@pytest.fixture
def clocked(page_factory, demo_url):
    """The demo page on Playwright's fake clock, paused once both views are drawn.

    Time then passes only when the test says so (``page.clock.run_for``), which fires every
    timer and animation frame due in that span, in order.
    """
    pg = page_factory()
    pg.clock.install()
    pg.goto(demo_url)
    pg.wait_for_function(READY_JS, timeout=60_000)
    pg.clock.pause_at(pg.evaluate("Date.now()") + 1000)
    return pg


def sim_rate(pg, root) -> tuple[float, float]:
    """Simulated time and frames drawn per second of (fake) wall-clock time."""
    s0, d0 = float(data(root, "sim-time")), int(data(root, "draws"))
    pg.clock.run_for(FAKE_RUN_MS)
    s1, d1 = float(data(root, "sim-time")), int(data(root, "draws"))
    return (s1 - s0) / (FAKE_RUN_MS / 1000), (d1 - d0) / (FAKE_RUN_MS / 1000)


@pytest.fixture
def view(page, demo_url):
    """The first SaucerView of the demo notebook, rendered and drawn once."""
    page.goto(demo_url)
    page.wait_for_selector(".saucer-view", timeout=60_000)
    page.wait_for_function(READY_JS, timeout=60_000)
    return page.locator(".saucer-view").first


def data(root, key: str) -> str:
    return root.get_attribute(f"data-{key}")


def frame(root) -> int:
    return int(data(root, "frame"))


def click(root, cls: str) -> None:
    root.locator(f".{cls}").click()


def scrub_to(root, index: int) -> None:
    root.locator(".saucer-scrubber").evaluate(
        "(el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', {bubbles: true})); }",
        index,
    )


def test_renders_without_console_errors(page, view, output_dir):
    assert data(view, "n-samples") == str(N_SAMPLES)
    assert data(view, "frame") == "0"
    assert data(view, "kernel-msgs") == "0"
    assert data(view, "kernel-msgs-hooked") == "true"  # the counter really wraps the model
    for cls in (
        "saucer-play",
        "saucer-step",
        "saucer-step-back",
        "saucer-speed",
        "saucer-scrubber",
        "saucer-reset",
        "saucer-time",
    ):
        assert view.locator(f".{cls}").count() == 1, cls
    assert "t = 0.00 s" in view.locator(".saucer-time").inner_text()
    px = view.evaluate(PIXELS_JS)
    # crisp: backing store matches CSS size x devicePixelRatio (1 here)
    box = view.locator("canvas.saucer-canvas").bounding_box()
    assert px["w"] == round(box["width"]) and px["h"] == 420
    assert px["ink"] > 0.03 * px["total"], px  # grid, body, legend ...
    for colour in ("blue", "orange", "green", "vermillion"):  # body, actuator, arrows
        assert px[colour] > 30, (colour, px)
    view.screenshot(path=str(output_dir / "view_initial.png"))
    page.screenshot(path=str(output_dir / "page_full.png"), full_page=True)
    page.assert_no_console_errors()
    # the only external requests are Voila's Font Awesome style sheets (stubbed)
    assert all("fontawesome" in u for u in page.external_requests), page.external_requests


def test_play_advances_and_pause_stops(page, view, output_dir):
    click(view, "saucer-play")
    wait_frame_changes(page, 0)
    assert data(view, "playing") == "true"
    assert view.locator(".saucer-play").get_attribute("aria-pressed") == "true"
    view.screenshot(path=str(output_dir / "view_playing.png"))
    click(view, "saucer-play")  # pause
    wait_view_idle(page)  # the frame loop has stopped: no frame is scheduled any more
    assert data(view, "playing") == "false"
    assert frame(view) > 0 and float(data(view, "sim-time")) > 0
    page.assert_no_console_errors()


def test_step_forward_and_back(page, view):
    click(view, "saucer-reset")
    assert frame(view) == 0
    for expected in (1, 2, 3):
        click(view, "saucer-step")
        assert frame(view) == expected
    click(view, "saucer-step-back")
    assert frame(view) == 2
    # stepping across the loop end continues into the next period-loop, and back
    scrub_to(view, SAMPLES_PER_LOOP - 1)
    assert frame(view) == SAMPLES_PER_LOOP - 1
    click(view, "saucer-step")
    assert frame(view) == 0 and data(view, "loop") == "1"
    click(view, "saucer-step-back")
    assert frame(view) == SAMPLES_PER_LOOP - 1 and data(view, "loop") == "0"
    # Reset goes back to t = 0
    click(view, "saucer-reset")
    assert frame(view) == 0 and float(data(view, "sim-time")) == 0.0
    # step back at t = 0 stays at 0
    click(view, "saucer-step-back")
    assert frame(view) == 0
    page.assert_no_console_errors()


def test_speed_select_changes_rate(clocked):
    pg = clocked
    view = pg.locator(".saucer-view").first
    speed = view.locator(".saucer-speed")
    assert speed.input_value() == "1"
    click(view, "saucer-play")
    pg.clock.run_for(100)  # the first frame after play has no time step
    rates = {}
    for choice in ("1", "4", "0.25"):
        speed.select_option(choice)
        pg.clock.run_for(100)
        rates[choice] = sim_rate(pg, view)[0]
    # one frame of the fake clock (16 ms) is the whole error of a 2 s measurement
    assert rates["1"] == pytest.approx(SIM_PER_WALL_S, rel=0.02), rates
    assert rates["4"] == pytest.approx(4 * SIM_PER_WALL_S, rel=0.02), rates
    assert rates["0.25"] == pytest.approx(0.25 * SIM_PER_WALL_S, rel=0.02), rates
    assert data(view, "speed") == "0.25"
    pg.assert_no_console_errors()


def test_scrubber_sets_frame(page, view):
    scrub_to(view, 1000)
    assert frame(view) == 1000
    # keyboard on the range input (native input events)
    view.locator(".saucer-scrubber").focus()
    page.keyboard.press("ArrowRight")
    assert frame(view) == 1001
    page.keyboard.press("ArrowLeft")
    page.keyboard.press("ArrowLeft")
    assert frame(view) == 999
    expected_t = 999 * 4 * TWO_PI / SAMPLES_PER_LOOP
    assert float(data(view, "sim-time")) == pytest.approx(expected_t, rel=1e-9)
    expect(view.locator(".saucer-time")).to_contain_text(f"t = {expected_t:.2f} s")
    # playback continues from the scrubbed position and the scrubber follows
    click(view, "saucer-play")
    wait_frame_changes(page, 999)
    click(view, "saucer-play")
    wait_view_idle(page)
    assert frame(view) > 999
    assert int(view.locator(".saucer-scrubber").input_value()) == frame(view)
    page.assert_no_console_errors()


def test_no_kernel_messages_during_playback(page, view):
    click(view, "saucer-play")
    wait_frame_changes(page, 0)
    n_before = len(page.ws_frames_sent)
    f0, d0 = frame(view), int(data(view, "draws"))
    # a hundred animation frames of playback
    page.wait_for_function(
        "(d) => Number(document.querySelector('.saucer-view').dataset.draws) >= d",
        arg=d0 + 100,
        timeout=60_000,
    )
    sent = page.ws_frames_sent[n_before:]
    assert frame(view) != f0
    assert data(view, "kernel-msgs") == "0"
    assert not sent, f"{len(sent)} websocket frames sent during playback: {sent[:5]}"
    page.assert_no_console_errors()


def test_playback_draws_every_animation_frame(clocked):
    """While playing, the view draws once per animation frame (the fake clock's one per
    16 ms); paused, it draws none. The frame rate on real time is measured by
    ``benchmarks/bench_app.py``."""
    pg = clocked
    view = pg.locator(".saucer-view").first
    click(view, "saucer-play")
    pg.clock.run_for(100)
    _, fps = sim_rate(pg, view)
    assert fps == pytest.approx(1000 / FAKE_FRAME_MS, abs=1)
    click(view, "saucer-play")
    pg.clock.run_for(100)
    assert sim_rate(pg, view)[1] == 0
    assert data(view, "animating") == "false"
    pg.assert_no_console_errors()


def test_loop_is_seamless(page, view):
    """Across the end of the sampled span, the pose continues with the per-loop drift."""
    for i in (0, 1):  # zigzag (rail) view and tumbling (orbit) view
        root = page.locator(".saucer-view").nth(i)
        res = root.evaluate("""(r) => {
          const a = r.saucerStateAt(0), L = a.L, e = 1e-6 * L;
          const before = r.saucerStateAt(L - e), after = r.saucerStateAt(L + e);
          const b2 = r.saucerStateAt(2 * L - e), a2 = r.saucerStateAt(2 * L + e);
          const d = (p, q) => Math.hypot(p.X - q.X, p.Y - q.Y) + Math.abs(p.phi - q.phi)
            + Math.hypot(p.xi - q.xi, p.eta - q.eta) + Math.abs(p.spin - q.spin);
          return {jump1: d(before, after), jump2: d(b2, a2), k: after.k,
                  drift: Math.hypot(after.X - a.X, after.Y - a.Y)};
        }""")
        assert res["k"] == 1
        assert res["jump1"] < 1e-3 and res["jump2"] < 1e-3, res
        if i == 0:  # zigzag: moved on by 4 periods x 0.3 x 2 pi, no snap back to the start
            assert res["drift"] == pytest.approx(0.3 * 4 * TWO_PI, rel=1e-3), res


def test_new_frames_redraw_keeping_time_fraction(page, view):
    scrub_to(view, 1000)  # fraction 1000/1999 of the 4-period span
    wait_view_idle(page)
    draws = int(data(view, "draws"))
    page.get_by_role("button", name="New data").click()  # kernel sends 1500 samples
    page.wait_for_function(
        "() => document.querySelector('.saucer-view').dataset.nSamples === '1500'",
        timeout=15_000,
    )
    assert int(data(view, "draws")) > draws
    assert abs(frame(view) - 1000 / 1999 * 1499) <= 1.0
    assert view.locator(".saucer-scrubber").get_attribute("max") == "1498"
    # two quick updates (2000 samples, then 1500): only the latest data ends up on screen
    v0 = int(data(view, "data-version"))
    button = page.get_by_role("button", name="New data")
    button.click()
    button.click()
    page.wait_for_function(
        "(v) => Number(document.querySelector('.saucer-view').dataset.dataVersion) >= v",
        arg=v0 + 2,
        timeout=15_000,
    )
    wait_view_idle(page)
    assert data(view, "n-samples") == "1500"
    page.assert_no_console_errors()


def test_message_banner(page, view, output_dir):
    banner = view.locator(".saucer-banner")
    assert banner.is_hidden()
    page.get_by_role("button", name="Error banner").click()
    banner.wait_for(state="visible", timeout=10_000)
    assert "Demo error" in banner.inner_text()
    view.screenshot(path=str(output_dir / "view_error_banner.png"))
    page.get_by_role("button", name="Error banner").click()
    banner.wait_for(state="hidden", timeout=10_000)
    page.assert_no_console_errors()


def test_keyboard_and_focus(page, view):
    # Tab into the widget controls: the focused button shows a visible outline
    view.locator(".saucer-reset").focus()
    page.keyboard.press("Tab")  # -> step back
    page.keyboard.press("Tab")  # -> play
    active = page.evaluate("document.activeElement.className")
    assert "saucer-play" in active
    outline = page.evaluate(
        "(() => { const s = getComputedStyle(document.activeElement);"
        " return [s.outlineStyle, parseFloat(s.outlineWidth)]; })()"
    )
    assert outline[0] == "solid" and outline[1] >= 2, outline
    page.keyboard.press("Space")
    wait_playing(page, True)
    page.keyboard.press("Space")
    assert data(view, "playing") == "false"
    # canvas shortcuts: Home resets, right arrow steps
    view.locator("canvas.saucer-canvas").focus()
    page.keyboard.press("Home")
    page.keyboard.press("ArrowRight")
    assert frame(view) == 1
    page.assert_no_console_errors()


def test_whole_path_and_projector_views(page, view, output_dir):
    follow = view.locator(".saucer-follow")
    assert follow.get_attribute("aria-pressed") == "true"
    scrub_to(view, 1200)
    follow.click()
    assert follow.get_attribute("aria-pressed") == "false"
    wait_view_idle(page)
    view.screenshot(path=str(output_dir / "view_whole_path.png"))
    legend = view.locator(".saucer-legend-toggle")
    legend.click()
    assert legend.get_attribute("aria-pressed") == "false"
    wait_view_idle(page)
    view.screenshot(path=str(output_dir / "view_whole_path_no_legend.png"))
    legend.click()
    follow.click()
    page.get_by_role("button", name="Projector").click()
    page.wait_for_function(
        "() => document.querySelector('.saucer-view').classList.contains('saucer-projector')",
        timeout=10_000,
    )
    wait_view_idle(page)
    view.screenshot(path=str(output_dir / "view_projector.png"))
    orbit = page.locator(".saucer-view").nth(1)
    orbit.scroll_into_view_if_needed()
    orbit.locator(".saucer-play").click()
    page.wait_for_function(
        "() => Number(document.querySelectorAll('.saucer-view')[1].dataset.simTime) > 3"
    )  # half a period of the orbit
    orbit.locator(".saucer-play").click()
    wait_view_idle(page, 1)
    orbit.screenshot(path=str(output_dir / "view_orbit.png"))
    page.assert_no_console_errors()


def test_hidpi_canvas(page_factory, demo_url, output_dir):
    pg = page_factory(viewport={"width": 900, "height": 700}, device_scale_factor=2)
    pg.goto(demo_url)
    pg.wait_for_function(READY_JS, timeout=60_000)
    root = pg.locator(".saucer-view").first
    px = root.evaluate(PIXELS_JS)
    box = root.locator("canvas.saucer-canvas").bounding_box()
    assert px["w"] == round(2 * box["width"]) and px["h"] == 840
    root.screenshot(path=str(output_dir / "view_hidpi.png"))
    pg.assert_no_console_errors()


def test_resizes_with_container(page, view):
    before = view.locator("canvas.saucer-canvas").bounding_box()["width"]
    page.set_viewport_size({"width": 760, "height": 900})
    page.wait_for_function(
        """(w) => { const c = document.querySelector('.saucer-view canvas');
                    return c.width !== w && c.width === Math.round(c.getBoundingClientRect().width); }""",
        arg=round(before),
        timeout=10_000,
    )
    after = view.locator("canvas.saucer-canvas").bounding_box()["width"]
    assert after < before - 200
    page.assert_no_console_errors()


def test_kernel_can_start_and_stop_playback(page, view):
    button = page.get_by_role("button", name="Kernel play")
    button.click()  # kernel sets view.playing = True
    page.wait_for_function(
        "() => document.querySelector('.saucer-view').dataset.playing === 'true'", timeout=10_000
    )
    wait_frame_changes(page, 0)  # it plays
    button.click()  # kernel sets view.playing = False
    page.wait_for_function(
        "() => document.querySelector('.saucer-view').dataset.playing === 'false'", timeout=10_000
    )
    page.assert_no_console_errors()
