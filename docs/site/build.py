"""Build the course site: stage the sources and run Sphinx (``bash run.sh site``).

    python docs/site/build.py [OUTDIR]      # default build/site/html

Stages ``docs/site/*.md``, ``docs/site/conf.py``, the lecture notebooks, ``docs/img`` and the
static edition of the app (``app/``, built by ``js/build_static.mjs``) and the live lecture
widgets (``_static/lecture-widgets.js``, built by ``js/build_lectures.mjs``) into ``build/site/src``
and builds HTML there with MyST-NB executing the notebooks. Execution is cached in
``build/site/jupyter_cache-<hash of the library's code>`` by notebook content, so a rebuild
after a text change to one lecture re-runs only that lecture, and a change to the library
re-runs them all. Warnings fail the build (``-W``): a broken reference or a missing image is
an error.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SITE = ROOT / "build" / "site"


def stage() -> Path:
    src = SITE / "src"
    if src.exists():
        shutil.rmtree(src)
    src.mkdir(parents=True)
    for f in (ROOT / "docs" / "site").glob("*"):
        if f.suffix in (".md", ".py") and f.name != "build.py":
            shutil.copy2(f, src / f.name)
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        shutil.copy2(nb, src / nb.name)
    shutil.copytree(ROOT / "docs" / "img", src / "img")
    # MathJax 3 pinned in package-lock.json (bash run.sh site runs npm ci), so that math renders
    # without a CDN; conf.py points mathjax_path at it
    mj = ROOT / "node_modules" / "mathjax" / "es5"
    if not (mj / "tex-chtml.js").exists():
        raise SystemExit(
            f"MathJax not found in {mj}: run 'bash run.sh site' (npm ci installs "
            "the version package-lock.json pins)"
        )
    shutil.copytree(mj, src / "_mathjax" / "mathjax")
    # the app itself, computed in the browser (the static edition, js/build_static.mjs): the
    # site serves it as app/index.html (conf.py html_extra_path)
    node = shutil.which("node")
    if node is None:
        raise SystemExit(
            "Node.js not found: the site carries the static edition of the app, "
            "which esbuild builds (bash run.sh site installs the JS tools)"
        )
    import subprocess

    subprocess.run(
        [node, str(ROOT / "js" / "build_static.mjs"), "--outdir", str(src / "_app" / "app")],
        check=True,
        cwd=ROOT,
        capture_output=True,
    )
    # the lecture widgets, live in the pages (js/build_lectures.mjs): every page loads the
    # script, which replaces each widget's snapshot by the widget computed in the browser
    subprocess.run(
        [node, str(ROOT / "js" / "build_lectures.mjs"), "--outdir", str(src / "_lecture")],
        check=True,
        cwd=ROOT,
        capture_output=True,
    )
    return src


def library_key() -> str:
    """A hash of the library's code: executed outputs are valid only for the code that made them."""
    import hashlib

    h = hashlib.sha256()
    for f in sorted((ROOT / "src" / "saucer_edu").rglob("*")):
        if f.is_file() and f.suffix in (".py", ".js", ".css", ".json", ".svg"):
            h.update(f.relative_to(ROOT).as_posix().encode() + b"\0" + f.read_bytes())
    return h.hexdigest()[:12]


def cache_path() -> Path:
    """The execution cache of the site for the current library (also read by the tests)."""
    return SITE / f"jupyter_cache-{library_key()}"


def main(argv: list[str]) -> int:
    import os

    from sphinx.cmd.build import build_main

    out = Path(argv[0]) if argv else SITE / "html"
    src = stage()
    # the cache is keyed by notebook content; key it by the library's code too, so that a
    # change to saucer_edu re-runs the lectures instead of showing stale outputs
    os.environ.setdefault("SAUCER_SITE_CACHE", str(cache_path()))
    return build_main(["-b", "html", "-W", "--keep-going", "-q", str(src), str(out)])


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
