# ruff: noqa: E501  (a table of answers: one question a line reads best)
"""Every *predict, then check* question of a lecture is asked before any cell shows its answer.

For each lecture notebook the widget section's numbered questions are listed below with the
words and numbers of their answers (those of the lecturer's guide, ``docs/teaching.md``). The
cells before the question cell are executed, and neither their sources nor their outputs may
contain any of those answers. A question the table does not list fails the test, so a new
question comes with its answer words.
"""

from __future__ import annotations

import re
from pathlib import Path

import nbclient
import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]

#: notebook -> one tuple of answer strings per question, in order
ANSWERS: dict[str, list[tuple[str, ...]]] = {
    "00_added_mass_and_the_fluid.ipynb": [
        ("98.17", "\\alpha/\\beta)^2 = 4"),  # (392.7 J/m broadside equals M + m = 392.7 kg/m: not a clue)
        ("76°", "atan 4"),
        ("6.903", "moves no fluid"),
        ("quadruples", "24.54"),
    ],
    "01_equations_of_motion.ipynb": [
        ("cannot swim", "\\Lambda = 0", "Λ = 0", "0.25"),
        ("changes sign", "0.1071"),
        ("0.2222", "\\mu_2 \\to \\infty"),
        ("vacuum", "\\Lambda = 0", "Λ = 0"),
        ("0.0556", "0.05556", "dilutes"),
    ],
    "02_tumbling.ipynb": [
        ("-0.0444", "−0.0444", "-90°", "−90°", "\\omega\\Lambda(\\eta_0, \\xi_0)", "ωΛ(η0, ξ0)"),
        ("0.1048", "0.0524", "-58", "−58"),
        ("-135", "−135"),
        ("122", "backwards"),
        ("reflected", "180°", "\\omega\\Lambda(\\eta_0, \\xi_0)", "ωΛ(η0, ξ0)"),
    ],
    "03_zigzag.ipynb": [
        ("-90", "−90", "perpendicular", "\\sin\\psi, \\cos\\psi"),
        ("-180", "−180", "(\\sin\\psi,\\ \\cos\\psi)"),
        ("clockwise", "-135", "−135"),
        ("backwards", "90°"),
        ("along the rail", "-135", "−135", "45°"),
    ],
    "04_examples_1_to_3.ipynb": [
        ("1.841", "105", "J_1'", "first maximum"),
        ("3.8317", "first zero", "almost) stops"),
        ("reversed", "backwards", "J_1(4.5)"),
        ("0.4768", "0.477", "E10"),
        ("speed 0", "no area", "enclos"),
        ("0.0647", "0.0069", "0.06465"),
    ],
    "05_small_amplitudes.ipynb": [
        ("factor 4", "drops by 4", "1.395e-4", "0.0001395"),
        ("14%", "0.880", "0.88", "J_1(1)", "0.440"),
        ("5.556e-8", "5.556e-08"),
        ("5.555e-6", "5.555e-06", "a hundred times"),
        ("upper bound", "J_1(\\varepsilon) < \\varepsilon/2"),
    ],
    "06_engineering_estimates.ipynb": [
        ("28.3", "pokes out", "does not fit"),
        ("16.7", "11.5", "11.6", "β − r", "\\beta - r"),
        ("23.0", "6.28", "27 ×", "27×", "about 27", "27 times"),
        ("fitting is geometry",),
        ("11.2", "twice as fast"),
    ],
    "07_validation_and_errata.ipynb": [
        ("-0.0249", "−0.0249", "-0.0392", "−0.0392", "too slow"),
        ("k = 5, 9", "5, 9, 13", "$k = 5$ and $9$"),
        ("(-1)^{(k-1)/2}", "(k - 1)/2$ is even", "(k-1)/2 even"),
        ("same way", "same direction"),
        ("1.9e-5", "1.9e-05", "3e-9", "3e-09"),
    ],
}
#: notebook -> the numbers of its conceptual questions (the lecturer's guide gives the setting
#: that reveals each)
CONCEPTUAL: dict[str, tuple[int, ...]] = {
    "00_added_mass_and_the_fluid.ipynb": (2, 3, 4),  # impulse along?, circle, double speed
    "01_equations_of_motion.ipynb": (1, 2, 4, 5),  # circle, swap, no fluid, same added mass
    "02_tumbling.ipynb": (2, 4, 5),  # double, opposite offset, quarter turn
    "03_zigzag.ipynb": (3, 4, 5),  # turn the rail, half a turn, along the rail
    "04_examples_1_to_3.ipynb": (5, 6),  # freeze the rocking, double it
    "05_small_amplitudes.ipynb": (4, 5),  # ten times smaller, always too fast?
    "06_engineering_estimates.ipynb": (4, 5),  # double f, halve A and double f
    "07_validation_and_errata.ipynb": (4, 5),  # direction right?, larger k
}
LECTURES = sorted((ROOT / "notebooks").glob("*.ipynb"))


def _text_of(cell) -> str:
    out = [cell.source]
    for o in cell.get("outputs", []):
        out.append(o.get("text", ""))
        for mime in ("text/plain", "text/markdown", "text/html"):
            out.append(o.get("data", {}).get(mime, ""))
    return "\n".join(out)


def _squash(text: str) -> str:
    return re.sub(r"\s+", " ", text)


def test_every_lecture_is_listed():
    assert sorted(ANSWERS) == sorted(CONCEPTUAL) == [p.name for p in LECTURES]


@pytest.mark.slow  # executes the notebook
@pytest.mark.parametrize("path", LECTURES, ids=[p.stem for p in LECTURES])
def test_questions_come_before_their_answers(path):
    nb = nbformat.read(path, as_version=4)
    where = [
        i
        for i, c in enumerate(nb.cells)
        if c.cell_type == "markdown" and "## One idea, one widget" in c.source
    ]
    assert len(where) == 1, "one widget section per lecture"
    q = where[0]
    section = nb.cells[q].source.split("## One idea, one widget", 1)[1].split("\n## ", 1)[0]
    asked = re.findall(r"^\d+\. (.+)$", section, flags=re.M)
    assert len(asked) == len(ANSWERS[path.name]), (
        f"{path.name} asks {len(asked)} questions; list the answer words of each in ANSWERS"
    )
    # at least two of them conceptual (a change to the robot or the gait whose outcome is a
    # direction, a yes/no or a trend, not a number to compute), as CONCEPTUAL declares
    assert len(CONCEPTUAL[path.name]) >= 2 and max(CONCEPTUAL[path.name]) <= len(asked)
    # the widget itself follows the questions
    assert nb.cells[q + 1].cell_type == "code" and "lecture_widgets." in nb.cells[q + 1].source
    # run everything before the questions, and look at what it shows
    before = nbformat.v4.new_notebook(cells=[c for c in nb.cells[:q]], metadata=nb.metadata)
    nbclient.NotebookClient(
        before, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}
    ).execute()
    shown = _squash("\n".join(_text_of(c) for c in before.cells))
    for k, words in enumerate(ANSWERS[path.name], start=1):
        for w in words:
            assert _squash(w) not in shown, (
                f"{path.name}: the answer to question {k} ({w!r}) is shown before it"
            )
