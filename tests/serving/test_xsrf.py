"""XSRF checking is on for the whole served app (no ``disable_check_xsrf``).

* the app page gives the browser an ``_xsrf`` cookie that its script can read (Voila's
  preheated pages did not, which is why the setting was once switched off);
* the page's unload beacon -- a ``multipart/form-data`` POST carrying the cookie's value as
  the field ``_xsrf``, which is all ``navigator.sendBeacon`` can send -- shuts its kernel down;
* a request that changes something (POST, PUT, PATCH, DELETE) to any endpoint is refused
  without the token, with a wrong one, and from a foreign ``Origin`` even with the right one;
  the kernel it aimed at keeps running and answering;
* in Chromium, a page of another site that posts a form and a ``fetch`` to the shutdown
  endpoint leaves the student's session working; closing the student's tab still gives the
  kernel back (the kernel-hygiene tests of test_faults.py check that for ten tabs at once).
"""

from __future__ import annotations

import http.cookiejar
import urllib.error
import urllib.request
import uuid
from urllib.parse import urlencode

import pytest
from widget_client import WidgetSession, kernel_id_from_page

from conftest import run, type_phi_hat

KERNEL_ID_JS = "JSON.parse(document.getElementById('jupyter-config-data').textContent).kernelId"
EVIL = "http://evil.example"


def _opener() -> tuple[urllib.request.OpenerDirector, http.cookiejar.CookieJar]:
    jar = http.cookiejar.CookieJar()
    return urllib.request.build_opener(urllib.request.HTTPCookieProcessor(jar)), jar


def _multipart(fields: dict[str, str]) -> tuple[bytes, str]:
    """A ``multipart/form-data`` body, as a browser's ``FormData`` beacon sends it."""
    boundary = uuid.uuid4().hex
    body = (
        "".join(
            f'--{boundary}\r\nContent-Disposition: form-data; name="{k}"\r\n\r\n{v}\r\n'
            for k, v in fields.items()
        )
        + f"--{boundary}--\r\n"
    )
    return body.encode(), f"multipart/form-data; boundary={boundary}"


def _status(
    opener, url: str, method: str, body: bytes | None = None, headers: dict[str, str] | None = None
) -> int:
    req = urllib.request.Request(url, data=body, method=method, headers=headers or {})
    try:
        with opener.open(req, timeout=60) as r:
            return r.status
    except urllib.error.HTTPError as e:
        return e.code


def _load_page(url: str):
    opener, jar = _opener()
    with opener.open(url, timeout=90) as r:
        page = r.read().decode("utf8", "replace")
    cookies = {c.name: c for c in jar}
    return opener, cookies, kernel_id_from_page(page)


def test_the_page_sets_a_readable_xsrf_cookie_and_the_beacon_form_shuts_the_kernel_down(app_server):
    opener, cookies, kid = _load_page(app_server.url)
    assert kid and "_xsrf" in cookies, sorted(cookies)
    xsrf = cookies["_xsrf"]
    assert not xsrf.has_nonstandard_attr("HttpOnly"), "the page's script must read the token"
    assert xsrf.path == "/"
    app_server.wait_kernels(lambda n: kid in app_server.kernels(), 30)
    assert kid in app_server.kernels()
    body, ctype = _multipart({"_xsrf": xsrf.value})
    code = _status(
        opener,
        f"{app_server.url}voila/api/shutdown/{kid}",
        "POST",
        body,
        {"Content-Type": ctype, "Origin": app_server.url.rstrip("/")},
    )
    assert code == 204
    app_server.wait_kernels(lambda n: kid not in app_server.kernels(), 30)
    assert kid not in app_server.kernels()


