"""Mission mode in the browser: the level select, a route built and sailed with the keyboard
alone, "plan it for me", a ``?mission=`` link, bad input, a phone's screen and axe-core.

Served from tests/browser/mission_demo.ipynb (the mission panel alone, as the app embeds it).
Every wait is for a condition the page shows (the score's verdict, the view's data
attributes), never for a fixed time; the verdicts are compared with saucer_edu.core.missions.
"""

from __future__ import annotations

import re

import pytest
from test_a11y import assert_no_violations
from test_a11y import axe_source as axe_source  # noqa: F401 - the fixture

from saucer_edu.core import missions as ms

pytestmark = pytest.mark.browser

NB = "tests/browser/mission_demo.ipynb"
READY = "() => !!document.querySelector('button.saucer-mission')"
VIEW_DONE = """(n) => { const v = document.querySelector('.saucer-mission-view');
  return !!v && Number(v.dataset.pathSamples) > 0 && Number(v.dataset.planSamples) >= n
    && v.dataset.drawnVersion === v.dataset.dataVersion && Number(v.dataset.draws) > 0; }"""


@pytest.fixture(scope="module")
def url(voila_server):
    return voila_server(NB)


def open_page(page_factory, url: str, query: str = "", **context):
    context.setdefault("viewport", {"width": 1100, "height": 900})
    pg = page_factory(**context)
    pg.goto(url + (f"?{query}" if query else ""))
    pg.wait_for_function(READY, timeout=240_000)
    return pg


def press_on(pg, selector: str, key: str = "Enter") -> None:
    """Focus a control and press a key on it (what a keyboard user does after Tab)."""
    pg.focus(selector)
    pg.keyboard.press(key)


def type_into(pg, cls: str, text: str) -> None:
    box = pg.locator(f".{cls} input")
    box.focus()
    box.press("Control+A")
    pg.keyboard.type(text)
    box.press("Enter")  # ipywidgets' Text sends its value on Enter (and on blur)


def score_text(pg) -> str:
    return pg.inner_text(".saucer-mission-score")


def test_keyboard_only_level_select_build_sail_and_plan(page_factory, url, output_dir):
    pg = open_page(page_factory, url)
    press_on(pg, "button.saucer-mission", "Space")
    pg.wait_for_selector(".saucer-mission-select")
    for lvl in ms.LEVELS:  # the select screen says every level's goal
        assert lvl.goal in pg.inner_text(".saucer-mission-select")
    press_on(pg, "button.saucer-mission-level-2")
    pg.wait_for_selector(".saucer-mission-goal h2:has-text('Level 2')")
    type_into(pg, "saucer-mission-zeta", "0.54")
    type_into(pg, "saucer-mission-periods", "5")
    type_into(pg, "saucer-mission-turn", "90")
    press_on(pg, "button.saucer-mission-add")
    pg.wait_for_selector(".saucer-mission-legs li")
    assert "turn +90.0°, then 5 periods at ζ̂ = 0.54 m" in pg.inner_text(".saucer-mission-legs")
    press_on(pg, "button.saucer-mission-sail")
    pg.wait_for_selector(".saucer-mission-result[data-passed='true']")
    want = ms.sail(ms.level(2), [ms.MissionLeg(turn=90, periods=5, zeta_hat=0.54)])
    text = score_text(pg)
    assert f"Time {want.score.time:.1f} s" in text and f"energy {want.score.energy / 1e3:.1f} kJ/m" in text
    pg.wait_for_function(VIEW_DONE, arg=0)
    # announced: the verdict reaches the polite live region
    pg.wait_for_function(
        "() => (document.querySelector('.saucer-mission-live')?.textContent || '').startsWith('Passed.')"
    )
    # the canvas: its description, and keys that move the playback
    label = pg.get_attribute(".saucer-mission-canvas", "aria-label")
    assert "buoy 1 at" in label and "Your route takes 38 s" in label
    press_on(pg, ".saucer-mission-canvas", "End")
    pg.wait_for_function("() => document.querySelector('.saucer-mission-view').dataset.progress === '1'")
    press_on(pg, ".saucer-mission-canvas", "Home")
    pg.wait_for_function("() => document.querySelector('.saucer-mission-view').dataset.progress === '0'")
    press_on(pg, "button.saucer-mission-plan")
    pg.wait_for_function(VIEW_DONE, arg=2)
    pg.wait_for_function("() => document.querySelectorAll('.saucer-mission-result').length === 2")
    assert "Planner's route: passed." in score_text(pg)
    assert "planner's route takes" in pg.get_attribute(".saucer-mission-canvas", "aria-label")
    # remove the leg with the keyboard
    press_on(pg, "button.saucer-mission-remove")
    pg.wait_for_selector(".saucer-mission-empty")
    pg.screenshot(path=str(output_dir / "mission_level2.png"), full_page=True)
    pg.assert_no_console_errors()


def test_bad_input_shows_a_message_and_the_panel_keeps_working(page_factory, url):
    pg = open_page(page_factory, url)
    pg.click("button.saucer-mission")
    pg.click("button.saucer-mission-level-1")
    pg.wait_for_selector(".saucer-mission-goal h2:has-text('Level 1')")
    type_into(pg, "saucer-mission-zeta", "nan")
    pg.click("button.saucer-mission-add")
    pg.wait_for_selector(".saucer-mission-message [role=alert]:has-text('ζ̂ must be finite')")
    type_into(pg, "saucer-mission-zeta", "0.9")
    pg.click("button.saucer-mission-add")
    pg.wait_for_selector(".saucer-mission-message :text('outside the hull')")
    type_into(pg, "saucer-mission-zeta", "0.5")
    type_into(pg, "saucer-mission-periods", "2")
    pg.click("button.saucer-mission-add")
    pg.wait_for_selector(".saucer-mission-legs li")
    pg.wait_for_function("() => !document.querySelector('.saucer-mission-message').textContent.trim()")
    pg.click("button.saucer-mission-sail")
    pg.wait_for_selector(".saucer-mission-result[data-passed='false']")  # too short
    assert "Buoy 1 missed" in score_text(pg)
    pg.assert_no_console_errors()


