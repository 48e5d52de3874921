"""The homework self-checks, the student/instructor builds, and the secrecy of the answers.

* every reference answer passes; every modelled slip of a question (sign, factor 2, units,
  degrees, Bessel order, J for J′, ζ for ζ_τ, |Λ| for Λ, a misprint, ...) gets its own words,
  and where two slips explain one answer both are named; the faults found by trying the sets
  as a student (J₂ called a factor π, a percentage called centimetres, formulas in hints, the
  exponent of hw3 q3 given away, degrees inside vectors) each have a test;
* no message states a formula or a number, and the hint ladder climbs only with new wrong tries;
* odd input (None, text, wrong length, nan, an unknown question, a failing function) never
  raises;
* the committed student and instructor notebooks are exactly what ``homework/build.py`` makes
  from the sources, the instructor versions pass every check, and the student versions hold
  stubs;
* no reference value (to four significant digits) appears in plain text in the student
  notebooks, the checker's source and data, or the lecturer's guide; the package has no
  function that returns a reference (only salted hashes are installed).
"""

from __future__ import annotations

import importlib.util
import math
import re
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest

import saucer_edu as se
from saucer_edu import homework
from saucer_edu.homework import _feedback, _questions
from saucer_edu.homework._questions import QUESTIONS

pytestmark = pytest.mark.slow  # builds and runs the homework notebooks

ROOT = Path(__file__).resolve().parents[1]
CHECKER_DIR = ROOT / "src" / "saucer_edu" / "homework"
NUMERIC = [q for q in QUESTIONS.values() if q.kind in ("number", "vector")]
GRADED = [q for q in QUESTIONS.values() if q.kind != "design"]


