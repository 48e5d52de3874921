"""Speed of the Voila app in headless Chromium, against a plain interact notebook.

Run:  .venv/bin/python benchmarks/bench_app.py            (everything)
      .venv/bin/python benchmarks/bench_app.py --static   (the static edition vs the baseline only)
      .venv/bin/python benchmarks/bench_app.py --panels   (every panel open vs the baseline only)
      .venv/bin/python benchmarks/bench_app.py --flow     (the view's fluid layer on vs off only)

Measures, in one run on this machine:
  * slider to pixels: key press on the phi_hat slider until the picture changes
    (app: the view's canvas redraw; baseline: the new matplotlib PNG is painted);
  * a burst of 30 rapid slider steps: time from the last key to the final redraw, and
    whether the final state matches the final value;
  * animation frame rate and kernel messages sent by the page during playback;
  * navigation to first pixels of the dashboard (preheated kernels);
  * with every panel open (benchmarks/app_with_plots.ipynb: the view with its shape-space
    panel, the plots and the energy budget, all drawn in the browser): key press on the
    phi_hat slider until the last panel has painted the new state (the charts, whose message
    leaves the kernel after the view's), and until the view has.
  * the fluid layer (streamlines and tracers, computed in the browser each frame): animation
    frame rate, frame-to-frame intervals and slider to pixels with the layer on and off, in
    the same page, alternating (targets: >= 50 frames/s, slider to pixels on <= 1.3 x off).
  * the static edition (``bash run.sh static``, served from 127.0.0.1 by a plain file
    server): slider to pixels of the view (and with the plots open, of the charts), first
    pixels after navigation, the page's bytes and the browser's CPU time per change
    (``--static``: the static edition and the interact baseline only).
Figures go to docs/performance.md; nothing is asserted.
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

from playwright.sync_api import TimeoutError as PlaywrightTimeoutError
from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from saucer_edu import app  # noqa: E402
from saucer_edu.serving.launch import voila_server  # noqa: E402

ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]

# In-page probe: time from a keydown on the slider to the next change of the target.
PROBE = """
([targetSel, attr]) => {
  window.__lat = [];
  window.__keyT = null;
  if (!window.__keyHooked) {
    document.addEventListener('keydown', () => { window.__keyT = performance.now(); }, true);
    window.__keyHooked = true;
  }
  const target = document.querySelector(targetSel);
  const obs = new MutationObserver(() => {
    if (window.__keyT !== null) {
      const t0 = window.__keyT;
      window.__keyT = null;
      if (attr) {
        // the view sets this attribute right after drawing the canvas (in its own
        // animation frame): the new pixels are on screen at this composite
        window.__lat.push(performance.now() - t0);
      } else {
        // a DOM change (new <img>, new text) is painted at the next animation frame
        requestAnimationFrame(() => window.__lat.push(performance.now() - t0));
      }
    }
  });
  if (window.__obs) window.__obs.disconnect();  // one probe at a time
  window.__obs = obs;
  obs.observe(target, attr ? {attributes: true, attributeFilter: [attr]}
                           : {attributes: true, childList: true, subtree: true});
}
"""


NAV_RUNS = 7
NAV_TIMEOUT_MS = 30_000  # a navigation that takes longer is reported as a time-out


def _fill_delay() -> float:
    """Seconds Voila waits before refilling the preheated pool (``voila.json``)."""
    cfg = app.settings()
    return float(cfg.get("VoilaKernelManager", {}).get("fill_delay", 1.0))


def pct(xs, p):
    xs = sorted(xs)
    k = max(0, min(len(xs) - 1, round(p / 100 * (len(xs) - 1))))
    return xs[k]


def slider_latency(page, slider_sel: str, target_sel: str, attr: str | None, n: int = 25):
    page.evaluate(PROBE, [target_sel, attr])
    handle = page.locator(
        f"{slider_sel} .noUi-handle, {slider_sel} .slider-handle, {slider_sel} [role=slider]"
    ).first
    handle.focus()
    lat = []
    for i in range(n):
        page.evaluate("window.__lat = []")
        page.keyboard.press("ArrowRight" if i % 2 == 0 else "ArrowLeft")
        t0 = time.monotonic()
        while time.monotonic() - t0 < 5:
            got = page.evaluate("window.__lat")
            if got:
                lat.append(got[0])
                break
            page.wait_for_timeout(5)
        page.wait_for_timeout(150)
    return lat


def launch(p):
    return p.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS)


def bench_app(p) -> dict:
    out = {}
    with voila_server(ROOT / "apps" / "saucer.ipynb", "--pool_size=2") as url:
        time.sleep(8)  # let the kernel pool fill
        browser = launch(p)
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(url)
        page.wait_for_selector(".saucer-view[data-draws]", timeout=90_000)
        page.wait_for_timeout(1500)
        lat = slider_latency(page, ".saucer-phi_hat", ".saucer-view", "data-draws")
        out["app_latency"] = lat
        # burst of 30 steps
        handle = page.locator(".saucer-phi_hat .noUi-handle, .saucer-phi_hat .slider-handle").first
        handle.focus()
        before = page.input_value(".saucer-phi_hat-text input")
        page.evaluate("""() => { window.__draws = []; const v = document.querySelector('.saucer-view');
            new MutationObserver(() => window.__draws.push([performance.now(),
                Number(v.dataset.drawnVersion)]))
              .observe(v, {attributes: true, attributeFilter: ['data-draws']}); }""")
        for _ in range(30):
            page.keyboard.press("ArrowRight")
        t_last = page.evaluate("performance.now()")
        page.wait_for_timeout(1500)
        draws = page.evaluate("window.__draws")
        after = page.input_value(".saucer-phi_hat-text input")
        final = max(v for _, v in draws) if draws else None
        first_final = min(t for t, v in draws if v == final) if draws else float("nan")
        out["burst_settle_ms"] = first_final - t_last
        out["burst_last_draw_ms"] = (max(t for t, _ in draws) - t_last) if draws else float("nan")
        out["burst_versions"] = len({v for _, v in draws})
        out["burst_values"] = (before, after)
        out["burst_speed"] = page.inner_text(".saucer-mean-speed")
        # animation
        ws_frames = []
        page.on("websocket", lambda ws: ws.on("framesent", lambda f: ws_frames.append(f)))
        page.click(".saucer-play")
        page.wait_for_timeout(500)
        d0 = int(page.get_attribute(".saucer-view", "data-draws"))
        n_before = len(ws_frames)
        t0 = time.monotonic()
        page.wait_for_timeout(3000)
        d1 = int(page.get_attribute(".saucer-view", "data-draws"))
        out["fps"] = (d1 - d0) / (time.monotonic() - t0)
        out["kernel_msgs_during_play"] = len(ws_frames) - n_before
        page.click(".saucer-play")
        browser.close()
        # navigation to first pixels, two ways; between navigations the preheated pool
        # refills (Voila waits fill_delay after a page takes the kernel, then the new
        # kernel runs the notebook for ~3 s)
        settle = _fill_delay() + 6.0
        nav_window = time_navigations(p, url, ".saucer-view[data-draws]", NAV_RUNS, settle, open_window=True)
        nav = time_navigations(p, url, ".saucer-view[data-draws]", NAV_RUNS, settle, open_window=False)
        out["nav_window_s"] = nav_window
        out["nav_s"] = nav
    return out


def time_navigations(p, url: str, ready: str, runs: int, settle: float, open_window: bool) -> list[float]:
    """Seconds from navigating to ``url`` until ``ready`` is on the page, ``runs`` times.

    ``open_window``: a student's open browser window (its own profile: nothing cached)
    follows a link -- timed from the navigation, after the new window has finished its own
    start-up work (Chromium preloads its omnibox WebUI renderer in every window). Otherwise a
    new browser process each time, timed from its first navigation (Chromium's start-up work
    then competes with the page for the two cores). ``settle``: seconds to wait before each.
    """
    out = []
    browser = launch(p) if open_window else None
    for _ in range(runs):
        time.sleep(settle)
        size = {"width": 1400, "height": 1000}
        if browser is not None:
            b = browser.new_context(viewport=size)
            pg = b.new_page()
            pg.goto("about:blank")
            pg.wait_for_timeout(2500)
        else:
            b = launch(p)
            pg = b.new_page(viewport=size)
        t0 = time.monotonic()
        pg.goto(url, wait_until="commit", timeout=90_000)
        try:
            pg.wait_for_selector(ready, timeout=NAV_TIMEOUT_MS)
            out.append(time.monotonic() - t0)
        except PlaywrightTimeoutError:  # reported, not hidden: the page is kept as a picture
            shot = Path(tempfile.gettempdir()) / f"saucer_nav_timeout_{len(out)}.png"
            pg.screenshot(path=str(shot))
            print(
                f"navigation to {url}: {ready!r} not shown within "
                f"{NAV_TIMEOUT_MS / 1000:g} s (screenshot {shot})"
            )
            out.append(float("nan"))
        b.close()
    if browser is not None:
        browser.close()
    return out


def bench_baseline_latency(p) -> list[float]:
    """Slider -> pixels of the plain interact notebook (the baseline), nothing else."""
    with voila_server(
        "benchmarks/baseline_interact.ipynb", "--template=lab", "--preheat_kernel=False"
    ) as url:
        browser = launch(p)
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(url)
        page.wait_for_selector(".jp-OutputArea-output img", timeout=90_000)
        page.wait_for_timeout(1500)
        lat = slider_latency(page, ".saucer-phi_hat", ".widget-output", None)
        browser.close()
    return lat


def bench_baseline(p) -> dict:
    with voila_server(
        "benchmarks/baseline_interact.ipynb", "--template=lab", "--preheat_kernel=False"
    ) as url:
        browser = launch(p)
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(url)
        page.wait_for_selector(".jp-OutputArea-output img", timeout=90_000)
        page.wait_for_timeout(1500)
        lat = slider_latency(page, ".saucer-phi_hat", ".widget-output", None)
        browser.close()
        # default Voila navigation (no preheat) for reference
        nav = time_navigations(p, url, ".jp-OutputArea-output img", 3, 0.0, open_window=False)
        nav_window = time_navigations(p, url, ".jp-OutputArea-output img", 3, 0.0, open_window=True)
    return {"baseline_latency": lat, "baseline_nav_s": nav, "baseline_nav_window_s": nav_window}


def bench_panels(p) -> dict:
    """Slider -> pixels with every panel open: until the charts have painted, and the view."""
    with voila_server(ROOT / "benchmarks" / "app_with_plots.ipynb", "--pool_size=1") as url:
        time.sleep(8)
        browser = launch(p)
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(url)
        page.wait_for_selector(".saucer-view[data-draws]", timeout=90_000)
        page.wait_for_selector(".saucer-charts[data-charts]", timeout=90_000)
        page.wait_for_timeout(1500)
        # the charts draw when their message arrives: timed at the next animation frame
        # after their canvases changed (the composite that shows them), not at the change
        charts = slider_latency(page, ".saucer-phi_hat", ".saucer-charts", None)
        view = slider_latency(page, ".saucer-phi_hat", ".saucer-view", "data-draws")
        shape_draws = int(page.get_attribute(".saucer-shape-space", "data-draws") or 0)
        browser.close()
    return {"charts": charts, "view": view, "shape_draws": shape_draws}


FLOW_ROUNDS = 2  # off, on, off, on: both see the same machine load


# times every animation-frame callback of the page (the view's frame: JavaScript and the
# canvas calls, not the rasterising that follows) into window.__jsMs
FRAME_TIMER = """() => { if (window.__rafTimed) return; window.__rafTimed = true; window.__jsMs = [];
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((now) => { const t0 = performance.now(); cb(now);
    window.__jsMs.push(performance.now() - t0); }); }"""


def _frame_stats(page, seconds: float = 3.0) -> tuple[float, list[float], list[float]]:
    """Frames/s while playing, the intervals between successive draws [ms] and the time
    the page's animation-frame callbacks took [ms]."""
    page.evaluate(FRAME_TIMER)
    page.evaluate("""() => { window.__drawT = []; const v = document.querySelector('.saucer-view');
        if (window.__drawObs) window.__drawObs.disconnect();
        window.__drawObs = new MutationObserver(() => window.__drawT.push(performance.now()));
        window.__drawObs.observe(v, {attributes: true, attributeFilter: ['data-draws']}); }""")
    page.click(".saucer-play")
    page.wait_for_timeout(500)  # benchmark: real time is what is measured
    d0 = int(page.get_attribute(".saucer-view", "data-draws"))
    page.evaluate("window.__drawT = []; window.__jsMs = []")
    t0 = time.monotonic()
    page.wait_for_timeout(seconds * 1000)
    d1 = int(page.get_attribute(".saucer-view", "data-draws"))
    fps = (d1 - d0) / (time.monotonic() - t0)
    ts, js = page.evaluate("[window.__drawT, window.__jsMs]")
    page.click(".saucer-play")
    page.wait_for_function("() => document.querySelector('.saucer-view').dataset.animating === 'false'")
    return fps, [b - a for a, b in zip(ts, ts[1:], strict=False)], js


