"""The mission course and the sailed routes, drawn in the browser (an anywidget).

The kernel sends the course of a level once (:attr:`MissionView.course`, JSON: buoys, gates
with their posts, a dock, the hull's semi-axes and the actuator's radius) and each sailed route
once (:attr:`MissionView.path` for the student's, :attr:`MissionView.plan` for the planner's:
:func:`pack_path`). Playback (play, pause, restart, keys on the canvas) runs in
``static/mission.js``; the browser writes nothing back. The verdict in words
(:attr:`MissionView.status`) is announced in a polite live region.

Used by the app's mission mode (:mod:`saucer_edu.mission`); it depends on no app module.
"""

from __future__ import annotations

import math
from pathlib import Path

import anywidget
import numpy as np
import traitlets

__all__ = ["MAX_SENT", "PATH_ROWS", "MissionView", "pack_path"]

_STATIC = Path(__file__).resolve().parents[1] / "static"
#: Most samples of a path sent to the browser (a route is thinned to this).
MAX_SENT = 4000
#: Rows of a path, in the order of :func:`pack_path` (js/mission/course.js reads them so).
PATH_ROWS = ("t", "X", "Y", "phi", "xi", "eta")


def pack_path(tr: object) -> tuple[bytes, int]:
    """A trajectory's rows :data:`PATH_ROWS` (attributes of ``tr``, e.g. a
    :class:`~saucer_edu.Trajectory`) as float64 little-endian bytes, row-major, and their
    number of samples (thinned to at most :data:`MAX_SENT`; the last sample is kept)."""
    t = np.asarray(tr.t, dtype=float)  # type: ignore[attr-defined]
    n = t.size
    step = max(1, math.ceil(n / MAX_SENT))
    idx = np.arange(0, n, step)
    if idx[-1] != n - 1:
        idx = np.append(idx, n - 1)
    rows = [np.asarray(getattr(tr, k), dtype=float)[idx] for k in PATH_ROWS]
    return np.ascontiguousarray(np.vstack(rows), dtype="<f8").tobytes(), int(idx.size)


class MissionView(anywidget.AnyWidget):
    """The course and the sailed routes, drawn in the browser; playback there too.

    Nothing is written back by the browser: the traits flow from the kernel only.
    """

    _esm = _STATIC / "mission.js"
    _css = _STATIC / "mission.css"

    course = traitlets.Dict({}, help="the level's course ({} = none)").tag(sync=True)
    path = traitlets.Bytes(b"", help="the student's route: pack_path()").tag(sync=True)
    path_samples = traitlets.Int(0).tag(sync=True)
    plan = traitlets.Bytes(b"", help="the planner's route: pack_path()").tag(sync=True)
    plan_samples = traitlets.Int(0).tag(sync=True)
    period = traitlets.Float(2 * math.pi, help="one period [s]").tag(sync=True)
    seconds_per_period = traitlets.Float(0.6, help="wall-clock seconds a period takes").tag(sync=True)
    status = traitlets.Unicode("", help="the verdict in words (announced)").tag(sync=True)
