"""Sphinx configuration of the course site (``bash run.sh site``).

Sphinx with MyST-NB rather than Jupyter Book: Jupyter Book 1 is itself a layer over Sphinx and
MyST-NB (one more dependency and config format for nothing we need), and Jupyter Book 2 runs on
the Node-based MyST engine. Sphinx + MyST-NB installs from PyPI into the project's locked
environment, builds offline, executes the notebooks with a content-hashed cache
(jupyter-cache: an unchanged notebook is not re-run) and fails the build on any error output.
The Furo theme is responsive (readable on a 390 px phone screen) and needs no CDN; MathJax is
served by the site itself.

The sources are staged by ``docs/site/build.py``: the lecture notebooks and this folder's
pages. The lecturer's guide (``docs/teaching.md``) holds the answers to the class questions and
is deliberately not on the students' site.
"""

from __future__ import annotations

import os

project = "saucer_edu — flying/swimming saucers"
author = "saucer_edu developers"
copyright = "saucer_edu developers, BSD-3-Clause"

extensions = ["myst_nb"]
html_theme = "furo"
html_title = "Flying/swimming saucers: the lectures"
html_static_path = ["_mathjax", "_lecture"]  # staged by build.py: MathJax 3 (no CDN), the live widgets
# the lecture widgets computed in the page (js/lecture/site.js, bundled by js/build_lectures.mjs):
# a classic script, so that the pages work from file:// too
html_js_files = ["lecture-widgets.js"]
html_css_files = ["lecture-widgets.css"]
html_extra_path = ["_app"]  # staged by build.py: the static edition, as app/
html_show_sourcelink = False
exclude_patterns = ["_build", "**.ipynb_checkpoints", "jupyter_execute", "_mathjax", "_app", "_lecture"]
myst_enable_extensions = ["dollarmath", "amsmath"]
suppress_warnings = ["mystnb.unknown_mime_type"]
# MathJax 3 pinned in package-lock.json (npm ci; build.py stages it), so that math renders
# without a CDN
mathjax_path = "mathjax/tex-chtml.js"

# --- execution: every notebook is run, cached by content, and any error fails the build ---
nb_execution_mode = "cache"
nb_execution_cache_path = os.environ.get("SAUCER_SITE_CACHE", "../jupyter_cache")
nb_execution_timeout = 900
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_kernel_rgx_aliases = {".*": "python3"}
nb_output_stderr = "remove-warn"

# --- widgets: a static site has no kernel. No widget JavaScript from a CDN; a widget shows the
# static snapshot it also offers as HTML (the lecture widgets: picture and readout), and
# lecture-widgets.js replaces each lecture widget's snapshot by the same widget computed in the
# browser (js/engine/lectures.js; every lecture widget, the drag widget's too). ---
nb_ipywidgets_js: dict = {}
nb_mime_priority_overrides = [
    ("html", "application/vnd.jupyter.widget-view+json", None),
    ("dirhtml", "application/vnd.jupyter.widget-view+json", None),
]
