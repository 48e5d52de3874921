"""Dependency hygiene: every third-party module the package imports is a declared runtime
dependency, every declared one is used, and docs/dependencies.md gives each a reason."""

from __future__ import annotations

import ast
import importlib.metadata as md
import re
import sys
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

pytestmark = pytest.mark.slow  # reads every installed distribution's metadata

try:
    import tomllib
except ImportError:  # Python 3.10 (pytest brings tomli there)
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "saucer_edu"
#: Used as programs, not imported: ``python -m voila`` and the kernels Voila starts.
RUN_NOT_IMPORTED = {"voila"}


def _project() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def runtime() -> set[str]:
    return {canonicalize_name(Requirement(r).name) for r in _project()["dependencies"]}


def imported_distributions() -> dict[str, set[str]]:
    """``{distribution: {files}}`` of the third-party imports anywhere in ``src/saucer_edu``."""
    dists = md.packages_distributions()
    out: dict[str, set[str]] = {}
    for f in SRC.rglob("*.py"):
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                mods = [node.module]
            else:
                continue
            for m in mods:
                top = m.split(".")[0]
                if top in sys.stdlib_module_names or top == "saucer_edu":
                    continue
                for d in dists.get(top, [top]):
                    out.setdefault(canonicalize_name(d), set()).add(str(f.relative_to(ROOT)))
    return out


def test_every_import_of_the_package_is_a_declared_runtime_dependency():
    undeclared = {d: sorted(fs) for d, fs in imported_distributions().items() if d not in runtime()}
    assert not undeclared, f"imported by the package but not in [project] dependencies: {undeclared}"


def test_every_runtime_dependency_is_used():
    unused = runtime() - set(imported_distributions()) - RUN_NOT_IMPORTED
    assert not unused, f"declared but never imported by the package: {sorted(unused)}"


def test_every_dependency_has_its_reason_in_the_docs():
    text = (ROOT / "docs" / "dependencies.md").read_text()
    rows = re.findall(r"^\|([^|\n]*)\|([^|\n]*)\|(?:([^|\n]*)\|)?\s*$", text, re.M)
    documented: dict[str, set[str]] = {}
    for a, b, c in rows:
        extra, names = ("", a) if not c else (a.strip(), b)
        for name in re.split(r"[,\s]+", names.strip()):
            if re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]*", name):
                documented.setdefault(extra, set()).add(canonicalize_name(name))
    missing = sorted(runtime() - documented.get("", set()))
    assert not missing, f"runtime dependencies without a reason in docs/dependencies.md: {missing}"
    for extra, reqs in _project().get("optional-dependencies", {}).items():
        names = {canonicalize_name(Requirement(r).name) for r in reqs}
        missing = sorted(names - documented.get(extra, set()))
        assert not missing, f"extra {extra!r}: no reason in docs/dependencies.md for {missing}"
