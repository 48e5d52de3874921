"""The graded path end to end: an nbgrader course built from ``homework/source``.

For every homework set: generate the nbgrader source notebooks (``homework/build.py
--nbgrader``), release them (``nbgrader generate_assignment``), make three synthetic
submissions from the released notebook (all answers right, one typical slip, blank), grade them
with ``nbgrader autograde`` (local kernels, no container) and compare the autograded points of
every test cell with what they should be. Also: the released notebook holds neither the
solutions nor the hidden tests.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
SETS = ("hw1", "hw2", "hw3")
#: One typical slip per set: (solution cell id, line appended to it, question that loses points)
SLIPS = {
    "hw1": ("hw1-12", "answer_q3 = lam1 - lam2", "hw1.q3"),              # the order in Λ
    "hw2": ("hw2-10", "answer_q3 = 1 / (2 * S_max**2) - 1", "hw2.q3"),   # <ζ_τ²> of one harmonic
    "hw3": ("hw3-26", "answer_q7 = 1.5 * abs(robot.Lambda) * 0.2", "hw3.q7"),  # Hz as rad/s
}

pytestmark = pytest.mark.skipif(shutil.which("nbgrader", path=str(Path(sys.executable).parent))
                                is None, reason="nbgrader is not installed (test extra)")


def _course_module():
    spec = importlib.util.spec_from_file_location("homework_nbgrader_course",
                                                  ROOT / "homework" / "nbgrader_course.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


def _nbgrader(course: Path, *args: str) -> None:
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"  # alembic
    proc = subprocess.run([str(Path(sys.executable).parent / "nbgrader"), *args], cwd=course,
                          env=env, capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]


def _submission(release: nbformat.NotebookNode, source: nbformat.NotebookNode, kind: str,
                homework: str) -> nbformat.NotebookNode:
    """A student's notebook: the released one with answers filled in (or not)."""
    nb = nbformat.from_dict(release)
    solutions = {c.id: c.source for c in source.cells}
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        if kind != "blank" and meta.get("solution") and cell.cell_type == "code":
            cell.source = solutions[cell.id]
            if kind == "slip" and cell.id == SLIPS[homework][0]:
                cell.source += "\n" + SLIPS[homework][1]
    return nb


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """{(set, submission kind): {test cell: autograded points}} and the maximum points."""
    course_mod = _course_module()
    course = tmp_path_factory.mktemp("course")
    course_mod.write_course(course)
    out, maximum = {}, {}
    _nbgrader(course, "generate_assignment", "*")            # every set in one run
    for hw in SETS:
        release = nbformat.read(course / "release" / hw / f"{hw}.ipynb", as_version=4)
        source = nbformat.read(course / "source" / hw / f"{hw}.ipynb", as_version=4)
        for kind in ("right", "slip", "blank"):
            path = course / "submitted" / f"{kind}_student" / hw / f"{hw}.ipynb"
            path.parent.mkdir(parents=True)
            nbformat.write(_submission(release, source, kind, hw), path)
        maximum[hw] = course_mod.points(hw)
    _nbgrader(course, "autograde", "*")                      # nine submissions in one run
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        for hw in SETS:
            for kind in ("right", "slip", "blank"):
                nb = gb.find_submission_notebook(hw, hw, f"{kind}_student")
                out[hw, kind] = {g.name: g.auto_score for g in nb.grades if g.cell.cell_type == "code"}
    return out, maximum, course


@pytest.mark.parametrize("hw", SETS)
def test_scores_of_three_submissions(graded, hw):
    scores, maximum, _ = graded
    top = maximum[hw]
    assert len(top) >= 8 and set(top.values()) <= {1, 2}
    assert scores[hw, "right"] == top, "every right answer earns its points"
    slipped = "test_" + SLIPS[hw][2].replace(".", "_")
    assert scores[hw, "slip"] == {k: (0 if k == slipped else v) for k, v in top.items()}
    assert scores[hw, "blank"] == dict.fromkeys(top, 0)


def test_release_holds_no_solution_and_no_hidden_test(graded):
    _, _, course = graded
    for hw in SETS:
        text = (course / "release" / hw / f"{hw}.ipynb").read_text(encoding="utf-8")
        assert "BEGIN HIDDEN TESTS" not in text and "BEGIN SOLUTION" not in text
        assert "_np.linalg.norm(_a - _r)" not in text
        source = (course / "source" / hw / f"{hw}.ipynb").read_text(encoding="utf-8")
        assert "BEGIN HIDDEN TESTS" in source
        assert "answer_q1 = None  # YOUR CODE HERE" in text
