"""Every notebook of the repository runs top to bottom without an error.

Lecture notebooks (``notebooks/``), both builds of the homework (``homework/student/``,
``homework/instructor/``) and the app (``apps/``) are executed with nbclient on the kernel
``python3``; the test checks that this kernel is the Python running the tests (the project's
virtual environment), not some other interpreter on the machine. Student notebooks contain
``answer = None`` stubs: their self-checks must say "not answered yet", not raise.
"""

from __future__ import annotations

import json
import os
import re
import sys
from pathlib import Path

import nbclient
import nbformat
import pytest

import saucer_edu as se

pytestmark = pytest.mark.slow  # executes every lecture notebook

ROOT = Path(__file__).resolve().parents[1]
LECTURES = sorted((ROOT / "notebooks").glob("*.ipynb"))
STUDENT = sorted((ROOT / "homework" / "student").glob("*.ipynb"))
INSTRUCTOR = sorted((ROOT / "homework" / "instructor").glob("*.ipynb"))
APPS = sorted((ROOT / "apps").glob("*.ipynb"))
ALL = LECTURES + STUDENT + INSTRUCTOR + APPS
STORED_CLEAN = LECTURES + STUDENT + INSTRUCTOR + sorted((ROOT / "homework" / "source").glob("*.ipynb"))

EXPECTED_LECTURES = [
    "00_added_mass_and_the_fluid",
    "01_equations_of_motion",
    "02_tumbling",
    "03_zigzag",
    "04_examples_1_to_3",
    "05_small_amplitudes",
    "06_engineering_estimates",
    "07_validation_and_errata",
]
#: Equation labels of the paper's LaTeX source.
PAPER_LABELS = {
    "matrix1",
    "matrix2",
    "matrix3",
    "matrix4",
    "momentum",
    "momentum1",
    "uv0",
    "uv",
    "XYdot",
    "XYdot1",
    "XYdot2",
    "inertial",
    "L1",
    "L2",
    "L3a",
    "dotphi",
    "V-tilde",
    "phi-tilde",
    "Lambda",
    "contr-funct-1",
    "V-tumbl",
    "tilde",
    "UV",
    "dotphi1",
    "solution-form",
    "Bessel",
    "V-final",
    "energy",
    "rail-0pi",
    "rail-psi",
    "V-sin",
    "sigma-sin",
    "rest",
    "solution-form1",
    "WJ",
    "linear-phi",
    "Gener-linear",
}
_PROBE = "import sys as _s, json as _j; print('KERNEL ' + _j.dumps([_s.executable, _s.prefix]))"


def _ids(paths):
    return [str(p.relative_to(ROOT)) for p in paths]


def execute(path: Path, timeout: int = 300) -> nbformat.NotebookNode:
    """Run a notebook in its own directory on kernel python3; return it with outputs."""
    nb = nbformat.read(path, as_version=4)
    probe = nbformat.v4.new_code_cell(_PROBE)
    probe.id = "test-kernel-probe"
    nb.cells.insert(0, probe)
    client = nbclient.NotebookClient(
        nb, kernel_name="python3", timeout=timeout, resources={"metadata": {"path": str(path.parent)}}
    )
    client.execute()
    return nb


def kernel_of(nb: nbformat.NotebookNode) -> tuple[str, str]:
    text = "".join(o.get("text", "") for o in nb.cells[0].outputs)
    executable, prefix = json.loads(text.split("KERNEL ", 1)[1])
    return executable, prefix


def test_the_lecture_series_is_complete():
    assert [p.stem for p in LECTURES] == EXPECTED_LECTURES


@pytest.mark.parametrize("path", ALL, ids=_ids(ALL))
def test_notebook_executes(path):
    nb = execute(path)
    executable, prefix = kernel_of(nb)
    assert os.path.abspath(prefix) == os.path.abspath(sys.prefix), (
        f"kernel python3 runs {executable}, not the test environment's {sys.executable}"
    )
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
    assert not errors
    if path in LECTURES:  # what the lectures print, for tests/test_secrecy_of_outputs.py
        from executed import store

        store(path, nb)
    if path in STUDENT:
        text = _plain_outputs(nb)
        assert "Not answered yet" in text
        assert "✅" not in text


def _plain_outputs(nb) -> str:
    out = []
    for c in nb.cells:
        for o in c.get("outputs", []):
            out.append(o.get("text", ""))
            out.append(o.get("data", {}).get("text/plain", ""))
    return "\n".join(out)


@pytest.mark.parametrize("path", STORED_CLEAN, ids=_ids(STORED_CLEAN))
def test_notebook_is_stored_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [], f"cell {cell.id} has outputs"
            assert cell.execution_count is None, f"cell {cell.id} has an execution count"
    assert nb.metadata.get("kernelspec", {}).get("name") == "python3"


@pytest.mark.parametrize("path", LECTURES, ids=_ids(LECTURES))
def test_lecture_has_equations_try_this_and_a_valid_dashboard(path):
    nb = nbformat.read(path, as_version=4)
    md = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    assert "$$" in md and "Try this" in md
    labels = set(re.findall(r"`([\w-]+)`", md)) | set(re.findall(r"\\tag\{([\w-]+)\}", md))
    assert len(labels & PAPER_LABELS) >= 2, "the equations are not referred to by the paper's labels"
    presets = re.findall(r'Dashboard\(preset="([\w-]+)"\)', code)
    assert presets, "the matching dashboard is not embedded"
    assert set(presets) <= set(se.examples.presets())
    assert "import saucer_edu" in code and "plt." in code


def test_notebooks_do_not_name_machine_paths():
    """No absolute path of this checkout or of the Python environment leaks into a notebook."""
    here = {str(ROOT), str(Path(sys.prefix)), str(Path(sys.base_prefix)), str(Path.home())}
    for path in STORED_CLEAN + APPS:
        text = path.read_text(encoding="utf-8")
        for p in here:
            assert p not in text, (path, p)
