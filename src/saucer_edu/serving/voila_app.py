"""The app's Voila: ``python -m saucer_edu.serving.voila_app NOTEBOOK`` (what ``saucer-edu app`` runs).

Voila itself, with the app's settings (``voila.json``), plus what a server open to a class
needs on the routes a browser can reach -- each a subclass of Voila's or Jupyter Server's
handler, put in place of it by :meth:`SaucerVoila.init_handlers`:

* ``voila/query/<kernel_id>`` (where a preheated kernel waits for its page's request info):
  :class:`~saucer_edu.serving.server.OncePerKernelRequestInfoHandler` -- only this server's
  pool kernels, one waiter per id, a closing socket removes only itself;
* the app page (:class:`AppPageHandler`): a kernel only for a top-level page load
  (``Sec-Fetch-Dest: document``; a foreign page's ``<img>``, ``<script>`` or ``fetch`` of the
  app gets 403 and no kernel), and every page gets the session cookie
  (:data:`~saucer_edu.serving.server.SESSION_COOKIE`, HttpOnly, SameSite=Lax) its kernel is
  tied to;
* ``api/kernels/<id>`` and ``voila/api/shutdown/<id>``: 404 unless the request has the cookie
  of the kernel's page (so does the kernel websocket, in
  :class:`~saucer_edu.serving.server.GuardedWebsocketConnection`);
* ``logout``: clears the cookies and goes back to the app (Jupyter Server's handler answered
  HTTP 500: Voila has no ``logout.html``).

Every finished request tells the kernel manager that the browser of its session cookie is
still there (:meth:`~saucer_edu.serving.server.CappedKernelManager.session_active`: a page
still loading its scripts keeps its kernel past the unconnected timeout).

And on the process: every request's headers must arrive within :attr:`SaucerVoila.header_timeout`
seconds (a slowloris connection is closed), the soft limit of open files is raised to the
hard limit and ZMQ's socket limit with it, and no log line can repeat without bound
(:class:`~saucer_edu.serving.server.RepeatFilter`). When the process is out of file
descriptors anyway, the server stops accepting connections for a moment
(:func:`add_guarded_accept_handler`) instead of failing on every turn of its event loop.
"""

from __future__ import annotations

import errno
import inspect
import logging
import resource
import socket
import time
from collections.abc import Callable

from jupyter_server.base.handlers import JupyterHandler
from jupyter_server.services.kernels.handlers import KernelHandler
from tornado import web
from tornado.httpserver import HTTPServer
from tornado.ioloop import IOLoop
from traitlets import Float
from voila.app import Voila
from voila.request_info_handler import RequestInfoSocketHandler
from voila.shutdown_kernel_handler import VoilaShutdownKernelHandler
from voila.tornado.handler import TornadoVoilaHandler

from ..adapters import tornado as tornado_internals
from .server import (
    SESSION_COOKIE,
    OncePerKernelRequestInfoHandler,
    ensure_session_cookie,
    install_log_filter,
    session_token,
)

__all__ = [
    "AcceptGuardedHTTPServer",
    "AppPageHandler",
    "SaucerVoila",
    "add_guarded_accept_handler",
    "is_top_level_page_load",
    "main",
]

#: What a browser sends as ``Sec-Fetch-Dest`` for a page of its own (a tab, a same-site frame).
PAGE_DESTS = frozenset({"document"})
REFUSED_TEXT = (
    "This address is the saucer app: open it as a page of its own "
    "(a link or the address bar), not inside another page."
)


def is_top_level_page_load(headers) -> bool:
    """Whether a request may be given a kernel: a browser's top-level page load
    (``Sec-Fetch-Dest: document``), a same-origin frame of the app, or a client that sends no
    fetch metadata (older browsers, scripts, the tests' client)."""
    dest = (headers.get("Sec-Fetch-Dest") or "").lower()
    if not dest or dest in PAGE_DESTS:
        return True
    return dest in ("iframe", "frame") and (headers.get("Sec-Fetch-Site") or "").lower() == "same-origin"


class _HandingKernelManager:
    """The kernel manager as a page handler sees it: a kernel taken for the page (preheated or
    started) is tied to the page's session cookie (``handed_to_page``)."""

    def __init__(self, km, token: str, handed: list[str]) -> None:
        self._km, self._token, self._handed = km, token, handed

    def __getattr__(self, name):
        return getattr(self._km, name)

    def _hand(self, kernel_id: str) -> None:
        self._handed.append(kernel_id)
        hand = getattr(self._km, "handed_to_page", None)
        if hand is not None:
            hand(kernel_id, self._token)

    async def get_rendered_notebook(self, *args, **kwargs):
        render_task, rendered, kernel_id = await self._km.get_rendered_notebook(*args, **kwargs)
        self._hand(kernel_id)
        return render_task, rendered, kernel_id

    async def start_kernel(self, *args, **kwargs):
        kernel_id = self._km.start_kernel(*args, **kwargs)
        if inspect.isawaitable(kernel_id):
            kernel_id = await kernel_id
        self._hand(kernel_id)
        return kernel_id


