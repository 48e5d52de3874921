"""ipykernel's internals, as the app's kernels use them: the one module that touches them.

ipykernel has no public switch for what the served app's lean kernel
(:mod:`saucer_edu.serving.lean_kernel`) tunes, so these functions patch or read its private
parts. Each names what it needs (:data:`NEEDS`); :func:`missing` lists what the installed
ipykernel lacks, and a patch whose internals are missing is not applied (the kernel then works
as stock ipykernel does, and :func:`apply` returns why). ``tests/adapters/test_ipykernel_internals.py``
checks every internal listed here, and what each patch does, and fails naming the installed
ipykernel version when one of them changes: run it before a new ipykernel replaces the locked
one (``bash run.sh upgrade`` does).

Patches (process-wide; applied by the lean kernel before ipykernel starts):

:func:`skip_empty_flushes`
    ``OutStream.flush`` waits for the IOPub thread twice after every request, also when
    nothing was written; skipped after a widget message (``comm_msg``, no reply) when no output
    is pending.
:func:`batch_iopub_wakeups`
    ``IOPubThread.send_multipart`` wakes the IOPub thread for every message; the messages one
    step of the main thread's event loop sends are handed over with at most two wake-ups.
:func:`no_busy_for_widget_messages`
    ``Kernel._publish_status``: no ``busy`` status before a ``comm_msg`` (``idle`` is still sent).
:class:`held_wakeups`
    a block whose messages are handed to the IOPub thread with one wake-up when it ends (the
    app's view, charts and readouts of one change leave together); nothing without the patch.

Reads:

:func:`disable_debugger`
    makes ``debugpy`` unimportable before ipykernel is imported (``ipykernel.debugger`` then
    sets ``_is_debugpy_available = False`` and the kernel runs without the debugger; checked
    by the adapter test in a process of its own);
:func:`original_fd`
    the copy of the process's own file descriptor an ``OutStream`` keeps
    (``_original_stdstream_copy``): writing there reaches the server log, not the browser;
:func:`parent_msg_type`
    the type of the request the shell is handling (``parent_header``).
"""

from __future__ import annotations

import asyncio
import importlib
import inspect
import sys
import threading
import time
from collections import deque
from collections.abc import Callable
from importlib import metadata

__all__ = [
    "NEEDS",
    "apply",
    "batch_iopub_wakeups",
    "disable_debugger",
    "held_wakeups",
    "installed_version",
    "missing",
    "no_busy_for_widget_messages",
    "original_fd",
    "parent_msg_type",
    "skip_empty_flushes",
]

#: What each patch needs: ``{patch: {"module.Class": (attribute, ...)}}``; a method given as
#: ``"name(a, b)"`` must take these parameters (after ``self``) in this order.
NEEDS: dict[str, dict[str, tuple[str, ...]]] = {
    "skip_empty_flushes": {
        "ipykernel.iostream.OutStream": ("flush()", "_flush()", "__init__", "parent_header"),
    },
    "batch_iopub_wakeups": {
        "ipykernel.iostream.IOPubThread": (
            "send_multipart",
            "_handle_event(msg)",
            "_really_send(msg)",
            "_event_pipe",
            "schedule(f)",
        ),
    },
    "no_busy_for_widget_messages": {
        "ipykernel.kernelbase.Kernel": ("_publish_status(status, channel, parent)", "get_parent(channel)"),
    },
    "original_fd": {
        "ipykernel.iostream.OutStream": ("_setup_stream_redirects(name)",),
    },
}
#: Instance attributes a patch reads, set by the class's ``__init__`` (checked on real
#: instances by the adapter test; at run time a missing one makes the patch fall back to
#: ipykernel's own code).
INSTANCE_ATTRIBUTES = {
    "skip_empty_flushes": (
        "OutStream",
        ("_flush_pending", "_subprocess_flush_pending", "echo", "pub_thread"),
    ),
    "batch_iopub_wakeups": ("IOPubThread", ("_events", "thread", "io_loop")),
    "original_fd": ("OutStream", ("_original_stdstream_copy",)),
}

