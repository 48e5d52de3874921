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
import hmac
import json
import logging
import os
import re
import secrets
import struct
import threading
import time
import tracemalloc
import weakref
from datetime import datetime, timezone
from functools import partial

from jupyter_server.auth.identity import PasswordIdentityProvider, User
from jupyter_server.services.kernels.connection.base import serialize_msg_to_ws_v1
from jupyter_server.services.kernels.connection.channels import ZMQChannelsWebsocketConnection
from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager, ServerKernelManager
from tornado import web
from tornado.ioloop import PeriodicCallback
from tornado.websocket import WebSocketHandler
from traitlets import Bool, Float, Integer
from voila.request_info_handler import RequestInfoSocketHandler

from ..adapters import jupyter_server as server_internals
from ..adapters import voila as voila_internals
from .lean_kernel import IPYKERNEL_PATCHES, MEMORY_LIMIT, NO_WIDGET_BUSY

__all__ = [
    "CappedKernelManager",
    "GuardedWebsocketConnection",
    "LeanKernelManager",
    "OUT_OF_MEMORY",
    "OncePerKernelRequestInfoHandler",
    "RepeatFilter",
    "SESSION_COOKIE",
    "XsrfCookieIdentityProvider",
    "frame_is_sane",
    "lean_kernel_cmd",
    "resident_bytes",
    "session_token",
]

#: Environment variable naming a folder: the server process then traces its allocations
#: (:mod:`tracemalloc`, 10 frames) and writes a snapshot there every
#: ``SAUCER_TRACEMALLOC_EVERY`` seconds (default 300), for finding growth in long runs.
TRACEMALLOC_ENV = "SAUCER_TRACEMALLOC"


def _start_tracemalloc(folder: str, every: float) -> None:
    """Trace allocations and dump a snapshot to ``folder`` every ``every`` [s] (a daemon thread)."""
    os.makedirs(folder, exist_ok=True)
    tracemalloc.start(10)
    t0 = time.monotonic()

    def dump() -> None:
        k = 0
        while True:
            time.sleep(every)
            k += 1
            path = os.path.join(folder, f"server-{k:04d}-{time.monotonic() - t0:.0f}s.tracemalloc")
            tracemalloc.take_snapshot().dump(path)

    threading.Thread(target=dump, name="tracemalloc-dump", daemon=True).start()


if os.environ.get(TRACEMALLOC_ENV) and not tracemalloc.is_tracing():
    _start_tracemalloc(os.environ[TRACEMALLOC_ENV], float(os.environ.get("SAUCER_TRACEMALLOC_EVERY", "300")))

#: The reason in the ``dead`` status a page gets when its kernel was stopped for its memory
#: (``LeanKernelManager.memory_resident_limit``); the page then says the session ran out of memory.
OUT_OF_MEMORY = "out-of-memory"


def resident_bytes(pid: int) -> int | None:
    """Resident memory of process ``pid`` [B] (``/proc/<pid>/statm``; psutil elsewhere), or
    ``None`` when it cannot be read (the process has ended)."""
    try:
        with open(f"/proc/{int(pid)}/statm", "rb") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        pass
    try:
        import psutil

        return int(psutil.Process(pid).memory_info().rss)
    except Exception:  # noqa: BLE001 - gone, or no psutil
        return None


LAUNCHER = "ipykernel_launcher"
LEAN_LAUNCHER = "saucer_edu.serving.lean_kernel"


