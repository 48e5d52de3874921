"""The static edition (``bash run.sh static`` -> ``build/static/index.html``) in Chromium.

The page is built into a temporary folder and opened from ``file://``: it must draw the app,
send no request anywhere but its own three files, show the readouts the Python core computes
for the same state, open the links the Voila app writes (``?gait=...&lambda1=...``,
``?preset=...``) as that state, and make links that Python reads back as the same state. The
controls work (a key on a slider, a preset, the most efficient gait, a bad typed value with the
app's message), axe-core finds no WCAG A/AA violation, and the phone (390 x 844) and projector
layouts hold as in the Voila app. Every wait is on a condition the page publishes.
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path

import pytest

from saucer_edu import core
from saucer_edu import state as st

pytestmark = pytest.mark.browser

REPO = Path(__file__).resolve().parents[2]
AXE_JS = REPO / "node_modules" / "axe-core" / "axe.min.js"
WCAG = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
FILES = ("index.html", "app.js", "app.css")

#: the page has drawn the state whose link is ``q`` (readouts, share link and view done)
SHOWN_JS = """(q) => { const a = document.querySelector('.saucer-app');
  const v = document.querySelector('.saucer-view');
  return !!a && a.dataset.query === q && !!v && v.dataset.animating === 'false'
    && v.dataset.dataVersion !== '0'
    && (v.dataset.drawnVersion || '0') === (v.dataset.dataVersion || '0'); }"""


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    node = shutil.which("node")
    if node is None:
        pytest.skip("Node.js is not installed: the static edition is built with esbuild")
    if not (REPO / "node_modules" / "esbuild").is_dir():
        pytest.fail("esbuild is missing: run `npm ci` in the repository root")
    out = tmp_path_factory.mktemp("static")
    r = subprocess.run(
        [node, "js/build_static.mjs", "--outdir", str(out)],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in out.iterdir()) == sorted(FILES)
    return out


@pytest.fixture
def open_static(browser, site):
    """``open_static(query="", **context options) -> page`` of the file:// page; every
    request is recorded (``page.requests``), any outside the built folder is refused."""
    contexts = []
    base = site.as_uri() + "/"

    def make(query: str = "", **options):
        options.setdefault("viewport", {"width": 1300, "height": 950})
        ctx = browser.new_context(**options)
        contexts.append(ctx)
        requests: list[str] = []
        outside: list[str] = []

        def route(r):
            url = r.request.url
            requests.append(url)
            if url.split("?")[0].startswith(base):
                r.continue_()
            else:
                outside.append(url)
                r.abort()

        ctx.route("**/*", route)
        pg = ctx.new_page()
        errors: list[str] = []
        pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        pg.on("pageerror", lambda e: errors.append(f"pageerror: {e}"))
        pg.requests, pg.outside, pg.errors = requests, outside, errors
        pg.goto(base + "index.html" + (f"?{query}" if query else ""))
        return pg

    yield make
    for c in contexts:
        c.close()


def expected(query: str) -> tuple[st.AppState, dict[str, str]]:
    s = st.AppState.from_query(query)
    return s, st.readout_texts(st.evaluate(s))


def wait_shown(pg, state: st.AppState, timeout: float = 30_000) -> None:
    pg.wait_for_function(SHOWN_JS, arg=state.to_query(), timeout=timeout)


def assert_readouts(pg, texts: dict[str, str]) -> None:
    shown = pg.evaluate(
        """(keys) => Object.fromEntries(keys.map((k) => {
        const e = document.querySelector('.saucer-readouts .saucer-' + k);
        return [k, e ? e.textContent : null]; }))""",
        list(texts),
    )
    for key, want in texts.items():
        if key == "agreement":  # round-off in both (tests/test_engine.py)
            assert float(shown[key]) < 1e-9 and float(want) < 1e-9
        else:
            assert shown[key] == want, f"{key}: page {shown[key]!r}, core {want!r}"


def test_loads_from_file_and_asks_nothing_outside(open_static, site):
    pg = open_static()
    wait_shown(pg, st.AppState())
    assert pg.outside == [], pg.outside
    assert {u.split("?")[0].rsplit("/", 1)[1] for u in pg.requests} == set(FILES)
    assert pg.locator("canvas.saucer-canvas").count() == 1
    assert pg.locator(".saucer-shape-space").count() == 1
    for name in st.preset_names():
        assert pg.locator(f".saucer-preset-{name}").inner_text().strip() == st.preset_label(name)
    for hook in (
        "saucer-view",
        "saucer-shape-space",
        "saucer-plots",
        "saucer-plots-toggle",
        "saucer-most-efficient",
        "saucer-phi_hat",
        "saucer-mean-speed",
        "saucer-mean-velocity",
        "saucer-energy-ratio",
        "saucer-Lambda",
        "saucer-displacement",
        "saucer-cost-of-transport",
    ):
        assert pg.locator(f".{hook}").count() >= 1, hook
    pg.click(".saucer-plots-toggle")
    pg.wait_for_function(
        "() => (document.querySelector('.saucer-charts')?.dataset.charts || '').split(' ').length >= 4"
    )
    pg.click(".saucer-drawing-toggle")  # the robot's drawing, carried in app.js
    pg.wait_for_function("() => document.querySelector('.saucer-drawing img')?.complete")
    assert pg.outside == [] and pg.errors == [], (pg.outside, pg.errors)
    index = (site / "index.html").read_text(encoding="utf8")
    assert "http://" not in index and "https://" not in index
    assert "http://" not in (site / "app.css").read_text(encoding="utf8")


@pytest.mark.parametrize(
    "query",
    [
        "",
        "preset=ex2-simplest",
        "preset=ex3-smooth&k=7",
        "preset=ex6-engineering",
        "gait=tumbling&xi0=-1.2&eta0=0.3&omega=3.5",
        "gait=zigzag&robot=physical&M=2&m=0.7&mu1=1.5&j=0.02&a2=0.6&b1=-0.4&b3=0.9&phi_hat=-2.2",
        "gait=smooth&robot=ellipse&mass_ratio=1.7&aspect=0.5&alpha=2.5&units=SI&zeta_hat=-0.8",
        "lambda1=0.7&lambda2=0.6",  # λ1 + λ2 >= 1: a heavier body, with the app's note
    ],
)
def test_readouts_equal_the_core(open_static, query):
    pg = open_static(query)
    state, texts = expected(query)
    wait_shown(pg, state)
    assert_readouts(pg, texts)
    note = st.evaluate(state).note
    if note:
        assert pg.inner_text(".saucer-note") == note
    assert pg.inner_text(".saucer-message").strip() == ""
    assert pg.errors == []


def test_links_open_the_same_state_in_both_editions(open_static):
    """A link the Voila app writes opens that state here; the link this page writes, read by
    Python, is the same state."""
    made_by_python = [
        st.AppState().replace(gait="smooth", k=9, psi=-1.1, phi_hat=2.4, zeta_hat=0.3, omega=2.5, units="SI"),
        st.preset_state("ex1-cosine").replace(lambda1=0.35, b5=0.25),
        st.AppState().replace(gait="tumbling", robot="physical", M=3.0, mu2=4.5, xi0=0.9, projector=True),
    ]
    for made in made_by_python:
        q = made.to_query()
        s = st.AppState.from_query(q)  # what the Voila app opens for this link
        pg = open_static(q)
        wait_shown(pg, s)
        assert_readouts(pg, st.readout_texts(st.evaluate(s)))
        link = pg.get_attribute(".saucer-share-link", "href")
        assert link == f"?{q}"
        assert st.AppState.from_query(link) == s
        pg.wait_for_function("(q) => document.querySelector('.saucer-app').dataset.url === q", arg=f"?{q}")
        assert pg.evaluate("() => location.search") == f"?{q}"
        assert pg.locator(".saucer-projector").count() == (2 if s.projector else 0)
        pg.context.close()


def test_controls_drive_the_engine_as_the_kernel(open_static):
    pg = open_static()
    wait_shown(pg, st.AppState())
    # a key on the phi_hat slider: one step (0.01)
    pg.focus(".saucer-phi_hat [role=slider]")
    pg.keyboard.press("ArrowRight")
    s = st.AppState().replace(phi_hat=1.85)
    wait_shown(pg, s)
    assert_readouts(pg, st.readout_texts(st.evaluate(s)))
    assert pg.input_value(".saucer-phi_hat-text input") == "1.85"
    # a preset button, then the most efficient gait for its psi and phi_hat
    pg.click(".saucer-preset-ex1-sine")
    s = st.preset_state("ex1-sine")
    wait_shown(pg, s)
    assert "Example 1: sine terms only" in pg.inner_text(".saucer-caption")
    pg.click(".saucer-most-efficient")
    best = st.most_efficient_state(s)
    pg.wait_for_function("(q) => document.querySelector('.saucer-app').dataset.query !== q", arg=s.to_query())
    shown = st.AppState.from_query(pg.evaluate("() => document.querySelector('.saucer-app').dataset.query"))
    assert all(math.isclose(shown[k], best[k], rel_tol=1e-12, abs_tol=1e-15) for k in st.PARAMS)
    assert_readouts(pg, st.readout_texts(st.evaluate(shown)))
    assert pg.inner_text(".saucer-caption").strip() == ""  # no longer the preset
    # a bad typed value: the app's message, the last good value kept
    box = pg.locator(".saucer-psi-text input")
    box.fill("abc")
    box.press("Enter")
    try:
        st.AppState().replace(psi="abc")
    except ValueError as e:
        want = f"⚠ {e}"
    pg.wait_for_function("(t) => document.querySelector('.saucer-message').textContent === t", arg=want)
    pg.wait_for_function(
        "(t) => document.querySelector('.saucer-psi-text input').value === t", arg=format(shown.psi, ".6g")
    )
    # switching the gait and the robot: toggle buttons
    pg.click(".saucer-gait button[data-value=tumbling]")
    pg.click(".saucer-robot button[data-value=ellipse]")
    s2 = shown.replace(gait="tumbling", robot="ellipse")
    wait_shown(pg, s2)
    assert_readouts(pg, st.readout_texts(st.evaluate(s2)))
    # a bad link: the app's message with its prefix, the app keeps working
    pg2 = open_static("omega=99")
    wait_shown(pg2, st.AppState())
    try:
        st.AppState.from_query("omega=99")
    except ValueError as e:
        assert pg2.inner_text(".saucer-message").strip() == f"⚠ Link not applied: {e}"
    # a link with a drag (the Voila app's extension): shown in the ideal fluid, with a message
    pg3 = open_static("drag_xi=0.2&phi_hat=1.5")
    wait_shown(pg3, st.AppState().replace(phi_hat=1.5))
    assert "drag was left out" in pg3.inner_text(".saucer-message")
    assert pg.errors == [] and pg2.errors == [] and pg3.errors == []


def test_axe_finds_no_violation(open_static):
    if not AXE_JS.is_file():
        pytest.fail("axe-core is missing: run `npm ci` in the repository root")
    pg = open_static()
    wait_shown(pg, st.AppState())
    pg.add_script_tag(content=AXE_JS.read_text(encoding="utf8"))
    run = """async (tags) => { const r = await axe.run(document, {runOnly: {type: 'tag',
        values: tags}, resultTypes: ['violations']});
        return r.violations.map(v => ({id: v.id, help: v.help,
          nodes: v.nodes.slice(0, 5).map(n => n.target.join(' '))})); }"""
    assert pg.evaluate(run, WCAG) == []
    pg.click(".saucer-plots-toggle")
    pg.wait_for_function(
        "() => (document.querySelector('.saucer-charts')?.dataset.charts || '').split(' ').length >= 4"
    )
    pg.click(".saucer-fourier [role=tab] >> nth=1")
    pg.wait_for_selector(".saucer-b1")
    pg.click(".saucer-drawing-toggle")
    pg.wait_for_selector(".saucer-drawing figure")
    assert pg.evaluate(run, WCAG) == [], "plots and drawing open, b_n tab"
    pg.click(".saucer-gait button[data-value=smooth]")
    pg.click(".saucer-projector-toggle input")
    wait_shown(pg, st.AppState().replace(gait="smooth", projector=True))
    result = pg.evaluate(run, WCAG)
    assert result == [], json.dumps(result, ensure_ascii=False)


def test_phone_layout(open_static, output_dir):
    pg = open_static(
        viewport={"width": 390, "height": 844}, has_touch=True, is_mobile=True, device_scale_factor=2
    )
    wait_shown(pg, st.AppState())
    pg.screenshot(path=str(output_dir / "static_390x844.png"))
    tops = pg.evaluate("""() => { const top = (s) => document.querySelector(s)
        .getBoundingClientRect().top + window.scrollY;
        return {view: top('.saucer-stage'), strip: top('.saucer-readout-strip'),
                slider: top('.saucer-phi_hat'), presets: top('.saucer-presets'),
                readouts: top('.saucer-readouts')}; }""")
    assert max(tops["view"], tops["strip"]) < min(tops["slider"], tops["presets"], tops["readouts"]), tops
    assert pg.evaluate("() => document.querySelector('.saucer-stage').getBoundingClientRect().bottom") <= 844
    assert pg.is_visible(".saucer-readout-strip")
    assert pg.inner_text(".saucer-mean-speed") in pg.inner_text(".saucer-readout-strip")
    sw = pg.evaluate("() => [document.documentElement.scrollWidth, window.innerWidth]")
    assert sw[0] <= sw[1], f"horizontal scrolling: page {sw[0]} px wide in a {sw[1]} px window"
    assert pg.errors == []


def test_projector_mode(open_static):
    pg = open_static("projector=1")
    wait_shown(pg, st.AppState().replace(projector=True))
    assert "saucer-projector" in pg.get_attribute(".saucer-app", "class")
    assert "saucer-projector" in pg.get_attribute(".saucer-view", "class")
    size = pg.evaluate(
        "() => parseFloat(getComputedStyle(document.querySelector('.saucer-readouts td')).fontSize)"
    )
    assert size >= 18
    assert pg.errors == []


def test_csv_export_is_the_apps_file(open_static, tmp_path):
    """The CSV button saves the Voila app's trajectory file: four periods, 2001 samples, the
    same header and columns, the numbers of the core (%.10g, equal to 1e-9)."""
    import numpy as np

    q = "gait=smooth&k=5&psi=-0.7&zeta_hat=0.9&omega=2.0"
    s = st.AppState.from_query(q)
    pg = open_static(q)
    wait_shown(pg, s)
    with pg.expect_download() as dl:
        pg.click(".saucer-export-csv")
    path = tmp_path / "saucer_trajectory.csv"
    dl.value.save_as(path)
    assert dl.value.suggested_filename == "saucer_trajectory.csv"
    lines = path.read_text(encoding="utf8").splitlines()
    cols = ["t", "tau", "X", "Y", "phi", "xi", "eta", "sigma", "spin", "X0", "Y0", "U_star", "V_star"]
    assert lines[0] == f"# saucer_edu trajectory; state: {s.to_query()}"
    assert lines[1] == ",".join(cols)
    got = np.array([[float(x) for x in ln.split(",")] for ln in lines[2:]])
    summary = st.evaluate(s)
    tr = core.exact_trajectory(summary.robot, summary.gait, s.omega, periods=4, samples=2001)
    want = np.column_stack([getattr(tr, c) for c in cols])
    assert got.shape == want.shape == (2001, len(cols))
    scale = np.max(np.abs(want), axis=0)
    assert np.all(np.abs(got - want) <= 1e-9 * scale), np.max(np.abs(got - want) / scale, axis=0)
    assert pg.errors == []


# ---- the fluid layer (issue 21): the view's own toggle, the engine's hull and body velocity ----
FLOW = "(on) => document.querySelector('.saucer-view').dataset.flow === on"
SEGMENTS = "() => Number(document.querySelector('.saucer-view').dataset.flowSegments || 0)"
#: how many canvas pixels differ from those remembered by REMEMBER (tests/browser/test_flow_layer.py)
CHANGED = """() => { const c = document.querySelector('canvas.saucer-canvas');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const ref = window.__refPixels; let changed = 0;
  for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - ref[i]) + Math.abs(d[i + 1] - ref[i + 1])
      + Math.abs(d[i + 2] - ref[i + 2]) > 30) changed++;
  return {changed, total: d.length / 4}; }"""
REMEMBER = """() => { const c = document.querySelector('canvas.saucer-canvas');
  window.__refPixels = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; }"""
DRAWS = "() => Number(document.querySelector('.saucer-view').dataset.draws)"


def _drawn_after(pg, d0: int) -> None:
    pg.wait_for_function("(d) => Number(document.querySelector('.saucer-view').dataset.draws) > d", arg=d0)
    pg.wait_for_function(
        """() => { const v = document.querySelector('.saucer-view'); return v.dataset.animating === 'false'
        && (v.dataset.drawnVersion || '0') === (v.dataset.dataVersion || '0'); }"""
    )


def test_fluid_layer_as_in_the_voila_app(open_static, output_dir):
    """The view's toggle ``saucer-flow-toggle`` (off by default): streamlines round the hull the
    core names, the canvas description says what the fluid does, the key w turns it off, and
    playing with it on asks nothing of any server."""
    q = "preset=ex6-engineering"
    s = st.AppState.from_query(q)
    hull_text = st.evaluate(s).flow_layer[0]["text"]
    pg = open_static(q)
    wait_shown(pg, s)
    toggle = pg.locator(".saucer-flow-toggle")
    assert toggle.evaluate("(b) => b.tagName") == "BUTTON" and "Fluid" in toggle.inner_text()
    assert toggle.get_attribute("aria-pressed") == "false"
    assert pg.get_attribute(".saucer-view", "data-flow") == "off"
    assert "Fluid layer" not in pg.get_attribute(".saucer-canvas", "aria-label")
    pg.evaluate(REMEMBER)
    d0 = pg.evaluate(DRAWS)
    toggle.focus()
    pg.keyboard.press("Enter")  # by keyboard, as a student would
    pg.wait_for_function(FLOW, arg="on")
    _drawn_after(pg, d0)
    assert toggle.get_attribute("aria-pressed") == "true"
    assert pg.get_attribute(".saucer-view", "data-flow-available") == "true"
    px = pg.evaluate(CHANGED)
    assert px["changed"] > 0.03 * px["total"], px  # streamlines and tracers drawn
    assert pg.evaluate(SEGMENTS) > 100
    pg.locator(".saucer-view").screenshot(path=str(output_dir / "static_flow_lab.png"))
    assert hull_text in pg.inner_text(".saucer-flow-note")  # which hull: the core's sentence
    label = pg.get_attribute(".saucer-canvas", "aria-label")
    assert "Fluid layer on. Streamlines seen from the lab" in label
    assert "Dots are fluid particles carried by the flow" in label
    assert hull_text in label
    # seen from the body: another picture
    d0 = pg.evaluate(DRAWS)
    pg.select_option(".saucer-flow-frame", "body")
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.flowFrame === 'body'")
    _drawn_after(pg, d0)
    assert "Streamlines seen from the body" in pg.get_attribute(".saucer-canvas", "aria-label")
    # playing with the fluid on: the tracers move, nothing is requested
    n_requests = len(pg.requests)
    pg.click(".saucer-play")
    d0 = pg.evaluate(DRAWS)
    pg.wait_for_function(
        "(d) => Number(document.querySelector('.saucer-view').dataset.draws) >= d", arg=d0 + 60
    )
    pg.click(".saucer-play")
    assert pg.evaluate("() => document.querySelector('.saucer-view').saucerTracers().steps") > 0
    assert pg.requests[n_requests:] == [] and pg.outside == []
    # the canvas key w turns the layer off, and on again
    pg.focus(".saucer-canvas")
    pg.keyboard.press("w")
    pg.wait_for_function(FLOW, arg="off")
    assert toggle.get_attribute("aria-pressed") == "false"
    pg.keyboard.press("w")
    pg.wait_for_function(FLOW, arg="on")
    assert pg.errors == []
    # axe-core with the layer on (axe's own reads of the style sheet are refused on file://)
    pg.add_script_tag(content=AXE_JS.read_text(encoding="utf8"))
    found = pg.evaluate(
        """async (tags) => (await axe.run(document, {runOnly: {type: 'tag', values: tags},
        resultTypes: ['violations']})).violations.map((v) => v.id)""",
        WCAG,
    )
    assert found == [], found


def test_fluid_layer_says_why_there_is_no_flow(open_static):
    """A robot given by masses that no ellipse has: the core's message, no streamlines; a
    robot by masses with an ellipse: the flow round that ellipse."""
    q = "robot=physical&mu1=0.7&mu2=0.7&J_fluid=0.2"
    s = st.AppState.from_query(q)
    why = st.evaluate(s).flow_layer[0]["text"]
    assert why.startswith("No flow is drawn: ")
    pg = open_static(q)
    wait_shown(pg, s)
    pg.click(".saucer-flow-toggle")
    pg.wait_for_function(FLOW, arg="on")
    assert pg.get_attribute(".saucer-view", "data-flow-available") == "false"
    pg.wait_for_function(
        "(t) => document.querySelector('.saucer-flow-note').textContent.includes(t)", arg=why
    )
    assert pg.evaluate(SEGMENTS) == 0
    # the app keeps working: masses that an ellipse has
    q2 = "robot=physical"
    s2 = st.AppState.from_query(q2)
    pg.click(".saucer-robot button[data-value=lambdas]")
    pg.click(".saucer-robot button[data-value=physical]")
    pg.locator(".saucer-J_fluid-text input").fill("0.1")
    pg.locator(".saucer-J_fluid-text input").press("Enter")
    pg.locator(".saucer-mu1-text input").fill("0.3")
    pg.locator(".saucer-mu1-text input").press("Enter")
    pg.locator(".saucer-mu2-text input").fill("1.2")
    pg.locator(".saucer-mu2-text input").press("Enter")
    wait_shown(pg, s2)
    pg.wait_for_function("() => document.querySelector('.saucer-view').dataset.flowAvailable === 'true'")
    assert st.evaluate(s2).flow_layer[0]["text"] in pg.inner_text(".saucer-flow-note")
    pg.wait_for_function(f"() => ({SEGMENTS})() > 100")
    assert pg.errors == []


# ---- mission mode (issue 25): the Voila app's panel with js/engine/missions.js behind it --------
MISSION_VIEW_DONE = """(n) => { const v = document.querySelector('.saucer-mission-view');
  return !!v && Number(v.dataset.pathSamples) > 0 && Number(v.dataset.planSamples) >= n
    && v.dataset.drawnVersion === v.dataset.dataVersion && Number(v.dataset.draws) > 0; }"""


def _type(pg, cls: str, text: str) -> None:
    box = pg.locator(f".{cls} input")
    box.focus()
    box.press("Control+A")
    pg.keyboard.type(text)
    box.press("Enter")


def _press(pg, selector: str, key: str = "Enter") -> None:
    pg.focus(selector)
    pg.keyboard.press(key)


def _axe(pg) -> list:
    if not pg.evaluate("() => typeof axe !== 'undefined'"):
        pg.add_script_tag(content=AXE_JS.read_text(encoding="utf8"))
    return pg.evaluate(
        """async (tags) => (await axe.run(document, {runOnly: {type: 'tag', values: tags},
        resultTypes: ['violations']})).violations.map((v) => ({id: v.id,
          nodes: v.nodes.slice(0, 3).map((n) => n.target.join(' '))}))""",
        WCAG,
    )


def test_mission_mode_by_keyboard_with_the_cores_verdicts(open_static):
    from saucer_edu.core import missions as ms

    pg = open_static()
    wait_shown(pg, st.AppState())
    assert pg.locator("button.saucer-mission").count() == 1
    _press(pg, "button.saucer-mission", "Space")
    pg.wait_for_selector(".saucer-mission-select")
    for lvl in ms.LEVELS:  # the select screen says every level's goal
        assert lvl.goal in pg.inner_text(".saucer-mission-select")
    _press(pg, "button.saucer-mission-level-2")
    pg.wait_for_selector(".saucer-mission-goal h2:has-text('Level 2')")
    _type(pg, "saucer-mission-zeta", "0.54")
    _type(pg, "saucer-mission-periods", "5")
    _type(pg, "saucer-mission-turn", "90")
    _press(pg, "button.saucer-mission-add")
    pg.wait_for_selector(".saucer-mission-legs li")
    assert "turn +90.0°, then 5 periods at ζ̂ = 0.54 m" in pg.inner_text(".saucer-mission-legs")
    # the planner first: its route is shown, the lesson is not (the student's own route has not passed)
    _press(pg, "button.saucer-mission-plan")
    pg.wait_for_selector(".saucer-mission-result[data-passed='true']")
    assert "Planner's route: passed." in pg.inner_text(".saucer-mission-score")
    assert pg.locator(".saucer-mission-lesson").count() == 0
    _press(pg, "button.saucer-mission-sail")
    pg.wait_for_function("() => document.querySelectorAll('.saucer-mission-result').length === 2")
    want = ms.sail(ms.level(2), [ms.MissionLeg(turn=90, periods=5, zeta_hat=0.54)])
    assert want.passed
    text = pg.inner_text(".saucer-mission-score")
    mine = f"Your route: passed. Time {want.score.time:.1f} s, energy {want.score.energy / 1e3:.1f} kJ/m"
    assert mine in text
    for c in want.checks:
        assert c.text in text
    route = ms.planner_route(ms.level(2))
    planned = ms.sail_route(ms.level(2), ms.planned_legs(route), route.controls, route.periods)
    assert f"Planner's route: passed. Time {planned.score.time:.1f} s" in text
    assert f"energy {planned.score.energy / 1e3:.1f} kJ/m" in text
    assert ms.level(2).lesson in pg.inner_text(".saucer-mission-lesson")  # now, after its own route
    pg.wait_for_function(MISSION_VIEW_DONE, arg=2)
    pg.wait_for_function(
        "() => (document.querySelector('.saucer-mission-live')?.textContent || '').startsWith('Passed.')"
    )
    label = pg.get_attribute(".saucer-mission-canvas", "aria-label")
    assert "buoy 1 at" in label and "Your route takes 38 s" in label
    _press(pg, ".saucer-mission-canvas", "End")
    pg.wait_for_function("() => document.querySelector('.saucer-mission-view').dataset.progress === '1'")
    # the share link is the Voila app's
    assert pg.get_attribute("a.saucer-mission-share", "href") == "?mission=2/t90,n5,z0.54"
    _press(pg, "button.saucer-mission-remove")
    pg.wait_for_selector(".saucer-mission-empty")
    # bad input: the core's message, the panel keeps working
    _type(pg, "saucer-mission-zeta", "0.9")
    _press(pg, "button.saucer-mission-add")
    pg.wait_for_selector(".saucer-mission-message [role=alert]:has-text('outside the hull')")
    assert pg.outside == [] and pg.errors == [], (pg.outside, pg.errors)
    assert {u.split("?")[0].rsplit("/", 1)[1] for u in pg.requests} == set(FILES)


def test_a_mission_link_made_by_the_voila_app_opens_the_same(open_static):
    from urllib.parse import urlencode

    from saucer_edu.core import missions as ms
    from saucer_edu.mission import split_query

    legs = ms.planned_legs(ms.planner_route(ms.level(4)))
    for text in (ms.to_link(4, legs), ms.to_link(5, [ms.MissionLeg(periods=9, zeta_hat=0.4)], (1.5, -1.2))):
        query = "preset=ex3-smooth&" + urlencode({"mission": text}, safe="/,")
        _, mission = split_query(query)  # what the Voila app reads of it
        link = ms.parse_link(mission)
        v = ms.sail(link.level, link.legs)
        pg = open_static(query)
        wait_shown(pg, st.preset_state("ex3-smooth"))  # the rest of the link: the app's state
        pg.wait_for_selector(f".saucer-mission-goal h2:has-text('Level {link.level.number}')")
        pg.wait_for_selector(f".saucer-mission-result[data-passed='{str(v.passed).lower()}']")
        assert len(pg.query_selector_all(".saucer-mission-legs li")) == len(link.legs)
        text_shown = pg.inner_text(".saucer-mission-score")
        assert f"Time {v.score.time:.1f} s, energy {v.score.energy / 1e3:.1f} kJ/m" in text_shown
        for c in v.checks:
            assert c.text in text_shown
        pg.wait_for_function(MISSION_VIEW_DONE, arg=0)
        assert pg.get_attribute("a.saucer-mission-share", "href") == "?mission=" + text
        # the address keeps the challenge: a reload opens it again
        want_url = f"?{st.preset_state('ex3-smooth').to_query()}&" + urlencode({"mission": text}, safe="/,")
        pg.wait_for_function("(q) => document.querySelector('.saucer-app').dataset.url === q", arg=want_url)
        pg.reload()
        pg.wait_for_selector(f".saucer-mission-result[data-passed='{str(v.passed).lower()}']")
        assert pg.errors == [] and pg.outside == []
        pg.context.close()


@pytest.mark.parametrize("text", ["9", "1/n5,znan", "1,x0.2,y0", "2/t90,n5,z0.5,q1", "3/n400,z0.5"])
def test_a_forged_mission_link_gives_a_visible_message(open_static, text):
    from saucer_edu.core import missions as ms

    with pytest.raises(ValueError) as e:
        ms.parse_link(text)
    pg = open_static("mission=" + text.replace("/", "%2F"))
    wait_shown(pg, st.AppState())  # the app itself is drawn and working
    want = f"⚠ Mission link not applied: {e.value}"
    pg.wait_for_function(
        "(t) => (document.querySelector('.saucer-mission-message')?.textContent || '') === t", arg=want
    )
    assert pg.is_visible(".saucer-mission-message")
    pg.click("button.saucer-mission-level-1")  # and the panel keeps working
    pg.wait_for_selector(".saucer-mission-goal h2:has-text('Level 1')")
    assert pg.errors == []


def test_mission_mode_on_a_phone_and_axe(open_static, output_dir):
    pg = open_static(
        "mission=3/n12,z0.54",
        viewport={"width": 390, "height": 844},
        has_touch=True,
        is_mobile=True,
        device_scale_factor=2,
    )
    pg.wait_for_selector(".saucer-mission-result")
    pg.wait_for_function(MISSION_VIEW_DONE, arg=0)
    sw = pg.evaluate("() => [document.documentElement.scrollWidth, window.innerWidth]")
    assert sw[0] <= sw[1] + 1, f"sideways scrolling on a phone: {sw}"
    box = pg.locator(".saucer-mission-canvas").bounding_box()
    assert box["x"] >= 0 and box["x"] + box["width"] <= 391
    for cls in ("saucer-mission-add", "saucer-mission-sail", "saucer-mission-plan"):
        b = pg.locator(f"button.{cls}").bounding_box()
        assert b["x"] + b["width"] <= 391 and b["height"] >= 24, (cls, b)
    pg.screenshot(path=str(output_dir / "static_mission_phone.png"), full_page=True)
    assert pg.errors == []
    assert _axe(pg) == []
    pg.click("button.saucer-mission-plan")
    pg.wait_for_function(MISSION_VIEW_DONE, arg=2)
    pg.click("button.saucer-mission-levels")
    pg.wait_for_selector(".saucer-mission-select")
    assert _axe(pg) == [], "the level select on a phone"


def test_a_leg_may_use_the_apps_own_smooth_start(open_static):
    """The gait list offers the app's current gait: a smooth start becomes a leg with its φ̂ and
    k; a zigzag gets the Voila app's message (it does not start from rest)."""
    pg = open_static("gait=smooth&phi_hat=0.9&k=5")
    wait_shown(pg, st.AppState.from_query("gait=smooth&phi_hat=0.9&k=5"))
    pg.click("button.saucer-mission")
    pg.click("button.saucer-mission-level-1")
    pg.wait_for_selector(".saucer-mission-goal h2:has-text('Level 1')")
    pg.select_option(".saucer-mission-gait select", label="the app's current gait (a smooth start)")
    _type(pg, "saucer-mission-zeta", "0.4")
    pg.click("button.saucer-mission-add")
    pg.wait_for_selector(".saucer-mission-legs li")
    assert "5 periods at ζ̂ = 0.4 m (φ̂ = 0.9 rad, k = 5)" in pg.inner_text(".saucer-mission-legs")
    pg.click(".saucer-gait button[data-value=zigzag]")
    wait_shown(pg, st.AppState.from_query("gait=zigzag&phi_hat=0.9&k=5"))
    pg.click("button.saucer-mission-add")
    pg.wait_for_selector(".saucer-mission-message [role=alert]:has-text(\"the app's gait is 'zigzag'\")")
    assert len(pg.query_selector_all(".saucer-mission-legs li")) == 1
    assert pg.errors == []
