"""Widget tests: set control values in code, compare every readout with saucer_edu.core."""

from __future__ import annotations

import numpy as np
import pytest
from dashboard_support import check_against_core, numbers, readout, typed

import saucer_edu as se
from saucer_edu import state as st
from saucer_edu.dashboards import Dashboard
from saucer_edu.widgets.view import FIELDS
from widget_support import from_browser


def test_defaults(dash):
    check_against_core(dash)
    assert dash.message.value == ""


@pytest.mark.parametrize(
    "name,value",
    [
        ("phi_hat", 1.2),
        ("psi", -0.7),
        ("lambda1", 0.4),
        ("lambda2", 0.05),
        ("omega", 3.0),
        ("b1", 0.4),
        ("a2", 0.8),
        ("b3", -0.5),
    ],
)
def test_slider_changes_readouts(dash, name, value):
    dash.param_controls[name].slider.value = value
    assert (
        getattr(dash.state, name[0])[int(name[1]) - 1] == value
        if len(name) == 2
        else getattr(dash.state, name) == value
    )
    check_against_core(dash)


def test_all_zero_fourier_coefficients_message(dash):
    dash.param_controls["b1"].slider.value = 0.0
    assert "do" in dash.message.value and "not move" in dash.message.value
    dash.param_controls["b2"].slider.value = 0.5
    assert dash.message.value == ""
    check_against_core(dash)


@pytest.mark.parametrize("name", st.preset_names())
def test_each_preset(dash, name):
    dash.apply_preset(name)
    assert dash.state.preset == name
    check_against_core(dash)
    p = se.examples.presets()[name]
    np.testing.assert_allclose(
        dash.summary.mean_velocity, p.gait.mean_velocity(p.robot, p.omega), rtol=1e-9, atol=1e-15
    )
    assert p.title.split(":")[0] in dash.caption.value


@pytest.mark.parametrize("gait", ["tumbling", "smooth"])
def test_gait_switch(dash, gait):
    dash.gait_mode.value = gait
    assert dash.state.gait == gait
    check_against_core(dash)


@pytest.mark.parametrize("mode", ["ellipse", "physical"])
def test_robot_modes(dash, mode):
    dash.robot_mode.value = mode
    check_against_core(dash)


def test_query_string_roundtrip():
    q = "gait=zigzag&lambda1=0.3&lambda2=0.1&psi=0.3&phi_hat=1.84&b1=1"
    d = Dashboard(query=q, plots=False)
    assert (d.state.lambda1, d.state.lambda2, d.state.psi, d.state.phi_hat) == (0.3, 0.1, 0.3, 1.84)
    check_against_core(d)
    d2 = Dashboard(query=d.state.to_query(), plots=False)
    assert d2.state == d.state
    d3 = Dashboard(query="preset=ex3-smooth", plots=False)
    assert d3.state.gait == "smooth"


def test_bad_query_shows_message():
    d = Dashboard(query="phi_hat=banana", plots=False)
    assert "Link not applied" in d.message.value
    check_against_core(d)


def test_plots_panel_opens_on_request():
    d = Dashboard()
    assert d.charts_box.children == (d.charts_toggle,) and not d.charts_view.packed()[1]
    d.charts_toggle.value = True  # the student opens the panel: its arrays are sent at once
    assert d.charts_view in d.charts_box.children
    assert list(d.charts_view.charts()) == ["speed", "energy-split", "sigma", "energy-budget"]
    d.set(gait="tumbling")
    assert list(d.charts_view.charts())[0] == "path"  # no phi_hat sweep for tumbling
    d.set(gait="zigzag")  # outside a kernel the plots follow at once
    assert list(d.charts_view.charts())[0] == "speed"
    d.charts_toggle.value = False
    assert d.charts_box.children == (d.charts_toggle,)
    assert Dashboard(plots=True).charts_view.packed()[1]


