"""Load test of a served app over the widget protocol (many sessions from one process).

Each simulated student opens the app page (which gives it a kernel), then makes parameter
changes on the φ̂ slider, as a dragging browser does: the next change is sent when the
readouts of the previous one have arrived (ipywidgets' front end keeps at most one update
per model in flight), optionally after a pause. Every readout is compared with
:func:`saucer_edu.state.evaluate`.

    python tests/serving/class_load.py http://127.0.0.1:8866/ --sessions 4 --changes 10

Point it only at a server you run: it starts one kernel per session.
"""

from __future__ import annotations

import asyncio
import random
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from widget_client import WidgetSession, expected_readouts, parse_readouts

__all__ = ["SessionResult", "LoadResult", "run_load", "one_change", "percentile", "phi_hat_values"]

CHECKED = ("mean-speed", "mean-velocity", "energy-ratio", "Lambda")


def percentile(xs: list[float], p: float) -> float:
    """The ``p``-th percentile (nearest rank) of ``xs``; NaN when empty."""
    if not xs:
        return float("nan")
    ys = sorted(xs)
    k = max(0, min(len(ys) - 1, round(p / 100 * (len(ys) - 1))))
    return ys[k]


def phi_hat_values(n: int, seed: int) -> list[float]:
    """``n`` slider values for φ̂ on the slider's 0.01 grid, each different from the last."""
    rng = random.Random(seed)
    out: list[float] = []
    last = 1.84  # the app's default
    while len(out) < n:
        v = round(rng.uniform(-4.5, 4.5), 2)
        if abs(v - last) >= 0.05:
            out.append(v)
            last = v
    return out


async def one_change(
    s: WidgetSession, slider: str, readouts: str, value: float, want: dict[str, str], timeout: float
) -> tuple[float, str]:
    """Move the slider ``slider`` of session ``s`` to ``value`` and wait for the readouts
    (model ``readouts``) it causes.

    Returns the latency from sending the change to the readouts' arrival [ms] and ``""``, or a
    description of the readouts that differ from ``want`` (see :func:`expected_readouts`).
    Raises ``TimeoutError`` (no readouts within ``timeout`` [s]) or ``ConnectionError``.
    """
    n = s.count
    t = time.monotonic()
    await s.update(slider, {"value": value})
    m = await s.wait_for(
        lambda m: (
            m.msg_type == "comm_msg"
            and m.content.get("comm_id") == readouts
            and "value" in m.content.get("data", {}).get("state", {})
        ),
        timeout,
        since=n,
    )
    got = parse_readouts(m.content["data"]["state"]["value"])
    bad = (
        [f"{k}: {got.get(k)!r} != {want.get(k)!r}" for k in CHECKED if got.get(k) != want.get(k)]
        if want
        else []
    )  # {}: nothing to compare with
    return 1000 * (m.t - t), (f"φ̂={value}: " + "; ".join(bad)) if bad else ""


@dataclass
class SessionResult:
    index: int
    kernel_id: str = ""
    start_s: float = float("nan")  #: page request until every widget model is known [s]
    latencies_ms: list[float] = field(default_factory=list)
    wrong: list[str] = field(default_factory=list)  #: readouts that differ from evaluate()
    errors: list[str] = field(default_factory=list)  #: timeouts, refused pages, lost sockets
    tracebacks: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.wrong and not self.errors and not self.tracebacks


@dataclass
class LoadResult:
    sessions: list[SessionResult]
    wall_s: float
    start_wall_s: float  #: from the first page request until the last session was ready

    @property
    def latencies_ms(self) -> list[float]:
        return [x for s in self.sessions for x in s.latencies_ms]

    @property
    def started(self) -> int:
        return sum(1 for s in self.sessions if s.kernel_id)

    def summary(self) -> dict[str, float]:
        lat = self.latencies_ms
        starts = [s.start_s for s in self.sessions if s.kernel_id]
        return {
            "sessions": len(self.sessions),
            "started": self.started,
            "changes": len(lat),
            "wrong": sum(len(s.wrong) for s in self.sessions),
            "errors": sum(len(s.errors) for s in self.sessions),
            "tracebacks": sum(len(s.tracebacks) for s in self.sessions),
            "p50_ms": percentile(lat, 50),
            "p90_ms": percentile(lat, 90),
            "p99_ms": percentile(lat, 99),
            "max_ms": max(lat) if lat else float("nan"),
            "mean_ms": statistics.fmean(lat) if lat else float("nan"),
            "start_p50_s": percentile(starts, 50),
            "start_max_s": max(starts) if starts else float("nan"),
            "start_rate_per_s": self.started / self.start_wall_s if self.start_wall_s > 0 else float("nan"),
            "wall_s": self.wall_s,
        }


