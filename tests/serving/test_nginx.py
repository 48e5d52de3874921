"""The reverse proxy of docs/deploy.md: nginx with TLS, compression and websockets in front of
the app, with the guide's own configuration.

The ``nginx`` block is read from docs/deploy.md, so the guide and this test cannot drift
apart; only what a test machine must change is replaced (ports on 127.0.0.1, the host name
``localhost``, a throw-away certificate instead of Let's Encrypt's, Voila's port). Needs the
Debian packages ``nginx`` and ``openssl``; without them the test is skipped -- unless ``CI`` is
set, where it fails.
"""

from __future__ import annotations

import contextlib
import gzip
import http.client
import os
import re
import shutil
import socket
import ssl
import subprocess
import time
from pathlib import Path

import pytest
from widget_client import WidgetSession, expected_readouts

from conftest import OUTPUT, ROOT, run, serve, type_phi_hat, unavailable
from saucer_edu.serving.launch import free_port

GUIDE = ROOT / "docs" / "deploy.md"


def guide_nginx_config() -> str:
    """The ``nginx`` code block of docs/deploy.md."""
    m = re.search(r"```nginx\n(.*?)```", GUIDE.read_text(), re.S)
    assert m, "docs/deploy.md has no nginx block"
    return m.group(1)


def _replace(text: str, old: str, new: str, count: int) -> str:
    assert text.count(old) == count, f"docs/deploy.md nginx block: expected {count}× {old!r}"
    return text.replace(old, new)


@pytest.fixture(scope="module")
def proxied(tmp_path_factory):
    nginx = shutil.which("nginx") or ("/usr/sbin/nginx" if Path("/usr/sbin/nginx").exists() else None)
    if nginx is None:
        unavailable("nginx is not installed (Debian package 'nginx')")
    openssl = shutil.which("openssl")
    if openssl is None:
        unavailable("openssl is not installed (Debian package 'openssl')")
    d = tmp_path_factory.mktemp("nginx")
    d.chmod(0o755)  # nginx's workers (another user when started as root) use its temp folders
    cert, key = d / "cert.pem", d / "key.pem"
    subprocess.run(
        [
            openssl,
            "req",
            "-x509",
            "-newkey",
            "rsa:2048",
            "-nodes",
            "-days",
            "2",
            "-keyout",
            str(key),
            "-out",
            str(cert),
            "-subj",
            "/CN=localhost",
            "-addext",
            "subjectAltName=DNS:localhost,IP:127.0.0.1",
        ],
        check=True,
        capture_output=True,
        timeout=60,
    )
    key.chmod(0o644)
    with serve(name="voila-behind-nginx") as server:
        http_port, https_port = free_port(), free_port()
        site = guide_nginx_config()
        site = _replace(site, "listen 80;", f"listen 127.0.0.1:{http_port};", 1)
        site = _replace(site, "listen 443 ssl;", f"listen 127.0.0.1:{https_port} ssl;", 1)
        site = _replace(site, "server_name saucer.example.edu;", "server_name localhost;", 2)
        site = _replace(site, "/etc/letsencrypt/live/saucer.example.edu/fullchain.pem", str(cert), 1)
        site = _replace(site, "/etc/letsencrypt/live/saucer.example.edu/privkey.pem", str(key), 1)
        site = _replace(site, "http://127.0.0.1:8866", f"http://127.0.0.1:{server.port}", 3)
        (d / "site.conf").write_text(site)
        temp = "".join(
            f"    {k}_temp_path {d / k};\n" for k in ("client_body", "proxy", "fastcgi", "uwsgi", "scgi")
        )
        (d / "nginx.conf").write_text(
            ("user root;\n" if os.geteuid() == 0 else "")
            + f"daemon off;\nworker_processes 1;\npid {d / 'nginx.pid'};\n"
            f"error_log {d / 'error.log'} info;\nevents {{ worker_connections 512; }}\n"
            f"http {{\n    access_log {d / 'access.log'};\n{temp}    include {d / 'site.conf'};\n}}\n"
        )
        OUTPUT.mkdir(exist_ok=True)
        log = open(OUTPUT / "nginx.log", "w")  # noqa: SIM115 - closed below
        proc = subprocess.Popen(
            [nginx, "-p", str(d), "-c", str(d / "nginx.conf")], stdout=log, stderr=subprocess.STDOUT
        )
        try:
            end = time.monotonic() + 20
            while True:
                with contextlib.suppress(OSError), socket.create_connection(("127.0.0.1", https_port), 1):
                    break
                if proc.poll() is not None or time.monotonic() > end:
                    err = (d / "error.log").read_text() if (d / "error.log").exists() else ""
                    pytest.fail(f"nginx did not start: {(OUTPUT / 'nginx.log').read_text()}\n{err}")
                time.sleep(0.1)
            yield {
                "https": https_port,
                "http": http_port,
                "cert": str(cert),
                "server": server,
                "url": f"https://localhost:{https_port}/",
            }
        finally:
            proc.terminate()
            try:
                proc.wait(15)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(5)
            log.close()
            with contextlib.suppress(OSError):
                shutil.copy(d / "error.log", OUTPUT / "nginx-error.log")


