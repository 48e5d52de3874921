"""The Binder configuration reproduces the tested environment.

``binder/requirements.txt`` pins every package; ``binder/postBuild`` installs saucer_edu itself
and enables the Voila server extension. The last test builds a fresh virtual environment from
those two files only (downloading from PyPI, a few minutes the first time, faster with pip's
cache), then executes notebooks with it — the closest local equivalent of a Binder launch.
"""

from __future__ import annotations

import importlib.metadata as md
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BINDER = ROOT / "binder"
REQUIRED = {"numpy", "scipy", "matplotlib", "ipywidgets", "anywidget", "voila", "jupyterlab",
            "ipykernel", "nbclient", "nbformat"}
#: Notebooks executed in the fresh environment: a lecture, an instructor homework, the app.
SMOKE = ["notebooks/02_tumbling.ipynb", "homework/instructor/hw3.ipynb", "apps/saucer.ipynb"]
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([A-Za-z0-9.+!-]+)$")


def _norm(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def pins() -> dict[str, str]:
    out = {}
    for line in (BINDER / "requirements.txt").read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        m = _PIN.match(line)
        assert m, f"not an exact pin: {line!r}"
        out[_norm(m.group(1))] = m.group(2)
    return out


def test_every_requirement_is_pinned_and_the_app_stack_is_there():
    p = pins()
    assert {_norm(n) for n in REQUIRED} <= set(p)
    assert not {"pytest", "hypothesis", "ruff", "playwright"} & set(p), "test tools do not belong on Binder"
    assert "saucer-edu" not in p, "the package itself is installed by postBuild"


def test_pins_are_the_versions_that_were_tested():
    mismatched = {}
    for name, version in pins().items():
        try:
            installed = md.version(name)
        except md.PackageNotFoundError:
            continue
        if installed != version:
            mismatched[name] = (version, installed)
    assert not mismatched, f"binder pins differ from the tested environment (pinned, installed): {mismatched}"
    for name in REQUIRED:
        assert md.version(name) == pins()[_norm(name)]


def test_runtime_and_postbuild():
    runtime = (BINDER / "runtime.txt").read_text().strip()
    assert runtime == f"python-{sys.version_info.major}.{sys.version_info.minor}", runtime
    post = BINDER / "postBuild"
    assert os.access(post, os.X_OK), "postBuild must be executable"
    text = post.read_text()
    assert text.startswith("#!/bin/bash")
    assert "pip install --no-deps" in text and re.search(r"install --no-deps[^\n]* \.\s*$", text, re.M)
    assert "server extension enable" in text and "voila" in text


_SKIP = {".git", ".venv", "venv", "build", "dist", "__pycache__", ".pytest_cache", ".ruff_cache",
         ".hypothesis", ".ipynb_checkpoints", "output", "node_modules"}


def _copy_repo(dest: Path) -> None:
    """Copy the working tree as Binder would see it (without environments and build output)."""
    def ignore(_dir, names):
        return {n for n in names if n in _SKIP or n.endswith(".egg-info")}

    shutil.copytree(ROOT, dest, ignore=ignore, dirs_exist_ok=True)
    if not (dest / "README.md").exists():  # pyproject names a readme; a checkout always has one
        (dest / "README.md").write_text("saucer_edu\n")


_RUNNER = textwrap.dedent('''
    import json, sys, nbclient, nbformat
    probe = "import sys, json, saucer_edu; print('KERNEL', json.dumps([sys.prefix, saucer_edu.__file__]))"
    for path in sys.argv[1:]:
        nb = nbformat.read(path, as_version=4)
        cell = nbformat.v4.new_code_cell(probe)
        cell.id = "binder-probe"
        nb.cells.insert(0, cell)
        nbclient.NotebookClient(nb, kernel_name="python3", timeout=600,
                                resources={"metadata": {"path": path.rsplit("/", 1)[0]}}).execute()
        prefix, location = json.loads(nb.cells[0].outputs[0]["text"].split("KERNEL", 1)[1])
        assert prefix == sys.prefix, (prefix, sys.prefix)
        assert location.startswith(sys.prefix), location
        print("executed", path, "with", location)
''')


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    res = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if res.returncode != 0:
        pytest.fail(f"{' '.join(map(str, cmd))} failed ({res.returncode}):\n{res.stdout[-3000:]}\n"
                    f"{res.stderr[-3000:]}", pytrace=False)
    return res


def test_fresh_environment_from_binder_files_runs_the_notebooks(tmp_path):
    venv = tmp_path / "venv"
    repo = tmp_path / "repo"
    repo.mkdir()
    _copy_repo(repo)
    env = {k: v for k, v in os.environ.items()
           if k not in ("VIRTUAL_ENV", "PYTHONPATH", "PYTHONHOME", "JUPYTER_PATH", "JUPYTER_CONFIG_DIR")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    env["JUPYTER_DATA_DIR"] = str(tmp_path / "jupyter-data")   # no user-level kernel specs
    env["JUPYTER_CONFIG_DIR"] = str(tmp_path / "jupyter-config")
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    py = str(venv / "bin" / "python")

    _run([sys.executable, "-m", "venv", str(venv)], env=env, timeout=300)
    _run([py, "-m", "pip", "install", "--quiet", "-r", str(repo / "binder" / "requirements.txt")],
         env=env, timeout=1500)
    _run(["bash", str(repo / "binder" / "postBuild")], cwd=repo, env=env, timeout=600)

    freeze = _run([py, "-m", "pip", "freeze", "--all"], env=env).stdout
    installed = {_norm(m.group(1)): m.group(2) for m in map(_PIN.match, freeze.split()) if m}
    for name, version in pins().items():
        assert installed.get(name) == version, (name, version, installed.get(name))
    show = _run([py, "-m", "pip", "show", "saucer_edu"], env=env).stdout
    assert f"Location: {venv}" in show and "Editable project location" not in show, show

    ext = _run([str(venv / "bin" / "jupyter"), "server", "extension", "list"], env=env)
    text = re.sub(r"\x1b\[[0-9;]*m", "", ext.stdout + ext.stderr)   # drop colour codes
    assert re.search(r"voila\S*\s+enabled", text), text

    script = tmp_path / "run_notebooks.py"
    script.write_text(_RUNNER)
    paths = [p for p in SMOKE if (repo / p).exists()]
    assert len(paths) >= 2
    res = _run([py, str(script), *paths], cwd=repo, env=env, timeout=900)
    assert res.stdout.count("executed") == len(paths)
