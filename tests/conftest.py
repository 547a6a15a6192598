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


@pytest.fixture(scope="session")
def lon(fc2):
    """Longitudinal plant of condition 2, states (u, w, q, theta) (Eqs. 5.37-5.47).

    A StateSpace is frozen with read-only arrays, so one per session is safe to share."""
    return fd.longitudinal(fc2)


@pytest.fixture(scope="session")
def lat(fc2):
    """Lateral/directional plant of condition 2, states (v, p, phi, r) (Eqs. 5.78-5.86)."""
    return fd.lateral(fc2)


@pytest.fixture(scope="session")
def locus_steps():
    """The steps a locus plot's branches draw: (starts (K, 2), RGBA colours (K, 4)).

    A LocusPlot draws each branch as polylines, one per run of a mode name, sharing end
    points; this undoes that: step k of branch j (from eigenvalues[k, j]) is row
    j * (N - 1) + k, coloured as the polyline that holds it.
    """
    import numpy as np

    def steps(branches):
        starts, colors = [], []
        for line, color in zip(branches.get_segments(), branches.get_colors()):
            line = np.asarray(line)
            starts.extend(line[:-1])
            colors.extend([color] * (len(line) - 1))
        return np.array(starts), np.array(colors)

    return steps
