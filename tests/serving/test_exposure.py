"""What one student, or one web page, can do to a class server (issue 19, part 2).

Each test is one attack on ``saucer-edu app`` served directly (as ``--ip 0.0.0.0`` exposes it),
made with an independent client (tornado's websocket and HTTP clients, raw sockets), and the
state the server must be left in: other students' pages still load, the attacker's requests
are refused. Every wait is bounded.
"""

from __future__ import annotations

import asyncio
import contextlib
import socket
import struct
import time
import urllib.error
import urllib.parse
import urllib.request
import uuid

import psutil
import pytest
from tornado.httpclient import AsyncHTTPClient, HTTPClientError, HTTPRequest
from tornado.websocket import websocket_connect
from widget_client import WidgetSession, expected_readouts, kernel_id_from_page

from conftest import run, serve


@pytest.fixture(scope="module")
def server():
    """A server of its own: an attack that works must not break the other modules' server."""
    with serve(
        "apps/saucer.ipynb",
        "--CappedKernelManager.unconnected_timeout=20",
        "--SaucerVoila.header_timeout=5",
        name="exposure",
    ) as s:
        yield s


def _ws_url(server, path: str) -> str:
    return server.url.replace("http://", "ws://") + path


async def _ws(url: str, headers: dict | None = None, timeout: float = 20.0):
    req = HTTPRequest(url, headers=headers or {}, connect_timeout=timeout, request_timeout=timeout)
    return await asyncio.wait_for(websocket_connect(req), timeout)


async def _handshake_status(url: str, headers: dict | None = None) -> int:
    """101 if the websocket opened (then closed again), else the HTTP status of the refusal."""
    try:
        ws = await _ws(url, headers)
    except HTTPClientError as e:
        return e.code
    ws.close()
    return 101


async def _good_session(server, timeout: float = 90.0) -> None:
    """A student's page loads and answers a slider move with the right readouts."""
    s = await WidgetSession.open(server.url, timeout=timeout)
    try:
        readouts = s.find("saucer-readouts")
        want = expected_readouts(phi_hat=1.3)
        n = s.count
        await s.update(s.find("saucer-phi_hat"), {"value": 1.3})
        await s.wait_for(
            lambda m: (
                m.msg_type == "comm_msg"
                and m.content.get("comm_id") == readouts
                and "value" in m.content["data"].get("state", {})
            ),
            30,
            since=n,
        )
        assert s.readouts()["mean-speed"] == want["mean-speed"]
        assert not s.tracebacks()
    finally:
        await s.close()


def _pool_kernel_waiting(server) -> bool:
    """Whether a kernel of the server holds a TCP connection to the server's own port (the
    preheated kernel waiting at ``voila/query/<its id>`` for a page)."""
    for p in server.kernels().values():
        with contextlib.suppress(psutil.Error):
            if any(
                c.raddr and c.raddr.port == server.port and c.status == psutil.CONN_ESTABLISHED
                for c in p.net_connections("tcp")
            ):
                return True
    return False


def _wait(pred, timeout: float, what: str) -> None:
    end = time.monotonic() + timeout
    while not pred():
        assert time.monotonic() < end, what
        time.sleep(0.2)


# ------------------------------------------------------------------ 1. voila/query race
def test_two_sockets_to_a_made_up_query_id_do_not_hang_the_next_page(server):
    """Voila's ``voila/query/<id>`` handler deleted another id's waiter when a socket that was
    no longer registered closed: two sockets to one random id, closed in turn, unregistered the
    preheated kernel and the next student's page hung on "Executing 1 of 2"."""
    _wait(lambda: _pool_kernel_waiting(server), 120, "the preheated kernel never waited for a page")

    async def attack():
        url = _ws_url(server, f"voila/query/{uuid.uuid4()}")
        statuses = []
        sockets = []
        for _ in range(2):
            try:
                sockets.append(await _ws(url))
                statuses.append(101)
            except HTTPClientError as e:
                statuses.append(e.code)
        for ws in sockets:  # closed in turn
            ws.close()
            await asyncio.sleep(0.1)
        return statuses

    statuses = run(attack(), 60)
    run(_good_session(server, timeout=60), 120)
    assert statuses == [404, 404], f"a made-up kernel id was accepted at voila/query: {statuses}"


