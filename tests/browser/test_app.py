"""The Voila app (apps/saucer.ipynb) served with the project's settings, driven in Chromium.

Checks what a student does: the app renders without console errors; sliders and typed
values change the readouts and the picture; Play animates; each preset loads (screenshot
per preset in tests/browser/output/); a link reproduces a state; bad input shows a message
and the app keeps working. Readouts are compared with saucer_edu.core.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from waits import wait_frame_changes, wait_playing, wait_view_idle

from saucer_edu import examples
from saucer_edu import state as st

pytestmark = pytest.mark.browser

APP = "apps/saucer.ipynb"
READY = """() => {
  const v = document.querySelector('.saucer-view');
  return !!v && Number(v.dataset.nSamples) > 0 && Number(v.dataset.draws) > 0
    && !!document.querySelector('.saucer-mean-speed');
}"""


def open_app(page_factory, url: str, query: str = "", **context):
    """A new page of the app, once it shows the state its link asks for.

    The page is drawn from a preheated kernel before the link's query reaches it; the
    kernel then applies the query. So with a valid query the page is ready when its share
    link names the linked state and the view has drawn it (a bad link: when the default
    state is drawn; the test waits for its message).
    """
    context.setdefault("viewport", {"width": 1400, "height": 1000})
    pg = page_factory(**context)
    pg.goto(url + (f"?{query}" if query else ""))
    # a page after the pool's kernel waits for a kernel to start and run the app: generous
    # on a loaded machine (it is a condition, so a fast machine does not wait)
    pg.wait_for_function(READY, timeout=240_000)
    try:
        want = st.AppState.from_query(query) if query else st.AppState()
    except ValueError:
        return pg
    pg.wait_for_function(
        "(q) => { const e = document.querySelector('.saucer-share-query');"
        " return !!e && e.textContent.trim() === q; }",
        arg="?" + want.to_query(),
        timeout=60_000,
    )
    speed = expected_speed(want)
    if speed > 0:
        wait_view_speed(pg, speed)
    else:
        wait_view_idle(pg)
    return pg


def speed_shown(pg) -> float:
    return float(pg.inner_text(".saucer-mean-speed"))


def expected_speed(s: st.AppState) -> float:
    robot, _ = s.build_robot()
    return float(np.hypot(*s.build_gait().mean_velocity(robot, s.omega)))


def draws(pg) -> int:
    return int(pg.get_attribute(".saucer-view", "data-draws"))


def wait_speed(pg, value: float, rel: float = 1e-4, timeout: float = 15_000) -> None:
    pg.wait_for_function(
        """([v, rel]) => { const e = document.querySelector('.saucer-mean-speed');
             return e && Math.abs(Number(e.textContent) - v) <= rel * Math.abs(v) + 1e-12; }""",
        arg=[value, rel],
        timeout=timeout,
    )


def fmt_sig(x: float, sig: int = 3) -> str:
    """``x`` to ``sig`` significant figures as the view's text writes it (js/shared/format.js)."""
    if x == 0:
        return "0"
    d = min(8, max(0, sig - 1 - math.floor(math.log10(abs(x)))))
    return f"{x:.{d}f}".replace("-", "\u2212")


def wait_view_speed(pg, value: float, timeout: float = 30_000) -> None:
    """Wait until the view has drawn the trajectory whose mean speed is ``value``.

    The view and the readouts are separate widgets, whose messages may be applied in either
    order: a readout that shows the new state says nothing about the picture. The view's
    own description names its mean speed; once it does and the view is idle, that
    trajectory is on screen.
    """
    pg.wait_for_function(
        "(t) => (document.querySelector('.saucer-view').dataset.description || '')"
        ".includes('mean speed of ' + t)",
        arg=fmt_sig(value),
        timeout=timeout,
    )
    wait_view_idle(pg)


def type_value(pg, name: str, text: str) -> None:
    box = pg.locator(f".saucer-{name}-text input")
    box.fill(text)
    box.press("Enter")


@pytest.fixture(scope="module")
def app_url(voila_server):
    return voila_server(APP)


def test_renders_without_errors_and_matches_core(page_factory, app_url, output_dir):
    pg = open_app(page_factory, app_url)
    s = st.AppState()
    assert speed_shown(pg) == pytest.approx(expected_speed(s), rel=1e-5)
    assert float(pg.inner_text(".saucer-Lambda")) == pytest.approx(s.build_robot()[0].Lambda, rel=1e-5)
    er = s.build_gait().energy_ratio(s.build_robot()[0])
    assert float(pg.inner_text(".saucer-energy-ratio")) == pytest.approx(er, rel=1e-4)
    assert len(re.sub(r"\D", "", pg.inner_text(".saucer-mean-speed"))) >= 4  # 4+ digits
    pg.screenshot(path=str(output_dir / "app_default.png"), full_page=True)
    pg.assert_no_console_errors()
    assert not pg.external_requests, pg.external_requests  # the saucer template is CDN-free


