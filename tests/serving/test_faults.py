"""Faults and limits of the served app, with the shipped settings (``voila.json``).

* a kernel killed mid-session: the page says so and offers a reload; the reload works;
* a Voila restart (SIGTERM, and even SIGKILL) leaves no kernel process behind;
* a callback that raises: a short message, no traceback anywhere, the session goes on;
* a callback that asks for more memory than a kernel may have: that session says so, the
  others go on;
* a failing notebook cell: no traceback in the page;
* the cap on kernels: a "server full" page, and a place again once a tab closes;
* closed tabs give their kernels back; idle kernels are culled and the page says so.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import re
import signal
import threading
import time
import urllib.request

import pytest
from widget_client import PageError, WidgetSession, expected_readouts

from conftest import alive, run, serve, type_phi_hat

KERNEL_ID_JS = "JSON.parse(document.getElementById('jupyter-config-data').textContent).kernelId"


def _open_app(context, url):
    page = context.new_page()
    page.goto(url)
    page.wait_for_selector(".saucer-mean-speed", timeout=90_000)
    return page


# --------------------------------------------------------------------------- killed kernel
@pytest.mark.browser
def test_killed_kernel_gives_a_clear_message_and_a_reload_gives_a_working_app(app_server, context):
    page = _open_app(context, app_server.url)
    type_phi_hat(page, 1.5)
    kid = page.evaluate(KERNEL_ID_JS)
    proc = app_server.kernels()[kid]
    proc.kill()
    banner = page.locator(".saucer-connection-lost")
    banner.wait_for(state="visible", timeout=30_000)
    text = banner.inner_text()
    assert "Reload" in text and "ended" in text and "Traceback" not in text
    page.locator(".saucer-reload").click()
    page.wait_for_selector(".saucer-mean-speed", timeout=90_000)
    assert page.evaluate(KERNEL_ID_JS) != kid
    type_phi_hat(page, 2.0)
    assert not page.locator(".saucer-connection-lost").is_visible()
    assert kid not in app_server.kernels()
    page.close(run_before_unload=True)  # its new kernel is given back, the pool refilled
    assert app_server.wait_kernels(lambda n: n == 1, 60) == 1


# --------------------------------------------------------------------------- restarts
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_stopping_voila_leaves_no_kernel_processes(sig):
    with serve("apps/saucer.ipynb", name=f"restart-{sig.name}") as server:

        async def open_two():
            return [await WidgetSession.open(server.url), await WidgetSession.open(server.url)]

        sessions = run(open_two(), 180)  # the pool's kernel and one started for the second
        del sessions  # left open, as tabs of students would be
        kernels = [p.pid for p in server.kernels().values()]
        assert len(kernels) >= 2
        server.proc.send_signal(sig)
        end = time.monotonic() + 30
        while alive(kernels) and time.monotonic() < end:
            time.sleep(0.25)
        assert not alive(kernels), f"kernels left after {sig.name}: {alive(kernels)}"
    # and a new server works
    with serve("apps/saucer.ipynb", name=f"restarted-{sig.name}") as server:

        async def works():
            s = await WidgetSession.open(server.url)
            try:
                await s.update(s.find("saucer-phi_hat"), {"value": 1.1})
                want = expected_readouts(phi_hat=1.1)["mean-speed"]
                await s.wait_for(lambda m: s.readouts().get("mean-speed") == want, 30)
            finally:
                await s.close()

        run(works(), 120)


# --------------------------------------------------------------------------- errors
def test_a_raising_callback_shows_a_short_message_and_the_session_goes_on(faulty_server):
    async def go():
        s = await WidgetSession.open(faulty_server.url)
        seen = []
        try:
            for what, send in [
                ("button", lambda: s.custom(s.find("saucer-test-boom"), {"event": "click"})),
                ("scheduled", lambda: s.custom(s.find("saucer-test-later"), {"event": "click"})),
                ("observer", lambda: s.update(s.find("saucer-phi_hat"), {"value": 4.32})),
            ]:
                await s.update(s.find("saucer-phi_hat"), {"value": 1.2})
                await s.ping()
                n, box = s.count, s.find("saucer-message")
                await send()
                # the message is shown on the kernel loop's next turn: wait for the message
                # area's next text (not for a time; a change may clear it first)
                await s.wait_for(
                    lambda m: (
                        m.msg_type == "comm_msg"
                        and m.content.get("comm_id") == box  # noqa: B023 - awaited here
                        and bool(m.content.get("data", {}).get("state", {}).get("value"))
                    ),
                    30,
                    since=n,
                )
                seen.append((what, s.message()))
            want = expected_readouts(phi_hat=0.9)["mean-speed"]
            await s.update(s.find("saucer-phi_hat"), {"value": 0.9})
            await s.wait_for(lambda m: s.readouts().get("mean-speed") == want, 30)
            return seen, s.tracebacks(), [m.msg for m in s.received]
        finally:
            await s.close()

    seen, tracebacks, messages = run(go(), 180)
    for what, msg in seen:
        assert msg.startswith("⚠ Something went wrong in the app"), (what, msg)
        assert "secret" not in msg and "Traceback" not in msg and len(msg) < 200, (what, msg)
    assert not tracebacks
    assert "secret-detail" not in repr(messages), "an exception's detail reached the client"
    log = faulty_server.log_text()
    assert "secret-detail-in-observer" in log and "ZeroDivisionError" in log  # for the lecturer


def test_a_session_that_asks_for_too_much_memory_is_told_so_and_nobody_else_notices(faulty_server):
    """A callback that allocates more than a kernel may have (``LeanKernelManager.memory_limit``,
    4 GiB asked for here): the allocation fails in that kernel alone, whose page says the
    session ran out of memory and which goes on answering; its memory did not grow; another
    student's session on the same server works throughout."""

    async def go():
        s = await WidgetSession.open(faulty_server.url)
        other = await WidgetSession.open(faulty_server.url)
        try:
            kernel = faulty_server.kernels()[s.kernel_id]
            before = kernel.memory_info().rss
            n, box = s.count, s.find("saucer-message")
            await s.custom(s.find("saucer-test-hog"), {"event": "click"})
            await s.wait_for(
                lambda m: (
                    m.msg_type == "comm_msg"
                    and m.content.get("comm_id") == box
                    and bool(m.content.get("data", {}).get("state", {}).get("value"))
                ),
                60,
                since=n,
            )
            message = s.message()
            grown = kernel.memory_info().rss - before
            want = {}
            for session, value in ((s, 1.3), (other, 0.7)):  # both still compute
                want[session.kernel_id] = expected_readouts(phi_hat=value)["mean-speed"]
                await session.update(session.find("saucer-phi_hat"), {"value": value})
            for session in (s, other):
                await session.wait_for(
                    lambda m, x=session: x.readouts().get("mean-speed") == want[x.kernel_id], 60
                )
            return message, grown, s.tracebacks() + other.tracebacks(), kernel.is_running()
        finally:
            await s.close()
            await other.close()

    message, grown, tracebacks, running = run(go(), 240)
    assert message.startswith("⚠ This session ran out of memory"), message
    assert running and not tracebacks
    assert grown < 64 * 2**20, f"the kernel grew by {grown / 2**20:.0f} MiB"
    assert "MemoryError" in faulty_server.log_text()  # the lecturer sees what happened


