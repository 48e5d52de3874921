"""Untrusted input over the kernel websocket: a client that speaks the widget protocol itself.

A page gives the client a kernel; the client then sends what no slider would: values out of
range, NaN and infinities (as JSON null or strings), wrong types, megabyte strings, malformed
messages and frames, floods. The kernel must refuse each bad value with a visible message in
``saucer-message``, keep the last good state (controls and readouts), keep answering, and
never send a traceback. Every wait is bounded.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import struct
import time
import urllib.request
from pathlib import Path

from widget_client import WidgetSession, _encode_v1, expected_readouts

from conftest import run
from saucer_edu import app as st_app
from saucer_edu.dashboards.exports import MIN_INTERVAL

#: the largest frame the server takes from a browser (``websocket_max_message_size`` of the
#: shipped settings); a larger one closes the websocket with 1009 before the kernel sees it
MAX_MESSAGE = st_app.settings()["Voila"]["tornado_settings"]["websocket_max_message_size"]
#: the longest string that fits in an update frame with room to spare (~60 KB)
BIG = "x" * (MAX_MESSAGE - 4096)
BAD_SLIDER = [99.0, -1e9, None, "NaN", "inf", "-Infinity", "1e400", [1, 2], {"a": 1}, True, BIG]
BAD_TEXT = [BIG, "nan", "inf", "1e308", "", "1,5", "2**10", "__import__('os')", None, 12]
BAD_INDEX = [99, -1, None, "zigzag", 2.5, BIG]


async def _message_after(s: WidgetSession, send, timeout: float = 30.0) -> str:
    """Send (``await send()``) and return the app's next non-empty message ("" if none
    arrived within ``timeout`` [s]; the wait ends as soon as one does)."""
    mid = s.find("saucer-message")
    n = s.count
    await send()
    try:
        await s.wait_for(
            lambda m: (
                m.msg_type == "comm_msg"
                and m.content.get("comm_id") == mid
                and m.content["data"].get("state", {}).get("value")
            ),
            timeout,
            since=n,
        )
    except TimeoutError:
        pass
    await s.ping()
    return s.message()


async def _good(s: WidgetSession, value: float) -> dict[str, str]:
    """Make a valid change (clears the message); returns the readouts now shown."""
    readouts = s.find("saucer-readouts")
    n = s.count
    await s.update(s.find("saucer-phi_hat"), {"value": value})
    await s.wait_for(
        lambda m: (
            m.msg_type == "comm_msg"
            and m.content.get("comm_id") == readouts
            and "value" in m.content["data"].get("state", {})
        ),
        15,
        since=n,
    )
    await s.ping()
    assert s.message() == "", s.message()
    got = s.readouts()
    assert got["mean-speed"] == expected_readouts(phi_hat=value)["mean-speed"]
    return got


def test_bad_values_are_refused_with_a_message_and_the_last_good_state_kept(app_server):
    async def go():
        s = await WidgetSession.open(app_server.url)
        problems: list[str] = []
        try:
            slider = s.find("saucer-phi_hat")  # its number box types through it
            tabs = s.find("saucer-fourier")
            await s.update(tabs, {"selected_index": 1})  # the bₙ tab: its controls are built now
            end = time.monotonic() + 10
            while not any("saucer-b1" in (m.get("_dom_classes") or ()) for m in s.models.values()):
                assert time.monotonic() < end, "the bₙ tab did not get its controls"
                await asyncio.sleep(0.05)
            cases = [("slider", slider, {"value": v}) for v in BAD_SLIDER]
            cases += [("text", slider, {"text": v}) for v in BAD_TEXT]  # typed into the box
            cases += [("gait", s.find("saucer-gait"), {"index": v}) for v in BAD_INDEX]
            cases += [("k", s.find("saucer-k"), {"index": v}) for v in BAD_INDEX]
            cases += [("Fourier tabs", tabs, {"selected_index": v}) for v in (7, -3, "b", BIG)]
            cases += [("Fourier b1", s.find("saucer-b1"), {"text": v}) for v in ("1e9", "nan", BIG)]
            cases += [("box", slider, {"box_class": "x"}), ("box", slider, {"box_label": "x"})]
            cases += [("state not a dict", slider, "value"), ("state a list", slider, [1, 2])]
            cases += [
                ("view", s.find("saucer-view-widget"), {"speed": "NaN"}),
                ("view", s.find("saucer-view-widget"), {"semi_axes": [-1, 1e400]}),
            ]
            for i, (what, model, state) in enumerate(cases):
                good_value = 1.0 + 0.1 * (i % 2)
                before = await _good(s, good_value)
                msg = await _message_after(s, lambda m=model, st=state: s.update(m, st))
                shown = repr(state)[:40]
                if not msg.startswith("⚠"):
                    problems.append(f"{what} {shown}: no message ({msg!r})")
                if "Traceback" in msg or len(msg) > 400:
                    problems.append(f"{what} {shown}: message too technical ({msg[:80]!r})")
                if s.readouts() != before:
                    problems.append(f"{what} {shown}: readouts changed")
                if abs(float(s.value("saucer-phi_hat")) - good_value) > 1e-12:
                    problems.append(f"{what} {shown}: slider left at {s.value('saucer-phi_hat')!r}")
                if s.models[s.find("saucer-gait")].get("index") != 0:
                    problems.append(f"{what} {shown}: gait changed")
            problems += s.tracebacks()
        finally:
            await s.close()
        return problems

    problems = run(go(), 300)
    assert not problems, "\n".join(problems)


def test_a_flood_of_updates_leaves_a_working_kernel_with_the_final_state(app_server):
    async def go():
        s = await WidgetSession.open(app_server.url)
        try:
            slider = s.find("saucer-phi_hat")
            t0 = time.monotonic()
            for i in range(500):  # as fast as the socket takes them
                await s.update(slider, {"value": round(-4 + 8 * (i % 97) / 97, 2)})
            await s.update(slider, {"value": 2.5})
            ping = await s.ping(60)
            settled = time.monotonic() - t0
            want = expected_readouts(phi_hat=2.5)
            readouts = s.find("saucer-readouts")
            await s.wait_for(lambda m: s.readouts()["mean-speed"] == want["mean-speed"], 30)
            del readouts
            assert s.message() == ""
            # a flood of bad values: refused, a message, the state of before kept
            before = s.readouts()
            for i in range(500):
                await s.update(slider, {"value": None if i % 2 else "NaN"})
            await s.ping(60)
            assert s.message().startswith("⚠")
            await s.request_states()  # the kernel's own state, as a reloaded page would get it
            assert s.readouts() == before
            assert float(s.value("saucer-phi_hat")) == 2.5
            assert not s.tracebacks()
            print(
                f"\n500 updates: kernel answered {settled:.2f} s after the first (ping {ping * 1000:.0f} ms)"
            )
        finally:
            await s.close()

    run(go(), 180)


def _update_frame_size(s: WidgetSession, model: str, state: dict) -> int:
    """Size [B] of the frame :meth:`WidgetSession.update` sends for ``state`` (the ids in it
    are of fixed length, so a later frame of the same state has the same size)."""
    data = {"method": "update", "state": state, "buffer_paths": []}
    msg = s._msg("comm_msg", {"comm_id": model, "data": data})
    return len(_encode_v1(msg) if s.v1 else json.dumps(msg).encode("utf8"))


def test_a_frame_just_over_the_size_limit_closes_the_websocket_one_just_under_is_refused_by_the_app(
    app_server,
):
    """``websocket_max_message_size`` is what the app needs with a margin (the page sends at
    most 420 B; the limit is 64 KiB): a text typed into the φ̂ box whose frame is 64 B under the
    limit reaches the kernel, which refuses it with a message; one 64 B over closes the
    websocket with 1009 (message too big) before the kernel sees it, and the session goes on
    over a new websocket with its state as before."""

    async def go():
        s = await WidgetSession.open(app_server.url)
        try:
            slider = s.find("saucer-phi_hat")
            before = await _good(s, 1.4)
            out = {}
            for name, target in (("under", MAX_MESSAGE - 64), ("over", MAX_MESSAGE + 64)):
                pad = target - _update_frame_size(s, slider, {"text": ""})
                state = {"text": "1" * pad}
                assert _update_frame_size(s, slider, state) == target
                if name == "under":
                    out[name] = await _message_after(s, lambda st=state: s.update(slider, st))
                    out["open after under"] = not s.closed
                    continue
                await s.update(slider, state)
                assert s.last_frame_size == target
                with contextlib.suppress(ConnectionError):  # the close: no message matches
                    await s.wait_for(lambda m: False, 60)
                out[name] = s.ws.close_code
            await s.connect()  # as the page's reconnection does
            await s.request_states()
            out["readouts kept"] = s.readouts() == before
            out["slider kept"] = float(s.value("saucer-phi_hat")) == 1.4
            await _good(s, 1.6)
            out["tracebacks"] = s.tracebacks()
            return out
        finally:
            await s.close()

    out = run(go(), 240)
    assert MAX_MESSAGE == 64 * 2**10
    assert out["under"].startswith("⚠") and out["open after under"], out
    assert out["over"] == 1009, out
    assert out["readouts kept"] and out["slider kept"] and not out["tracebacks"], out


def _server_answers(url: str, timeout: float = 5.0) -> bool:
    try:
        with urllib.request.urlopen(url + "voila/static/voila.js", timeout=timeout) as r:
            return r.status == 200
    except OSError:
        return False


def test_protocol_abuse_does_not_run_code_or_stall_the_server(app_server, tmp_path: Path):
    marker = tmp_path / "executed"

    async def go():
        s = await WidgetSession.open(app_server.url)
        try:
            # code execution is not among the allowed message types: ignored
            code = f"open({str(marker)!r}, 'w').write('x')"
            for mt in ("execute_request", "inspect_request", "complete_request", "history_request"):
                await s.send(
                    mt,
                    {
                        "code": code,
                        "silent": False,
                        "store_history": False,
                        "user_expressions": {},
                        "allow_stdin": False,
                        "cursor_pos": 0,
                        "hist_access_type": "tail",
                        "n": 1,
                    },
                )
            # unknown comms, bad buffer paths, custom messages to non-buttons
            await s.update("no-such-model", {"value": 1})
            await s.update(s.find("saucer-phi_hat"), {"value": 1.5}, buffer_paths=[["value", 7, "x"]])
            await s.custom(s.find("saucer-readouts"), {"event": "click"})
            # malformed binary frames: absurd offset tables, offsets outside the frame, noise
            for frame in (
                struct.pack("<Q", 2**60) + b"\0" * 64,
                struct.pack("<QQQQ", 3, 32, 999, 9999),
                bytes(range(256)) * 64,
                b"\xff" * 7,
            ):
                await s.send_raw(frame)
            for _ in range(3):
                assert await asyncio.to_thread(_server_answers, app_server.url), "server stalled"
            await s.ping(15)  # the kernel has handled everything sent before (one shell queue)
            assert not marker.exists(), "code sent by a client was executed"
            assert not any(
                m.msg_type
                in ("execute_reply", "execute_input", "inspect_reply", "complete_reply", "history_reply")
                for m in s.received
            )
            await _good(s, 1.3)
            assert not s.tracebacks()
        finally:
            await s.close()

    run(go(), 120)


def test_legacy_protocol_client_gets_binary_messages_without_stalling_the_server(app_server):
    """Voila's handler parses binary frames as v1 even for legacy clients: without the guard in
    ``GuardedWebsocketConnection`` the first view update (a binary message) hangs the server."""

    async def go():
        s = await WidgetSession.open(app_server.url, protocol="")
        try:
            assert not s.v1
            await _good(s, 0.7)
            assert any(m.msg["buffers"] for m in s.received), "no binary message arrived"
            assert await asyncio.to_thread(_server_answers, app_server.url)
            # malformed legacy binary frames and text frames
            for frame in (
                struct.pack("!I", 2**31) + b"\0" * 16,
                b"\0\0\0\x02\0\0\0\x0c\xff\xff\xff\xff",
                "not json",
                json.dumps([1, 2]),
                json.dumps({"channel": "nope"}),
            ):
                await s.send_raw(frame)
            assert await asyncio.to_thread(_server_answers, app_server.url), "server stalled"
        finally:
            await s.close()

    run(go(), 120)


# ---- issue 13: only what a control can send ---------------------------------------------------
#: what each control of the app sends (``_model_name`` -> trait); every other trait is refused
CONTROL_SENDS = {
    "FloatSliderModel": "value",
    "TextModel": "value",
    "ToggleButtonsModel": "index",
    "DropdownModel": "index",
    "CheckboxModel": "value",
    "ToggleButtonModel": "value",
    "TabModel": "selected_index",
}


def _forged(value: object) -> object:
    if isinstance(value, bool):
        return not value
    if isinstance(value, int | float):
        return 1e6
    if isinstance(value, str):  # (a long one, the view's code, cut: the frame must fit the limit)
        return value[:1000] + "<img src=x onerror=alert(1)>"
    if isinstance(value, list):
        return ["forged"]
    return "forged"


def _comparable(models: dict) -> dict:
    return {
        mid: {k: (bytes(v) if isinstance(v, bytes | memoryview) else v) for k, v in st.items()}
        for mid, st in models.items()
    }


def test_the_seven_findings_of_issue_13_are_refused_in_the_served_app(app_server):
    """Each finding of the review, reproduced over the widget protocol: refused with a message,
    the kernel keeps the last good state (asked for again, as a reloaded page would)."""

    async def go():
        s = await WidgetSession.open(app_server.url)
        problems: list[str] = []
        try:
            slider, view, readouts = (
                s.find("saucer-phi_hat"),
                s.find("saucer-view-widget"),
                s.find("saucer-readouts"),
            )
            before = await _good(s, 1.1)
            kept = _comparable({m: s.models[m] for m in (slider, view, readouts)})
            cases = [
                ("1 numeric string", slider, {"value": "0." + "1" * (MAX_MESSAGE - 4096)}),
                ("2 view _esm", view, {"_esm": "export default {render(){alert(1)}}"}),
                ("3 readouts", readouts, {"value": "<img src=x onerror=alert(1)>"}),
                ("4 view data", view, {"n_samples": 3, "fields": ["t"]}),
                ("5 slider min", slider, {"min": -1e308}),
                ("5 slider max", slider, {"max": 1e308}),
                ("6 slider step", slider, {"step": 1e6}),
            ]
            for what, model, state in cases:
                msg = await _message_after(s, lambda m=model, st=state: s.update(m, st))
                if not msg.startswith("⚠"):
                    problems.append(f"{what}: no message ({msg[:60]!r})")
            await s.request_states()
            now = _comparable({m: s.models[m] for m in (slider, view, readouts)})
            for mid in now:
                # the slider's box text: a browser writes a move into it and sends it, this
                # client does not (the kernel records it and sends it with the whole state)
                for k in (set(kept[mid]) | set(now[mid])) - ({"text"} if mid == slider else set()):
                    if kept[mid].get(k) != now[mid].get(k):
                        problems.append(f"{s.models[mid].get('_model_name')}.{k} changed")
            if s.readouts() != before:
                problems.append("readouts changed")
            await _good(s, 0.88)  # 6: valid moves were silently ignored after a forged step
            problems += s.tracebacks()
        finally:
            await s.close()
        return problems

    problems = run(go(), 240)
    assert not problems, "\n".join(problems)


def test_every_model_and_trait_of_the_served_app_is_refused_but_what_its_control_sends(app_server):
    """Every model the kernel announced, every trait of its state: a forged value for each
    (all sent at once), then the kernel's states are fetched again and must be as before."""

    async def go():
        s = await WidgetSession.open(app_server.url)
        try:
            await s.update(s.find("saucer-fourier"), {"selected_index": 1})  # build the bₙ tab too
            await _good(s, 1.2)
            await s.request_states()
            before = _comparable(s.models)
            shown = s.readouts()
            message = s.find("saucer-message")
            sent = 0
            t0 = time.monotonic()
            for mid, state in list(s.models.items()):
                allowed = CONTROL_SENDS.get(state.get("_model_name"))
                for k, v in state.items():
                    if k != allowed:
                        await s.update(mid, {k: _forged(v)})
                        sent += 1
                        if sent % 200 == 0:  # let the kernel keep up (a page would be slower)
                            await s.ping(120)
            await s.ping(120)
            print(f"\n{sent} forged changes to {len(before)} models handled in {time.monotonic() - t0:.1f} s")
            await s.request_states()
            after = _comparable(s.models)
            changed = [
                f"{before[m].get('_model_name')}.{k}"
                for m in before
                for k in before[m]
                if after.get(m, {}).get(k) != before[m][k] and m != message
            ]
            return sent, changed, s.readouts() == shown, s.message(), s.tracebacks(), len(before)
        finally:
            await s.close()

    sent, changed, same_readouts, message, tracebacks, n_models = run(go(), 400)
    assert n_models > 100 and sent > 1000  # the whole app, not a sample
    assert not changed, changed[:30]
    assert same_readouts and message.startswith("⚠") and not tracebacks


