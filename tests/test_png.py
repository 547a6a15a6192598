"""flightdyn._png: the explorers' PNG frames decode to the pixels matplotlib would send."""

import io

import numpy as np
import pytest
from matplotlib.backends.backend_webagg_core import FigureCanvasWebAggCore, FigureManagerWebAgg
from matplotlib.figure import Figure
from PIL import Image

from flightdyn import _png


def _decode(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))


def test_encode_rgba_round_trips_through_pillow():
    rng = np.random.default_rng(7)
    rgba = rng.integers(0, 256, size=(37, 53, 4), dtype=np.uint8)
    for level in (0, 1, 9):
        png = _png.encode_rgba(rgba, level)
        assert png.startswith(b"\x89PNG\r\n\x1a\n")
        np.testing.assert_array_equal(_decode(png), rgba)


def test_encode_rgba_names_a_wrong_array():
    with pytest.raises(ValueError, match=r"encode_rgba: expected \(h, w, 4\) uint8"):
        _png.encode_rgba(np.zeros((4, 4, 3), dtype=np.uint8))
    with pytest.raises(ValueError, match="float64"):
        _png.encode_rgba(np.zeros((4, 4, 4)))


def _canvas():
    fig = Figure(figsize=(3, 2), dpi=50)
    canvas = FigureCanvasWebAggCore(fig)
    FigureManagerWebAgg(canvas, 1)  # draw() refreshes its (here: no) browser views
    ax = fig.add_subplot()
    (line,) = ax.plot([0, 1], [0, 1])
    return canvas, line


def test_diff_frame_sends_what_matplotlib_sends():
    """Full frame first, then a diff frame: the same pixels and image mode as
    matplotlib's own get_diff_image, frame by frame."""
    ours, line_a = _canvas()
    theirs, line_b = _canvas()
    for y1 in (1.0, 0.4, 0.4):  # a change, then none (an all-transparent diff)
        for canvas, line in ((ours, line_a), (theirs, line_b)):
            line.set_ydata([0, y1])
            canvas.draw()
            assert canvas._png_is_old
        frames = [_png.diff_frame(ours), theirs.get_diff_image()]
        assert ours._current_image_mode == theirs._current_image_mode
        np.testing.assert_array_equal(_decode(frames[0]), _decode(frames[1]))
        assert _png.diff_frame(ours) is None  # no new frame until the next draw
    assert ours._current_image_mode == "diff"


def test_diff_frame_leaves_other_canvases_to_their_own_method():
    class NotWebAgg:
        _png_is_old = True

    assert _png.diff_frame(NotWebAgg()) is None