class AppPageHandler(TornadoVoilaHandler):
    """The app page: refused (403, no kernel) unless a top-level page load; sets the session cookie."""

    _session: str | None = None

    @property
    def kernel_manager(self):
        km = self.settings["kernel_manager"]
        if self._session is None:
            return km
        return _HandingKernelManager(km, self._session, self.__dict__.setdefault("_handed", []))

    def on_finish(self):
        km = self.settings["kernel_manager"]
        for kernel_id in self.__dict__.get("_handed", ()):
            delivered = getattr(km, "page_delivered", None)
            if delivered is not None:
                delivered(kernel_id)
        super().on_finish()

    async def get(self, path=None):
        if not is_top_level_page_load(self.request.headers):
            self.set_status(403)
            self.set_header("Content-Type", "text/plain; charset=utf-8")
            self.set_header("Cache-Control", "no-store")
            self.finish(REFUSED_TEXT)
            return
        self._session = ensure_session_cookie(self)
        await super().get(path)


def _kernel_id_of(handler: web.RequestHandler) -> str:
    return handler.path_kwargs.get("kernel_id") or (handler.path_args[0] if handler.path_args else "")


def _check_owner(handler: web.RequestHandler) -> None:
    owner_ok = getattr(handler.settings.get("kernel_manager"), "owner_ok", None)
    if owner_ok is not None and not owner_ok(_kernel_id_of(handler), session_token(handler)):
        raise web.HTTPError(404)


class OwnedKernelHandler(KernelHandler):
    """``api/kernels/<id>`` (model, DELETE) for the kernel's own page only; 404 otherwise."""

    async def prepare(self):
        await super().prepare()
        _check_owner(self)


class OwnedShutdownHandler(VoilaShutdownKernelHandler):
    """``voila/api/shutdown/<id>`` (the page's unload beacon) for the kernel's own page only."""

    async def prepare(self):
        await super().prepare()
        _check_owner(self)


class LogoutRedirectHandler(JupyterHandler):
    """``logout``: clears the login and session cookies and goes back to the app."""

    def get(self):
        self.identity_provider.clear_login_cookie(self)
        self.clear_cookie(SESSION_COOKIE, path=self.base_url or "/")
        self.redirect(self.base_url or "/")


#: ``accept()`` errors that mean "no descriptor or buffer for a new connection now"
RESOURCE_ERRNOS = frozenset({errno.EMFILE, errno.ENFILE, errno.ENOBUFS, errno.ENOMEM})


def add_guarded_accept_handler(
    sock: socket.socket,
    callback: Callable[[socket.socket, object], None],
    pause: float = 1.0,
    log: logging.Logger | None = None,
    log_every: float = 60.0,
) -> Callable[[], None]:
    """Tornado's :func:`tornado.netutil.add_accept_handler`, surviving a process out of file
    descriptors: returns the function that removes the handler, as Tornado's does.

    Tornado's handler lets the ``EMFILE`` of ``accept()`` escape; the connection stays in the
    listening socket's queue, the socket stays readable and the event loop calls the handler
    again at once: the server spun at 100 % CPU and logged the same traceback on every turn.
    Here such an error stops accepting for ``pause`` [s] (the waiting connections stay queued
    and are accepted once descriptors are free again) and is logged at most once per
    ``log_every`` [s], with the number of pauses since the last line.
    """
    io_loop = IOLoop.current()
    log = log or logging.getLogger("tornado.general")
    per_turn = tornado_internals.default_backlog()
    state = {"removed": False, "paused": False, "pauses": 0, "logged": -float("inf")}

    def resume() -> None:
        if state["removed"] or not state["paused"]:
            return
        state["paused"] = False
        io_loop.add_handler(sock, accept_handler, IOLoop.READ)

    def accept_handler(fd: socket.socket, events: int) -> None:
        for _ in range(per_turn):  # as many per turn as Tornado's own handler
            if state["removed"] or state["paused"]:
                return
            try:
                connection, address = sock.accept()
            except BlockingIOError:
                return
            except ConnectionAbortedError:
                continue
            except OSError as e:
                if e.errno not in RESOURCE_ERRNOS:
                    raise
                state["paused"] = True
                state["pauses"] += 1
                io_loop.remove_handler(sock)
                io_loop.call_later(pause, resume)
                now = time.monotonic()
                if now - state["logged"] >= log_every:
                    log.warning(
                        "Cannot accept connections: %s; not accepting for %g s (%d pauses "
                        "like this since the last such line)",
                        e.strerror or e,
                        pause,
                        state["pauses"],
                    )
                    state["logged"], state["pauses"] = now, 0
                return
            callback(connection, address)

    def remove_handler() -> None:
        if not state["paused"]:
            io_loop.remove_handler(sock)
        state["removed"] = True

    io_loop.add_handler(sock, accept_handler, IOLoop.READ)
    return remove_handler