def _load(name: str):
    spec = importlib.util.spec_from_file_location(f"homework_{name}", ROOT / "homework" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


build = _load("build")
answers = _load("answers")


@pytest.fixture(autouse=True)
def _fresh_tries():
    homework.reset()
    yield
    homework.reset()


def reference(qid: str) -> np.ndarray:
    return np.asarray(answers.reference(qid), dtype=float)


def _ref(q) -> np.ndarray:
    return reference(q.id)


def _answer(q, value):
    """A value as a student would give it: a float, a tuple, or a function of (g, h)."""
    value = np.asarray(value, dtype=float)
    if q.kind == "function":
        table = dict(zip(q.samples, value.tolist(), strict=True))
        return lambda g, h: table[(g, h)]
    return tuple(value.tolist()) if q.kind == "vector" else float(value)


def _check(q, value):
    homework.reset(q.id)
    return homework.check(q.id, _answer(q, value))


def _hits_mistake(q, value) -> bool:
    v = np.asarray(value, float)
    return any(
        np.linalg.norm(v - t.value) <= 0.02 * np.linalg.norm(t.value)
        for t in answers.compute(q.id).mistakes.values()
    )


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


def _all_texts(q) -> list[str]:
    """Every sentence the checker can show for a question (its slips and its hint ladder)."""
    texts = [s.message for s in q.slips.values()]
    texts += [s.message for s in _feedback.STANDARD.values()]
    return texts + [q.ladder.concept, q.ladder.equation, q.ladder.step]


# ---------------------------------------------------------------------------------------
# References pass, modelled slips are named
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("q", GRADED, ids=[q.id for q in GRADED])
def test_reference_is_accepted(q):
    fb = _check(q, _ref(q))
    assert fb.correct and fb.status == "correct", fb
    assert bool(fb)


COINCIDENCE = "This value arises from more than one typical mistake"


def _same_value(a, b) -> bool:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return a.shape == b.shape and bool(np.allclose(a, b, rtol=1e-12, atol=0))


def _correction(target: np.ndarray, ref: np.ndarray):
    """The correction that turns a modelled slip's value into the reference: a factor for
    numbers (per sample point for functions), a rotation and scaling for vectors; None for a
    slip whose value is zero (no correction undoes it)."""
    target, ref = np.asarray(target, float), np.asarray(ref, float)
    if np.any(np.abs(target) <= 1e-12):
        return None
    if target.shape == (2,):
        z = complex(*ref) / complex(*target)
        return lambda v: np.array([(complex(*v) * z).real, (complex(*v) * z).imag])
    return lambda v: np.asarray(v, float) * (ref / target)


@pytest.mark.parametrize("q", GRADED, ids=[q.id for q in GRADED])
def test_each_modelled_slip_is_named(q):
    """Every modelled mistake gets its own slip's words (with those of a slip that gives exactly
    the same value), or, where a different slip lies close by, the coincidence message: never
    another slip alone, never "correct", never a message longer than MAX_SLIP_MESSAGE."""
    ans = answers.compute(q.id)
    assert {"sign"} <= set(ans.mistakes) or q.id in ("hw2.q2", "hw2.q3", "hw2.q5"), q.id
    for label, target in ans.mistakes.items():
        fb = _check(q, target.value)
        own = _feedback.slip_of(answers._label_of(label), q.slips)
        assert not fb.correct, (q.id, label)
        assert len(fb.message) <= _feedback.MAX_SLIP_MESSAGE, (q.id, label, fb)
        if fb.message.startswith(COINCIDENCE):
            assert fb.status == "ambiguous"
            near = [
                m
                for m, t in ans.mistakes.items()
                if not _same_value(t.value, target.value)
                and np.linalg.norm(t.value - target.value) <= 2 * q.loose * np.linalg.norm(target.value)
            ]
            assert near, (q.id, label, "a coincidence needs a different slip close by")
            continue
        assert own.message in fb.message, (q.id, label, fb)
        if fb.status != "ambiguous":
            assert fb.status == own.status, (q.id, label, fb)


@pytest.mark.parametrize("q", GRADED, ids=[q.id for q in GRADED])
def test_every_pair_of_slips(q):
    """For every pair (M, L) of modelled slips of the question: the answer M gives never has
    L named unless L gives exactly the same value, so that a student who made slip M is never
    told to apply L's correction; and where L's correction applied to M's value would pass or
    be "close" (a coincidence that would hand over the answer), L is not named. A coincidence
    message names no slip and gives no recipe."""
    ans = answers.compute(q.id)
    ref = ans.reference
    all_messages = {s.message for s in q.slips.values()} | {s.message for s in _feedback.STANDARD.values()}
    dangerous = 0
    for m, tm in ans.mistakes.items():
        fb = _check(q, tm.value)
        own_m = _feedback.slip_of(answers._label_of(m), q.slips).message
        if fb.message.startswith(COINCIDENCE):
            assert not any(text in fb.message for text in all_messages), (q.id, m, fb)
            assert not re.search(r"\d", fb.message), fb
        for lab, tl in ans.mistakes.items():
            kin = [t for x, t in ans.mistakes.items() if answers._label_of(x) == answers._label_of(lab)]
            if any(_same_value(t.value, tm.value) for t in kin):  # one slip, one value, one message
                continue
            own_l = _feedback.slip_of(answers._label_of(lab), q.slips).message
            named = own_l in fb.message and own_l not in own_m
            assert not named, (q.id, f"the value of {m!r} is said to be {lab!r}", fb)
            fix = _correction(tl.value, ref)
            if fix is None:
                continue
            after = _check(q, fix(tm.value))
            if after.status in ("correct", "close"):
                dangerous += 1
                assert not named, (q.id, m, lab)
    if q.id == "hw2.q2":  # the coincidences of the issue: S(φ̂*) against φ̂*/π, 2 × the zero
        assert dangerous >= 2


def test_coincidences_of_the_issue_are_said_as_such():
    """hw2.q2: the peak value S(φ̂*) for φ̂* lies within 0.1% of φ̂*/π, and the zero of J₁ − J₅
    within 1% of 2φ̂*: neither "units of π" nor "a factor of 2" is said (each correction would
    pass or be close); the message says the value arises from more than one mistake."""
    from scipy import special

    star = float(reference("hw2.q2"))
    peak = float(special.j1(star) - special.jv(5, star))
    assert abs(peak / (star / np.pi) - 1) < 1e-3  # the coincidence itself
    zero = answers._first_root(lambda x: special.j1(x) - special.jv(5, x), 1.0, 6.0)
    assert abs(zero / (2 * star) - 1) < 1e-2
    for value in (peak, zero):
        fb = homework.check("hw2.q2", value)
        assert fb.message.startswith(COINCIDENCE) and fb.status == "ambiguous", fb
        assert "π" not in fb.message and "factor of 2" not in fb.message, fb
    assert homework.check("hw2.q2", peak * np.pi).status in ("correct", "close")  # why not say it


def test_listed_slips_of_the_issue_are_recognised():
    from scipy import special

    lam = se.Robot.from_lambdas(2 / 9, 1 / 9).Lambda
    psi, ph = 0.3, 1.2
    for x in (np.degrees(ph), np.radians(ph)):  # hw2.q1: φ̂ in degrees
        fb = homework.check("hw2.q1", lam * special.j1(x) * np.array([np.sin(psi), np.cos(psi)]))
        assert fb.status == "units" and "degrees" in fb.message, fb
    star = float(reference("hw2.q2"))  # hw2.q3: J₁ − J₃ for J₁ − J₅
    x3 = answers._first_root(lambda x: special.jvp(1, x) - special.jvp(3, x), 0.5, 3.5)
    for x in (x3, star):
        fb = homework.check("hw2.q3", 1 / (special.j1(x) - special.jv(3, x)) ** 2 - 1)
        assert fb.status == "bessel" and "wrong order" in fb.message, fb
    w = _questions.num(QUESTIONS["hw2.q6"].params["omega"])  # hw2.q6: ω² for ω
    fb = homework.check("hw2.q6", float(reference("hw2.q6")) * w)
    assert fb.status == "factor" and "power" in fb.message, fb


def test_misdiagnoses_of_the_issue():
    r, w, rho2 = se.Robot.from_lambdas(2 / 9, 1 / 9), 1.5, 0.3**2 + 0.4**2
    nu0 = rho2 * (r.delta1 + r.delta2) / 2
    # hw3.q6 without the inertia term: as close to δ⁻ for δ⁺ as the data allow (0.3% of J):
    # said to be a coincidence, not blamed on δ⁻
    assert abs(rho2 * (r.delta2 - r.delta1)) < 4e-3 * r.J
    fb = homework.check("hw3.q6", w * r.J / r.j)
    assert fb.message.startswith(COINCIDENCE) and "δ⁻" not in fb.message, fb
    # J^b + J^f for J (0.46% off): named, not blamed on rounding
    fb = homework.check("hw3.q6", w * (r.J_body + r.J_fluid + 2 * nu0) / r.j)
    assert fb.status == "trap" and "actuator's own moment of inertia" in fb.message, fb
    assert "Rounded" not in fb.message
    # hw2.q7 with a₁ where b₁ belongs: it does not swim, and no "direction" is claimed
    fb = homework.check("hw2.q7", se.Zigzag(psi=np.pi / 2, phi_hat=1.0, a={1: -0.5}))
    assert fb.status == "wrong" and "does not swim" in fb.message and "direction" not in fb.message, fb


def test_named_slips_are_short_and_leave_the_ladder_for_later():
    """After three different named slips the fourth, unexplained answer shows the ladder; the
    named ones never do, and none is longer than MAX_SLIP_MESSAGE."""
    q = QUESTIONS["hw2.q3"]
    ans = answers.compute("hw2.q3")
    for label in ("total", "misprint", "example2", "no_parseval_half"):
        fb = homework.check("hw2.q3", ans.mistakes[label].value)
        assert q.ladder.concept not in fb.message and len(fb.message) <= _feedback.MAX_SLIP_MESSAGE
    fb = homework.check("hw2.q3", 3.0 * float(ans.reference))
    assert fb.status == "wrong" and q.ladder.step in fb.message, fb


def test_hints_state_concepts_not_recipes():
    texts = [t for q in QUESTIONS.values() for t in _all_texts(q)]
    for recipe in (
        "order of the second term is k",
        "sign in front of the second Bessel term",
        "from δ⁺ and the orbit radius",
    ):
        assert not any(recipe in t for t in texts), recipe
    steps = {qid: QUESTIONS[qid].ladder.step for qid in ("hw3.q7", "hw3.q8", "hw3.q9")}
    assert len(set(steps.values())) == 3 and "m/s" not in steps["hw3.q9"].split(",")[-1]
    assert "time" in steps["hw3.q8"] and "hertz" in steps["hw3.q9"]


@pytest.mark.parametrize("q", GRADED, ids=[q.id for q in GRADED])
def test_no_feedback_reveals_the_reference(q):
    """Not after any modelled slip, and not at the top of the hint ladder."""
    refs = set().union(*(_fmt(v) for v in np.ravel(_ref(q)) if v != 0 and not float(v).is_integer()))
    homework.reset()
    for target in answers.compute(q.id).mistakes.values():  # no reset: the ladder climbs
        msg = homework.check(q.id, _answer(q, target.value)).message
        for s in refs:
            assert s not in msg, (q.id, s, msg)
    if len(answers.compute(q.id).mistakes) >= homework.LADDER_AFTER[-1] and q.kind != "function":
        msg = homework.check(q.id, _answer(q, 1.57 * _ref(q) + 0.0123)).message  # unexplained
        assert q.ladder.step in msg, msg
        for s in refs:
            assert s not in msg, (q.id, s, msg)


@pytest.mark.parametrize("q", NUMERIC, ids=[q.id for q in NUMERIC])
def test_close_and_wrong(q):
    r = _ref(q)
    free = [
        f
        for f in (1.03, 0.965, 1.015, 0.988, 1.045, 1.02)
        if abs(f - 1) > 1.4 * q.rtol and not _hits_mistake(q, r * f)
    ]
    assert free, q.id
    for f in free:
        fb = _check(q, r * f)
        assert fb.status == "close" and "Close" in fb.message, (f, fb)
    if r.ndim:
        c, s = np.cos(0.7), np.sin(0.7)
        turned = np.array([[c, -s], [s, c]]) @ r
        assert _check(q, 1.37 * r).status == "magnitude"
        assert _check(q, turned).status == "direction"
        assert _check(q, 1.37 * turned).status == "wrong"
    else:
        assert _check(q, r * 1.57 + 0.0123 * abs(r)).status == "wrong"


def test_pass_tolerance_is_the_stated_one():
    """Inside rtol passes; beyond 4/3 rtol (the grid's slack) never does."""
    for q in NUMERIC:
        r = _ref(q)
        for f in (1 - 0.9 * q.rtol, 1 + 0.9 * q.rtol):
            assert _check(q, r * f).correct, (q.id, f)
        for f in (1 - 1.4 * q.rtol, 1 + 1.4 * q.rtol):
            assert not _check(q, r * f).correct, (q.id, f)


# ---------------------------------------------------------------------------------------
# The faults of the issue
# ---------------------------------------------------------------------------------------
def test_wrong_bessel_order_is_not_called_a_factor_pi():
    """J2 instead of J1 in hw2.q1 (J2/J1 is within 0.5% of 1/π at φ̂ = 1.2)."""
    from scipy import special

    p = QUESTIONS["hw2.q1"].params
    lam = se.Robot.from_lambdas(2 / 9, 1 / 9).Lambda
    psi, ph = 0.3, 1.2
    assert float(_questions.num(p["phi_hat"])) == ph
    v = lam * special.jv(2, ph) * np.array([np.sin(psi), np.cos(psi)])
    assert abs(special.jv(2, ph) / special.j1(ph) * np.pi - 1) < 5e-3  # the coincidence
    fb = homework.check("hw2.q1", v)
    assert fb.status == "bessel" and "wrong order" in fb.message, fb
    assert "π" not in fb.message


def test_a_percentage_is_not_called_centimetres():
    r = float(reference("hw3.q2"))
    fb = homework.check("hw3.q2", 100 * r)
    assert "percentage" in fb.message and "centimetre" not in fb.message, fb
    # and a relative error is never diagnosed with a length unit, whatever the factor
    for f in (100, 1000, 0.01):
        assert "metre" not in homework.check("hw3.q2", f * r).message


def test_degrees_inside_vectors_are_recognised():
    R = se.Robot(**_questions._data.ROBOT_HW1)
    xi, eta, phi = 0.4, 0.3, 0.5

    def x0(angle):
        c, s = np.cos(angle), np.sin(angle)
        return -np.array([c * R.lambda2 * xi - s * R.lambda1 * eta, s * R.lambda2 * xi + c * R.lambda1 * eta])

    fb = homework.check("hw1.q8", x0(np.degrees(phi)))  # 28.6 fed to cos and sin
    assert fb.status == "units" and "degrees" in fb.message, fb
    fb = homework.check("hw1.q8", x0(np.radians(phi)))  # a calculator in degree mode
    # a rotation by half a degree is within 1% of none: body axes explain it as well, so this
    # is a coincidence, said as such, naming the units and the axes to look at
    assert fb.message.startswith(COINCIDENCE) and fb.status == "ambiguous", fb
    assert "units" in fb.message and "axes" in fb.message, fb
    lam = se.Robot.from_lambdas(2 / 9, 1 / 9).Lambda
    from scipy import special

    for psi in (np.degrees(0.3), np.radians(0.3)):
        v = lam * special.j1(1.2) * np.array([np.sin(psi), np.cos(psi)])
        fb = homework.check("hw2.q1", v)
        assert fb.status == "units" and "degrees" in fb.message, fb


def test_no_message_states_a_formula_or_a_number():
    """Slips and hint ladders name the kind of slip and point to the paper: no formula (no
    '=', '≈', '∝'), no decimal number."""
    for q in QUESTIONS.values():
        for text in _all_texts(q):
            assert not re.search(r"[=≈∝]", text), (q.id, text)
            assert not re.search(r"\d\.\d", text), (q.id, text)


def test_exponent_trap_does_not_give_the_exponent_away():
    """hw3.q3: no message for a wrong exponent contains the answer, in digits or in words."""
    p = int(reference("hw3.q3"))
    q = QUESTIONS["hw3.q3"]
    words = {1: "one", 2: "two", 3: "three", 4: "four"}
    texts = _all_texts(q) + [_check(q, x).message for x in (1.0, 2.0, -p, 2.5, p + 1.0)]
    for text in texts:
        assert not re.search(rf"(?<![\d⁻]){p}(?!\d)", text.replace("10⁻", "")), text
        assert words[p] not in text.lower(), text


def test_known_misprints_and_misconceptions():
    assert homework.check("hw2.q2", 1.8412).status == "trap"  # Example 2's optimum
    assert "Example 2" in homework.check("hw2.q3", 0.4768).message  # Example 2's ratio
    assert homework.check("hw2.q3", 2.0).status == "close"  # a round guess fails
    assert "E1" in homework.check("hw1.q2", float(reference("hw1.q1"))).message  # M2 = M + mu1
    assert "E14" in homework.check("hw3.q7", float(reference("hw3.q7")) * 6 / (2 * np.pi)).message
    assert homework.check("hw3.q3", 2.0).status == "trap"
    assert homework.check("hw3.q3", 2.9962).correct  # a fitted exponent
    assert homework.check("hw3.q5", -1.5).status == "frame"  # -omega: body frame
    assert homework.check("hw1.q3", 0.0).status == "misprint"  # Λ = 0 with E1


def test_two_slips_that_explain_one_answer_are_both_named():
    """|Λ| for Λ and a plain sign error give the same vector: both are named, neither alone."""
    r = reference("hw2.q1")
    fb = homework.check("hw2.q1", -r)
    assert "|Λ|" in fb.message and "sign is wrong" in fb.message, fb
    # hw1.q7: the reciprocal aspect ratio is also what dropping Λ's sign gives
    assert "reciprocal" in homework.check("hw1.q7", 1 / float(reference("hw1.q7"))).message


def test_hint_ladder():
    q = QUESTIONS["hw2.q3"]
    r = float(reference("hw2.q3"))
    first = homework.check("hw2.q3", 3.0 * r)
    assert q.ladder.concept not in first.message
    again = homework.check("hw2.q3", 3.0 * r)  # the same answer: no new rung
    assert q.ladder.concept not in again.message
    second = homework.check("hw2.q3", 3.1 * r)
    assert q.ladder.concept in second.message and q.ladder.equation not in second.message
    third = homework.check("hw2.q3", 3.2 * r)
    assert q.ladder.equation in third.message and q.ladder.step not in third.message
    fourth = homework.check("hw2.q3", 3.3 * r)
    assert q.ladder.step in fourth.message
    assert homework.check("hw2.q3", r).message == "Correct."
    for s in _fmt(r):
        assert s not in fourth.message
    homework.reset("hw2.q3")
    assert q.ladder.concept not in homework.check("hw2.q3", 3.3 * r).message


def test_search_loops_are_slowed(monkeypatch):
    slept = []
    monkeypatch.setattr(homework.time, "sleep", slept.append)
    for k in range(homework.THROTTLE_AFTER + 3):
        homework.check("hw1.q1", 10.0 + k)
    assert len(slept) == 3 and all(s == homework.THROTTLE_SECONDS for s in slept)
    homework.report("hw1", {"answer_q1": 99.0})  # report() is throttled as well
    assert len(slept) == 4
    homework.reset()  # ... and reset(), which starts the hint ladder again, lifts it
    homework.check("hw1.q1", 200.0)  # (as homework/README.md says)
    assert len(slept) == 4


def test_the_table_inverts_offline():
    """What homework/README.md says a self-check cannot hide: the salted table gives up every
    numeric answer to a short loop over grid cells, without calling check (the salt and the
    grid ship with the package). Marks therefore come only from the graded path."""
    from saucer_edu.homework import _table

    def cells(q, tol, label, lo, hi):
        step = tol / _feedback.CELLS_PER_TOL
        return [
            (k * step, sgn)
            for sgn in (1, -1)
            for k in range(math.floor(lo / step), math.ceil(hi / step))
            if label in _table.TABLE[q.id].get(_feedback.digest(q.id, tol, 0, (k, sgn)), ())
        ]

    recovered = 0
    for q in (q for q in NUMERIC if q.kind == "number"):
        coarse = cells(q, _feedback.CLOSE_RTOL, "close", -12.0, 8.0)  # where it is, roughly
        assert coarse, q.id
        centre, sgn = coarse[len(coarse) // 2]
        fine = [c for c in cells(q, q.rtol, "ref", centre - 0.1, centre + 0.1) if c[1] == sgn]
        ln, _ = fine[len(fine) // 2]
        guess = sgn * math.exp(ln + q.rtol / _feedback.CELLS_PER_TOL / 2)
        assert guess == pytest.approx(float(reference(q.id)), rel=2 * q.rtol), q.id
        recovered += 1
    assert recovered >= 15


def test_function_question():
    assert homework.check("hw1.q5", se.examples.ellipse_Lambda).correct
    homework.reset()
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
    # exercise 8 says the simplest zigzag, even at its fastest, has an energy ratio above 0.45
    best = se.examples.simplest_optimum()
    ratio = se.simulate(
        R, se.examples.simplest_zigzag(0.0, best.phi_hat, 1.0), periods=1, samples=2049
    ).energy_ratio()
    assert ratio > _questions.num(QUESTIONS["hw2.q8"].params["max_energy_ratio"]) == 0.45


@pytest.mark.parametrize(
    "answer, status",
    [
        (None, "unanswered"),
        (..., "unanswered"),
        ("0.25", "invalid"),
        (True, "invalid"),
        (float("nan"), "invalid"),
        (np.inf, "invalid"),
        ([1.0, 2.0], "invalid"),
        (object(), "invalid"),
    ],
)
def test_odd_input_never_raises(answer, status):
    assert homework.check("hw1.q1", answer).status == status
    if not isinstance(answer, list):
        assert homework.check("hw1.q8", answer).status == status
    assert homework.check("hw1.q8", [1.0, 2.0, 3.0]).status == "invalid"


def test_unknown_question_and_report(capsys):
    assert homework.check("hw9.q1", 1.0).status == "invalid"
    assert homework.check(["hw1.q1"], 1.0).status == "invalid"
    out = homework.report("hw1", {"answer_q1": float(reference("hw1.q1")), "answer_q3": 0.5})
    assert [fb.status for fb in out][:3] == ["correct", "unanswered", "wrong"]
    assert "1 of 8 correct" in capsys.readouterr().out
    assert homework._tries == {}, "report() does not count as a try"


def test_feedback_renders():
    fb = homework.check("hw1.q1", None)
    assert fb.question in fb._repr_html_() and 'data-status="unanswered"' in fb._repr_html_()
    assert str(fb).startswith("⏳")
    assert set(_feedback.STATUSES) >= {s.status for q in QUESTIONS.values() for s in q.slips.values()}
    assert set(_feedback.STATUSES) >= {s.status for s in _feedback.STANDARD.values()}


def test_checker_does_not_need_widgets_or_plots():
    import subprocess
    import sys

    code = (
        "import sys; import saucer_edu.homework as h; "
        "bad = [m for m in ('ipywidgets', 'matplotlib', 'anywidget') if m in sys.modules]; "
        "print(bad); assert not bad"
    )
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
    verdicts = [
        o["data"]["text/plain"]
        for c in nb.cells
        for o in c.get("outputs", [])
        if o.get("data", {}).get("text/plain", "").startswith(("✅", "❌", "⏳", "🟡", "⚠️"))
    ]
    assert len(verdicts) == len(homework.questions(name))
    assert all(v.startswith("✅") for v in verdicts), verdicts


# ---------------------------------------------------------------------------------------
# Secrecy
# ---------------------------------------------------------------------------------------
def test_reference_values_are_not_stored_in_plain_text():
    files = sorted((ROOT / "homework" / "student").glob("*.ipynb")) + sorted(CHECKER_DIR.glob("*"))
    files = [f for f in files if f.is_file() and f.suffix in (".ipynb", ".py", ".json", ".txt")]
    # the lecturer's guide, the lecture notebooks and every other document print no answer
    files += sorted((ROOT / "notebooks").glob("*.ipynb")) + sorted((ROOT / "docs").glob("*.md"))
    files += [ROOT / "README.md", ROOT / "homework" / "README.md"]
    assert ROOT / "docs" / "teaching.md" in files and len(files) >= 20
    texts = {f: f.read_text(encoding="utf-8") for f in files}
    values = list(_plain_values())
    assert len(values) >= 20
    for qid, v in values:
        for s in _fmt(v):
            for f, text in texts.items():
                assert s not in text, f"{qid}: reference {s} appears in {f.relative_to(ROOT)}"


def test_smooth_start_answers_are_not_what_the_lectures_compute():
    """hw2 q2-q3 ask about the smooth start with k = 5. The lectures and docs compute (and print
    when run) Example 2's optimum, its energy ratio and the k = 3 smooth start: none of those may
    pass, and each is named as the slip it is."""
    from scipy import optimize, special

    best = se.examples.simplest_optimum().phi_hat
    R = se.Robot.from_lambdas(2 / 9, 1 / 9)
    simplest = se.simulate(
        R, se.examples.simplest_zigzag(0.0, best, 1.0), periods=1, samples=2049
    ).energy_ratio()
    x3 = optimize.brentq(lambda x: special.jvp(1, x) + special.jvp(3, x), 1.0, 3.0)
    k3 = se.simulate(
        R, se.SmoothStart(psi=0.0, phi_hat=x3, zeta_hat=0.5, k=3), periods=1, samples=2049
    ).energy_ratio()
    for qid, lecture in (("hw2.q2", best), ("hw2.q2", x3), ("hw2.q3", simplest), ("hw2.q3", k3)):
        r = float(reference(qid))
        assert abs(lecture - r) > 4 * QUESTIONS[qid].rtol * r, (qid, lecture)
        fb = homework.check(qid, lecture)
        assert not fb.correct and fb.status in ("trap", "bessel", "ambiguous"), (qid, fb)


def test_smooth_start_closed_forms_against_simulation():
    """The closed forms behind hw2 q2-q3 (k = 5): mean velocity ωΛζ̂(J₁ − J₅)(sin ψ, cos ψ) and
    energy ratio 1/(J₁ − J₅)² − 1, against the equations of motion at several φ̂ and ψ; the
    reference φ̂ is where the simulated speed peaks."""
    from scipy import special

    R = se.Robot.from_lambdas(2 / 9, 1 / 9)
    for ph, psi, zh, w in ((0.7, 0.4, 0.5, 1.0), (1.813, -1.1, 0.3, 2.0), (2.6, 2.5, 1.0, 0.5)):
        s = special.j1(ph) - special.jv(5, ph)
        tr = se.simulate(
            R, se.SmoothStart(psi=psi, phi_hat=ph, zeta_hat=zh, k=5), omega=w, periods=1, samples=2049
        )
        v = w * R.Lambda * zh * s * np.array([np.sin(psi), np.cos(psi)])
        assert np.allclose(tr.mean_velocity(), v, rtol=1e-8, atol=1e-12), (ph, psi)
        assert tr.energy_ratio() == pytest.approx(1 / s**2 - 1, rel=1e-8)
    star = float(reference("hw2.q2"))

    def simulated_speed(ph):
        g = se.SmoothStart(psi=0.0, phi_hat=ph, zeta_hat=0.5, k=5)
        return np.hypot(*se.simulate(R, g, periods=1, samples=513).mean_velocity())

    peak = simulated_speed(star)
    assert all(simulated_speed(star + d) < peak for d in (-0.02, -0.005, 0.005, 0.02))
    assert float(reference("hw2.q3")) == pytest.approx(
        1 / (special.j1(star) - special.jv(5, star)) ** 2 - 1, rel=1e-9
    )


def test_stated_tolerances_are_the_checkers():
    """A question with its own tolerance says so in the notebook, with the checker's number."""
    text = " ".join(c.source for c in nbformat.read(ROOT / "homework" / "source" / "hw2.ipynb", 4).cells)
    assert QUESTIONS["hw2.q3"].rtol == 2e-4 and "tolerance of 0.02%" in text


def test_the_plain_text_search_would_find_a_leak(tmp_path):
    qid, v = next(_plain_values())
    leak = f"answer = {v:.6f}"
    assert any(s in leak for s in _fmt(v))


def test_no_one_liner_of_the_package_prints_an_answer():
    """The installed checker has no reference function, no decoder, and imports nothing that
    computes references; the maintainer script is not part of the package."""
    import saucer_edu.homework as h

    for mod in (h, _questions, _feedback):
        for name in ("reference", "stored", "decode", "answers"):
            assert not hasattr(mod, name), (mod.__name__, name)
    assert not (CHECKER_DIR / "_codec.py").exists()
    assert not (CHECKER_DIR / "answers.py").exists()
    for f in CHECKER_DIR.glob("*.py"):
        text = f.read_text(encoding="utf-8")
        assert "import answers" not in text and "homework/answers" not in text.replace(
            "``homework/answers.py``", ""
        ), f
    # the table holds hashes and labels only: no float other than the tolerances
    from saucer_edu.homework import _table

    floats = {v for lv in _table.LEVELS.values() for v in lv}  # tolerances: one digit each
    assert all(0 < v <= _feedback.CLOSE_RTOL and float(f"{v:.0e}") == v for v in floats), floats
    for entries in _table.TABLE.values():
        for k, labels in entries.items():
            assert re.fullmatch(r"[0-9a-f]{12}", k) and all(isinstance(x, str) for x in labels)


def test_the_hash_depends_on_the_question_and_the_salt():
    a = _feedback.digest("hw1.q1", 1e-3, 0, (5, 1))
    assert a != _feedback.digest("hw1.q2", 1e-3, 0, (5, 1)) != _feedback.digest("hw1.q1", 1e-3, 0, (6, 1))
    assert len(a) == 12


def test_teaching_guide_lists_the_slips_each_question_recognises():
    text = (ROOT / "docs" / "teaching.md").read_text(encoding="utf-8")
    for q in GRADED:
        row = re.search(rf"^\| `{re.escape(q.id)}` \| (.*) \|$", text, re.M)
        assert row, q.id
        labels = {answers._label_of(x).partition("+")[0] for x in answers.compute(q.id).mistakes}
        assert set(row.group(1).split(", ")) == labels, q.id


def test_a_lost_pi_in_the_ellipse_derivation():
    """hw1.q5: virtual masses written without their π (the area with it) is named, not 'wrong'."""

    def lost_pi(g, h):
        share = g / (1 + g)
        return share * (np.pi / (np.pi + h) - np.pi * h / (np.pi * h + 1))

    fb = homework.check("hw1.q5", lost_pi)
    assert fb.status == "factor" and "π" in fb.message, fb


@pytest.mark.parametrize("tol", [1e-3, 1e-2, 5e-2])
def test_rounding_grid_holds_every_answer_within_the_tolerance(tol):
    """Cells stored for a target cover every answer within tol (ln magnitude and angle), for
    numbers of either sign and for vectors in every direction, across the ±π seam too."""
    rng = np.random.default_rng(7)
    for _ in range(300):
        mag, ang = math.exp(rng.uniform(-8, 8)), rng.uniform(-math.pi, math.pi)
        if rng.random() < 0.1:
            ang = math.pi - rng.uniform(0, tol)  # next to the seam
        target = np.array([mag * math.cos(ang), mag * math.sin(ang)])
        stored = set(_feedback.cells_near(target, tol))
        dm, da = rng.uniform(-0.99, 0.99, 2) * tol
        answer = mag * math.exp(dm) * np.array([math.cos(ang + da), math.sin(ang + da)])
        assert _feedback.cell(answer, tol) in stored
        x = np.asarray(rng.choice([-1, 1]) * mag)
        assert _feedback.cell(x * math.exp(dm), tol) in set(_feedback.cells_near(x, tol))
        assert _feedback.cell(-x, tol) not in set(_feedback.cells_near(x, tol))
    assert _feedback.cell(np.asarray(0.0), tol) == ("0",) == _feedback.cells_near(np.zeros(2), tol)[0]


def test_numbers_in_the_guide_are_the_checkers():
    text = " ".join((ROOT / "docs" / "teaching.md").read_text(encoding="utf-8").split())
    assert f"After {homework.THROTTLE_AFTER} different answers" in text
    assert f"waits {homework.THROTTLE_SECONDS:g} s" in text
    assert homework.LADDER_AFTER == (2, 3, 4) and "the 2nd, 3rd and 4th *different* wrong" in text
    assert f"within {_feedback.CLOSE_RTOL:.0%}" in text
    assert "relative tolerance 0.1% unless stated" in text
    assert {q.rtol for q in QUESTIONS.values()} >= {1e-3}
    course = _load("nbgrader_course")
    assert (course.AUTO_POINTS, course.DESIGN_POINTS, course.MANUAL_POINTS) == (1, 2, 2)
    assert "Each numeric question is one autograded point" in text
    assert "each design question two points" in text and "each written derivation two points" in text
