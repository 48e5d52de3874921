"""The graded path end to end: an nbgrader course built from ``homework/source``.

For every homework set: generate the nbgrader source notebooks (``homework/build.py
--nbgrader``), release them (``nbgrader generate_assignment``), make three synthetic
submissions from the released notebook (all answers right, one typical slip, blank), grade them
with ``nbgrader autograde`` (local kernels, no container) and compare the autograded points of
every test cell with what they should be. Also: the released notebook holds neither the
solutions nor the hidden tests; and ``homework/GRADING.md`` is followed command by command as
written, in a fresh home folder (install line and the browser step checked, not run):
autograde prints no warning, ``export`` counts the unmarked derivation as 0, and the feedback
holds no hidden test and no reference value.
"""

from __future__ import annotations

import importlib.util
import os
import re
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
    "hw1": ("hw1-12", "answer_q3 = lam1 - lam2", "hw1.q3"),  # the order in Λ
    "hw2": ("hw2-10", "answer_q3 = 1 / (2 * S_max**2) - 1", "hw2.q3"),  # <ζ_τ²> of one harmonic
    "hw3": ("hw3-26", "answer_q7 = 1.5 * abs(robot.Lambda) * 0.2", "hw3.q7"),  # Hz as rad/s
}

pytestmark = [
    pytest.mark.skipif(
        shutil.which("nbgrader", path=str(Path(sys.executable).parent)) is None,
        reason="nbgrader is not installed (test extra)",
    ),
    pytest.mark.slow,  # runs nbgrader on the homework
]


def _course_module():
    spec = importlib.util.spec_from_file_location(
        "homework_nbgrader_course", ROOT / "homework" / "nbgrader_course.py"
    )
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


def _nbgrader(course: Path, *args: str) -> None:
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"  # alembic
    proc = subprocess.run(
        [str(Path(sys.executable).parent / "nbgrader"), *args],
        cwd=course,
        env=env,
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]


def _submission(
    release: nbformat.NotebookNode, source: nbformat.NotebookNode, kind: str, homework: str
) -> nbformat.NotebookNode:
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
    _nbgrader(course, "generate_assignment", "*")  # every set in one run
    for hw in SETS:
        release = nbformat.read(course / "release" / hw / f"{hw}.ipynb", as_version=4)
        source = nbformat.read(course / "source" / hw / f"{hw}.ipynb", as_version=4)
        for kind in ("right", "slip", "blank"):
            path = course / "submitted" / f"{kind}_student" / hw / f"{hw}.ipynb"
            path.parent.mkdir(parents=True)
            nbformat.write(_submission(release, source, kind, hw), path)
        maximum[hw] = course_mod.points(hw)
    _nbgrader(course, "autograde", "*")  # nine submissions in one run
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


# ---------------------------------------------------------------------------------------
# homework/GRADING.md, followed as written
# ---------------------------------------------------------------------------------------
GUIDE = ROOT / "homework" / "GRADING.md"
#: Lines of the guide that a test cannot run as written, and what it does instead.
NOT_RUN = {
    "cd saucer_edu                     # your clone of the repository": "runs in the repository",
    "python -m venv .venv": "the test environment is that environment",
    ". .venv/bin/activate": "PATH starts with the test environment's bin",
    'pip install ".[grading]"': "the installed package is checked to declare that extra",
    "jupyter lab": "a browser application; the line before it checks the formgrader",
}


def _guide_commands() -> list[str]:
    blocks = re.findall(r"```bash\n(.*?)```", GUIDE.read_text(encoding="utf-8"), re.S)
    return [line.strip() for block in blocks for line in block.splitlines() if line.strip()]


def test_the_install_line_names_a_real_extra():
    from importlib.metadata import requires

    commands = _guide_commands()
    assert set(NOT_RUN) <= set(commands), "the guide changed: update NOT_RUN"
    assert 'pip install ".[grading]"' in commands
    extras = [r for r in requires("saucer_edu") or [] if 'extra == "grading"' in r]
    assert any(r.startswith("nbgrader") for r in extras), extras
    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    assert re.search(r'^grading = \[\n\s+"nbgrader', text, re.M)


def test_the_guide_as_written(tmp_path):
    """Every command of GRADING.md, in order, in a fresh home folder: alice's hw1 with one slip
    (the order in Λ) is autograded without warnings, exported with the unmarked derivation as
    0 (7 of 10), and her feedback holds no hidden test and no reference value."""
    home = tmp_path / "home"
    (home / "Downloads" / "alice").mkdir(parents=True)
    env = dict(os.environ, HOME=str(home))
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env.pop("JUPYTER_CONFIG_DIR", None)
    cwd, outputs = ROOT, {}
    for command in _guide_commands():
        if command in NOT_RUN:
            continue
        if command.startswith("cp ~/Downloads/alice/"):  # alice's upload, downloaded
            release = nbformat.read(cwd / "release" / "hw1" / "hw1.ipynb", as_version=4)
            source = nbformat.read(cwd / "source" / "hw1" / "hw1.ipynb", as_version=4)
            nbformat.write(
                _submission(release, source, "slip", "hw1"), home / "Downloads" / "alice" / "hw1.ipynb"
            )
        if command.startswith("cd "):
            cwd = Path(os.path.expanduser(command[3:].split("#")[0].strip().replace("~", str(home), 1)))
            assert cwd.is_dir(), command
            continue
        proc = subprocess.run(
            ["bash", "-c", command], cwd=cwd, env=env, capture_output=True, text=True, timeout=1800
        )
        assert proc.returncode == 0, (command, proc.stdout[-3000:], proc.stderr[-3000:])
        outputs[command] = proc.stdout + proc.stderr
    course = home / "course"
    assert cwd == course
    assert "formgrader" in outputs["jupyter server extension list 2>&1 | grep formgrader"]
    assert "enabled" in outputs["jupyter server extension list 2>&1 | grep formgrader"]
    auto = outputs["nbgrader autograde hw1"]
    assert "has changed!" not in auto and "SAWarning" not in auto, auto[-3000:]
    assert "WARNING" not in auto.replace("[IPKernelApp] WARNING | Kernel is running over TCP", "")
    import csv

    rows = list(csv.DictReader((course / "grades.csv").open(encoding="utf-8")))
    assert [(r["student_id"], float(r["score"]), float(r["max_score"])) for r in rows] == [
        ("alice", 7.0, 10.0)
    ], rows  # 8 autograded points, one lost; derivation: 0 of 2
    feedback = (course / "feedback" / "alice" / "hw1" / "hw1.html").read_text(encoding="utf-8")
    autograded = (course / "autograded" / "alice" / "hw1" / "hw1.ipynb").read_text(encoding="utf-8")
    assert "BEGIN HIDDEN TESTS" in autograded and "Traceback" in autograded  # what is taken out
    assert "BEGIN HIDDEN TESTS" not in feedback and "_np.array([" not in feedback
    answers = _course_module()._sibling("answers")
    for qid in ("hw1.q1", "hw1.q2", "hw1.q3", "hw1.q4", "hw1.q6", "hw1.q7"):
        value = float(answers.reference(qid))
        assert f"{abs(value):.6f}"[:7] not in feedback, qid
    assert "Score: 7.0 / 10.0" in feedback
    assert "GenerateFeedbackApp | WARNING" not in outputs["nbgrader generate_feedback hw1"]