def test_a_link_opens_the_level_and_its_route(page_factory, url):
    legs = ms.planned_legs(ms.planner_route(ms.level(4)))
    pg = open_page(page_factory, url, "mission=" + ms.to_link(4, legs))
    pg.wait_for_selector(".saucer-mission-goal h2:has-text('Level 4')")
    pg.wait_for_selector(".saucer-mission-result[data-passed='true']")
    assert len(pg.query_selector_all(".saucer-mission-legs li")) == len(legs)
    pg.wait_for_function(VIEW_DONE, arg=0)
    share = pg.get_attribute("a.saucer-mission-share", "href")
    assert share == "?mission=" + ms.to_link(4, legs)
    pg.assert_no_console_errors()


@pytest.mark.parametrize(
    "query, words",
    [
        ("mission=9", "level 9 does not exist"),
        ("mission=1/n5,znan", "'nan'"),
        ("mission=1,x0.2,y0", "inside the hull"),
    ],
)
def test_a_bad_link_shows_a_message(page_factory, url, query, words):
    pg = open_page(page_factory, url, query)
    pg.wait_for_selector(f'.saucer-mission-message :text("{words}")')
    assert "Mission link not applied" in pg.inner_text(".saucer-mission-message")
    pg.click("button.saucer-mission-level-1")  # and the panel keeps working
    pg.wait_for_selector(".saucer-mission-goal h2:has-text('Level 1')")
    pg.assert_no_console_errors()


def test_phone_screen_and_axe(page_factory, url, axe_source, output_dir):  # noqa: F811
    pg = open_page(
        page_factory,
        url,
        "mission=3/n12,z0.54",
        viewport={"width": 390, "height": 844},
        is_mobile=True,
        has_touch=True,
    )
    pg.wait_for_selector(".saucer-mission-result")
    pg.wait_for_function(VIEW_DONE, arg=0)
    sw = pg.evaluate("() => [document.documentElement.scrollWidth, window.innerWidth]")
    assert sw[0] <= sw[1] + 1, f"sideways scrolling on a phone: {sw}"
    box = pg.locator(".saucer-mission-canvas").bounding_box()
    assert box["x"] >= 0 and box["x"] + box["width"] <= 391
    for cls in ("saucer-mission-add", "saucer-mission-sail", "saucer-mission-plan"):
        b = pg.locator(f"button.{cls}").bounding_box()
        assert b["x"] + b["width"] <= 391 and b["height"] >= 24, (cls, b)
    pg.screenshot(path=str(output_dir / "mission_phone.png"), full_page=True)
    assert_no_violations(pg, axe_source, "mission level 3 on a phone")
    pg.click("button.saucer-mission-plan")
    pg.wait_for_function(VIEW_DONE, arg=2)
    pg.click("button.saucer-mission-levels")
    pg.wait_for_selector(".saucer-mission-select")
    assert_no_violations(pg, axe_source, "mission level select on a phone")
    assert re.search(r"Choose a level", pg.inner_text(".saucer-mission-select"))
    pg.assert_no_console_errors()


def test_reduced_motion_shows_the_end_and_plays_nothing_by_itself(page_factory, url):
    pg = open_page(page_factory, url, "mission=1/n5,z0.54", reduced_motion="reduce")
    pg.wait_for_selector(".saucer-mission-result[data-passed='true']")
    pg.wait_for_function(VIEW_DONE, arg=0)
    pg.wait_for_function(
        "() => { const v = document.querySelector('.saucer-mission-view');"
        " return v.dataset.progress === '1' && v.dataset.playing === 'false'; }"
    )
    pg.click("button.saucer-mission-play")  # the student may still play it
    pg.wait_for_function(
        "() => document.querySelector('.saucer-mission-view').dataset.playing === 'true'"
        " || document.querySelector('.saucer-mission-view').dataset.progress !== '1'"
    )
    pg.assert_no_console_errors()


def test_in_the_app_a_link_opens_mission_mode_and_axe_finds_nothing(
    page_factory, voila_server, axe_source, output_dir
):  # noqa: F811
    from test_app import APP, open_app

    legs = ms.planned_legs(ms.planner_route(ms.level(2)))
    pg = open_app(
        page_factory,
        voila_server(APP),
        "mission=" + ms.to_link(2, legs),
        viewport={"width": 390, "height": 844},
        is_mobile=True,
        has_touch=True,
    )
    pg.wait_for_selector(".saucer-app .saucer-mission-goal h2:has-text('Level 2')")
    pg.wait_for_selector(".saucer-mission-result[data-passed='true']")
    pg.wait_for_function(VIEW_DONE, arg=0)
    assert pg.is_visible(".saucer-mean-speed")  # the rest of the app is there and working
    sw = pg.evaluate("() => [document.documentElement.scrollWidth, window.innerWidth]")
    assert sw[0] <= sw[1] + 1, f"sideways scrolling on a phone: {sw}"
    pg.screenshot(path=str(output_dir / "mission_in_app_phone.png"), full_page=True)
    assert_no_violations(pg, axe_source, "the app with mission level 2 open, on a phone")
    pg.assert_no_console_errors()
