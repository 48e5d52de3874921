"""Self-checks for the homework notebooks.

>>> from saucer_edu.homework import check
>>> check("hw1.q3", answer_q3)          # doctest: +SKIP
✅ hw1.q3: Correct.

:func:`check` never raises on a student's answer and never prints the reference value or the
formula a question asks for. It says whether the answer is right and, if not, which *kind* of
slip explains it (the sign, a factor of 2, a unit, degrees for radians, the wrong Bessel order,
J for J′, ζ for ζ_τ, |Λ| for Λ, a misprint of the paper, ...). When two slips give exactly the
same value it names both; when two different slips merely happen to give nearly the same value
it names neither (the correction of one could land on the answer) and says that the value
arises from more than one mistake. After repeated wrong tries that no slip explains it adds a
hint ladder: the concept, then the equation label in the paper, then the step to take.

How answers stay hidden: the package holds no reference answer and computes none. The
maintainer script ``homework/answers.py`` (in the repository, not installed) computes each
reference and each modelled mistake from the equations of motion; only salted hashes of their
rounded values are installed (:mod:`saucer_edu.homework._table`), and a check hashes the
student's rounded answer and looks it up (:mod:`saucer_edu.homework._feedback`). Design
questions are judged by simulating the student's gait against the targets the question states.
Graded cells need no widgets. What this protects, and what not, is in ``docs/teaching.md``.
"""

from __future__ import annotations

import hashlib
import time
from collections.abc import Mapping

import numpy as np

from . import _table
from ._feedback import STATUSES, Feedback, diagnose, items_of
from ._questions import QUESTIONS, Question

__all__ = ["STATUSES", "Feedback", "check", "questions", "report", "reset"]

#: Distinct wrong answers to one question after which each rung of the hint ladder appears.
LADDER_AFTER = (2, 3, 4)
#: Distinct answers to one question in one session after which every further check of it
#: waits :data:`THROTTLE_SECONDS` (a student never gets there; a search loop does).
THROTTLE_AFTER = 40
THROTTLE_SECONDS = 2.0
#: Verdicts that name no slip: only these carry the hint ladder (a named slip says what to
#: look at; its try still counts, so the ladder is there at the next unexplained answer).
UNNAMED = ("wrong", "close", "direction", "magnitude")

_tries: dict[str, set[str]] = {}  # question -> fingerprints of the distinct wrong answers
_seen: dict[str, set[str]] = {}  # question -> fingerprints of every distinct answer checked


def reset(question: str | None = None) -> None:
    """Forget the tries of one question (or of all): the hint ladder starts again."""
    for d in (_tries, _seen):
        if question is None:
            d.clear()
        else:
            d.pop(question, None)


def questions(homework: str | None = None) -> dict[str, str]:
    """Question ids and titles, optionally of one homework (``"hw2"``)."""
    return {k: q.title for k, q in QUESTIONS.items() if homework is None or k.split(".")[0] == homework}


def _unanswered(answer: object) -> bool:
    return answer is None or answer is Ellipsis


def _as_array(answer: object, q: Question) -> tuple[np.ndarray | None, str]:
    """The answer as a float array, or None and a message saying what was expected."""
    if isinstance(answer, str | bytes):
        return None, f"Expected a number, got the text {answer!r}. Remove the quotes."
    if isinstance(answer, bool | np.bool_):
        return None, f"Expected a number, got {answer!r}."
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return None, f"Expected a number, got a {type(answer).__name__}."
    if q.kind == "number":
        if a.size != 1:
            return None, f"Expected a single number, got {a.size} values."
        a = a.reshape(())
    elif q.kind == "vector":
        a = a.ravel()
        if a.size != q.length:
            return None, (f"Expected {q.length} numbers (for example a tuple (Vx, Vy)), got {a.size}.")
    if not np.all(np.isfinite(a)):
        return None, "Your answer is not finite (nan or inf): look for a division by zero."
    return a, ""


