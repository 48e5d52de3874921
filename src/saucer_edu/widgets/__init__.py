"""Widgets that depend on no app module: each draws what it is sent and owns that data.

* :mod:`~saucer_edu.widgets.view` -- :class:`SaucerView`, the animated view (and the
  shape-space panel beside it);
* :mod:`~saucer_edu.widgets.charts` -- :class:`ChartsView`, charts drawn in the browser;
* :mod:`~saucer_edu.widgets.slider` -- :class:`ParamSlider`, an accessible slider with its
  number box;
* :mod:`~saucer_edu.widgets.guard` -- :class:`BrowserGuard`, the allow-list of what the
  browser may send to the models of an app;
* :mod:`~saucer_edu.widgets.mission` -- :class:`MissionView`, a mission's course and routes,
  drawn and played in the browser.

The app (:mod:`saucer_edu.dashboards`) and the lecture widgets
(:mod:`saucer_edu.lecture_widgets`) compose them. The names below are imported on first use,
so ``import saucer_edu.widgets.guard`` loads no anywidget.
"""

from __future__ import annotations

import importlib
from typing import Any

_WHERE = {
    "SaucerView": "view",
    "pack_frames": "view",
    "unpack_frames": "view",
    "pack_shape": "view",
    "FIELDS": "view",
    "ChartsView": "charts",
    "pack_charts": "charts",
    "ParamSlider": "slider",
    "BrowserGuard": "guard",
    "name_for_messages": "guard",
    "MissionView": "mission",
    "pack_path": "mission",
}

__all__ = sorted(_WHERE)


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_WHERE))
