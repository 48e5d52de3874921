"""A small load test (the full one is benchmarks/bench_load.py): several sessions at once,
each making parameter changes over the widget protocol; every readout must equal
:func:`saucer_edu.state.evaluate`, and closing the sessions must give their kernels back.

Latencies are printed, never asserted (figures belong to docs/performance.md).
"""

from __future__ import annotations

from class_load import run_load

from conftest import run

SESSIONS, CHANGES = 4, 10


def test_concurrent_sessions_get_correct_readouts_and_give_their_kernels_back(app_server):
    before = app_server.wait_kernels(lambda n: n == 1, 60)  # the preheated pool
    assert before == 1, app_server.kernels()
    res = run(run_load(app_server.url, SESSIONS, CHANGES, timeout=60), 300)
    problems = [
        f"session {s.index}: {line}" for s in res.sessions for line in s.errors + s.wrong + s.tracebacks
    ]
    assert not problems, "\n".join(problems)
    assert res.started == SESSIONS
    assert len(res.latencies_ms) == SESSIONS * CHANGES
    summary = res.summary()
    print(
        f"\n{SESSIONS} sessions x {CHANGES} changes: p50 {summary['p50_ms']:.0f} ms, "
        f"p90 {summary['p90_ms']:.0f} ms, max {summary['max_ms']:.0f} ms; "
        f"sessions ready after {summary['start_max_s']:.1f} s"
    )
    # every session closed as a tab closes: only the (refilled) pool is left
    left = app_server.wait_kernels(lambda n: n <= 1, 60)
    assert left == 1, f"{left} kernels left after closing {SESSIONS} sessions"