def _evaluate(f: object, q: Question) -> tuple[np.ndarray | None, str]:
    if not callable(f):
        return None, f"Expected a function, got a {type(f).__name__}."
    try:
        a = np.array([float(f(g, h)) for g, h in q.samples])
    except Exception as exc:  # a student's function may fail in any way
        return None, f"Calling your function failed: {type(exc).__name__}: {exc}"
    if not np.all(np.isfinite(a)):
        return None, ("Your function returned nan or inf for some inputs: look for a division by zero.")
    return a, ""


def _fingerprint(answer: object, values: np.ndarray | None) -> str:
    raw = repr(answer) if values is None else np.round(values, 12).tobytes().hex()
    return hashlib.sha256(raw.encode()).hexdigest()[:16]


def _judge(q: Question, answer: object) -> tuple[str, str, np.ndarray | None]:
    if q.kind == "design":
        status, message = q.design(answer, q.params)  # type: ignore[misc]
        return status, message, None
    a, why = _evaluate(answer, q) if q.kind == "function" else _as_array(answer, q)
    if a is None:
        return "invalid", why, None
    status, message = diagnose(
        _table.TABLE[q.id],
        _table.LEVELS[q.id],
        q.id,
        items_of(a, q.kind),
        q.rtol,
        q.slips,
        _table.SAME.get(q.id, ()),
    )
    return status, message, a


def check(question: str, answer: object) -> Feedback:
    """Check ``answer`` to ``question`` (e.g. ``"hw1.q3"``) and return a :class:`Feedback`.

    Displaying the result in a notebook shows a coloured verdict; ``bool(feedback)`` is True
    for a correct answer. ``None`` (the stub in a student notebook) gives "not answered yet".
    A question id that is not a string, or unknown, gives an "invalid" verdict, never an error.
    A new wrong answer counts as a try: the hint ladder climbs with the tries.
    """
    return _check(question, answer, count=True)


def _check(question: str, answer: object, count: bool) -> Feedback:
    q = QUESTIONS.get(question) if isinstance(question, str) else None
    if q is None:
        hw = str(question).split(".")[0]
        known = ", ".join(questions(hw)) or ", ".join(QUESTIONS)
        return Feedback(str(question), "invalid", f"Unknown question id. Known ids: {known}.")
    if _unanswered(answer):
        return Feedback(
            question, "unanswered", "Not answered yet: replace None with your answer and run the cell again."
        )
    try:
        status, message, values = _judge(q, answer)
    except Exception as exc:  # never let a self-check crash a notebook
        return Feedback(question, "invalid", f"Could not check this answer: {type(exc).__name__}: {exc}")
    if status in ("correct", "invalid"):
        return Feedback(question, status, message)
    fp = _fingerprint(answer, values) if q.kind != "design" else _fingerprint(repr(answer), None)
    seen = _seen.setdefault(question, set())
    seen.add(fp)
    if len(seen) > THROTTLE_AFTER:
        time.sleep(THROTTLE_SECONDS)
    if not count:
        return Feedback(question, status, message)
    tries = _tries.setdefault(question, set())
    tries.add(fp)
    if status not in UNNAMED:
        return Feedback(question, status, message)  # a named slip: short, no ladder
    rungs = sum(len(tries) >= n for n in LADDER_AFTER)
    hints = q.ladder.upto(rungs)
    if hints:
        labels = ("Concept", "In the paper", "Next step")
        message += " " + " ".join(f"{label}: {h}" for label, h in zip(labels, hints, strict=False))
    return Feedback(question, status, message)


def report(homework: str, namespace: Mapping[str, object]) -> list[Feedback]:
    """Check every answer of ``homework`` found in ``namespace`` (pass ``globals()``).

    Question ``"hw2.q3"`` is read from the variable ``answer_q3``. Prints one line per
    question and a score; returns the feedback list. Checking here does not climb the hint
    ladder (it still counts towards the throttle of a search loop).
    """
    out = []
    for qid in questions(homework):
        name = "answer_" + qid.split(".", 1)[1]
        out.append(_check(qid, namespace.get(name), count=False))
    for fb in out:
        print(fb)
    n_ok = sum(fb.correct for fb in out)
    print(f"\n{homework}: {n_ok} of {len(out)} correct.")
    return out
