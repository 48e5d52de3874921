"""Downloads of the app: the trajectory as CSV, one period as a GIF, the path as a PNG.

A shared server must not be stalled by a flood of clicks: :class:`Exporter` makes at most
one export at a time per app (per student session), in a worker thread so the kernel keeps
answering; a click that arrives while one is being made, or within :data:`MIN_INTERVAL`
of the last accepted click, is dropped with a message. Time is counted from when a click
*arrives* (the kernel handles it at once, the work runs elsewhere). A GIF is bounded in
frames and in time (:data:`GIF_TIME_LIMIT`).
"""

from __future__ import annotations

import asyncio
import base64
import io
import os
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from .. import state as st

__all__ = ["GIF_TIME_LIMIT", "KINDS", "MIN_INTERVAL", "PNG_PERIODS", "ExportTooSlow", "Exporter", "encode"]

MIN_INTERVAL = 1.0  #: least time between two accepted export clicks of one app [s]
GIF_TIME_LIMIT = 20.0  #: a GIF taking longer to draw is abandoned [s]
PNG_PERIODS = st.PATH_PERIODS  #: periods of the "path PNG" export (its button says so)
#: kind -> (MIME type, file name)
KINDS = {
    "csv": ("text/csv", "saucer_trajectory.csv"),
    "gif": ("image/gif", "saucer_period.gif"),
    "png": ("image/png", "saucer_path.png"),
}


class ExportTooSlow(RuntimeError):
    """An export took longer than its time limit."""


def encode(summary: st.Summary, kind: str) -> bytes:
    """The file of one export (``kind`` one of :data:`KINDS`) for what is on screen."""
    if kind == "csv":
        return _csv(summary).encode()
    if kind == "gif":
        return _gif(summary)
    if kind == "png":
        return _png(summary)
    raise ValueError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}")


def download_link(kind: str, data: bytes) -> str:
    """A data-URL download link for the file."""
    mime, fname = KINDS[kind]
    b64 = base64.b64encode(data).decode()
    return (
        f'<a class="saucer-download-{kind}" download="{fname}" '
        f'href="data:{mime};base64,{b64}">Download {fname}</a> ({len(data) / 1024:.0f} KB)'
    )


class Exporter:
    """One export at a time for one app.

    Parameters
    ----------
    deliver : callable
        ``deliver(kind, data, error)`` with the file (``error`` "" ) or a message (``data``
        b""); called in the kernel's event loop when there is one, else in the worker.
    refuse : callable
        Called with a message when a click is dropped.
    """

    def __init__(self, deliver: Callable[[str, bytes, str], None], refuse: Callable[[str], None]) -> None:
        self._deliver = deliver
        self._refuse = refuse
        self._lock = threading.Lock()
        self._busy = False
        self._last = -1e9
        self._pool: ThreadPoolExecutor | None = None
        self.made = 0  #: files made so far
        self.dropped = 0  #: clicks dropped so far

    @property
    def busy(self) -> bool:
        """An export is being made now."""
        return self._busy

    def _admit(self) -> bool:
        now = time.monotonic()  # the click's arrival: the kernel runs this as it comes in
        with self._lock:
            if self._busy:
                why = "An export is being made; this click was dropped. Wait for the link."
            elif now - self._last < MIN_INTERVAL:
                why = f"One export per {MIN_INTERVAL:g} s; this click was dropped."
            else:
                self._busy, self._last = True, now
                return True
        self.dropped += 1
        self._refuse(why)
        return False

    def _finish(self) -> None:
        with self._lock:
            self._busy = False

    def run(self, summary: st.Summary, kind: str) -> bytes | None:
        """Make the file now, in this thread (notebook code, tests); None if dropped."""
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}")
        if not self._admit():
            return None
        try:
            data = encode(summary, kind)
            self.made += 1
            return data
        finally:
            self._finish()

    def start(self, summary: st.Summary, kind: str, loop: asyncio.AbstractEventLoop | None) -> bool:
        """Make the file in the worker thread (a click in the app); False if dropped."""
        if kind not in KINDS or not self._admit():
            return False
        if self._pool is None:
            self._pool = ThreadPoolExecutor(1, thread_name_prefix="saucer-export")

        def work() -> None:
            data, error = b"", ""
            try:
                data = encode(summary, kind)
                self.made += 1
            except ExportTooSlow:
                error = "The GIF took too long to make on this server; try the CSV or PNG."
            except Exception as e:  # noqa: BLE001 - the app must keep working
                error = f"Export failed ({type(e).__name__})."

            def done() -> None:
                try:
                    self._deliver(kind, data, error)
                finally:
                    self._finish()  # busy until the link is out: one export in flight

            if loop is not None and not loop.is_closed():
                loop.call_soon_threadsafe(done)
            else:
                done()

        self._pool.submit(work)
        return True

    def wait(self, timeout: float = 60.0) -> bool:
        """Wait until no export is being made (tests); True if none is."""
        end = time.monotonic() + timeout
        while self._busy and time.monotonic() < end:
            time.sleep(0.01)
        return not self._busy


