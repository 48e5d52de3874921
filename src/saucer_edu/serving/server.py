"""Server side of serving the app to a class: runs inside the Voila (or Jupyter Server) process.

Named in ``voila.json`` at the repository root, so ``bash run.sh app`` uses both:

``CappedKernelManager``
    Voila's kernel manager with a cap on the kernels of one server
    (``CappedKernelManager.max_kernels``, the preheated pool included). A page asked for when
    the server is full gets HTTP 503 and the template's ``503.html`` page ("the app is full,
    try again", retrying by itself) instead of a kernel. When a kernel ends (tab closed,
    culled, killed) the preheated pool is refilled.

``LeanKernelManager``
    Starts the Python kernels as :mod:`saucer_edu.serving.lean_kernel` (no debugger, fewer
    malloc arenas, no history file): the same ipykernel, ~10 MiB less memory per student.
    Set as ``CappedKernelManager.kernel_manager_class``.

``GuardedWebsocketConnection``
    The kernel websocket connection with three guards for untrusted clients:

    * frames whose binary framing is malformed (offset tables of absurd length, offsets
      outside the frame) are dropped before Jupyter Server parses them -- a single crafted
      frame would otherwise keep the server's only thread busy for hours;
    * with the default (legacy) websocket protocol, binary messages from the kernel (the
      view's arrays) bypass Voila's v1-only header parser, which otherwise loops on them;
    * ``stderr`` output of the kernel (where Python writes tracebacks of widget callbacks)
      and ``execute_input`` (cell sources) are not sent to the browser when
      ``MappingKernelManager.allow_tracebacks`` is false; they go to the server log.

``XsrfCookieIdentityProvider``
    Jupyter Server's identity provider (anonymous users when the server has no token) that
    also gives every app page the ``_xsrf`` cookie. Voila 0.5's preheated pages are rendered
    before anyone asks for them, so nothing in the request reads the XSRF token and Tornado
    never sets the cookie; the page's unload beacon (``POST voila/api/shutdown/<kernel>``,
    which sends the cookie's value as the form field ``_xsrf``) was then refused with 403 and
    every closed tab kept its kernel. With this provider XSRF checking stays on for the whole
    server (no ``disable_check_xsrf``): a POST, PUT, PATCH or DELETE whose ``_xsrf`` field,
    query argument or ``X-XSRFToken`` header does not equal the ``_xsrf`` cookie is refused,
    as is one from a foreign ``Origin``. Set as ``Voila.identity_provider_class``.
"""

from __future__ import annotations

import asyncio
import struct
import time
import weakref
from functools import partial

from jupyter_server.auth.identity import PasswordIdentityProvider, User
from jupyter_server.services.kernels.connection.channels import ZMQChannelsWebsocketConnection
from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager, ServerKernelManager
from tornado import web
from tornado.websocket import WebSocketHandler
from traitlets import Bool, Float, Integer

from .lean_kernel import NO_WIDGET_BUSY

__all__ = ["CappedKernelManager", "GuardedWebsocketConnection", "LeanKernelManager",
           "XsrfCookieIdentityProvider", "frame_is_sane", "lean_kernel_cmd"]

LAUNCHER = "ipykernel_launcher"
LEAN_LAUNCHER = "saucer_edu.serving.lean_kernel"


class LeanKernelManager(ServerKernelManager):
    """Starts ``python -m ipykernel_launcher`` kernels as ``python -m
    saucer_edu.serving.lean_kernel`` (see that module); other kernels unchanged."""

    lean = Bool(True, config=True, help="Start Python kernels without debugger and history.")
    widget_busy = Bool(True, config=True, help=(
        "Publish the busy status before a widget message (JupyterLab then shows a busy kernel "
        "while a widget's callback runs). The app's settings turn it off: an app page shows no "
        "kernel status, and it is one message in four of a slider move."))

    def format_kernel_cmd(self, extra_arguments: list[str] | None = None) -> list[str]:
        cmd = super().format_kernel_cmd(extra_arguments)
        return lean_kernel_cmd(cmd, widget_busy=self.widget_busy) if self.lean else cmd


def lean_kernel_cmd(cmd: list[str], widget_busy: bool = True) -> list[str]:
    """The command line of a lean kernel for the command line ``cmd`` of a kernel spec
    (unchanged unless it is ``python -m ipykernel_launcher ...``); ``widget_busy=False``
    adds the lean kernel's ``--no-widget-busy``."""
    if cmd[1:3] == ["-m", LAUNCHER]:
        return [cmd[0], "-m", LEAN_LAUNCHER, *cmd[3:], "--HistoryManager.enabled=False",
                *([] if widget_busy else [NO_WIDGET_BUSY])]
    return list(cmd)


