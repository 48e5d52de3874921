"""A client that drives the served app over the kernel websocket, as a browser would.

It speaks the Jupyter widget protocol directly (no browser): it loads the app page over HTTP,
reads the kernel id from the page, connects to ``api/kernels/<id>/channels``, asks the kernel
for every widget model (``jupyter.widget.control`` / ``request_states``) and then sends
``comm_msg`` updates to the models. Used by the serving tests and the load benchmark, and by a
lecturer to check a deployment::

    python -m saucer_edu.serving.client http://127.0.0.1:8866/

loads the app, moves the φ̂ slider, checks the readout against :func:`saucer_edu.state.evaluate`
and prints the round-trip time.

Everything waits with a timeout: a kernel that stops answering gives ``TimeoutError``, never a
hang. Only ``tornado`` is needed (it comes with Voila and Jupyter Server).
"""

from __future__ import annotations

import asyncio
import html
import json
import re
import struct
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from http.cookies import SimpleCookie
from typing import Any
from urllib.parse import urlencode, urljoin, urlsplit

__all__ = ["WidgetSession", "Message", "parse_readouts", "expected_readouts", "kernel_id_from_page"]

PROTOCOL_VERSION = "5.3"
CONTROL_PROTOCOL = "1.0.0"  #: ipywidgets' jupyter.widget.control protocol
_CONFIG_RE = re.compile(r'<script id="jupyter-config-data" type="application/json">(.*?)</script>', re.S)


def kernel_id_from_page(page: str) -> str:
    """The kernel id in a Voila page (its ``jupyter-config-data``), or ``""``."""
    m = _CONFIG_RE.search(page)
    if not m:
        return ""
    try:
        return str(json.loads(m.group(1)).get("kernelId") or "")
    except ValueError:
        return ""


V1 = "v1.kernel.websocket.jupyter.org"  #: the websocket protocol browsers use


def _decode(frame: bytes | str, v1: bool) -> dict:
    """One websocket frame from the server as a message dict (with ``channel`` and ``buffers``)."""
    if isinstance(frame, str):  # legacy protocol, no buffers
        msg = json.loads(frame)
        msg.setdefault("buffers", [])
        return msg
    if v1:
        n = int.from_bytes(frame[:8], "little")
        offs = [int.from_bytes(frame[8 * (i + 1) : 8 * (i + 2)], "little") for i in range(n)]
        parts = [frame[a:b] for a, b in zip(offs[:-1], offs[1:], strict=True)]
        msg = {
            k: json.loads(p)
            for k, p in zip(("header", "parent_header", "metadata", "content"), parts[1:5], strict=True)
        }
        msg["channel"] = parts[0].decode()
        msg["buffers"] = parts[5:]
        return msg
    nbufs = struct.unpack("!I", frame[:4])[0]
    offsets = list(struct.unpack("!" + "I" * nbufs, frame[4 : 4 * (nbufs + 1)])) + [len(frame)]
    msg = json.loads(frame[offsets[0] : offsets[1]].decode("utf8"))
    msg["buffers"] = [frame[a:b] for a, b in zip(offsets[1:-1], offsets[2:], strict=True)]
    return msg


def _encode_v1(msg: dict, buffers: list[bytes] | None = None) -> bytes:
    parts = [msg["channel"].encode()] + [
        json.dumps(msg[k]).encode() for k in ("header", "parent_header", "metadata", "content")
    ]
    parts += list(buffers or [])
    offsets = [8 * (len(parts) + 2)]
    for p in parts:
        offsets.append(offsets[-1] + len(p))
    head = len(offsets).to_bytes(8, "little") + b"".join(o.to_bytes(8, "little") for o in offsets)
    return head + b"".join(parts)


@dataclass
class Message:
    """A kernel message received by the client, with its arrival time [s, monotonic]."""

    t: float
    msg: dict

    @property
    def msg_type(self) -> str:
        return self.msg.get("header", {}).get("msg_type", "")

    @property
    def parent_id(self) -> str:
        return self.msg.get("parent_header", {}).get("msg_id", "")

    @property
    def content(self) -> dict:
        return self.msg.get("content", {})


