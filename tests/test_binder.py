"""One lock for the whole environment; Binder runs the lock's runtime part.

``uv.lock`` pins every package of the app and the tests (every transitive dependency, exact
versions, hashes); ``bash run.sh setup`` installs exactly it, ``bash run.sh lock`` re-resolves it
after a change of ``pyproject.toml`` and regenerates ``binder/requirements.txt``, the lock's
runtime part (the package's dependencies and its ``lab`` extra, with hashes).
``binder/postBuild`` installs saucer_edu itself and enables the Voila server extension.

These tests compare the lock, Binder's file, ``pyproject.toml`` and the installed environment
with each other -- never with what the package index serves today. The last test builds a fresh
virtual environment from Binder's two files only (a few minutes the first time, faster with
pip's cache), then executes notebooks with it: the closest local equivalent of a Binder launch.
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
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

pytestmark = pytest.mark.slow  # exports the lock with uv and checks the environment

try:
    import tomllib
except ImportError:  # Python 3.10 (pytest brings tomli there)
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
BINDER = ROOT / "binder"
REQUIRED = {"numpy", "scipy", "matplotlib", "ipywidgets", "anywidget", "voila", "jupyterlab", "ipykernel"}
#: Notebooks executed in the fresh environment: a lecture, an instructor homework, the app.
SMOKE = ["notebooks/02_tumbling.ipynb", "homework/instructor/hw3.ipynb", "apps/saucer.ipynb"]
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([A-Za-z0-9.+!-]+)$")
UV = Path(sys.executable).with_name("uv")


def _norm(name: str) -> str:
    return canonicalize_name(name)


def requirements(text: str) -> list[tuple[Requirement, list[str]]]:
    """``(requirement, hashes)`` of each entry of a requirements file in ``uv export`` form."""
    out, entry = [], ""
    for line in text.splitlines() + [""]:
        line = line.split("#", 1)[0].rstrip() if not line.lstrip().startswith("--hash") else line.strip()
        if entry.endswith("\\"):
            entry = entry[:-1] + " " + line.strip()
            continue
        if entry:
            spec, *hashes = entry.split(" --hash=")
            out.append((Requirement(spec.strip()), [h.strip() for h in hashes]))
        entry = line.strip()
    return out


def pins() -> dict[str, str]:
    """``{name: version}`` of Binder's requirements that apply to this Python and platform."""
    out = {}
    for req, _ in requirements((BINDER / "requirements.txt").read_text()):
        if req.marker is None or req.marker.evaluate():
            (spec,) = req.specifier
            assert spec.operator == "==", f"not an exact pin: {req}"
            out[_norm(req.name)] = spec.version
    return out


def lock() -> dict:
    return tomllib.loads((ROOT / "uv.lock").read_text())


def pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())


def test_every_requirement_is_pinned_with_hashes_and_the_app_stack_is_there():
    entries = requirements((BINDER / "requirements.txt").read_text())
    assert len(entries) > 50
    for req, hashes in entries:
        assert [s.operator for s in req.specifier] == ["=="], f"not an exact pin: {req}"
        assert hashes and all(h.startswith("sha256:") for h in hashes), f"no hashes for {req}"
    p = pins()
    assert {_norm(n) for n in REQUIRED} <= set(p)
    assert not {"pytest", "hypothesis", "ruff", "playwright", "uv"} & set(p), (
        "test tools do not belong on Binder"
    )
    assert "saucer-edu" not in p, "the package itself is installed by postBuild"


def test_binder_requirements_are_the_runtime_part_of_the_lock():
    """``binder/requirements.txt`` is exactly what ``bash run.sh lock`` exports from uv.lock
    (``uv export --frozen`` reads the lock only: no resolution, no package index)."""
    assert UV.exists(), f"uv is a test dependency (in uv.lock) but {UV} is missing"
    res = subprocess.run(
        [
            str(UV),
            "export",
            "--quiet",
            "--frozen",
            "--no-dev",
            "--extra",
            "lab",
            "--no-emit-project",
            "--no-header",
            "--offline",
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "UV_PYTHON_DOWNLOADS": "never"},
    )
    assert res.returncode == 0, res.stderr
    assert res.stdout == (BINDER / "requirements.txt").read_text(), (
        "binder/requirements.txt is not the lock's runtime part: run `bash run.sh lock`"
    )


def test_the_lock_was_resolved_from_this_pyproject():
    """uv.lock records the requirements it was resolved from; they must be pyproject's (else
    `uv sync --frozen` would install a stale environment), and every locked version must
    satisfy pyproject's specifiers."""
    project = pyproject()["project"]
    (me,) = [p for p in lock()["package"] if p["name"] == "saucer-edu"]
    meta = me["metadata"]

    def norm(reqs):
        return sorted(str(Requirement(r)).replace(" ", "") for r in reqs)

    wanted = list(project["dependencies"])
    for extra, reqs in project.get("optional-dependencies", {}).items():
        wanted += [f"{r}; extra == '{extra}'" for r in reqs]
    recorded = []
    for d in meta["requires-dist"]:
        r = d["name"] + d.get("specifier", "")
        if "marker" in d:
            r += f"; {d['marker']}"
        recorded.append(r)
    assert norm(recorded) == norm(wanted), "uv.lock is stale: run `bash run.sh lock`"
    assert sorted(meta.get("provides-extras", [])) == sorted(project.get("optional-dependencies", {}))

    versions: dict[str, set[Version]] = {}
    for p in lock()["package"]:
        versions.setdefault(_norm(p["name"]), set()).add(Version(p["version"]))
    for r in map(Requirement, wanted):
        got = versions.get(_norm(r.name))
        assert got, f"{r.name} is not in uv.lock"
        assert any(r.specifier.contains(v, prereleases=True) for v in got), (str(r), got)


