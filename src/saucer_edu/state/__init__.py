"""The app's view model: pure Python on top of :mod:`saucer_edu.core`, no widgets.

One concern a module:

* :mod:`~saucer_edu.state.registry` -- :class:`Param` and :data:`PARAMS`, every number a
  student can set (label, unit, bounds, step, URL key, format), and the choices;
* :mod:`~saucer_edu.state.app_state` -- :class:`AppState`, validated, its URL form, the
  paper's presets;
* :mod:`~saucer_edu.state.evaluation` -- :func:`evaluate`: a :class:`Summary` of what the app
  shows for one state;
* :mod:`~saucer_edu.state.readouts` -- the readouts' texts;
* :mod:`~saucer_edu.state.panels` -- the data of the shape-space panel and of the charts.

``import saucer_edu.state as st`` gives every public name of them (``st.AppState``,
``st.evaluate``, ``st.readout_texts``, ...).
"""

from .app_state import (
    PRESET_LABELS,
    AppState,
    most_efficient_state,
    preset_caption,
    preset_label,
    preset_names,
    preset_state,
    preset_tooltip,
)
from .evaluation import DRAG_PERIODS, Summary, actuator_in_lab, axis_snapped, evaluate
from .panels import (
    PATH_PERIODS,
    SHAPE_GRID,
    SHAPE_SAMPLES,
    Chart,
    Series,
    ShapePanel,
    charts,
    shape_panel,
)
from .readouts import READOUTS, Readout, readout_texts, readouts
from .registry import (
    CHOICES,
    GAITS,
    HARMONICS,
    K_CHOICES,
    MAX_TEXT,
    PARAMS,
    ROBOT_MODES,
    UNITS,
    Param,
    label,
    params_in,
)

__all__ = [
    "CHOICES",
    "DRAG_PERIODS",
    "GAITS",
    "HARMONICS",
    "K_CHOICES",
    "MAX_TEXT",
    "PARAMS",
    "PATH_PERIODS",
    "PRESET_LABELS",
    "READOUTS",
    "ROBOT_MODES",
    "SHAPE_GRID",
    "SHAPE_SAMPLES",
    "UNITS",
    "AppState",
    "Chart",
    "Param",
    "Readout",
    "Series",
    "ShapePanel",
    "Summary",
    "actuator_in_lab",
    "axis_snapped",
    "charts",
    "evaluate",
    "label",
    "most_efficient_state",
    "params_in",
    "preset_caption",
    "preset_label",
    "preset_names",
    "preset_state",
    "preset_tooltip",
    "readout_texts",
    "readouts",
    "shape_panel",
]
