"""What the lectures and the course site *print* gives no homework answer away.

``tests/test_homework.py`` searches the stored texts (notebooks are stored without outputs);
this module searches what the executed lecture notebooks print — the same outputs the course
site shows (``docs/site/build.py``) — and the site's own pages, for every reference answer of
the homework: to four and to three significant digits, and as a percentage where an answer is
a ratio that is naturally printed in per cent. The executed notebooks come from the site's
execution cache, the suite's own cache, or a fresh run (``tests/executed.py``).

The search is shown to work on the leaks that were there: notebook 7 prints λ₁, λ₂, Λ and δ₂
of its robot, and notebook 5 the relative error of the linear law at φ̂ = 0.3 — the questions
of homework 1 and homework 3 exercise 2 were about exactly those until they got a robot and a
φ̂ of their own.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import saucer_edu as se
from executed import executed
from saucer_edu.homework._questions import QUESTIONS
from test_homework import _fmt, _plain_values, answers

pytestmark = pytest.mark.slow  # executes the homework notebooks

ROOT = Path(__file__).resolve().parents[1]
LECTURES = sorted((ROOT / "notebooks").glob("*.ipynb"))
#: a run of base64 (embedded images in HTML outputs): digits in it are not printed numbers
_BLOB = re.compile(r"[A-Za-z0-9+/]{60,}={0,2}")


def _printed(nb) -> str:
    out = []
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            out.append(o.get("text", ""))
            for mime, value in o.get("data", {}).items():
                if mime.startswith("text/") and isinstance(value, str):
                    out.append(value)
            out.append(o.get("evalue", ""))
    return _BLOB.sub(" ", "\n".join(out))


@pytest.fixture(scope="module")
def printed() -> dict[str, str]:
    """{page: printed text}: every lecture's outputs and the site's own pages."""
    pages = {}
    for path in LECTURES:
        nb, _ = executed(path)
        pages[path.name] = _printed(nb)
    for md in sorted((ROOT / "docs" / "site").glob("*.md")):
        pages[f"site/{md.name}"] = md.read_text(encoding="utf-8")
    return pages


def _forms(qid: str, v: float) -> set[str]:
    """How a lecture might print v: four and three significant digits, per cent for ratios."""
    forms = set(_fmt(v))
    three = f"{abs(v):.3g}"
    if "e" not in three and len(three.replace(".", "").strip("0")) >= 3:
        forms.add(three)
    if "percent" in answers.compute(qid).mistakes:
        forms |= {f"{100 * abs(v):.1f}%", f"{100 * abs(v):.2g}%", f"{100 * abs(v):.1f} %"}
    return forms


def _found(form: str, text: str) -> re.Match | None:
    return re.search(rf"(?<![\d.]){re.escape(form)}", text)  # more digits may follow


def test_lectures_and_site_print_no_homework_answer(printed):
    assert len(printed) >= len(LECTURES) == len(list((ROOT / "notebooks").glob("0*.ipynb"))) >= 8
    assert all(len(printed[p.name]) > 200 for p in LECTURES), "every lecture prints something"
    values = list(_plain_values())
    assert len(values) >= 20
    for qid, v in values:
        for form in _forms(qid, v):
            for page, text in printed.items():
                m = _found(form, text)
                assert m is None, (
                    f"{qid}: its answer {form} is printed by {page}: "
                    f"{text[max(0, m.start() - 80) : m.end() + 20]!r}"
                )


def test_the_search_finds_what_the_lectures_printed_before(printed):
    """The leaks of the old homework are found by the same search: notebook 7's robot (once hw1's)
    and notebook 5's φ̂ = 0.3 (once hw3 exercise 2's); today's homework asks about others."""
    old = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)
    text7 = printed["07_validation_and_errata.ipynb"]
    assert any(_found(s, text7) for s in _fmt(old.delta2)), "notebook 7 prints δ₂ of its robot"
    assert any(_found(s, text7) for s in _fmt(old.Lambda)), "notebook 7 prints Λ of its robot"
    from scipy import special

    x = 0.3
    err = (x / 2 - special.j1(x)) / special.j1(x)
    assert any(_found(s, printed["05_small_amplitudes.ipynb"]) for s in _forms("hw3.q2", err))
    hw1 = se.Robot(**QUESTIONS["hw1.q1"].params["robot"])
    assert not math.isclose(hw1.Lambda, old.Lambda, rel_tol=1e-2)
    assert QUESTIONS["hw3.q2"].params["phi_hat"] != "3/10"
    assert float(answers.reference("hw3.q2")) != pytest.approx(err, rel=0.05)
    assert np.isfinite(err)
