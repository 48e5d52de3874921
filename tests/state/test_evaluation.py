"""The app's evaluation (``saucer_edu.state.evaluation``): what the view's fluid layer gets."""

from __future__ import annotations

import numpy as np

import saucer_edu as se
from saucer_edu import state as st


def test_the_state_says_which_hull_and_gives_the_body_velocity():
    s = st.evaluate(st.AppState(robot="ellipse"))
    hull, vel = s.flow_layer
    assert hull["semi_axes"] == list(s.robot.semi_axes) == list(s.drawn_semi_axes)
    assert hull["text"].startswith("The flow is round the robot's own ellipse, semi-axes 1.5 along ξ")
    for got, want in zip(vel, se.flow.body_velocity(s.trajectory), strict=True):
        np.testing.assert_array_equal(got, want)
    none, vel = st.evaluate(st.AppState(robot="physical").replace(mu2=0.3)).flow_layer
    assert vel is None and none["text"].startswith("No flow is drawn: mu1 = mu2 = 0.3 is a circle")