class LeanKernelManager(ServerKernelManager):
    """Starts ``python -m ipykernel_launcher`` kernels as ``python -m
    saucer_edu.serving.lean_kernel`` (see that module); other kernels unchanged."""

    lean = Bool(True, config=True, help="Start Python kernels without debugger and history.")
    widget_busy = Bool(
        True,
        config=True,
        help=(
            "Publish the busy status before a widget message (JupyterLab then shows a busy kernel "
            "while a widget's callback runs). The app's settings turn it off: an app page shows no "
            "kernel status, and it is one message in four of a slider move."
        ),
    )

    memory_limit = Integer(
        1024,
        config=True,
        help="Address space of each kernel [MiB] (RLIMIT_AS); 0: no limit. The app needs about "
        "500 MiB of address space (90 MiB resident), so 1024 leaves ~500 MiB to compute "
        "with; beyond it an allocation fails with MemoryError and the app says the session "
        "ran out of memory, instead of one page taking the server's memory.",
    )

    memory_resident_limit = Integer(
        512,
        config=True,
        help="Resident memory of each kernel [MiB], checked every memory_check_interval seconds: "
        "a kernel beyond it is shut down and its page says the session ran out of memory (its "
        "address space, memory_limit, must stay larger: the app needs ~500 MiB of address space "
        "but only ~90 MiB resident); 0: no limit.",
    )
    memory_check_interval = Float(
        1.0, config=True, help="Seconds between two checks of a kernel's resident memory."
    )

    ipykernel_patches = Bool(
        False,
        config=True,
        help=(
            "Opt in to two tunings of ipykernel's internals (saucer_edu.adapters.ipykernel): the "
            "messages of one step of the kernel's loop wake its IOPub thread once or twice instead "
            "of once each, and output streams with nothing to send are not flushed. They pay on a "
            "class server, where many kernels share few cores (the app's settings turn them on); "
            "a kernel whose ipykernel changed those internals runs without them and says so in the log."
        ),
    )

    _memory_watch: PeriodicCallback | None = None

    # the kernel's memory is watched while its restarter (the watch for a dead process) runs:
    # from its start to its shutdown
    def start_restarter(self) -> None:
        super().start_restarter()
        if self.memory_resident_limit > 0 and self._memory_watch is None and self.has_kernel:
            self._memory_watch = PeriodicCallback(self._check_memory, 1000 * self.memory_check_interval)
            self._memory_watch.start()

    def stop_restarter(self) -> None:
        if self._memory_watch is not None:
            self._memory_watch.stop()
            self._memory_watch = None
        super().stop_restarter()

    def _kernel_pid(self) -> int | None:
        prov = self.provisioner
        pid = getattr(prov, "pid", None) or getattr(getattr(prov, "process", None), "pid", None)
        return int(pid) if pid else None

    def _check_memory(self) -> None:
        """Shut the kernel down if its resident memory is beyond :attr:`memory_resident_limit`."""
        pid = self._kernel_pid()
        rss = resident_bytes(pid) if pid else None
        if rss is None or rss <= self.memory_resident_limit * 2**20:
            return
        self.stop_restarter()  # once
        kernel_id = self.kernel_id
        self.log.warning(
            "Kernel %s: %.0f MiB resident, beyond memory_resident_limit=%d MiB: shut down",
            kernel_id,
            rss / 2**20,
            self.memory_resident_limit,
        )
        GuardedWebsocketConnection.end_reasons[kernel_id] = OUT_OF_MEMORY
        GuardedWebsocketConnection.kernel_ended(kernel_id)  # its page says why, at once
        mkm = self.parent
        if mkm is not None and hasattr(mkm, "shutdown_kernel") and kernel_id in mkm:
            task = asyncio.ensure_future(mkm.shutdown_kernel(kernel_id, now=True))
        else:
            task = asyncio.ensure_future(self.shutdown_kernel(now=True))
        task.add_done_callback(lambda _: GuardedWebsocketConnection.end_reasons.pop(kernel_id, None))

    def format_kernel_cmd(self, extra_arguments: list[str] | None = None) -> list[str]:
        cmd = super().format_kernel_cmd(extra_arguments)
        return (
            lean_kernel_cmd(
                cmd,
                widget_busy=self.widget_busy,
                memory_limit=self.memory_limit,
                ipykernel_patches=self.ipykernel_patches,
            )
            if self.lean
            else cmd
        )


def lean_kernel_cmd(
    cmd: list[str], widget_busy: bool = True, memory_limit: int = 0, ipykernel_patches: bool = False
) -> list[str]:
    """The command line of a lean kernel for the command line ``cmd`` of a kernel spec
    (unchanged unless it is ``python -m ipykernel_launcher ...``); ``widget_busy=False``
    adds the lean kernel's ``--no-widget-busy``, ``memory_limit`` [MiB] its address-space
    limit, ``ipykernel_patches`` its ``--ipykernel-patches``."""
    if cmd[1:3] == ["-m", LAUNCHER]:
        return [
            cmd[0],
            "-m",
            LEAN_LAUNCHER,
            *cmd[3:],
            "--HistoryManager.enabled=False",
            *([] if widget_busy else [NO_WIDGET_BUSY]),
            *([IPYKERNEL_PATCHES] if ipykernel_patches else []),
            *([f"{MEMORY_LIMIT}{int(memory_limit)}"] if memory_limit > 0 else []),
        ]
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

