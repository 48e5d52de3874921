"""The app's markup: HTML of the readouts table, the share link, the preset caption, the
robot's drawing and the message line. Every text in it comes formatted from
:mod:`saucer_edu.state` (no numbers are computed here); everything is escaped."""

from __future__ import annotations

import base64
import html
from pathlib import Path

__all__ = ["after", "caption", "drawing", "error", "label", "readouts", "share", "spoken", "title"]

_DRAWING = Path(__file__).resolve().parents[1] / "static" / "robot.svg"
_DRAWING_WORDS = (
    "Drawing of the robot. The lab axes x, y are fixed; the body axes ξ, η turn with the "
    "elliptic body, at angle φ to the lab axes. The rail is a straight line through the "
    "body's centre at angle ψ to the ξ axis; the actuator disc sits on it at distance ζ from "
    "the centre and spins at σ relative to the body. The fluid adds masses μ₁ along ξ and μ₂ "
    "along η, and moment of inertia Jᶠ."
)

Row = tuple[str, str, str, str]  #: (key, label, text, unit) of one readout


def title() -> str:
    """The app's title."""
    return '<h1 class="saucer-title">Flying/swimming saucer — locomotion with zero momentum</h1>'


def after(unit: str) -> str:
    """What follows a readout's number: ``°`` directly, other units after a space."""
    return unit if unit in ("°",) else f" {unit}" if unit else ""


def spoken(rows: list[Row]) -> str:
    """The readouts as one sentence for the view's live region (minus signs spoken)."""
    return (
        "; ".join(f"{label} {text}{after(unit)}" for _k, label, text, unit in rows).replace("-", "\u2212")
        + "."
    )


def label(text: str) -> str:
    """A readout label that may wrap between its words but never inside its formula: from the
    first word that is not plain letters on, the label is one unbreakable ``saucer-formula``
    (``energy ratio`` | ``⟨|Ṽ*|²⟩/|V̄*|²``; ``Λ = λ₂ − λ₁`` whole)."""
    words = text.split(" ")
    plain = lambda w: w.isascii() and w.replace("-", "").isalpha()  # noqa: E731 ("kinetic-energy")
    i = next((k for k, w in enumerate(words) if not plain(w)), len(words))
    head = html.escape(" ".join(words[:i]))
    if i == len(words):
        return head
    formula = html.escape("\u00a0".join(words[i:]))
    return f"{head} <span class='saucer-formula'>{formula}</span>".lstrip()


def share(query: str) -> str:
    """The share link of a state and its query string written out."""
    q = html.escape(query, quote=True)
    return (
        f'<a class="saucer-share-link" href="?{q}" target="_blank" '
        f'rel="noopener">Link to this state</a><br>'
        f'<code class="saucer-share-query" style="font-size:0.8em;word-break:break-all">'
        f"?{q}</code>"
    )


def readouts(rows: list[Row], note: str, query: str) -> str:
    """The readouts table (``saucer-<key>`` on each number), the robot's note and the share
    link, as one HTML text (one widget: a change sends them in one message)."""
    cells = [
        f"<tr><td>{label(lab)}</td><td class='v'><span "
        f'class="saucer-{html.escape(key)}">{html.escape(text)}</span>'
        f"{html.escape(after(unit))}</td></tr>"
        for key, lab, text, unit in rows
    ]
    note_html = f'<p class="saucer-note">{html.escape(note)}</p>' if note else ""
    return (
        f"<table>{''.join(cells)}</table>{note_html}"
        f'<p class="saucer-share-title"><b>Share and export</b></p>'
        f'<div class="saucer-share">{share(query)}</div>'
    )


def caption(title_and_description: tuple[str, str] | None) -> str:
    """The preset's caption (``""`` when the state is no preset's)."""
    if title_and_description is None:
        return ""
    t, d = title_and_description
    return f"<b>{html.escape(t)}.</b> {html.escape(d)}"


def error(text: str) -> str:
    """The message line's text for a problem (one plain sentence)."""
    return f"⚠ {html.escape(text)}"


def drawing() -> str:
    """The robot's drawing (``static/robot.svg``) with its description in words."""
    words = html.escape(_DRAWING_WORDS)
    if not _DRAWING.is_file():
        return f"<p>{words}</p><p><i>(The drawing itself is not installed.)</i></p>"
    data = base64.b64encode(_DRAWING.read_bytes()).decode("ascii")
    return (
        f'<figure style="margin:0"><img src="data:image/svg+xml;base64,{data}" alt="{words}" '
        f'style="max-width:100%;height:auto;max-height:60vh"><figcaption>{words}</figcaption>'
        "</figure>"
    )