def _busy_neighbour(url: str, stop: asyncio.Event, answered: list[int]):
    async def go():
        s = await WidgetSession.open(url)
        try:
            slider, i = s.find("saucer-phi_hat"), 0
            while not stop.is_set():
                await s.update(slider, {"value": round(-4 + 8 * (i % 97) / 97, 2)})
                i += 1
                if i % 20 == 0:
                    await s.ping(60)
                    answered.append(i)  # its kernel has answered 20 more changes
        finally:
            await s.close()

    return go()


def test_ten_gif_clicks_in_a_fifth_of_a_second_with_busy_neighbours_make_at_most_two(app_server):
    async def go():
        stop = asyncio.Event()
        s = await WidgetSession.open(app_server.url)
        answered: list[int] = []
        neighbours = [
            asyncio.ensure_future(_busy_neighbour(app_server.url, stop, answered)) for _ in range(3)
        ]
        try:
            end = time.monotonic() + 180
            while len(answered) < 3 and time.monotonic() < end:  # the neighbours are busy now
                await asyncio.sleep(0.05)  # polling interval of that condition
            assert len(answered) >= 3, "the neighbours' kernels did not answer"
            gif, csv = s.find("saucer-export-gif"), s.find("saucer-export-csv")
            exports = s.find("saucer-exports")
            n = s.count
            t0 = time.monotonic()
            for _ in range(10):
                await s.custom(gif, {"event": "click"})
                await asyncio.sleep(0.02)
            spread = time.monotonic() - t0
            await s.ping(60)  # every click has been handled (one shell queue): admitted or dropped
            message = s.message()

            # Then the kernel is asked, by a condition and not by a time, whether a GIF is still
            # being made: a CSV click is dropped while an export is in flight and admitted once
            # none is (one export at a time per app). The admitted CSV click's "making" text
            # is sent after every GIF link (each link goes out before its export ends), so the
            # GIF links received before it are all the files the ten clicks made.
            def exports_texts(since: int) -> list[tuple[int, str]]:
                """(message number, text) of every change of the exports area since ``since``."""
                return [
                    (k, m.content["data"].get("state", {}).get("value", ""))
                    for k in range(max(since, s.dropped), s.count)
                    if (m := s.received[k - s.dropped]).msg_type == "comm_msg"
                    and m.content.get("comm_id") == exports
                    and "value" in m.content["data"].get("state", {})
                ]

            n_probe = s.count
            csv_started = None
            end = time.monotonic() + 180
            while csv_started is None:
                assert time.monotonic() < end, "an export was still being made after 180 s"
                await s.custom(csv, {"event": "click"})
                await s.ping(60)
                csv_started = next(
                    (k for k, v in exports_texts(n_probe) if "saucer_trajectory.csv" in v), None
                )
                if csv_started is None:
                    await asyncio.sleep(MIN_INTERVAL)  # polling interval of that condition
            made = sum("saucer-download-gif" in v for k, v in exports_texts(n) if k < csv_started)
            return spread, made, message, s.tracebacks()
        finally:
            stop.set()
            await asyncio.gather(*neighbours, return_exceptions=True)
            await s.close()

    spread, made, message, tracebacks = run(go(), 300)
    # one export at a time and one per MIN_INTERVAL from a click's arrival: however slowly a
    # loaded machine sent the ten clicks, no more files than that (2 when they came at once)
    assert 1 <= made <= 2 + int(spread // MIN_INTERVAL), (made, spread)
    assert "dropped" in message and not tracebacks
