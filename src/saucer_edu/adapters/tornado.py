"""Tornado's private internals, in one place (tested against Tornado 6.5 and 6.6).

The app's server (:mod:`saucer_edu.serving.voila_app`) puts an accept handler of its own on
its listening sockets, one that survives a process out of file descriptors
(:func:`~saucer_edu.serving.voila_app.add_guarded_accept_handler`). Tornado has no public API
for that; it needs:

* how many connections Tornado's own handler accepts per turn of the event loop, also the
  listening backlog of ``Application.listen`` (:func:`default_backlog`;
  ``tornado.netutil._DEFAULT_BACKLOG``);
* to register a listening socket and the function that removes its handler with an
  ``HTTPServer``, as ``TCPServer.add_sockets`` does, so that ``stop()`` closes both
  (:func:`register_listening_socket`; ``TCPServer._sockets``, ``TCPServer._handlers``);
* the server's handler of an accepted connection (:func:`connection_handler`;
  ``TCPServer._handle_connection``).

:func:`missing` lists what the installed Tornado lacks of these; the server then keeps
Tornado's own accept handler (and logs why). ``tests/adapters/test_tornado.py`` checks each
of them against the installed version and names that version when one has changed.
"""

from __future__ import annotations

import socket
from collections.abc import Callable

import tornado
from tornado import netutil
from tornado.tcpserver import TCPServer

__all__ = [
    "connection_handler",
    "default_backlog",
    "missing",
    "register_listening_socket",
    "version",
]

#: what Tornado's listen uses when its private constant is gone (its value since 4.x)
FALLBACK_BACKLOG = 128


def version() -> str:
    """The installed Tornado version (what a failing adapter test names)."""
    return str(tornado.version)


def missing(server: TCPServer | None = None) -> list[str]:
    """What the installed Tornado lacks of the internals this module uses, one line each
    (empty when all is there); ``server``: an instance to check the attributes its
    ``__init__`` sets (``_sockets``, ``_handlers``)."""
    out = []
    if not isinstance(getattr(netutil, "_DEFAULT_BACKLOG", None), int):
        out.append("tornado.netutil._DEFAULT_BACKLOG is not an int")
    if not callable(getattr(TCPServer, "_handle_connection", None)):
        out.append("TCPServer._handle_connection is not a method")
    if server is not None:
        for name in ("_sockets", "_handlers"):
            if not isinstance(getattr(server, name, None), dict):
                out.append(f"TCPServer instances have no dict {name}")
    return out


def default_backlog() -> int:
    """Tornado's listening backlog and accepts per turn [connections]."""
    value = getattr(netutil, "_DEFAULT_BACKLOG", FALLBACK_BACKLOG)
    return value if isinstance(value, int) and value > 0 else FALLBACK_BACKLOG


def register_listening_socket(
    server: TCPServer, sock: socket.socket, remove_handler: Callable[[], None]
) -> None:
    """Record ``sock`` and the function that removes its accept handler with ``server``, as
    ``TCPServer.add_sockets`` does: ``server.stop()`` then removes the handler and closes the
    socket."""
    server._sockets[sock.fileno()] = sock
    server._handlers[sock.fileno()] = remove_handler


def connection_handler(server: TCPServer) -> Callable[[socket.socket, object], None]:
    """The function ``server`` handles an accepted ``(connection, address)`` with."""
    return server._handle_connection