def _set_flow(page, on: bool) -> None:
    want = "on" if on else "off"
    if page.get_attribute(".saucer-view", "data-flow") != want:
        page.click(".saucer-flow-toggle")
    page.wait_for_function(
        "(w) => { const v = document.querySelector('.saucer-view');"
        " return v.dataset.flow === w && v.dataset.animating === 'false'; }",
        arg=want,
    )


def bench_flow(p) -> dict:
    """The fluid layer on vs off in one page: frame rate, frame intervals, slider -> pixels."""
    out: dict = {k: {"fps": [], "dt": [], "js": [], "lat": []} for k in ("off", "on")}
    with voila_server(ROOT / "apps" / "saucer.ipynb", "--pool_size=1") as url:
        time.sleep(8)
        browser = launch(p)
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(url)
        page.wait_for_selector(".saucer-view[data-draws]", timeout=90_000)
        page.wait_for_selector(".saucer-flow-toggle:not([hidden])", timeout=90_000)
        page.wait_for_timeout(1500)
        ws_frames: list = []
        page.on("websocket", lambda ws: ws.on("framesent", lambda f: ws_frames.append(f)))
        for _ in range(FLOW_ROUNDS):
            for key in ("off", "on"):
                _set_flow(page, key == "on")
                n0 = len(ws_frames)
                fps, dts, js = _frame_stats(page)
                out[key]["js"] += js
                if key == "on":
                    out.setdefault("msgs_on", 0)
                    out["msgs_on"] += len(ws_frames) - n0
                out[key]["fps"].append(fps)
                out[key]["dt"] += dts
                out[key]["lat"] += slider_latency(page, ".saucer-phi_hat", ".saucer-view", "data-draws", n=14)
        out["segments"] = int(page.get_attribute(".saucer-view", "data-flow-segments") or 0)
        browser.close()
    return out


