"""Charts drawn in the browser (an anywidget): the app's plots panel.

The kernel sends every chart of a state **once** per change: one binary buffer of float64
numbers (:attr:`ChartsView.data`) and a small JSON description of what each slice of it is
(:attr:`ChartsView.spec`), in one message. Axes, ticks, labels and bars are drawn on
``<canvas>`` elements by ``static/charts.js``; nothing is sent back to the kernel. matplotlib
stays for notebook figures and exports (:mod:`saucer_edu.plots`).

Wire format: ``spec`` is a list of charts ``{key, title, xlabel, ylabel, kind, categories,
xticks, equal, log, note, series: [{name, style, color, x: [offset, n], y: [offset, n]}]}``;
``offset`` and ``n`` count float64 numbers in ``data`` (little-endian).

What a chart is (:class:`ChartData`, :class:`SeriesData`) is declared here as a protocol: any
object with those attributes can be drawn (the app's :class:`saucer_edu.state.Chart`).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Protocol

import anywidget
import numpy as np
import traitlets

__all__ = ["ChartData", "ChartsView", "SeriesData", "pack_charts"]

_STATIC = Path(__file__).resolve().parents[1] / "static"


class SeriesData(Protocol):
    """One series of a chart: ``y`` against ``x`` (bars: ``x`` unused)."""

    name: str  #: legend text
    x: np.ndarray
    y: np.ndarray
    style: str  #: "line", "point" or "bar"
    color: str  #: an Okabe-Ito colour name (js/shared/theme.js ``OI``)


class ChartData(Protocol):
    """One chart: ``kind`` "xy" (lines and points), "bars" (vertical, one per category) or
    "hbars" (horizontal, one per category, value axis logarithmic when ``log``)."""

    key: str
    title: str
    xlabel: str
    ylabel: str
    series: Sequence[SeriesData]
    kind: str
    categories: Sequence[str]
    xticks: Sequence[tuple[float, str]]
    equal: bool
    log: bool
    note: str


def pack_charts(charts: Sequence[ChartData]) -> tuple[bytes, list[dict]]:
    """The buffer and the description of ``charts`` (see the module docstring)."""
    chunks: list[np.ndarray] = []
    offset = 0
    spec = []

    def put(a: np.ndarray) -> list[int]:
        nonlocal offset
        arr = np.asarray(a, dtype="<f8").ravel()
        if not np.all(np.isfinite(arr)):
            raise ValueError("a chart series contains NaN or infinite values")
        chunks.append(arr)
        offset += arr.size
        return [offset - arr.size, int(arr.size)]

    for c in charts:
        series = []
        for s in c.series:
            if np.size(s.x) != np.size(s.y):
                raise ValueError(f"series {s.name!r} of chart {c.key!r}: x and y differ in length")
            series.append({"name": s.name, "style": s.style, "color": s.color, "x": put(s.x), "y": put(s.y)})
        spec.append(
            {
                "key": c.key,
                "title": c.title,
                "xlabel": c.xlabel,
                "ylabel": c.ylabel,
                "kind": c.kind,
                "categories": list(c.categories),
                "xticks": [[float(v), t] for v, t in c.xticks],
                "equal": c.equal,
                "log": c.log,
                "note": c.note,
                "series": series,
            }
        )
    data = np.concatenate(chunks).tobytes() if chunks else b""
    return data, spec


class ChartsView(anywidget.AnyWidget):
    """A row of charts drawn in the browser from arrays sent once per change.

    The browser never writes to this widget (the app's guard lets nothing through).
    """

    _esm = _STATIC / "charts.js"
    _css = _STATIC / "charts.css"

    data = traitlets.Bytes(b"", help="float64 LE numbers of every series").tag(sync=True)
    spec = traitlets.List(traitlets.Dict(), default_value=[], help="charts: what each slice of data is").tag(
        sync=True
    )
    projector = traitlets.Bool(False, help="large type and thick lines").tag(sync=True)

    def set_packed(self, data: bytes, spec: list[dict], **traits: object) -> None:
        """Send charts packed by :func:`pack_charts` in one message, with other traits of
        this widget (``projector=``) in the same message."""
        with self.hold_sync():
            for k, v in traits.items():
                if not self.has_trait(k) or k in ("data", "spec"):
                    raise TypeError(f"set_packed() got an unknown trait: {k}")
                setattr(self, k, v)
            self.spec = spec
            self.data = data

    def packed(self) -> tuple[bytes, list[dict]]:
        """The buffer and the description drawn now."""
        return self.data, list(self.spec)

    def charts(self) -> dict[str, dict]:
        """``{key: chart}`` of what is on screen, each series' ``x`` and ``y`` as arrays
        (tests and notebooks compare them with the library)."""
        data, spec = self.packed()
        arr = np.frombuffer(data, dtype="<f8")
        out = {}
        for c in spec:
            c2 = dict(c)
            c2["series"] = [
                {
                    **s,
                    "x": arr[s["x"][0] : s["x"][0] + s["x"][1]],
                    "y": arr[s["y"][0] : s["y"][0] + s["y"][1]],
                }
                for s in c["series"]
            ]
            out[c["key"]] = c2
        return out
