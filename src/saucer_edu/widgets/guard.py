"""What the browser may change: one allow-list for every widget model of an app.

The widget protocol lets any client send ``update`` messages for any model of the kernel,
with any trait and any JSON value: a forged ``_esm`` of the view, a slider's ``min`` or
``step``, the readouts' HTML. :class:`BrowserGuard` sits in the one place every message of
the app's models goes through -- the model's comm -- and lets through only what the model's
control itself sends:

==========================================  =====================================================
model                                       what the browser may send
==========================================  =====================================================
``FloatSlider``                             ``value``: a JSON number within ``[min, max]``
``Text``                                    ``value``: a string (the app parses it)
``ToggleButtons``, ``Dropdown``             ``index``: an integer naming one of the options
``Checkbox``, ``ToggleButton``              ``value``: true or false
``Tab``                                     ``selected_index``: an integer naming a tab
``Button``                                  a custom ``{"event": "click"}`` message
anything else (boxes, layouts, styles,      nothing
HTML, images, the view, ...)
==========================================  =====================================================

Everything else is refused with a plain message (``on_reject``), the model keeps its last
good state and the browser is sent that state back. Numbers must be JSON numbers: ``"0.5"``
is refused for a slider. A widget class can declare its own allow-list (opt in) with a
class attribute ``_browser_writable = {"trait": check}`` (``check(widget, value)`` returns an
error text or None; :func:`slider_value` and :func:`text_value` are such checks). Messages
name a control by :func:`name_for_messages` (or its ``description``).

Which models are guarded: every model constructed while the app is being built, is handling
a message or runs one of its public methods (:meth:`BrowserGuard.owning`), and every model
reachable from the app's root widget (children, layouts, styles, any widget-valued trait)
when the app starts and whenever it builds new models. A widget the app adds later is
covered without code of its own; a widget built by other code and put into the app is
guarded with :meth:`BrowserGuard.adopt` (or by building it inside ``guard.owning()``).
"""

from __future__ import annotations

import contextlib
import functools
import math
import weakref
from collections.abc import Callable, Iterator, Mapping
from typing import Any

import ipywidgets as W
import traitlets

from ..adapters import ipywidgets as internals

__all__ = ["BrowserGuard", "WRITABLE", "name_for_messages", "slider_value", "text_value", "writable"]

Check = Callable[[W.Widget, Any], "str | None"]


def name_for_messages(w: W.Widget, text: str) -> W.Widget:
    """Name ``w`` in the guard's messages (``"φ̂ must be between ..."``); returns ``w``."""
    w._guard_label = text  # type: ignore[attr-defined]
    return w


def _label(w: W.Widget) -> str:
    return str(getattr(w, "_guard_label", "") or getattr(w, "description", "") or "a control")


def _is_number(x: object) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)


def slider_value(w: W.Widget, x: object) -> str | None:
    """The check of a slider's ``value``: a JSON number within ``[w.min, w.max]``."""
    if not _is_number(x):
        return f"{_label(w)}: the browser sent a value that is not a number"
    if not w.min <= x <= w.max:  # type: ignore[attr-defined, operator]
        return f"{_label(w)} must be between {w.min:g} and {w.max:g}; got {x!r}"  # type: ignore[attr-defined]
    return None


def text_value(w: W.Widget, x: object) -> str | None:
    """The check of a text: any string (the app parses it)."""
    return None if isinstance(x, str) else f"{_label(w)}: the browser sent a value that is not text"


def _bool_value(w: W.Widget, x: object) -> str | None:
    return None if isinstance(x, bool) else f"{_label(w)}: the browser sent a value that is not allowed"


def _index_in(length: Callable[[W.Widget], int]) -> Check:
    def check(w: W.Widget, x: object) -> str | None:
        if isinstance(x, int) and not isinstance(x, bool) and 0 <= x < length(w):
            return None
        return f"{_label(w)}: the browser sent a value that is not allowed"

    return check


