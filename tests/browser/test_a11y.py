"""Everyone can use the app: axe-core, keyboard alone, screen reader, reduced motion, phone and
tablet, projector, plain names (issue "Everyone can use it").

axe-core comes from the npm lock (``node_modules/axe-core``, installed by ``npm ci``); its script
is injected into the served page and run with the WCAG 2.0/2.1 A and AA rules. Screenshots go
to tests/browser/output/ (``a11y_*.png``).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from test_app import APP, expected_speed, open_app, wait_speed, wait_view_speed
from waits import wait_frame_changes, wait_playing, wait_view_idle

from saucer_edu import state as st

pytestmark = pytest.mark.browser

REPO = Path(__file__).resolve().parents[2]
AXE_JS = REPO / "node_modules" / "axe-core" / "axe.min.js"
WCAG = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]


@pytest.fixture(scope="module")
def app_url(voila_server):
    return voila_server(APP)


@pytest.fixture(scope="module")
def axe_source() -> str:
    if not AXE_JS.is_file():
        pytest.fail("axe-core is missing: run `npm ci` in the repository root")
    return AXE_JS.read_text(encoding="utf8")


def axe_violations(pg, axe_source: str) -> list[dict]:
    """WCAG 2.0/2.1 A and AA violations axe-core finds on the page now."""
    if not pg.evaluate("() => typeof window.axe !== 'undefined'"):
        pg.add_script_tag(content=axe_source)
    return pg.evaluate(
        """async (tags) => {
            const r = await axe.run(document, {runOnly: {type: 'tag', values: tags},
                                               resultTypes: ['violations']});
            return r.violations.map(v => ({id: v.id, help: v.help,
              nodes: v.nodes.slice(0, 5).map(n => n.target.join(' ') + ' :: '
                                             + n.failureSummary.slice(0, 300))}));
        }""",
        WCAG,
    )


def assert_no_violations(pg, axe_source: str, where: str) -> None:
    v = axe_violations(pg, axe_source)
    assert v == [], f"axe-core, {where}:\n" + json.dumps(v, indent=1, ensure_ascii=False)


CHART_DRAWS = "() => Number(document.querySelector('.saucer-charts')?.dataset.draws || 0)"


# ---------------------------------------------------------------------------------- axe-core
def test_axe_every_gait_panel_and_projector(page_factory, app_url, axe_source, output_dir):
    pg = open_app(page_factory, app_url)
    assert_no_violations(pg, axe_source, "default state")
    pg.click(".saucer-plots-toggle")
    pg.wait_for_function(
        "() => { const c = document.querySelector('.saucer-charts');"
        " return c && Number(c.dataset.draws) > 0; }",
        timeout=60_000,
    )
    pg.click(".saucer-drawing-toggle")  # the robot's drawing with its description
    pg.wait_for_selector(".saucer-drawing figure, .saucer-drawing p")
    pg.click(".saucer-fourier .lm-TabBar-tab >> nth=1")  # the b_n tab
    pg.wait_for_selector(".saucer-b1")
    assert_no_violations(pg, axe_source, "zigzag, plots and drawing open, b_n tab")
    for gait, robot, state in (
        ("tumbling", "ellipse (SI)", st.AppState(gait="tumbling", robot="ellipse")),
        ("smooth start", "masses", st.AppState(gait="smooth", robot="physical")),
    ):
        charts = pg.evaluate(CHART_DRAWS)
        pg.click(f".saucer-gait button:text-is('{gait}')")
        pg.click(f".saucer-robot button:text-is('{robot}')")
        # the kernel has applied both (readouts), the view drew them, the charts followed
        wait_speed(pg, expected_speed(state))
        wait_view_speed(pg, expected_speed(state))
        pg.wait_for_function(f"({CHART_DRAWS})() > {charts}")
        assert_no_violations(pg, axe_source, f"gait {gait}, robot {robot}, plots open")
    pg.click(".saucer-projector-toggle input")
    pg.wait_for_selector(".saucer-app.saucer-projector .saucer-view.saucer-projector")
    pg.wait_for_selector(".saucer-charts.saucer-projector")
    wait_view_idle(pg)
    assert_no_violations(pg, axe_source, "projector mode")
    pg.focus(".saucer-canvas")
    pg.keyboard.press("?")
    pg.wait_for_selector("dialog.saucer-help[open]")
    assert_no_violations(pg, axe_source, "keyboard help open")
    pg.screenshot(path=str(output_dir / "a11y_projector_help.png"), full_page=True)
    pg.keyboard.press("Escape")
    pg.wait_for_selector("dialog.saucer-help:not([open])", state="attached")
    pg.assert_no_console_errors()


# ---------------------------------------------------------------------------------- keyboard
def tab_to(pg, selector: str, limit: int = 250) -> int:
    """Press Tab until the focused element matches ``selector``; returns the presses."""
    for i in range(1, limit + 1):
        pg.keyboard.press("Tab")
        if pg.evaluate("(s) => !!document.activeElement && document.activeElement.matches(s)", selector):
            return i
    raise AssertionError(f"Tab never reached {selector} in {limit} presses")


def focus_ring_px(pg) -> float:
    """Width of the focus indicator of the focused element [CSS px] (outline, else 0)."""
    return pg.evaluate("""() => { const s = getComputedStyle(document.activeElement);
        return s.outlineStyle !== 'none' ? parseFloat(s.outlineWidth) : 0; }""")


def test_keyboard_alone_operates_the_app(page_factory, app_url, tmp_path):
    pg = open_app(page_factory, app_url)
    pg.mouse.click(5, 5)  # focus the document, not a control
    # a preset
    tab_to(pg, ".saucer-preset-ex2-simplest")
    assert focus_ring_px(pg) >= 2
    pg.keyboard.press("Enter")
    wait_speed(pg, expected_speed(st.preset_state("ex2-simplest")))
    # a slider: WAI-ARIA keys on phi_hat
    tab_to(pg, ".saucer-phi_hat [role=slider]")
    assert focus_ring_px(pg) >= 2
    thumb = pg.locator(".saucer-phi_hat [role=slider]")
    assert thumb.get_attribute("aria-label") == "φ̂"

    def now() -> float:
        return float(thumb.get_attribute("aria-valuenow"))

    v0 = now()
    pg.keyboard.press("ArrowRight")  # one step (onto the slider's grid of fine steps)
    v1 = now()
    assert v1 - v0 == pytest.approx(0.01, abs=0.0006)
    pg.keyboard.press("Shift+ArrowLeft")  # a fine step
    assert now() == pytest.approx(v1 - 0.001, abs=1e-9)
    pg.keyboard.press("PageDown")  # ten steps
    assert now() == pytest.approx(v1 - 0.101, abs=1e-9)
    pg.keyboard.press("PageUp")
    pg.keyboard.press("Shift+ArrowRight")
    assert now() == pytest.approx(v1, abs=1e-9)
    assert thumb.get_attribute("aria-valuetext") == f"{v1:.3f} rad"
    s = st.preset_state("ex2-simplest").replace(phi_hat=v1)
    wait_speed(pg, expected_speed(s), rel=1e-4)
    pg.keyboard.press("End")
    assert now() == 5.0
    pg.keyboard.press("Home")
    assert now() == -5.0
    # play and step from the view: Tab onwards to the canvas, then its keys
    tab_to(pg, ".saucer-canvas")
    assert focus_ring_px(pg) >= 2
    f_start = int(pg.get_attribute(".saucer-view", "data-frame"))
    pg.keyboard.press(" ")
    wait_playing(pg, True)
    wait_frame_changes(pg, f_start)  # it plays
    pg.keyboard.press(" ")
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.playing === 'false'")
    f0 = int(pg.get_attribute(".saucer-view", "data-frame"))
    pg.keyboard.press("ArrowRight")
    pg.wait_for_function("(f) => Number(document.querySelector('.saucer-view').dataset.frame) !== f", arg=f0)
    # the keyboard help, then back to the canvas
    pg.keyboard.press("?")
    pg.wait_for_selector("dialog.saucer-help[open]")
    text = pg.inner_text("dialog.saucer-help")
    for needed in ("play or pause", "Shift + arrow", "Page Up", "Home or End"):
        assert needed in text
    pg.keyboard.press("Escape")
    pg.wait_for_function("() => document.activeElement.classList.contains('saucer-canvas')")
    # the play button of the bar, with Enter
    tab_to(pg, ".saucer-play")
    pg.keyboard.press("Enter")
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.playing === 'true'")
    pg.keyboard.press("Enter")
    # export: Tab to the CSV button, Enter, a download link appears; Tab to it, Enter
    tab_to(pg, ".saucer-export-csv")
    assert focus_ring_px(pg) >= 2
    pg.keyboard.press("Enter")
    pg.wait_for_selector(".saucer-exports a[download]", timeout=60_000)
    tab_to(pg, ".saucer-exports a[download]", limit=40)
    with pg.expect_download() as dl:
        pg.keyboard.press("Enter")
    path = tmp_path / "keyboard.csv"
    dl.value.save_as(path)
    assert path.read_text().splitlines()[0].startswith(("#", "t"))
    pg.assert_no_console_errors()


def test_tab_order_follows_reading_order(page_factory, app_url):
    """Tab visits the header, then the left column, the view, the right column."""
    pg = open_app(page_factory, app_url)
    pg.mouse.click(5, 5)
    order = []
    for _ in range(80):
        pg.keyboard.press("Tab")
        order.append(
            pg.evaluate("""() => { const e = document.activeElement;
            const z = e.closest('.saucer-header, .saucer-left, .saucer-centre, .saucer-right');
            return z ? z.className.match(/saucer-(header|left|centre|right)/)[1] : ''; }""")
        )
    zones = [z for i, z in enumerate(order) if z and (i == 0 or z != order[i - 1])]
    assert zones[:4] == ["header", "left", "centre", "right"], zones


# ----------------------------------------------------------------------------- screen reader
def test_canvas_description_follows_the_state(page_factory, app_url):
    pg = open_app(page_factory, app_url)
    label = pg.get_attribute(".saucer-canvas", "aria-label")
    assert pg.get_attribute(".saucer-canvas", "role") == "img"
    s = st.AppState()
    v = expected_speed(s)
    assert f"mean speed of {v:.3g}" in label.replace("\u2212", "-")
    assert "swings" in label and "slides along its rail" in label
    pg.click(".saucer-preset-tumbling")
    vt = expected_speed(st.preset_state("tumbling"))
    wait_view_speed(pg, vt)  # the tumbling trajectory is drawn
    tumbling = pg.get_attribute(".saucer-canvas", "aria-label")
    assert "turns clockwise" in tumbling and "circles inside the body" in tumbling
    assert f"{vt:.3g}" in tumbling
    pg.assert_no_console_errors()


SETTLE_MS = 900  # js/view/a11y.js: a text is announced this long after the last change


def test_readouts_are_announced_once_they_settle(page_factory, app_url):
    """A burst of slider steps is announced once, when the readouts have settled.

    The live region speaks SETTLE_MS after the last spoken text arrived from the kernel. The
    test records when each of the view's updates arrived (the spoken text travels in the
    view's message) and when the region spoke: every announcement follows a quiet spell of
    SETTLE_MS, so a burst whose updates arrive closer together than that (however slowly the
    kernel answers) is spoken exactly once, with the final readout.
    """
    pg = open_app(page_factory, app_url)
    live = ".saucer-view [role=status][aria-live=polite]"
    pg.wait_for_function(f"() => document.querySelector('{live}').textContent.length > 0")
    assert "mean speed" in pg.inner_text(live)
    pg.evaluate(f"""() => {{ window.__spoken = []; window.__arrived = [];
        new MutationObserver(() => window.__spoken.push(performance.now())).observe(
            document.querySelector('{live}'), {{childList: true, characterData: true,
                                               subtree: true}});
        new MutationObserver(() => window.__arrived.push(performance.now())).observe(
            document.querySelector('.saucer-view'), {{attributes: true,
                                                     attributeFilter: ['data-data-version']}});
        }}""")
    pg.focus(".saucer-phi_hat [role=slider]")
    for _ in range(12):
        pg.keyboard.press("ArrowLeft")
    s = st.AppState().replace(phi_hat=1.72)
    wait_speed(pg, expected_speed(s))
    shown = pg.inner_text(".saucer-mean-speed")
    # the final readout is spoken (once the last update has been quiet for SETTLE_MS)
    pg.wait_for_function(
        f"(t) => document.querySelector('{live}').textContent.replace(/\u2212/g, '-').includes(t)",
        arg=shown,
        timeout=30_000,
    )
    arrived, spoken = pg.evaluate("[window.__arrived, window.__spoken]")
    assert arrived, "no update of the view arrived"
    # at most one announcement per quiet spell of SETTLE_MS in the arrivals (a spell whose
    # text was already spoken says nothing); a burst that never paused is spoken once
    gaps = sum(1 for a, b in zip(arrived, arrived[1:], strict=False) if b - a > SETTLE_MS)
    assert 1 <= len(spoken) <= gaps + 1, (arrived, spoken)
    for t in spoken:  # each one after a quiet spell, never in the middle of the burst
        last = max(a for a in arrived if a <= t)
        assert t - last >= SETTLE_MS - 50, (arrived, spoken)


# ----------------------------------------------------------------------------- reduced motion
def test_reduced_motion_nothing_plays_and_the_camera_jumps(page_factory, app_url):
    pg = open_app(page_factory, app_url, reduced_motion="reduce")
    pg.emulate_media(reduced_motion="reduce")
    assert pg.get_attribute(".saucer-view", "data-reduced-motion") == "true"
    # the frame loop stops by itself (data-animating: no frame is scheduled): nothing plays
    wait_view_idle(pg)
    assert pg.get_attribute(".saucer-view", "data-playing") in (None, "false")
    d0 = int(pg.get_attribute(".saucer-view", "data-draws"))
    pg.focus(".saucer-canvas")
    pg.keyboard.press("f")  # follow -> whole path: a new camera target
    pg.wait_for_function("(d) => Number(document.querySelector('.saucer-view').dataset.draws) > d", arg=d0)
    wait_view_idle(pg)
    assert int(pg.get_attribute(".saucer-view", "data-draws")) - d0 <= 2  # jumped, no glide


def test_without_reduced_motion_the_camera_glides(page_factory, app_url):
    """The control of the test above: the same key makes a glide of many frames."""
    pg = open_app(page_factory, app_url)
    pg.emulate_media(reduced_motion="no-preference")
    wait_view_idle(pg)
    d0 = int(pg.get_attribute(".saucer-view", "data-draws"))
    pg.focus(".saucer-canvas")
    pg.keyboard.press("f")
    pg.wait_for_function("(d) => Number(document.querySelector('.saucer-view').dataset.draws) > d", arg=d0)
    wait_view_idle(pg)  # the glide is over
    assert int(pg.get_attribute(".saucer-view", "data-draws")) - d0 > 5


# ------------------------------------------------------------------------ phone and tablet
SMALL_TARGETS = """() => {
  const out = [];
  const sel = 'button, input, select, a[href], [role=slider], [role=tab], [tabindex="0"]';
  for (const e of document.querySelectorAll('.saucer-app ' + sel.split(', ').join(', .saucer-app '))) {
    const r = e.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    const s = getComputedStyle(e);
    if (s.visibility === 'hidden' || e.closest('.saucer-sr-only')) continue;
    if (e.tagName === 'A' && getComputedStyle(e).display === 'inline') continue;  // in a sentence
    if (r.width < 24 - 0.5 || r.height < 24 - 0.5)
      out.push(`${e.tagName}.${e.className} ${r.width.toFixed(0)}x${r.height.toFixed(0)}`);
  }
  return out;
}"""


def touch_drag(pg, x0: float, y0: float, x1: float, y1: float, steps: int = 8) -> None:
    cdp = pg.context.new_cdp_session(pg)
    cdp.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x0, "y": y0}]})
    for i in range(1, steps + 1):
        x, y = x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps
        cdp.send("Input.dispatchTouchEvent", {"type": "touchMove", "touchPoints": [{"x": x, "y": y}]})
    cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})


@pytest.mark.parametrize("width,height", [(390, 844), (768, 1024)])
def test_phone_and_tablet(page_factory, app_url, output_dir, width, height):
    pg = open_app(
        page_factory,
        app_url,
        viewport={"width": width, "height": height},
        has_touch=True,
        is_mobile=True,
        device_scale_factor=2,
    )
    wait_view_idle(pg)
    pg.screenshot(path=str(output_dir / f"a11y_{width}x{height}.png"))
    pg.screenshot(path=str(output_dir / f"a11y_{width}x{height}_full.png"), full_page=True)
    tops = pg.evaluate("""() => { const top = (s) => document.querySelector(s)
        .getBoundingClientRect().top + window.scrollY;
        return {view: top('.saucer-stage'), strip: top('.saucer-readout-strip'),
                slider: top('.saucer-phi_hat'), presets: top('.saucer-presets'),
                readouts: top('.saucer-readouts')}; }""")
    assert max(tops["view"], tops["strip"]) < min(tops["slider"], tops["presets"], tops["readouts"]), tops
    assert tops["strip"] < tops["view"] < tops["strip"] + 120, tops  # the strip just above it
    stage_bottom = pg.evaluate("() => document.querySelector('.saucer-stage').getBoundingClientRect().bottom")
    assert stage_bottom <= height  # the animation in the first screen
    order = pg.evaluate("""() => ['.saucer-stage', '.saucer-controls', '.saucer-shape-space']
        .map((s) => document.querySelector(s)).filter((e) => e && !e.hidden)
        .map((e) => e.getBoundingClientRect().top)""")
    assert order == sorted(order), order  # the playback bar right under the animation
    assert pg.is_visible(".saucer-readout-strip")  # shown on this screen (hidden on wide ones)
    assert pg.locator(".saucer-readout-strip").bounding_box()["height"] > 10
    strip = pg.inner_text(".saucer-readout-strip")
    assert pg.inner_text(".saucer-mean-speed") in strip and "energy ratio" in strip
    sw = pg.evaluate("() => [document.documentElement.scrollWidth, window.innerWidth]")
    assert sw[0] <= sw[1], f"horizontal scrolling: page {sw[0]} px wide in a {sw[1]} px window"
    assert pg.evaluate(SMALL_TARGETS) == []
    # a slider drags by touch
    thumb = pg.locator(".saucer-phi_hat [role=slider]")
    thumb.scroll_into_view_if_needed()
    b = thumb.bounding_box()
    v0 = float(thumb.get_attribute("aria-valuenow"))
    cx, cy = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
    touch_drag(pg, cx, cy, cx - 40, cy)
    pg.wait_for_function(
        "(v) => Math.abs(Number(document.querySelector('.saucer-phi_hat-text input').value) - v) > 0.05",
        arg=v0,
    )
    v1 = float(thumb.get_attribute("aria-valuenow"))
    assert v1 < v0
    wait_speed(pg, expected_speed(st.AppState().replace(phi_hat=v1)), rel=1e-4)
    pg.assert_no_console_errors()


# ---------------------------------------------------------------------------------- projector
CONTRAST = r"""() => {
  const rgb = (c) => { const m = c.match(/rgba?\(([^)]+)\)/); if (!m) return null;
    const p = m[1].split(',').map(Number);
    return {r: p[0], g: p[1], b: p[2], a: p.length > 3 ? p[3] : 1}; };
  const lum = (c) => { const f = (v) => { v /= 255;
      return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
    return 0.2126 * f(c.r) + 0.7152 * f(c.g) + 0.0722 * f(c.b); };
  const ratio = (a, b) => { const x = lum(a), y = lum(b);
    return (Math.max(x, y) + 0.05) / (Math.min(x, y) + 0.05); };
  const bg = (e) => { for (; e; e = e.parentElement) { const c = rgb(getComputedStyle(e).backgroundColor);
      if (c && c.a > 0.5) return c; } return {r: 255, g: 255, b: 255, a: 1}; };
  const visible = (e) => { const r = e.getBoundingClientRect(); const s = getComputedStyle(e);
    return r.width > 0 && r.height > 0 && s.visibility !== 'hidden' && !e.closest('.saucer-sr-only')
      && !e.closest('[hidden]'); };
  const text = [], small = [];
  const walker = document.createTreeWalker(document.querySelector('.saucer-app'), NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (!n.textContent.trim()) continue;
    const e = n.parentElement;
    if (!visible(e) || e.closest('style, script, option')) continue;

    const s = getComputedStyle(e);
    const fs = parseFloat(s.fontSize);
    const what = `${e.tagName}.${e.className} "${n.textContent.trim().slice(0, 30)}"`;
    if (fs < 24 - 0.01) small.push(`${what} ${fs}px`);
    const r = ratio(rgb(s.color), bg(e));
    if (r < 4.5) text.push(`${what} ${r.toFixed(2)}`);
  }
  const graphics = [];
  const parts = [['.saucer-slider-track', 'backgroundColor'],
                 ['.saucer-slider-fill', 'backgroundColor'],
                 ['.saucer-slider-thumb', 'borderTopColor'],
                 ['.saucer-view .saucer-btn', 'borderTopColor'],
                 ['.saucer-view', 'borderTopColor']];
  for (const [sel, prop] of parts) for (const e of document.querySelectorAll(sel)) {
    if (!visible(e)) continue;
    const r = ratio(rgb(getComputedStyle(e)[prop]), bg((e.closest('.saucer-slider') || e).parentElement));
    if (r < 3) graphics.push(`${sel} ${prop} ${r.toFixed(2)}`);
  }
  const line = Math.min(...[...document.querySelectorAll('.saucer-slider-track')].filter(visible)
                              .map((e) => e.getBoundingClientRect().height));
  return {small, text, graphics, line};
}"""


def test_projector_readable_from_the_back(page_factory, app_url, output_dir):
    pg = open_app(page_factory, app_url, viewport={"width": 1920, "height": 1080})
    pg.click(".saucer-projector-toggle input")
    pg.wait_for_selector(".saucer-app.saucer-projector .saucer-view.saucer-projector")
    wait_view_idle(pg)
    pg.screenshot(path=str(output_dir / "a11y_projector_1920.png"), full_page=True)
    m = pg.evaluate(CONTRAST)
    assert m["small"] == [], "text under 24 px in projector mode"
    assert m["text"] == [], "text contrast under 4.5:1"
    assert m["graphics"] == [], "graphics contrast under 3:1"
    assert m["line"] >= 6  # the slider track is a thick line
    assert pg.evaluate(CUT) == []  # nothing cut by the bigger type
    # the canvas draws thick lines: the projector doubles the line widths (draw.js LW = 2)
    assert pg.get_attribute(".saucer-view", "class").count("saucer-projector") == 1
    pg.assert_no_console_errors()


# ---------------------------------------------------------------------------------- names
CUT = """() => {
  const out = [];
  const sel = 'button, label, .widget-label, .widget-toggle-button, .lm-TabBar-tabLabel, '
    + '.saucer-readouts td, .saucer-btn, .widget-html-content, .saucer-title';
  for (const e of document.querySelectorAll(sel)) {
    const r = e.getBoundingClientRect();
    if (r.width === 0 || r.height === 0 || e.closest('.saucer-sr-only')) continue;
    if (e.closest('.saucer-param .widget-text')) continue;   // the screen-reader-only label
    const s = getComputedStyle(e);
    if (e.scrollWidth > e.clientWidth + 1 && s.overflowX !== 'visible')
      out.push(`${e.tagName}.${e.className} "${e.textContent.trim().slice(0, 40)}" `
               + `${e.scrollWidth}>${e.clientWidth}`);
  }
  return out;
}"""


@pytest.mark.parametrize("width", [1280, 1440, 1920])
def test_no_cut_labels_and_plain_preset_names(page_factory, app_url, width):
    pg = open_app(page_factory, app_url, viewport={"width": width, "height": 1000})
    for name in st.preset_names():
        b = pg.locator(f".saucer-preset-{name}")
        assert b.inner_text().strip() == st.preset_label(name)
        assert b.get_attribute("title") == st.preset_tooltip(name)
    assert pg.locator(".saucer-preset-ex2-simplest").inner_text().strip() == "Ex. 2 · simplest zigzag"
    assert pg.evaluate(CUT) == []
    assert not pg.is_visible(".saucer-readout-strip")  # the readouts column shows them
    lab = pg.locator(".saucer-readouts td:first-child").filter(has_text="energy ratio ⟨|Ṽ*|²⟩/|V̄*|²")
    assert lab.count() == 1
    formula = lab.locator(".saucer-formula")
    box = formula.bounding_box()
    line = pg.evaluate("(e) => parseFloat(getComputedStyle(e).lineHeight) || 20", lab.element_handle())
    assert box["height"] < 1.6 * line  # the formula is never broken (the words may wrap)
    for f in pg.locator(".saucer-readouts .saucer-formula").all():
        assert f.bounding_box()["height"] < 1.6 * line, f.inner_text()
    assert not re.search(r"ex\d-", pg.inner_text(".saucer-presets"))
    # the readouts fit their column: no value reaches past it (the shape-space panel and two
    # more readouts once pushed the values 37 px out of the page)
    spill = pg.evaluate("""() => { const r = document.querySelector('.saucer-readouts');
      const edge = r.getBoundingClientRect().right;
      return [r.scrollWidth - r.clientWidth, ...[...r.querySelectorAll('td.v')]
        .map(td => td.getBoundingClientRect().right - edge)]; }""")
    assert max(spill) <= 1, spill