async def _session(
    i: int,
    url: str,
    values: list[float],
    expected: dict[float, dict[str, str]],
    pause_s: float,
    ready: asyncio.Event | None,
    t_ready: list[float],
    timeout: float,
    close: bool,
    keep: list[WidgetSession] | None,
) -> SessionResult:
    r = SessionResult(i)
    rng = random.Random(1000 + i)
    t0 = time.monotonic()
    try:
        s = await WidgetSession.open(url, timeout=timeout)
    except Exception as e:  # noqa: BLE001 - reported per session
        r.errors.append(f"open: {type(e).__name__}: {e}"[:300])
        return r
    r.kernel_id = s.kernel_id
    r.start_s = time.monotonic() - t0
    t_ready.append(time.monotonic())
    try:
        if ready is not None:  # all sessions start the changes together
            await ready.wait()
        slider = s.find("saucer-phi_hat")
        readouts = s.find("saucer-readouts")
        for v in values:
            try:
                ms, bad = await one_change(s, slider, readouts, v, expected[v], timeout)
            except (TimeoutError, ConnectionError) as e:
                r.errors.append(f"φ̂={v}: {type(e).__name__}: {e}")
                if isinstance(e, ConnectionError):
                    break
                continue
            r.latencies_ms.append(ms)
            if bad:
                r.wrong.append(bad)
            if pause_s > 0:
                await asyncio.sleep(rng.uniform(0, 2 * pause_s))
        r.tracebacks = s.tracebacks()
    finally:
        if keep is not None:
            keep.append(s)
        elif close:
            await s.close()
    return r


async def run_load(
    url: str,
    sessions: int = 20,
    changes: int = 50,
    pause_s: float = 0.0,
    together: bool = True,
    timeout: float = 60.0,
    close: bool = True,
    keep: list[WidgetSession] | None = None,
    seed: int = 0,
    check: bool = True,
    on_ready: Callable[[], None] | None = None,
) -> LoadResult:
    """Open ``sessions`` app sessions at once, each making ``changes`` φ̂ changes.

    ``pause_s`` is the mean pause between a readout and the next change (0: drag without
    pause); with ``together`` the changes start when every session is ready. Sessions are
    closed as a browser tab is (the kernel shut down), unless ``keep`` is a list, which
    then receives the open sessions (for memory measurements). ``check=False`` compares no
    readouts (for a reference notebook that is not the app); ``on_ready`` is called when every
    session is ready, just before the changes start (e.g. to read CPU counters).
    """
    plans = [phi_hat_values(changes, seed + i) for i in range(sessions)]
    expected = {v: expected_readouts(phi_hat=v) if check else {} for plan in plans for v in plan}
    ready = asyncio.Event() if together else None
    t_ready: list[float] = []
    t0 = time.monotonic()
    tasks = [
        asyncio.ensure_future(
            _session(i, url, plans[i], expected, pause_s, ready, t_ready, timeout, close, keep)
        )
        for i in range(sessions)
    ]
    if ready is not None:
        while len(t_ready) + sum(t.done() for t in tasks) < sessions:
            await asyncio.sleep(0.05)
        if on_ready is not None:
            on_ready()
        ready.set()
    start_wall = (max(t_ready) - t0) if t_ready else float("nan")
    results = await asyncio.gather(*tasks)
    return LoadResult(list(results), time.monotonic() - t0, start_wall)


def main(argv: list[str] | None = None) -> int:
    import argparse

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("url")
    p.add_argument("--sessions", type=int, default=4)
    p.add_argument("--changes", type=int, default=10)
    p.add_argument("--pause", type=float, default=0.0, help="mean pause between changes [s]")
    a = p.parse_args(argv)
    res = asyncio.run(run_load(a.url, a.sessions, a.changes, a.pause))
    for k, v in res.summary().items():
        print(f"{k:>18}: {v:.4g}" if isinstance(v, float) else f"{k:>18}: {v}")
    for s in res.sessions:
        for line in s.errors + s.wrong + s.tracebacks:
            print(f"session {s.index}: {line}")
    return 0 if all(s.ok for s in res.sessions) else 1


if __name__ == "__main__":
    raise SystemExit(main())