#: The cookie that ties a kernel to the page it was handed to (HttpOnly, SameSite=Lax).
SESSION_COOKIE = "saucer_session"
_TOKEN_RE = re.compile(r"[A-Za-z0-9_-]{32,64}")


def session_token(handler: web.RequestHandler) -> str | None:
    """The request's session cookie, if it has one of the right shape."""
    value = handler.get_cookie(SESSION_COOKIE)
    return value if value and _TOKEN_RE.fullmatch(value) else None


def ensure_session_cookie(handler: web.RequestHandler) -> str:
    """The request's session token, set as a new cookie first if it has none (``Secure`` when
    the request came over https)."""
    token = session_token(handler)
    if token is None:
        token = secrets.token_urlsafe(32)
        handler.set_cookie(
            SESSION_COOKIE,
            token,
            path=handler.settings.get("base_url", "/") or "/",
            httponly=True,
            samesite="Lax",
            secure=handler.request.protocol == "https",
        )
    return token


class RepeatFilter(logging.Filter):
    """Let at most ``burst`` records of one kind (logger, level, message template, exception
    type) through per ``window`` seconds; then one line says how many were left out.

    No line the server writes can then repeat without bound: a browser sending ten thousand
    bad messages, or the accept loop failing on every turn when the process is out of file
    descriptors, adds a few lines a minute to the log, not gigabytes.
    """

    def __init__(self, burst: int = 20, window: float = 60.0, kinds: int = 4096) -> None:
        super().__init__()
        self.burst, self.window, self.kinds = burst, window, kinds
        self._seen: dict[tuple, list] = {}  # kind -> [window start, count]
        self.suppressed = 0  #: records left out so far

    def filter(self, record: logging.LogRecord) -> bool:
        exc = record.exc_info[0].__name__ if record.exc_info and record.exc_info[0] else ""
        kind = (record.name, record.levelno, str(record.msg)[:200], exc)
        now = time.monotonic()
        entry = self._seen.get(kind)
        if entry is None or now - entry[0] >= self.window:
            left_out = entry[1] - self.burst if entry is not None and entry[1] > self.burst else 0
            if len(self._seen) >= self.kinds:
                self._seen.clear()
            self._seen[kind] = [now, 1]
            if left_out:
                record.msg = f"{record.msg} [{left_out} more like this left out in {self.window:g} s]"
            return True
        entry[1] += 1
        if entry[1] <= self.burst:
            return True
        self.suppressed += 1
        return False


_log_filter = RepeatFilter()


def install_log_filter(*loggers: logging.Logger) -> RepeatFilter:
    """Put the server's :class:`RepeatFilter` on the handlers of ``loggers`` and of the root,
    ``tornado`` and ``asyncio`` loggers (idempotent)."""
    seen = set()
    if logging.lastResort is not None and _log_filter not in logging.lastResort.filters:
        # records of a logger without handlers anywhere (asyncio's "Exception in callback"
        # when nothing configured the root logger) go to this one
        logging.lastResort.addFilter(_log_filter)
    for lg in (
        *loggers,
        logging.getLogger(),
        logging.getLogger("tornado"),
        logging.getLogger("tornado.application"),
        logging.getLogger("tornado.general"),
        logging.getLogger("tornado.access"),
        logging.getLogger("asyncio"),
    ):
        for h in lg.handlers:
            if id(h) not in seen and _log_filter not in h.filters:
                h.addFilter(_log_filter)
            seen.add(id(h))
    return _log_filter