def _click(w: W.Widget, content: object) -> str | None:
    if content == {"event": "click"}:
        return None
    return f"{_label(w)}: the browser sent a message that is not allowed"


#: What the browser may set, per widget class (the first class of a widget's MRO found here).
WRITABLE: dict[type, Mapping[str, Check]] = {
    W.FloatSlider: {"value": slider_value},
    W.Text: {"value": text_value},
    W.ToggleButtons: {"index": _index_in(lambda w: len(w.options))},  # type: ignore[attr-defined]
    W.Dropdown: {"index": _index_in(lambda w: len(w.options))},  # type: ignore[attr-defined]
    W.Checkbox: {"value": _bool_value},
    W.ToggleButton: {"value": _bool_value},
    W.Tab: {"selected_index": _index_in(lambda w: len(w.children))},  # type: ignore[attr-defined]
}
#: Custom messages the browser may send, per widget class.
CUSTOM: dict[type, Check] = {W.Button: _click}


def writable(w: W.Widget) -> Mapping[str, Check]:
    """``{trait: check}`` of what the browser may change in ``w`` (empty: nothing)."""
    own = getattr(type(w), "_browser_writable", None)
    if own is not None:
        return own
    for cls in type(w).__mro__:
        if cls in WRITABLE:
            return WRITABLE[cls]
    return {}


def _custom_check(w: W.Widget) -> Check | None:
    for cls in type(w).__mro__:
        if cls in CUSTOM:
            return CUSTOM[cls]
    return None


def _shown(keys: list) -> str:
    names = [k for k in keys if isinstance(k, str) and k.isidentifier() and len(k) <= 32][:3]
    return ", ".join(names) if names else "this"


def _reachable(root: W.Widget) -> Iterator[W.Widget]:
    """``root`` and every widget its synced traits hold (children, layout, style, ...)."""
    seen: set[int] = set()
    todo: list[Any] = [root]
    while todo:
        x = todo.pop()
        if isinstance(x, W.Widget):
            if id(x) in seen:
                continue
            seen.add(id(x))
            yield x
            for name in x.keys:
                with contextlib.suppress(Exception):
                    todo.append(getattr(x, name))
        elif isinstance(x, list | tuple):
            todo.extend(x)
        elif isinstance(x, dict):
            todo.extend(x.values())


