"""The app as users install it: a wheel built from this checkout, installed into a fresh
virtual environment, served by its console command from an unrelated folder, in Chromium.

Also: a plain ``voila apps/saucer.ipynb`` from the repository (an editable install, no
project settings) still serves a working app.

The fresh environment gets the lock's runtime part (``uv export --frozen``: the versions that
were tested, from uv's cache when it has them), then the wheel without dependencies.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import psutil
import pytest
from test_app import READY

from saucer_edu import app
from saucer_edu import state as st
from saucer_edu.serving import launch

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]
UV = Path(sys.executable).with_name("uv")
#: What the installed package must carry for ``saucer-edu app`` to serve the app.
APP_FILES = [
    "saucer_edu/app/saucer.ipynb",
    "saucer_edu/app/voila.json",
    "saucer_edu/app/jupyter/voila/templates/saucer/index.html.j2",
    "saucer_edu/app/jupyter/voila/templates/saucer/conf.json",
    "saucer_edu/app/jupyter/voila/templates/saucer/503.html",
    "saucer_edu/static/view.js",
    "saucer_edu/static/view.css",
]


def _clean_env(tmp: Path) -> dict[str, str]:
    env = {
        k: v
        for k, v in os.environ.items()
        if k
        not in (
            "VIRTUAL_ENV",
            "PYTHONPATH",
            "PYTHONHOME",
            "JUPYTER_PATH",
            "JUPYTER_CONFIG_DIR",
            "UV_PROJECT_ENVIRONMENT",
        )
    }
    env["JUPYTER_DATA_DIR"] = str(tmp / "jupyter-data")  # no user-level templates or kernels
    env["JUPYTER_CONFIG_DIR"] = str(tmp / "jupyter-config")
    env["UV_PYTHON_DOWNLOADS"] = "never"
    return env


def _run(cmd, **kw) -> str:
    res = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    if res.returncode != 0:
        pytest.fail(
            f"{' '.join(map(str, cmd))} failed ({res.returncode}):\n{res.stdout[-3000:]}\n"
            f"{res.stderr[-3000:]}",
            pytrace=False,
        )
    return res.stdout


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """A fresh virtual environment with the wheel of this checkout installed (not editable)."""
    tmp = tmp_path_factory.mktemp("install")
    env = _clean_env(tmp)
    dist = tmp / "dist"
    # sdist first, then the wheel built from the sdist: both must carry the app
    _run(
        [UV, "build", "--quiet", "--no-build-isolation", "--python", sys.executable, "--out-dir", dist, ROOT],
        env=env,
        timeout=600,
    )
    (wheel,) = dist.glob("saucer_edu-*.whl")
    (sdist,) = dist.glob("saucer_edu-*.tar.gz")
    names = set(zipfile.ZipFile(wheel).namelist())
    assert set(APP_FILES) <= names, set(APP_FILES) - names
    with tarfile.open(sdist) as tar:
        members = {m.split("/", 1)[1] for m in tar.getnames() if "/" in m}
    assert {f"src/{f}" for f in APP_FILES} <= members, {f"src/{f}" for f in APP_FILES} - members
    assert not any(n.endswith("egg-info/SOURCES.txt") and "tests/" in n for n in names)

    venv = tmp / "venv"
    _run([UV, "venv", "--quiet", "--python", sys.executable, venv], env=env, timeout=300)
    req = tmp / "runtime.txt"
    _run(
        [
            UV,
            "export",
            "--quiet",
            "--frozen",
            "--no-dev",
            "--no-emit-project",
            "--no-header",
            "--output-file",
            req,
        ],
        cwd=ROOT,
        env=env,
        timeout=120,
    )
    py = venv / "bin" / "python"
    _run([UV, "pip", "install", "--quiet", "--python", py, "-r", req], env=env, timeout=1200)
    _run([UV, "pip", "install", "--quiet", "--no-deps", "--python", py, wheel], env=env, timeout=300)
    where = _run([py, "-c", "import saucer_edu; print(saucer_edu.__file__)"], cwd=tmp, env=env)
    assert where.startswith(str(venv)), where
    assert not any(venv.glob("lib/python*/site-packages/__editable__*")), "installed editable"
    return venv


def test_console_command_and_module_answer(installed, tmp_path):
    env = _clean_env(tmp_path)
    out = _run([installed / "bin" / "saucer-edu", "--version"], cwd=tmp_path, env=env)
    assert out.startswith("saucer_edu ")
    out = _run([installed / "bin" / "python", "-m", "saucer_edu", "app", "--help"], cwd=tmp_path, env=env)
    assert "--port" in out and "--ip" in out
    res = subprocess.run(
        [installed / "bin" / "saucer-edu", "app", "--port", "0"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert res.returncode == 2 and "--port must be between 1 and 65535, got 0" in res.stderr


#: JupyterLab extensions the app itself loads; with Voila's defaults (a plain ``voila``) every
#: extension installed in the environment loads too, e.g. nbgrader's of the test environment,
#: which logs errors of its own in Voila's page without touching the app.
APP_EXTENSIONS = tuple(app.settings()["VoilaConfiguration"]["extension_allowlist"])


def _foreign_extension_errors(pg) -> list[str]:
    """The page's errors that come from a JupyterLab extension the app does not load."""
    return [
        e
        for e in pg.console_errors
        if "/voila/labextensions/" in e
        and not any(f"/voila/labextensions/{name}/" in e for name in APP_EXTENSIONS)
    ]


