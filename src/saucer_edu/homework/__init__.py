"""Self-checks for the homework notebooks.

>>> from saucer_edu.homework import check
>>> check("hw1.q3", answer_q3)          # doctest: +SKIP
✅ hw1.q3: Correct.

:func:`check` never raises on a student's answer and never prints the reference value. It
says whether the answer is right and, if not, *how* it is wrong: the sign, a factor of 2 (or
1/2), a units slip (Hz for rad/s, cm for m, degrees for radians, minutes for seconds), swapped
components, close but outside the tolerance, a known misconception (for example a misprinted
number of the paper), or plain wrong, with a hint.

Where the references come from: they are computed at check time from the question's
parameters by calling :mod:`saucer_edu.core` (the equations of motion wherever possible), so
they are stored nowhere; the few values the library cannot compute are kept encoded (see
:mod:`saucer_edu.homework._codec`). Graded cells need no widgets.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ._feedback import STATUSES, Feedback, diagnose
from ._questions import QUESTIONS, Question

__all__ = ["STATUSES", "Feedback", "check", "questions", "report"]


def questions(homework: str | None = None) -> dict[str, str]:
    """Question ids and titles, optionally of one homework (``"hw2"``)."""
    return {k: q.title for k, q in QUESTIONS.items()
            if homework is None or k.split(".")[0] == homework}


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
        if q.length is not None and a.size != q.length:
            return None, (f"Expected {q.length} numbers (for example a tuple (Vx, Vy)), "
                          f"got {a.size}.")
    if not np.all(np.isfinite(a)):
        return None, "Your answer is not finite (nan or inf): look for a division by zero."
    return a, ""


def check(question: str, answer: object) -> Feedback:
    """Check ``answer`` to ``question`` (e.g. ``"hw1.q3"``) and return a :class:`Feedback`.

    Displaying the result in a notebook shows a coloured verdict; ``bool(feedback)`` is True
    for a correct answer. ``None`` (the stub in a student notebook) gives "not answered yet".
    """
    q = QUESTIONS.get(question)
    if q is None:
        hw = str(question).split(".")[0]
        known = ", ".join(questions(hw)) or ", ".join(QUESTIONS)
        return Feedback(str(question), "invalid", f"Unknown question id. Known ids: {known}.")
    if _unanswered(answer):
        return Feedback(question, "unanswered",
                        "Not answered yet: replace None with your answer and run the cell again.")
    p = q.params
    try:
        if q.kind == "design":
            status, message = q.design(answer, p)  # type: ignore[misc]
            return Feedback(question, status, message)
        if q.kind == "function":
            if not callable(answer):
                return Feedback(question, "invalid",
                                f"Expected a function, got a {type(answer).__name__}.")
            try:
                a = q.evaluate(answer, p)  # type: ignore[misc]
            except Exception as exc:  # a student's function may fail in any way
                return Feedback(question, "invalid",
                                f"Calling your function failed: {type(exc).__name__}: {exc}")
            if not np.all(np.isfinite(a)):
                return Feedback(question, "invalid", "Your function returned nan or inf for some "
                                                     "inputs: look for a division by zero.")
        else:
            a, why = _as_array(answer, q)
            if a is None:
                return Feedback(question, "invalid", why)
    except Exception as exc:  # never let a self-check crash a notebook
        return Feedback(question, "invalid", f"Could not check this answer: {type(exc).__name__}: "
                                             f"{exc}")
    ref = np.asarray(q.reference(p), dtype=float)  # type: ignore[misc]
    traps = [(np.asarray(t.value(p), dtype=float), t) for t in q.traps]
    status, message = diagnose(a, ref, traps, q.how)
    return Feedback(question, status, message)


def report(homework: str, namespace: Mapping[str, object]) -> list[Feedback]:
    """Check every answer of ``homework`` found in ``namespace`` (pass ``globals()``).

    Question ``"hw2.q3"`` is read from the variable ``answer_q3``. Prints one line per
    question and a score; returns the feedback list.
    """
    out = []
    for qid in questions(homework):
        name = "answer_" + qid.split(".", 1)[1]
        out.append(check(qid, namespace.get(name)))
    for fb in out:
        print(fb)
    n_ok = sum(fb.correct for fb in out)
    print(f"\n{homework}: {n_ok} of {len(out)} correct.")
    return out
