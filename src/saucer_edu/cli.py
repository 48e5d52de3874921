"""The ``saucer-edu`` console command (also ``python -m saucer_edu``).

``saucer-edu app [--port N] [--ip ADDR] [VOILA OPTIONS...]`` serves the app with the
project's settings from the installed package, from any folder.
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
from collections.abc import Sequence

from . import __version__


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="saucer-edu", description="saucer_edu: the flying/swimming saucer teaching app."
    )
    p.add_argument("--version", action="version", version=f"saucer_edu {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    a = sub.add_parser(
        "app",
        help="serve the app with Voila (http://127.0.0.1:8866/ by default)",
        description="Serve the app with Voila and the project's settings. Options "
        "not listed here are passed to Voila (e.g. --pool_size=2).",
    )
    a.add_argument("--port", type=int, default=8866, help="port to listen on (default 8866)")
    a.add_argument(
        "--ip", default="127.0.0.1", help="address to listen on (default 127.0.0.1, this machine only)"
    )
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = _parser()
    args, extra = parser.parse_known_args(argv)
    if args.command != "app":
        if extra:
            parser.error(f"unrecognized arguments: {' '.join(extra)}")
        parser.print_help()
        return 2
    if not 0 < args.port < 65536:
        parser.error(f"--port must be between 1 and 65535, got {args.port}")
    if importlib.util.find_spec("voila") is None:
        print(
            "saucer-edu app needs Voila, which is not installed in this Python "
            f"({sys.executable}). Install the package with its dependencies: "
            "pip install saucer_edu",
            file=sys.stderr,
        )
        return 1
    from .serving.launch import serve

    return serve(port=args.port, ip=args.ip, extra=extra)
