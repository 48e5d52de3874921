"""Every axis of every figure the notebooks and the app draw carries a unit or says "dimensionless".

Three sources of figures: the lecture notebooks (executed here with a hook that reads each
figure's axes when it is shown), the lecture widgets and the plotting functions (drawn here),
and the app's plots panel (the chart specs of ``saucer_edu.state``, drawn in the browser from
these labels). An axis needs a label only where it shows numbers: an axis with its ticks off, a
picture drawn with ``axis("off")``, or a categorical axis (bar names) is left alone.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import matplotlib
import nbclient
import nbformat
import pytest

pytestmark = pytest.mark.slow  # draws every figure of the notebooks, widgets and plots

matplotlib.use("Agg")
from matplotlib.figure import Figure  # noqa: E402

import saucer_edu as se  # noqa: E402
from saucer_edu import lecture_widgets as lw  # noqa: E402
from saucer_edu import plots  # noqa: E402
from saucer_edu import state as st  # noqa: E402
from support import run_node  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
LECTURES = sorted((ROOT / "notebooks").glob("*.ipynb"))
UNIT = re.compile(r"\[[^\]]+\]|dimensionless")

#: reads the axes of a figure: what must carry a unit (also run inside the notebooks' kernel)
AXES_READER = r"""
import re as _re
_NUMERIC = _re.compile(r"^[\s$\\{}()\d.,−+\-^eπ/×]*(mathdefault)?[\s$\\{}()\d.,−+\-^eπ/×]*$")
def _axes_needing_units(fig):
    fig.canvas.draw()
    out = []
    for ax in fig.axes:
        if not ax.axison:
            continue
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            ticks = [t.get_text() for t in axis.get_ticklabels() if t.get_visible() and t.get_text()]
            if not axis.get_visible() or not ticks or not all(_NUMERIC.match(t) for t in ticks):
                continue
            out.append((ax.get_title(), name, axis.get_label().get_text()))
    return out
"""
_ns: dict = {}
exec(AXES_READER, _ns)  # noqa: S102 - our own code, also run inside the notebooks' kernel
_axes_needing_units = _ns["_axes_needing_units"]

HOOK = (
    AXES_READER
    + r"""
import json as _json
import matplotlib.backend_bases as _bb
_SEEN = []
_print_figure = _bb.FigureCanvasBase.print_figure
def _recording_print_figure(self, *args, **kwargs):
    _SEEN.extend(_axes_needing_units(self.figure))
    return _print_figure(self, *args, **kwargs)
_bb.FigureCanvasBase.print_figure = _recording_print_figure
"""
)


def _missing(found) -> list:
    return [f for f in found if not UNIT.search(f[2])]


@pytest.mark.parametrize("path", LECTURES, ids=[p.stem for p in LECTURES])
def test_every_notebook_axis_has_a_unit(path):
    nb = nbformat.read(path, as_version=4)
    nb.cells.insert(0, nbformat.v4.new_code_cell(HOOK))
    nb.cells.append(nbformat.v4.new_code_cell("print('AXES' + _json.dumps(_SEEN))"))
    nbclient.NotebookClient(
        nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}
    ).execute()
    text = "".join(o.get("text", "") for o in nb.cells[-1].outputs)
    found = json.loads(text.split("AXES", 1)[1])
    assert len(found) >= 4, f"{path.name}: the hook saw only {len(found)} axes"
    assert _missing(found) == [], f"{path.name}: axes without a unit (title, axis, label)"


WIDGETS = {
    "added_mass": {},
    "tumbling": {},
    "rail": {},
    "bessel": {"phi_hat": 4.0},
    "epsilon": {},
    "engineering": {},
    "smooth_start_k": {"k": 5},
}


@pytest.mark.parametrize("name", list(WIDGETS))
def test_every_lecture_widget_axis_has_a_unit(name):
    w = getattr(lw, name)()
    w.set(**WIDGETS[name])
    fig = Figure(figsize=(6.4, 3.6), layout="constrained")
    w._draw(w.result, fig)
    found = _axes_needing_units(fig)
    assert found, name
    assert _missing(found) == [], name


def test_every_plotting_function_axis_has_a_unit():
    R = se.examples.default_robot()
    g = se.examples.simplest_zigzag(0.3, 1.84, 1.0)
    tr = se.simulate(R, g, periods=2)
    si = se.examples.presets()["ex6-engineering"]
    tr_si = se.simulate(si.robot, si.gait, omega=si.omega, periods=1)
    figs = [
        plots.trajectory(tr),
        plots.trajectory(tr_si, units="m"),
        plots.speed_vs_phi_hat(R, g),
        plots.energy_split(tr),
        plots.sigma_of_tau(R, g),
        plots.robot_diagram(),
    ]
    for fig in figs:
        assert _missing(_axes_needing_units(fig)) == []


@pytest.mark.parametrize("query", ["", "preset=ex6-engineering", "preset=tumbling"])
def test_every_app_chart_axis_has_a_unit(query):
    s = st.evaluate(st.AppState.from_query(query) if query else st.AppState())
    for c in st.charts(s):
        numeric = {"xy": ("x", "y"), "bars": ("y",), "hbars": ("x",)}[c.kind]
        for name in numeric:
            label = c.xlabel if name == "x" else c.ylabel
            assert UNIT.search(label), (query, c.key, name, label)


#: the engine's lecture pictures (js/lecture/pictures.js) at the same settings: which axes show
#: numbers (no categorical ticks) and their labels
JS_PICTURES = r"""
import { lectureUpdate } from "./js/engine/lectures.js";
import { PICTURES } from "./js/lecture/pictures.js";
const cases = JSON.parse(process.argv[1]);
const out = {};
for (const [key, sliders, values] of cases) {
  const r = lectureUpdate(key, sliders, values);
  if (r.error) throw new Error(`${key}: ${r.error}`);
  out[key] = PICTURES[key].draw(r.result).panels.map((p) => ({
    x: p.xticks ? null : p.xlabel || "",
    y: p.yticks ? null : p.ylabel || "",
  }));
}
process.stdout.write(JSON.stringify(out));
"""


def test_every_axis_of_the_lecture_pictures_drawn_in_the_browser_has_a_unit(node):
    """The course site draws the lecture widgets in the browser (js/lecture/pictures.js): every
    axis that shows numbers there carries a unit too (the browser test reads them off the page)."""
    cases = []
    for name in sorted(lw.BROWSER_ENGINE):
        w = getattr(lw, name)()
        w.set(**WIDGETS.get(name, {}))  # the others at their start values
        sliders = [{"name": s.name, "label": s.label, "min": s.min, "max": s.max} for s in w._spec]
        cases.append([name, sliders, w.values()])
    pictures = run_node(node, JS_PICTURES, json.dumps(cases))
    assert set(pictures) == set(lw.BROWSER_ENGINE)
    for name, panels in pictures.items():
        labels = [lab for p in panels for lab in (p["x"], p["y"]) if lab is not None]
        assert labels, name
        assert [lab for lab in labels if not UNIT.search(lab)] == [], name
