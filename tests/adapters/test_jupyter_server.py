"""The Jupyter Server / jupyter_client internals the app's server relies on
(``saucer_edu.adapters.jupyter_server``) are still there. A failure names the installed
versions and the internal that changed: adapt that one module."""

from __future__ import annotations

import asyncio
import concurrent.futures

from saucer_edu.adapters import jupyter_server as internals
from saucer_edu.serving.server import CappedKernelManager


def _run(coro):
    """``asyncio.run`` in a thread of its own (the tests' thread may run an event loop)."""
    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        return pool.submit(asyncio.run, asyncio.wait_for(coro, 120)).result(150)


VERSION = internals.version()


def test_every_internal_is_there():
    problems = internals.missing(CappedKernelManager())
    assert problems == [], f"{VERSION}: adapt saucer_edu/adapters/jupyter_server.py: {problems}"


def test_a_starting_kernel_is_counted_before_it_runs():
    """While a kernel starts it is among ``starting_kernel_ids`` (the cap counts it); once it
    runs it is a running kernel and no longer starting."""

    async def run() -> tuple[set, set, int, str]:
        km = CappedKernelManager()
        task = asyncio.ensure_future(km.start_kernel(kernel_name="python3"))
        while not internals.starting_kernel_ids(km) and not task.done():
            await asyncio.sleep(0.01)
        starting = internals.starting_kernel_ids(km)
        kid = await asyncio.wait_for(task, 120)
        after = internals.starting_kernel_ids(km)
        count = km.kernel_count()
        await km.shutdown_kernel(kid, now=True)
        return starting, after, count, kid

    starting, after, count, kid = _run(run())
    assert starting == {kid}, f"{VERSION}: the starting kernel was not seen: {starting}"
    assert after == set() and count == 1, f"{VERSION}: {after}, {count}"
