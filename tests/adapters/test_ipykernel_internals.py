"""The ipykernel internals :mod:`saucer_edu.adapters.ipykernel` relies on, and what its patches do.

Run before a new ipykernel replaces the locked one (``bash run.sh upgrade`` runs these first):
every failure names the installed ipykernel version and the internal that changed. The
patches are checked in a kernel of their own (the lean kernel with the app's options), never
in this process.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

from saucer_edu.adapters import ipykernel as ipk
from saucer_edu.serving.server import lean_kernel_cmd

VERSION = f"ipykernel {ipk.installed_version()}"


def test_every_internal_the_patches_need_is_there():
    problems = ipk.missing()
    assert not problems, (
        f"{VERSION}: the internals saucer_edu.adapters.ipykernel patches have "
        "changed; the served kernels run without the patches until the adapter "
        "is updated:\n  " + "\n  ".join(problems)
    )


def test_instances_carry_the_attributes_the_patches_read():
    """``__init__`` of ``IOPubThread`` and ``OutStream`` sets what the patches read; built here
    on a real socket, nothing patched, nothing started."""
    import zmq
    from ipykernel.iostream import IOPubThread, OutStream
    from jupyter_client.session import Session

    ctx = zmq.Context()
    sock = ctx.socket(zmq.PUB)
    thread = IOPubThread(sock)
    try:
        # no watchfd: it would redirect this process's own stdout (the kernel test below
        # checks the copy of the descriptor, original_fd)
        stream = OutStream(Session(), thread, "stdout", watchfd=False)
        try:
            for patch, (cls, names) in ipk.INSTANCE_ATTRIBUTES.items():
                if patch == "original_fd":
                    continue
                obj = {"IOPubThread": thread, "OutStream": stream}[cls]
                gone = [n for n in names if not hasattr(obj, n)]
                assert not gone, f"{VERSION}: {cls} instances have no {gone} ({patch} reads them)"
            assert type(thread._events).__name__ == "deque", f"{VERSION}: IOPubThread._events is not a deque"
        finally:
            stream.close()
    finally:
        ctx.destroy(linger=0)  # the thread never ran: its sockets are closed here


@pytest.mark.slow  # a kernel or a subprocess
def test_the_debugger_is_off_when_debugpy_cannot_be_imported():
    code = (
        "from saucer_edu.adapters import ipykernel as ipk; ipk.disable_debugger(); "
        "import ipykernel.debugger as d; print(d._is_debugpy_available)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.stdout.strip() == "False", (
        f"{VERSION}: the kernel would load the debugger "
        f"(ipykernel.debugger): {out.stdout!r} {out.stderr[-400:]!r}"
    )


def test_apply_refuses_an_unknown_patch():
    with pytest.raises(ValueError, match="names: no ipykernel patch called 'nope'"):
        ipk.apply("nope")


def test_parent_msg_type_reads_the_shell_parent_header():
    class Shell:
        parent_header = {"header": {"msg_type": "comm_msg"}}

    assert ipk.parent_msg_type(Shell()) == "comm_msg"
    assert ipk.parent_msg_type(object()) == ""


# ----------------------------------------------------------------------------- in a kernel
def _start_kernel(widget_busy: bool = False, patches: bool = True):
    """A lean kernel started as the app's settings start it (``widget_busy=False``,
    ``ipykernel_patches=True``), synchronously; returns the manager and a ready client."""
    from jupyter_client import KernelManager

    class SyncLean(KernelManager):
        def format_kernel_cmd(self, extra_arguments=None):
            return lean_kernel_cmd(
                super().format_kernel_cmd(extra_arguments), widget_busy=widget_busy, ipykernel_patches=patches
            )

    km = SyncLean(kernel_name="python3")
    # as a server starts it: ipykernel watches no file descriptors in a process of pytest's
    env = {k: v for k, v in os.environ.items() if k != "PYTEST_CURRENT_TEST"}
    km.start_kernel(env=env)
    kc = km.client()
    kc.start_channels()
    kc.wait_for_ready(timeout=60)
    return km, kc


def _output(kc, code: str) -> str:
    out: list[str] = []
    kc.execute_interactive(
        code,
        timeout=120,
        output_hook=lambda m: out.append(m["content"].get("text", "")) if m["msg_type"] == "stream" else None,
    )
    return "".join(out).strip()


@pytest.mark.slow  # a kernel or a subprocess
def test_the_app_kernel_applies_every_patch_and_writes_to_the_server_log():
    km, kc = _start_kernel()
    try:
        got = _output(
            kc,
            textwrap.dedent("""\
            import sys
            from saucer_edu.adapters import ipykernel as ipk
            print(sorted(ipk._applied), isinstance(ipk.original_fd(sys.stderr), int))
            sys.stdout.write('tail')"""),
        )  # only empty flushes are skipped: all arrives
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    assert got == (
        "['batch_iopub_wakeups', 'no_busy_for_widget_messages', 'skip_empty_flushes'] True\ntail"
    ), f"{VERSION}: {got!r}"


@pytest.mark.slow  # a kernel or a subprocess
def test_a_patched_kernel_delivers_every_message_in_order_and_without_holding_it(tmp_path):
    """The patched kernel wakes its IOPub thread once per loop step instead of once per
    message: nothing is lost or reordered (400 messages of one step), and a message sent
    inside a long computation still leaves at once (progress while the step runs), not when
    it ends.

    No clock decides it: after each progress message the kernel's loop waits until the client
    says it has that message (a file the client's hook writes). A message held back to the
    step's end would make the loop wait for ever; it gives up after 60 s and says so."""
    km, kc = _start_kernel()
    try:
        code = (
            "from IPython.display import display\n"
            "import os, time\n"
            f"d = {str(tmp_path)!r}\n"
            "for i in range(400): display(i)\n"
            "held = []\n"
            "for i in range(4):\n"
            "    display(f'progress {i}')\n"
            "    t = time.monotonic()\n"
            "    while not os.path.exists(os.path.join(d, f'got{i}')):\n"
            "        if time.monotonic() - t > 60: held.append(i); break\n"
            "print('held', held)\n"
        )
        shown: list[str] = []
        printed: list[str] = []

        def hook(m):
            if m["msg_type"] == "display_data":
                shown.append(m["content"]["data"]["text/plain"])
                if "progress" in shown[-1]:
                    i = shown[-1].strip("'").split()[-1]
                    (tmp_path / f"got{i}").write_text("")
            elif m["msg_type"] == "stream":
                printed.append(m["content"]["text"])

        reply = kc.execute_interactive(code, timeout=400, output_hook=hook)
        assert reply["content"]["status"] == "ok"
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    assert shown == [str(i) for i in range(400)] + [f"'progress {i}'" for i in range(4)], (
        f"{VERSION}: messages lost or reordered"
    )
    # every progress message reached the client while the kernel's loop was still running
    assert "".join(printed).strip() == "held []", f"{VERSION}: a message was held back: {printed}"


@pytest.mark.slow  # a kernel or a subprocess
def test_messages_of_a_held_block_leave_with_one_wakeup_at_its_end():
    """Inside ``held_wakeups()`` the main thread's messages are only queued (no wake-up of the
    IOPub thread); the block's end wakes it once; every message arrives, in order. The
    wake-ups are counted, not timed."""
    km, kc = _start_kernel()
    try:
        code = textwrap.dedent("""\
            import sys
            from IPython.display import display
            from saucer_edu.adapters import ipykernel as ipk
            calls, inside = [], []
            real = ipk._wake
            ipk._wake = lambda t: (calls.append(1), real(t))
            try:
                with ipk.held_wakeups():
                    with ipk.held_wakeups():  # nested: only the outermost wakes
                        for i in range(3): display(f'held {i}')
                    inside.append(len(calls))
                    display('held 3')
                    inside.append(len(calls))
                at_end = len(calls)
            finally:
                ipk._wake = real
            print('wakeups', inside, at_end)""")
        shown: list[str] = []
        printed: list[str] = []

        def hook(m):
            if m["msg_type"] == "display_data":
                shown.append(m["content"]["data"]["text/plain"])
            elif m["msg_type"] == "stream":
                printed.append(m["content"]["text"])

        reply = kc.execute_interactive(code, timeout=120, output_hook=hook)
        assert reply["content"]["status"] == "ok"
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    assert shown == [f"'held {i}'" for i in range(4)], f"{VERSION}: messages lost or reordered"
    assert "".join(printed).strip() == "wakeups [0, 0] 1", f"{VERSION}: {printed}"


def test_a_held_block_outside_a_patched_kernel_changes_nothing():
    from saucer_edu.adapters import ipykernel as ipk

    with ipk.held_wakeups() as h:
        assert ipk._hold_depth == (1 if "batch_iopub_wakeups" in ipk._applied else 0)
    assert ipk._hold_depth == 0 and h is not None


@pytest.mark.slow
@pytest.mark.parametrize("widget_busy", [False, True])
def test_a_widget_message_gets_idle_but_no_busy_with_the_apps_settings(widget_busy):
    """With the app's settings a widget message (``comm_msg``) is answered with ``idle`` only
    (the front ends wait for it); running code still gets ``busy`` then ``idle``. Without
    them (a JupyterLab behind the hub) a widget message gets both, as ipykernel sends them."""
    from saucer_edu import app

    assert app.settings()["LeanKernelManager"]["widget_busy"] is False
    km, kc = _start_kernel(widget_busy=widget_busy)
    try:
        kc.execute_interactive("x = 1", timeout=60)

        def statuses(send) -> list[str]:
            msg_id = send()
            got = []
            while "idle" not in got:  # matched by parent: what came before does not count
                m = kc.get_iopub_msg(timeout=60)
                if m["parent_header"].get("msg_id") == msg_id and m["msg_type"] == "status":
                    got.append(m["content"]["execution_state"])
            return got

        def comm_msg() -> str:
            msg = kc.session.msg("comm_msg", {"comm_id": "no-such-comm", "data": {}})
            kc.shell_channel.send(msg)
            return msg["header"]["msg_id"]

        widget = ["busy", "idle"] if widget_busy else ["idle"]
        assert statuses(comm_msg) == widget, VERSION
        assert statuses(lambda: kc.execute("y = 2")) == ["busy", "idle"], VERSION
        assert statuses(comm_msg) == widget, VERSION
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


@pytest.mark.slow
def test_only_a_widget_messages_empty_flush_is_skipped():
    """The patched flush skips its two IOPub hand-offs only while the kernel handles a
    ``comm_msg`` (no reply follows it). While it runs code the flush hands off as ipykernel's
    does: that wait puts the request's outputs on IOPub before the ``execute_reply`` leaves;
    without it a page of the app's Voila with ``interact`` hung in one load of four (with
    stock ipykernel: one in twenty on a loaded machine, docs/deploy.md). Hand-offs are
    counted, not timed."""
    km, kc = _start_kernel()
    probe = textwrap.dedent("""\
        def _handoffs():
            import sys
            pt = sys.stdout.pub_thread
            calls, real = [], pt.schedule
            pt.schedule = lambda f: (calls.append(1), real(f))[1]
            try:
                sys.stdout.flush()
            finally:
                del pt.schedule
            return len(calls)
        """)
    try:
        got = _output(kc, probe + "print('execute_request', _handoffs())")
        assert got == "execute_request 2", f"{VERSION}: {got!r}"
        _output(
            kc,
            "def _target(comm, msg):\n"
            "    comm.on_msg(lambda m: comm.send({'handoffs': _handoffs()}))\n"
            "get_ipython().kernel.comm_manager.register_target('saucer-probe', _target)\n",
        )
        kc.shell_channel.send(
            kc.session.msg("comm_open", {"comm_id": "p1", "target_name": "saucer-probe", "data": {}})
        )
        msg = kc.session.msg("comm_msg", {"comm_id": "p1", "data": {}})
        kc.shell_channel.send(msg)
        while True:  # the probe's answer to that comm_msg
            m = kc.get_iopub_msg(timeout=60)
            if m["msg_type"] == "comm_msg" and m["parent_header"].get("msg_id") == msg["header"]["msg_id"]:
                break
        assert m["content"]["data"] == {"handoffs": 0}, f"{VERSION}: {m['content']}"
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