class OncePerKernelRequestInfoHandler(RequestInfoSocketHandler):
    """Voila's ``voila/query/<kernel_id>`` websocket, where a preheated kernel waits for the
    request info of the page it is handed to, made safe for an open server.

    Voila's handler accepts any id, keeps the newest socket per id and, when a socket that is
    no longer registered closes, deletes *another* id's waiter (the last one in its table): two
    sockets to one random id, closed in turn, unregistered the pool kernel's waiter and the next
    student's page hung. Here only a running kernel of this server's preheated pool whose info
    has not been delivered may connect, one socket per id (others get 404 before the upgrade);
    a closing socket removes only its own registration; once the info is written the socket is
    closed after :attr:`answered_timeout` seconds should the kernel keep it open.
    """

    answered_timeout = 10.0  #: [s]

    def _manager(self):
        return self.settings.get("kernel_manager")

    async def get(self, *args, **kwargs):
        kernel_id = kwargs.get("kernel_id") or (args[0] if args else "")
        allowed = getattr(self._manager(), "request_info_allowed", None)
        if allowed is None or not allowed(kernel_id) or kernel_id in voila_internals.request_info_waiters():
            raise web.HTTPError(404)
        return await super().get(*args, **kwargs)

    def open(self, kernel_id: str) -> None:
        self._kernel_id = kernel_id
        if kernel_id in voila_internals.request_info_waiters():  # raced in after the check in get()
            self.close(1008, "one waiter per kernel")
            return
        voila_internals.request_info_waiters()[kernel_id] = self
        payload = voila_internals.request_info_cache().pop(kernel_id, None)
        if payload is not None:
            self.write_message(payload)
            return
        waiting = getattr(self._manager(), "request_info_waiting", None)
        if waiting is not None:
            waiting(kernel_id)

    def write_message(self, message, binary: bool = False):
        kernel_id = getattr(self, "_kernel_id", None)
        result = super().write_message(message, binary)
        mark = getattr(self._manager(), "request_info_sent", None)
        if kernel_id is not None and mark is not None:
            mark(kernel_id)
        asyncio.get_running_loop().call_later(self.answered_timeout, self.close)
        return result

    def on_close(self) -> None:
        kernel_id = getattr(self, "_kernel_id", None)
        if kernel_id is not None and voila_internals.request_info_waiters().get(kernel_id) is self:
            del voila_internals.request_info_waiters()[kernel_id]

    @classmethod
    def kernel_gone(cls, kernel_id: str) -> None:
        """Forget the waiter and the undelivered info of a kernel that ended."""
        voila_internals.request_info_cache().pop(kernel_id, None)
        waiter = voila_internals.request_info_waiters().pop(kernel_id, None)
        if waiter is not None:
            try:
                waiter.close()
            except Exception:  # noqa: BLE001 - already closing
                pass