def test_query_route_accepts_no_second_waiter_for_a_pool_kernel(server):
    """Only the pool kernel itself waits at its id: a second socket to a live kernel's id
    (a student's kernel, whose info is delivered) is refused."""

    async def go():
        s = await WidgetSession.open(server.url)
        try:
            return await _handshake_status(_ws_url(server, f"voila/query/{s.kernel_id}"))
        finally:
            await s.close()

    assert run(go(), 120) == 404


def _channels_url(server, kernel_id: str) -> str:
    return _ws_url(server, f"api/kernels/{kernel_id}/channels?session_id={uuid.uuid4().hex}")


async def _closed_when(ws) -> None:
    while await ws.read_message() is not None:
        pass


# ------------------------------------------------------------------ 2. websockets per kernel
def test_many_websockets_to_ones_own_kernel_close_the_oldest(server):
    """Each kernel websocket holds four ZMQ sockets: 260 of them (100 under systemd's soft
    limit) exhausted the server's file descriptors and every new student's websocket got 500.
    Opening more than two to one kernel closes the oldest."""

    async def go():
        s = await WidgetSession.open(server.url)
        extra = []
        try:
            for _ in range(12):
                extra.append(await _ws(_channels_url(server, s.kernel_id), s.headers))
            readers = [asyncio.ensure_future(_closed_when(ws)) for ws in extra]
            end = time.monotonic() + 30
            while sum(not r.done() for r in readers) + (not s.closed) > 2 and time.monotonic() < end:
                await asyncio.sleep(0.1)
            still_open = sum(not r.done() for r in readers) + (not s.closed)
            newest_open = not readers[-1].done()
            for ws in extra:
                ws.close()
            return still_open, newest_open
        finally:
            await s.close()

    still_open, newest_open = run(go(), 120)
    assert still_open <= 2 and newest_open, f"{still_open} of 13 websockets to one kernel still open"
    run(_good_session(server), 120)


#: soft and hard limit of open files of the server in the descriptor-exhaustion test
FD_LIMIT = 256


def _low_fd_limit() -> None:  # runs in the server's process before it starts
    import resource

    resource.setrlimit(resource.RLIMIT_NOFILE, (FD_LIMIT, FD_LIMIT))


def _cpu(p: psutil.Process) -> float:
    t = p.cpu_times()
    return t.user + t.system


def test_a_server_out_of_file_descriptors_neither_spins_nor_floods_its_log_and_recovers():
    """Out of file descriptors, Tornado's accept handler failed on every turn of the event loop
    while a connection waited: 60 s of CPU in 62 s and the same traceback millions of times.
    Here the server has 256 descriptors and is run out of them by idle connections (the header
    timeout is long enough to keep them); while more wait to be accepted, its CPU time over a
    measurement window stays a small part of the wall time, its log grows by a few lines, and
    once the connections close a new student's page gets a kernel."""
    with serve(
        "apps/saucer.ipynb",
        "--SaucerVoila.header_timeout=600",
        name="emfile",
        preexec_fn=_low_fd_limit,
    ) as server:
        socks: list[socket.socket] = []
        try:
            end = time.monotonic() + 120
            while server.proc.num_fds() < FD_LIMIT:  # every descriptor taken by a connection
                assert time.monotonic() < end, f"the server holds {server.proc.num_fds()} descriptors"
                want = min(FD_LIMIT, server.proc.num_fds() + 8)
                socks += [socket.create_connection(("127.0.0.1", server.port), 30) for _ in range(8)]
                _wait(lambda w=want: server.proc.num_fds() >= w, 30, "the server accepted no connection")
            # more connections than it can accept now wait in its backlog
            socks += [socket.create_connection(("127.0.0.1", server.port), 30) for _ in range(16)]
            _wait(lambda: "Too many open files" in server.log_text(), 60, "no failed accept in the log")
            lines0, cpu0, t0 = server.log_text().count("\n"), _cpu(server.proc), time.monotonic()
            time.sleep(5.0)  # the measurement window (the server's CPU time over it is the figure)
            cpu1, t1, lines1 = _cpu(server.proc), time.monotonic(), server.log_text().count("\n")
        finally:
            for sk in socks:
                sk.close()
        ratio = (cpu1 - cpu0) / (t1 - t0)
        print(
            f"\nout of descriptors: CPU {cpu1 - cpu0:.2f} s in {t1 - t0:.2f} s (ratio {ratio:.2f}), "
            f"log +{lines1 - lines0} lines"
        )
        assert ratio < 0.1, f"the server spun: {cpu1 - cpu0:.1f} s of CPU in {t1 - t0:.1f} s"
        assert lines1 - lines0 <= 5, f"the log grew by {lines1 - lines0} lines in {t1 - t0:.0f} s"
        run(_good_session(server), 180)


