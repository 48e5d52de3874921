"""The shipped settings (no server needed): what ``bash run.sh app`` and the JupyterHub
single-user servers run with, and the websocket frame guard."""

from __future__ import annotations

import json
import os
import struct
import time

import pytest

from conftest import ROOT, run
from saucer_edu import app
from saucer_edu.serving import launch
from saucer_edu.serving.server import (
    CappedKernelManager,
    GuardedWebsocketConnection,
    LeanKernelManager,
    XsrfCookieIdentityProvider,
    frame_is_sane,
    lean_kernel_cmd,
)


def _v1(parts: list[bytes]) -> bytes:
    offsets = [8 * (len(parts) + 2)]
    for p in parts:
        offsets.append(offsets[-1] + len(p))
    return struct.pack("<Q", len(offsets)) + b"".join(struct.pack("<Q", o) for o in offsets) + b"".join(parts)


def test_voila_json_holds_the_hardened_settings():
    cfg = app.settings()
    vc, km = cfg["VoilaConfiguration"], cfg["MappingKernelManager"]
    assert vc["template"] == "saucer" and vc["preheat_kernel"] is True and vc["default_pool_size"] >= 1
    assert vc["show_tracebacks"] is False and vc["strip_sources"] is True
    assert vc["allow_template_override"] == "NO" and vc["allow_theme_override"] == "NO"
    # only the JupyterLab extensions the app needs load in the page (not whatever else the
    # environment has installed, e.g. nbgrader's)
    assert vc["extension_allowlist"] == [
        "@voila-dashboards/widgets-manager8",
        "@jupyter-widgets/jupyterlab-manager",
        "anywidget",
    ]
    assert vc["multi_kernel_manager_class"] == "saucer_edu.serving.server.CappedKernelManager"
    assert cfg["Voila"]["ip"] == "127.0.0.1"
    assert (
        cfg["Voila"]["kernel_websocket_connection_class"]
        == "saucer_edu.serving.server.GuardedWebsocketConnection"
    )
    # XSRF checking on: no switch turns it off, and the pages get the cookie the beacon needs
    assert "disable_check_xsrf" not in json.dumps(cfg)
    assert cfg["Voila"]["identity_provider_class"] == "saucer_edu.serving.server.XsrfCookieIdentityProvider"
    assert km["allow_tracebacks"] is False
    assert km["cull_idle_timeout"] > 0 and km["cull_interval"] > 0 and km["cull_connected"] is True
    assert cfg["CappedKernelManager"]["max_kernels"] > 0
    assert cfg["KernelRestarter"]["restart_limit"] == 0
    # memory: an address-space limit the app starts under (it needs 513 MiB of address space)
    # and a resident limit below it; frames: what the page sends (420 B) with a margin
    lean = cfg["LeanKernelManager"]
    assert lean["memory_limit"] == 1024 and lean["memory_resident_limit"] == 512
    assert LeanKernelManager.memory_resident_limit.default_value == 512
    assert cfg["Voila"]["tornado_settings"]["websocket_max_message_size"] == 64 * 2**10
    # the classes named there import (the server would not start otherwise)
    from traitlets.utils.importstring import import_item

    assert import_item(vc["multi_kernel_manager_class"]) is CappedKernelManager
    assert import_item(cfg["Voila"]["kernel_websocket_connection_class"]) is GuardedWebsocketConnection
    assert import_item(cfg["CappedKernelManager"]["kernel_manager_class"]) is LeanKernelManager
    assert import_item(cfg["Voila"]["identity_provider_class"]) is XsrfCookieIdentityProvider


def test_the_app_command_serves_the_packaged_settings_and_template():
    run_sh = (ROOT / "run.sh").read_text()
    assert 'cd "$(dirname "$0")"' in run_sh and '"$VENV/bin/saucer-edu" app' in run_sh
    assert (app.template_dir() / "503.html").is_file() and (app.template_dir() / "index.html.j2").is_file()
    assert app.notebook().is_file() and (app.config_dir() / "voila.json").is_file()
    cmd = launch.voila_command(None, 1234)
    assert f"--Voila.config_file_paths={app.config_dir()}" in cmd and str(app.notebook()) in cmd
    assert cmd[1:3] == ["-m", "saucer_edu.serving.voila_app"]  # the app's own Voila
    assert launch.voila_env({})["JUPYTER_PATH"].split(os.pathsep)[0] == str(app.jupyter_dir())
    # the repository's app notebook is the packaged one (a link), so both serve the same app
    assert (ROOT / "apps" / "saucer.ipynb").resolve() == app.notebook().resolve()