class XsrfCookieIdentityProvider(PasswordIdentityProvider):
    """The default identity provider of Voila, plus the ``_xsrf`` cookie on every app page.

    Tornado sets the cookie (a random token, not ``HttpOnly``, so the page's script can read
    it) only when the request has none and only when the handler reads its token; this
    provider reads it for ``GET`` requests of the page handler (never for static files, whose
    responses are cached). Everything else -- who the user is, the login cookie -- is
    :class:`jupyter_server.auth.identity.PasswordIdentityProvider`'s.
    """

    async def get_user(self, handler: web.RequestHandler) -> User | None:  # type: ignore[override]
        user = super().get_user(handler)
        if not isinstance(user, User) and user is not None:
            user = await user
        if handler.request.method == "GET" and _is_page_handler(handler):
            handler.current_user = user  # as Jupyter Server's prepare() sets it right after this
            handler.xsrf_token  # noqa: B018 - the property sets the cookie when it is missing
        return user


def _is_page_handler(handler: web.RequestHandler) -> bool:
    """Whether ``handler`` serves a Voila notebook page (standalone or server extension)."""
    try:
        from voila.handler import VoilaHandler
    except ImportError:  # pragma: no cover - Voila is a dependency of the app
        return False
    return isinstance(handler, VoilaHandler)


V1 = "v1.kernel.websocket.jupyter.org"
MAX_PARTS = 64  #: most parts (header, content, buffers ...) of one websocket frame


class CappedKernelManager(AsyncMappingKernelManager):
    """A kernel manager that runs at most ``max_kernels`` kernels and then answers 503."""

    max_kernels = Integer(
        0, config=True,
        help="Most kernels (student sessions plus the preheated pool) this server runs at once; "
             "0 means no cap. A page asked for beyond it gets the 'server full' page (HTTP 503).")
    full_wait = Float(
        3.0, config=True,
        help="Seconds a page request waits for a free kernel slot before the 'server full' page "
             "(covers a reload, whose old kernel is still shutting down).")
    unconnected_timeout = Float(
        120.0, config=True,
        help="Seconds a kernel given to a page may wait for the page's websocket before it is "
             "shut down at the next culling pass (page loads without JavaScript -- scripts, link "
             "previews, crawlers -- would otherwise hold a kernel until the idle culler); 0: never.")

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self._reserved: set[str] = set()
        self._started_at: dict[str, float] = {}
        self._connected_once: set[str] = set()
        self._refill_scheduled = False
        self._stopping = False
        self.refused = 0  #: page requests answered with the "server full" page

    # ------------------------------------------------------------------ counting
    def kernel_count(self) -> int:
        """Kernels running or starting (the preheated pool included)."""
        return len(set(self._kernels) | set(self._pending_kernels) | self._reserved)

    async def start_kernel(self, *args, kernel_id: str | None = None, **kwargs):
        if kernel_id is not None and kernel_id in self:
            return await super().start_kernel(*args, kernel_id=kernel_id, **kwargs)
        if self.max_kernels > 0:
            pool_refill = (kwargs.get("env") or {}).get("VOILA_PREHEAT") == "True"
            end = time.monotonic() + (0.0 if pool_refill else self.full_wait)
            while self.kernel_count() >= self.max_kernels:
                if time.monotonic() >= end:
                    if not pool_refill:
                        self.refused += 1
                    self.log.warning("Server full: %d kernels running (max_kernels=%d); %s",
                                     self.kernel_count(), self.max_kernels,
                                     "pool not refilled" if pool_refill else "answered 503")
                    raise web.HTTPError(
                        503, "Try again in a minute.",
                        reason="The app is full right now")
                await asyncio.sleep(0.2)
        kid = kernel_id or self.new_kernel_id(**kwargs)
        self._reserved.add(kid)  # counted from now on, before the kernel process exists
        try:
            kid = await super().start_kernel(*args, kernel_id=kid, **kwargs)
            self._started_at[kid] = time.monotonic()
            return kid
        finally:
            self._reserved.discard(kid)

    def connected(self, kernel_id: str) -> None:
        """A websocket connected to ``kernel_id`` (called by :class:`GuardedWebsocketConnection`)."""
        self._connected_once.add(kernel_id)

    async def cull_kernel_if_idle(self, kernel_id):
        # Voila's subclass returns before this for the kernels of its preheated pool
        started = self._started_at.get(kernel_id)
        if (self.unconnected_timeout > 0 and started is not None and kernel_id not in self._connected_once
                and time.monotonic() - started > self.unconnected_timeout and kernel_id in self):
            self.log.warning("Shutting down kernel %s: no page connected to it within %g s",
                             kernel_id, self.unconnected_timeout)
            await self.shutdown_kernel(kernel_id)
            return None
        return await super().cull_kernel_if_idle(kernel_id)

    # ------------------------------------------------------------------ pool upkeep
    async def shutdown_all(self, *args, **kwargs):
        self._stopping = True  # the server is stopping: no refill of the pool
        return await super().shutdown_all(*args, **kwargs)

    async def shutdown_kernel(self, kernel_id, *args, **kwargs):
        GuardedWebsocketConnection.kernel_ended(kernel_id)  # the page shows "session ended"
        try:
            return await super().shutdown_kernel(kernel_id, *args, **kwargs)
        finally:
            self._kernel_gone()

    def remove_kernel(self, kernel_id):
        km = super().remove_kernel(kernel_id)  # also called for a kernel that died
        self._started_at.pop(kernel_id, None)
        self._connected_once.discard(kernel_id)
        self._kernel_gone()
        return km

    def _kernel_gone(self) -> None:
        if self._refill_scheduled or self._stopping:
            return
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            return
        self._refill_scheduled = True
        loop.call_soon(self._refill)

    def _refill(self) -> None:
        """Drop pool entries that failed at the cap or whose kernel is gone, then refill
        Voila's preheated pool (a no-op without preheating)."""
        self._refill_scheduled = False
        pools = getattr(self, "_pools", None)
        if self._stopping:
            return
        if not pools or not hasattr(self, "fill_if_needed"):
            return
        for name, pool in list(pools.items()):
            keep = []
            for task in pool:
                if task.done():
                    if task.cancelled() or task.exception() is not None:
                        continue
                    if task.result().get("kernel_id") not in self:
                        continue
                keep.append(task)
            pool[:] = keep
            try:
                self.fill_if_needed(delay=0, notebook_name=name)
            except Exception:  # noqa: BLE001 - upkeep must never break a shutdown
                self.log.exception("could not refill the kernel pool of %s", name)


