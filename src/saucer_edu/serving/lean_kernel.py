"""An IPython kernel for served apps: ``python -m saucer_edu.serving.lean_kernel -f FILE``.

The same ``ipykernel`` as ``python -m ipykernel_launcher``, without what a student of a
served app never uses and every kernel would otherwise pay for:

* the debugger (``debugpy`` and pydevd, ~8 MiB of unique memory per kernel): Voila offers no
  debugging, and JupyterLab shows its debugger only for kernels that announce one;
* glibc's per-thread malloc arenas: a kernel runs several threads (shell, control, IOPub,
  heartbeat) and each may keep its own arena of freed memory; two arenas are plenty for a
  kernel that computes in one thread.

:class:`saucer_edu.serving.server.LeanKernelManager` starts kernels this way (with
``--HistoryManager.enabled=False``: no SQLite history file shared by all sessions).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys

M_ARENA_MAX = -8  #: glibc's mallopt parameter number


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


def main() -> None:
    """Start the kernel (arguments as for ``ipykernel_launcher``)."""
    _limit_malloc_arenas()
    _skip_empty_flushes()
    sys.modules["debugpy"] = None  # type: ignore[assignment] # ipykernel then runs without it
    from ipykernel.kernelapp import launch_new_instance

    launch_new_instance()


if __name__ == "__main__":
    main()