def test_single_user_settings_for_jupyterhub():
    text = (ROOT / "deploy" / "jupyter_server_config.py").read_text()
    for needle in (
        "GuardedWebsocketConnection",
        "CappedKernelManager",
        "LeanKernelManager",
        "allow_tracebacks = False",
        "cull_idle_timeout",
        'template = "saucer"',
        "show_tracebacks = False",
        "/voila/render/apps/saucer.ipynb",
    ):
        assert needle in text, needle
    assert "disable_check_xsrf" not in text and "xsrf" not in text.lower()  # XSRF checking on


@pytest.mark.parametrize("v1", [True, False], ids=["v1", "legacy"])
def test_frame_guard_rejects_absurd_offset_tables(v1):
    fmt = "<Q" if v1 else "!I"
    assert not frame_is_sane(struct.pack(fmt, 2**31) + b"\0" * 64, v1)
    assert not frame_is_sane(b"\0" * 3, v1)
    assert not frame_is_sane(struct.pack(fmt, 3) + struct.pack(fmt[0] + fmt[1] * 3, 10**9, 1, 2), v1)


def test_frame_guard_accepts_real_frames():
    parts = [b"shell", b'{"msg_type": "comm_msg"}', b"{}", b"{}", b'{"comm_id": "x"}', b"\0" * 1000]
    assert frame_is_sane(_v1(parts), True)
    # legacy binary: nbufs, offsets, JSON message, buffers
    bufs = [b'{"header": {}}', b"\1" * 10]
    offsets = [4 * (len(bufs) + 1)]
    offsets.append(offsets[0] + len(bufs[0]))
    frame = struct.pack("!III", len(bufs), *offsets) + b"".join(bufs)
    assert frame_is_sane(frame, False)


def _start_kernel(lean: bool, widget_busy: bool = True):
    """A kernel started the way the shipped settings start it (``lean``) or the stock one,
    synchronously; returns the manager and a ready client."""
    from jupyter_client import KernelManager

    class SyncLean(KernelManager):  # the same command line, started synchronously
        def format_kernel_cmd(self, extra_arguments=None):
            cmd = super().format_kernel_cmd(extra_arguments)
            return lean_kernel_cmd(cmd, widget_busy=widget_busy) if lean else cmd

    km = SyncLean(kernel_name="python3")
    km.start_kernel()
    kc = km.client()
    kc.start_channels()
    kc.wait_for_ready(timeout=60)
    return km, kc


def test_lean_kernels_run_code_without_the_debugger_and_use_less_memory():
    """A kernel started the way the shipped settings start it: same answers, no debugpy,
    no history, and less unique memory than the stock ``ipykernel_launcher`` kernel."""
    import psutil

    start = _start_kernel

    def run(kc, code: str) -> str:
        out: list[str] = []
        kc.execute_interactive(
            code,
            timeout=60,
            output_hook=lambda m: (
                out.append(m["content"].get("text", "")) if m["msg_type"] == "stream" else None
            ),
        )
        return "".join(out).strip()

    probe = (
        "import sys, saucer_edu.state as s; "
        "print('debugpy' in sys.modules and sys.modules['debugpy'] is not None, "
        "get_ipython().history_manager.enabled, round(s.evaluate(s.AppState()).speed, 12)); "
        "sys.stdout.write('tail')"
    )  # the lean kernel skips only empty flushes: all arrives
    got, uss = {}, {}
    for lean in (True, False):
        km, kc = start(lean)
        try:
            cmd = psutil.Process(km.provisioner.process.pid).cmdline()
            assert ("saucer_edu.serving.lean_kernel" in cmd) is lean, cmd
            got[lean] = run(kc, probe)
            uss[lean] = psutil.Process(km.provisioner.process.pid).memory_full_info().uss / 2**20
        finally:
            kc.stop_channels()
            km.shutdown_kernel(now=True)
    assert got[True].split()[:2] == ["False", "False"], got
    assert got[False].split()[:2] == ["True", "True"], got
    assert got[True].split()[2] == got[False].split()[2]  # the same physics
    assert got[True].endswith("tail") and got[False].endswith("tail"), got
    print(f"\nkernel USS after the same code: lean {uss[True]:.1f} MiB, stock {uss[False]:.1f} MiB")
    assert uss[True] < uss[False] - 4, uss


# what the ipykernel patches do (message order, no busy for widget messages):
# tests/adapters/test_ipykernel_internals.py


def test_the_log_filter_lets_a_burst_through_then_counts_what_it_leaves_out():
    import logging

    from saucer_edu.serving.server import RepeatFilter

    f = RepeatFilter(burst=3, window=3600)
    rec = lambda msg, *args: logging.LogRecord("x", logging.WARNING, "f", 1, msg, args, None)  # noqa: E731
    passed = [f.filter(rec("Dropped %s", i)) for i in range(100)]
    assert passed == [True] * 3 + [False] * 97 and f.suppressed == 97
    assert f.filter(rec("another line"))  # another kind of line is not held back
    f.window = 0.0  # the window is over: the next line says how many were left out
    r = rec("Dropped %s", 1)
    assert f.filter(r) and "97 more like this" in r.getMessage()


