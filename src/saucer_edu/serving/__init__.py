"""Serving the app to a whole class.

* :mod:`saucer_edu.serving.server` runs in the Voila / Jupyter Server process: a kernel
  manager with a cap on kernels and a "server full" page, and a kernel websocket connection
  that keeps tracebacks and malformed frames away (both named in ``voila.json``).
* :mod:`saucer_edu.serving.kernel` runs in each student's kernel: errors raised inside
  widget callbacks become a short message in the app instead of a traceback.
* :mod:`saucer_edu.serving.lean_kernel` starts each student's kernel (no debugger, a memory
  limit, and -- opted into in ``voila.json`` -- the ipykernel tunings of
  :mod:`saucer_edu.adapters.ipykernel`).

The client that drives a served app over the widget protocol (tests, benchmarks, checking a
deployment) is test tooling and lives with the serving tests (``tests/serving/widget_client.py``,
``tests/serving/class_load.py``), not in the package.

Nothing here is imported by ``import saucer_edu`` or by :mod:`saucer_edu.dashboards`: the app
notebook (``apps/saucer.ipynb``) wires :mod:`~saucer_edu.serving.kernel` into the app.
"""
