import pytest

import flightdyn as fd


@pytest.fixture(scope="session")
def b747():
    return fd.load_aircraft("b747")


@pytest.fixture(scope="session")
def fc2(b747):
    """Boeing 747, condition 2: the notes' worked example (M = 0.25, sea level)."""
    return b747.condition(2)
