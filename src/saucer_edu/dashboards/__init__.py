"""Widget dashboards: the app, its building blocks, what the browser may change, exports.

* :mod:`~saucer_edu.dashboards.app` -- :class:`Dashboard`, the whole app;
* :mod:`~saucer_edu.dashboards.widgets` -- shared layouts, :class:`ParamControl`;
* :mod:`~saucer_edu.dashboards.guard` -- :class:`BrowserGuard`, the one allow-list of
  browser messages for every model of an app (other panels opt in with it);
* :mod:`~saucer_edu.dashboards.exports` -- CSV/GIF/PNG downloads, one at a time.

Nothing here imports :mod:`saucer_edu.serving`: the app notebook wires serving concerns.
"""

from .app import Dashboard
from .guard import BrowserGuard
from .widgets import ParamControl

__all__ = ["BrowserGuard", "Dashboard", "ParamControl"]
