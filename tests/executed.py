"""The lecture notebooks with their outputs, for tests that read what the lectures print.

Executing the seven lectures takes minutes, so a notebook is executed at most once per version
of its text and of the library's code. Looked for, in order:

1. the course site's execution cache (``docs/site/build.py``: MyST-NB's jupyter-cache, one per
   version of the library), so that a test reads exactly what the site shows;
2. this suite's own cache, ``build/test-cache/executed-<library key>/<notebook hash>.ipynb``,
   written by :func:`store` (``tests/test_notebooks.py`` stores every lecture it executes);
3. otherwise the notebook is executed now (:func:`test_notebooks.execute`) and stored.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
PROBE_ID = "test-kernel-probe"


def _site_build():
    spec = importlib.util.spec_from_file_location("site_build", ROOT / "docs" / "site" / "build.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _own_path(path: Path) -> Path:
    digest = hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    return ROOT / "build" / "test-cache" / f"executed-{_site_build().library_key()}" / f"{digest}.ipynb"


def _from_site_cache(path: Path) -> nbformat.NotebookNode | None:
    cache_dir = _site_build().cache_path()
    if not cache_dir.exists():
        return None
    try:
        from jupyter_cache import get_cache
    except ImportError:
        return None
    cache = get_cache(str(cache_dir))
    try:
        record = cache.match_cache_notebook(nbformat.read(path, as_version=4))
    except KeyError:
        return None
    return cache.get_cache_bundle(record.pk).nb


def store(path: Path, nb: nbformat.NotebookNode) -> None:
    """Keep an executed notebook (the kernel probe of ``test_notebooks.execute`` removed)."""
    nb = nbformat.from_dict(nb)
    nb.cells = [c for c in nb.cells if c.get("id") != PROBE_ID]
    target = _own_path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_suffix(".tmp")
    nbformat.write(nb, tmp)
    tmp.replace(target)


def executed(path: Path) -> tuple[nbformat.NotebookNode, str]:
    """(the notebook with outputs, where they came from: "site", "cache" or "run")."""
    nb = _from_site_cache(path)
    if nb is not None:
        return nb, "site"
    own = _own_path(path)
    if own.exists():
        return nbformat.read(own, as_version=4), "cache"
    sys.path.insert(0, str(Path(__file__).parent))
    from test_notebooks import execute

    nb = execute(path)
    store(path, nb)
    return nbformat.read(_own_path(path), as_version=4), "run"
