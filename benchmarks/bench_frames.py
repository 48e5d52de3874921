"""The largest websocket frame the app's page sends to the server (for websocket_max_message_size).

Run:  .venv/bin/python benchmarks/bench_frames.py

One served app (the shipped settings), one Chromium page: φ̂ typed four times (the last a
60-character text), a drag across the φ̂ slider, the plots toggle; every frame the page sends
on its websockets is measured. Prints the number of frames and the largest.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "tests" / "serving"))

from conftest import serve  # noqa: E402

FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]


def main() -> int:
    from playwright.sync_api import sync_playwright

    sizes: list[int] = []
    with serve("apps/saucer.ipynb", name="bench-frames") as server, sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=FLAGS)
        page = browser.new_page(viewport={"width": 1200, "height": 900})
        page.on("websocket", lambda ws: ws.on("framesent", lambda f: sizes.append(len(f))))
        page.set_default_timeout(180_000)
        page.goto(server.url + "?phi_hat=1.1")
        page.wait_for_function("document.querySelector('.saucer-mean-speed')?.textContent.length > 0")
        box = page.locator(".saucer-phi_hat-text input")
        for v in ("2.2", "1.5", "-0.75", "1" * 60):
            box.fill(v)
            box.press("Enter")
        bb = page.locator(".saucer-phi_hat").first.bounding_box()
        page.mouse.move(bb["x"] + 10, bb["y"] + bb["height"] / 2)
        page.mouse.down()
        for i in range(30):
            page.mouse.move(bb["x"] + 10 + i * 8, bb["y"] + bb["height"] / 2)
        page.mouse.up()
        page.locator(".saucer-plots-toggle").first.click()
        n = len(sizes)
        page.wait_for_timeout(3000)  # a benchmark, not a test: let the last frames go out
        browser.close()
    print(
        f"frames sent by the page: {len(sizes)} ({n} before the last wait); "
        f"largest {max(sizes) if sizes else 0} B; five largest {sorted(sizes)[-5:]}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
