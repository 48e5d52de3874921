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
import importlib.util
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
if importlib.util.find_spec("saucer_edu") is None:  # not installed: use the source tree
    sys.path.insert(0, str(REPO_ROOT / "src"))
OUTPUT_DIR = Path(__file__).resolve().parent / "output"
STARTUP_TIMEOUT_S = 90.0
LOCAL_PREFIXES = ("http://127.0.0.1:", "ws://127.0.0.1:", "data:", "blob:", "about:")


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _descendants(pid: int) -> list[int]:
    """PIDs of all descendants of ``pid`` (kernels run in their own sessions)."""
    try:
        import psutil

        try:
            return [p.pid for p in psutil.Process(pid).children(recursive=True)]
        except psutil.Error:
            return []
    except ImportError:
        pass
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        children.setdefault(ppid, []).append(int(entry.name))
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:  # a zombie is not alive for our purposes
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        return state != "Z"
    except OSError:
        return True


def _wait_gone(pids: list[int], timeout: float) -> list[int]:
    end = time.monotonic() + timeout
    left = [p for p in pids if _alive(p)]
    while left and time.monotonic() < end:
        time.sleep(0.1)
        left = [p for p in left if _alive(p)]
    return left


def _die_with_parent() -> None:  # runs in the child between fork and exec (Linux only)
    """Ask the kernel to send SIGINT to Voila if the test process dies without teardown
    (e.g. ``timeout`` or a killed CI job); Voila then shuts its kernels down."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGINT))  # PR_SET_PDEATHSIG
    except Exception:  # noqa: BLE001 - best effort only
        pass


class _Voila:
    def __init__(self, notebook: Path, log_path: Path, args=(), extra_env=None):
        self.notebook = notebook
        self.port = _free_port()
        self.url = f"http://127.0.0.1:{self.port}/"
        env = dict(os.environ)
        env.update(extra_env or {})
        src = str(REPO_ROOT / "src")
        env["PYTHONPATH"] = src + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        templates = REPO_ROOT / "share" / "jupyter"  # the app's Voila template (as run.sh)
        if templates.is_dir():
            paths = [str(templates)] + ([env["JUPYTER_PATH"]] if env.get("JUPYTER_PATH") else [])
            env["JUPYTER_PATH"] = os.pathsep.join(paths)
        env.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
        cmd = [
            sys.executable,
            "-m",
            "voila",
            str(notebook),
            f"--port={self.port}",
            "--no-browser",
            "--Voila.ip=127.0.0.1",
            "--Voila.port_retries=0",
            "--show_tracebacks=True",
            *args,
        ]
        self.log_path = log_path
        self._log = open(log_path, "wb")  # noqa: SIM115 - closed in stop()
        self.proc = subprocess.Popen(
            cmd,
            cwd=str(REPO_ROOT),
            env=env,
            stdout=self._log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            preexec_fn=_die_with_parent if sys.platform.startswith("linux") else None,
        )
        self._wait_ready()

    def _wait_ready(self) -> None:
        # Poll a static asset: answering HTTP there does not start a kernel.
        probe = self.url + "voila/static/voila.js"
        end = time.monotonic() + STARTUP_TIMEOUT_S
        while time.monotonic() < end:
            if self.proc.poll() is not None:
                raise RuntimeError(f"voila exited with {self.proc.returncode}:\n{self.log()}")
            try:
                with urllib.request.urlopen(probe, timeout=2) as r:
                    if r.status < 500:
                        return
            except urllib.error.HTTPError as e:  # any HTTP answer means it is up
                if e.code < 500:
                    return
            except OSError:
                pass
            time.sleep(0.25)
        self.stop()
        raise RuntimeError(f"voila did not answer within {STARTUP_TIMEOUT_S} s:\n{self.log()}")

    def log(self) -> str:
        try:
            return self.log_path.read_text(errors="replace")[-6000:]
        except OSError:
            return ""

    def stop(self) -> None:
        if self._log.closed:
            return
        if self.proc.poll() is None:
            kids = _descendants(self.proc.pid)
            self.proc.send_signal(signal.SIGINT)  # voila shuts its kernels down on ^C
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.terminate()
                try:
                    self.proc.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    self.proc.kill()
                    self.proc.wait(timeout=5)
            for pid in _wait_gone(kids, 5):
                try:
                    os.kill(pid, signal.SIGTERM)
                except ProcessLookupError:
                    pass
            for pid in _wait_gone(kids, 5):
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
        self._log.close()


@pytest.fixture(scope="session")
def output_dir() -> Path:
    OUTPUT_DIR.mkdir(parents=True, exist_ok=True)
    return OUTPUT_DIR


@pytest.fixture(scope="session")
def voila_server(output_dir):
    """Factory ``voila_server(notebook_relpath, *voila_args, env=None) -> base URL``.

    The notebook path is relative to the repository root. Voila runs as ``run.sh app``
    runs it: repository root as working directory (so a ``voila.json`` there applies) and
    ``share/jupyter`` of the repository (the app's template) prepended to ``JUPYTER_PATH``;
    ``src`` prepended to ``PYTHONPATH`` (the kernel imports ``saucer_edu`` even when it is
    not installed), ``--Voila.ip=127.0.0.1 --no-browser`` and a free port. Extra command
    line arguments and environment variables can be given. One server per distinct
    (notebook, args, env) for the whole session; all are stopped, kernels included, at the
    end.
    """
    servers: dict[tuple, _Voila] = {}

    def start(notebook_relpath: str, *voila_args: str, env: dict[str, str] | None = None) -> str:
        nb = (REPO_ROOT / notebook_relpath).resolve()
        if not nb.is_file():
            raise FileNotFoundError(f"notebook not found: {notebook_relpath}")
        key = (nb, voila_args, tuple(sorted((env or {}).items())))
        if key not in servers:
            log = output_dir / f"voila-{nb.stem}-{len(servers)}.log"
            servers[key] = _Voila(nb, log, voila_args, env)
        return servers[key].url

    def stop_all() -> None:
        for server in servers.values():
            server.stop()

    atexit.register(stop_all)  # also on an interrupted session
    yield start
    stop_all()
    atexit.unregister(stop_all)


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

        context.route(lambda url: not url.startswith(LOCAL_PREFIXES), stub_external)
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
        return pg

    yield make
    for context in contexts:
        context.close()


@pytest.fixture
def page(page_factory):
    """A fresh 1100x900 page; see :func:`page_factory` for what it records."""
    return page_factory()


def assert_no_console_errors(pg) -> None:
    """Fail if the page logged any ``console.error`` or raised an uncaught exception."""
    errors = getattr(pg, "console_errors", [])
    assert not errors, "browser reported errors:\n" + "\n".join(errors)
