"""The app behind JupyterHub (deploy/jupyterhub_config.py): two students log in, each opens
``/user/<name>/voila/render/apps/saucer.ipynb`` and gets a working app of their own.

Needs ``jupyterhub`` (PyPI) and ``configurable-http-proxy`` (npm, pinned in package-lock.json;
found on PATH, at ``$SAUCER_CHP`` or in ``node_modules``, where ``npm ci`` puts it). Without them
the test is skipped -- unless ``CI`` is set, where it fails.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import psutil
import pytest

from conftest import OUTPUT, ROOT, alive, descendants, type_phi_hat, unavailable
from saucer_edu.serving.launch import free_port

PASSWORD = "saucer-test"
USERS = ("alice", "bob")
APP = "voila/render/apps/saucer.ipynb"


def _chp() -> str | None:
    for cand in (
        os.environ.get("SAUCER_CHP"),
        shutil.which("configurable-http-proxy"),
        str(ROOT / "node_modules" / ".bin" / "configurable-http-proxy"),
    ):
        if cand and Path(cand).exists():
            return cand
    return None


@pytest.fixture(scope="module")
def hub(tmp_path_factory):
    if importlib_missing("jupyterhub"):
        unavailable("jupyterhub is not installed (pip install jupyterhub)")
    chp = _chp()
    if chp is None:
        unavailable("configurable-http-proxy not found (run `npm ci` in the repository)")
    if shutil.which("node") is None:
        unavailable("Node.js is not installed (configurable-http-proxy needs it)")
    state = tmp_path_factory.mktemp("hub")
    port = free_port()
    env = dict(
        os.environ,
        SAUCER_HUB_PORT=str(port),
        SAUCER_HUB_INTERNAL_PORT=str(free_port()),
        SAUCER_PROXY_API_PORT=str(free_port()),
        SAUCER_HUB_STATE=str(state),
        SAUCER_HUB_PASSWORD=PASSWORD,
        SAUCER_CHP=chp,
    )
    OUTPUT.mkdir(exist_ok=True)
    log = open(OUTPUT / "hub.log", "w")  # noqa: SIM115 - closed below
    proc = subprocess.Popen(
        [
            str(Path(sys.executable).parent / "jupyterhub"),
            "-f",
            str(ROOT / "deploy" / "jupyterhub_config.py"),
        ],
        cwd=state,
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )
    url = f"http://127.0.0.1:{port}/"
    try:
        end = time.monotonic() + 90
        while True:
            if proc.poll() is not None:
                tail = (OUTPUT / "hub.log").read_text()[-3000:]
                pytest.fail(f"jupyterhub exited with {proc.returncode}:\n{tail}")
            # ready when the hub itself answers through the proxy: the proxy alone answers
            # 404 until the hub has registered its route
            try:
                with urllib.request.urlopen(url + "hub/api/", timeout=5) as r:
                    if r.status == 200 and b"version" in r.read():
                        break
            except OSError:  # refused, or an HTTPError (the proxy's 404) -- not ready yet
                pass
            if time.monotonic() > end:
                pytest.fail("jupyterhub did not answer within 90 s")
            time.sleep(0.5)
        yield url, proc
    finally:
        family = (
            [p.pid for p in psutil.Process(proc.pid).children(recursive=True)] if proc.poll() is None else []
        )
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGTERM)  # the hub stops the users' servers
        try:
            proc.wait(60)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(10)
        end = time.monotonic() + 30
        while alive(family) and time.monotonic() < end:
            time.sleep(0.25)
        for pid in alive(family):
            with contextlib.suppress(psutil.Error):
                psutil.Process(pid).kill()
        log.close()


def importlib_missing(name: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(name) is None


def _login_and_open(context, url: str, user: str):
    """Log in; the landing page must be the app. Then open the app's URL in a tab of its own."""
    landing = context.new_page()
    landing.goto(url + "hub/login")
    landing.fill("input#username_input", user)
    landing.fill("input#password_input", PASSWORD)
    landing.click("#login_submit")
    landing.wait_for_selector(".saucer-mean-speed", timeout=180_000)  # spawn, then the app
    assert landing.url.endswith(f"/user/{user}/{APP}"), landing.url
    page = context.new_page()
    page.goto(f"{url}user/{user}/{APP}")
    page.wait_for_selector(".saucer-mean-speed", timeout=120_000)
    return landing, page


def _kernels(hub_proc) -> list[psutil.Process]:
    """The kernels under the hub (any launcher: they all get a ``kernel-<id>.json`` file)."""
    return descendants(hub_proc.pid, "/kernel-")


@pytest.mark.browser
def test_two_students_get_independent_working_apps_through_jupyterhub(hub, browser):
    url, proc = hub
    contexts = [browser.new_context(viewport={"width": 1200, "height": 900}) for _ in USERS]
    try:
        opened = {u: _login_and_open(ctx, url, u) for u, ctx in zip(USERS, contexts, strict=True)}
        pages = {u: page for u, (_, page) in opened.items()}
        kernel = {
            u: p.evaluate("JSON.parse(document.getElementById('jupyter-config-data').textContent).kernelId")
            for u, p in pages.items()
        }
        assert kernel["alice"] != kernel["bob"]
        want_a = type_phi_hat(pages["alice"], 1.5)
        want_b = type_phi_hat(pages["bob"], 2.5)
        assert want_a != want_b
        # alice's app did not move when bob changed his
        assert pages["alice"].inner_text(".saucer-mean-speed") == want_a
        # the app runs with the project's template and settings (the session-ended watcher)
        for p in pages.values():
            assert p.evaluate("window.WebSocket.__saucerWatched === true")
            assert "Traceback" not in p.content()
        # each user has a server of their own (two single-user processes)
        singles = descendants(proc.pid, "jupyterhub-singleuser")
        assert len(singles) == 2, singles
        with contextlib.suppress(psutil.Error):
            server_uss = [c.memory_full_info().uss / 2**20 for c in singles]
            kernel_uss = [
                k.memory_full_info().uss / 2**20 for c in singles for k in descendants(c, "/kernel-")
            ]
            print(
                f"\nper student: single-user server USS {[round(x) for x in server_uss]} MiB, "
                f"kernel USS {[round(x) for x in kernel_uss]} MiB"
            )
        # the single-user servers run with deploy/jupyter_server_config.py
        log = (OUTPUT / "hub.log").read_text(errors="replace")
        assert "Culling kernels with idle durations > 1800 seconds" in log
        # the single-user servers start lean kernels (deploy/jupyter_server_config.py)
        running = _kernels(proc)
        assert len(running) >= 2, running
        for k in running:
            with contextlib.suppress(psutil.Error):
                assert "saucer_edu.serving.lean_kernel" in k.cmdline(), k.cmdline()
        # XSRF checking is on (no disable_check_xsrf in deploy/jupyter_server_config.py): the
        # single-user server gives each student the _xsrf cookie the unload beacon sends back
        for u, ctx in zip(USERS, contexts, strict=True):
            xsrf = [c for c in ctx.cookies() if c["name"] == "_xsrf"]
            assert xsrf and any(c["path"].startswith(f"/user/{u}") for c in xsrf), ctx.cookies()
        # closed tabs give their kernels back here too
        for landing, page in opened.values():
            landing.close(run_before_unload=True)
            page.close(run_before_unload=True)
        end = time.monotonic() + 30
        while time.monotonic() < end and _kernels(proc):
            time.sleep(0.5)
        left = _kernels(proc)
        assert not left, f"kernels left after closing every tab: {len(left)}"
    finally:
        for ctx in contexts:
            ctx.close()