@pytest.mark.parametrize("v1", [True, False], ids=["v1", "legacy"])
def test_comm_messages_are_recognised_in_both_protocols(v1):
    from widget_client import _encode_v1

    from saucer_edu.serving.server import client_comm_message

    def frame(msg_type, content):
        msg = {
            "header": {"msg_type": msg_type},
            "parent_header": {},
            "metadata": {},
            "content": content,
            "channel": "shell",
        }
        if v1:
            return _encode_v1(msg)
        return json.dumps(msg)

    assert client_comm_message(frame("comm_open", {"comm_id": "a", "target_name": "jupyter.widget"}), v1) == (
        "comm_open",
        {"comm_id": "a", "target_name": "jupyter.widget"},
    )
    assert client_comm_message(frame("comm_close", {"comm_id": "a"}), v1) == ("comm_close", {"comm_id": "a"})
    # a widget update whose text mentions comm_open is not one
    assert client_comm_message(frame("comm_msg", {"comm_id": "a", "data": {"text": "comm_open"}}), v1) is None
    assert client_comm_message(frame("comm_msg", {"comm_id": "a"}), v1) is None
    assert client_comm_message(b"comm_open" + b"\0" * 9, True) == ("comm_open", {})  # unparsable: refused


def test_the_activity_watchers_replay_history_is_bounded_by_the_settings(monkeypatch):
    """jupyter_server reads every IOPub message of a kernel with a ``Session`` of its own (its
    activity watcher), which keeps each message's signature against replays: 65 536 by
    default, the one growing site of the server's heap in the two-hour soak
    (docs/performance.md). ``voila.json`` bounds it; checked on the watcher's own session of a
    kernel started by the app's kernel manager with the shipped settings, after more messages
    than the bound."""
    import asyncio

    from jupyter_client.session import Session
    from jupyter_server.services.kernels import kernelmanager as jkm
    from traitlets.config import Config

    cfg = Config(app.settings())
    size = cfg.Session.digest_history_size
    assert 0 < size <= 4096, size
    assert Session.digest_history_size.default_value > size  # the setting changes something
    watchers: list[Session] = []

    class Recorded(Session):  # the class jupyter_server's watcher makes its session of
        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self.read = 0  # messages the watcher has read
            watchers.append(self)

        def feed_identities(self, msg_list, copy=True):
            self.read += 1  # once per IOPub message (record_activity)
            return super().feed_identities(msg_list, copy)

    monkeypatch.setattr(jkm, "Session", Recorded)
    n = 2 * size + 100  # stream messages, one per flushed print

    async def scenario() -> None:
        km = CappedKernelManager(config=cfg)
        kid = await km.start_kernel(kernel_name="python3")
        try:
            assert len(watchers) == 1, watchers
            kc = km.get_kernel(kid).client()
            kc.start_channels()
            try:
                await kc.wait_for_ready(timeout=60)
                reply = await kc.execute_interactive(
                    f"for i in range({n}): print(i, flush=True)", timeout=120, output_hook=lambda m: None
                )
                assert reply["content"]["status"] == "ok", reply
            finally:
                kc.stop_channels()
            # the watcher reads the same IOPub messages on the server's loop: wait until it
            # has read the n prints at least
            deadline = time.monotonic() + 60
            while watchers[0].read < n and time.monotonic() < deadline:
                await asyncio.sleep(0.05)
            assert watchers[0].read >= n, (watchers[0].read, n)
        finally:
            await km.shutdown_kernel(kid, now=True)

    run(scenario(), 300)  # in a thread of its own: the tests' thread may run an event loop
    watcher = watchers[0]
    assert watcher.digest_history_size == size
    assert 0 < len(watcher.digest_history) <= size, (len(watcher.digest_history), size)


def test_the_app_page_prints_into_no_output_widget():
    """Voila's notebook client can miss a cell's reply while it forwards outputs captured by an
    ``Output`` widget (``interact``, ``with out:``), leaving the page on "Executing ..." for good
    (docs/deploy.md). The app's notebook and the code it runs create no ``Output`` widget and
    run no ``interact``."""
    import re

    pattern = re.compile(r"\bOutput\(|\binteract(ive)?\b|\binteract_manual\b")
    files = [ROOT / "apps" / "saucer.ipynb"]
    for part in ("dashboards", "widgets", "mission", "serving", "state"):
        base = ROOT / "src" / "saucer_edu" / part
        files += sorted(base.rglob("*.py")) if base.is_dir() else sorted(base.parent.glob(f"{part}.py"))
    found = [
        f"{f.relative_to(ROOT)}: {line.strip()}"
        for f in files
        for line in f.read_text(encoding="utf8").splitlines()
        if pattern.search(line)
    ]
    assert len(files) > 20 and not found, found
