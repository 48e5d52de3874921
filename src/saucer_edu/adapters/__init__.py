"""The only place where saucer_edu touches a framework's private internals.

One module per framework. Every other module of the package uses public APIs only; each
adapter has a test that fails loudly, naming the installed version, when the internals it
relies on change (``tests/adapters/``; ``bash run.sh upgrade`` runs them first).

* :mod:`~saucer_edu.adapters.ipywidgets` -- the number boxes' echo and locks, the guard's hooks;
* :mod:`~saucer_edu.adapters.ipykernel` -- the lean kernel's opt-in patches;
* :mod:`~saucer_edu.adapters.tornado` -- the accept guard on the server's listening sockets;
* :mod:`~saucer_edu.adapters.voila` -- the request-info waiters and the preheated pools;
* :mod:`~saucer_edu.adapters.jupyter_server` -- kernels still starting, the status message.
"""
