"""The type checker is clean on the typed layers (core, state, view: ``[tool.mypy]`` in
pyproject.toml)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow  # runs mypy

ROOT = Path(__file__).resolve().parents[1]


def test_mypy_is_clean_on_core_state_and_view():
    if subprocess.run([sys.executable, "-m", "mypy", "--version"], capture_output=True).returncode:
        if os.environ.get("CI"):
            pytest.fail("mypy is not installed (it is in the test extra)", pytrace=False)
        pytest.skip("mypy is not installed (it is in the test extra)")
    res = subprocess.run(
        [sys.executable, "-m", "mypy"], cwd=ROOT, capture_output=True, text=True, timeout=600
    )
    assert res.returncode == 0, res.stdout + res.stderr
