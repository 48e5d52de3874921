"""Fixtures of the dashboard tests."""

from __future__ import annotations

import pytest

from saucer_edu.dashboards import Dashboard


@pytest.fixture
def dash() -> Dashboard:
    return Dashboard(plots=False)
