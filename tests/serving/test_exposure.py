"""What one student, or one web page, can do to a class server (issue 19, part 2).

Each test is one attack on ``saucer-edu app`` served directly (as ``--ip 0.0.0.0`` exposes it),
made with an independent client (tornado's websocket and HTTP clients, raw sockets), and the
state the server must be left in: other students' pages still load, the attacker's requests
are refused. Every wait is bounded.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
import uuid

import psutil
import pytest
from tornado.httpclient import HTTPClientError, HTTPRequest
from tornado.websocket import websocket_connect

from conftest import run, serve
from saucer_edu.serving.client import WidgetSession, expected_readouts


@pytest.fixture(scope="module")
def server():
    """A server of its own: an attack that works must not break the other modules' server."""
    with serve("apps/saucer.ipynb", "--CappedKernelManager.unconnected_timeout=20",
               "--SaucerVoila.header_timeout=5", name="exposure") as s:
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
        await s.wait_for(lambda m: m.msg_type == "comm_msg" and m.content.get("comm_id") == readouts
                         and "value" in m.content["data"].get("state", {}), 30, since=n)
        assert s.readouts()["mean-speed"] == want["mean-speed"]
        assert not s.tracebacks()
    finally:
        await s.close()


def _pool_kernel_waiting(server) -> bool:
    """Whether a kernel of the server holds a TCP connection to the server's own port (the
    preheated kernel waiting at ``voila/query/<its id>`` for a page)."""
    for p in server.kernels().values():
        with contextlib.suppress(psutil.Error):
            if any(c.raddr and c.raddr.port == server.port and c.status == psutil.CONN_ESTABLISHED
                   for c in p.net_connections("tcp")):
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
