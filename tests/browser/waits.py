"""Conditions the browser tests wait for, instead of waiting for a fixed time.

Each helper waits (Playwright's ``wait_for_function``, polled) until the page says that
something has happened: the view has drawn the newest data and stopped drawing, a frame
has changed, the kernel's readouts show a given state. A test asserts what must hold once
the condition is met; a test never sleeps to let the page "settle".
"""

from __future__ import annotations

IDLE_JS = """(i) => { const v = document.querySelectorAll('.saucer-view')[i];
  return !!v && v.dataset.animating === 'false'
    && (v.dataset.drawnVersion || '0') === (v.dataset.dataVersion || '0'); }"""


def wait_view_idle(pg, index: int = 0, timeout: float = 30_000) -> None:
    """Wait until view ``index`` has drawn its newest data and schedules no more frames.

    ``data-animating`` is ``"false"`` once the view's frame loop has stopped (paused and no
    camera glide left); ``data-drawn-version`` equals ``data-data-version`` once the newest
    trajectory received is the one on screen.
    """
    pg.wait_for_function(IDLE_JS, arg=index, timeout=timeout)


def wait_frame_changes(pg, frame: int, index: int = 0, timeout: float = 30_000) -> None:
    """Wait until view ``index`` shows a frame other than ``frame``."""
    pg.wait_for_function(
        "([f, i]) => Number(document.querySelectorAll('.saucer-view')[i].dataset.frame) !== f",
        arg=[frame, index],
        timeout=timeout,
    )


def wait_playing(pg, playing: bool, index: int = 0, timeout: float = 30_000) -> None:
    """Wait until view ``index`` says it is playing (or paused)."""
    pg.wait_for_function(
        "([p, i]) => document.querySelectorAll('.saucer-view')[i].dataset.playing === p",
        arg=["true" if playing else "false", index],
        timeout=timeout,
    )
