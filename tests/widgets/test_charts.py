"""The charts widget (saucer_edu.widgets.charts): what pack_charts sends is what it draws; its
bundle never writes to the kernel."""

from __future__ import annotations

import re

import pytest

from saucer_edu import state as st
from saucer_edu.dashboards import Dashboard


def test_charts_bundle_never_writes_to_the_kernel():
    from saucer_edu.widgets.charts import ChartsView

    w = ChartsView()
    assert re.search(r"export default|export \{[^}]*\bas default\b", w._esm)
    assert ".saucer-charts" in w._css
    assert "save_changes(" not in w._esm and "model.set(" not in w._esm


def test_charts_are_drawn_from_what_pack_charts_sends():
    from saucer_edu.widgets.charts import ChartsView, pack_charts

    d = Dashboard(plots=True)
    w = ChartsView()
    w.set_packed(*pack_charts(st.charts(d.summary)), projector=True)
    assert w.projector and w.data == d.charts_view.data and w.spec == d.charts_view.spec
    assert list(w.charts()) == list(d.charts_view.charts())
    with pytest.raises(TypeError, match="unknown trait: colour"):
        w.set_packed(b"", [], colour="red")
