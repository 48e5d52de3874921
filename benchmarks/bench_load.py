"""A class on one server: many sessions of the served app at once, over the widget protocol.

Run:  .venv/bin/python benchmarks/bench_load.py [--sessions 20] [--changes 50]

One Voila server with the shipped settings (``voila.json``: one preheated kernel, the rest
started on demand) on 127.0.0.1. Measures, in one run:

* session start: ``--sessions`` page requests at once, until each session knows every widget
  model (its kernel has run the app); the start rate is sessions / time until the last is ready;
* update latency: every session drags the φ̂ slider (the next change when the readouts of the
  previous one have arrived, as ipywidgets' front end does), all sessions at the same time,
  then again with pauses (mean 0.5 s) as students who look at the result; every readout is
  compared with ``saucer_edu.state.evaluate``;
* memory: USS of every session's kernel (psutil ``memory_full_info().uss``) and of the server
  process, and what a kernel's memory is made of (imports measured one by one in a fresh
  kernel);
* closed sessions give their kernels back.

Bounded: one server, one pass of each phase, nothing repeated. Prints Markdown for
docs/performance.md; asserts nothing.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "tests" / "serving"))

from class_load import percentile, run_load  # noqa: E402
from widget_client import WidgetSession  # noqa: E402

from conftest import serve  # noqa: E402

MiB = 2**20

BREAKDOWN = [
    ("numpy", "import numpy"),
    ("scipy.special", "import scipy.special"),
    ("ipywidgets, anywidget", "import ipywidgets, anywidget"),
    ("saucer_edu.core, saucer_edu.state", "import saucer_edu.core, saucer_edu.state"),
    (
        "saucer_edu.dashboards (view), saucer_edu.serving.kernel",
        "import saucer_edu.dashboards, saucer_edu.serving.kernel",
    ),
    ("Dashboard() built, first update (plots panel closed)", "app = saucer_edu.dashboards.Dashboard()"),
    (
        "10 presets applied (every gait and robot mode)",
        "for n in saucer_edu.state.preset_names(): app.apply_preset(n)",
    ),
    ("plots panel opened (arrays for the browser-drawn charts)", "app.charts_toggle.value = True"),
    (
        "most efficient gait, 10 presets again with every panel open",
        "app.apply_most_efficient()\nfor n in saucer_edu.state.preset_names(): app.apply_preset(n)",
    ),
    ("-- not in a session that never exports: --", ""),
    ("matplotlib (exports: PNG, GIF)", "import matplotlib.figure, saucer_edu.plots"),
    ("scipy.integrate, scipy.optimize", "import scipy.integrate, scipy.optimize"),
    ("voila.utils (what voila.utils.get_query_string would import)", "import voila.utils"),
]


def uss(p: psutil.Process) -> float:
    return p.memory_full_info().uss / MiB


def pss(p: psutil.Process) -> float:
    return getattr(p.memory_full_info(), "pss", float("nan")) / MiB


def memory_breakdown() -> list[tuple[str, float, float]]:
    """USS of a fresh kernel after each import step: (step, USS, increment) [MiB]."""
    from jupyter_client import KernelManager

    from saucer_edu.serving.server import lean_kernel_cmd

    class Lean(KernelManager):  # started as the shipped settings start the app's kernels
        def format_kernel_cmd(self, extra_arguments=None):
            return lean_kernel_cmd(super().format_kernel_cmd(extra_arguments))

    km = Lean(kernel_name="python3")
    km.start_kernel()
    kc = km.client()
    kc.start_channels()
    kc.wait_for_ready(timeout=60)
    try:
        proc = psutil.Process(km.provisioner.process.pid)
        time.sleep(1.0)
        rows = [
            (
                "bare lean ipykernel (no debugpy, no history; its launcher is in saucer_edu, "
                "whose package brings numpy and scipy.special)",
                uss(proc),
                float("nan"),
            )
        ]
        for name, code in BREAKDOWN:
            if not code:
                rows.append((name, float("nan"), float("nan")))
                continue
            kc.execute_interactive(code, timeout=120, output_hook=lambda msg: None)
            time.sleep(0.5)
            u = uss(proc)
            last = next(r[1] for r in reversed(rows) if r[1] == r[1])
            rows.append((name, u, u - last))
        return rows
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


async def phase(
    url: str, sessions: int, changes: int, pause: float, keep: list | None, check: bool = True, on_ready=None
):
    return await run_load(
        url,
        sessions,
        changes,
        pause_s=pause,
        timeout=120,
        keep=keep,
        close=keep is None,
        seed=0 if pause == 0 else 100,
        check=check,
        on_ready=on_ready,
    )


class CpuMeter:
    """CPU seconds (user + system) of the server, its kernels and this process (the load
    generator) between :meth:`start` and :meth:`stop`."""

    def __init__(self, server: psutil.Process) -> None:
        self.server = server
        self.me = psutil.Process()
        self.t0: dict = {}
        self.used: dict[str, float] = {}

    @staticmethod
    def _cpu(p: psutil.Process) -> float:
        try:
            t = p.cpu_times()
        except psutil.Error:
            return 0.0
        return t.user + t.system

    def _now(self) -> dict:
        kids = {p.pid: self._cpu(p) for p in self.server.children(recursive=True)}
        return {"server": self._cpu(self.server), "client": self._cpu(self.me), "kernels": kids}

    def start(self) -> None:
        self.t0 = self._now()

    def stop(self) -> None:
        t1 = self._now()
        self.used = {
            "server": t1["server"] - self.t0["server"],
            "client": t1["client"] - self.t0["client"],
            "kernels": sum(c - self.t0["kernels"].get(pid, c) for pid, c in t1["kernels"].items()),
        }


async def close_all(sessions: list[WidgetSession]) -> None:
    await asyncio.gather(*(s.close() for s in sessions))


def fmt(x: float, nd: int = 0) -> str:
    return f"{x:.{nd}f}"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sessions", type=int, default=20)
    ap.add_argument("--changes", type=int, default=50)
    ap.add_argument("--pauses", default="0.5,2", help="mean pauses of the paced phases [s]")
    ap.add_argument(
        "--notebook",
        default="apps/saucer.ipynb",
        help="e.g. benchmarks/app_with_plots.ipynb: every panel open (plots, energy "
        "budget; the shape-space panel is always open)",
    )
    ap.add_argument("--no-breakdown", action="store_true", help="skip the kernel memory breakdown")
    ap.add_argument(
        "--no-floor",
        action="store_true",
        help="skip the floor: the same drag on benchmarks/floor_slider.ipynb",
    )
    a = ap.parse_args()
    load0 = os.getloadavg()
    print(
        f"# {a.sessions} sessions x {a.changes} changes; machine: {platform.machine()}, "
        f"{psutil.cpu_count()} cores, {psutil.virtual_memory().total / 2**30:.0f} GiB, "
        f"Python {platform.python_version()}; load average before: {load0[0]:.2f}",
        flush=True,
    )
    out: dict = {}
    print(f"# notebook: {a.notebook}", flush=True)
    with serve(a.notebook, name="bench-load") as server:
        server_uss0 = uss(server.proc)
        keep: list[WidgetSession] = []
        loop = asyncio.new_event_loop()
        try:
            t0 = time.monotonic()
            meter = CpuMeter(server.proc)
            drag = loop.run_until_complete(
                phase(server.url, a.sessions, a.changes, 0.0, keep, on_ready=meter.start)
            )
            meter.stop()
            out["drag"] = drag
            out["cpu"] = meter.used
            kernels = server.kernels()
            ids = {s.kernel_id for s in drag.sessions if s.kernel_id}
            session_uss = [uss(p) for kid, p in kernels.items() if kid in ids]
            session_pss = [pss(p) for kid, p in kernels.items() if kid in ids]
            out["server_uss"] = (server_uss0, uss(server.proc))
            loop.run_until_complete(close_all(keep))
            left = server.wait_kernels(lambda n: n <= 1, 120)
            out["left"] = left
            out["paced"] = []
            for pause in [float(x) for x in a.pauses.split(",") if x]:
                res = loop.run_until_complete(phase(server.url, a.sessions, a.changes, pause, None))
                out["paced"].append((pause, res))
                out["left2"] = server.wait_kernels(lambda n: n <= 1, 120)
            out["wall"] = time.monotonic() - t0
        finally:
            loop.close()
    if not a.no_floor:
        with serve("benchmarks/floor_slider.ipynb", name="bench-floor") as server:
            loop = asyncio.new_event_loop()
            try:
                meter = CpuMeter(server.proc)
                kept: list[WidgetSession] = []
                out["floor"] = loop.run_until_complete(
                    phase(server.url, a.sessions, a.changes, 0.0, kept, check=False, on_ready=meter.start)
                )
                meter.stop()  # before closing: the kernels' counters go with them
                out["floor_cpu"] = meter.used
                loop.run_until_complete(close_all(kept))
            finally:
                loop.close()
    breakdown = [] if a.no_breakdown else memory_breakdown()

    # ------------------------------------------------------------------ report
    d = out["drag"].summary()
    paced = [(pause, r.summary()) for pause, r in out["paced"]]
    runs = [out["drag"]] + [r for _, r in out["paced"]]
    per_server = (out["server_uss"][1] - out["server_uss"][0]) / max(1, a.sessions)
    mean_uss = statistics.fmean(session_uss) if session_uss else float("nan")
    total = sum(r.summary()["changes"] for r in runs)
    wrong = sum(r.summary()["wrong"] for r in runs)
    errors = sum(r.summary()["errors"] for r in runs)
    tracebacks = sum(r.summary()["tracebacks"] for r in runs)
    print(
        f"\nchanges answered {total} of {len(runs) * a.sessions * a.changes}; wrong readouts {wrong}; "
        f"errors {errors}; tracebacks {tracebacks}"
    )
    for r in runs:
        for s in r.sessions:
            for line in (s.errors + s.wrong)[:2]:
                print(f"  session {s.index}: {line}")
    print("\n| what | target | measured |\n|---|---|---|")
    print(
        f"| update latency, {a.sessions} sessions dragging at once (no pause): p50 / p90 / p99 / max "
        f"| p90 <= 150 ms | {fmt(d['p50_ms'])} / **{fmt(d['p90_ms'])}** / {fmt(d['p99_ms'])} / "
        f"{fmt(d['max_ms'])} ms |"
    )
    n_drag = max(1, d["changes"])
    cpu = {k: 1000 * x / n_drag for k, x in out["cpu"].items()}
    print(
        f"| CPU per change while dragging: kernels / server / load generator | | "
        f"{cpu['kernels']:.1f} / {cpu['server']:.1f} / {cpu['client']:.1f} ms "
        f"({sum(cpu.values()):.1f} ms on {psutil.cpu_count()} cores) |"
    )
    if "floor" in out:
        f = out["floor"].summary()
        fc = {k: 1000 * x / max(1, f["changes"]) for k, x in out["floor_cpu"].items()}
        print(
            f"| floor, same run: {a.sessions} sessions dragging a slider that sets one HTML "
            f"(`benchmarks/floor_slider.ipynb`): p50 / p90 | | {fmt(f['p50_ms'])} / "
            f"**{fmt(f['p90_ms'])}** ms; CPU per change {fc['kernels']:.1f} / {fc['server']:.1f} / "
            f"{fc['client']:.1f} ms |"
        )
        print(f"| app over floor (p90s), same run | | {d['p90_ms'] / f['p90_ms']:.2f} |")
    for pause, q in paced:
        print(
            f"| update latency, {a.sessions} sessions, pause after each readout uniform in "
            f"[0, {2 * pause:g}] s: p50 / p90 / p99 / max | p90 <= 150 ms | {fmt(q['p50_ms'])} / "
            f"**{fmt(q['p90_ms'])}** / {fmt(q['p99_ms'])} / {fmt(q['max_ms'])} ms |"
        )
    print(
        f"| changes answered with readouts equal to `evaluate` | all | {total - wrong} of "
        f"{len(runs) * a.sessions * a.changes} |"
    )
    print(
        f"| kernel USS per session: mean / min / max | <= 70 MB | **{fmt(mean_uss)}** / "
        f"{fmt(min(session_uss))} / {fmt(max(session_uss))} MiB "
        f"(mean {mean_uss * MiB / 1e6:.0f} MB; PSS mean "
        f"{fmt(statistics.fmean(session_pss))} MiB) |"
    )
    print(
        f"| server (Voila) USS: idle / with {a.sessions} sessions | | {fmt(out['server_uss'][0])} / "
        f"{fmt(out['server_uss'][1])} MiB ({per_server:.1f} MiB per session) |"
    )
    print(f"| sessions per GiB (kernel USS + server share) | | {1024 / (mean_uss + per_server):.1f} |")
    starts = [s.start_s for s in out["drag"].sessions if s.kernel_id]
    print(
        f"| session start, {a.sessions} page requests at once: first / median / last ready | | "
        f"{min(starts):.1f} / {percentile(starts, 50):.1f} / {max(starts):.1f} s |"
    )
    print(
        f"| session start rate ({a.sessions} requests at once) | | {d['start_rate_per_s']:.2f} sessions/s |"
    )
    print(f"| kernels left after closing all sessions (pool: 1) | 1 | {out['left']}, {out['left2']} |")
    print(f"\nwall time {out['wall']:.0f} s; load average after: {os.getloadavg()[0]:.2f}")
    print("\nKernel memory, imports one by one in a fresh kernel (USS, MiB):\n")
    print("| step | USS | + |\n|---|---|---|")
    for name, u, inc in breakdown:
        print(f"| {name} | {'' if u != u else f'{u:.1f}'} | {'' if inc != inc else f'{inc:+.1f}'} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
