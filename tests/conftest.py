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


@pytest.fixture(scope="session")
def arrow_at():
    """arrow_at(arrow, tail, head): does a FancyArrowPatch run from ``tail`` to ``head``
    (x, y) [data units]? Its path (``get_path()``, data coordinates) must equal the path
    of an arrow drawn in the same style on the same axes between those points (the plots
    draw '-|>' arrows with shrinkA = shrinkB = 0; matplotlib pulls the head back by
    about half its line width, so no vertex sits exactly at ``head``)."""
    import numpy as np
    from matplotlib.patches import FancyArrowPatch
    from matplotlib.path import Path

    def vertices(arrow):
        p = arrow.get_path()
        return p.vertices[p.codes != Path.CLOSEPOLY]  # a CLOSEPOLY vertex is ignored

    def at(arrow, tail, head) -> bool:
        ref = arrow.axes.add_patch(FancyArrowPatch(
            tuple(tail), tuple(head), arrowstyle=arrow.get_arrowstyle(),
            mutation_scale=arrow.get_mutation_scale(), shrinkA=0, shrinkB=0,
            lw=arrow.get_linewidth()))
        try:  # both drawn at the figure's dpi (the head's size is in points)
            fig = arrow.figure
            fig.canvas.draw()
            fig.draw_artist(arrow)
            a, b = vertices(arrow), vertices(ref)
        finally:
            ref.remove()
        return a.shape == b.shape and bool(np.allclose(a, b, rtol=0, atol=1e-9))

    return at