class BrowserGuard:
    """The allow-list of browser messages for the models of one app.

    Parameters
    ----------
    on_reject : callable
        Called with one plain sentence when a message is refused (the app shows it).
    """

    _stack: list[BrowserGuard] = []
    _previous_callback: Any = None

    def __init__(self, on_reject: Callable[[str], None]) -> None:
        self._on_reject = on_reject
        self._guarded: weakref.WeakValueDictionary[str, W.Widget] = weakref.WeakValueDictionary()
        self._pending: list[W.Widget] = []
        self._roots: list[weakref.ref] = []
        self._depth = 0
        self.refused = 0  #: messages refused so far

    # ---- which models ---------------------------------------------------------------------
    def guarded(self) -> list[W.Widget]:
        """The models guarded now."""
        self._adopt_roots()
        return list(self._guarded.values())

    def is_guarded(self, w: W.Widget) -> bool:
        return w.comm is not None and self._guarded.get(w.comm.comm_id) is w

    def add_root(self, root: W.Widget) -> None:
        """Guard ``root`` and everything reachable from it, now and whenever asked."""
        self._roots.append(weakref.ref(root))
        self._adopt_roots()

    def adopt(self, w: W.Widget) -> None:
        """Guard one model (idempotent)."""
        comm = getattr(w, "comm", None)
        if comm is None or self._guarded.get(comm.comm_id) is w:
            return
        comm.on_msg(functools.partial(_receive, weakref.ref(self), weakref.ref(w)))
        self._guarded[comm.comm_id] = w

    def _adopt_roots(self) -> None:
        for ref in self._roots:
            root = ref()
            if root is not None:
                for w in _reachable(root):
                    self.adopt(w)

    @contextlib.contextmanager
    def owning(self) -> Iterator[None]:
        """Every widget constructed inside is guarded (re-entrant)."""
        if self._depth == 0:
            BrowserGuard._stack.append(self)
            if len(BrowserGuard._stack) == 1:
                BrowserGuard._previous_callback = internals.construction_callback()
                W.Widget.on_widget_constructed(_constructed)
        self._depth += 1
        try:
            yield
        finally:
            self._depth -= 1
            if self._depth == 0:
                BrowserGuard._stack.remove(self)
                if not BrowserGuard._stack:
                    W.Widget.on_widget_constructed(BrowserGuard._previous_callback)
                pending, self._pending = self._pending, []
                for w in pending:  # constructed: their comms are open now
                    self.adopt(w)
                if pending:  # new models may hold others (layouts, styles) built before
                    self._adopt_roots()

    # ---- messages -------------------------------------------------------------------------
    def _refuse(self, w: W.Widget, text: str, keys: list | None = None) -> None:
        self.refused += 1
        traits = [k for k in keys or () if isinstance(k, str) and k in w.keys]
        if traits:
            w.send_state(traits)  # the browser's copy back to the last good state
        self._on_reject(text)

    def receive(self, w: W.Widget, msg: object) -> None:
        """Handle one message from the browser for model ``w``."""
        with self.owning():
            content = msg.get("content") if isinstance(msg, dict) else None
            data = content.get("data") if isinstance(content, dict) else None
            method = data.get("method") if isinstance(data, dict) else None
            if method == "update":
                self._update(w, data, msg)  # type: ignore[arg-type]
            elif method == "request_state":
                w.send_state()
            elif method == "custom":
                check = _custom_check(w)
                body = data.get("content")  # type: ignore[union-attr]
                err = (
                    check(w, body)
                    if check
                    else f"{_label(w)}: the browser sent a message that is not allowed"
                )
                if err:
                    self._refuse(w, err)
                else:
                    buffers = msg.get("buffers") or []  # type: ignore[union-attr]
                    internals.handle_custom_message(w, body, buffers)
            else:
                self._refuse(w, f"{_label(w)}: the browser sent a message that is not allowed")

    def _update(self, w: W.Widget, data: dict, msg: dict) -> None:
        state = data.get("state")
        if not isinstance(state, dict) or not state:
            self._refuse(w, f"{_label(w)}: the browser sent a change that is not allowed")
            return
        keys = list(state)
        if data.get("buffer_paths") or msg.get("buffers"):
            self._refuse(w, f"{_label(w)}: changing {_shown(keys)} from the browser is not allowed", keys)
            return
        allowed = writable(w)
        bad = [k for k in keys if k not in allowed]
        if bad:
            self._refuse(w, f"{_label(w)}: changing {_shown(bad)} from the browser is not allowed", keys)
            return
        for k in keys:
            err = allowed[k](w, state[k])
            if err:
                self._refuse(w, err, keys)
                return
        try:
            w.set_state(state)
        except (traitlets.TraitError, TypeError, ValueError):
            self._refuse(w, f"{_label(w)}: the browser sent a value that is not allowed", keys)


def _constructed(w: W.Widget) -> None:
    for guard in BrowserGuard._stack:
        guard._pending.append(w)
    prev = BrowserGuard._previous_callback
    if callable(prev):
        prev(w)


def _receive(guard_ref: weakref.ref, widget_ref: weakref.ref, msg: dict) -> None:
    guard, w = guard_ref(), widget_ref()
    if w is None:
        return
    if guard is None:  # the app is gone: nothing of it may change any more
        return
    try:
        guard.receive(w, msg)
    except Exception as e:  # noqa: BLE001 - reported as ipywidgets reports a callback's error
        from IPython import get_ipython

        ip = get_ipython()
        if ip is None:
            w.log.warning("Exception in a widget callback: %s", e, exc_info=True)
        else:  # JupyterLab: the traceback for the lecturer; served: rerouted by the app notebook
            ip.showtraceback()