class CappedKernelManager(AsyncMappingKernelManager):
    """A kernel manager that runs at most ``max_kernels`` kernels and then answers 503."""

    max_kernels = Integer(
        0,
        config=True,
        help="Most kernels (student sessions plus the preheated pool) this server runs at once; "
        "0 means no cap. A page asked for beyond it gets the 'server full' page (HTTP 503).",
    )
    full_wait = Float(
        3.0,
        config=True,
        help="Seconds a page request waits for a free kernel slot before the 'server full' page "
        "(covers a reload, whose old kernel is still shutting down).",
    )
    unconnected_timeout = Float(
        120.0,
        config=True,
        help="Seconds a kernel given to a page may wait for the page's websocket before it is "
        "shut down at the next culling pass (page loads without JavaScript -- scripts, link "
        "previews, crawlers -- would otherwise hold a kernel until the idle culler); 0: never.",
    )

    tie_to_page = Bool(
        False,
        help="Tie each kernel to the session cookie of the page it was handed to: its websocket, "
        "its REST model and its shutdown then need that cookie (set by the app's own Voila, "
        ":class:`saucer_edu.serving.voila_app.SaucerVoila`; JupyterHub authenticates itself).",
    )

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self._reserved: set[str] = set()
        self._started_at: dict[str, float] = {}
        self._connected_once: set[str] = set()
        self._owner: dict[str, str] = {}  #: kernel id -> session token of its page
        self._preheated: set[str] = set()  #: kernels started for the preheated pool
        self._request_info_sent: set[str] = set()  #: pool kernels whose page info was delivered
        self._rendering: set[str] = set()  #: kernels handed to a page that is still being sent
        self._refill_scheduled = False
        self._stopping = False
        self._seen: dict[str, float] = {}  #: session token -> its last finished request [s]
        self._ready: set[str] = set()  #: pool kernels that have run the notebook
        self._pool_of: dict[str, str] = {}  #: pool kernel id -> its notebook
        self.refused = 0  #: page requests answered with the "server full" page
        if voila_internals.is_preheating(self) and "fill_if_needed" not in self.__dict__:
            # Voila's preheating subclass: watch each pool entry until its kernel is ready
            fill = self.fill_if_needed
            self.fill_if_needed = lambda *a, **kw: self._watch_pools(fill(*a, **kw))

    # ------------------------------------------------------------------ counting
    def kernel_count(self) -> int:
        """Kernels running or starting (the preheated pool included)."""
        return len(set(self.list_kernel_ids()) | server_internals.starting_kernel_ids(self) | self._reserved)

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
                    self.log.warning(
                        "Server full: %d kernels running (max_kernels=%d); %s",
                        self.kernel_count(),
                        self.max_kernels,
                        "pool not refilled" if pool_refill else "answered 503",
                    )
                    raise web.HTTPError(503, "Try again in a minute.", reason="The app is full right now")
                await asyncio.sleep(0.2)
        kid = kernel_id or self.new_kernel_id(**kwargs)
        self._reserved.add(kid)  # counted from now on, before the kernel process exists
        try:
            kid = await super().start_kernel(*args, kernel_id=kid, **kwargs)
            self._started_at[kid] = time.monotonic()
            if (kwargs.get("env") or {}).get("VOILA_PREHEAT") == "True":
                self._preheated.add(kid)
            return kid
        finally:
            self._reserved.discard(kid)

    def connected(self, kernel_id: str) -> None:
        """A websocket connected to ``kernel_id`` (called by :class:`GuardedWebsocketConnection`)."""
        self._connected_once.add(kernel_id)

    # ------------------------------------------------------------------ pool readiness
    def _watch_pools(self, result=None):
        """Give every pool entry not yet watched a callback that logs, once its kernel has run
        the notebook (or up to the cell that waits for its page's request), how many pool
        kernels are ready (``Kernel pool of NAME ready: N of M``):
        what a test or an operator waits for before the next page gets a preheated kernel at
        once. (Voila's own "is filled" line comes when the kernels have started, before they
        run the notebook, and also when a refill failed.)"""
        for name, pool in voila_internals.preheat_pools(self).items():
            for task in pool:
                if not getattr(task, "_saucer_watched", False):
                    task._saucer_watched = True
                    task.add_done_callback(partial(self._pool_entry_started, name))
        return result

    def _pool_entry_started(self, name: str, task: asyncio.Future) -> None:
        if task.cancelled() or task.exception() is not None:
            return
        content = task.result()
        render = content.get("task") if isinstance(content, dict) else None
        kernel_id = content.get("kernel_id") if isinstance(content, dict) else None
        if render is None or kernel_id is None:
            return

        self._pool_of[kernel_id] = name

        def rendered(done: asyncio.Future) -> None:
            if not done.cancelled() and done.exception() is None:
                self._pool_kernel_ready(kernel_id)

        render.add_done_callback(rendered)

    def _pool_kernel_ready(self, kernel_id: str) -> None:
        """A pool kernel has run its notebook, or up to the cell that waits for its page's
        request (the app's ``page_query_string``, at ``voila/query/<kernel id>``)."""
        # a kernel handed to a page before that is no longer the pool's
        name = self._pool_of.get(kernel_id)
        if name is None or kernel_id not in self or kernel_id in self._owner or kernel_id in self._ready:
            return
        self._ready.add(kernel_id)
        self._log_pool(name)

    def request_info_waiting(self, kernel_id: str) -> None:
        """A pool kernel waits at ``voila/query/<kernel_id>`` for its page's request: it has
        run the notebook up to that cell (called by :class:`OncePerKernelRequestInfoHandler`)."""
        self._pool_kernel_ready(kernel_id)

    def pool_ready(self, name: str) -> int:
        """Kernels of the pool of notebook ``name`` that have run the notebook and wait for a page."""
        ids = set()
        for task in voila_internals.preheat_pools(self).get(name, ()):
            if task.done() and not task.cancelled() and task.exception() is None:
                ids.add(task.result().get("kernel_id"))
        return len(ids & self._ready)

    def _log_pool(self, name: str) -> None:
        size = (
            self.kernel_pools_config.get(name, self.kernel_pools_config.get("default", {})).get(
                "pool_size", 0
            )
            if hasattr(self, "kernel_pools_config")
            else 0
        )
        self.log.info("Kernel pool of %s ready: %d of %d", name, self.pool_ready(name), size)

    # ------------------------------------------------------------------ owners
    def handed_to_page(self, kernel_id: str, token: str) -> None:
        """``kernel_id`` was given to a page whose session cookie is ``token``: from now on only
        that cookie reaches the kernel (with :attr:`tie_to_page`), and the page has
        :attr:`unconnected_timeout` seconds to connect its websocket."""
        self._owner[kernel_id] = token
        self._rendering.add(kernel_id)  # not culled as unconnected while the page is sent
        self._seen[token] = time.monotonic()
        self._ready.discard(kernel_id)
        # idle from now on: a preheated kernel may have waited in the pool for longer than the
        # idle timeout, and the culler would take it from the student who just got it
        if kernel_id in self:
            self.get_kernel(kernel_id).last_activity = datetime.now(timezone.utc)
        for name in voila_internals.preheat_pools(self):
            self._log_pool(name)

    def page_delivered(self, kernel_id: str) -> None:
        """The page of ``kernel_id`` has been sent (the response finished): its script has
        :attr:`unconnected_timeout` seconds from now to connect the websocket, or to show that
        it is still loading (:meth:`session_active`). (Under load the app's page takes longer
        to run and send than that: timed from the hand-out, a class arriving at once lost its
        kernels.)"""
        self._rendering.discard(kernel_id)
        if kernel_id not in self:
            return
        self._started_at[kernel_id] = time.monotonic()
        self._schedule_unconnected_check(kernel_id, self.unconnected_timeout)

    def session_active(self, token: str | None) -> None:
        """A request with session cookie ``token`` finished (the page's scripts, styles,
        widget code, ...): a page of that browser is still loading, so its kernels that no
        websocket has reached yet get :attr:`unconnected_timeout` seconds from now. On a loaded
        server ten tabs opened at once take longer than that to load their scripts; a page
        load without JavaScript (a script, a link preview) asks for nothing more."""
        if token is not None and token in self._seen:
            self._seen[token] = time.monotonic()

    def _schedule_unconnected_check(self, kernel_id: str, delay: float) -> None:
        if self.unconnected_timeout > 0:
            asyncio.get_running_loop().call_later(
                max(0.0, delay) + 0.1, lambda: asyncio.ensure_future(self._shutdown_if_unconnected(kernel_id))
            )

    def _unconnected_silence(self, kernel_id: str) -> float | None:
        """Seconds since the page of an unconnected kernel was delivered or its browser last
        asked for anything; ``None`` for a kernel a websocket has reached (or not yet handed
        over, or still being sent)."""
        started = self._started_at.get(kernel_id)
        if (
            started is None
            or kernel_id not in self
            or kernel_id in self._connected_once
            or kernel_id in self._rendering
        ):
            return None
        return time.monotonic() - max(started, self._seen.get(self._owner.get(kernel_id, ""), 0.0))

    async def _shutdown_if_unconnected(self, kernel_id: str) -> bool:
        """Shut ``kernel_id`` down if it is unconnected and its page silent for
        :attr:`unconnected_timeout`; otherwise check again when that could be the case."""
        silence = self._unconnected_silence(kernel_id)
        if silence is None or self.unconnected_timeout <= 0:
            return False
        if silence < self.unconnected_timeout:
            self._schedule_unconnected_check(kernel_id, self.unconnected_timeout - silence)
            return False
        self._started_at.pop(kernel_id, None)  # once: not again at the next check
        self.log.warning(
            "Shutting down kernel %s: no page connected to it within %g s",
            kernel_id,
            self.unconnected_timeout,
        )
        await self.shutdown_kernel(kernel_id)
        return True

    def owner_ok(self, kernel_id: str, token: str | None) -> bool:
        """Whether a request with session cookie ``token`` may use ``kernel_id``: always
        without :attr:`tie_to_page`; otherwise only the cookie of the page the kernel was handed to."""
        if not self.tie_to_page:
            return True
        owner = self._owner.get(kernel_id)
        return bool(owner and token) and hmac.compare_digest(owner.encode(), str(token).encode())

    def request_info_allowed(self, kernel_id: str) -> bool:
        """Whether ``kernel_id`` may wait at ``voila/query/<kernel_id>`` for its page's request
        info: a running kernel of the preheated pool whose info has not been delivered yet."""
        return kernel_id in self._preheated and kernel_id in self and kernel_id not in self._request_info_sent

    def request_info_sent(self, kernel_id: str) -> None:
        self._request_info_sent.add(kernel_id)

    async def cull_kernel_if_idle(self, kernel_id):
        # Voila's subclass returns before this for the kernels of its preheated pool. A kernel
        # handed to a page that has not connected yet is the unconnected rule's, not the idle
        # culler's: its page may still be loading (its idle time starts at the hand-out).
        if kernel_id in self._rendering or self._unconnected_silence(kernel_id) is not None:
            await self._shutdown_if_unconnected(kernel_id)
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
        self._owner.pop(kernel_id, None)
        self._rendering.discard(kernel_id)
        self._preheated.discard(kernel_id)
        self._request_info_sent.discard(kernel_id)
        self._ready.discard(kernel_id)
        self._pool_of.pop(kernel_id, None)
        owners = set(self._owner.values())
        for token in [t for t in self._seen if t not in owners]:
            del self._seen[token]
        OncePerKernelRequestInfoHandler.kernel_gone(kernel_id)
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
        pools = voila_internals.preheat_pools(self)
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
            self._log_pool(name)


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
    offsets = struct.unpack(("<" if v1 else "!") + ("Q" if v1 else "I") * n, frame[n_len : n_len * (n + 1)])
    if v1 and n < 3:
        return False
    return (
        all(a <= b for a, b in zip(offsets, offsets[1:], strict=False))
        and offsets[-1] <= len(frame)
        and offsets[0] >= n_len * (n + 1)
    )