# ------------------------------------------------------------------ 3. comm_open from the page
WIDGET_STATE = {
    "_model_name": "IntSliderModel",
    "_model_module": "@jupyter-widgets/controls",
    "_model_module_version": "2.0.0",
    "_view_name": "IntSliderView",
    "_view_module": "@jupyter-widgets/controls",
    "_view_module_version": "2.0.0",
    "_dom_classes": ["made-by-the-page"],
    "value": 3,
}


def test_the_page_cannot_create_widget_models_or_close_the_apps(server):
    """``comm_open`` of ``jupyter.widget`` from the page made the kernel build any widget asked
    for (100k sliders: +448 MiB); ``comm_close`` of an app model switched that control off."""

    async def go():
        s = await WidgetSession.open(server.url)
        try:
            for _ in range(3):
                await s.send(
                    "comm_open",
                    {
                        "comm_id": uuid.uuid4().hex,
                        "target_name": "jupyter.widget",
                        "data": {"state": WIDGET_STATE, "buffer_paths": []},
                    },
                    metadata={"version": "2.1.0"},
                )
            await s.send("comm_close", {"comm_id": s.find("saucer-phi_hat"), "data": {}})
            await s.ping()
            await s.request_states()
            made = [m for m in s.models.values() if "made-by-the-page" in (m.get("_dom_classes") or ())]
            readouts = s.find("saucer-readouts")
            want = expected_readouts(phi_hat=1.7)["mean-speed"]
            n = s.count
            await s.update(s.find("saucer-phi_hat"), {"value": 1.7})
            try:
                await s.wait_for(
                    lambda m: (
                        m.msg_type == "comm_msg"
                        and m.content.get("comm_id") == readouts
                        and "value" in m.content["data"].get("state", {})
                    ),
                    60,
                    since=n,
                )
            except TimeoutError:  # no readouts: reported below as a switched-off slider
                pass
            return len(made), s.readouts()["mean-speed"] == want, s.tracebacks()
        finally:
            await s.close()

    made, slider_works, tracebacks = run(go(), 180)
    assert made == 0, f"the page created {made} widget models in the kernel"
    assert slider_works, "a comm_close from the page switched the φ̂ slider off"
    assert not tracebacks


def test_each_kernel_has_a_memory_limit(server):
    """A kernel's address space is limited (``LeanKernelManager.memory_limit``): whatever a page
    makes it allocate, it cannot take the server's memory."""

    def limits() -> list[str]:
        out = []
        for p in server.kernels().values():
            with contextlib.suppress(OSError), open(f"/proc/{p.pid}/limits") as f:
                out += [x.split()[3] for x in f if x.startswith("Max address space")]
        return out

    # the limit is set once the kernel's imports are done, before it runs anything
    _wait(
        lambda: limits() and all(x.isdigit() for x in limits()),
        120,
        f"a kernel without an address-space limit: {limits()}",
    )
    assert all(int(x) == 1024 * 2**20 for x in limits()), limits()


