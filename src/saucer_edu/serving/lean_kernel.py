"""An IPython kernel for served apps: ``python -m saucer_edu.serving.lean_kernel -f FILE``.

The same ``ipykernel`` as ``python -m ipykernel_launcher``, without what a student of a
served app never uses and every kernel would otherwise pay for:

* the debugger (``debugpy`` and pydevd, ~8 MiB of unique memory per kernel): Voila offers no
  debugging, and JupyterLab shows its debugger only for kernels that announce one;
* glibc's per-thread malloc arenas: a kernel runs several threads (shell, control, IOPub,
  heartbeat) and each may keep its own arena of freed memory; two arenas are plenty for a
  kernel that computes in one thread;
* waking the IOPub thread once per message: the messages the main thread sends in one step of
  its event loop (a widget change: the view, the readouts, idle) are handed to the IOPub
  thread with at most two wake-ups, the first message's and the step's end
  (:func:`_wake_iopub_once_per_step`);
* with ``--no-widget-busy`` (the app's settings), the ``busy`` status before a widget message
  (``comm_msg``): an app page shows no kernel status (the widget manager and JupyterLab's
  kernel connection wait for ``idle``, which is still sent), and it is one message in four of
  a slider move (:func:`_no_busy_for_widget_messages`).

:class:`saucer_edu.serving.server.LeanKernelManager` starts kernels this way (with
``--HistoryManager.enabled=False``: no SQLite history file shared by all sessions).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys
import threading
import time

M_ARENA_MAX = -8  #: glibc's mallopt parameter number
NO_WIDGET_BUSY = "--no-widget-busy"  #: see :func:`_no_busy_for_widget_messages`
MEMORY_LIMIT = "--memory-limit-mib="  #: see :func:`_limit_memory`
#: longest a message of the main thread waits for the rest of its loop step [s]
MAX_HOLD_S = 0.01


def _limit_malloc_arenas(n: int = 2) -> None:
    name = ctypes.util.find_library("c")
    if not name or not sys.platform.startswith("linux"):
        return
    try:
        ctypes.CDLL(name).mallopt(M_ARENA_MAX, n)
    except (OSError, AttributeError):  # not glibc: nothing to tune
        pass


def _skip_empty_flushes() -> None:
    """After every request ipykernel flushes stdout and stderr, and each flush waits for the
    IOPub thread twice, also when nothing was written. Skip the wait when no output is
    pending: a widget change then costs two thread hand-offs fewer."""
    from ipykernel.iostream import OutStream

    flush = OutStream.flush

    def lean_flush(self: OutStream) -> None:
        if self._flush_pending or self._subprocess_flush_pending or self.echo is not None:
            flush(self)

    OutStream.flush = lean_flush  # type: ignore[method-assign]


def _wake_iopub_once_per_step() -> None:
    """ipykernel hands every message to its IOPub thread and wakes that thread for each one;
    each wake-up is a hand-off of the GIL between two threads (under load the dearest part of
    sending a small message). Here a message of the main thread (inside its event loop) wakes
    the IOPub thread only when no check of the queue is due: after handling a wake-up the
    IOPub thread checks its queue once more :data:`MAX_HOLD_S` later, so a queued message
    waits about that long at most (longer only while the IOPub thread waits for the GIL or a
    core); and whatever the main thread queued in one step of its loop after its first
    message (a widget change: the readouts and idle after the view) is delivered when that
    step ends, with one more wake-up. Other threads wake the IOPub thread as before; every
    wake-up delivers everything queued, in order."""
    import asyncio

    from ipykernel.iostream import IOPubThread

    needed = ("send_multipart", "_handle_event", "_really_send", "_event_pipe")
    if not all(hasattr(IOPubThread, n) for n in needed):  # another ipykernel: leave it be
        return
    send_multipart = IOPubThread.send_multipart
    handle_event = IOPubThread._handle_event
    main_thread = threading.main_thread()

    # --- the IOPub thread: after a wake-up, one more look at the queue MAX_HOLD_S later
    def check(self: IOPubThread) -> None:
        self._lean_check_due = 0.0  # first: a message queued from now on wakes the thread
        handle_event(self, None)

    def lean_handle_event(self: IOPubThread, msg) -> None:
        handle_event(self, msg)
        if not getattr(self, "_lean_check_due", 0.0):
            self._lean_check_due = time.monotonic() + MAX_HOLD_S
            self.io_loop.call_later(MAX_HOLD_S, check, self)

    # --- the main thread
    def wake(self: IOPubThread) -> None:
        if self.thread.is_alive():
            self._event_pipe.send(b"")

    def end_of_step(self: IOPubThread) -> None:
        self._lean_step_end = False
        if self._events:
            wake(self)

    def lean_send_multipart(self: IOPubThread, *args, **kwargs) -> None:
        if threading.current_thread() is not main_thread or not self.thread.is_alive():
            return send_multipart(self, *args, **kwargs)
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:  # not inside the event loop: as ipykernel does
            return send_multipart(self, *args, **kwargs)
        self._events.append(lambda: self._really_send(*args, **kwargs))
        # read after queueing: a check that is still due will find this message
        if time.monotonic() >= getattr(self, "_lean_check_due", 0.0):
            wake(self)
        if not getattr(self, "_lean_step_end", False):
            self._lean_step_end = True
            loop.call_soon(end_of_step, self)
        return None

    IOPubThread._handle_event = lean_handle_event  # type: ignore[method-assign]
    IOPubThread.send_multipart = lean_send_multipart  # type: ignore[method-assign]


def _no_busy_for_widget_messages() -> None:
    """Publish no ``busy`` status before handling a ``comm_msg``. ipywidgets' front end
    counts a change as answered at the ``idle`` status that follows it, and JupyterLab's
    kernel connection ends a request's future there too; ``busy`` only feeds a kernel-status
    indicator, which an app page does not show. Every other request (running code, kernel
    info, ...) still gets ``busy`` then ``idle``."""
    from ipykernel.kernelbase import Kernel

    publish_status = Kernel._publish_status

    def lean_publish_status(self: Kernel, status, channel, parent=None) -> None:
        if status == "busy" and channel == "shell":
            msg = parent or self.get_parent(channel)
            if (msg or {}).get("header", {}).get("msg_type") == "comm_msg":
                return
        publish_status(self, status, channel, parent)

    Kernel._publish_status = lean_publish_status  # type: ignore[method-assign]


def _limit_memory(mib: int) -> None:
    """Limit the kernel's address space to ``mib`` MiB (``RLIMIT_AS``, soft and hard): an
    allocation beyond it raises ``MemoryError`` in the kernel (the app shows its "out of
    memory" message) instead of taking the server's memory. The app needs ~500 MiB of address
    space (~90 MiB resident); BLAS and OpenMP are kept to one thread, so their per-thread
    buffers do not grow with the server's cores."""
    import os
    import resource

    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    limit = mib * 2**20
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    try:
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    except (ValueError, OSError):  # not allowed here: run without the limit
        pass


def main() -> None:
    """Start the kernel (arguments as for ``ipykernel_launcher``, plus ``--no-widget-busy`` and
    ``--memory-limit-mib=N``)."""
    for arg in [a for a in sys.argv if a.startswith(MEMORY_LIMIT)]:
        sys.argv.remove(arg)
        if arg[len(MEMORY_LIMIT):].isdigit() and int(arg[len(MEMORY_LIMIT):]) > 0:
            _limit_memory(int(arg[len(MEMORY_LIMIT):]))
    _limit_malloc_arenas()
    _skip_empty_flushes()
    _wake_iopub_once_per_step()
    if NO_WIDGET_BUSY in sys.argv:
        sys.argv.remove(NO_WIDGET_BUSY)  # ours, not ipykernel's
        _no_busy_for_widget_messages()
    sys.modules["debugpy"] = None  # type: ignore[assignment] # ipykernel then runs without it
    from ipykernel.kernelapp import launch_new_instance

    launch_new_instance()


if __name__ == "__main__":
    main()
