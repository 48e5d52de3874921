"""Property-based fuzzing of the served app over the widget protocol (hypothesis).

Each test case is one app session (a page's kernel, driven by
:class:`widget_client.WidgetSession`) that receives a random sequence of widget
messages: updates of any model id (the app's or made up) with any trait and any JSON value --
NaN, infinities, huge integers, nested containers, megabyte strings -- with or without binary
buffers and buffer paths; custom messages, unknown methods, malformed ``data``; and, mixed in,
the moves a student's controls make (a slider on its grid, a number typed, a toggle, a tab,
a button). After each step and at the end of a session:

* the kernel is alive and answers;
* nothing the kernel sent carried a traceback; the app's message is a short plain sentence;
* every state is within bounds: the kernel's own state of every model (asked for again with
  ``request_states``, as a reloaded page does) keeps each slider inside its range with the
  range, step and type it was built with, each choice inside its options, each view's code
  (``_esm``, ``_css``) as built, and the share link names a valid state;
* the kernel built no model the page opened, and every model of the app is still there;
* a message larger than the server takes (``websocket_max_message_size``) closes the websocket
  with 1009 and never reaches the kernel; the session goes on over a new websocket;
* the readouts equal :func:`saucer_edu.state.evaluate` of the state the app shows in its share
  link (compared as numbers: the link has 6 significant digits).

Bounded: ``SAUCER_FUZZ_SESSIONS`` sessions (default 6) of ``SAUCER_FUZZ_STEPS`` steps
(default 50): a few hundred messages per run; every wait has a timeout. A failure is reported
with the draws that made it (and the messages sent); hypothesis replays it first on the next
run. Shrinking replays a session many times, so it is off unless ``SAUCER_FUZZ_SHRINK=1``.
"""

from __future__ import annotations

import asyncio
import contextlib
import dataclasses
import html
import math
import os
import re
import threading

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as hs
from tornado.iostream import StreamClosedError
from tornado.websocket import WebSocketClosedError
from widget_client import WidgetSession, expected_readouts, parse_readouts

from saucer_edu import app as st_app
from saucer_edu import state as st

SESSIONS = int(os.environ.get("SAUCER_FUZZ_SESSIONS", "6"))
#: shrinking replays a failing session many times (minutes against a server): off unless asked
SHRINK = bool(os.environ.get("SAUCER_FUZZ_SHRINK"))
STEPS = int(os.environ.get("SAUCER_FUZZ_STEPS", "50"))
TIMEOUT = 60.0
#: the largest message the server takes from a browser (``websocket_max_message_size`` of the
#: shipped settings); a larger one closes the websocket (1009): the values below go beyond it
MAX_MESSAGE = st_app.settings()["Voila"]["tornado_settings"]["websocket_max_message_size"]
ABS_TOL = 1e-6  #: readouts compared with the share link's state (6 digits): absolute slack

#: traits a control's model is built with and the browser must not be able to change
FIXED = ("_model_name", "_model_module", "_view_name", "_view_module", "_esm", "_css")
FIXED_BY_MODEL = {
    "FloatSliderModel": ("min", "max", "step", "readout_format", "orientation"),
    "ParamSlider": ("min", "max", "step", "box_label", "box_class"),
    "ToggleButtonsModel": ("_options_labels",),
    "DropdownModel": ("_options_labels",),
}
#: trait names tried on every model (besides the model's own and random ones)
TRAITS = [
    "value",
    "index",
    "selected_index",
    "min",
    "max",
    "step",
    "_esm",
    "_css",
    "layout",
    "style",
    "description",
    "disabled",
    "options",
    "_options_labels",
    "children",
    "n_samples",
    "fields",
    "source",
    "_dom_classes",
    "comm_id",
    "tabbable",
    "tooltip",
]
#: what a control sends (issue 13: the browser may change only that, as the control sends it)
WRITABLE = {
    "FloatSliderModel": "value",
    "ParamSlider": ("value", "text"),
    "TextModel": "value",
    "ToggleButtonsModel": "index",
    "DropdownModel": "index",
    "CheckboxModel": "value",
    "ToggleButtonModel": "value",
    "TabModel": "selected_index",
}
#: the app's outputs (whose every trait is the kernel's to set)
OUTPUTS = {
    "saucer-readouts",
    "saucer-message",
    "saucer-view-widget",
    "saucer-exports",
    "saucer-caption",
    "saucer-plots",
}
#: traits the app itself changes after any message (not part of "the last good state")
VOLATILE = {"_msg_id"}
SHARE_RE = re.compile(r'href="\?([^"]*)"')
LEAKS = ("Traceback", 'File "', "site-packages", "/home/", "/usr/", "/tmp/", "Error:")