#: longest a message of the main thread waits for the rest of its loop step [s]
MAX_HOLD_S = 0.01

_applied: set[str] = set()

# held_wakeups(): while > 0, the main thread's messages are queued without waking the IOPub
# thread; the IOPub thread that queued them is woken once when the outermost hold ends
_hold_depth = 0
_held_thread: object | None = None


def installed_version() -> str:
    """The installed ipykernel's version ("not installed" if none)."""
    try:
        return metadata.version("ipykernel")
    except metadata.PackageNotFoundError:
        return "not installed"


def _resolve(path: str):
    """The class ``module.Class`` (``None`` if the module or the class is not there)."""
    module, _, name = path.rpartition(".")
    try:
        mod = importlib.import_module(module)
    except ImportError:
        return None
    return getattr(mod, name, None)


def _check_member(owner, spec: str) -> str:
    name, _, params = spec.partition("(")
    if not hasattr(owner, name):
        return f"no {name}"
    if not params:
        return ""
    want = [p.strip() for p in params.rstrip(")").split(",") if p.strip()]
    try:
        got = [p for p in inspect.signature(getattr(owner, name)).parameters if p != "self"]
    except (TypeError, ValueError):
        return f"{name}: signature not readable"
    return "" if got[: len(want)] == want else f"{name} takes ({', '.join(got)}), not ({', '.join(want)})"


def missing(patch: str | None = None) -> list[str]:
    """What the installed ipykernel lacks of the internals ``patch`` (every patch if ``None``)
    needs, one line each (empty when all is there)."""
    out = []
    for name, needs in NEEDS.items():
        if patch is not None and name != patch:
            continue
        for path, members in needs.items():
            owner = _resolve(path)
            if owner is None:
                out.append(f"{name}: no {path}")
                continue
            for member in members:
                why = _check_member(owner, member)
                if why:
                    out.append(f"{name}: {path}: {why}")
    return out


def _warn(text: str) -> None:
    print(f"saucer_edu: ipykernel {installed_version()}: {text}", file=sys.__stderr__, flush=True)


def _patchable(patch: str) -> bool:
    problems = missing(patch)
    if problems:
        _warn(f"{patch} not applied (its internals changed: {'; '.join(problems)})")
    return not problems


# --------------------------------------------------------------------------- patches
def skip_empty_flushes() -> bool:
    """After every request ipykernel flushes stdout and stderr, and each flush waits for the
    IOPub thread twice, also when nothing was written. Skip the wait when no output is
    pending and the request is a widget message (``comm_msg``): a widget change then costs
    two thread hand-offs fewer.

    Only for ``comm_msg``, which has no reply. For a request with a reply (``execute_request``,
    ...) the wait is what puts the request's IOPub messages on their socket before the reply
    leaves on the shell socket. Without it the reply could overtake them, and a page of the
    app's Voila with ``interact`` hung in one load of four: Voila's nbclient, which answers
    each output captured by an ``Output`` widget with a ``comm_msg`` on the socket it awaits
    the reply on, never read the reply the kernel had sent. Returns whether applied."""
    if "skip_empty_flushes" in _applied:
        return True
    if not _patchable("skip_empty_flushes"):
        return False
    from ipykernel.iostream import OutStream

    flush = OutStream.flush

    def lean_flush(self: OutStream) -> None:
        # an attribute that is not there counts as pending: ipykernel's own flush then runs
        if (
            getattr(self, "_flush_pending", True)
            or getattr(self, "_subprocess_flush_pending", True)
            or getattr(self, "echo", True) is not None
            or _parent_type(self) != "comm_msg"
        ):
            flush(self)

    OutStream.flush = lean_flush  # type: ignore[method-assign]
    _applied.add("skip_empty_flushes")
    return True


