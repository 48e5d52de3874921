"""Charts drawn in the browser (an anywidget): the app's plots panel.

The kernel sends every chart of a state **once** per change: one binary buffer of float64
numbers (:attr:`ChartsView.data`) and a small JSON description of what each slice of it is
(:attr:`ChartsView.spec`). Axes, ticks, labels and bars are drawn on ``<canvas>`` elements
by ``static/charts.js``; nothing is sent back to the kernel. matplotlib stays for notebook
figures and exports (:mod:`saucer_edu.plots`).

Wire format: ``spec`` is a list of charts ``{key, title, xlabel, ylabel, kind, categories,
xticks, equal, log, note, series: [{name, style, color, x: [offset, n], y: [offset, n]}]}``;
``offset`` and ``n`` count float64 numbers in ``data`` (little-endian).

One message for every picture: a ``ChartsView`` given a ``source`` (the app's
:class:`~saucer_edu.view.SaucerView`) draws that widget's ``chart_data`` and ``chart_spec``
instead of its own ``data`` and ``spec``, so the charts of a change travel in the view's
message and the browser paints them in the same frame as the view (two messages are
handled one animation frame apart).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import anywidget
import numpy as np
import traitlets

from .state import Chart

__all__ = ["ChartsView", "pack_charts"]

_STATIC = Path(__file__).parent / "static"


def pack_charts(charts: Sequence[Chart]) -> tuple[bytes, list[dict]]:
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
            series.append({"name": s.name, "style": s.style, "color": s.color,
                           "x": put(s.x), "y": put(s.y)})
        spec.append({"key": c.key, "title": c.title, "xlabel": c.xlabel, "ylabel": c.ylabel,
                     "kind": c.kind, "categories": list(c.categories),
                     "xticks": [[float(v), t] for v, t in c.xticks], "equal": c.equal,
                     "log": c.log, "note": c.note, "series": series})
    data = np.concatenate(chunks).tobytes() if chunks else b""
    return data, spec


class ChartsView(anywidget.AnyWidget):
    """A row of charts drawn in the browser from arrays sent once per change.

    Parameters
    ----------
    source : anywidget.AnyWidget, optional
        A widget with traits ``chart_data`` and ``chart_spec`` (the app's view) that carries
        the charts in its own messages; ``None`` (the default): this widget's ``data`` and
        ``spec``. Set it when the widget is made; the browser reads it once.

    The browser never writes to this widget (the app's guard lets nothing through).
    """

    _esm = _STATIC / "charts.js"
    _css = _STATIC / "charts.css"

    data = traitlets.Bytes(b"", help="float64 LE numbers of every series").tag(sync=True)
    spec = traitlets.List(traitlets.Dict(), default_value=[],
                          help="charts: what each slice of data is").tag(sync=True)
    projector = traitlets.Bool(False, help="large type and thick lines").tag(sync=True)
    source = anywidget.WidgetTrait().tag(sync=True)

    @traitlets.validate("source")
    def _source_carries_charts(self, proposal):
        w = proposal["value"]
        if w is not None and not (w.has_trait("chart_data") and w.has_trait("chart_spec")):
            raise traitlets.TraitError(
                f"source must have traits chart_data and chart_spec, got {type(w).__name__}")
        return w

    def set_charts(self, charts: Sequence[Chart]) -> None:
        """Send ``charts`` in one message."""
        self.set_packed(*pack_charts(charts))

    def set_packed(self, data: bytes, spec: list[dict]) -> None:
        """Send charts already packed by :func:`pack_charts`, in one message (the
        source's, when there is one)."""
        if self.source is not None:
            with self.source.hold_sync():
                self.source.chart_spec = spec
                self.source.chart_data = data
            return
        with self.hold_sync():
            self.spec = spec
            self.data = data

    def packed(self) -> tuple[bytes, list[dict]]:
        """The buffer and the description drawn now (the source's, when there is one)."""
        if self.source is not None:
            return self.source.chart_data, list(self.source.chart_spec)
        return self.data, list(self.spec)

    def charts(self) -> dict[str, dict]:
        """``{key: chart}`` of what is on screen, each series' ``x`` and ``y`` as arrays
        (tests and notebooks compare them with the library)."""
        data, spec = self.packed()
        arr = np.frombuffer(data, dtype="<f8")
        out = {}
        for c in spec:
            c2 = dict(c)
            c2["series"] = [{**s, "x": arr[s["x"][0]:s["x"][0] + s["x"][1]],
                             "y": arr[s["y"][0]:s["y"][0] + s["y"][1]]} for s in c["series"]]
            out[c["key"]] = c2
        return out