def test_slider_changes_readouts_and_view(page_factory, app_url):
    pg = open_app(page_factory, app_url)
    before, d0 = speed_shown(pg), draws(pg)
    handle = pg.locator(".saucer-phi_hat .noUi-handle, .saucer-phi_hat .slider-handle").first
    handle.focus()
    for _ in range(20):
        pg.keyboard.press("ArrowLeft")
    pg.wait_for_function(
        "() => Math.abs(Number(document.querySelector('.saucer-phi_hat-text input').value) - 1.64) < 0.006"
    )
    phi = float(pg.input_value(".saucer-phi_hat-text input"))
    # the box is written by the browser as the slider moves, before the kernel answers:
    # wait for the kernel's readout of the new value, then for the view's new trajectory
    want = expected_speed(st.AppState().replace(phi_hat=phi))
    assert abs(want - before) > 1e-3 * abs(before)  # the move changes the speed
    wait_speed(pg, want)
    wait_view_speed(pg, want)
    assert draws(pg) > d0
    pg.assert_no_console_errors()


def test_play_advances_frames(page_factory, app_url):
    pg = open_app(page_factory, app_url)
    f0 = int(pg.get_attribute(".saucer-view", "data-frame"))
    pg.click(".saucer-play")
    wait_playing(pg, True)
    wait_frame_changes(pg, f0)
    pg.click(".saucer-play")
    wait_playing(pg, False)
    wait_view_idle(pg)
    assert int(pg.get_attribute(".saucer-view", "data-kernel-msgs")) == 0


def test_each_preset_loads(page_factory, app_url, output_dir):
    pg = open_app(page_factory, app_url)
    for name in st.preset_names():
        pg.click(f".saucer-preset-{name}")
        s = st.preset_state(name)
        wait_speed(pg, expected_speed(s))
        title = examples.presets()[name].title.split(":")[0]
        pg.wait_for_function(
            "(t) => document.querySelector('.saucer-caption').textContent.includes(t)", arg=title
        )
        wait_view_speed(pg, expected_speed(s))  # the preset's trajectory is on screen
        pg.screenshot(path=str(output_dir / f"app_preset_{name}.png"), full_page=True)
    pg.assert_no_console_errors()


def test_plots_open_on_request_and_follow_the_controls(page_factory, app_url, output_dir):
    """The plots panel is drawn in the browser (``.saucer-charts``) from arrays the kernel sends
    only while it is open; a change of φ̂ redraws it."""
    pg = open_app(page_factory, app_url)
    assert pg.locator(".saucer-charts").count() == 0  # closed: nothing drawn, nothing sent
    pg.click(".saucer-plots-toggle")
    draws = "() => Number(document.querySelector('.saucer-charts')?.dataset.draws || 0)"
    pg.wait_for_function(f"({draws})() > 0", timeout=30_000)
    first = pg.evaluate(f"({draws})()")
    labels = pg.locator(".saucer-chart").evaluate_all("cs => cs.map(c => c.getAttribute('aria-label'))")
    assert labels and all(lab for lab in labels)
    box = pg.locator(".saucer-phi_hat-text input")
    box.fill("1.2")
    box.press("Enter")
    pg.wait_for_function(f"({draws})() > {first}", timeout=30_000)  # redrawn for the new φ̂
    wait_speed(pg, expected_speed(st.AppState().replace(phi_hat=1.2)))
    pg.screenshot(path=str(output_dir / "app_plots_open.png"), full_page=True)
    pg.click(".saucer-plots-toggle")
    pg.wait_for_function("document.querySelectorAll('.saucer-charts').length === 0")
    pg.assert_no_console_errors()


def test_url_query_reproduces_state(page_factory, app_url):
    q = "gait=zigzag&lambda1=0.3&lambda2=0.1&psi=0.3&phi_hat=1.2&b1=1&a2=0.4"
    pg = open_app(page_factory, app_url, q)
    s = st.AppState.from_query(q)
    wait_speed(pg, expected_speed(s))
    pg.wait_for_function(
        "() => Number(document.querySelector('.saucer-lambda1-text input').value) === 0.3"
    )  # its own widget
    link = pg.get_attribute(".saucer-share-link", "href")
    assert st.AppState.from_query(link.split("?", 1)[1]) == s
    pg2 = open_app(page_factory, app_url, "preset=ex3-smooth")
    wait_speed(pg2, expected_speed(st.preset_state("ex3-smooth")))


@pytest.mark.parametrize(
    "text,needle", [("banana", "not a number"), ("NaN", "finite"), ("1e400", "finite"), ("12", "between")]
)
def test_bad_typed_values(page_factory, app_url, text, needle):
    pg = open_app(page_factory, app_url)
    good = speed_shown(pg)
    type_value(pg, "phi_hat", text)
    pg.wait_for_function(
        "(n) => document.querySelector('.saucer-message').textContent.includes(n)", arg=needle
    )
    assert speed_shown(pg) == good
    type_value(pg, "phi_hat", "1.1")  # the app keeps working
    wait_speed(pg, expected_speed(st.AppState().replace(phi_hat=1.1)))
    pg.wait_for_function(
        "() => document.querySelector('.saucer-message').textContent.trim() === ''"
    )  # the message is a widget of its own
    pg.assert_no_console_errors()