#: ``comm_open`` targets a browser may open: ipywidgets' front end asks for every model's
#: state over this one. Widget models themselves (``jupyter.widget``) are created by the
#: kernel only; one opened from the page would make the kernel build any widget asked for.
CLIENT_COMM_TARGETS = frozenset({"jupyter.widget.control"})


def client_comm_message(frame: bytes | str, v1: bool) -> tuple[str, dict] | None:
    """``(msg_type, content)`` of a client frame that is a ``comm_open`` or ``comm_close``;
    ``None`` for any other message. Only frames that name one of the two are parsed; one that
    cannot be parsed gives ``("comm_open", {})`` (refused as a comm of no known target)."""
    if isinstance(frame, str):
        if "comm_open" not in frame and "comm_close" not in frame:
            return None
    elif b"comm_open" not in frame and b"comm_close" not in frame:
        return None
    try:
        if isinstance(frame, str):
            msg = json.loads(frame)
            header, content = msg.get("header") or {}, msg.get("content") or {}
        elif v1:
            n = struct.unpack("<Q", frame[:8])[0]
            if not 5 < n <= MAX_PARTS:
                raise ValueError("not a message frame")
            offs = struct.unpack("<" + "Q" * n, frame[8 : 8 * (n + 1)])
            header = json.loads(frame[offs[1] : offs[2]])
            content = json.loads(frame[offs[4] : offs[5]])
        else:
            n = struct.unpack("!I", frame[:4])[0]
            if not 0 < n <= MAX_PARTS:
                raise ValueError("not a message frame")
            offs = [*struct.unpack("!" + "I" * n, frame[4 : 4 * (n + 1)]), len(frame)]
            msg = json.loads(frame[offs[0] : offs[1]])
            header, content = msg.get("header") or {}, msg.get("content") or {}
    except (ValueError, struct.error, IndexError, TypeError, AttributeError):
        return "comm_open", {}
    if not isinstance(header, dict) or header.get("msg_type") not in ("comm_open", "comm_close"):
        return None
    return header["msg_type"], content if isinstance(content, dict) else {}


