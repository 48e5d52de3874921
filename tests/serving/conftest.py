"""Fixtures of the serving tests: Voila servers with the shipped settings, their kernels, a
widget-protocol client and browser contexts (the Chromium itself: tests/conftest.py).

Every server runs on 127.0.0.1 (a free port), started by :mod:`saucer_edu.serving.launch` as
``saucer-edu app`` starts it (the app's settings and template from the package); the servers
and their kernels are stopped at the end. Waits are bounded everywhere: a hung kernel fails a
test, it never hangs the suite.

Browser tests skip with a reason when Chromium or Playwright is missing, unless ``CI`` is set.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import importlib.util
import os
import re
import signal
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import psutil
import pytest

ROOT = Path(__file__).resolve().parents[2]
if importlib.util.find_spec("saucer_edu") is None:  # not installed: use the source tree
    sys.path.insert(0, str(ROOT / "src"))

from widget_client import expected_readouts  # noqa: E402

from saucer_edu.serving.launch import free_port, voila_server  # noqa: E402

OUTPUT = Path(__file__).resolve().parent / "output"
POOL_RE = re.compile(r"Kernel pool of .* ready: (\d+) of \d+")


def unavailable(reason: str) -> None:
    """Skip (or fail in CI) a test whose tools are missing."""
    if os.environ.get("CI"):
        pytest.fail(f"must run in CI but {reason}", pytrace=False)
    pytest.skip(reason)


def run(coro, timeout: float = 120.0):
    """Run a coroutine to completion with a hard time limit, in a thread of its own (the
    thread of the tests may run Playwright's event loop)."""
    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        return pool.submit(asyncio.run, asyncio.wait_for(coro, timeout)).result(timeout + 30)


@dataclass
class Server:
    """A running Voila server: its URL, process and log file."""

    url: str
    proc: psutil.Process
    log: Path

    @property
    def port(self) -> int:
        return int(self.url.rstrip("/").rsplit(":", 1)[1])

    def kernels(self) -> dict[str, psutil.Process]:
        """``{kernel_id: process}`` of the kernels this server runs now."""
        out = {}
        for p in self.proc.children(recursive=True):
            with contextlib.suppress(psutil.Error):
                if p.status() == psutil.STATUS_ZOMBIE:
                    continue
                for arg in p.cmdline():
                    name = os.path.basename(arg)
                    if name.startswith("kernel-") and name.endswith(".json"):
                        out[name[len("kernel-") : -len(".json")]] = p
        return out

    def wait_kernels(self, pred, timeout: float = 30.0) -> int:
        """Wait until ``pred(number_of_kernels)``; returns the last count."""
        end = time.monotonic() + timeout
        n = len(self.kernels())
        while not pred(n) and time.monotonic() < end:
            time.sleep(0.2)
            n = len(self.kernels())
        return n

    def pool_ready(self) -> int:
        """Preheated kernels that have run the notebook and wait for a page, as the server's
        last ``Kernel pool of ... ready: N of M`` line says (0 before the first)."""
        found = POOL_RE.findall(self.log_text())
        return int(found[-1]) if found else 0

    def wait_pool(self, pred=lambda n: n >= 1, timeout: float = 120.0) -> int:
        """Wait until ``pred(pool_ready())``; returns the last count. The server logs the
        line whenever the count changes (a pool kernel ready, handed to a page, gone)."""
        end = time.monotonic() + timeout
        n = self.pool_ready()
        while not pred(n) and time.monotonic() < end:
            time.sleep(0.2)
            n = self.pool_ready()
        return n

    def log_text(self) -> str:
        try:
            return self.log.read_text(errors="replace")
        except OSError:
            return ""


def _process_on_port(port: int) -> psutil.Process:
    for p in psutil.process_iter(["cmdline"]):
        if f"--port={port}" in (p.info["cmdline"] or []):
            return p
    raise RuntimeError(f"no server process on port {port}")


@contextlib.contextmanager
def serve(
    notebook: str = "apps/saucer.ipynb", *args: str, name: str = "voila", pool: bool = True, preexec_fn=None
):
    """Serve ``notebook`` with the project settings (plus ``args``) and yield a :class:`Server`.

    With ``pool`` it waits until the preheated kernel is ready; ``preexec_fn`` runs in the
    server's process before it starts (e.g. a lower limit of open files).
    """
    OUTPUT.mkdir(exist_ok=True)
    log = OUTPUT / f"{name}.log"
    with voila_server(notebook, *args, cwd=ROOT, log=log, preexec_fn=preexec_fn) as url:
        server = Server(url, _process_on_port(int(url.rstrip("/").rsplit(":", 1)[1])), log)
        if pool:
            server.wait_pool(lambda n: n >= 1, 120)
        yield server


def alive(pids) -> list[int]:
    out = []
    for pid in pids:
        with contextlib.suppress(psutil.Error):
            if psutil.Process(pid).status() != psutil.STATUS_ZOMBIE:
                out.append(pid)
    return out


def descendants(proc: psutil.Process | int, needle: str) -> list[psutil.Process]:
    """Live (not zombie) descendants of ``proc`` whose command line contains ``needle``.

    A process may exit between listing and reading its command line: such a process is
    simply not counted (psutil raises for it, and zombies have no command line)."""
    root = proc if isinstance(proc, psutil.Process) else psutil.Process(proc)
    out = []
    for p in root.children(recursive=True):
        with contextlib.suppress(psutil.Error):
            if p.status() != psutil.STATUS_ZOMBIE and needle in " ".join(p.cmdline()):
                out.append(p)
    return out


def type_phi_hat(page, value: float) -> str:
    """Type φ̂ into the app's text box and wait until the page shows its mean speed (that
    of ``saucer_edu.state.evaluate``); returns that readout."""
    box = page.locator(".saucer-phi_hat-text input")
    box.fill(str(value))
    box.press("Enter")
    want = expected_readouts(phi_hat=value)["mean-speed"]
    page.wait_for_function(
        f"document.querySelector('.saucer-mean-speed').textContent === '{want}'", timeout=30_000
    )
    return want


def kill_tree(proc: psutil.Process, sig=signal.SIGKILL) -> None:
    for p in [proc, *proc.children(recursive=True)]:
        with contextlib.suppress(psutil.Error):
            p.send_signal(sig)


@pytest.fixture(scope="session")
def app_server():
    """The app served with the shipped settings (one preheated kernel)."""
    with serve("apps/saucer.ipynb", name="app") as server:
        yield server


@pytest.fixture(scope="session")
def faulty_server():
    """A notebook whose callbacks raise (tests/serving/faulty_app.ipynb)."""
    with serve("tests/serving/faulty_app.ipynb", name="faulty") as server:
        yield server


@pytest.fixture
def context(browser):
    """A fresh browser context whose requests to anything but 127.0.0.1 fail.

    They go to a proxy on a closed port; 127.0.0.1, where the servers of the tests listen,
    is reached directly (``bypass``).
    No request interception (``route``): an intercepted request waits for this process to
    let it through, and the page's unload beacon (which gives a closed tab's kernel back)
    was lost when its page closed before that, on a loaded machine."""
    ctx = browser.new_context(
        viewport={"width": 1200, "height": 900},
        proxy={"server": f"http://127.0.0.1:{free_port()}", "bypass": "127.0.0.1"},
    )
    ctx.set_default_timeout(60_000)
    yield ctx
    ctx.close()