def test_bad_link_shows_message(page_factory, app_url):
    pg = open_app(page_factory, app_url, "phi_hat=oops&gait=zigzag")
    pg.wait_for_function(
        "() => document.querySelector('.saucer-message').textContent.includes('Link not applied')"
    )
    wait_speed(pg, expected_speed(st.AppState()))


def test_png_of_the_view_downloads(page_factory, app_url, tmp_path):
    pg = open_app(page_factory, app_url)
    with pg.expect_download() as dl:
        pg.click(".saucer-snapshot")
    path = tmp_path / "view.png"
    dl.value.save_as(path)
    assert path.read_bytes()[:4] == b"\x89PNG" and path.stat().st_size > 5000
    pg.assert_no_console_errors()


def test_the_number_box_shows_what_the_kernel_holds(page_factory, app_url, output_dir):
    """The number box is drawn by the slider's widget: every box has a label of its own; a
    refused text is replaced by the value, also when typed twice; a value written otherwise is
    rewritten; a value beyond the slider's range stays in the box (the thumb at the end); a
    move of the slider is written into the box."""
    pg = open_app(page_factory, app_url, "robot=physical")
    boxes = pg.evaluate("""() => [...document.querySelectorAll('.saucer-slider-box input')]
        .map(i => [i.id, i.labels.length, i.labels.length ? i.labels[0].textContent : ''])""")
    assert len(boxes) >= 8
    assert len({b[0] for b in boxes}) == len(boxes), "ids of the boxes are not unique"
    assert all(n == 1 and text.endswith("typed value") for _, n, text in boxes), boxes
    box = ".saucer-phi_hat-text input"
    for _ in range(2):
        type_value(pg, "phi_hat", "abc")
        pg.wait_for_function(f"() => document.querySelector('{box}').value === '1.84'", timeout=15_000)
        assert "not a number" in pg.inner_text(".saucer-message")
    type_value(pg, "phi_hat", "1.840")  # the kernel writes the value as it holds it
    pg.wait_for_function(f"() => document.querySelector('{box}').value === '1.84'", timeout=15_000)
    type_value(pg, "M", "100")
    pg.wait_for_function(
        "() => document.querySelector('.saucer-M .slider-handle').getAttribute('aria-valuenow') === '10'",
        timeout=15_000,
    )
    # the kernel has taken M = 100 (its readouts say so), and the box still says 100
    wait_speed(pg, expected_speed(st.AppState().replace(robot="physical", M=100.0)))
    assert pg.input_value(".saucer-M-text input") == "100"
    pg.locator(".saucer-phi_hat .slider-handle").focus()
    pg.keyboard.press("ArrowRight")
    wait_speed(pg, expected_speed(st.AppState().replace(robot="physical", M=100.0, phi_hat=1.85)))
    assert pg.input_value(box) == "1.85"
    pg.locator(".saucer-left").screenshot(path=str(output_dir / "app_number_boxes.png"))
    pg.assert_no_console_errors()


def test_drag_control_shows_the_speed_per_period(page_factory, app_url):
    """Beyond the paper: typing drag coefficients brings the drag readout; a link keeps them."""
    from saucer_edu import core

    pg = open_app(page_factory, app_url)
    assert pg.locator(".saucer-drag").count() == 1 and pg.locator(".saucer-drag-speed").count() == 0
    type_value(pg, "drag_xi", "0.05")
    # the kernel has taken the first value when the drag readout appears; then the second
    pg.wait_for_function("() => !!document.querySelector('.saucer-drag-speed')", timeout=60_000)
    type_value(pg, "drag_eta", "0.2")
    s = st.AppState().replace(drag_xi=0.05, drag_eta=0.2)
    robot, gait = s.build_robot()[0], s.build_gait()
    steady = float(np.hypot(*core.steady_mean_velocity(robot, gait, 1.0, core.LinearDrag(0.05, 0.2))))
    pg.wait_for_function(
        """(t) => { const e = document.querySelector('.saucer-drag-speed');
                                    return !!e && e.textContent.includes(t); }""",
        arg=f"settled; after long times {steady:.4g}",
        timeout=60_000,
    )
    assert speed_shown(pg) == pytest.approx(expected_speed(s), rel=1e-5)  # ideal readouts stay
    link = pg.get_attribute(".saucer-share-link", "href")
    assert st.AppState.from_query(link.split("?", 1)[1]) == s
    pg.assert_no_console_errors()
    pg2 = open_app(page_factory, app_url, "gait=zigzag&drag_xi=0.05&drag_eta=0.05")
    pg2.wait_for_function(
        "() => { const e = document.querySelector('.saucer-drag-speed');"
        " return !!e && e.textContent.includes('decaying'); }",
        timeout=60_000,
    )
    pg2.click(".saucer-plots-toggle")  # the plots panel draws the drag chart too
    pg2.wait_for_function(
        """() => [...document.querySelectorAll('.saucer-chart')].some(
        c => (c.getAttribute('aria-label') || '').includes('with drag'))""",
        timeout=30_000,
    )
    pg2.assert_no_console_errors()
