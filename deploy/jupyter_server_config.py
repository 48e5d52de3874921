"""Settings of each student's single-user Jupyter server when the app is served by JupyterHub.

The same protections as ``voila.json`` gives the one-server setup: the app is the landing
page, the saucer template (no CDN, a "session ended" banner), no sources or tracebacks in the
browser -- also none from widget callbacks -- malformed websocket frames dropped, idle kernels
culled, a killed kernel reported instead of silently restarted.

Used by ``deploy/jupyterhub_config.py`` (``--config`` of ``jupyterhub-singleuser``) and, in a
Zero to JupyterHub image, copied to ``/etc/jupyter/jupyter_server_config.py``
(see docs/deploy.md).
"""

c = get_config()  # noqa: F821 - provided by traitlets when the file is loaded

APP = "/voila/render/apps/saucer.ipynb"

c.ServerApp.default_url = APP
c.ServerApp.terminals_enabled = False  # students get the app, not a shell
c.ServerApp.kernel_websocket_connection_class = "saucer_edu.serving.server.GuardedWebsocketConnection"
c.ServerApp.kernel_manager_class = "saucer_edu.serving.server.CappedKernelManager"
c.CappedKernelManager.kernel_manager_class = "saucer_edu.serving.server.LeanKernelManager"  # no debugger
c.CappedKernelManager.max_kernels = 4  # one student's tabs; more gets the "app is full" page
c.CappedKernelManager.unconnected_timeout = 120  # a page left before it loaded: kernel shut down

c.MappingKernelManager.allow_tracebacks = False
c.MappingKernelManager.cull_idle_timeout = 1800
c.MappingKernelManager.cull_interval = 60
c.MappingKernelManager.cull_connected = True
c.KernelRestarter.restart_limit = 0  # a killed kernel is reported dead: the page offers a reload
# the server's watcher of each kernel keeps this many message signatures against replays
# (jupyter_client's default, 65 536, is ~6 MiB per busy kernel; docs/performance.md)
c.Session.digest_history_size = 4096
# websocket_max_message_size stays Tornado's default here (the app's voila.json lowers it to
# 64 KiB): a student's own server also runs JupyterLab, whose cells travel in those frames,
# and one pod per student means a large frame costs nobody else anything

c.VoilaConfiguration.template = "saucer"
c.VoilaConfiguration.show_tracebacks = False
c.VoilaConfiguration.strip_sources = True
c.VoilaConfiguration.allow_template_override = "NO"
c.VoilaConfiguration.allow_theme_override = "NO"