def frame_is_sane(frame: bytes, v1: bool) -> bool:
    """Whether a binary websocket frame from a client has a plausible offset table.

    Jupyter Server trusts the table: a frame announcing 2**60 parts keeps it looping.
    """
    n_len, fmt = (8, "<Q") if v1 else (4, "!I")
    if len(frame) < n_len:
        return False
    (n,) = struct.unpack(fmt, frame[:n_len])
    if not 1 <= n <= MAX_PARTS or len(frame) < n_len * (n + 1):
        return False
    offsets = struct.unpack(("<" if v1 else "!") + ("Q" if v1 else "I") * n,
                            frame[n_len:n_len * (n + 1)])
    if v1 and n < 3:
        return False
    return all(a <= b for a, b in zip(offsets, offsets[1:], strict=False)) \
        and offsets[-1] <= len(frame) \
        and offsets[0] >= n_len * (n + 1)


class GuardedWebsocketConnection(ZMQChannelsWebsocketConnection):
    """Kernel websocket connection that drops malformed frames and keeps tracebacks away."""

    _live: weakref.WeakSet = weakref.WeakSet()

    @classmethod
    def kernel_ended(cls, kernel_id: str) -> None:
        """Tell the pages of ``kernel_id`` that it is being shut down (culled, server stopping):
        a ``dead`` status, as when the kernel process dies. Without it a culled kernel's page
        keeps an open websocket to nothing and shows no sign of it."""
        for conn in list(cls._live):
            if conn.kernel_id == kernel_id:
                try:
                    conn._send_status_message("dead")
                except Exception:  # noqa: BLE001 - the socket may be closing already
                    pass

    @property
    def write_message(self):
        handler = self.websocket_handler
        if self.subprotocol == V1:
            return handler.write_message
        # Voila's handler parses every binary message as v1 (wrongly, and without bounds)
        # to filter execute_input; that filter is done in handle_outgoing_message instead.
        return partial(WebSocketHandler.write_message, handler)

    def connect(self):
        GuardedWebsocketConnection._live.add(self)
        mark = getattr(self.multi_kernel_manager, "connected", None)
        if mark is not None:
            mark(self.kernel_id)
        # TCP_NODELAY: a change sends several frames at once (view, charts, readouts); with
        # Nagle's algorithm a frame that follows a large one waits for the browser's delayed
        # acknowledgement (15 ms measured between the view's and the charts' frames)
        try:
            self.websocket_handler.set_nodelay(True)
        except (AssertionError, AttributeError, OSError):  # socket already gone
            pass
        return super().connect()

    def handle_incoming_message(self, incoming_msg) -> None:
        if isinstance(incoming_msg, bytes) and not frame_is_sane(incoming_msg, self.subprotocol == V1):
            self.log.warning("Dropped a malformed binary frame (%d bytes) for kernel %s",
                             len(incoming_msg), self.kernel_id)
            return None
        return super().handle_incoming_message(incoming_msg)

    def handle_outgoing_message(self, stream, outgoing_msg) -> None:
        channel = stream if isinstance(stream, str) else getattr(stream, "channel", None)
        if channel == "iopub" and not self.multi_kernel_manager.allow_tracebacks:
            try:
                _, parts = self.session.feed_identities(outgoing_msg)
                header = parts[1] if isinstance(parts[1], bytes) else bytes(parts[1])
                # most messages are widget updates: parse the header only when it may name
                # one of the two types that are held back
                held = b"execute_input" in header or b"stream" in header
                msg_type = self.session.unpack(header).get("msg_type") if held else ""
                if msg_type == "execute_input":
                    return None
                if msg_type == "stream":
                    content = self.session.unpack(parts[4])
                    if content.get("name") == "stderr":
                        self.log.info("kernel %s stderr (not sent to the browser): %s",
                                      self.kernel_id, str(content.get("text", ""))[:4000].rstrip())
                        return None
            except Exception:  # noqa: BLE001 - let the parent class deal with odd messages
                pass
        return super().handle_outgoing_message(stream, outgoing_msg)
