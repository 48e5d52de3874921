"""Helpers of the widget tests (no browser): messages as the browser sends them."""

from __future__ import annotations

import ipywidgets as W


def from_browser(
    w: W.Widget, state: object, buffers: list | None = None, method: str = "update", content: object = None
) -> None:
    """Deliver one message from the browser to ``w`` exactly as the kernel's comm does."""
    data: dict = {"method": method}
    if method == "update":
        data.update(state=state, buffer_paths=[["frames"]] if buffers else [])
    if method == "custom":
        data["content"] = content
    w.comm.handle_msg({"content": {"comm_id": w.comm.comm_id, "data": data}, "buffers": buffers or []})
