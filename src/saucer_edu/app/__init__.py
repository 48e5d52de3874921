"""The Voila app as package data: the notebook, its Voila settings and its template.

Everything the served app needs ships inside the installed package, so ``saucer-edu app``
serves it from any folder without the repository:

* :func:`notebook` -- ``saucer.ipynb``, the app (the repository's ``apps/saucer.ipynb`` is a
  link to it);
* :func:`config_dir` -- the folder of ``voila.json``, the project's Voila settings (preheated
  kernels, no sources or tracebacks in the browser, capped kernels, guarded websockets);
* :func:`jupyter_dir` -- a Jupyter data folder holding the CDN-free ``saucer`` Voila template
  (``voila/templates/saucer``); Voila finds it when this folder is on ``JUPYTER_PATH``.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

_HERE = Path(__file__).resolve().parent

#: Name of the app's Voila template (``VoilaConfiguration.template`` in ``voila.json``).
TEMPLATE = "saucer"


def notebook() -> Path:
    """Path of the app notebook ``saucer.ipynb`` inside the installed package."""
    return _HERE / "saucer.ipynb"


def config_dir() -> Path:
    """Folder holding ``voila.json``, the app's Voila settings."""
    return _HERE


def settings() -> dict[str, Any]:
    """The app's Voila settings (the parsed ``voila.json``)."""
    return json.loads((config_dir() / "voila.json").read_text(encoding="utf-8"))


def jupyter_dir() -> Path:
    """Jupyter data folder with the app's template under ``voila/templates/saucer``."""
    return _HERE / "jupyter"


def template_dir() -> Path:
    """Folder of the ``saucer`` Voila template (``index.html.j2``, ``conf.json``, ``503.html``)."""
    return jupyter_dir() / "voila" / "templates" / TEMPLATE


def jupyter_path(current: str | None = None) -> str:
    """``JUPYTER_PATH`` with :func:`jupyter_dir` first, then ``current`` (if any)."""
    parts = [str(jupyter_dir())]
    if current:
        parts += [p for p in current.split(os.pathsep) if p and p != parts[0]]
    return os.pathsep.join(parts)