class GuardedWebsocketConnection(ZMQChannelsWebsocketConnection):
    """Kernel websocket connection that drops malformed frames and keeps tracebacks away."""

    _live: weakref.WeakSet = weakref.WeakSet()
    _by_kernel: dict[str, list] = {}  #: kernel id -> its open connections, oldest first
    #: kernel id -> why it is being stopped (:data:`OUT_OF_MEMORY`), sent with its ``dead`` status
    end_reasons: dict[str, str] = {}
    max_per_kernel = Integer(
        2,
        config=True,
        help="Most websockets open to one kernel at once; a new one closes the oldest. Each holds "
        "four ZMQ sockets: without a limit one page opening hundreds exhausts the server's "
        "file descriptors and every new student's websocket fails.",
    )

    async def prepare(self):
        km = self.multi_kernel_manager
        owner_ok = getattr(km, "owner_ok", None)
        if owner_ok is not None and not owner_ok(self.kernel_id, session_token(self.websocket_handler)):
            self.log.warning("Refused a websocket to kernel %s: not the cookie of its page", self.kernel_id)
            raise web.HTTPError(404)
        return await super().prepare()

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

    # Jupyter Server's private method, overridden (adapters.jupyter_server checks that it is there)
    def _send_status_message(self, status):
        reason = GuardedWebsocketConnection.end_reasons.get(self.kernel_id) if status == "dead" else None
        if reason is None:
            return super()._send_status_message(status)
        # Jupyter Server's status message, with the reason (a page ignores what it does not know)
        iopub = self.channels.get("iopub", None)
        if iopub and not iopub.closed():
            iopub.flush()
        msg = self.session.msg("status", {"execution_state": status, "reason": reason})
        if self.subprotocol == V1:
            self.write_message(serialize_msg_to_ws_v1(msg, "iopub", self.session.pack), binary=True)
        else:
            msg["channel"] = "iopub"
            self.write_message(self.session.pack(msg).decode("utf-8"))  # the session's JSON
        return None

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
        mine = GuardedWebsocketConnection._by_kernel.setdefault(self.kernel_id, [])
        mine.append(self)
        while self.max_per_kernel > 0 and len(mine) > self.max_per_kernel:
            oldest = mine.pop(0)
            self.log.warning(
                "Kernel %s: more than %d websockets, the oldest closed", self.kernel_id, self.max_per_kernel
            )
            try:
                oldest.websocket_handler.close(1008, "a newer connection to this session was opened")
            except Exception:  # noqa: BLE001 - closing already
                pass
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

    def disconnect(self):
        mine = GuardedWebsocketConnection._by_kernel.get(self.kernel_id, [])
        if self in mine:
            mine.remove(self)
        if not mine:
            GuardedWebsocketConnection._by_kernel.pop(self.kernel_id, None)
        return super().disconnect()

    def handle_incoming_message(self, incoming_msg) -> None:
        v1 = self.subprotocol == V1
        if isinstance(incoming_msg, bytes) and not frame_is_sane(incoming_msg, v1):
            self.log.warning(
                "Dropped a malformed binary frame (%d bytes) for kernel %s", len(incoming_msg), self.kernel_id
            )
            return None
        comm = client_comm_message(incoming_msg, v1)
        if comm is not None:
            kind, content = comm
            comm_id, target = content.get("comm_id"), content.get("target_name")
            opened = self.__dict__.setdefault("_client_comms", set())
            if kind == "comm_open" and target in CLIENT_COMM_TARGETS and isinstance(comm_id, str):
                if len(opened) >= 64:  # a page opens one; a loop opening more is refused
                    self.log.warning(
                        "Dropped a comm_open from the browser for kernel %s: too many open", self.kernel_id
                    )
                    return None
                opened.add(comm_id)
            elif kind == "comm_close" and comm_id in opened:
                opened.discard(comm_id)
            else:  # a widget model, an unknown target, or a comm the browser did not open
                self.log.warning(
                    "Dropped a %s from the browser (target %r) for kernel %s",
                    kind,
                    str(target)[:80],
                    self.kernel_id,
                )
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
                        self.log.info(
                            "kernel %s stderr (not sent to the browser): %s",
                            self.kernel_id,
                            str(content.get("text", ""))[:4000].rstrip(),
                        )
                        return None
            except Exception:  # noqa: BLE001 - let the parent class deal with odd messages
                pass
        return super().handle_outgoing_message(stream, outgoing_msg)
