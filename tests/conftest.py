"""Fixtures of the validation suite (robots, gaits, frequencies from support.py), and the one
headless Chromium shared by the browser and serving tests (Playwright's sync API allows one
instance per process)."""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import pytest

import saucer_edu as se
from support import GAITS, OMEGAS, ROBOTS


def pytest_ignore_collect(collection_path: Path, config: pytest.Config) -> bool | None:
    """With ``-m "not slow ..."`` (``bash run.sh quick``), a test module marked slow as a whole
    (``pytestmark = pytest.mark.slow``) is not even imported: its tests would be deselected
    anyway, and importing the slow modules is a third of the quick loop's time."""
    if collection_path.suffix != ".py" or not collection_path.name.startswith("test_"):
        return None
    if "not slow" not in (config.getoption("markexpr", "") or ""):
        return None
    head = collection_path.read_text(encoding="utf8")
    m = re.search(r"^pytestmark = (\[[^\]]*\]|.*)$", head, re.M)
    return True if m and "pytest.mark.slow" in m.group(1) else None


@pytest.fixture(scope="session")
def node() -> str:
    """Path of ``node``: the browser engine's comparisons with the core run in it (a test
    module that needs more, such as test_js's pinned tools, defines its own)."""
    exe = shutil.which("node")
    if exe is None:
        reason = "Node.js is not installed (Debian package 'nodejs'): the engine runs in it"
        if os.environ.get("CI"):
            pytest.fail(f"{reason}, and CI must run these checks", pytrace=False)
        pytest.skip(reason)
    return exe


@pytest.fixture(params=list(ROBOTS), ids=list(ROBOTS))
def robot(request) -> se.Robot:
    return ROBOTS[request.param]


@pytest.fixture(params=list(GAITS), ids=list(GAITS))
def gait(request) -> se.ExactGait:
    return GAITS[request.param]


@pytest.fixture(params=OMEGAS, ids=[f"omega={w:.3g}" for w in OMEGAS])
def omega(request) -> float:
    return request.param


CHROMIUM = os.environ.get("SAUCER_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]


def _browser_unavailable(reason: str) -> None:
    if os.environ.get("CI"):
        pytest.fail(f"browser tests must run in CI but {reason}", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def browser():
    """Headless system Chromium (skipped with a reason when missing, unless ``CI`` is set)."""
    if not Path(CHROMIUM).exists():
        _browser_unavailable(
            f"Chromium not found at {CHROMIUM} (install the Debian package 'chromium' or set SAUCER_CHROMIUM)"
        )
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _browser_unavailable("the 'playwright' Python package is not installed")
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        try:
            yield b
        finally:
            b.close()