@pytest.mark.slow  # a subprocess
def test_a_session_with_every_panel_open_imports_neither_matplotlib_nor_scipy_solvers():
    """What a served kernel holds in memory: no matplotlib (~25 MiB) and no scipy.integrate /
    scipy.optimize (~16 MiB) unless a student asks for exports or ``simulate(method="ivp")``;
    the plots, shape-space and energy panels are drawn in the browser."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from saucer_edu.dashboards import Dashboard\n"
        "d = Dashboard()\n"
        "d.charts_toggle.value = True  # every panel open: drawn in the browser\n"
        "d.apply_most_efficient()\n"
        "for p in ('ex1-sine', 'ex3-smooth', 'tumbling', 'ex6-engineering'):\n"
        "    d.apply_preset(p)\n"
        "d.set(phi_hat=1.2, psi=0.4)\n"
        "heavy = sorted({'.'.join(m.split('.')[:2]) for m in sys.modules\n"
        "                if m.split('.')[0] == 'matplotlib'\n"
        "                or m.startswith(('scipy.integrate', 'scipy.optimize'))})\n"
        "print(heavy)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]", out.stdout


def test_projector_mode(dash):
    dash.projector.value = True
    assert "saucer-projector" in dash._dom_classes and dash.view.projector
    check_against_core(dash)


@pytest.mark.parametrize(
    "widget,msg",
    [
        ("gait_mode", {"index": 99}),
        ("robot_mode", {"index": -5}),
        ("units", {"index": "SI"}),
        ("k", {"index": 1.5}),
        ("projector", {"value": [1]}),
    ],
)
def test_forged_choices_are_refused(dash, widget, msg):
    before = dash.state
    w = getattr(dash, widget)
    from_browser(w, msg)
    assert "not allowed" in dash.message.value
    assert dash.state == before
    dash.param_controls["phi_hat"].slider.value = 1.3  # keeps working
    assert dash.state.phi_hat == 1.3


def test_updates_are_synchronous_outside_a_kernel_even_with_a_running_loop():
    """Only a Jupyter kernel defers updates to its loop; a script or a test that happens to
    run an asyncio loop (Playwright's sync API does) still sees every change at once."""
    import asyncio
    import threading

    async def main():
        d = Dashboard(plots=False)
        d.param_controls["phi_hat"].slider.value = 1.2
        assert d.state.phi_hat == 1.2
        check_against_core(d)

    errors: list[BaseException] = []

    def run() -> None:  # a thread of its own: this one may already run a loop (Playwright)
        try:
            asyncio.run(main())
        except BaseException as e:  # noqa: BLE001 - re-raised below
            errors.append(e)

    t = threading.Thread(target=run)
    t.start()
    t.join()
    if errors:
        raise errors[0]


@pytest.mark.slow  # a kernel
def test_query_string_of_a_preheated_kernel_comes_over_voilas_query_socket(monkeypatch):
    """The protocol of ``voila.utils.get_query_string``: the kernel connects to
    ``ws://<ip>:<port><base>voila/query/<kernel id>`` and receives the page's request
    variables once a page takes it -- done here without importing Voila into the kernel."""
    import asyncio
    import json
    import subprocess
    import sys
    import threading

    from websockets.asyncio.server import serve

    seen: list[str] = []
    ready = threading.Event()
    port: list[int] = []

    async def handler(ws):
        seen.append(ws.request.path)
        await ws.send(
            json.dumps({"QUERY_STRING": "preset=ex3-smooth&phi_hat=1.2", "SERVER_NAME": "localhost"})
        )

    async def main():
        async with serve(handler, "127.0.0.1", 0) as server:
            port.append(server.sockets[0].getsockname()[1])
            ready.set()
            while not seen:
                await asyncio.sleep(0.02)
            await asyncio.sleep(0.2)

    t = threading.Thread(target=asyncio.run, args=(main(),), daemon=True)
    t.start()
    assert ready.wait(10)
    env = {
        "VOILA_PREHEAT": "True",
        "VOILA_APP_IP": "127.0.0.1",
        "VOILA_APP_PORT": str(port[0]),
        "VOILA_SERVER_URL": "/base/",
        "VOILA_KERNEL_ID": "abc-123",
    }
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    code = (
        "import sys, os; from saucer_edu.serving.kernel import page_query_string as query_string; "
        "print(query_string(), os.environ['SERVER_NAME'], 'voila' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    t.join(10)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["preset=ex3-smooth&phi_hat=1.2", "localhost", "False"]
    assert seen == ["/base/voila/query/abc-123"]
    monkeypatch.setenv("VOILA_PREHEAT", "False")
    monkeypatch.setenv("QUERY_STRING", "phi_hat=2")
    from saucer_edu.serving.kernel import page_query_string

    assert page_query_string() == "phi_hat=2"


def test_fourier_tabs_build_their_controls_when_first_selected():
    d = Dashboard(query="b1=0.7&a2=0.25")
    a_page, b_page = d.fourier_box.children
    assert [c.name for c in a_page.children] == [f"a{n}" for n in range(1, 7)]
    assert b_page.children == ()  # not sent to the browser until a student opens the tab
    d.fourier_box.selected_index = 1
    assert [c.name for c in b_page.children] == [f"b{n}" for n in range(1, 7)]
    assert b_page.children[0].value == 0.7 and float(b_page.children[0].text) == 0.7
    typed(b_page.children[1], "0.3")  # typing in the new tab drives the app
    assert d.state.b[:2] == (0.7, 0.3) and d.state.a[1] == 0.25
    check_against_core(d)


def test_the_drawing_opens_with_its_description(dash):
    from saucer_edu.dashboards import markup

    assert dash.drawing_box.children == (dash.drawing_toggle,)
    dash.drawing_toggle.value = True
    assert dash.drawing in dash.drawing_box.children
    html = dash.drawing.value
    for symbol in ("ξ, η", "φ", "ψ", "ζ", "σ", "μ₁", "μ₂"):
        assert symbol in html
    if markup._DRAWING.is_file():  # static/robot.svg: the picture with the words as alt
        assert 'alt="Drawing of the robot.' in html and "image/svg+xml;base64," in html
    else:
        assert "not installed" in html
    dash.drawing_toggle.value = False
    assert dash.drawing_box.children == (dash.drawing_toggle,)


def test_readouts_are_sent_to_the_live_region_and_the_strip(dash):
    dash.set(phi_hat=1.2)
    s = dash.summary
    speed = f"{s.speed:.6g}"
    assert speed.replace("-", "\u2212") in dash.view.announce
    assert dash.view.announce.startswith("mean speed")
    # the strip is drawn by the view, over the picture on narrow screens
    labels = [label for label, _ in dash.view.strip]
    assert labels[0].startswith("mean speed") and dash.view.strip[0][1] == speed
    assert any(x.startswith("energy ratio") for x in labels)


def test_drag_control_is_off_by_default_and_shows_the_speed_per_period(dash):
    """Beyond the paper: the drag sliders (0 = ideal fluid) and the readout they bring."""
    assert dash.param_controls["drag_xi"].slider.value == 0.0 and dash.param_controls["drag_eta"].value == 0.0
    assert "saucer-drag-speed" not in dash.readouts.value
    left = next(w for w in dash.children[2].children if "saucer-left" in w._dom_classes)
    drag_box = next(w for w in left.children if "saucer-drag" in w._dom_classes)
    assert (
        dash.param_controls["drag_xi"] in drag_box.children
        and dash.param_controls["drag_eta"] in drag_box.children
    )
    dash.param_controls["drag_xi"].slider.value = 0.05
    dash.param_controls["drag_eta"].slider.value = 0.2
    assert (dash.state.drag_xi, dash.state.drag_eta) == (0.05, 0.2)
    check_against_core(dash)  # the ideal-fluid readouts are unchanged
    s = dash.state
    robot, gait = s.build_robot()[0], s.build_gait()
    drag = se.LinearDrag(0.05, 0.2)
    per = np.hypot(*se.mean_velocity_per_period(robot, gait, s.omega, drag, st.DRAG_PERIODS).T)
    steady = float(np.hypot(*se.steady_mean_velocity(robot, gait, s.omega, drag)))
    shown = numbers(readout(dash, "saucer-drag-speed"))
    assert shown[0] == pytest.approx(per[0], rel=1e-3) and shown[-1] == pytest.approx(steady, rel=1e-3)
    assert "drag_xi=0.05" in dash.readouts.value and "drag_eta=0.2" in dash.readouts.value  # link
    dash.charts_toggle.value = True
    assert "drag" in dash.charts_view.charts()
    typed(dash.param_controls["drag_eta"], "-1")  # refused with a message, app still working
    assert "drag c_η" in dash.message.value and dash.state.drag_eta == 0.2
    dash.set(drag_xi=0.0, drag_eta=0.0)
    assert "saucer-drag-speed" not in dash.readouts.value


# ---- the view's fluid layer (issue 21): hull and body velocity in the view's message -----
@pytest.mark.parametrize("query", ["", "robot=ellipse", "robot=physical", "gait=tumbling"])
def test_the_app_sends_the_hull_and_the_body_velocity(query):
    d = Dashboard(query=query, plots=False)
    robot = d.summary.robot
    hull = se.flow.hull_of(robot)
    assert d.view.flow_hull["semi_axes"] == list(hull.semi_axes)
    assert d.view.flow_hull["text"] == f"The flow is round {hull.source}."
    sent = d.view.trajectory()
    U, V, Om = se.flow.body_velocity(d.summary.trajectory)
    np.testing.assert_array_equal(sent["Ub"], U)
    np.testing.assert_array_equal(sent["Vb"], V)
    np.testing.assert_array_equal(sent["Omega"], Om)
    # the picture with the layer off is as before: the robot's own semi-axes where it has them
    if robot.semi_axes:
        assert d.view.semi_axes == list(robot.semi_axes)


def test_no_ellipse_no_flow_and_a_sentence_saying_why():
    d = Dashboard(query="robot=physical&J_fluid=0", plots=False)
    assert d.view.fields == list(FIELDS)
    text = d.view.flow_hull["text"]
    assert "semi_axes" not in d.view.flow_hull
    assert text == (
        "No flow is drawn: mu1=0.3 and mu2=1.2 differ, so the hull is not a circle, "
        "but J_fluid=0 belongs to a circle: no ellipse has these added masses."
    )
    assert d.view.n_samples > 0  # the app keeps working
