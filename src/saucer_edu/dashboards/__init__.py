"""The app: widgets composed and wired to :mod:`saucer_edu.state`.

* :mod:`~saucer_edu.dashboards.app` -- :class:`Dashboard`, the whole app: wiring only;
* :mod:`~saucer_edu.dashboards.layout` -- the page, built in small functions;
* :mod:`~saucer_edu.dashboards.markup` -- the HTML of the readouts, links and captions;
* :mod:`~saucer_edu.dashboards.param_control` -- :class:`ParamControl`, one parameter's
  slider and number box;
* :mod:`~saucer_edu.dashboards.parts` -- the style sheet, shared layouts, boxes, buttons;
* :mod:`~saucer_edu.dashboards.exports` -- CSV/GIF/PNG downloads, one at a time.

The widgets themselves (view, charts, slider, guard) are in :mod:`saucer_edu.widgets`.
Nothing here imports :mod:`saucer_edu.core` (the physics is reached through
:mod:`saucer_edu.state`) or :mod:`saucer_edu.serving` (the app notebook wires serving).
"""

from .app import Dashboard
from .param_control import ParamControl

__all__ = ["Dashboard", "ParamControl"]
