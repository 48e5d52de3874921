"""axe-core on a notebook dashboard in JupyterLab (served on 127.0.0.1 for the test).

A notebook with ``Dashboard(plots=True)`` is run in JupyterLab with the keyboard (Shift+Enter);
axe-core checks the dashboard's output with the WCAG 2.0/2.1 A and AA rules, and the charts,
drawn from their own widget's data, are drawn there too. JupyterLab's own chrome
(menus, file browser) is not ours and is left out of the check.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import nbformat
import pytest
from test_a11y import AXE_JS, WCAG
from waits import wait_view_idle

from saucer_edu.serving import launch

pytestmark = pytest.mark.browser

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def lab(tmp_path_factory, output_dir):
    """Base URL (with token) of a JupyterLab serving a folder with ``dash.ipynb``."""
    if shutil.which("jupyter-lab", path=str(Path(sys.executable).parent)) is None:
        pytest.fail("jupyterlab is not installed in this environment")
    root = tmp_path_factory.mktemp("lab")
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_code_cell("from saucer_edu.dashboards import Dashboard\nDashboard(plots=True)")
    ]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, root / "dash.ipynb")
    port = launch.free_port()
    token = secrets.token_hex(16)
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "src") + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    env["JUPYTER_CONFIG_DIR"] = str(root / ".jupyter")  # no user settings
    env["JUPYTER_RUNTIME_DIR"] = str(root / ".runtime")
    log = open(output_dir / "jupyterlab.log", "w")  # noqa: SIM115 - closed below
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "jupyterlab",
            "--no-browser",
            "--ServerApp.ip=127.0.0.1",
            f"--ServerApp.port={port}",
            f"--IdentityProvider.token={token}",
            f"--ServerApp.root_dir={root}",
            "--LabApp.news_url=",
            "--ServerApp.open_browser=False",
            "--allow-root",  # CI containers run as root; the server listens on 127.0.0.1 only
            "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        ],
        cwd=root,
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
    )
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 120
        while True:
            try:
                urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=5)
                break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError("JupyterLab did not start; see jupyterlab.log") from None
                time.sleep(0.5)
        yield base, token
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


LAB_STATE = """() => {
  if (document.querySelector('.jp-Dialog .jp-mod-accept')) return 'dialog';
  const v = document.querySelector('.saucer-view');
  const c = document.querySelector('.saucer-charts');
  if (!!v && Number(v.dataset.draws) > 0 && !!document.querySelector('.saucer-mean-speed')
      && !!c && Number(c.dataset.draws) > 0 && !!c.dataset.charts) return 'ready';
  const prompt = document.querySelector('.jp-Notebook .jp-Cell .jp-InputPrompt');
  const status = document.querySelector('.jp-Notebook-ExecutionIndicator')?.dataset.status;
  // the cell never ran (a kernel chosen in a dialog after the first Shift+Enter): run it
  if (prompt && prompt.textContent.trim() === '[ ]:' && status === 'idle') return 'unrun';
  return false;
}"""


def run_first_cell_until_drawn(pg, timeout_s: float = 300.0) -> None:
    """Run the notebook's cell and wait until the dashboard is drawn; accept any dialog
    JupyterLab shows on the way (e.g. a kernel choice: the default) -- all by condition."""

    def run() -> None:
        pg.click(".jp-Notebook .jp-Cell .cm-content")
        pg.keyboard.press("Shift+Enter")

    run()  # starts the notebook's kernel, then runs the cell
    deadline = time.monotonic() + timeout_s
    while True:
        left_ms = max(1000.0, (deadline - time.monotonic()) * 1000)
        state = pg.wait_for_function(LAB_STATE, timeout=left_ms).json_value()
        if state == "ready":
            return
        if state == "dialog":
            pg.locator(".jp-Dialog .jp-mod-accept").first.click()
            pg.wait_for_function("() => !document.querySelector('.jp-Dialog .jp-mod-accept')")
        elif state == "unrun":
            run()
            pg.wait_for_function(
                "() => document.querySelector('.jp-Notebook .jp-Cell "
                ".jp-InputPrompt').textContent.trim() !== '[ ]:'"
            )
        if time.monotonic() > deadline:
            raise AssertionError("the dashboard was not drawn in JupyterLab")


def test_axe_on_the_dashboard_in_jupyterlab(page_factory, lab, output_dir):
    base, token = lab
    pg = page_factory(viewport={"width": 1400, "height": 1000})
    pg.goto(f"{base}/lab/tree/dash.ipynb?token={token}")
    pg.wait_for_selector(".jp-Notebook .jp-Cell .cm-content", timeout=120_000)
    pg.wait_for_function(
        "() => { const s = document.querySelector('.jp-Notebook-ExecutionIndicator,"
        " #jp-main-statusbar'); return !!s; }",
        timeout=120_000,
    )
    run_first_cell_until_drawn(pg)
    charts = pg.get_attribute(".saucer-charts", "data-charts")
    assert charts == "speed energy-split sigma energy-budget", charts  # from the charts widget
    assert pg.locator(".saucer-charts-message").is_hidden()  # no error: every chart was drawn
    wait_view_idle(pg)
    pg.screenshot(path=str(output_dir / "a11y_jupyterlab.png"))
    pg.add_script_tag(content=AXE_JS.read_text(encoding="utf8"))
    v = pg.evaluate(
        """async (tags) => {
            const r = await axe.run({include: [['.saucer-app']]},
                                    {runOnly: {type: 'tag', values: tags}, resultTypes: ['violations']});
            return r.violations.map(v => ({id: v.id, help: v.help,
              nodes: v.nodes.slice(0, 5).map(n => n.target.join(' ') + ' :: '
                                             + n.failureSummary.slice(0, 300))}));
        }""",
        WCAG,
    )
    assert v == [], "axe-core, dashboard in JupyterLab:\n" + json.dumps(v, indent=1, ensure_ascii=False)