def report_flow(f: dict) -> None:
    for key in ("off", "on"):
        r = f[key]
        dt = r["dt"] or [float("nan")]
        print(
            f"fluid layer {key:>3}: animation {statistics.mean(r['fps']):.1f} frames/s "
            f"(rounds {', '.join(f'{x:.1f}' for x in r['fps'])}), frame interval median "
            f"{statistics.median(dt):.1f} ms, p95 {pct(dt, 95):.1f} ms, script per frame median "
            f"{statistics.median(r['js'] or [float('nan')]):.2f} ms; slider -> pixels median "
            f"{statistics.median(r['lat']):.1f} ms, p90 {pct(r['lat'], 90):.1f} ms (n={len(r['lat'])})"
        )
    ratio = statistics.median(f["on"]["lat"]) / statistics.median(f["off"]["lat"])
    print(
        f"fluid layer: slider -> pixels on/off (median) {ratio:.2f} (target <= 1.3); "
        f"frames/s on {statistics.mean(f['on']['fps']):.1f} (target >= 50); "
        f"{f.get('msgs_on', 0)} messages to the kernel while playing with it on; "
        f"{f['segments']} streamline pieces in the last frame"
    )


def report_panels(panels: dict, b: list[float]) -> None:
    c, v = panels["charts"], panels["view"]
    print(
        f"every panel open, slider -> pixels of the last panel (charts): median "
        f"{statistics.median(c):.1f} ms, p90 {pct(c, 90):.1f} ms (n={len(c)}; target <= 40 ms)"
    )
    print(
        f"every panel open, slider -> pixels of the view and shape space: median "
        f"{statistics.median(v):.1f} ms, p90 {pct(v, 90):.1f} ms (n={len(v)})"
    )
    print(
        f"every panel open, ratio to the interact baseline (median, charts): "
        f"{statistics.median(c) / statistics.median(b):.2f} (target <= 0.3)"
    )
    print(f"shape-space panel drawn {panels['shape_draws']} times (with the view's frames)")