# ----------------------------------------------------------------------------- strategies
BIG_KINDS = ("numeric string", "digits", "letters", "markup", "list of numbers", "long key")


@dataclasses.dataclass(frozen=True)
class Big:
    """A large JSON value, drawn by kind and size and built when sent (so that a failure
    report names it instead of printing a megabyte)."""

    kind: str
    size: int

    def build(self) -> object:
        n = self.size
        return {
            "numeric string": "0." + "1" * n,
            "digits": "9" * n,
            "letters": "x" * n,
            "markup": "<img src=x onerror=alert(1)>" * (n // 28 + 1),
            "list of numbers": [0.5] * (n // 4),
            "long key": {"k" * (n // 2): 1},
        }[self.kind]


def built(x: object) -> object:
    """``x`` with every :class:`Big` in it built."""
    if isinstance(x, Big):
        return x.build()
    if isinstance(x, dict):
        return {k: built(v) for k, v in x.items()}
    if isinstance(x, list):
        return [built(v) for v in x]
    return x


SCALARS = (
    hs.none()
    | hs.booleans()
    | hs.integers(-(2**70), 2**70)
    | hs.floats(allow_nan=True, allow_infinity=True)
    | hs.sampled_from(
        [
            0,
            1,
            -1,
            0.5,
            1e308,
            -1e308,
            5e-324,
            2**53 + 1,
            "NaN",
            "inf",
            "1e400",
            "",
            "0.1",
            " 2 ",
            "1,5",
            "__import__('os')",
            "IPY_MODEL_x",
        ]
    )
    | hs.text(max_size=40)
)
JSON = hs.recursive(
    SCALARS,
    lambda inner: hs.lists(inner, max_size=5) | hs.dictionaries(hs.text(max_size=12), inner, max_size=5),
    max_leaves=12,
)
VALUES = JSON | hs.builds(Big, hs.sampled_from(BIG_KINDS), hs.sampled_from([1000, 60_000, 100_000, 2**20]))


def _is_number(x: object) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)


def kind_of(model: dict) -> str:
    """The model's name, or ``"ParamSlider"`` for the app's sliders (an anywidget with its
    number box: it takes a ``value`` in range and the box's ``text``)."""
    name = model.get("_model_name", "")
    return "ParamSlider" if name == "AnyModel" and "box_label" in model else name


def refusal(model: dict, update: dict, buffers: bool) -> str:
    """Why the allow-list of issue 13 refuses ``update`` for a model in state ``model``
    ("" when a control could have sent it)."""
    name = kind_of(model)
    allowed = WRITABLE.get(name)
    if buffers:
        return "binary buffers"
    if name == "ParamSlider":  # a move ({value, text}) or a typed text ({text})
        bad = [k for k in update if k not in allowed]
        if bad:
            return f"trait {bad[0]!r} is not what the control sends"
        if "text" in update and not isinstance(update["text"], str):
            return "not text"
        if "value" not in update:
            return ""
        v, lo, hi = update["value"], model.get("min"), model.get("max")
        return "" if _is_number(v) and lo <= v <= hi else f"value {repr(v)[:40]} not a number in range"
    bad = [k for k in update if k != allowed]
    if bad:
        return f"trait {bad[0]!r} is not what the control sends"
    v = update[allowed]
    if name == "FloatSliderModel":
        lo, hi = model.get("min"), model.get("max")
        return "" if _is_number(v) and lo <= v <= hi else f"value {repr(v)[:40]} not a number in range"
    if name == "TextModel":
        return "" if isinstance(v, str) else "not text"
    if name in ("CheckboxModel", "ToggleButtonModel"):
        return "" if isinstance(v, bool) else "not true/false"
    n = len(model.get("_options_labels") or ()) if allowed == "index" else len(model.get("children") or ())
    return "" if isinstance(v, int) and not isinstance(v, bool) and 0 <= v < n else f"{v!r} of {n}"


def pick(data, seq: list, label: str):
    """One element of ``seq``, a list whose content depends on the session (model ids): drawn
    as an index from a fixed range, so hypothesis sees the same draws in every session."""
    return seq[data.draw(hs.integers(0, 4095), label=label) % len(seq)]


def plausible(data, model: dict | None) -> object:
    """A value near what a control sends: a number around the slider's range (in it, just
    outside, as a numeric string), a small index, true/false."""
    u = data.draw(hs.floats(-0.25, 1.25), label="where")
    lo, hi = (model or {}).get("min"), (model or {}).get("max")
    x = lo + u * (hi - lo) if _is_number(lo) and _is_number(hi) else 10 * u
    return data.draw(
        hs.sampled_from([x, str(x), hi if _is_number(hi) else x, round(10 * u), u > 0.5, x + 1e-9]),
        label="plausible",
    )


async def kernel_states(s: WidgetSession, timeout: float = TIMEOUT) -> dict[str, dict]:
    """The kernel's state of every model now (``request_states``), as sent: ``{id: state}``."""
    n = s.count
    await s.request_states(timeout)
    m = await s.wait_for(
        lambda m: m.msg_type == "comm_msg" and m.content.get("data", {}).get("method") == "update_states",
        timeout,
        since=n,
    )
    return {mid: dict(v.get("state", {})) for mid, v in m.content["data"]["states"].items()}


def _grid(lo: float, hi: float, step: float, k: int) -> float:
    n = max(0, int(math.floor((hi - lo) / step + 1e-9)))
    return round(lo + step * (k % (n + 1)), 10)


# ----------------------------------------------------------------------------- the loop
class _Loop:
    """An event loop in a thread of its own (Playwright may own the test thread's loop)."""

    def __init__(self) -> None:
        self.loop = asyncio.new_event_loop()
        self.thread = threading.Thread(target=self.loop.run_forever, daemon=True)
        self.thread.start()

    def run(self, coro, timeout: float = 2 * TIMEOUT + 60):
        future = asyncio.run_coroutine_threadsafe(asyncio.wait_for(coro, timeout), self.loop)
        return future.result(timeout + 10)

    def close(self) -> None:
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(10)
        self.loop.close()


def _number(text: str) -> float:
    t = text.strip()
    return math.inf if t.startswith("∞") else float(t)


def _readout_problems(got: dict[str, str], want: dict[str, str]) -> list[str]:
    """Readouts compared as numbers (the share link has 6 significant digits)."""
    try:
        speed, e_speed = _number(got["mean-speed"]), _number(want["mean-speed"])
        v = [float(x) for x in got["mean-velocity"].strip("() ").split(",")]
        e_v = [float(x) for x in want["mean-velocity"].strip("() ").split(",")]
        lam, e_lam = _number(got["Lambda"]), _number(want["Lambda"])
        er, e_er = _number(got["energy-ratio"]), _number(want["energy-ratio"])
    except (KeyError, ValueError) as e:
        return [f"readouts not numbers: {got!r} ({type(e).__name__}: {e})"]
    # a parameter rounded to 6 digits moves Λ and the speed by ~1e-7 (absolute) at most
    tol = 1e-4 * e_speed + ABS_TOL
    out = []
    if abs(speed - e_speed) > tol:
        out.append(f"mean speed {speed} != {e_speed}")
    if len(v) != 2 or any(abs(a - b) > tol for a, b in zip(v, e_v, strict=False)):
        out.append(f"mean velocity {v} != {e_v}")
    if abs(lam - e_lam) > 1e-5 * abs(e_lam) + ABS_TOL:
        out.append(f"Λ {lam} != {e_lam}")
    if e_speed > 1e-3 and math.isfinite(e_er) and abs(er - e_er) > 1e-3 * abs(e_er):
        out.append(f"energy ratio {er} != {e_er}")
    if e_speed > 1e-3 and math.isfinite(e_er) != math.isfinite(er):
        out.append(f"energy ratio {er} != {e_er}")
    return out


# ----------------------------------------------------------------------------- the machine
class AppSession:
    """One session of the app under random widget messages (one hypothesis example)."""

    def __init__(self, url: str, runner: _Loop) -> None:
        self.runner = runner
        self.s: WidgetSession = self._run(WidgetSession.open(url, timeout=180))
        self.initial: dict[str, dict] = {}
        self.sent: list[str] = []
        self.page_comms: set[str] = set()  #: comm ids the page itself opened (comm_open rule)
        self.oversized = 0  #: messages above the server's size limit (the websocket closed)
        self._remember()
        self.app_models = set(self.initial)  #: the models the app built

    # ---- helpers ----------------------------------------------------------------------------
    def _run(self, coro, timeout: float = 2 * TIMEOUT + 60):
        return self.runner.run(coro, timeout)

    def _remember(self) -> None:
        """The state each model was built with, recorded when the kernel first sends it."""
        for mid, state in list(self.s.models.items()):
            if mid not in self.initial:
                self.initial[mid] = {
                    k: state.get(k) for k in FIXED + FIXED_BY_MODEL.get(kind_of(state), ()) if k in state
                }

    def _ids(self) -> list[str]:
        return list(self.s.models)  # in the order the kernel created them: the same in every session

    def _by_model(self, *names: str) -> list[str]:
        return [mid for mid in self._ids() if kind_of(self.s.models[mid]) in names]

    def _send(self, msg_type: str, content: dict, **kwargs) -> bool:
        """Send one message; ``False`` if it was larger than the server takes
        (``websocket_max_message_size``): then the server must have closed the websocket
        with 1009 (message too big), the kernel never saw the message, and the session goes
        on over a new websocket, as a page's reconnection would."""
        try:
            self._run(self.s.send(msg_type, content, **kwargs))
        except (WebSocketClosedError, StreamClosedError):  # closed while the frame was written
            if self.s.last_frame_size <= MAX_MESSAGE:
                raise
        if self.s.last_frame_size <= MAX_MESSAGE:
            return True
        with contextlib.suppress(ConnectionError):  # the close: no message matches
            self._run(self.s.wait_for(lambda m: False, TIMEOUT))
        assert self.s.closed and self.s.ws.close_code == 1009, (
            f"a frame of {self.s.last_frame_size} B (limit {MAX_MESSAGE}) did not close the "
            f"websocket with 1009: {self.s.close_reason or 'still open'}"
        )
        self.oversized += 1
        self._run(self.s.connect())
        return False

    def _send_update(self, mid: str, state: object, buffer_paths=None, buffers=None) -> bool:
        self.sent.append(
            f"update {mid[:8]} {repr(state)[:120]}" + (f" buffers={len(buffers)}" if buffers else "")
        )
        return self._send(
            "comm_msg",
            {
                "comm_id": mid,
                "data": {
                    "method": "update",
                    "state": built(state),
                    "buffer_paths": built(buffer_paths or []),
                },
            },
            buffers=buffers,
        )

    # ---- rules: what the browser (or anyone with the page's kernel id) may send --------------
    def _model(self, data) -> str:
        """Any model id: one of the app's controls or outputs, any of its models, or none."""
        ids = self._ids()
        special = [
            m
            for m in ids
            if kind_of(self.s.models[m]) in WRITABLE
            or set(self.s.models[m].get("_dom_classes") or ()) & OUTPUTS
        ]
        where = data.draw(hs.sampled_from(["control or output", "any model", "no model"]), label="which")
        if where == "no model":
            return data.draw(hs.uuids().map(lambda u: u.hex), label="model")
        return pick(data, special if special and where == "control or output" else ids, "model")

    def forged_update(self, data) -> None:
        self._remember()
        mid = self._model(data)
        before = self.s.models.get(mid)
        own = sorted(before or {})
        state = {}
        for _ in range(data.draw(hs.integers(1, 3), label="traits")):
            how = data.draw(hs.sampled_from(["control", "known", "own", "random"]), label="trait from")
            trait = {
                "control": lambda: pick(data, ["value", "index", "selected_index"], "trait"),
                "known": lambda: pick(data, TRAITS, "trait"),
                "own": lambda: pick(data, own or TRAITS, "trait"),
                "random": lambda: data.draw(hs.text(max_size=20), label="trait"),
            }[how]()
            near = data.draw(hs.booleans(), label="plausible?")
            state[trait] = plausible(data, before) if near else data.draw(VALUES, label="value")
        buffers = data.draw(hs.lists(hs.binary(max_size=2048), max_size=2), label="buffers")
        paths = []
        if buffers:
            keys = list(state)
            paths = [
                [
                    pick(data, keys, "path")
                    if data.draw(hs.booleans(), label="trait?")
                    else data.draw(hs.integers(0, 3) | hs.text(max_size=5), label="path")
                    for _ in range(data.draw(hs.integers(1, 3), label="depth"))
                ]
                for _ in buffers
            ]
        delivered = self._send_update(mid, state, paths, buffers)
        if before is None or not delivered:
            return
        why = refusal(before, built(state), bool(buffers or paths))
        if not why:
            return
        # refused: a message, and the kernel's state of the model as it was
        self._run(self.s.ping(TIMEOUT))
        after = self._run(kernel_states(self.s)).get(mid, {})
        problems = []
        if not self.s.message().startswith("⚠"):
            problems.append(f"no message (shown: {self.s.message()[:80]!r})")
        for k in state:
            if kind_of(before) == "ParamSlider" and k == "text":
                continue  # the kernel records a move's box text without sending it back
            if k in after and k in before and after[k] != before[k] and k not in VOLATILE:
                problems.append(f"{k} became {repr(after[k])[:80]} (was {repr(before[k])[:80]})")
        assert not problems, (
            f"{before.get('_model_name')} {before.get('_dom_classes')}: an update "
            f"that must be refused ({why}) was not: " + "; ".join(problems) + "\nsent: " + self.sent[-1]
        )
        self.s.models[mid] = after or self.s.models[mid]

    def other_message(self, data) -> None:
        self._remember()
        mid = self._model(data)
        kind = data.draw(
            hs.sampled_from(["custom", "click", "request_state", "method", "data", "state"]), label="kind"
        )
        if kind == "custom":
            body = {"method": "custom", "content": data.draw(VALUES, label="content")}
        elif kind == "click":
            body = {"method": "custom", "content": {"event": "click"}}
        elif kind == "request_state":
            body = {"method": "request_state"}
        elif kind == "method":
            body = {
                "method": data.draw(
                    hs.sampled_from(["echo_update", "update_states", "display", "close", ""])
                    | hs.text(max_size=20)
                ),
                "state": {"value": 1.0},
            }
        elif kind == "data":
            body = data.draw(JSON, label="data")
        else:  # an update whose state is not a dict
            body = {"method": "update", "state": data.draw(SCALARS | hs.lists(SCALARS, max_size=3))}
        self.sent.append(f"comm_msg {mid[:8]} {repr(body)[:120]}")
        self._send("comm_msg", {"comm_id": mid, "data": built(body)})

    def comm_message(self, data) -> None:
        """A ``comm_open`` or ``comm_close`` from the page: a widget model of any kind and state
        (a slider, a text of a megabyte, binary buffers), the widget control comm, an unknown or
        missing target; the close of an app model, of a comm the page opened, or of none. The
        kernel must create no model for the page and keep every model of the app."""
        self._remember()
        kind = data.draw(
            hs.sampled_from(
                ["open widget", "open control", "open other", "close app", "close own", "close none"]
            ),
            label="comm",
        )
        if kind.startswith("open"):
            cid = data.draw(hs.uuids().map(lambda u: u.hex), label="comm id")
            target = {"open widget": "jupyter.widget", "open control": "jupyter.widget.control"}.get(
                kind
            ) or data.draw(
                hs.sampled_from(["", "jupyter.widget.version", "x" * 300]) | hs.text(max_size=30),
                label="target",
            )
            state = {
                "_model_name": data.draw(
                    hs.sampled_from(["IntSliderModel", "TextModel", "BoxModel", "LayoutModel", "NoSuchModel"])
                ),
                "_model_module": "@jupyter-widgets/controls",
                "_model_module_version": "2.0.0",
                "_dom_classes": ["opened-by-the-page"],
                "value": data.draw(VALUES, label="value"),
            }
            buffers = (
                [b"\0" * data.draw(hs.integers(0, 2**16), label="buffer")]
                if data.draw(hs.booleans(), label="with buffer")
                else None
            )
            content = {
                "comm_id": cid,
                "target_name": target,
                "data": {"state": built(state), "buffer_paths": [["value"]] if buffers else []},
            }
            if kind == "open widget":
                self.page_comms.add(cid)
            self.sent.append(
                f"comm_open {cid[:8]} {target[:30]!r} {repr(state)[:80]}"
                + (f" buffer {len(buffers[0])} B" if buffers else "")
            )
            self._send("comm_open", content, metadata={"version": "2.1.0"}, buffers=buffers)
            return
        if kind == "close app":
            cid = pick(data, sorted(self.app_models), "app model")
        elif kind == "close own" and self.page_comms:
            cid = pick(data, sorted(self.page_comms), "own comm")
        else:
            cid = data.draw(hs.uuids().map(lambda u: u.hex), label="comm id")
        self.sent.append(f"comm_close {cid[:8]} ({kind})")
        self._send("comm_close", {"comm_id": cid, "data": {}})

    def student_move(self, data) -> None:
        """A move a control makes: the app must follow it."""
        self._remember()
        sliders = self._by_model("FloatSliderModel", "ParamSlider")
        texts = [m for m in self._by_model("ParamSlider") if self.s.models[m].get("box_label")]
        choices = self._by_model("ToggleButtonsModel", "DropdownModel")
        tabs = self._by_model("TabModel")
        buttons = [
            m
            for m in self._by_model("ButtonModel")
            if not any("export" in c for c in self.s.models[m].get("_dom_classes") or ())
        ]
        kinds = [
            k
            for k, xs in (
                ("slider", sliders),
                ("text", texts),
                ("choice", choices),
                ("tab", tabs),
                ("button", buttons),
            )
            if xs
        ]
        kind = pick(data, kinds, "control")
        k = data.draw(hs.integers(0, 10_000), label="k")
        if kind == "slider":
            mid = pick(data, sliders, "slider")
            init = self.initial[mid]
            self._send_update(mid, {"value": _grid(init["min"], init["max"], init["step"], k)})
        elif kind == "text":  # typed into a slider's number box
            mid = pick(data, texts, "text box")
            self._send_update(
                mid,
                {
                    "text": data.draw(
                        hs.sampled_from([f"{(k % 400) / 100 - 2:g}", f"{k / 1000:g}", "0", "1e-3", "-0.25"])
                    )
                },
            )
        elif kind == "choice":
            mid = pick(data, choices, "choice")
            n = len(self.initial[mid].get("_options_labels") or [None])
            self._send_update(mid, {"index": k % n})
        elif kind == "tab":
            mid = pick(data, tabs, "tabs")
            n = max(1, len(self.s.models[mid].get("children") or []))
            self._send_update(mid, {"selected_index": k % n})
        else:
            mid = pick(data, buttons, "button")
            self.sent.append(f"click {mid[:8]} {self.s.models[mid].get('description')!r}")
            self._run(self.s.custom(mid, {"event": "click"}))

    # ---- what must hold ---------------------------------------------------------------------
    def kernel_alive_and_quiet(self) -> None:
        assert not self.s.closed, f"the websocket closed: {self.s.close_reason}; sent: {self.sent[-5:]}"
        self._run(self.s.ping(TIMEOUT))
        assert not self.s.tracebacks(), self.s.tracebacks()[:2]
        self._remember()

    def check_state(self) -> None:
        """The kernel's own state of every model: within bounds, readouts = evaluate."""
        fresh = self._run(kernel_states(self.s))
        for mid, state in fresh.items():
            self.s.models[mid] = state
        problems = []
        made = sorted(self.page_comms & set(fresh))
        made += [
            m
            for m, v in fresh.items()
            if "opened-by-the-page" in (v.get("_dom_classes") or ()) and m not in made
        ]
        if made:
            problems.append(f"the kernel built {len(made)} models the page opened: {made[:3]}")
        lost = sorted(self.app_models - set(fresh))
        if lost:
            problems.append(f"{len(lost)} models of the app are gone (closed by the page?): {lost[:3]}")
        for mid, state in self.s.models.items():
            init = self.initial.get(mid)
            if init is None:
                continue
            for k, v in init.items():
                if state.get(k) != v:
                    problems.append(
                        f"{state.get('_model_name')} {mid[:8]}: {k} is "
                        f"{repr(state.get(k))[:60]}, was {repr(v)[:60]}"
                    )
            name = kind_of(state)
            if name == "ParamSlider" and not (
                isinstance(state.get("text"), str) and len(state["text"]) <= 4 * st.MAX_TEXT
            ):
                problems.append(f"number box {state.get('box_class')}: text {repr(state.get('text'))[:60]}")
            if name in ("FloatSliderModel", "ParamSlider"):
                x = state.get("value")
                if not (
                    isinstance(x, float | int) and not isinstance(x, bool) and init["min"] <= x <= init["max"]
                ):
                    problems.append(
                        f"slider {state.get('_dom_classes')}: value {repr(x)[:60]} outside "
                        f"[{init['min']}, {init['max']}]"
                    )
            elif name in ("ToggleButtonsModel", "DropdownModel"):
                i, n = state.get("index"), len(init.get("_options_labels") or ())
                if not (isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n):
                    problems.append(f"{name} {state.get('_dom_classes')}: index {i!r} of {n} options")
            elif name == "TabModel":
                i, n = state.get("selected_index"), len(state.get("children") or ())
                if i is not None and not (isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n):
                    problems.append(f"tab: selected_index {i!r} of {n} tabs")
            elif name == "TextModel":
                x = state.get("value")
                if not isinstance(x, str) or len(x) > 4 * st.MAX_TEXT:
                    problems.append(
                        f"text box {state.get('_dom_classes')}: value {repr(x)[:60]} "
                        f"({len(x) if isinstance(x, str) else '?'} characters)"
                    )
        msg = self.s.message()
        if len(msg) > 400 or any(x in msg for x in LEAKS):
            problems.append(f"message not a short plain sentence: {msg[:200]!r}")
        share = self.s.value("saucer-readouts") or ""  # holds the share link
        m = SHARE_RE.search(share)
        if not m:
            problems.append(f"no share link: {share[:200]!r}")
        else:
            try:
                app_state = st.AppState.from_query(html.unescape(m.group(1)))
                want = st.readout_texts(st.evaluate(app_state))
            except ValueError as e:
                problems.append(f"the share link names no valid state: {m.group(1)[:200]!r} ({e})")
            else:
                got = parse_readouts(self.s.value("saucer-readouts") or "")
                problems += [f"readouts of {m.group(1)[:120]}: {p}" for p in _readout_problems(got, want)]
        assert not problems, "\n".join(problems[:12]) + "\nlast messages sent:\n" + "\n".join(self.sent[-6:])

    def check(self, data) -> None:
        self.check_state()

    def teardown(self) -> None:
        if os.environ.get("SAUCER_FUZZ_VERBOSE"):
            print(f"\nsession {self.s.kernel_id[:8]}: {len(self.sent)} messages", *self.sent, sep="\n  ")
        try:
            if not self.s.closed:
                self.check_state()
        finally:
            with contextlib.suppress(Exception):
                self._run(self.s.close(), 60)


@pytest.fixture(scope="module")
def runner():
    r = _Loop()
    yield r
    r.close()


RULES = (
    "forged_update",
    "forged_update",
    "other_message",
    "comm_message",
    "student_move",
    "student_move",
    "check",
)


PHASES = [Phase.explicit, Phase.reuse, Phase.generate] + ([Phase.shrink] if SHRINK else [])


@settings(
    max_examples=SESSIONS,
    deadline=None,
    suppress_health_check=list(HealthCheck),
    print_blob=True,
    phases=PHASES,
)
@given(data=hs.data())
def test_random_widget_messages_leave_a_live_kernel_in_bounds_with_true_readouts(app_server, runner, data):
    app = AppSession(app_server.url, runner)
    try:
        for _ in range(STEPS):
            getattr(app, data.draw(hs.sampled_from(RULES), label="step"))(data)
            app.kernel_alive_and_quiet()
    finally:
        app.teardown()


def test_the_fuzz_oracle_rejects_wrong_readouts():
    """The readout comparison of the fuzz test can fail: a neighbouring state's readouts, a
    forged HTML readout and missing readouts are all reported."""
    want = expected_readouts(phi_hat=1.2)
    assert _readout_problems(want, want) == []
    assert _readout_problems(expected_readouts(phi_hat=1.21), want)
    assert _readout_problems({**want, "mean-speed": "<img src=x onerror=alert(1)>"}, want)
    assert _readout_problems({}, want)
