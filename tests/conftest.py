"""Fixtures of the validation suite (robots, gaits, frequencies from support.py)."""

from __future__ import annotations

import pytest

import saucer_edu as se
from support import GAITS, OMEGAS, ROBOTS


@pytest.fixture(params=list(ROBOTS), ids=list(ROBOTS))
def robot(request) -> se.Robot:
    return ROBOTS[request.param]


@pytest.fixture(params=list(GAITS), ids=list(GAITS))
def gait(request) -> se.ExactGait:
    return GAITS[request.param]


@pytest.fixture(params=OMEGAS, ids=[f"omega={w:.3g}" for w in OMEGAS])
def omega(request) -> float:
    return request.param