def test_the_installed_environment_is_the_lock():
    """What the tests run with is what the lock says (``run.sh setup`` = ``uv sync --frozen``)."""
    locked = {}
    for p in lock()["package"]:
        locked.setdefault(_norm(p["name"]), set()).add(p["version"])
    mismatched = {}
    for dist in md.distributions():
        name = _norm(dist.metadata["Name"])
        if name in locked and dist.version not in locked[name]:
            mismatched[name] = (sorted(locked[name]), dist.version)
    assert not mismatched, f"installed versions differ from uv.lock (locked, installed): {mismatched}"
    for name in REQUIRED | {"pytest", "playwright"}:
        assert md.version(name) in locked[_norm(name)]
    for name, version in pins().items():  # and Binder gets the same versions
        assert version in locked[name], (name, version)


def test_the_bootstrap_uv_is_the_locked_uv():
    """run.sh installs uv itself before anything else; that version is the one in the lock."""
    m = re.search(r"^UV_VERSION=(\S+)", (ROOT / "run.sh").read_text(), re.M)
    assert m, "run.sh pins no UV_VERSION"
    (uv,) = [p for p in lock()["package"] if p["name"] == "uv"]
    assert m.group(1) == uv["version"]
    assert md.version("uv") == uv["version"]


def test_runtime_and_postbuild():
    runtime = (BINDER / "runtime.txt").read_text().strip()
    assert runtime == f"python-{sys.version_info.major}.{sys.version_info.minor}", runtime
    post = BINDER / "postBuild"
    assert os.access(post, os.X_OK), "postBuild must be executable"
    text = post.read_text()
    assert text.startswith("#!/bin/bash")
    assert "pip install --no-deps" in text and re.search(r"install --no-deps[^\n]* \.\s*$", text, re.M)
    assert "server extension enable" in text and "voila" in text


_SKIP = {
    ".git",
    ".venv",
    "venv",
    "build",
    "dist",
    "__pycache__",
    ".pytest_cache",
    ".ruff_cache",
    ".hypothesis",
    ".ipynb_checkpoints",
    "output",
    "node_modules",
}


def _copy_repo(dest: Path) -> None:
    """Copy the working tree as Binder would see it (without environments and build output)."""

    def ignore(_dir, names):
        return {n for n in names if n in _SKIP or n.endswith(".egg-info")}

    shutil.copytree(ROOT, dest, ignore=ignore, dirs_exist_ok=True)
    if not (dest / "README.md").exists():  # pyproject names a readme; a checkout always has one
        (dest / "README.md").write_text("saucer_edu\n")


_RUNNER = textwrap.dedent("""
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
""")


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    res = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if res.returncode != 0:
        pytest.fail(
            f"{' '.join(map(str, cmd))} failed ({res.returncode}):\n{res.stdout[-3000:]}\n"
            f"{res.stderr[-3000:]}",
            pytrace=False,
        )
    return res


def test_fresh_environment_from_binder_files_runs_the_notebooks(tmp_path):
    venv = tmp_path / "venv"
    repo = tmp_path / "repo"
    repo.mkdir()
    _copy_repo(repo)
    env = {
        k: v
        for k, v in os.environ.items()
        if k not in ("VIRTUAL_ENV", "PYTHONPATH", "PYTHONHOME", "JUPYTER_PATH", "JUPYTER_CONFIG_DIR")
    }
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    env["JUPYTER_DATA_DIR"] = str(tmp_path / "jupyter-data")  # no user-level kernel specs
    env["JUPYTER_CONFIG_DIR"] = str(tmp_path / "jupyter-config")
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    py = str(venv / "bin" / "python")

    _run([sys.executable, "-m", "venv", str(venv)], env=env, timeout=300)
    _run(
        [py, "-m", "pip", "install", "--quiet", "-r", str(repo / "binder" / "requirements.txt")],
        env=env,
        timeout=1500,
    )
    _run(["bash", str(repo / "binder" / "postBuild")], cwd=repo, env=env, timeout=600)

    freeze = _run([py, "-m", "pip", "freeze", "--all"], env=env).stdout
    installed = {_norm(m.group(1)): m.group(2) for m in map(_PIN.match, freeze.split()) if m}
    for name, version in pins().items():
        assert installed.get(name) == version, (name, version, installed.get(name))
    show = _run([py, "-m", "pip", "show", "saucer_edu"], env=env).stdout
    assert f"Location: {venv}" in show and "Editable project location" not in show, show

    # the server extension finds the app's settings and template in the environment
    from saucer_edu import app

    etc = venv / "etc" / "jupyter" / "voila.json"
    assert etc.read_text() == (app.config_dir() / "voila.json").read_text()
    share = venv / "share" / "jupyter" / "voila" / "templates" / "saucer"
    for f in app.template_dir().iterdir():
        assert (share / f.name).read_bytes() == f.read_bytes(), f.name

    ext = _run([str(venv / "bin" / "jupyter"), "server", "extension", "list"], env=env)
    text = re.sub(r"\x1b\[[0-9;]*m", "", ext.stdout + ext.stderr)  # drop colour codes
    assert re.search(r"voila\S*\s+enabled", text), text

    script = tmp_path / "run_notebooks.py"
    script.write_text(_RUNNER)
    paths = [p for p in SMOKE if (repo / p).exists()]
    assert len(paths) >= 2
    res = _run([py, str(script), *paths], cwd=repo, env=env, timeout=900)
    assert res.stdout.count("executed") == len(paths)