@dataclass
class WidgetSession:
    """One app session: the page's kernel, driven over its websocket.

    Create with ``await WidgetSession.open(url)``; :attr:`models` maps model id to the model's
    current state as the kernel last sent it (updates applied as they arrive).
    """

    base_url: str
    kernel_id: str
    ws: Any = None
    headers: dict[str, str] = field(default_factory=dict)
    models: dict[str, dict] = field(default_factory=dict)
    received: list[Message] = field(default_factory=list)
    closed: bool = False
    close_reason: str = ""
    page: str = ""
    protocol: str = V1  #: websocket subprotocol asked for ("" for the legacy JSON protocol)
    ca_certs: str | None = None  #: CA bundle (PEM) for an https server with a private CA
    session_id: str = field(default_factory=lambda: uuid.uuid4().hex)
    _reader: asyncio.Task | None = None
    _event: asyncio.Event = field(default_factory=asyncio.Event)
    keep: int = 5000  #: most messages kept in :attr:`received` (a flood must not eat memory)
    dropped: int = 0  #: messages removed from the front of :attr:`received`
    _tracebacks: list[str] = field(default_factory=list)
    last_frame_size: int = 0  #: bytes of the last frame :meth:`send` sent

    # ------------------------------------------------------------------ opening
    @classmethod
    async def open(
        cls,
        url: str,
        *,
        headers: dict[str, str] | None = None,
        timeout: float = 90.0,
        request_states: bool = True,
        protocol: str = V1,
        ca_certs: str | None = None,
    ) -> WidgetSession:
        """Load the app page at ``url``, connect to its kernel and fetch every widget model.

        ``ca_certs``: a PEM file of the certificate authority of an ``https`` server whose
        certificate the system does not trust (a university CA, a test certificate).
        """
        from tornado.httpclient import AsyncHTTPClient, HTTPRequest

        headers = dict(headers or {})
        client = AsyncHTTPClient(force_instance=True)  # the shared one queues beyond 10 requests
        try:
            resp = await client.fetch(
                HTTPRequest(
                    url,
                    headers=headers,
                    request_timeout=timeout,
                    connect_timeout=min(timeout, 20.0),
                    follow_redirects=True,
                    ca_certs=ca_certs,
                ),
                raise_error=False,
            )
        finally:
            client.close()
        body = resp.body.decode("utf8", "replace") if resp.body else ""
        if resp.code != 200:
            raise PageError(resp.code, body)
        kid = kernel_id_from_page(body)
        if not kid:
            raise PageError(resp.code, body, "no kernel id in the page")
        cookies = SimpleCookie()
        for c in resp.headers.get_list("Set-Cookie"):
            cookies.load(c)
        if cookies:
            jar = "; ".join(f"{k}={v.value}" for k, v in cookies.items())
            headers["Cookie"] = "; ".join(x for x in (headers.get("Cookie"), jar) if x)
            if "_xsrf" in cookies:
                headers["X-XSRFToken"] = cookies["_xsrf"].value
        base = _base_url(resp.effective_url or url, body)
        self = cls(
            base_url=base, kernel_id=kid, headers=headers, page=body, protocol=protocol, ca_certs=ca_certs
        )
        await self.connect(timeout=min(timeout, 30.0))
        if request_states:
            await self.request_states(timeout=timeout)
        return self

    async def connect(self, timeout: float = 30.0) -> None:
        """Open the kernel websocket (a new connection; models are kept)."""
        from tornado.httpclient import HTTPRequest
        from tornado.websocket import websocket_connect

        parts = urlsplit(self.base_url)
        scheme = "wss" if parts.scheme == "https" else "ws"
        ws_url = f"{scheme}://{parts.netloc}{parts.path}api/kernels/{self.kernel_id}/channels?" + urlencode(
            {"session_id": self.session_id}
        )
        req = HTTPRequest(
            ws_url,
            headers=self.headers,
            connect_timeout=timeout,
            request_timeout=timeout,
            ca_certs=self.ca_certs,
        )
        self.ws = await asyncio.wait_for(
            websocket_connect(
                req, max_message_size=256 * 2**20, subprotocols=[self.protocol] if self.protocol else None
            ),
            timeout,
        )
        self.closed = False
        self._reader = asyncio.ensure_future(self._read())

    async def _read(self) -> None:
        while True:
            frame = await self.ws.read_message()
            if frame is None:
                self.closed = True
                self.close_reason = f"websocket closed ({self.ws.close_code} {self.ws.close_reason})"
                self._event.set()
                return
            try:
                msg = _decode(frame, self.v1)
            except (ValueError, struct.error):
                continue
            self._apply(msg)
            bad = _traceback_in(msg)
            if bad:
                self._tracebacks.append(bad)
            self.received.append(Message(time.monotonic(), msg))
            if len(self.received) > 2 * self.keep:
                extra = len(self.received) - self.keep
                del self.received[:extra]
                self.dropped += extra
            self._event.set()

    def _apply(self, msg: dict) -> None:
        mt = msg.get("header", {}).get("msg_type")
        content = msg.get("content", {})
        if mt == "comm_open" and content.get("target_name") == "jupyter.widget":
            state = dict(content.get("data", {}).get("state", {}))
            self.models[content["comm_id"]] = state
        elif mt == "comm_msg":
            data = content.get("data", {})
            method = data.get("method")
            if method in ("update", "echo_update") and content.get("comm_id") in self.models:
                self.models[content["comm_id"]].update(data.get("state", {}))
            elif method == "update_states":
                for mid, m in data.get("states", {}).items():
                    self.models.setdefault(mid, {}).update(m.get("state", {}))
        elif mt == "comm_close":
            self.models.pop(content.get("comm_id"), None)

    @property
    def v1(self) -> bool:
        """Whether the server accepted the v1 websocket protocol."""
        return self.ws is not None and self.ws.selected_subprotocol == V1

    # ------------------------------------------------------------------ sending
    def _msg(
        self, msg_type: str, content: dict, channel: str = "shell", metadata: dict | None = None
    ) -> dict:
        mid = uuid.uuid4().hex
        return {
            "header": {
                "msg_id": mid,
                "msg_type": msg_type,
                "username": "widget_client",
                "session": self.session_id,
                "date": "",
                "version": PROTOCOL_VERSION,
            },
            "parent_header": {},
            "metadata": metadata or {},
            "content": content,
            "channel": channel,
        }

    async def send(
        self,
        msg_type: str,
        content: dict,
        channel: str = "shell",
        metadata: dict | None = None,
        buffers: list[bytes] | None = None,
    ) -> str:
        """Send one message; returns its ``msg_id``."""
        msg = self._msg(msg_type, content, channel, metadata)
        if self.v1:
            frame: bytes | str = _encode_v1(msg, buffers)
        elif buffers:
            raise ValueError("buffers need the v1 protocol in this client")
        else:
            frame = json.dumps(msg)
        self.last_frame_size = len(frame if isinstance(frame, bytes) else frame.encode("utf8"))
        await self.ws.write_message(frame, binary=isinstance(frame, bytes))
        return msg["header"]["msg_id"]

    async def send_raw(self, text: str | bytes) -> None:
        """Send a frame as is (for tests of malformed input)."""
        await self.ws.write_message(text, binary=isinstance(text, bytes))

    async def request_states(self, timeout: float = 60.0) -> None:
        """Ask the kernel for the state of every widget model (what a page does on load)."""
        comm_id = uuid.uuid4().hex
        await self.send(
            "comm_open",
            {"comm_id": comm_id, "target_name": "jupyter.widget.control", "data": {}},
            metadata={"version": CONTROL_PROTOCOL},
        )
        mid = await self.send("comm_msg", {"comm_id": comm_id, "data": {"method": "request_states"}})
        del mid  # the kernel may parent its answer to the comm_open: match the comm instead
        await self.wait_for(
            lambda m: (
                m.msg_type == "comm_msg"
                and m.content.get("comm_id") == comm_id
                and m.content.get("data", {}).get("method") == "update_states"
            ),
            timeout,
        )

    async def update(
        self, model_id: str, state: dict, buffer_paths: list | None = None, buffers: list[bytes] | None = None
    ) -> str:
        """Send a widget state update to the kernel, as the browser does when a control moves.

        Like the browser's widget model, the local copy takes the new state at once (the
        kernel need not echo it; what it refuses, it sends back corrected)."""
        mid = await self.send(
            "comm_msg",
            {
                "comm_id": model_id,
                "data": {"method": "update", "state": state, "buffer_paths": buffer_paths or []},
            },
            buffers=buffers,
        )
        if isinstance(state, dict) and model_id in self.models and not buffer_paths:
            self.models[model_id].update(state)
        return mid

    async def custom(self, model_id: str, content: dict) -> str:
        """Send a custom widget message, e.g. ``{"event": "click"}`` to a button."""
        return await self.send(
            "comm_msg", {"comm_id": model_id, "data": {"method": "custom", "content": content}}
        )

    # ------------------------------------------------------------------ waiting
    @property
    def count(self) -> int:
        """Number of messages received so far (``since`` of :meth:`wait_for`)."""
        return self.dropped + len(self.received)

    async def wait_for(
        self, pred: Callable[[Message], bool], timeout: float = 10.0, since: int = 0
    ) -> Message:
        """The first message received as number ``since`` or later (see :attr:`count`) with
        ``pred(message)``; waits for it."""
        end = time.monotonic() + timeout
        i = since
        while True:
            while i < self.count:
                m = self.received[max(0, i - self.dropped)]
                i = max(i, self.dropped) + 1
                if pred(m):
                    return m
            if self.closed:
                raise ConnectionError(self.close_reason)
            left = end - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"no matching kernel message within {timeout:g} s")
            self._event.clear()
            try:
                await asyncio.wait_for(self._event.wait(), left)
            except asyncio.TimeoutError:
                pass

    async def wait_idle(self, parent_id: str, timeout: float = 10.0) -> Message:
        """Wait until the kernel reports idle after handling message ``parent_id``."""
        return await self.wait_for(
            lambda m: (
                m.parent_id == parent_id
                and m.msg_type == "status"
                and m.content.get("execution_state") == "idle"
            ),
            timeout,
        )

    async def ping(self, timeout: float = 10.0) -> float:
        """Round trip of a ``kernel_info_request`` [s]: the kernel still answers, and every
        message it sent before (on iopub too) has arrived."""
        t0 = time.monotonic()
        n = self.count
        mid = await self.send("kernel_info_request", {})
        await self.wait_for(
            lambda m: m.parent_id == mid and m.msg_type == "kernel_info_reply", timeout, since=n
        )
        t = time.monotonic() - t0
        await self.wait_for(
            lambda m: (
                m.parent_id == mid and m.msg_type == "status" and m.content.get("execution_state") == "idle"
            ),
            max(1.0, timeout - t),
            since=n,
        )
        return t

    # ------------------------------------------------------------------ models
    def find(self, dom_class: str) -> str:
        """Model id of the widget carrying CSS class ``dom_class`` (``KeyError`` if none)."""
        hits = [mid for mid, s in self.models.items() if dom_class in (s.get("_dom_classes") or ())]
        if not hits:
            raise KeyError(dom_class)
        return hits[0]

    def value(self, dom_class: str) -> Any:
        return self.models[self.find(dom_class)].get("value")

    def readouts(self) -> dict[str, str]:
        """The readouts now shown (``{"mean-speed": "0.0123", ...}``), see :func:`parse_readouts`."""
        return parse_readouts(self.value("saucer-readouts") or "")

    def message(self) -> str:
        """The text of the app's message area (``saucer-message``), tags removed."""
        return _text(self.value("saucer-message") or "")

    def tracebacks(self) -> list[str]:
        """Every received message that carried a Python traceback (there must be none)."""
        return list(self._tracebacks)

    # ------------------------------------------------------------------ closing
    async def close(self, shutdown: bool = True, timeout: float = 15.0) -> None:
        """Close the websocket; with ``shutdown`` ask the server to stop the kernel, as the
        page does when its tab closes."""
        if shutdown:
            from tornado.httpclient import AsyncHTTPClient, HTTPRequest

            h = dict(self.headers)
            h["Content-Type"] = "application/x-www-form-urlencoded"
            xsrf = h.get("X-XSRFToken", "")
            client = AsyncHTTPClient(force_instance=True)
            try:
                await client.fetch(
                    HTTPRequest(
                        f"{self.base_url}voila/api/shutdown/{self.kernel_id}",
                        method="POST",
                        headers=h,
                        body=urlencode({"_xsrf": xsrf}),
                        request_timeout=timeout,
                        ca_certs=self.ca_certs,
                    ),
                    raise_error=False,
                )
            finally:
                client.close()
        if self.ws is not None:
            self.ws.close()
        if self._reader is not None:
            try:
                await asyncio.wait_for(self._reader, 5)
            except (asyncio.TimeoutError, Exception):  # noqa: BLE001
                self._reader.cancel()
        self.closed = True


