"""Voila's private internals, in one place (tested against Voila 0.5).

The app's server (:mod:`saucer_edu.serving.server`) needs, without a public API for them:

* the table of sockets where preheated kernels wait for their page's request info, and of the
  info not yet delivered (:func:`request_info_waiters`, :func:`request_info_cache`;
  ``RequestInfoSocketHandler._waiters``, ``RequestInfoSocketHandler._cache``, class-level
  dicts shared by every handler): the app's handler of ``voila/query/<kernel_id>`` keeps one
  waiter per pool kernel and removes only its own;
* the preheated pools of Voila's kernel manager, one list of pool entries (futures) per
  notebook, and whether a kernel manager is Voila's preheating one (:func:`preheat_pools`,
  :func:`is_preheating`; ``VoilaKernelManager._pools``, ``VoilaKernelManager._initialize``).

:func:`missing` lists what the installed Voila lacks of these.
``tests/adapters/test_voila.py`` checks each of them against the installed version and names
that version when one has changed.
"""

from __future__ import annotations

from importlib import metadata
from typing import Any

from voila.request_info_handler import RequestInfoSocketHandler

__all__ = [
    "is_preheating",
    "missing",
    "preheat_pools",
    "request_info_cache",
    "request_info_waiters",
    "version",
]


def version() -> str:
    """The installed Voila version (what a failing adapter test names)."""
    return metadata.version("voila")


def missing(kernel_manager: object | None = None) -> list[str]:
    """What the installed Voila lacks of the internals this module uses, one line each (empty
    when all is there); ``kernel_manager``: an instance of Voila's preheating kernel manager to
    check its pools on."""
    out = []
    for name in ("_waiters", "_cache"):
        if not isinstance(getattr(RequestInfoSocketHandler, name, None), dict):
            out.append(f"RequestInfoSocketHandler.{name} is not a dict")
    if kernel_manager is not None:
        if not callable(getattr(kernel_manager, "_initialize", None)):
            out.append("the preheating kernel manager has no _initialize method")
        if not isinstance(getattr(kernel_manager, "_pools", None), dict):
            out.append("the preheating kernel manager has no dict _pools")
    return out


def request_info_waiters() -> dict[str, Any]:
    """Kernel id -> the socket its preheated kernel waits on for the page's request info."""
    return RequestInfoSocketHandler._waiters


def request_info_cache() -> dict[str, Any]:
    """Kernel id -> request info sent before its kernel's socket connected."""
    return RequestInfoSocketHandler._cache


def is_preheating(kernel_manager: object) -> bool:
    """Whether ``kernel_manager`` is Voila's preheating kernel manager (it keeps pools)."""
    return callable(getattr(kernel_manager, "_initialize", None))


def preheat_pools(kernel_manager: object) -> dict[str, list]:
    """Notebook -> its pool entries (futures of a started kernel and its render), or ``{}``."""
    pools = getattr(kernel_manager, "_pools", None)
    return pools if isinstance(pools, dict) else {}
