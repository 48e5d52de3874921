"""What the view's fluid layer gets from the kernel: the body's velocity in body axes as extra
rows of the trajectory (``saucer_edu.widgets.view.FLOW_FIELDS``) and the hull (trait ``flow_hull``),
in the same one message as the trajectory; no flow, and a sentence saying why, when no
ellipse has the robot's added masses. The flow itself is computed in the browser
(tests/test_engine_flow.py checks it equal to ``hull_flow``)."""

from __future__ import annotations

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu.core import kinematics as kin
from saucer_edu.dashboards import Dashboard
from saucer_edu.widgets.view import FIELDS, FLOW_FIELDS, SaucerView


def test_body_velocity_is_the_lab_velocity_turned_into_body_axes():
    robot = se.Robot.from_ellipse(aspect=2.5)
    tr = se.simulate(robot, se.Zigzag(psi=0.3, phi_hat=1.2, b={1: 0.5}), omega=1.3, periods=1,
                     samples=101)
    U, V, Om = se.flow.body_velocity(tr)
    back = kin.rotate(tr.phi, U, V)
    np.testing.assert_allclose(back[0], tr.U, rtol=0, atol=1e-14)
    np.testing.assert_allclose(back[1], tr.V, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(Om, tr.Omega)
    # the same motion turned by an angle has the same body velocity
    assert np.hypot(U, V) == pytest.approx(np.hypot(tr.U, tr.V), rel=1e-13)
    with pytest.raises(ValueError, match="trajectory"):
        se.flow.body_velocity("not a trajectory")


def test_the_view_sends_the_rows_in_the_one_message():
    view = SaucerView()
    messages = []
    view._send = lambda msg, buffers=None: messages.append((msg, buffers))
    n = 40
    t = np.linspace(0, 1, n)
    rows = [t] + [np.sin(k * t) for k in range(1, len(FIELDS))]
    vel = (np.cos(t), np.sin(t), 0.5 + t)
    view.set_trajectory(*rows, period=1.0, body_velocity=vel,
                        flow_hull={"semi_axes": [1.0, 0.5], "text": "The flow is round it."})
    assert len(messages) == 1 and "flow_hull" in messages[0][0]["state"]
    assert view.fields == [*FIELDS, *FLOW_FIELDS]
    back = view.trajectory()
    for name, row in zip(FLOW_FIELDS, vel, strict=True):
        np.testing.assert_array_equal(back[name], row)
    with pytest.raises(ValueError, match="body_velocity Vb"):
        view.set_trajectory(*rows, period=1.0, body_velocity=(vel[0], vel[1][:-1], vel[2]))
    with pytest.raises(ValueError, match="body_velocity Omega"):
        view.set_trajectory(*rows, period=1.0, body_velocity=(vel[0], vel[1], vel[2] * np.nan))
    view.set_trajectory(*rows, period=1.0)  # without: the rows are gone
    assert view.fields == list(FIELDS)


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
    assert text == ("No flow is drawn: mu1=0.3 and mu2=1.2 differ, so the hull is not a circle, "
                    "but J_fluid=0 belongs to a circle: no ellipse has these added masses.")
    assert d.view.n_samples > 0  # the app keeps working


def test_the_state_says_which_hull_and_gives_the_body_velocity():
    from saucer_edu import state as st

    s = st.evaluate(st.AppState(robot="ellipse"))
    hull, vel = s.flow_layer
    assert hull["semi_axes"] == list(s.robot.semi_axes) == list(s.drawn_semi_axes)
    assert hull["text"].startswith("The flow is round the robot's own ellipse, semi-axes 1.5 along ξ")
    for got, want in zip(vel, se.flow.body_velocity(s.trajectory), strict=True):
        np.testing.assert_array_equal(got, want)
    none, vel = st.evaluate(st.AppState(robot="physical").replace(mu2=0.3)).flow_layer
    assert vel is None and none["text"].startswith("No flow is drawn: mu1 = mu2 = 0.3 is a circle")
