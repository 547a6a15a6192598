import os

import pytest
from hypothesis import settings

import flightdyn as fd

# CI runs the property tests with a fixed seed (a red CI must be reproducible); locally
# they explore new examples every run.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")


@pytest.fixture(scope="session")
def b747():
    return fd.load_aircraft("b747")


@pytest.fixture(scope="session")
def fc2(b747):
    """Boeing 747, condition 2: the notes' worked example (M = 0.25, sea level)."""
    return b747.condition(2)
