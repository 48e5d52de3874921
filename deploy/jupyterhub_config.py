"""JupyterHub for a class: every student logs in and gets their own app.

Each user gets a single-user Jupyter server (settings in ``deploy/jupyter_server_config.py``)
whose landing page is the app, ``/user/<name>/voila/render/apps/saucer.ipynb``: one kernel per
student, nothing shared between students.

As shipped this is the configuration the test suite runs (``tests/serving/test_hub.py``):
``DummyAuthenticator`` (any user name, one shared password) and ``SimpleLocalProcessSpawner``
(every server a local process of the hub's own Unix user) -- fine on a laptop or for a test,
**not** for students: on a real hub set your university's authenticator (OAuth, LDAP, ...)
and a spawner that isolates users (``jupyterhub.spawner.LocalProcessSpawner`` with Unix
accounts, DockerSpawner, or KubeSpawner via Zero to JupyterHub; see docs/deploy.md).

    jupyterhub -f deploy/jupyterhub_config.py

Environment variables (all optional):

``SAUCER_HUB_IP``, ``SAUCER_HUB_PORT``      public address (127.0.0.1:8000)
``SAUCER_HUB_INTERNAL_PORT``                hub API port (8081)
``SAUCER_PROXY_API_PORT``                   configurable-http-proxy API port (8001)
``SAUCER_HUB_STATE``                        folder for the database, cookie secret, user homes
``SAUCER_HUB_PASSWORD``                     the dummy authenticator's password
``SAUCER_CHP``                              path of ``configurable-http-proxy``
``SAUCER_MEM_LIMIT``                        memory limit per user server (e.g. ``300M``; for
                                            spawners that enforce it)
"""

import os
import shutil
import sys
from pathlib import Path

from saucer_edu import app as saucer_app  # the hub runs from the environment the app is installed in

c = get_config()  # noqa: F821 - provided by traitlets when the file is loaded

REPO = Path(__file__).resolve().parents[1]
STATE = Path(os.environ.get("SAUCER_HUB_STATE", REPO / "build" / "hub"))
STATE.mkdir(parents=True, exist_ok=True)
BIN = Path(sys.executable).parent  # the environment jupyterhub runs from has the app installed

# ---------------------------------------------------------------- network (loopback by default)
c.JupyterHub.ip = os.environ.get("SAUCER_HUB_IP", "127.0.0.1")
c.JupyterHub.port = int(os.environ.get("SAUCER_HUB_PORT", "8000"))
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = int(os.environ.get("SAUCER_HUB_INTERNAL_PORT", "8081"))
c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{os.environ.get('SAUCER_PROXY_API_PORT', '8001')}"
chp = (
    os.environ.get("SAUCER_CHP")
    or shutil.which("configurable-http-proxy")
    or str(REPO / "build" / "node" / "node_modules" / ".bin" / "configurable-http-proxy")
)
c.ConfigurableHTTPProxy.command = [chp]

# ---------------------------------------------------------------- state
c.JupyterHub.db_url = f"sqlite:///{STATE / 'jupyterhub.sqlite'}"
c.JupyterHub.cookie_secret_file = str(STATE / "jupyterhub_cookie_secret")
c.JupyterHub.pid_file = str(STATE / "jupyterhub.pid")
c.ConfigurableHTTPProxy.pid_file = str(STATE / "proxy.pid")
c.JupyterHub.cleanup_servers = True  # stopping the hub stops the users' servers

# ---------------------------------------------------------------- who logs in (replace on a real hub)
c.JupyterHub.authenticator_class = "dummy"
c.DummyAuthenticator.password = os.environ.get("SAUCER_HUB_PASSWORD", "saucer")
c.Authenticator.allow_all = True

# ---------------------------------------------------------------- each student's server (replace the spawner)
c.JupyterHub.spawner_class = "simple"  # jupyterhub.spawner.SimpleLocalProcessSpawner
c.SimpleLocalProcessSpawner.home_dir_template = str(STATE / "home" / "{username}")
c.Spawner.cmd = [str(BIN / "jupyterhub-singleuser")]
c.Spawner.notebook_dir = str(REPO)  # apps/saucer.ipynb lives here (read by every user)
c.Spawner.args = [f"--config={REPO / 'deploy' / 'jupyter_server_config.py'}"]
if os.geteuid() == 0:  # a CI container: the simple spawner runs the servers as the hub's user
    c.Spawner.args.append("--ServerApp.allow_root=True")
c.Spawner.default_url = "/voila/render/apps/saucer.ipynb"
c.Spawner.environment = {
    # the app's Voila template from the installed package (also an editable install of a
    # source checkout, where nothing is copied to <prefix>/share/jupyter)
    "JUPYTER_PATH": saucer_app.jupyter_path(os.environ.get("JUPYTER_PATH")),
    "PYTHONPATH": os.pathsep.join(p for p in (str(REPO / "src"), os.environ.get("PYTHONPATH", "")) if p),
}
c.Spawner.mem_limit = os.environ.get("SAUCER_MEM_LIMIT") or None
c.Spawner.start_timeout = 120
c.Spawner.http_timeout = 120

# idle students' servers are stopped by the hub's idle culler service when it is installed
# (pip install jupyterhub-idle-culler; see docs/deploy.md); their kernels are culled by the
# single-user settings in any case.