STATIC_FIRST_PIXELS = """() => new Promise((done) => {
  const v = () => document.querySelector('.saucer-view');
  const ready = () => v() && Number(v().dataset.drawnVersion || 0) >= 1;
  if (ready()) return done(performance.now());
  const obs = new MutationObserver(() => { if (ready()) { obs.disconnect(); done(performance.now()); } });
  obs.observe(document.documentElement, {attributes: true, subtree: true, childList: true});
})"""


def bench_static(p, runs: int = 25) -> dict:
    """The static edition from a local file server: latency, first pixels, bytes, CPU."""
    import functools
    import http.server
    import subprocess
    import threading

    out_dir = Path(tempfile.mkdtemp(prefix="saucer_static_"))
    subprocess.run(
        ["node", "js/build_static.mjs", "--outdir", str(out_dir)], cwd=ROOT, check=True, capture_output=True
    )

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args) -> None:  # no line per request
            pass

    handler = functools.partial(Quiet, directory=str(out_dir))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{server.server_address[1]}/index.html"
    out: dict = {"bytes": sum(f.stat().st_size for f in out_dir.iterdir())}
    try:
        browser = launch(p)
        first = []
        for _ in range(7):
            ctx = browser.new_context(viewport={"width": 1400, "height": 1000})
            page = ctx.new_page()
            page.goto(url, wait_until="commit")
            first.append(page.evaluate(STATIC_FIRST_PIXELS) / 1000.0)
            ctx.close()
        out["first_pixels_s"] = first
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(url)
        page.wait_for_selector(".saucer-view[data-drawn-version='1']", timeout=30_000)
        out["latency"] = slider_latency(page, ".saucer-phi_hat", ".saucer-view", "data-draws", n=runs)
        cdp = page.context.new_cdp_session(page)
        cdp.send("Performance.enable")

        def task_s() -> float:
            m = {x["name"]: x["value"] for x in cdp.send("Performance.getMetrics")["metrics"]}
            return float(m["TaskDuration"])

        handle = page.locator(".saucer-phi_hat .slider-handle").first
        handle.focus()
        changes = 20
        v0 = int(page.get_attribute(".saucer-view", "data-drawn-version") or 0)
        t0 = task_s()
        for i in range(changes):
            page.keyboard.press("ArrowRight" if i % 2 == 0 else "ArrowLeft")
            page.wait_for_function(
                "(n) => Number(document.querySelector('.saucer-view').dataset.drawnVersion) >= n"
                " && document.querySelector('.saucer-view').dataset.animating === 'false'",
                arg=v0 + i + 1,
            )
        out["cpu_ms_per_change"] = 1000.0 * (task_s() - t0) / changes
        page.click(".saucer-plots-toggle")
        page.wait_for_selector(".saucer-charts[data-charts]", timeout=30_000)
        out["charts_latency"] = slider_latency(page, ".saucer-phi_hat", ".saucer-charts", None, n=runs)
        browser.close()
    finally:
        server.shutdown()
    return out


