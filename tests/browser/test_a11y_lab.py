"""axe-core on a notebook dashboard in JupyterLab (served on 127.0.0.1 for the test).

A notebook with ``Dashboard(plots=True)`` is run in JupyterLab with the keyboard (Shift+Enter);
axe-core checks the dashboard's output with the WCAG 2.0/2.1 A and AA rules, and the charts,
whose data travels in the view's message, are drawn there too. JupyterLab's own chrome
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
    nb.cells = [nbformat.v4.new_code_cell(
        "from saucer_edu.dashboards import Dashboard\nDashboard(plots=True)")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nbformat.write(nb, root / "dash.ipynb")
    port = launch.free_port()
    token = secrets.token_hex(16)
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "src") + (os.pathsep + env["PYTHONPATH"]
                                             if env.get("PYTHONPATH") else "")
    env["JUPYTER_CONFIG_DIR"] = str(root / ".jupyter")  # no user settings
    env["JUPYTER_RUNTIME_DIR"] = str(root / ".runtime")
    log = open(output_dir / "jupyterlab.log", "w")  # noqa: SIM115 - closed below
    proc = subprocess.Popen(
        [sys.executable, "-m", "jupyterlab", "--no-browser", "--ServerApp.ip=127.0.0.1",
         f"--ServerApp.port={port}", f"--IdentityProvider.token={token}",
         f"--ServerApp.root_dir={root}", "--LabApp.news_url=", "--ServerApp.open_browser=False",
         "--allow-root",  # CI containers run as root; the server listens on 127.0.0.1 only
         "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"],
        cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT)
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


def wait_kernel_idle(base: str, token: str, timeout: float = 120.0) -> None:
    """Wait until the server reports a session whose kernel is idle (it asks the server)."""
    deadline = time.monotonic() + timeout
    while True:
        with urllib.request.urlopen(f"{base}/api/sessions?token={token}", timeout=10) as r:
            sessions = json.load(r)
        if any(x.get("kernel", {}).get("execution_state") == "idle" for x in sessions):
            return
        if time.monotonic() > deadline:
            raise AssertionError(f"no idle kernel after {timeout} s: {sessions}")
        time.sleep(0.2)  # polling interval of the condition above


def test_axe_on_the_dashboard_in_jupyterlab(page_factory, lab, output_dir):
    base, token = lab
    pg = page_factory(viewport={"width": 1400, "height": 1000})
    pg.goto(f"{base}/lab/tree/dash.ipynb?token={token}")
    pg.wait_for_selector(".jp-Notebook .jp-Cell .cm-content", timeout=120_000)
    pg.wait_for_function("() => { const s = document.querySelector('.jp-Notebook-ExecutionIndicator,"
                         " #jp-main-statusbar'); return !!s; }", timeout=120_000)
    wait_kernel_idle(base, token)  # the notebook's kernel has started and waits for input
    accept = pg.locator(".jp-Dialog .jp-mod-accept")  # e.g. a kernel choice: take the default
    if accept.count():
        accept.first.click()
    pg.click(".jp-Notebook .jp-Cell .cm-content")
    pg.keyboard.press("Shift+Enter")
    pg.wait_for_function("""() => { const v = document.querySelector('.saucer-view');
        const c = document.querySelector('.saucer-charts');
        return !!v && Number(v.dataset.draws) > 0 && !!document.querySelector('.saucer-mean-speed')
               && !!c && Number(c.dataset.draws) > 0 && !!c.dataset.charts; }""",
                         timeout=180_000)
    charts = pg.get_attribute(".saucer-charts", "data-charts")
    assert charts == "speed energy-split sigma energy-budget", charts  # from the view's model
    assert pg.locator(".saucer-charts-message").is_hidden()  # no error: the source was found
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
        }""", WCAG)
    assert v == [], "axe-core, dashboard in JupyterLab:\n" + json.dumps(v, indent=1, ensure_ascii=False)
