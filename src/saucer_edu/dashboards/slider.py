"""An accessible slider for one parameter (the app's sliders).

A WAI-ARIA slider drawn in the browser (``static/slider.js``): it is named by the
parameter's label and speaks its value with the unit; arrows step, Shift + arrows make fine
steps (a tenth of a step), PageUp/PageDown ten steps, Home/End go to the ends; mouse, pen and
touch drag the thumb. ipywidgets' own slider has no accessible name and no fine steps.

What the browser may send is declared here for :mod:`saucer_edu.dashboards.guard`:
``value`` only, a JSON number within ``[min, max]``.
"""

from __future__ import annotations

import math
from pathlib import Path

import anywidget
import traitlets

from .guard import _slider_value

__all__ = ["ParamSlider", "decimals_for"]

_STATIC = Path(__file__).resolve().parents[1] / "static"


def decimals_for(step: float) -> int:
    """Decimals that show a fine step (``step / 10``) of a slider.

    Parameters
    ----------
    step : float
        Slider step [unit of the parameter].

    Returns
    -------
    int
        Number of decimals, 0 to 10.
    """
    if not (math.isfinite(step) and step > 0):
        raise ValueError(f"step must be finite and > 0, got {step!r}")
    return int(min(10, max(0, math.ceil(-math.log10(step / 10) - 1e-9))))


class ParamSlider(anywidget.AnyWidget):
    """A slider with ``value`` in ``[min, max]`` on a grid of ``step / 10``.

    Parameters
    ----------
    value, min, max, step : float
        Value, range and (coarse) step [unit of the parameter].
    label : str
        Accessible name (the parameter's label, e.g. ``"φ̂"``).
    unit : str
        Unit spoken after the value (``"rad"``).
    tooltip : str
        One line shown on hover.
    """

    _esm = _STATIC / "slider.js"
    _css = _STATIC / "slider.css"
    #: the guard's allow-list: the browser may send ``value`` (a number in range), nothing else
    _browser_writable = {"value": _slider_value}

    #: no echo: the browser's own move needs no confirmation (the kernel sends the value back
    #: only when it changes it, as for a preset), one message less per change
    value = traitlets.Float(0.0).tag(sync=True, echo_update=False)
    min = traitlets.Float(0.0).tag(sync=True)
    max = traitlets.Float(1.0).tag(sync=True)
    step = traitlets.Float(0.01).tag(sync=True)
    label = traitlets.Unicode("").tag(sync=True)
    unit = traitlets.Unicode("").tag(sync=True)
    decimals = traitlets.Int(3).tag(sync=True)
    tooltip = traitlets.Unicode("").tag(sync=True)

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        if not (math.isfinite(self.min) and math.isfinite(self.max) and self.min < self.max):
            raise ValueError(f"min and max must be finite with min < max, got {self.min!r}, {self.max!r}")
        self.decimals = decimals_for(self.step)

    @traitlets.validate("value")
    def _clamp(self, proposal):
        v = float(proposal["value"])
        if not math.isfinite(v):
            raise traitlets.TraitError(f"value must be finite, got {v!r}")
        return min(max(v, self.min), self.max)