# ------------------------------------------------------------------ 4. foreign pages
def test_a_foreign_pages_img_tag_gets_no_kernel(server):
    """``<img src=app>`` on a page of another origin started a kernel per tag, each held until
    the unconnected timeout: forty tags filled the cap for every student."""

    def get(headers):
        req = urllib.request.Request(server.url, headers=headers)
        try:
            with urllib.request.urlopen(req, timeout=60) as r:
                return r.status, r.read().decode("utf8", "replace")
        except urllib.error.HTTPError as e:
            return e.code, e.read().decode("utf8", "replace")

    before = server.log_text().count("Using pre-heated kernel")
    foreign = {"Sec-Fetch-Dest": "image", "Sec-Fetch-Mode": "no-cors", "Sec-Fetch-Site": "cross-site"}
    results = [
        get(foreign),
        get({**foreign, "Sec-Fetch-Dest": "script"}),
        get({**foreign, "Sec-Fetch-Dest": "empty", "Sec-Fetch-Mode": "cors"}),
    ]
    taken = server.log_text().count("Using pre-heated kernel") - before
    assert [code for code, _ in results] == [403, 403, 403], [(c, b[:80]) for c, b in results]
    assert not any(kernel_id_from_page(body) for _, body in results)
    assert taken == 0, f"{taken} kernels were taken for a foreign page's sub-resources"
    # a link from another site (a course page) still opens the app
    code, body = get(
        {"Sec-Fetch-Dest": "document", "Sec-Fetch-Mode": "navigate", "Sec-Fetch-Site": "cross-site"}
    )
    assert code == 200 and kernel_id_from_page(body)


def test_a_page_that_never_connects_gives_its_kernel_back_after_the_unconnected_timeout(server):
    """A page loaded without its script (a crawler, a link preview): its kernel is shut down
    ``unconnected_timeout`` seconds (20 here; 30 in the shipped settings) after it was handed out."""
    with urllib.request.urlopen(server.url, timeout=60) as r:
        kid = kernel_id_from_page(r.read().decode("utf8", "replace"))
    assert kid
    t0 = time.monotonic()
    _wait(lambda: kid not in server.kernels(), 60, "the unconnected kernel was not shut down")
    print(f"\nunconnected kernel shut down {time.monotonic() - t0:.0f} s after its page")


# ------------------------------------------------------------------ 5. slowloris
def test_a_connection_that_sends_its_headers_slowly_is_closed(server):
    """300 slowloris connections (1 byte per 5 s) were all still open after 75 s: the headers
    of a request must arrive within ``SaucerVoila.header_timeout`` (5 s here, 20 s shipped)."""
    socks = [socket.create_connection(("127.0.0.1", server.port), 10) for _ in range(10)]
    try:
        for s in socks:
            s.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n")
            s.setblocking(False)
        end = time.monotonic() + 40
        closed: set[int] = set()
        while len(closed) < len(socks) and time.monotonic() < end:
            for i, s in enumerate(socks):
                if i in closed:
                    continue
                try:
                    s.sendall(b"X")
                    if s.recv(1024) == b"":
                        closed.add(i)
                except BlockingIOError:
                    pass
                except OSError:
                    closed.add(i)
            time.sleep(1.0)  # the attack's own pace: one byte a second per connection
        assert len(closed) == len(socks), f"{len(socks) - len(closed)} slow connections still open"
    finally:
        for s in socks:
            s.close()
    run(_good_session(server), 120)


# ------------------------------------------------------------------ 6. log flood
def test_what_a_page_sends_cannot_flood_the_server_log(server):
    """10k bad ``comm_open`` added 6.9 MB to the server log: what a browser can make the server
    (or a kernel) log is rate-limited."""

    async def go():
        s = await WidgetSession.open(server.url)
        try:
            size0 = server.log.stat().st_size
            for i in range(3000):
                await s.send(
                    "comm_open",
                    {"comm_id": uuid.uuid4().hex, "target_name": f"no.such.target{i % 7}", "data": {}},
                )
                if i % 3 == 0:
                    await s.send_raw(struct.pack("<Q", 2**40) + b"\0" * 32)
            # the ping's answer passes the server after every frame sent before it: the server
            # has handled (and logged) them all; the kernel saw none of the refused ones
            await s.ping(60)
            await _good_session(server)
            return server.log.stat().st_size - size0
        finally:
            await s.close()

    grown = run(go(), 240)
    assert grown < 100_000, f"4000 bad messages added {grown} bytes to the server log"


