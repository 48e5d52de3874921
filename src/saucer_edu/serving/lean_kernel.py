"""An IPython kernel for served apps: ``python -m saucer_edu.serving.lean_kernel -f FILE``.

The same ``ipykernel`` as ``python -m ipykernel_launcher``, without what a student of a
served app never uses and every kernel would otherwise pay for:

* the debugger (``debugpy`` and pydevd, ~8 MiB of unique memory per kernel): Voila offers no
  debugging, and JupyterLab shows its debugger only for kernels that announce one;
* glibc's per-thread malloc arenas: a kernel runs several threads (shell, control, IOPub,
  heartbeat) and each may keep its own arena of freed memory; two arenas are plenty for a
  kernel that computes in one thread;
* with ``--ipykernel-patches`` (opted into by the app's settings), waking the IOPub thread
  once per message: the messages the main thread sends in one step of its event loop (a
  widget change: the view, the readouts, idle) are handed to the IOPub thread with at most
  two wake-ups, the first message's and the step's end, and flushing output streams that
  have nothing to send (:func:`saucer_edu.adapters.ipykernel.batch_iopub_wakeups`,
  :func:`~saucer_edu.adapters.ipykernel.skip_empty_flushes`);
* with ``--no-widget-busy`` (the app's settings), the ``busy`` status before a widget message
  (``comm_msg``): an app page shows no kernel status (the widget manager and JupyterLab's
  kernel connection wait for ``idle``, which is still sent), and it is one message in four of
  a slider move (:func:`~saucer_edu.adapters.ipykernel.no_busy_for_widget_messages`).

The two last change ipykernel's internals: they are in :mod:`saucer_edu.adapters.ipykernel`,
whose test names the ipykernel version when those internals change; a patch whose internals
are not there is skipped (the kernel then behaves as stock ipykernel) and the kernel says so
in the server's log.

:class:`saucer_edu.serving.server.LeanKernelManager` starts kernels this way (with
``--HistoryManager.enabled=False``: no SQLite history file shared by all sessions).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys

from ..adapters import ipykernel as ipk

M_ARENA_MAX = -8  #: glibc's mallopt parameter number
#: the lean kernel's own options (removed before ipykernel parses the rest)
NO_WIDGET_BUSY = "--no-widget-busy"  #: no ``busy`` status before a widget message
IPYKERNEL_PATCHES = "--ipykernel-patches"  #: skip empty flushes, batch IOPub wake-ups
MEMORY_LIMIT = "--memory-limit-mib="  #: see :func:`_limit_memory`


def _limit_malloc_arenas(n: int = 2) -> None:
    name = ctypes.util.find_library("c")
    if not name or not sys.platform.startswith("linux"):
        return
    try:
        ctypes.CDLL(name).mallopt(M_ARENA_MAX, n)
    except (OSError, AttributeError):  # not glibc: nothing to tune
        pass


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
    """Start the kernel (arguments as for ``ipykernel_launcher``, plus ``--no-widget-busy``,
    ``--ipykernel-patches`` and ``--memory-limit-mib=N``)."""
    for arg in [a for a in sys.argv if a.startswith(MEMORY_LIMIT)]:
        sys.argv.remove(arg)
        if arg[len(MEMORY_LIMIT) :].isdigit() and int(arg[len(MEMORY_LIMIT) :]) > 0:
            _limit_memory(int(arg[len(MEMORY_LIMIT) :]))
    _limit_malloc_arenas()
    ipk.disable_debugger()  # before ipykernel is imported
    patches = []
    if IPYKERNEL_PATCHES in sys.argv:
        sys.argv.remove(IPYKERNEL_PATCHES)  # ours, not ipykernel's
        patches += ["skip_empty_flushes", "batch_iopub_wakeups"]
    if NO_WIDGET_BUSY in sys.argv:
        sys.argv.remove(NO_WIDGET_BUSY)
        patches.append("no_busy_for_widget_messages")
    ipk.apply(*patches)  # a patch whose ipykernel internals changed is skipped, and says so
    from ipykernel.kernelapp import launch_new_instance

    launch_new_instance()


if __name__ == "__main__":
    main()