class AcceptGuardedHTTPServer(HTTPServer):
    """Tornado's HTTP server with :func:`add_guarded_accept_handler` on its listening sockets
    (Tornado's own handler, and a log line saying why, if the installed Tornado lacks the
    internals :mod:`saucer_edu.adapters.tornado` needs)."""

    accept_pause = 1.0  #: [s] without accepting after an out-of-descriptors error

    def add_sockets(self, sockets) -> None:
        problems = tornado_internals.missing(self)
        if problems:
            logging.getLogger("tornado.general").warning(
                "Tornado %s: accept guard not used (%s)", tornado_internals.version(), "; ".join(problems)
            )
            super().add_sockets(sockets)
            return
        handle = tornado_internals.connection_handler(self)
        for sock in sockets:
            remove = add_guarded_accept_handler(sock, handle, pause=self.accept_pause)
            tornado_internals.register_listening_socket(self, sock, remove)


class SaucerVoila(Voila):
    """Voila with the app's handlers and limits (see the module docstring)."""

    header_timeout = Float(
        20.0,
        config=True,
        help="Seconds a connection may take to send a request's headers, and may stay idle "
        "between requests, before it is closed (a slowloris client holds no connection longer).",
    )

    def initialize(self, argv=None):
        _raise_open_files_limit()
        super().initialize(argv)
        install_log_filter(self.log)

    def init_settings(self):
        settings = super().init_settings()
        km = self.kernel_manager
        if hasattr(km, "tie_to_page"):
            km.tie_to_page = True
        context = getattr(km, "context", None)
        if context is not None:  # before any socket exists
            context.max_sockets = max(1024, _open_files_limit())  # ZMQ_MAX_SOCKETS
        settings["xsrf_cookie_kwargs"] = {"samesite": "Lax"}
        return settings

    def init_handlers(self):
        replace = {
            RequestInfoSocketHandler: OncePerKernelRequestInfoHandler,
            TornadoVoilaHandler: AppPageHandler,
            KernelHandler: OwnedKernelHandler,
            VoilaShutdownKernelHandler: OwnedShutdownHandler,
        }
        out = []
        for spec in super().init_handlers():
            spec = tuple(spec)
            cls = spec[1]
            if spec[0].rstrip("$").endswith("/logout"):
                cls = LogoutRedirectHandler
            out.append((spec[0], replace.get(cls, cls), *spec[2:]))
        return out

    def listen(self):
        app = self.app
        timeout = self.header_timeout

        def with_timeouts(
            port,
            address=None,
            *,
            family=socket.AF_UNSPEC,
            backlog=None,
            flags=None,
            reuse_port=False,
            **kwargs,
        ):
            # what tornado.web.Application.listen does, with the guarded accept handler
            kwargs.setdefault("idle_connection_timeout", timeout)
            server = AcceptGuardedHTTPServer(app, **kwargs)
            server.listen(
                port,
                address=address,
                family=family,
                backlog=tornado_internals.default_backlog() if backlog is None else backlog,
                flags=flags,
                reuse_port=reuse_port,
            )
            return server

        self.app.listen = with_timeouts
        # every finished request of a page's browser tells the kernel manager that the page
        # is still loading (see CappedKernelManager.session_active)
        log_request = self.app.log_request
        active = getattr(self.kernel_manager, "session_active", None)
        if active is not None:

            def log_and_note(handler: web.RequestHandler) -> None:
                active(session_token(handler))
                log_request(handler)

            self.app.log_request = log_and_note
        super().listen()


def _open_files_limit() -> int:
    return resource.getrlimit(resource.RLIMIT_NOFILE)[0]


def _raise_open_files_limit() -> None:
    """Soft limit of open files up to the hard limit (a systemd service starts at 1024)."""
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    want = hard if hard != resource.RLIM_INFINITY else max(soft, 65536)
    if want > soft:
        try:
            resource.setrlimit(resource.RLIMIT_NOFILE, (want, hard))
        except (ValueError, OSError):
            pass


main = SaucerVoila.launch_instance

if __name__ == "__main__":
    main()