@pytest.mark.browser
def test_a_session_beyond_its_resident_memory_limit_is_stopped_its_page_says_so_others_go_on(context):
    """A kernel whose resident memory grows beyond ``LeanKernelManager.memory_resident_limit``
    (256 MiB here, 512 shipped; the faulty app's "grow" button keeps 400 MiB, within the
    address-space limit) is shut down, and its page says that the session ran out of memory;
    another student's session on the same server goes on computing, in the same process."""
    with serve(
        "tests/serving/faulty_app.ipynb", "--LeanKernelManager.memory_resident_limit=256", name="resident"
    ) as server:
        opened, stopped = threading.Event(), threading.Event()

        async def other_student():
            s = await WidgetSession.open(server.url)
            try:
                pid = server.kernels()[s.kernel_id].pid

                async def computes(value: float) -> None:
                    want = expected_readouts(phi_hat=value)["mean-speed"]
                    await s.update(s.find("saucer-phi_hat"), {"value": value})
                    await s.wait_for(lambda m: s.readouts().get("mean-speed") == want, 60)

                await computes(1.3)
                opened.set()
                while not stopped.is_set():  # the page's kernel grows and is stopped meanwhile
                    await asyncio.sleep(0.05)  # polling interval of that condition
                await computes(0.7)
                same = server.kernels()[s.kernel_id].pid == pid
                return same, s.closed, s.tracebacks()
            finally:
                await s.close()

        with concurrent.futures.ThreadPoolExecutor(1) as pool:
            other = pool.submit(run, other_student(), 300)
            page = _open_app(context, server.url)
            kid = page.evaluate(KERNEL_ID_JS)
            assert opened.wait(240), "the other student's session did not start"
            page.locator(".saucer-test-grow").first.click()
            banner = page.locator(".saucer-connection-lost")
            banner.wait_for(state="visible", timeout=60_000)
            text = banner.inner_text()
            gone = server.wait_kernels(lambda n: kid not in server.kernels(), 60)
            stopped.set()
            same_process, other_closed, tracebacks = other.result(330)
        assert text.startswith("This session ran out of memory (each session on the server has a limit)")
        assert kid not in server.kernels(), f"the kernel beyond the limit still runs ({gone} kernels)"
        assert same_process and not other_closed and not tracebacks
        assert "beyond memory_resident_limit=256 MiB" in server.log_text()  # for the lecturer