def _parent_type(stream: object) -> str:
    """The ``msg_type`` of the request an ``OutStream`` writes for ("" if unknown)."""
    try:
        header = getattr(stream, "parent_header", None)
    except Exception:  # noqa: BLE001 - a changed internal: treated as unknown (ipykernel's flush runs)
        return ""
    return str(header.get("msg_type", "")) if isinstance(header, dict) else ""


def batch_iopub_wakeups(max_hold: float = MAX_HOLD_S) -> bool:
    """ipykernel hands every message to its IOPub thread and wakes that thread for each one;
    each wake-up is a hand-off of the GIL between two threads (under load the dearest part of
    sending a small message). Here a message of the main thread (inside its event loop) wakes
    the IOPub thread only when no check of the queue is due: after handling a wake-up the
    IOPub thread checks its queue once more ``max_hold`` [s] later, so a queued message waits
    about that long at most (longer only while the IOPub thread waits for the GIL or a core);
    and whatever the main thread queued in one step of its loop after its first message (a
    widget change: the readouts and idle after the view) is delivered when that step ends,
    with one more wake-up. Other threads wake the IOPub thread as before; every wake-up
    delivers everything queued, in order. Returns whether applied."""
    if "batch_iopub_wakeups" in _applied:
        return True
    if not _patchable("batch_iopub_wakeups"):
        return False
    from ipykernel.iostream import IOPubThread

    send_multipart = IOPubThread.send_multipart
    handle_event = IOPubThread._handle_event
    main_thread = threading.main_thread()

    # --- the IOPub thread: after a wake-up, one more look at the queue max_hold later
    def check(self: IOPubThread) -> None:
        self._lean_check_due = 0.0  # first: a message queued from now on wakes the thread
        handle_event(self, None)

    def lean_handle_event(self: IOPubThread, msg) -> None:
        handle_event(self, msg)
        if not getattr(self, "_lean_check_due", 0.0):
            self._lean_check_due = time.monotonic() + max_hold
            self.io_loop.call_later(max_hold, check, self)

    # --- the main thread
    def end_of_step(self: IOPubThread) -> None:
        self._lean_step_end = False
        if self._events:
            _wake(self)

    def lean_send_multipart(self: IOPubThread, *args, **kwargs) -> None:
        events, thread = getattr(self, "_events", None), getattr(self, "thread", None)
        if (
            not isinstance(events, deque)
            or thread is None
            or not thread.is_alive()
            or threading.current_thread() is not main_thread
        ):
            return send_multipart(self, *args, **kwargs)
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:  # not inside the event loop: as ipykernel does
            return send_multipart(self, *args, **kwargs)
        events.append(lambda: self._really_send(*args, **kwargs))
        global _held_thread
        if _hold_depth:
            _held_thread = self  # woken once, when the hold ends
        # read after queueing: a check that is still due will find this message
        elif time.monotonic() >= getattr(self, "_lean_check_due", 0.0):
            _wake(self)
        if not getattr(self, "_lean_step_end", False):
            self._lean_step_end = True
            loop.call_soon(end_of_step, self)
        return None

    IOPubThread._handle_event = lean_handle_event  # type: ignore[method-assign]
    IOPubThread.send_multipart = lean_send_multipart  # type: ignore[method-assign]
    _applied.add("batch_iopub_wakeups")
    return True


def _wake(thread) -> None:
    """Wake ``thread`` (an ``IOPubThread``) from the main thread: it sends what is queued."""
    if thread.thread.is_alive():
        thread._event_pipe.send(b"")


