"""The Tornado internals the app's server relies on (``saucer_edu.adapters.tornado``) still
behave as the adapter expects. When one fails after an upgrade, its message names the
installed Tornado version and the internal that changed: adapt that one module (until then
the server keeps Tornado's own accept handler, without the guard against running out of
file descriptors)."""

from __future__ import annotations

import asyncio
import concurrent.futures
import socket

from tornado.httpserver import HTTPServer
from tornado.web import Application

from saucer_edu.adapters import tornado as internals
from saucer_edu.serving.voila_app import AcceptGuardedHTTPServer


def _run(coro):
    """``asyncio.run`` in a thread of its own (the tests' thread may run an event loop)."""
    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        return pool.submit(asyncio.run, asyncio.wait_for(coro, 120)).result(150)


VERSION = f"Tornado {internals.version()}"


def test_every_internal_is_there():
    problems = internals.missing(HTTPServer(Application()))
    assert not problems, f"{VERSION}: adapt saucer_edu/adapters/tornado.py:\n  " + "\n  ".join(problems)
    assert internals.default_backlog() > 0


def test_the_guarded_server_accepts_and_stop_closes_its_sockets_as_tornados_does():
    """A request answered through the guarded accept handler; ``stop()`` (which walks the
    registered sockets and handlers) closes the listening socket."""

    async def run() -> tuple[bytes, int]:
        server = AcceptGuardedHTTPServer(Application([]))
        sock = socket.socket()
        sock.bind(("127.0.0.1", 0))
        sock.listen(8)
        sock.setblocking(False)
        port = sock.getsockname()[1]
        server.add_sockets([sock])
        assert internals.missing(server) == [], VERSION
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(b"GET /nowhere HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
        status = await asyncio.wait_for(reader.readline(), 30)
        writer.close()
        server.stop()
        return status, sock.fileno()

    status, fd = _run(run())
    assert status.startswith(b"HTTP/1.1 404"), f"{VERSION}: {status!r}"
    assert fd == -1, f"{VERSION}: stop() left the listening socket open"


def test_a_server_without_the_internals_keeps_tornados_accept_handler(monkeypatch, caplog):
    """When the internals are gone, the server still serves (Tornado's own handler) and logs
    why the guard is not used."""
    monkeypatch.setattr(internals, "missing", lambda server=None: ["TCPServer._handle_connection is gone"])

    async def run() -> bytes:
        server = AcceptGuardedHTTPServer(Application([]))
        sock = socket.socket()
        sock.bind(("127.0.0.1", 0))
        sock.listen(8)
        sock.setblocking(False)
        server.add_sockets([sock])
        reader, writer = await asyncio.open_connection("127.0.0.1", sock.getsockname()[1])
        writer.write(b"GET / HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
        status = await asyncio.wait_for(reader.readline(), 30)
        writer.close()
        server.stop()
        return status

    with caplog.at_level("WARNING", logger="tornado.general"):
        assert _run(run()).startswith(b"HTTP/1.1 404")
    assert "accept guard not used (TCPServer._handle_connection is gone)" in caplog.text