def _check_app(page_factory, url: str, foreign_extensions_allowed: bool = False):
    pg = page_factory(viewport={"width": 1400, "height": 1000})
    pg.goto(url)
    pg.wait_for_function(READY, timeout=90_000)
    want = st.readout_texts(st.evaluate(st.AppState()))  # the library's values for the default state
    for name in ("mean-speed", "mean-velocity", "energy-ratio", "Lambda"):
        assert pg.inner_text(f".saucer-{name}") == want[name], name
    assert int(pg.get_attribute(".saucer-view", "data-draws")) > 0
    if foreign_extensions_allowed:
        for e in _foreign_extension_errors(pg):
            pg.console_errors.remove(e)
    pg.assert_no_console_errors()
    return pg


def test_installed_console_command_serves_the_app_from_any_folder(
    installed, tmp_path, page_factory, output_dir
):
    elsewhere = tmp_path / "somewhere-else"
    elsewhere.mkdir()
    env = _clean_env(tmp_path)
    log = output_dir / "installed-app.log"
    with launch.voila_server(
        command=[str(installed / "bin" / "saucer-edu"), "app"], cwd=elsewhere, env=env, log=log
    ) as url:
        pg = _check_app(page_factory, url)
        # the saucer template: no request leaves the machine, and its connection watch is there
        assert pg.external_requests == [], pg.external_requests
        assert pg.evaluate("() => !!(window.WebSocket && window.WebSocket.__saucerWatched)")
        # the server and its kernels run the fresh environment's Python, not this one's
        server = next(
            p
            for p in psutil.process_iter(["cmdline"])
            if f"--port={url.rstrip('/').rsplit(':', 1)[1]}" in (p.info["cmdline"] or [])
        )
        assert server.info["cmdline"][0].startswith(str(installed)), server.info["cmdline"]
        kernels = [
            k
            for k in server.children(recursive=True)
            if any(os.path.basename(a).startswith("kernel-") for a in k.cmdline())
        ]
        assert kernels and all(k.cmdline()[0].startswith(str(installed)) for k in kernels)
        pg.screenshot(path=str(output_dir / "installed-app.png"))
        # no error while serving (what the kernels print while the server shuts down is not the app's)
        assert "Traceback" not in log.read_text(errors="replace")


def test_plain_voila_from_the_repository_serves_a_working_app(page_factory, output_dir, tmp_path):
    """Without the project's settings (no voila.json in the repository) Voila's defaults apply:
    the app itself works the same (errors that other installed JupyterLab extensions log in the
    page are theirs; ``saucer-edu app`` loads only the app's, ``extension_allowlist``)."""
    env = _clean_env(tmp_path)
    env["PYTHONPATH"] = str(ROOT / "src")
    log = output_dir / "plain-voila.log"
    with launch.voila_server(
        command=[sys.executable, "-m", "voila", "apps/saucer.ipynb", "--no-browser", "--Voila.ip=127.0.0.1"],
        cwd=ROOT,
        env=env,
        log=log,
    ) as url:
        _check_app(page_factory, url, foreign_extensions_allowed=True)
