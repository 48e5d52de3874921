"""Serving the app to a whole class.

* :mod:`saucer_edu.serving.server` runs in the Voila / Jupyter Server process: a kernel
  manager with a cap on kernels and a "server full" page, and a kernel websocket connection
  that keeps tracebacks and malformed frames away (both named in ``voila.json``).
* :mod:`saucer_edu.serving.kernel` runs in each student's kernel: errors raised inside
  widget callbacks become a short message in the app instead of a traceback.
* :mod:`saucer_edu.serving.client` drives a served app over the kernel websocket (the widget
  protocol, no browser): ``python -m saucer_edu.serving.client URL`` checks a deployment.
* :mod:`saucer_edu.serving.load` runs many such sessions at once (tests, benchmarks).

Nothing here is imported by ``import saucer_edu`` or by :mod:`saucer_edu.dashboards`: the app
notebook (``apps/saucer.ipynb``) wires :mod:`~saucer_edu.serving.kernel` into the app.
"""
