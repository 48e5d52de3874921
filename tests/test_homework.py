"""The homework self-checks, the student/instructor builds, and the secrecy of the answers.

* every reference answer passes; every common slip (wrong sign, factor 2 or 1/2, 2π, 100,
  swapped components, close but outside the tolerance, a known trap) gets its specific
  feedback, and no feedback message contains the reference value;
* odd input (None, text, wrong length, nan, an unknown question, a failing function) never
  raises;
* the committed student and instructor notebooks are exactly what ``homework/build.py`` makes
  from the sources, the instructor versions pass every check, and the student versions hold
  stubs;
* no reference value (to four significant digits) appears in plain text in the student
  notebooks or in the checker's source and data.
"""

from __future__ import annotations

import importlib.util
import math
import re
from pathlib import Path

import nbformat
import numpy as np
import pytest

import saucer_edu as se
from saucer_edu import homework
from saucer_edu.homework import _feedback, _questions
from saucer_edu.homework._questions import QUESTIONS, reference

ROOT = Path(__file__).resolve().parents[1]
CHECKER_DIR = ROOT / "src" / "saucer_edu" / "homework"
NUMERIC = [q for q in QUESTIONS.values() if q.kind in ("number", "vector")]


def _load_build():
    spec = importlib.util.spec_from_file_location("homework_build", ROOT / "homework" / "build.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


build = _load_build()


def _ref(q) -> np.ndarray:
    return np.asarray(reference(q.id), dtype=float)


def _hits_trap(q, value) -> bool:
    p = q.params
    return any(_feedback._near(np.asarray(value, float), np.asarray(t.value(p), float), t.rtol)
               for t in q.traps)


def _fmt(x: float) -> set[str]:
    """Decimal strings of |x| to four significant digits (rounded and truncated)."""
    a = abs(float(x))
    e = math.floor(math.log10(a))
    digits = 3 - e
    out = {f"{a:.4g}", f"{a:.{max(digits, 0)}f}"}
    trunc = math.floor(a * 10**digits) / 10**digits
    out.add(f"{trunc:.{max(digits, 0)}f}")
    return {s for s in out if len(s.strip("0.")) >= 3}


def _plain_values():
    for q in NUMERIC:
        for v in np.ravel(_ref(q)):
            if float(v).is_integer():  # a bare integer cannot be searched for meaningfully
                continue
            yield q.id, float(v)


# ---------------------------------------------------------------------------------------
# References pass, slips are named
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("q", NUMERIC, ids=[q.id for q in NUMERIC])
def test_reference_is_accepted(q):
    fb = homework.check(q.id, _ref(q) if q.kind == "vector" else float(_ref(q)))
    assert fb.correct and fb.status == "correct", fb
    assert bool(fb)


def _slips(q):
    r = _ref(q)
    yield "sign", -r
    for group in q.how.factors:
        for f in _feedback.FACTOR_GROUPS[group]:
            yield f.status, f.value * r
    if q.how.swapped:
        yield "swapped", r[::-1]
    yield "close", r * (1 + min(4 * q.how.rtol, (q.how.rtol + _feedback.CLOSE_RTOL) / 2))
    if r.ndim:
        c, s = np.cos(0.7), np.sin(0.7)
        turned = np.array([[c, -s], [s, c]]) @ r
        if q.how.vector:
            yield "magnitude", 1.37 * r
            yield "direction", turned
        yield "wrong", 1.37 * turned
    else:
        yield "wrong", r * 1.37 + 0.0123 * abs(r)


@pytest.mark.parametrize("q", NUMERIC, ids=[q.id for q in NUMERIC])
def test_each_common_slip_gets_its_own_feedback(q):
    seen = set()
    for expected, wrong in _slips(q):
        if _hits_trap(q, wrong):
            expected = "trap"
        answer = wrong if q.kind == "vector" else float(wrong)
        fb = homework.check(q.id, answer)
        assert fb.status == expected, (q.id, expected, fb)
        assert not fb.correct
        seen.add(expected)
    assert {"sign", "close", "wrong"} <= seen | {"trap"}


def test_specific_messages():
    """The feedback names the slip in words a student understands."""
    lam = QUESTIONS["hw1.q3"]
    r = float(reference("hw1.q3"))
    assert "sign is wrong" in str(homework.check("hw1.q3", -r))
    assert "λ₂ − λ₁" in homework.check("hw1.q3", -r).message
    assert "twice" in homework.check("hw1.q3", 2 * r).message
    assert "half" in homework.check("hw1.q3", r / 2).message
    f = float(reference("hw3.q9"))
    msg = homework.check("hw3.q9", 2 * np.pi * f).message
    assert "2π" in msg and "Hz" in msg and "rad/s" in msg
    v = float(reference("hw3.q7"))
    assert "centimetres" in homework.check("hw3.q7", 100 * v).message
    t = float(reference("hw3.q8"))
    assert "minutes" in homework.check("hw3.q8", t / 60).message
    ph = float(reference("hw2.q2"))
    assert "degrees" in homework.check("hw2.q2", np.degrees(ph)).message
    assert "Close" in homework.check("hw3.q7", v * 1.01).message
    assert homework.check("hw3.q7", v * 1.01).status == "close"
    assert lam.how.rtol <= 1e-3


def test_known_traps():
    """Misprints of the paper and classic misconceptions get their own explanation."""
    assert "misprint" in homework.check("hw2.q3", 0.16).message           # the paper's 0.16 (E10)
    assert "E1" in homework.check("hw1.q2", float(reference("hw1.q1"))).message  # M2 = M + mu1
    assert "6" in homework.check("hw3.q7", float(reference("hw3.q7")) * 6 / (2 * np.pi)).message
    assert homework.check("hw3.q3", 2.0).status == "trap"
    assert homework.check("hw3.q3", 2.9962).correct                         # a fitted exponent
    assert homework.check("hw3.q5", -1.5).status == "trap"                 # -omega: body frame
    for q in QUESTIONS.values():
        for trap in q.traps:
            value = trap.value(q.params)
            fb = homework.check(q.id, value if np.ndim(value) else float(value))
            if q.kind == "function":
                continue
            assert fb.status == "trap" and fb.message == trap.message, (q.id, fb)


def test_no_feedback_reveals_the_reference():
    for q in NUMERIC:
        r = _ref(q)
        refs = set().union(*(_fmt(v) for v in np.ravel(r) if v != 0))
        for _, wrong in _slips(q):
            msg = homework.check(q.id, wrong if q.kind == "vector" else float(wrong)).message
            for s in refs:
                assert s not in msg, (q.id, s, msg)


def test_function_question():
    assert homework.check("hw1.q5", se.examples.ellipse_Lambda).correct
    assert homework.check("hw1.q5", lambda g, h: -se.examples.ellipse_Lambda(g, h)).status == "sign"
    assert homework.check("hw1.q5", lambda g, h: g * (1 - h) / (1 + h)).status == "trap"
    assert homework.check("hw1.q5", lambda g, h: 2 * se.examples.ellipse_Lambda(g, h)).status == "factor"
    assert homework.check("hw1.q5", lambda g, h: 1 / 0).status == "invalid"
    assert homework.check("hw1.q5", lambda g: g).status == "invalid"
    assert homework.check("hw1.q5", 0.1).status == "invalid"


def test_design_questions():
    from scipy import optimize, special

    R = se.Robot.from_lambdas(2 / 9, 1 / 9)
    ph = optimize.brentq(lambda x: 2.0 * R.Lambda * -0.5 * special.j1(x) - 0.06, 0.1, 1.84)
    good = se.Zigzag(psi=np.pi / 2, phi_hat=ph, b={1: -0.5})
    assert homework.check("hw2.q7", good).correct
    assert homework.check("hw2.q7", se.Zigzag(psi=np.pi / 2, phi_hat=ph, b={1: 0.5})).status == "sign"
    assert homework.check("hw2.q7", se.Zigzag(psi=0.0, phi_hat=ph, b={1: -0.5})).status == "swapped"
    assert homework.check("hw2.q7", se.Zigzag(psi=np.pi / 2, phi_hat=ph, b={1: -1.5})).status == "constraint"
    assert homework.check("hw2.q7", se.Zigzag(psi=np.pi / 2, phi_hat=3.0, b={1: -0.5})).status == "constraint"
    assert homework.check("hw2.q7", se.Tumbling(xi0=0.1, eta0=0.2)).status == "invalid"
    simplest = se.Zigzag(psi=0.0, phi_hat=1.8412, b={1: 0.99})
    fb = homework.check("hw2.q8", simplest)
    assert fb.status == "wrong" and "energy ratio" in fb.message
    b = {n: special.jv(n, 1.9) for n in (1, 3, 5)}
    g = se.Zigzag(psi=0.0, phi_hat=1.9, b=b)
    s = 0.99 / np.max(np.abs(g.zeta(np.linspace(0, 2 * np.pi, 4096))))
    efficient = se.Zigzag(psi=0.0, phi_hat=1.9, b={n: s * c for n, c in b.items()})
    assert homework.check("hw2.q8", efficient).correct


@pytest.mark.parametrize("answer, status", [
    (None, "unanswered"), (..., "unanswered"), ("0.25", "invalid"), (True, "invalid"),
    (float("nan"), "invalid"), (np.inf, "invalid"), ([1.0, 2.0], "invalid"), (object(), "invalid"),
])
def test_odd_input_never_raises(answer, status):
    assert homework.check("hw1.q1", answer).status == status
    if not isinstance(answer, list):
        assert homework.check("hw1.q8", answer).status == status
    assert homework.check("hw1.q8", [1.0, 2.0, 3.0]).status == "invalid"


def test_unknown_question_and_report(capsys):
    assert homework.check("hw9.q1", 1.0).status == "invalid"
    out = homework.report("hw1", {"answer_q1": float(reference("hw1.q1")), "answer_q3": 0.0})
    assert [fb.status for fb in out][:3] == ["correct", "unanswered", "wrong"]
    assert "1 of 8 correct" in capsys.readouterr().out


def test_feedback_renders():
    fb = homework.check("hw1.q1", None)
    assert fb.question in fb._repr_html_() and 'data-status="unanswered"' in fb._repr_html_()
    assert str(fb).startswith("⏳")
    assert set(_feedback.STATUSES) >= {fb.status, "correct", "sign", "factor", "units", "close"}


def test_checker_does_not_need_widgets_or_plots():
    import subprocess
    import sys

    code = ("import sys; import saucer_edu.homework as h; "
            "bad = [m for m in ('ipywidgets', 'matplotlib', 'anywidget') if m in sys.modules]; "
            "print(bad); assert not bad")
    subprocess.run([sys.executable, "-c", code], check=True)


# ---------------------------------------------------------------------------------------
# Builds
# ---------------------------------------------------------------------------------------
def test_committed_builds_are_up_to_date():
    assert build.stale() == [], "run: python homework/build.py"
    assert len(build.targets()) >= 6


def test_student_builds_hold_stubs_not_solutions():
    for src in sorted((ROOT / "homework" / "source").glob("hw*.ipynb")):
        source = nbformat.read(src, as_version=4)
        student = {c.id: c for c in nbformat.read(ROOT / "homework" / "student" / src.name, 4).cells}
        instructor = {c.id: c for c in nbformat.read(ROOT / "homework" / "instructor" / src.name, 4).cells}
        n_solutions = 0
        for cell in source.cells:
            tags = cell.metadata.get("tags", [])
            if "solution" in tags:
                n_solutions += 1
                assert instructor[cell.id].source == cell.source
                stub = student[cell.id].source
                assert stub != cell.source
                if cell.cell_type == "code":
                    assert build.STUB_MARK in stub
                    for name in re.findall(r"^(answer_\w+)\s*=", cell.source, re.M):
                        assert re.search(rf"^{name} = None", stub, re.M), (src.name, name)
            if "instructor" in tags:
                assert cell.id not in student and cell.id in instructor
        assert n_solutions >= 3
        checks = set(re.findall(r'check\("(hw\d\.q\d+)"', "\n".join(c.source for c in source.cells)))
        assert checks == set(homework.questions(src.stem)), "every question is asked and checked"


def test_stub_rules():
    cell = nbformat.v4.new_code_cell("x = 2\nanswer_q3 = x * 2\nanswer_q4 = 1")
    assert build.stub_for(cell) == "answer_q3 = None  # YOUR CODE HERE\nanswer_q4 = None  # YOUR CODE HERE"
    assert build.stub_for(nbformat.v4.new_code_cell("print(1)")) == "# YOUR CODE HERE"


@pytest.mark.parametrize("name", ["hw1", "hw2", "hw3"])
def test_instructor_version_passes_every_check(name):
    from test_notebooks import execute

    nb = execute(ROOT / "homework" / "instructor" / f"{name}.ipynb")
    verdicts = [o["data"]["text/plain"] for c in nb.cells for o in c.get("outputs", [])
                if o.get("data", {}).get("text/plain", "").startswith(("✅", "❌", "⏳", "🟡", "⚠️"))]
    assert len(verdicts) == len(homework.questions(name))
    assert all(v.startswith("✅") for v in verdicts), verdicts


# ---------------------------------------------------------------------------------------
# Secrecy
# ---------------------------------------------------------------------------------------
def test_reference_values_are_not_stored_in_plain_text():
    files = sorted((ROOT / "homework" / "student").glob("*.ipynb")) + sorted(CHECKER_DIR.glob("*"))
    files = [f for f in files if f.is_file() and f.suffix in (".ipynb", ".py", ".json", ".txt")]
    assert len(files) >= 6
    texts = {f: f.read_text(encoding="utf-8") for f in files}
    values = list(_plain_values())
    assert len(values) >= 20
    for qid, v in values:
        for s in _fmt(v):
            for f, text in texts.items():
                assert s not in text, f"{qid}: reference {s} appears in {f.relative_to(ROOT)}"


def test_the_plain_text_search_would_find_a_leak(tmp_path):
    qid, v = next(_plain_values())
    leak = f"answer = {v:.6f}"
    assert any(s in leak for s in _fmt(v))


def test_encoded_values_round_trip():
    from saucer_edu.homework import _codec, _data

    for qid, blob in _data.ENCODED.items():
        assert _codec.encode(qid, _codec.decode(qid, blob)) == blob
        assert str(_codec.decode(qid, blob)) not in blob
    assert _questions.stored("hw3.q3") == reference("hw3.q3")
