"""The course site (``bash run.sh site``): it builds, and every page opens cleanly in Chromium.

The build executes every lecture notebook (MyST-NB, cached by content in
``build/site/jupyter_cache``; ``-W`` turns a broken reference or a missing image into a build
error). Then each page is opened in headless Chromium over HTTP: no request may fail, every
internal link must lead to a page or file of the site, every image must have loaded, no cell may
show an error, MathJax must have typeset every formula without an error box (``mjx-merror``), every
labelled equation of the notebook must carry its label as a link target, no displayed formula may
be cut off behind a scrollbar on a desktop screen, and on a 390 px wide phone screen the page must
not scroll sideways.
"""

from __future__ import annotations

import functools
import http.server
import json
import re
import subprocess
import sys
import threading
from pathlib import Path
from urllib.parse import urldefrag, urlparse

import pytest

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "build" / "site" / "html"
SHOTS = ROOT / "build" / "site" / "screenshots"
LECTURES = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))

pytestmark = [pytest.mark.browser, pytest.mark.slow]  # builds the site, opens it in Chromium


@pytest.fixture(scope="module")
def site():
    res = subprocess.run(
        [sys.executable, str(ROOT / "docs" / "site" / "build.py"), str(OUT)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=3600,
    )
    assert res.returncode == 0, (res.stdout + res.stderr)[-6000:]

    class Handler(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):  # quiet
            pass

    class Quiet(http.server.ThreadingHTTPServer):
        def handle_error(self, request, client_address):  # a browser closing early is fine
            pass

    server = Quiet(("127.0.0.1", 0), functools.partial(Handler, directory=str(OUT)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()


def test_every_lecture_is_a_page_with_its_outputs(site):
    for stem in LECTURES:
        page = (OUT / f"{stem}.html").read_text(encoding="utf-8")
        assert "cell_output" in page, stem  # executed: outputs are there
        assert "data:image/png;base64" in page or "<img" in page, stem
        assert "Traceback (most recent call last)" not in page, stem
    # the lecturer's guide, with the answers, is not on the students' site
    assert not list(OUT.rglob("teaching*"))


def _wait_for_math(page) -> None:
    """MathJax (served by the site itself) has typeset every formula: no raw TeX is left."""
    if page.locator(".math").count() == 0:
        return
    page.wait_for_function(
        "() => window.MathJax && MathJax.startup && MathJax.startup.promise "
        "&& document.querySelectorAll('mjx-container').length > 0",
        timeout=120_000,
    )
    page.evaluate("MathJax.startup.promise.then(() => true)")
    raw = page.evaluate(
        "[...document.querySelectorAll('article p, article li')]"
        ".filter(e => /\\\\\\(|\\\\\\[/.test(e.innerText)).length"
    )
    assert raw == 0, f"{raw} paragraphs still show raw TeX"


def _math_errors(page) -> list[str]:
    """The messages of MathJax's error boxes on the page (after typesetting has finished)."""
    return page.evaluate(
        "[...document.querySelectorAll('mjx-merror')]"
        ".map(e => e.getAttribute('data-mjx-error') || e.textContent)"
    )


def _tags(stem: str) -> list[str]:
    """The equation labels (``\\tag{...}``) of a lecture's markdown."""
    nb = json.loads((ROOT / "notebooks" / f"{stem}.ipynb").read_text(encoding="utf-8"))
    text = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    return re.findall(r"\\tag\{([^}]*)\}", text)


def _pages() -> list[str]:
    return ["index"] + LECTURES


@pytest.mark.parametrize("stem", _pages())
def test_page_opens_without_broken_links_figures_or_errors(site, browser, stem):
    ctx = browser.new_context(viewport={"width": 1200, "height": 900})
    page = ctx.new_page()
    failed: list[str] = []
    page.on("requestfailed", lambda r: failed.append(f"{r.url} ({r.failure})"))
    page.on("response", lambda r: failed.append(f"{r.url} (HTTP {r.status})") if r.status >= 400 else None)
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    outside: list[str] = []  # the site loads nothing from elsewhere (no CDN): it works offline
    page.on(
        "request",
        lambda r: (
            outside.append(r.url) if not (r.url.startswith(site) or r.url.startswith("data:")) else None
        ),
    )
    try:
        page.goto(site + f"{stem}.html", wait_until="load")
        page.wait_for_load_state("networkidle")
        _wait_for_math(page)
        assert _math_errors(page) == [], f"{stem}: MathJax error boxes"
        # every labelled equation is a link target: MathJax gives its tag the id mjx-eqn:<label>,
        # and a link to it (page.html#mjx-eqn:label) scrolls there
        ids = set(page.evaluate("[...document.querySelectorAll('mjx-container [id]')].map(e => e.id)"))
        tags = _tags(stem) if stem != "index" else []
        missing = [t for t in tags if f"mjx-eqn:{t}" not in ids]
        assert not missing, f"{stem}: labelled equations without their anchor: {missing}"
        for t in tags:
            # (instant: the theme scrolls smoothly, and the test must not wait for an animation)
            assert page.evaluate(
                "id => { const e = document.getElementById(id);"
                " e.scrollIntoView({behavior: 'instant', block: 'center'});"
                " const r = e.getBoundingClientRect();"
                " return r.height > 0 && r.top >= 0 && r.bottom <= innerHeight; }",
                f"mjx-eqn:{t}",
            ), t
        # no displayed formula is cut off behind a scrollbar at a desktop width
        cut = page.evaluate(
            "[...document.querySelectorAll('article div.math, article mjx-container"
            '[display="true"]\')].filter(e => e.scrollWidth > e.clientWidth + 1)'
            ".map(e => e.textContent.slice(0, 60))"
        )
        assert cut == [], f"{stem}: formulas wider than the page: {cut}"
        assert not failed, failed
        assert not errors, errors
        assert not outside, outside
        broken_images = page.evaluate(
            "[...document.images].filter(i => !i.complete || i.naturalWidth === 0)"
            ".map(i => i.src.slice(0, 80))"
        )
        assert not broken_images, broken_images
        assert page.evaluate("document.images.length") >= 1
        hrefs = page.evaluate("[...document.querySelectorAll('a[href]')].map(a => a.href)")
        for href in hrefs:
            url, frag = urldefrag(href)
            parsed = urlparse(url)
            if parsed.scheme in ("http", "https") and url.startswith(site):
                target = OUT / parsed.path.lstrip("/")
                if target.is_dir():
                    target = target / "index.html"
                assert target.exists(), f"{stem}: broken link {href}"
                if frag and target.suffix == ".html":
                    text = target.read_text(encoding="utf-8")
                    assert f'id="{frag}"' in text, f"{stem}: broken anchor {href}"
            elif parsed.scheme in ("http", "https"):
                # outside links are allowed only to the paper's and the project's own pages; none
                # is fetched here (no network): list them so a reviewer sees them
                assert parsed.netloc, href
        body = page.inner_text("body")
        assert "Traceback (most recent call last)" not in body
        assert page.locator(".output.traceback, .output.error").count() == 0
    finally:
        ctx.close()


@pytest.mark.parametrize("stem", ["index", "02_tumbling", "06_engineering_estimates"])
def test_readable_on_a_phone(site, browser, stem):
    """390 px wide (a phone): no sideways scrolling of the page; text at a readable size."""
    ctx = browser.new_context(
        viewport={"width": 390, "height": 844}, device_scale_factor=2, is_mobile=True, has_touch=True
    )
    page = ctx.new_page()
    try:
        page.goto(site + f"{stem}.html", wait_until="load")
        _wait_for_math(page)
        SHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SHOTS / f"{stem}-390px.png"))
        width = page.evaluate("document.documentElement.scrollWidth")
        assert width <= 391, f"{stem}: the page is {width} px wide on a 390 px screen"
        size = page.evaluate(
            "parseFloat(getComputedStyle(document.querySelector('article p') || document.body).fontSize)"
        )
        assert size >= 14
        wide_images = page.evaluate(
            "[...document.querySelectorAll('article img')]"
            ".filter(i => i.getBoundingClientRect().right > 391).length"
        )
        assert wide_images == 0
    finally:
        ctx.close()


# ---- the lecture widgets, live in the page ------------------------------------------------
def _lecture_keys(stem: str) -> list[str]:
    """The lecture widgets a notebook shows (``lecture_widgets.<name>()`` in its code cells)."""
    nb = json.loads((ROOT / "notebooks" / f"{stem}.ipynb").read_text(encoding="utf-8"))
    code = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    return re.findall(r"lecture_widgets\.(\w+)\(\)", code)


def _python_readout(key: str, values: dict[str, float]) -> str:
    from saucer_edu import lecture_widgets as lw

    w = lw.BY_NAME[key]()
    w.set(**values)
    return w.readout


def _live_values(widget) -> dict[str, float]:
    return widget.evaluate(
        "w => Object.fromEntries([...w.querySelectorAll('input[type=range]')].map("
        "i => [i.className.replace('saucer-lw-', ''), Number(i.value)]))"
    )


def _page_error(m) -> bool:
    """A console error of the page (not the browser's own look for /favicon.ico, which the
    site does not have: over HTTP that is a 404 the page never asked for)."""
    return m.type == "error" and not m.location.get("url", "").endswith("/favicon.ico")


WIDGET_PAGES = [s for s in LECTURES if _lecture_keys(s)]
UNIT = re.compile(r"\[[^\]]+\]|dimensionless")


@pytest.mark.parametrize("stem", WIDGET_PAGES)
def test_lecture_widgets_run_in_the_page(site, browser, stem):
    """Every lecture widget is live (the drag widget too): its readout is the Python widget's, a
    slider moved with the keyboard changes the readout to the Python widget's for the new value,
    a refused value gets the kernel widget's message; no snapshot is left on the page. No
    console error, no request leaves the site."""
    from saucer_edu import lecture_widgets as lw

    ctx = browser.new_context(viewport={"width": 1200, "height": 900})
    page = ctx.new_page()
    errors: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if _page_error(m) else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    outside: list[str] = []
    page.on(
        "request",
        lambda r: outside.append(r.url) if not r.url.startswith((site, "data:")) else None,
    )
    try:
        page.goto(site + f"{stem}.html", wait_until="load")
        keys = _lecture_keys(stem)
        assert set(keys) <= lw.BROWSER_ENGINE
        page.wait_for_function(
            "n => document.querySelectorAll('.saucer-lw-live').length === n", arg=len(keys)
        )
        assert page.locator(".saucer-lecture-widget-static").count() == 0
        for key in keys:
            w = page.locator(f"[data-saucer-live={key}]")
            start = _live_values(w)
            assert w.get_attribute("data-readout") == _python_readout(key, start), key
            assert w.locator(".saucer-lw-readout").inner_text().replace("\n", " ") == _python_readout(
                key, start
            ).replace("\n", " ")
            # every axis of the picture that shows numbers carries its unit
            for xlabel, ylabel in json.loads(w.locator("canvas").get_attribute("data-axes")):
                assert UNIT.search(ylabel), (key, ylabel)
                assert xlabel == "" or UNIT.search(xlabel), (key, xlabel)
            assert w.locator("canvas").get_attribute("aria-label").startswith("Picture:")
            # move the first slider one step with the keyboard (as a student does)
            rng = w.locator("input[type=range]").first
            before = w.get_attribute("data-readout")
            rng.focus()
            at_max = rng.evaluate("i => Number(i.value) >= Number(i.max)")
            rng.press("ArrowLeft" if at_max else "ArrowRight")
            page.wait_for_function(
                "([k, b]) => document.querySelector(`[data-saucer-live=${k}]`).dataset.readout !== b",
                arg=[key, before],
            )
            moved = _live_values(w)
            assert moved != start
            assert w.get_attribute("data-readout") == _python_readout(key, moved), (key, moved)
            # a value out of range, typed into the number box: the kernel widget's message, the
            # widget keeps its state
            s = lw.BY_NAME[key]()._spec[0]
            bad = float(s.max + 10 * s.step)
            box = w.locator(f".saucer-lw-{s.name}-value")
            box.fill(repr(bad))
            box.press("Enter")
            msg = w.locator(".saucer-lw-message")
            expected = lw.out_of_range(s, bad)
            page.wait_for_function(
                "([k, m]) => document.querySelector(`[data-saucer-live=${k}] .saucer-lw-message`)"
                ".textContent === m",
                arg=[key, expected],
            )
            assert msg.is_visible()
            assert _live_values(w) == moved and w.get_attribute("data-readout") == _python_readout(key, moved)
            # and a good value clears the message
            box.fill(repr(float(s.value)))
            box.press("Enter")
            page.wait_for_function(
                "k => document.querySelector(`[data-saucer-live=${k}] .saucer-lw-message`)"
                ".textContent === ''",
                arg=key,
            )
        assert not errors, errors
        assert not outside, outside
    finally:
        ctx.close()


def test_lecture_widgets_run_from_file_urls(site, browser):
    """Opened from a folder (file://), the widgets run too, and nothing is fetched from elsewhere."""
    page = browser.new_page(viewport={"width": 1200, "height": 900})
    errors: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if _page_error(m) else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    outside: list[str] = []
    page.on(
        "request", lambda r: outside.append(r.url) if not r.url.startswith(("file://", "data:")) else None
    )
    try:
        page.goto((OUT / "04_examples_1_to_3.html").as_uri(), wait_until="load")
        w = page.locator("[data-saucer-live=bessel]")
        w.wait_for()
        box = w.locator(".saucer-lw-phi_hat-value")
        box.fill("4.5")
        box.press("Enter")
        page.wait_for_function(
            "() => document.querySelector('[data-saucer-live=bessel]').dataset.readout.includes('4.500 rad')"
        )
        assert w.get_attribute("data-readout") == _python_readout("bessel", {"phi_hat": 4.5})
        assert "reversed" in w.get_attribute("data-readout")
        assert not errors, errors
        assert not outside, outside
    finally:
        page.close()


WCAG = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"]


@pytest.mark.parametrize("stem", ["00_added_mass_and_the_fluid", "05_small_amplitudes"])
def test_axe_finds_no_violation_on_a_page_with_live_widgets(site, browser, stem):
    axe = ROOT / "node_modules" / "axe-core" / "axe.min.js"
    if not axe.is_file():
        pytest.fail("axe-core is missing: run `npm ci` in the repository root")
    page = browser.new_page(viewport={"width": 1200, "height": 900})
    try:
        page.goto(site + f"{stem}.html", wait_until="load")
        page.wait_for_selector(".saucer-lw-live canvas[aria-label]")
        _wait_for_math(page)
        page.add_script_tag(content=axe.read_text(encoding="utf8"))
        result = page.evaluate(
            """async (tags) => { const r = await axe.run(document, {runOnly: {type: 'tag',
            values: tags}, resultTypes: ['violations']});
            return r.violations.map(v => ({id: v.id, help: v.help,
              nodes: v.nodes.slice(0, 5).map(n => n.target.join(' '))})); }""",
            WCAG,
        )
        assert result == [], json.dumps(result, ensure_ascii=False)
    finally:
        page.close()
