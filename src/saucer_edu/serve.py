"""Start and stop a Voila server for the app (used by tests, benchmarks and scripts).

``python -m saucer_edu.serve [notebook] [--port N]`` serves the app with the project's
settings (``voila.json`` at the repository root, the CDN-free ``saucer`` template) on
127.0.0.1 and prints the URL.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]  # repository root (src layout)


def free_port() -> int:
    """A free TCP port on 127.0.0.1."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def voila_command(notebook: str | os.PathLike, port: int, *extra: str) -> list[str]:
    """The command line that serves ``notebook`` on ``port`` (settings from voila.json)."""
    return [sys.executable, "-m", "voila", str(notebook), "--no-browser", f"--port={port}",
            "--Voila.ip=127.0.0.1", *extra]


def voila_env(base: dict[str, str] | None = None) -> dict[str, str]:
    """Environment with the app's Voila template on ``JUPYTER_PATH``."""
    env = dict(os.environ if base is None else base)
    share = str(ROOT / "share" / "jupyter")
    env["JUPYTER_PATH"] = share + (os.pathsep + env["JUPYTER_PATH"] if env.get("JUPYTER_PATH")
                                   else "")
    return env


def wait_http(url: str, timeout: float = 60.0, proc: subprocess.Popen | None = None) -> None:
    """Wait until ``url`` answers (any HTTP status), or raise ``TimeoutError``."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"the server exited with code {proc.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=5):
                return
        except urllib.error.HTTPError:
            return
        except OSError:
            time.sleep(0.2)
    raise TimeoutError(f"{url} did not answer within {timeout:.0f} s")


@contextlib.contextmanager
def voila_server(notebook: str | os.PathLike = "apps/saucer.ipynb", *extra: str,
                 cwd: str | os.PathLike = ROOT, log: str | os.PathLike | None = None,
                 timeout: float = 90.0) -> Iterator[str]:
    """Serve ``notebook`` (relative to ``cwd``, the repository root by default) and yield
    its base URL; stop the server and its kernels afterwards."""
    port = free_port()
    out = open(log, "w") if log else subprocess.DEVNULL  # noqa: SIM115
    proc = subprocess.Popen(voila_command(notebook, port, *extra), cwd=cwd, env=voila_env(),
                            stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    url = f"http://127.0.0.1:{port}/"
    try:
        wait_http(url + "voila/static/voila.js", timeout, proc)  # a static file: starts no kernel
        yield url
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(15)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(5)
        if log:
            out.close()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("notebook", nargs="?", default="apps/saucer.ipynb")
    p.add_argument("--port", type=int, default=8866)
    args, extra = p.parse_known_args(argv)
    print(f"Serving the saucer app at http://127.0.0.1:{args.port}/  (Ctrl-C stops it)",
          flush=True)
    os.chdir(ROOT)
    os.execvpe(sys.executable, voila_command(args.notebook, args.port, *extra), voila_env())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
