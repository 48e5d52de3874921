"""Jupyter Server's (and its jupyter_client base's) private internals, in one place (tested
against Jupyter Server 2 and jupyter_client 8).

The app's server (:mod:`saucer_edu.serving.server`) needs, without a public API for them:

* the kernels a kernel manager is still starting (:func:`starting_kernel_ids`;
  ``MultiKernelManager._pending_kernels``): the class cap counts them with the running ones,
  so that a burst of page loads cannot start more kernels than the cap;
* to send a kernel's ``status`` message to its page with a reason (a culled kernel's page says
  why): the app's websocket connection overrides
  ``ZMQChannelsWebsocketConnection._send_status_message(status)``
  (:data:`STATUS_MESSAGE_METHOD`, checked by :func:`missing`).

``tests/adapters/test_jupyter_server.py`` checks each of them against the installed versions
and names them when one has changed.
"""

from __future__ import annotations

import inspect
from importlib import metadata

from jupyter_server.services.kernels.connection.channels import ZMQChannelsWebsocketConnection

__all__ = ["STATUS_MESSAGE_METHOD", "missing", "starting_kernel_ids", "version"]

#: the method of Jupyter Server's websocket connection that sends a kernel's status to its page
STATUS_MESSAGE_METHOD = "_send_status_message"


def version() -> str:
    """The installed Jupyter Server and jupyter_client versions (what a failing test names)."""
    server, client = metadata.version("jupyter_server"), metadata.version("jupyter_client")
    return f"jupyter_server {server}, jupyter_client {client}"


def missing(kernel_manager: object | None = None) -> list[str]:
    """What the installed packages lack of the internals this module uses, one line each (empty
    when all is there); ``kernel_manager``: a kernel manager (jupyter_client's
    ``MultiKernelManager`` or a subclass) to check ``_pending_kernels`` on."""
    out = []
    method = getattr(ZMQChannelsWebsocketConnection, STATUS_MESSAGE_METHOD, None)
    if not callable(method):
        out.append(f"ZMQChannelsWebsocketConnection.{STATUS_MESSAGE_METHOD} is gone")
    else:
        params = [p for p in inspect.signature(method).parameters if p != "self"]
        if params != ["status"]:
            out.append(
                f"ZMQChannelsWebsocketConnection.{STATUS_MESSAGE_METHOD} takes {params}, not ['status']"
            )
    if kernel_manager is not None and not isinstance(getattr(kernel_manager, "_pending_kernels", None), dict):
        out.append("MultiKernelManager instances have no dict _pending_kernels")
    return out


def starting_kernel_ids(kernel_manager: object) -> set[str]:
    """Ids of the kernels ``kernel_manager`` (a ``MultiKernelManager``) is starting, not yet
    running."""
    pending = getattr(kernel_manager, "_pending_kernels", None)
    return set(pending) if isinstance(pending, dict) else set()