def _csv(s: st.Summary, periods: int = 4, samples: int = 2001) -> str:
    tr = s.over(periods, samples)
    cols = ["t", "tau", "X", "Y", "phi", "xi", "eta", "sigma", "spin", "X0", "Y0", "U_star", "V_star"]
    arr = np.column_stack([getattr(tr, c) for c in cols])
    buf = io.StringIO()
    buf.write(f"# saucer_edu trajectory; state: {s.state.to_query()}\n")
    np.savetxt(buf, arr, delimiter=",", header=",".join(cols), comments="", fmt="%.10g")
    return buf.getvalue()


def path_figure(s: st.Summary):
    """The figure of the "path PNG" export: the path over :data:`PNG_PERIODS` periods."""
    from .. import plots

    tr = s.over(PNG_PERIODS, 200 * PNG_PERIODS + 1)
    fig = plots.trajectory(tr, units=s.length_unit)
    fig.axes[0].set_title(f"path over {PNG_PERIODS} periods")
    return fig


def _png(s: st.Summary) -> bytes:
    fig = path_figure(s)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120)
    return buf.getvalue()


def _gif(s: st.Summary, frames: int = 40, time_limit: float | None = None) -> bytes:
    """One period as an animated GIF (matplotlib + Pillow); :class:`ExportTooSlow` once
    drawing takes longer than ``time_limit`` [s] (default :data:`GIF_TIME_LIMIT`)."""
    import tempfile

    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.figure import Figure
    from matplotlib.patches import Ellipse

    from .. import plots

    tr = s.over(1, frames + 1)
    ax_x, ax_y = st.actuator_in_lab(tr)
    axes = s.drawn_semi_axes
    fig = Figure(figsize=(4, 4), dpi=80)
    ax = fig.add_subplot()
    pad = max(axes) * 1.3
    ax.set_xlim(tr.X.min() - pad, tr.X.max() + pad)
    ax.set_ylim(tr.Y.min() - pad, tr.Y.max() + pad)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    body = Ellipse((0, 0), 2 * axes[0], 2 * axes[1], fill=False, ec=plots.PALETTE["body"], lw=2)
    ax.add_patch(body)
    (trail,) = ax.plot([], [], color=plots.PALETTE["trail"], lw=2)
    (act,) = ax.plot([], [], "o", color=plots.PALETTE["actuator"], ms=8)

    deadline = time.monotonic() + (GIF_TIME_LIMIT if time_limit is None else time_limit)

    def draw(i: int):
        if time.monotonic() > deadline:
            raise ExportTooSlow("the GIF took too long to draw")
        body.set_center((tr.X[i], tr.Y[i]))
        body.set_angle(np.degrees(tr.phi[i]))
        trail.set_data(tr.X[: i + 1], tr.Y[: i + 1])
        act.set_data([ax_x[i]], [ax_y[i]])
        return body, trail, act

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "saucer.gif")
        try:
            anim.save(path, writer=PillowWriter(fps=20))
        except Exception as e:  # matplotlib's clean-up may raise its own error over ours
            if time.monotonic() > deadline:
                raise ExportTooSlow("the GIF took too long to draw") from e
            raise
        with open(path, "rb") as fh:
            return fh.read()
