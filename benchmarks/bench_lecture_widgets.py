"""Speed of the course site's live lecture widgets in headless Chromium.

Run:  bash run.sh site                                   (build the site first)
      .venv/bin/python benchmarks/bench_lecture_widgets.py [SITE_DIR]   (default build/site/html)

Opens every lecture page from ``file://`` and, for each live widget, sets its first slider to
``STEPS`` values across its range, one ``input`` event each (as a dragged slider sends them);
the time of one update is from the event to the end of its handler: the engine's compute
(``js/engine/lectures.js``, with a simulation for the rail, the small amplitudes and erratum
E11), the readout and the picture painted on the canvas (``js/lecture``). Prints the median and
the largest per widget. Nothing is asserted.
"""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]
STEPS = 21
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]

MEASURE = """(steps) => [...document.querySelectorAll('.saucer-lw-live')].map(w => {
  const i = w.querySelector('input[type=range]');
  const lo = Number(i.min), hi = Number(i.max), st = Number(i.step);
  const times = [];
  for (let k = 0; k < steps; k++) {
    i.value = String(lo + st * Math.round(((hi - lo) / st) * (k + 0.5) / steps));
    const t0 = performance.now();
    i.dispatchEvent(new Event('input'));
    times.push(performance.now() - t0);
  }
  return [w.dataset.saucerLive, times];
})"""


def main(argv: list[str]) -> int:
    site = Path(argv[0]) if argv else ROOT / "build" / "site" / "html"
    pages = sorted(site.glob("0*.html"))
    if not pages:
        print(f"no lecture pages in {site}: run `bash run.sh site` first")
        return 1
    print(f"{'widget':<16} {'median [ms]':>12} {'max [ms]':>10}   ({STEPS} slider values each)")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_ARGS, headless=True)
        page = browser.new_page(viewport={"width": 1200, "height": 900})
        for p in pages:
            page.goto(p.resolve().as_uri(), wait_until="load")
            if page.locator(".saucer-lw-live").count() == 0:
                continue
            page.wait_for_selector(".saucer-lw-live canvas[aria-label]")
            for key, times in page.evaluate(MEASURE, STEPS):
                print(f"{key:<16} {statistics.median(times):>12.1f} {max(times):>10.1f}")
        browser.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
