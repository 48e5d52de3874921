"""The Voila internals the app's server relies on (``saucer_edu.adapters.voila``) are still
there and behave as the adapter expects. A failure names the installed Voila version and the
internal that changed: adapt that one module."""

from __future__ import annotations

from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
from traitlets.config import Configurable
from voila.request_info_handler import RequestInfoSocketHandler
from voila.voila_kernel_manager import voila_kernel_manager_factory

from saucer_edu.adapters import voila as internals

VERSION = f"Voila {internals.version()}"


class _Parent(Configurable):  # what Voila's kernel manager reads of the Voila app when built
    root_dir = "."
    notebook_path = None
    base_url = server_url = "/"
    port = 0


def test_the_request_info_tables_are_there_and_shared_by_every_handler():
    assert internals.missing() == [], f"{VERSION}: adapt saucer_edu/adapters/voila.py: {internals.missing()}"
    assert internals.request_info_waiters() is RequestInfoSocketHandler._waiters, VERSION
    assert internals.request_info_cache() is RequestInfoSocketHandler._cache, VERSION


def test_voilas_preheating_kernel_manager_has_its_pools(tmp_path, monkeypatch):
    """Built as Voila builds it (``voila_kernel_manager_factory``), with and without preheating
    (pools of size 0: no kernel is started), for a folder with one notebook: one pool, empty."""
    (tmp_path / "a.ipynb").write_text("{}")
    monkeypatch.setattr(_Parent, "root_dir", str(tmp_path))
    preheating = voila_kernel_manager_factory(
        AsyncMappingKernelManager, preheat_kernel=True, default_pool_size=0
    )
    km = preheating(parent=_Parent())
    problems = internals.missing(km)
    assert problems == [], f"{VERSION}: adapt saucer_edu/adapters/voila.py: {problems}"
    assert internals.is_preheating(km) and internals.preheat_pools(km) == {"a.ipynb": []}, VERSION
    plain = voila_kernel_manager_factory(AsyncMappingKernelManager, preheat_kernel=False, default_pool_size=1)
    km = plain(parent=_Parent())
    assert not internals.is_preheating(km) and internals.preheat_pools(km) == {}, VERSION
