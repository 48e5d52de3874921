"""A soak of the served app: a class working for half an hour, over the widget protocol.

Run:  .venv/bin/python benchmarks/bench_soak.py [--sessions 20] [--minutes 30] [--interval 1]

One Voila server with the shipped settings (``voila.json``) on 127.0.0.1. ``--sessions``
sessions open the app page together (each gets a kernel), then each moves the φ̂ slider once
per ``--interval`` seconds for ``--minutes`` minutes, on a fixed clock (change k is sent at
start + k·interval, or as soon as the readouts of change k - 1 have arrived if they come
later, as ipywidgets' front end keeps one update per model in flight). Every readout is
compared with ``saucer_edu.state.evaluate``. Measures:

* kernel memory growth: USS of every session's kernel (psutil ``memory_full_info().uss``)
  after a warm-up (the first tenth of the run, at most 2 minutes) and at the end; also the
  server process (Voila);
* latency drift: latency of every change (send to readouts) in the first and the last tenth
  of the run after the warm-up, and the least-squares slope of latency over time;
* kernels left after every session is closed as a browser tab is (its kernel shut down by the
  page's unload request): only the preheated pool may remain.

Goals (issue 13): memory growth <= 5 %, no latency drift, 0 kernels left. Prints Markdown for
docs/performance.md (a summary and a time series); asserts nothing. The machine's load
average is printed before and after: other work on the machine changes the latencies.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import os
import platform
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "tests" / "serving"))

from class_load import one_change, percentile, phi_hat_values  # noqa: E402
from widget_client import WidgetSession, expected_readouts  # noqa: E402

from conftest import serve  # noqa: E402

MiB = 2**20


@dataclass
class Soak:
    """What the sessions of a soak record (times [s] from the start of the changes)."""

    samples: list[tuple[float, float, float]] = field(default_factory=list)  #: (t, latency [ms], session)
    errors: list[str] = field(default_factory=list)
    wrong: list[str] = field(default_factory=list)
    tracebacks: list[str] = field(default_factory=list)
    late: int = 0  #: changes sent late because the previous readouts arrived after their slot
    sent: int = 0


@dataclass
class MemoryRow:
    t: float  #: [s] from the start of the changes
    kernels: dict[str, float]  #: kernel id -> USS [MiB]
    server: float  #: USS of the Voila process [MiB]
    load: float  #: 1-minute load average of the machine


def uss(p: psutil.Process) -> float:
    try:
        return p.memory_full_info().uss / MiB
    except psutil.Error:
        return float("nan")


async def student(
    s: WidgetSession,
    i: int,
    t0: float,
    end: float,
    interval: float,
    expected: dict[float, dict[str, str]],
    soak: Soak,
) -> None:
    slider, readouts = s.find("saucer-phi_hat"), s.find("saucer-readouts")
    values = phi_hat_values(int((end - t0) / interval) + 2, seed=7000 + i)
    k = 0
    offset = interval * i / 20  # the sessions' clocks are spread over one interval
    while True:
        slot = t0 + offset + k * interval
        now = time.monotonic()
        if slot >= end:
            break
        if slot > now:
            await asyncio.sleep(slot - now)
        else:
            soak.late += k > 0
        v = values[k]
        k += 1
        soak.sent += 1
        try:
            ms, bad = await one_change(s, slider, readouts, v, expected[v], 60.0)
        except (TimeoutError, ConnectionError) as e:
            soak.errors.append(f"session {i}, φ̂={v}: {type(e).__name__}: {e}"[:300])
            if isinstance(e, ConnectionError):
                return
            continue
        soak.samples.append((time.monotonic() - t0, ms, float(i)))
        if bad:
            soak.wrong.append(f"session {i}: {bad}")
    soak.tracebacks += s.tracebacks()


async def watch(server, ids: set[str], t0: float, end: float, every: float, rows: list[MemoryRow]) -> None:
    while True:
        kernels = {kid: uss(p) for kid, p in server.kernels().items() if kid in ids}
        rows.append(MemoryRow(time.monotonic() - t0, kernels, uss(server.proc), os.getloadavg()[0]))
        with contextlib.suppress(psutil.Error):  # a running record, should the run be cut short
            print(
                f"# t={rows[-1].t / 60:.1f} min: server USS {rows[-1].server:.1f} MiB, RSS "
                f"{server.proc.memory_info().rss / MiB:.1f} MiB; session kernels {len(kernels)} of "
                f"{len(ids)}; load {rows[-1].load:.2f}",
                flush=True,
            )
        left = end - time.monotonic()
        if left <= 0:
            return
        await asyncio.sleep(min(every, left))


async def soak_run(server, sessions: int, minutes: float, interval: float, every: float):
    grid = [round(-4.5 + 0.01 * j, 2) for j in range(901)]
    expected = {v: expected_readouts(phi_hat=v) for v in grid}
    t_open = time.monotonic()
    opened = await asyncio.gather(
        *(WidgetSession.open(server.url, timeout=600) for _ in range(sessions)), return_exceptions=True
    )
    open_s = time.monotonic() - t_open
    live = [s for s in opened if isinstance(s, WidgetSession)]
    failed = [f"{type(e).__name__}: {e}"[:200] for e in opened if not isinstance(e, WidgetSession)]
    ids = {s.kernel_id for s in live}
    print(
        f"# {len(live)} of {sessions} sessions opened in {open_s:.0f} s",
        *failed[:3],
        sep="\n#   ",
        flush=True,
    )
    soak, rows = Soak(errors=[f"open: {x}" for x in failed]), []
    t0 = time.monotonic()
    end = t0 + 60 * minutes
    try:
        await asyncio.gather(
            watch(server, ids, t0, end, every, rows),
            *(student(s, i, t0, end, interval, expected, soak) for i, s in enumerate(live)),
        )
    finally:
        if not rows or time.monotonic() - t0 - rows[-1].t > 1.0:  # the end, if not sampled just now
            rows.append(
                MemoryRow(
                    time.monotonic() - t0,
                    {kid: uss(p) for kid, p in server.kernels().items() if kid in ids},
                    uss(server.proc),
                    os.getloadavg()[0],
                )
            )
        before_close = len(server.kernels())
        t_close = time.monotonic()
        await asyncio.gather(*(s.close() for s in live), return_exceptions=True)
    pool = max(0, before_close - len(ids))
    left_total = server.wait_kernels(lambda n: n <= pool, 120)
    close_s = time.monotonic() - t_close
    left = sorted(ids & set(server.kernels()))
    return soak, rows, ids, open_s, left, left_total, pool, close_s


def growth(rows: list[MemoryRow], warm_t: float) -> tuple[dict[str, float], dict[str, float], MemoryRow]:
    """Per kernel: USS after warm-up (first row at or after ``warm_t``) and at the end."""
    warm = next((r for r in rows if r.t >= warm_t), rows[0])
    last = rows[-1]
    a = {k: v for k, v in warm.kernels.items() if v == v}
    b = {k: v for k, v in last.kernels.items() if v == v and k in a}
    return a, b, warm


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sessions", type=int, default=20)
    ap.add_argument("--minutes", type=float, default=30.0)
    ap.add_argument("--interval", type=float, default=1.0, help="seconds between a session's changes")
    ap.add_argument("--every", type=float, default=30.0, help="seconds between memory samples")
    ap.add_argument(
        "--tracemalloc",
        metavar="DIR",
        default="",
        help="trace the server's allocations and write a snapshot to DIR every "
        "--snapshot-every seconds (compare them with benchmarks/tracemalloc_diff.py)",
    )
    ap.add_argument("--snapshot-every", type=float, default=300.0)
    a = ap.parse_args()
    if a.sessions < 1 or a.minutes <= 0 or a.interval <= 0 or a.every <= 0:
        ap.error("--sessions, --minutes, --interval and --every must be positive")
    load0 = os.getloadavg()
    print(
        f"# soak: {a.sessions} sessions, one change per {a.interval:g} s each, {a.minutes:g} min; "
        f"machine: {platform.machine()}, {psutil.cpu_count()} cores, "
        f"{psutil.virtual_memory().total / 2**30:.0f} GiB, Python {platform.python_version()}; "
        f"load average before: {load0[0]:.2f} / {load0[1]:.2f} / {load0[2]:.2f}",
        flush=True,
    )
    if a.tracemalloc:
        os.environ["SAUCER_TRACEMALLOC"] = str(Path(a.tracemalloc).resolve())
        os.environ["SAUCER_TRACEMALLOC_EVERY"] = f"{a.snapshot_every:g}"
    cap = f"--CappedKernelManager.max_kernels={max(40, a.sessions + 2)}"
    with serve("apps/saucer.ipynb", cap, name="bench-soak") as server:
        server_idle = uss(server.proc)
        soak, rows, ids, open_s, left, left_total, pool, close_s = asyncio.run(
            soak_run(server, a.sessions, a.minutes, a.interval, a.every)
        )
    load1 = os.getloadavg()

    duration = 60 * a.minutes
    warm_t = min(120.0, duration / 10)
    u0, u1, warm = growth(rows, warm_t)
    per = sorted(100 * (u1[k] - u0[k]) / u0[k] for k in u1)
    tot0, tot1 = sum(u0[k] for k in u1), sum(u1.values())
    first_row = rows[0]
    ts = [(t, ms) for t, ms, _ in soak.samples if t >= warm_t]
    tenth = (duration - warm_t) / 10
    early = [ms for t, ms in ts if t < warm_t + tenth]
    late = [ms for t, ms in ts if t >= duration - tenth]
    slope = float("nan")
    if len(ts) > 2:
        slope = statistics.linear_regression([t for t, _ in ts], [ms for _, ms in ts]).slope * 600
    lat = [ms for _, ms, _ in soak.samples]
    changes_expected = a.sessions * int(duration / a.interval)

    print(
        f"\nsessions opened {len(ids)} of {a.sessions} in {open_s:.1f} s; changes answered "
        f"{len(lat)} of {soak.sent} sent ({changes_expected} planned); wrong readouts "
        f"{len(soak.wrong)}; errors {len(soak.errors)}; tracebacks {len(soak.tracebacks)}; "
        f"changes sent late (previous readouts after their slot) {soak.late}"
    )
    for line in (soak.errors + soak.wrong + soak.tracebacks)[:10]:
        print(f"  {line}")
    print("\n| what | goal | measured |\n|---|---|---|")
    if per:
        print(
            f"| kernel USS growth per session, after warm-up ({warm.t:.0f} s) to the end "
            f"({rows[-1].t / 60:.1f} min): median / max | <= 5 % | {statistics.median(per):+.1f} % / "
            f"**{max(per):+.1f} %** |"
        )
        print(
            f"| kernel USS, all {len(u1)} session kernels: after warm-up / at the end | | "
            f"{tot0:.0f} / {tot1:.0f} MiB ({100 * (tot1 - tot0) / tot0:+.1f} %; mean "
            f"{tot1 / len(u1):.1f} MiB per kernel) |"
        )
        s0 = [v for k, v in first_row.kernels.items() if k in u1 and v == v]
        if s0:
            print(
                f"| kernel USS, all session kernels: at the first change / at the end | | "
                f"{sum(s0):.0f} / {tot1:.0f} MiB ({100 * (tot1 - sum(s0)) / sum(s0):+.1f} %) |"
            )
    print(
        f"| server (Voila) USS: idle / after warm-up / at the end | | {server_idle:.0f} / "
        f"{warm.server:.0f} / {rows[-1].server:.0f} MiB |"
    )
    print(
        f"| latency, first tenth after warm-up: p50 / p90 / p99 | | {percentile(early, 50):.0f} / "
        f"{percentile(early, 90):.0f} / {percentile(early, 99):.0f} ms ({len(early)} changes) |"
    )
    print(
        f"| latency, last tenth: p50 / p90 / p99 | no drift | {percentile(late, 50):.0f} / "
        f"{percentile(late, 90):.0f} / {percentile(late, 99):.0f} ms ({len(late)} changes) |"
    )
    print(
        f"| latency trend (least squares over all changes after warm-up) | ~0 | {slope:+.2f} ms per 10 min |"
    )
    top = max(lat) if lat else float("nan")
    print(
        f"| latency, whole run: p50 / p90 / p99 / max | | {percentile(lat, 50):.0f} / "
        f"{percentile(lat, 90):.0f} / {percentile(lat, 99):.0f} / {top:.0f} ms |"
    )
    print(f"| readouts equal to `evaluate` | all | {len(lat) - len(soak.wrong)} of {len(lat)} |")
    print(
        f"| session kernels left after closing every session | 0 | **{len(left)}** "
        f"(kernels running {close_s:.0f} s after closing: {left_total}, the preheated pool: {pool}) |"
    )
    print(
        f"\nload average after: {load1[0]:.2f} / {load1[1]:.2f} / {load1[2]:.2f} "
        "(other work ran on the machine at the same time)"
    )

    print("\nTime series (every sample row; latency over the changes since the previous row):\n")
    print("| t [min] | kernel USS median / max [MiB] | server USS [MiB] | latency p50 / p90 [ms] | load |")
    print("|---|---|---|---|---|")
    step = max(1, len(rows) // 12)
    shown = rows[::step] + ([rows[-1]] if (len(rows) - 1) % step else [])
    prev = 0.0
    for r in shown:
        ks = [v for v in r.kernels.values() if v == v]
        window = [ms for t, ms, _ in soak.samples if prev <= t < r.t] if r.t > prev else []
        km = f"{statistics.median(ks):.1f} / {max(ks):.1f}" if ks else "–"
        lw = f"{percentile(window, 50):.0f} / {percentile(window, 90):.0f}" if window else "–"
        print(f"| {r.t / 60:.1f} | {km} | {r.server:.0f} | {lw} | {r.load:.2f} |")
        prev = r.t
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