def report_static(s: dict, baseline: list[float] | None) -> None:
    a, c = s["latency"], s["charts_latency"]
    print(
        f"static edition, slider -> pixels of the view: median {statistics.median(a):.1f} ms, "
        f"p90 {pct(a, 90):.1f} ms (n={len(a)}; target <= 16.7 ms, one frame)"
    )
    print(
        f"static edition, plots open, slider -> pixels of the charts: median "
        f"{statistics.median(c):.1f} ms, p90 {pct(c, 90):.1f} ms (n={len(c)})"
    )
    if baseline:
        print(
            f"static edition, ratio to the interact baseline (median, view): "
            f"{statistics.median(a) / statistics.median(baseline):.3f} (target <= 0.2)"
        )
    f = s["first_pixels_s"]
    print(
        f"static edition, first pixels from 127.0.0.1: median {statistics.median(f):.3f} s, "
        f"max {max(f):.3f} s (n={len(f)}; target <= 0.5 s)"
    )
    print(f"static edition, page bytes: {s['bytes']} ({s['bytes'] / 1024:.0f} KiB, not compressed)")
    print(f"static edition, browser CPU per change (TaskDuration): {s['cpu_ms_per_change']:.1f} ms")


def main() -> None:
    import os

    load0 = os.getloadavg()
    print(f"load average before: {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f} ({os.cpu_count()} cores)")
    if "--flow" in sys.argv[1:]:
        with sync_playwright() as p:
            report_flow(bench_flow(p))
        print(f"load average after: {os.getloadavg()[0]:.2f}")
        return
    if "--static" in sys.argv[1:]:
        with sync_playwright() as p:
            stat = bench_static(p)
            base = bench_baseline_latency(p)
        print(
            f"slider -> pixels, baseline: median {statistics.median(base):.1f} ms, "
            f"p90 {pct(base, 90):.1f} ms (interact + %matplotlib inline)"
        )
        report_static(stat, base)
        print(f"load average after: {os.getloadavg()[0]:.2f}")
        return
    if "--panels" in sys.argv[1:]:
        with sync_playwright() as p:
            panels = bench_panels(p)
            base = bench_baseline_latency(p)
        print(
            f"slider -> pixels, baseline: median {statistics.median(base):.1f} ms, "
            f"p90 {pct(base, 90):.1f} ms (interact + %matplotlib inline)"
        )
        report_panels(panels, base)
        print(f"load average after: {os.getloadavg()[0]:.2f}")
        return
    with sync_playwright() as p:
        app = bench_app(p)
        base = bench_baseline(p)
        panels = bench_panels(p)
        stat = bench_static(p)
        flow = bench_flow(p)
    report_panels(panels, base["baseline_latency"])
    report_static(stat, base["baseline_latency"])
    report_flow(flow)
    a, b = app["app_latency"], base["baseline_latency"]
    print(
        f"slider -> pixels, app:      median {statistics.median(a):.1f} ms, "
        f"p90 {pct(a, 90):.1f} ms (n={len(a)}; targets 25 / 40 ms)"
    )
    print(
        f"slider -> pixels, baseline: median {statistics.median(b):.1f} ms, "
        f"p90 {pct(b, 90):.1f} ms (interact + %matplotlib inline)"
    )
    print(f"ratio app/baseline (median): {statistics.median(a) / statistics.median(b):.2f} (target <= 0.3)")
    from saucer_edu import state as st

    want = st.evaluate(st.AppState().replace(phi_hat=float(app["burst_values"][1]))).speed
    ok = abs(float(app["burst_speed"]) - want) <= 1e-5 * want
    print(
        f"burst: final readout {'matches' if ok else 'DOES NOT match'} the closed form "
        f"for the final phi_hat ({want:.6g})"
    )
    print(
        f"burst of 30 steps: final trajectory on screen {app['burst_settle_ms']:.0f} ms after "
        f"the last key (target <= 100 ms), last redraw of any kind at "
        f"{app['burst_last_draw_ms']:.0f} ms; {app['burst_versions']} trajectories drawn; "
        f"phi_hat {app['burst_values'][0]} -> {app['burst_values'][1]}, speed shown "
        f"{app['burst_speed']}"
    )
    print(
        f"animation: {app['fps']:.1f} frames/s, {app['kernel_msgs_during_play']} messages "
        f"from the page to the kernel during 3 s of playback (targets >= 55, 0)"
    )
    for key, what in (("nav_window_s", "open browser window, new profile"), ("nav_s", "new browser process")):
        n = app[key]
        print(
            f"navigation to first pixels ({what}): median {_median(n):.2f} s "
            f"(all {', '.join(f'{x:.2f}' for x in n)}; target <= 1.5 s){_timeouts(n)}"
        )
    print(
        f"default Voila, baseline notebook (no preheat): median "
        f"{_median(base['baseline_nav_window_s']):.2f} s in an open window"
        f"{_timeouts(base['baseline_nav_window_s'])}, "
        f"{_median(base['baseline_nav_s']):.2f} s with a new browser process"
        f"{_timeouts(base['baseline_nav_s'])}"
    )
    print(f"load average after: {os.getloadavg()[0]:.2f}")


def _median(xs: list[float]) -> float:
    done = [x for x in xs if x == x]
    return statistics.median(done) if done else float("nan")


def _timeouts(xs: list[float]) -> str:
    n = sum(x != x for x in xs)
    return f" -- {n} of {len(xs)} timed out (nan), median of the others" if n else ""


if __name__ == "__main__":
    main()
