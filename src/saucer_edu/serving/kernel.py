"""Kernel side of serving the app: an error inside a widget callback becomes a short message.

Python reports an exception raised in a widget callback in three places, none of which a
student should see: ``InteractiveShell.showtraceback`` (button clicks), the ``Comm`` loggers
(trait observers fired by a browser update) and the asyncio loop's exception handler
(scheduled callbacks). All three write a traceback to the kernel's ``stderr``, which the
kernel forwards to the browser. :func:`report_callback_errors` routes them to a function of
the app (the dashboard's message area) as one plain sentence, and writes the full traceback
to the kernel process's own stderr, i.e. the server's log, for the lecturer.

Errors of notebook cells are not touched (Voila's ``show_tracebacks`` governs those).

:func:`page_query_string` gives the app the URL query of the page a preheated kernel was
handed to, as ``voila.utils.get_query_string`` does, without importing Voila's server stack
(Jupyter Server, nbconvert, JupyterLab Server, ...: ~45 MiB) into every student's kernel.
"""

from __future__ import annotations

import asyncio
import json
import logging
import os
import sys
import threading
import traceback
import weakref
from collections.abc import Callable

from ..adapters import ipykernel as ipk

__all__ = ["page_query_string", "report_callback_errors", "short_message"]

_sinks: list[weakref.ref] = []
_installed = False
_CALLBACK_MSGS = ("comm_msg", "comm_open", "comm_close")
_LOGGERS = ("Comm", "ipykernel.comm")


def short_message(exc: BaseException | type | None) -> str:
    """The sentence a student sees for an unexpected error (no traceback, no detail)."""
    name = exc.__name__ if isinstance(exc, type) else type(exc).__name__ if exc is not None else "error"
    if name == "MemoryError":
        return (
            "This session ran out of memory (each session on the server has a limit). "
            "The last good values are kept; reload the page to start afresh."
        )
    return (
        f"Something went wrong in the app ({name}). The last good values are kept; "
        "if the app stops answering, reload the page."
    )


def report_callback_errors(on_error: Callable[[str], None]) -> None:
    """Show errors raised in widget callbacks as ``on_error(short_message)``.

    Call it from the app (the dashboard does); several apps in one kernel each get the
    message. Outside IPython (tests, scripts) nothing changes. ``on_error`` is held weakly.
    """
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with ipykernel
        return
    ip = get_ipython()
    if ip is None:
        return
    ref = weakref.WeakMethod(on_error) if hasattr(on_error, "__self__") else weakref.ref(on_error)
    _sinks.append(ref)
    _install(ip)


def _notify(exc: BaseException | type | None) -> None:
    """Tell every app. Deferred to the loop's next turn, after an update the failing callback
    may have scheduled (which would clear the message again)."""
    text = short_message(exc)
    try:
        asyncio.get_running_loop().call_soon(_deliver, text)
    except RuntimeError:
        _deliver(text)


def _deliver(text: str) -> None:
    alive = []
    for ref in _sinks:
        fn = ref()
        if fn is None:
            continue
        alive.append(ref)
        try:
            fn(text)
        except Exception:  # noqa: BLE001 - reporting must not raise
            _server_log("error while reporting an error:\n" + traceback.format_exc())
    _sinks[:] = alive


def _server_log(text: str) -> None:
    """Write to the kernel process's own stderr: the server's log, not the browser.

    ipykernel forwards what is written to file descriptor 2 to the browser as well; the copy
    of the original descriptor it keeps is written to directly.
    """
    data = f"[saucer_edu kernel] {text.rstrip()}\n".encode("utf8", "replace")
    fd = ipk.original_fd(sys.stderr)
    try:
        if fd is not None:
            os.write(fd, data)
        else:
            sys.__stderr__.buffer.write(data)
            sys.__stderr__.flush()
    except Exception:  # noqa: BLE001
        pass


def _in_callback(ip) -> bool:
    return ipk.parent_msg_type(ip) in _CALLBACK_MSGS


class _ToServerLog(logging.Handler):
    """Comm errors: full record to the server log, a short message to the app."""

    def emit(self, record: logging.LogRecord) -> None:
        try:
            _server_log(self.format(record))
        except Exception:  # noqa: BLE001
            pass
        if record.exc_info and record.levelno >= logging.ERROR:
            _notify(record.exc_info[1])


def _install(ip) -> None:
    global _installed
    if _installed:
        return
    _installed = True

    original = ip.showtraceback

    def showtraceback(exc_tuple=None, *args, **kwargs):
        if not _in_callback(ip):
            return original(exc_tuple, *args, **kwargs)
        etype, value, tb = exc_tuple or sys.exc_info()
        _server_log(
            "exception in a widget callback:\n" + "".join(traceback.format_exception(etype, value, tb))
        )
        _notify(value if value is not None else etype)
        return None

    ip.showtraceback = showtraceback

    handler = _ToServerLog()
    handler.setFormatter(logging.Formatter("%(name)s %(levelname)s: %(message)s"))
    for name in _LOGGERS:
        log = logging.getLogger(name)
        log.addHandler(handler)
        log.propagate = False  # else logging's last-resort handler prints to sys.stderr

    try:
        loop = asyncio.get_event_loop()
    except RuntimeError:  # pragma: no cover - a kernel always has a loop
        return

    def on_loop_error(loop, context) -> None:
        exc = context.get("exception")
        detail = (
            "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
            if exc
            else str(context.get("message", ""))
        )
        _server_log("exception in a scheduled callback:\n" + detail)
        _notify(exc)

    loop.set_exception_handler(on_loop_error)


def page_query_string() -> str:
    """The URL query string of the page this kernel serves ("" outside Voila).

    A preheated Voila kernel runs the app before any page asks for it; Voila tells it the
    page's request (``QUERY_STRING`` and the other CGI-style variables) over a websocket at
    ``<ws>://<ip>:<port><base>voila/query/<kernel id>`` once a page takes the kernel. Like
    ``voila.utils.get_query_string`` this waits for that message (in a thread: the kernel's
    own event loop is busy running the cell) and puts its variables into ``os.environ``.
    """
    if os.environ.get("VOILA_PREHEAT", "False") != "False":
        info = _request_info(_query_url())
        for key, value in info.items():
            if isinstance(key, str) and isinstance(value, str):
                os.environ[key] = value
    return os.environ.get("QUERY_STRING", "")


def _query_url() -> str:
    env = os.environ.get
    base = env("VOILA_WS_BASE_URL", env("VOILA_SERVER_URL", "/"))
    return (
        f"{env('VOILA_WS_PROTOCOL', 'ws')}://{env('VOILA_APP_IP', '127.0.0.1')}:"
        f"{env('VOILA_APP_PORT', '8866')}{base}voila/query/{env('VOILA_KERNEL_ID', '')}"
    )


def _request_info(url: str) -> dict:
    out: dict = {}

    async def receive() -> None:
        from websockets.asyncio.client import connect

        async with connect(url, open_timeout=5) as ws:
            text = await ws.recv()  # sent when a page request takes this kernel
        info = json.loads(text)
        if isinstance(info, dict):
            out.update(info)

    def run() -> None:
        try:
            asyncio.run(receive())
        except Exception as e:  # noqa: BLE001 - no link then, but the app still starts
            print(f"saucer_edu: no page request info from {url}: {e!r}", file=sys.stderr)

    t = threading.Thread(target=run, name="voila-query", daemon=True)
    t.start()
    t.join()
    return out