def _https(proxied, path: str, headers: dict[str, str] | None = None) -> http.client.HTTPResponse:
    ctx = ssl.create_default_context(cafile=proxied["cert"])  # checks the name and the chain
    conn = http.client.HTTPSConnection("localhost", proxied["https"], context=ctx, timeout=30)
    conn.request("GET", path, headers=headers or {})
    return conn.getresponse()


def test_plain_http_is_redirected_to_https(proxied):
    conn = http.client.HTTPConnection("127.0.0.1", proxied["http"], timeout=30)
    conn.request("GET", "/voila/render/x?phi_hat=1", headers={"Host": "localhost"})
    r = conn.getresponse()
    assert r.status == 301
    assert r.getheader("Location") == "https://localhost/voila/render/x?phi_hat=1"


def test_the_page_and_its_scripts_come_compressed_over_tls_and_scripts_are_cached(proxied):
    page = _https(proxied, "/", {"Accept-Encoding": "gzip"})
    body = page.read()
    assert page.status == 200 and page.getheader("Content-Encoding") == "gzip", page.getheaders()
    assert b"saucer" in gzip.decompress(body)  # the app's page, through the proxy
    js = _https(proxied, "/voila/static/voila.js", {"Accept-Encoding": "gzip"})
    raw = js.read()
    assert js.status == 200 and js.getheader("Content-Encoding") == "gzip", js.getheaders()
    assert js.getheader("Cache-Control") == "max-age=3600", js.getheaders()
    plain = _https(proxied, "/voila/static/voila.js").read()
    print(f"\nvoila.js through nginx: {len(plain)} B plain, {len(raw)} B gzip")
    assert len(raw) < 0.5 * len(plain)


def test_a_session_works_through_the_proxy_over_the_widget_protocol(proxied):
    async def go():
        s = await WidgetSession.open(proxied["url"], ca_certs=proxied["cert"])
        try:
            want = expected_readouts(phi_hat=1.3)
            n = s.count
            await s.update(s.find("saucer-phi_hat"), {"value": 1.3})
            await s.wait_for(lambda m: s.readouts().get("mean-speed") == want["mean-speed"], 30, since=n)
            return s.readouts(), s.tracebacks()
        finally:
            await s.close()

    readouts, tracebacks = run(go(), 120)
    want = expected_readouts(phi_hat=1.3)
    assert {k: readouts.get(k) for k in want} == want
    assert not tracebacks


@pytest.mark.browser
def test_a_student_uses_the_app_through_the_proxy_in_chromium(proxied, browser):
    ctx = browser.new_context(ignore_https_errors=True, viewport={"width": 1200, "height": 900})
    ctx.route(
        lambda url: (
            not url.startswith((proxied["url"], f"wss://localhost:{proxied['https']}/", "data:", "blob:"))
        ),
        lambda route: route.abort(),
    )
    try:
        page = ctx.new_page()
        errors: list[str] = []
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.goto(proxied["url"] + "?phi_hat=1.1")
        want = expected_readouts(phi_hat=1.1)["mean-speed"]
        page.wait_for_function(
            f"document.querySelector('.saucer-mean-speed')?.textContent === '{want}'", timeout=90_000
        )
        type_phi_hat(page, 2.2)
        page.screenshot(path=str(OUTPUT / "behind_nginx.png"))
        assert not errors, errors
        assert "Traceback" not in page.content()
    finally:
        ctx.close()


def test_over_tls_the_cookies_are_secure_and_strict_transport_security_is_sent(proxied):
    """Issue 19, finding 8: behind the guide's nginx every cookie of the app is ``Secure`` with a
    ``SameSite`` attribute, the answers carry HSTS, and ``/logout`` is no HTTP 500."""
    page = _https(proxied, "/")
    page.read()
    assert page.status == 200
    assert page.getheader("Strict-Transport-Security", "").startswith("max-age="), page.getheaders()
    cookies = [v for k, v in page.getheaders() if k.lower() == "set-cookie"]
    names = {c.split("=", 1)[0] for c in cookies}
    assert {"_xsrf", "saucer_session"} <= names, cookies
    for c in cookies:
        attrs = {a.strip().split("=")[0].lower() for a in c.split(";")[1:]}
        assert {"secure", "samesite"} <= attrs, c
    assert any("httponly" in c.lower() for c in cookies if c.startswith("saucer_session=")), cookies
    logout = _https(proxied, "/logout")
    logout.read()
    assert logout.status in (302, 303), (logout.status, logout.getheaders())


def test_the_voila_query_route_is_closed_at_the_proxy(proxied):
    """Issue 19, finding 1: nginx answers ``voila/query/`` itself (only the server's own
    kernels use it, on 127.0.0.1)."""
    r = _https(
        proxied,
        "/voila/query/00000000-0000-0000-0000-000000000000",
        {"Upgrade": "websocket", "Connection": "Upgrade"},
    )
    r.read()
    assert r.status == 404