class held_wakeups:  # noqa: N801 - used as a context manager, like contextlib's
    """Hand the messages sent inside to the IOPub thread in one wake-up, when the block ends.

    With :func:`batch_iopub_wakeups` applied, a message of the main thread wakes the IOPub
    thread at once, and the messages queued right after it wait for a second wake-up (the end
    of the loop step, or the thread's next look at its queue). On a busy machine each wake-up
    waits for a core: the second message of a change (the charts after the view) then reached
    the browser tens of milliseconds after the first, a frame or more later. Inside this block
    the messages are only queued; at its end the IOPub thread is woken once and sends them
    back to back. Without the patch (stock ipykernel) the block changes nothing. Main thread
    only; blocks may nest (the outermost one wakes).
    """

    def __enter__(self) -> held_wakeups:
        global _hold_depth
        if threading.current_thread() is threading.main_thread() and "batch_iopub_wakeups" in _applied:
            _hold_depth += 1
            self._held = True
        else:
            self._held = False
        return self

    def __exit__(self, *exc: object) -> None:
        global _hold_depth, _held_thread
        if not self._held:
            return
        _hold_depth -= 1
        if _hold_depth == 0 and _held_thread is not None:
            thread, _held_thread = _held_thread, None
            if getattr(thread, "_events", None):
                _wake(thread)


def no_busy_for_widget_messages() -> bool:
    """Publish no ``busy`` status before handling a ``comm_msg``. ipywidgets' front end
    counts a change as answered at the ``idle`` status that follows it, and JupyterLab's
    kernel connection ends a request's future there too; ``busy`` only feeds a kernel-status
    indicator, which an app page does not show. Every other request (running code, kernel
    info, ...) still gets ``busy`` then ``idle``. Returns whether applied."""
    if "no_busy_for_widget_messages" in _applied:
        return True
    if not _patchable("no_busy_for_widget_messages"):
        return False
    from ipykernel.kernelbase import Kernel

    publish_status = Kernel._publish_status

    def lean_publish_status(self: Kernel, status, channel, parent=None) -> None:
        if status == "busy" and channel == "shell":
            msg = parent or self.get_parent(channel)
            if (msg or {}).get("header", {}).get("msg_type") == "comm_msg":
                return
        publish_status(self, status, channel, parent)

    Kernel._publish_status = lean_publish_status  # type: ignore[method-assign]
    _applied.add("no_busy_for_widget_messages")
    return True


PATCHES: dict[str, Callable[[], bool]] = {
    "skip_empty_flushes": skip_empty_flushes,
    "batch_iopub_wakeups": batch_iopub_wakeups,
    "no_busy_for_widget_messages": no_busy_for_widget_messages,
}


def apply(*names: str) -> dict[str, bool]:
    """Apply the patches ``names`` (keys of :data:`PATCHES`); ``{name: applied}``."""
    unknown = [n for n in names if n not in PATCHES]
    if unknown:
        raise ValueError(f"names: no ipykernel patch called {unknown[0]!r} (known: {sorted(PATCHES)})")
    return {n: PATCHES[n]() for n in names}


# --------------------------------------------------------------------------- reads
def disable_debugger() -> None:
    """Make ``debugpy`` unimportable, so that ipykernel (imported after this) runs without
    its debugger: ``ipykernel.debugger`` sets ``_is_debugpy_available`` from that import."""
    sys.modules["debugpy"] = None  # type: ignore[assignment]


def original_fd(stream: object) -> int | None:
    """The file descriptor of the process's own stream that an ipykernel ``OutStream``
    (``sys.stdout``, ``sys.stderr`` in a kernel) keeps a copy of, or ``None`` (not a kernel's
    stream, or this ipykernel keeps none). What is written there reaches the server's log
    and not the browser."""
    fd = getattr(stream, "_original_stdstream_copy", None)
    return fd if isinstance(fd, int) and not isinstance(fd, bool) else None


def parent_msg_type(shell: object) -> str:
    """The ``msg_type`` of the request the kernel's shell is handling ("" if none)."""
    parent = getattr(shell, "parent_header", None) or {}
    header = parent.get("header", {}) if isinstance(parent, dict) else {}
    return str(header.get("msg_type", "")) if isinstance(header, dict) else ""