def test_requests_without_the_right_token_or_from_another_origin_are_refused(app_server):
    opener, cookies, kid = _load_page(app_server.url)
    good = cookies["_xsrf"].value
    stranger, _ = _opener()  # a client with none of the student's cookies
    paths = [
        f"voila/api/shutdown/{kid}",
        f"api/kernels/{kid}",
        f"api/kernels/{kid}/channels",
        f"voila/query/{kid}",
        "",
        "login",
        "logout",
        "voila/static/voila.js",
        "voila/api/themes/light",
        "api/kernels",
        "api/sessions",
        "api/contents",
    ]
    own = app_server.url.rstrip("/")
    cases = {  # name: (opener, form fields, headers)
        "no cookie, no token": (stranger, {}, {}),
        "the student's cookies, no token (a forged form)": (opener, {}, {}),
        "a wrong token": (opener, {"_xsrf": "2|00000000|00|0"}, {}),
        "a wrong token header": (opener, {}, {"X-XSRFToken": "nope"}),
        "the right token from another origin": (opener, {"_xsrf": good}, {"Origin": EVIL}),
        "the right token header from another origin": (opener, {}, {"X-XSRFToken": good, "Origin": EVIL}),
    }
    accepted = []
    for path in paths:
        for method in ("POST", "PUT", "PATCH", "DELETE"):
            for name, (op, fields, headers) in cases.items():
                url, h = app_server.url + path, {"Origin": own, **headers}  # same origin unless told
                if method == "DELETE":  # no body: the token, if any, as a query argument
                    body = None
                    url += "?" + urlencode(fields) if fields else ""
                else:
                    body, h["Content-Type"] = _multipart(fields)
                code = _status(op, url, method, body, h)
                if code < 400 or code >= 500:
                    accepted.append(f"{method} /{path} with {name}: HTTP {code}")
                if path.startswith(("voila/api/shutdown", "api/kernels/")) and code not in (403, 404):
                    accepted.append(f"{method} /{path} with {name}: HTTP {code}, not an XSRF refusal")
    assert not accepted, "\n".join(accepted)
    assert kid in app_server.kernels(), "a refused request shut the kernel down"
    log = app_server.log_text()
    assert "XSRF cookie does not match" in log or "'_xsrf' argument missing" in log
    assert "Blocking Cross Origin API request" in log

    async def still_works():  # the session the requests aimed at: alive and correct
        s = await WidgetSession.open(app_server.url)
        try:
            await s.ping(30)
        finally:
            await s.close()

    run(still_works(), 120)
    # and the page's own kernel is shut down by a proper beacon
    body, ctype = _multipart({"_xsrf": good})
    assert (
        _status(
            opener,
            f"{app_server.url}voila/api/shutdown/{kid}",
            "POST",
            body,
            {"Content-Type": ctype, "Origin": own},
        )
        == 204
    )


@pytest.mark.browser
def test_another_site_cannot_end_a_students_session_but_closing_the_tab_does(app_server, browser):
    ctx = browser.new_context(viewport={"width": 1200, "height": 900})
    allowed = ("http://127.0.0.1:", "ws://127.0.0.1:", "data:", "blob:", EVIL)
    ctx.route(lambda url: not url.startswith(allowed), lambda route: route.abort())
    ctx.set_default_timeout(60_000)
    try:
        app = ctx.new_page()
        app.goto(app_server.url)
        app.wait_for_selector(".saucer-mean-speed", timeout=90_000)
        kid = app.evaluate(KERNEL_ID_JS)
        target = f"{app_server.url}voila/api/shutdown/{kid}"
        attack = f"""<!doctype html><html><body>
<form id="f" method="POST" action="{target}" target="sink"><input name="_xsrf" value=""></form>
<iframe name="sink"></iframe>
<script>
  const fd = new FormData(); fd.append("_xsrf", "guess");
  fetch("{target}", {{method: "POST", mode: "no-cors", credentials: "include", body: fd}})
    .catch(() => null).finally(() => {{
      navigator.sendBeacon("{target}", fd);
      document.getElementById("f").submit();
      setTimeout(() => {{ document.title = "done"; }}, 1500);
    }});
</script></body></html>"""
        ctx.route(f"{EVIL}/**", lambda r: r.fulfill(status=200, content_type="text/html", body=attack))
        evil = ctx.new_page()
        evil.goto(f"{EVIL}/prize.html")
        evil.wait_for_function("document.title === 'done'", timeout=30_000)
        evil.close()
        assert kid in app_server.kernels(), "a page of another site shut the student's kernel down"
        type_phi_hat(app, 1.7)  # the session still works
        assert not app.locator(".saucer-connection-lost").is_visible()
        app.close(run_before_unload=True)  # the page's own beacon carries the token
        app_server.wait_kernels(lambda n: kid not in app_server.kernels(), 30)
        assert kid not in app_server.kernels(), "closing the tab did not give the kernel back"
    finally:
        ctx.close()