def test_a_failing_cell_shows_no_traceback_in_the_page():
    with serve("tests/serving/render_error.ipynb", name="render-error") as server:
        with urllib.request.urlopen(server.url, timeout=90) as r:
            page = r.read().decode("utf8", "replace")
    assert "secret-detail-at-render" not in page
    assert "Traceback" not in page and 'File "' not in page
    assert "There was an error when executing cell" in page


# --------------------------------------------------------------------------- cap
def test_a_full_server_answers_with_a_server_full_page_and_frees_places():
    with serve(
        "apps/saucer.ipynb",
        "--CappedKernelManager.max_kernels=2",
        "--CappedKernelManager.full_wait=1",
        name="full",
    ) as server:

        async def go():
            a = await WidgetSession.open(server.url)  # the pool's kernel; the pool refills (2)
            assert server.wait_pool(lambda n: n == 1) == 1, "the pool did not refill"
            b = await WidgetSession.open(server.url)  # the refilled one; no refill (cap)
            with pytest.raises(PageError) as full:
                await WidgetSession.open(server.url)
            await a.close()  # a tab closes: a place again, the pool refills
            assert server.wait_pool(lambda n: n == 1) == 1, "the pool did not refill"
            c = await WidgetSession.open(server.url)
            await b.close()
            await c.close()
            return full.value

        full = run(go(), 300)
    assert full.code == 503
    assert "The app is full right now" in full.body and "tries again by itself" in full.body
    assert "Traceback" not in full.body
    assert re.search(r'<meta http-equiv="refresh" content="\d+">', full.body)


def test_server_full_page_is_shown_to_a_browser(context):
    with serve(
        "apps/saucer.ipynb",
        "--CappedKernelManager.max_kernels=1",
        "--CappedKernelManager.full_wait=0",
        "--pool_size=0",
        name="full-browser",
        pool=False,
    ) as s:
        first = _open_app(context, s.url)
        page = context.new_page()
        response = page.goto(s.url)
        assert response.status == 503
        assert page.locator(".saucer-server-full h1").inner_text() == "The app is full right now"
        first.close(run_before_unload=True)
        assert s.wait_kernels(lambda n: n == 0, 60) == 0, "the closed tab kept its kernel"
        page.reload()
        page.wait_for_selector(".saucer-mean-speed", timeout=90_000)


# --------------------------------------------------------------------------- leaks, culling
@pytest.mark.browser
def test_closed_tabs_give_their_kernels_back(app_server, context):
    assert app_server.wait_pool(lambda n: n == 1) == 1  # the state the test ends in, too
    base = len(app_server.kernels())
    pages = [context.new_page() for _ in range(10)]
    for p in pages:  # ten students open the link at the same moment
        p.goto(app_server.url, wait_until="commit")
    for p in pages:
        p.wait_for_selector(".saucer-mean-speed", timeout=180_000)
    kids = {p.evaluate(KERNEL_ID_JS) for p in pages}
    open_now = len(app_server.kernels())
    for p in pages:
        p.close(run_before_unload=True)
    t0 = time.monotonic()
    left = app_server.wait_kernels(lambda n: n == base, 60)
    print(
        f"\n10 tabs: {len(kids)} kernels, {open_now} running with the pool; "
        f"{left} left {time.monotonic() - t0:.1f} s after closing them (pool {base})"
    )
    assert len(kids) == 10 and open_now >= 10
    assert left == base
    assert not kids & set(app_server.kernels())


@pytest.mark.browser
def test_an_idle_kernel_is_culled_and_the_page_says_so(context):
    with serve(
        "apps/saucer.ipynb",
        "--MappingKernelManager.cull_idle_timeout=4",
        "--MappingKernelManager.cull_interval=1",
        name="cull",
    ) as server:
        page = _open_app(context, server.url)
        kid = page.evaluate(KERNEL_ID_JS)
        page.locator(".saucer-connection-lost").wait_for(state="visible", timeout=60_000)
        assert server.wait_kernels(lambda n: n == 1, 30) == 1  # the pool's kernel is kept
        assert kid not in server.kernels()
        assert "Culling" in server.log_text()


def test_a_kernel_no_page_connects_to_is_shut_down():
    """A page load without JavaScript (a script, a link preview) starts a kernel no websocket
    ever joins; it is shut down after ``CappedKernelManager.unconnected_timeout``."""
    with serve(
        "apps/saucer.ipynb",
        "--CappedKernelManager.unconnected_timeout=3",
        "--MappingKernelManager.cull_interval=1",
        name="unconnected",
    ) as server:
        for _ in range(2):
            with urllib.request.urlopen(server.url, timeout=90) as r:
                assert r.status == 200
        assert server.wait_kernels(lambda n: n >= 2, 30) >= 2
        assert server.wait_kernels(lambda n: n == 1, 60) == 1
        assert "no page connected to it" in server.log_text()