def _traceback_in(msg: dict) -> str:
    """A short description of the traceback a message carries ("" if none)."""
    mt = msg.get("header", {}).get("msg_type", "")
    c = msg.get("content", {})
    if mt == "error":
        text = "\n".join(c.get("traceback", [])) + c.get("evalue", "")
    elif mt == "stream":
        text = c.get("text", "")
    elif mt in ("display_data", "execute_result", "update_display_data"):
        text = json.dumps(c.get("data", {}))
    elif mt == "comm_msg":
        text = json.dumps(c.get("data", {}).get("state", {}))[:200_000]
    else:
        return ""
    if "Traceback (most recent call last)" in text or ('File "' in text and ", line " in text):
        return f"{mt}: {text[:500]}"
    return ""


class PageError(RuntimeError):
    """The app page did not load (e.g. 503 "server full")."""

    def __init__(self, code: int, body: str, why: str = "") -> None:
        self.code, self.body = code, body
        super().__init__(f"HTTP {code}: {why or _text(body)[:200]}")


def _text(markup: str) -> str:
    return html.unescape(re.sub(r"<[^>]+>", " ", markup)).strip()


def _base_url(url: str, page: str) -> str:
    """Server base URL of a Voila page (``baseUrl`` of its page config)."""
    m = _CONFIG_RE.search(page)
    base = "/"
    if m:
        try:
            base = json.loads(m.group(1)).get("baseUrl") or "/"
        except ValueError:
            pass
    return urljoin(url, base)


