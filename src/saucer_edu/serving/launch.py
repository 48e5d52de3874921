"""The one way the app is started: the console command, ``run.sh app``, tests and benchmarks.

Voila gets the project's settings and template from the installed package
(:mod:`saucer_edu.app`), never from the working directory, so the app is the same from any
folder::

    saucer-edu app --port 8866            # or: python -m saucer_edu app

:func:`voila_command` and :func:`voila_env` build the command line and environment,
:func:`voila_server` runs a server for the duration of a ``with`` block (tests, benchmarks).
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

from .. import app

#: Where the app is served unless told otherwise (loopback only).
DEFAULT_IP = "127.0.0.1"
DEFAULT_PORT = 8866


def free_port() -> int:
    """A free TCP port on 127.0.0.1."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def voila_command(
    notebook: str | os.PathLike | None = None, port: int = DEFAULT_PORT, *extra: str, ip: str = DEFAULT_IP
) -> list[str]:
    """The command line that serves ``notebook`` (the packaged app by default) on ``ip:port``:
    the app's Voila (:mod:`saucer_edu.serving.voila_app`, Voila with the app's own handlers).

    The settings come from the package's ``voila.json`` (``--Voila.config_file_paths``), not
    from a ``voila.json`` or ``voila.py`` in the working directory. ``extra`` are further Voila
    options (``--pool_size=2``, ``--CappedKernelManager.max_kernels=10``, ...).
    """
    nb = app.notebook() if notebook is None else Path(notebook)
    return [
        sys.executable,
        "-m",
        "saucer_edu.serving.voila_app",
        str(nb),
        "--no-browser",
        f"--port={int(port)}",
        "--Voila.port_retries=0",
        f"--Voila.ip={ip}",
        f"--Voila.config_file_paths={app.config_dir()}",
        *extra,
    ]


def voila_env(base: dict[str, str] | None = None) -> dict[str, str]:
    """Environment with the app's Voila template first on ``JUPYTER_PATH``."""
    env = dict(os.environ if base is None else base)
    env["JUPYTER_PATH"] = app.jupyter_path(env.get("JUPYTER_PATH"))
    env.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # no debugger warning in the log
    return env


def wait_http(url: str, timeout: float = 60.0, proc: subprocess.Popen | None = None) -> None:
    """Wait until ``url`` answers (any HTTP status below 500), or raise ``TimeoutError``."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"the server exited with code {proc.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=5):
                return
        except urllib.error.HTTPError as e:
            if e.code < 500:
                return
            time.sleep(0.2)
        except OSError:
            time.sleep(0.2)
    raise TimeoutError(f"{url} did not answer within {timeout:.0f} s")


def _die_with_parent() -> None:  # runs in the child between fork and exec (Linux only)
    """Ask the kernel to send SIGINT to Voila if the process that started it dies without
    cleaning up (a killed test run); Voila then shuts its kernels down."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGINT))  # PR_SET_PDEATHSIG
    except Exception:  # noqa: BLE001 - best effort only
        pass


def _descendants(pid: int) -> list[int]:
    try:
        import psutil

        return [p.pid for p in psutil.Process(pid).children(recursive=True)]
    except Exception:  # noqa: BLE001 - gone already, or psutil missing
        return []


def _alive(pid: int) -> bool:
    try:
        import psutil

        return psutil.Process(pid).status() != psutil.STATUS_ZOMBIE
    except Exception:  # noqa: BLE001
        return False


def stop(proc: subprocess.Popen, timeout: float = 15.0) -> None:
    """Stop a server and its kernels: SIGINT (Voila then shuts its kernels down), SIGTERM,
    SIGKILL; then any kernel left over (a kernel may run in a session of its own)."""
    kids = _descendants(proc.pid)
    for sig, wait in ((signal.SIGINT, timeout / 2), (signal.SIGTERM, timeout / 2), (signal.SIGKILL, 5)):
        if proc.poll() is not None:
            break
        with contextlib.suppress(ProcessLookupError):
            proc.send_signal(sig)
        with contextlib.suppress(subprocess.TimeoutExpired):
            proc.wait(wait)
    for sig in (signal.SIGTERM, signal.SIGKILL):
        left = [p for p in kids if _alive(p)]
        end = time.monotonic() + 5
        while left and time.monotonic() < end:
            time.sleep(0.1)
            left = [p for p in left if _alive(p)]
        for pid in left:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.kill(pid, sig)


@contextlib.contextmanager
def voila_server(
    notebook: str | os.PathLike | None = None,
    *extra: str,
    cwd: str | os.PathLike | None = None,
    log: str | os.PathLike | None = None,
    env: dict[str, str] | None = None,
    timeout: float = 90.0,
    command: Sequence[str] | None = None,
    preexec_fn: Callable[[], None] | None = None,
) -> Iterator[str]:
    """Serve ``notebook`` (the packaged app by default; a relative path is relative to ``cwd``)
    on a free port of 127.0.0.1 and yield its base URL; stop the server and its kernels after.

    ``command`` replaces the whole command line (e.g. the ``saucer-edu app`` of another
    environment, or a plain ``voila NOTEBOOK``); ``--port=N`` and ``extra`` are appended to it
    and ``env`` is used as it is (default: this process's environment). ``preexec_fn`` runs
    in the server's process before it starts (POSIX; e.g. to lower a resource limit).
    """
    port = free_port()
    out = open(log, "w") if log else subprocess.DEVNULL  # noqa: SIM115 - closed below
    cmd = [*command, f"--port={port}", *extra] if command else voila_command(notebook, port, *extra)
    linux = sys.platform.startswith("linux")

    def before_exec() -> None:
        if linux:
            _die_with_parent()
        if preexec_fn is not None:
            preexec_fn()

    proc = subprocess.Popen(
        cmd,
        cwd=cwd,
        env=env if command else voila_env(env),
        stdout=out,
        stderr=subprocess.STDOUT,
        start_new_session=True,
        preexec_fn=before_exec if linux or preexec_fn is not None else None,
    )
    url = f"http://127.0.0.1:{port}/"
    try:
        try:
            wait_http(url + "voila/static/voila.js", timeout, proc)  # a static file: no kernel
        except (RuntimeError, TimeoutError) as e:
            tail = Path(log).read_text(errors="replace")[-4000:] if log else ""
            raise RuntimeError(f"{e}\n{' '.join(cmd)}\n{tail}") from None
        yield url
    finally:
        stop(proc)
        if log:
            out.close()


def serve(port: int = DEFAULT_PORT, ip: str = DEFAULT_IP, extra: Sequence[str] = ()) -> int:
    """Serve the packaged app in the foreground (replaces this process by Voila)."""
    cmd = voila_command(None, port, *extra, ip=ip)
    host = f"[{ip}]" if ":" in ip else ip
    print(f"Serving the saucer app at http://{host}:{port}/  (Ctrl-C stops it)", flush=True)
    os.execvpe(cmd[0], cmd, voila_env())
    return 0  # not reached