# ------------------------------------------------------------------ 7. kernels tied to the page
#: a well-formed XSRF token (Tornado's version 2: mask, masked token, time) nobody was given
MADE_UP_XSRF = f"2|00000000|{'ab' * 16}|{int(time.time())}"


def test_a_kernel_id_alone_does_not_reach_the_kernel(server):
    """The kernel id worked like a password: no cookie was needed for the websocket or
    ``GET api/kernels/<id>``, and a shutdown with a made-up ``_xsrf`` cookie equal to the form
    field returned 204. Each kernel is tied to its page's session cookie."""

    async def fetch(url, method="GET", headers=None, body=None):
        client = AsyncHTTPClient(force_instance=True)
        try:
            r = await client.fetch(
                HTTPRequest(url, method=method, headers=headers or {}, body=body, request_timeout=30),
                raise_error=False,
            )
            return r.code
        finally:
            client.close()

    async def go():
        a = await WidgetSession.open(server.url)
        b = await WidgetSession.open(server.url)
        try:
            out = {
                "ws, no cookie": await _handshake_status(_channels_url(server, a.kernel_id)),
                "ws, another page's cookie": await _handshake_status(
                    _channels_url(server, a.kernel_id), b.headers
                ),
                "ws, its page's cookie": await _handshake_status(
                    _channels_url(server, a.kernel_id), a.headers
                ),
                "GET, no cookie": await fetch(f"{server.url}api/kernels/{a.kernel_id}"),
                "GET, its page's cookie": await fetch(
                    f"{server.url}api/kernels/{a.kernel_id}", headers=a.headers
                ),
                "shutdown, made-up xsrf": await fetch(
                    f"{server.url}voila/api/shutdown/{a.kernel_id}",
                    "POST",
                    {"Cookie": f"_xsrf={MADE_UP_XSRF}", "Content-Type": "application/x-www-form-urlencoded"},
                    urllib.parse.urlencode({"_xsrf": MADE_UP_XSRF}),
                ),
                "DELETE, another page's cookie": await fetch(
                    f"{server.url}api/kernels/{a.kernel_id}", "DELETE", b.headers
                ),
            }
            alive = a.kernel_id in server.kernels()
            await a.ping()
            return out, alive
        finally:
            await a.close()
            await b.close()

    out, alive = run(go(), 180)
    want = {
        "ws, no cookie": 404,
        "ws, another page's cookie": 404,
        "ws, its page's cookie": 101,
        "GET, no cookie": 404,
        "GET, its page's cookie": 200,
        "shutdown, made-up xsrf": 404,
        "DELETE, another page's cookie": 404,
    }
    assert out == want
    assert alive


# ------------------------------------------------------------------ 8. cookies, logout
def test_cookies_have_samesite_and_logout_is_no_server_error(server):
    with urllib.request.urlopen(server.url, timeout=60) as r:
        cookies = r.headers.get_all("Set-Cookie") or []
        r.read()
    by_name = {c.split("=", 1)[0]: c.lower() for c in cookies}
    assert {"_xsrf", "saucer_session"} <= set(by_name), cookies
    assert "samesite=lax" in by_name["_xsrf"] and "samesite=lax" in by_name["saucer_session"]
    assert "httponly" in by_name["saucer_session"]

    class NoRedirect(urllib.request.HTTPRedirectHandler):
        def redirect_request(self, *args, **kwargs):
            return None

    try:
        urllib.request.build_opener(NoRedirect).open(server.url + "logout", timeout=30)
        status = 200
    except urllib.error.HTTPError as e:
        status = e.code
    assert status in (302, 303), status
