"""The version is written in one place, ``pyproject.toml``."""

import re
from importlib.metadata import version
from pathlib import Path

import saucer_edu

ROOT = Path(__file__).resolve().parents[1]


def test_version_comes_from_the_project_metadata():
    text = (ROOT / "pyproject.toml").read_text()
    declared = re.search(r'^\[project\][^\[]*?^version = "([^"]+)"', text, re.M | re.S).group(1)
    assert saucer_edu.__version__ == version("saucer_edu") == declared


def test_no_other_file_writes_the_version():
    pattern = re.compile(r"""__version__\s*=\s*["']\d""")
    hits = [str(p.relative_to(ROOT)) for p in (ROOT / "src").rglob("*.py") if pattern.search(p.read_text())]
    assert not hits, hits
