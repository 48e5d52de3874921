"""Fixtures for browser tests: a Voila server per notebook and headless Chromium.

* ``voila_server`` (session): a factory ``voila_server("tests/browser/x.ipynb") -> url``.
  Each notebook (path relative to the repository root) gets one Voila process on a free
  127.0.0.1 port; all of them, and the kernels they started, are stopped at the end.
* ``browser`` (session, from tests/conftest.py): Playwright's sync API driving the system
  Chromium.
* ``page`` (function): a fresh page whose console errors and uncaught exceptions are
  recorded in ``page.console_errors``; call ``assert_no_console_errors(page)``.

Browser tests are skipped, with a reason, when Chromium (or Playwright) is missing --
unless the environment variable ``CI`` is set, in which case they fail instead.
"""

from __future__ import annotations

import atexit
import contextlib
import importlib.util
import os
import re
import sys
import time
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
if importlib.util.find_spec("saucer_edu") is None:  # not installed: use the source tree
    sys.path.insert(0, str(REPO_ROOT / "src"))
from saucer_edu.serving import launch  # noqa: E402

OUTPUT_DIR = Path(__file__).resolve().parent / "output"
STARTUP_TIMEOUT_S = 90.0
LOCAL_PREFIXES = ("http://127.0.0.1:", "ws://127.0.0.1:", "data:", "blob:", "about:")
# every URL that does not start with one of LOCAL_PREFIXES (matched in the browser)
EXTERNAL = re.compile("^(?!" + "|".join(re.escape(p) for p in LOCAL_PREFIXES) + ")")


@pytest.fixture(scope="session")
def output_dir() -> Path:
    OUTPUT_DIR.mkdir(parents=True, exist_ok=True)
    return OUTPUT_DIR


@pytest.fixture(scope="session")
def voila_server(output_dir):
    """Factory ``voila_server(notebook_relpath, *voila_args, env=None) -> base URL``.

    The notebook path is relative to the repository root. Voila is started by
    :func:`saucer_edu.serving.launch.voila_server`, as ``saucer-edu app`` starts it: the
    app's settings and template from the installed package, ``--Voila.ip=127.0.0.1``, a free
    port; here also ``--show_tracebacks=True`` (a failing test shows why) and ``src`` first on
    ``PYTHONPATH`` (the kernel imports this checkout's ``saucer_edu``). Extra command line
    arguments and environment variables can be given. One server per distinct
    (notebook, args, env) for the whole session; all are stopped, kernels included, at the end.
    """
    servers: dict[tuple, str] = {}
    stack = contextlib.ExitStack()

    def start(notebook_relpath: str, *voila_args: str, env: dict[str, str] | None = None) -> str:
        nb = (REPO_ROOT / notebook_relpath).resolve()
        if not nb.is_file():
            raise FileNotFoundError(f"notebook not found: {notebook_relpath}")
        key = (nb, voila_args, tuple(sorted((env or {}).items())))
        if key not in servers:
            log = output_dir / f"voila-{nb.stem}-{len(servers)}.log"
            full = dict(os.environ)
            full.update(env or {})
            src = str(REPO_ROOT / "src")
            full["PYTHONPATH"] = src + (os.pathsep + full["PYTHONPATH"] if full.get("PYTHONPATH") else "")
            servers[key] = stack.enter_context(
                launch.voila_server(
                    nb,
                    "--show_tracebacks=True",
                    *voila_args,
                    cwd=REPO_ROOT,
                    log=log,
                    env=full,
                    timeout=STARTUP_TIMEOUT_S,
                )
            )
        return servers[key]

    atexit.register(stack.close)  # also on an interrupted session
    yield start
    stack.close()
    atexit.unregister(stack.close)


@pytest.fixture
def page_factory(browser):
    """Factory ``page_factory(**context_options) -> page`` (closed at test teardown).

    Every page records ``console.error`` messages and uncaught exceptions in
    ``page.console_errors`` (check with ``page.assert_no_console_errors()``), the
    websocket frames it sends in ``page.ws_frames_sent``, and the external URLs it asked
    for in ``page.external_requests``. Nothing leaves localhost: Voila's lab template
    links two Font Awesome style sheets from a CDN; those (and any other external
    request) are answered with an empty body, so an offline run logs no
    "Failed to load resource" error.
    """
    contexts = []

    def make(**options):
        options.setdefault("viewport", {"width": 1100, "height": 900})
        context = browser.new_context(**options)
        contexts.append(context)
        external: list[str] = []

        def stub_external(route):
            external.append(route.request.url)
            ctype = "text/css" if route.request.resource_type == "stylesheet" else "text/plain"
            route.fulfill(status=200, content_type=ctype, body="")

        # a pattern, not a Python predicate: a predicate makes Playwright intercept *every*
        # request and ask this process about it, and a request held that way when its page
        # closes is lost (the page's unload beacon, which gives its kernel back: after some
        # forty pages the server was full and a page never started)
        context.route(EXTERNAL, stub_external)
        pg = context.new_page()
        errors: list[str] = []
        sent: list[tuple[float, str, int]] = []

        def on_console(msg):
            if msg.type == "error":
                errors.append(f"console.error: {msg.text}")

        def on_websocket(ws):
            ws.on("framesent", lambda payload: sent.append((time.monotonic(), ws.url, len(payload))))

        pg.on("console", on_console)
        pg.on("pageerror", lambda exc: errors.append(f"pageerror: {exc}"))
        pg.on("websocket", on_websocket)
        pg.console_errors = errors
        pg.ws_frames_sent = sent
        pg.external_requests = external
        pg.assert_no_console_errors = lambda: assert_no_console_errors(pg)
        pg.set_default_timeout(30_000)
        # a page load waits for a kernel to run the notebook when the pool has none ready:
        # on a loaded machine that can take minutes (a condition: a fast machine waits less)
        pg.set_default_navigation_timeout(240_000)
        return pg

    yield make
    for context in contexts:
        # each tab closes as a student's does: its unload handlers run, and Voila's beacon
        # gives its kernel back (closing the context alone runs none: the kernels of a whole
        # suite's pages filled the shared server, 40 of max_kernels=40, and a page never started)
        for pg in context.pages:
            if pg.is_closed():
                continue
            with contextlib.suppress(Exception), pg.expect_event("close", timeout=30_000):
                pg.close(run_before_unload=True)
        context.close()


@pytest.fixture
def page(page_factory):
    """A fresh 1100x900 page; see :func:`page_factory` for what it records."""
    return page_factory()


def assert_no_console_errors(pg) -> None:
    """Fail if the page logged any ``console.error`` or raised an uncaught exception."""
    errors = getattr(pg, "console_errors", [])
    assert not errors, "browser reported errors:\n" + "\n".join(errors)