_READOUT_RE = re.compile(r'<span class="saucer-([\w-]+)">([^<]*)</span>')


def parse_readouts(markup: str) -> dict[str, str]:
    """``{name: text}`` of the ``saucer-<name>`` spans in the readouts HTML."""
    return {k: html.unescape(v) for k, v in _READOUT_RE.findall(markup)}


def expected_readouts(**params: object) -> dict[str, str]:
    """The readouts the app must show for these parameters: :func:`saucer_edu.state.readout_texts`
    of :func:`saucer_edu.state.evaluate` (the text the dashboard shows, formatted in one place)."""
    from saucer_edu import state as st

    return st.readout_texts(st.evaluate(st.AppState().replace(**params)))


async def _check(url: str, value: float, ca_certs: str | None = None) -> int:
    s = await WidgetSession.open(url, ca_certs=ca_certs)
    try:
        slider = s.find("saucer-phi_hat")
        t0 = time.monotonic()
        want = expected_readouts(phi_hat=value)["mean-speed"]
        n = s.count
        await s.update(slider, {"value": value})
        await s.wait_for(lambda m: s.readouts().get("mean-speed") == want, 30, since=n)
        print(
            f"kernel {s.kernel_id}: φ̂ = {value} gives mean speed {want} "
            f"(as saucer_edu.state.evaluate) in {1000 * (time.monotonic() - t0):.0f} ms"
        )
        return 0
    finally:
        await s.close()


def main(argv: list[str] | None = None) -> int:
    import argparse

    p = argparse.ArgumentParser(description="Check a served saucer app over the widget protocol.")
    p.add_argument("url", help="the app page, e.g. http://127.0.0.1:8866/")
    p.add_argument("--phi-hat", type=float, default=1.2)
    p.add_argument("--ca-certs", help="PEM file of the server certificate's CA (private CAs)")
    a = p.parse_args(argv)
    return asyncio.run(_check(a.url, a.phi_hat, a.ca_certs))


if __name__ == "__main__":
    raise SystemExit(main())
