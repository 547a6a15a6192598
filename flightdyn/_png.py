"""PNG frames for the explorers: the figure's pixels as they go to the browser.

Every slider move sends one frame. matplotlib's web canvas (which ipympl uses) sends a
*diff* frame: the new RGBA buffer with every unchanged pixel made transparent, encoded
by Pillow at its default settings. On these machines that encoding was the largest
single cost of a move: 60 ms for a 1060 x 700 frame of which 1.4 % of the pixels had
changed (Pillow tries five row filters per row and deflates at level 6). A frame that
is almost all zeros gains nothing from the filters: written with filter 0 ("none") and
deflated at level 1 the same frame took 17 ms and was 51 KB instead of 44 KB.

:func:`encode_rgba` is that encoder (the PNG format in a dozen lines: signature, IHDR,
one IDAT, IEND); :func:`diff_frame` is matplotlib's ``get_diff_image`` with it.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np

_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _chunk(kind: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def encode_rgba(rgba, level: int = 1) -> bytes:
    """PNG bytes of an (height, width, 4) uint8 RGBA image, every row with filter 0.

    Parameters
    ----------
    rgba : array_like of uint8, shape (h, w, 4)
    level : int
        zlib compression level, 0-9.
    """
    a = np.asarray(rgba)
    if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] != 4:
        raise ValueError(f"encode_rgba: expected (h, w, 4) uint8 pixels, got {a.dtype} {a.shape}")
    h, w, _ = a.shape
    rows = np.empty((h, 4 * w + 1), dtype=np.uint8)
    rows[:, 0] = 0  # filter type 0 for every scanline
    rows[:, 1:] = a.reshape(h, 4 * w)
    header = struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)  # 8-bit RGBA, no interlace
    return (_SIGNATURE + _chunk(b"IHDR", header)
            + _chunk(b"IDAT", zlib.compress(rows.tobytes(), level)) + _chunk(b"IEND", b""))


_DIFF_ATTRS = ("_png_is_old", "_force_full", "_last_buff", "set_image_mode", "get_renderer")


def diff_frame(canvas) -> bytes | None:
    """The next frame of a matplotlib web canvas, as ``get_diff_image`` makes it.

    The same decisions as matplotlib's ``FigureCanvasWebAggCore.get_diff_image``
    (full frame after a resize or with transparent pixels, else only the changed
    pixels; the buffer is kept for the next diff), encoded by :func:`encode_rgba`.

    Returns
    -------
    bytes or None
        None when there is no new frame, or when ``canvas`` lacks the attributes this
        was written against (then the caller uses the canvas's own method).
    """
    if not all(hasattr(canvas, name) for name in _DIFF_ATTRS) or not canvas._png_is_old:
        return None
    pixels = np.asarray(canvas.get_renderer().buffer_rgba())
    buff = pixels.view(np.uint32).squeeze(2)  # one uint32 per pixel: one comparison
    if (canvas._force_full or buff.shape != canvas._last_buff.shape
            or (pixels[:, :, 3] != 255).any()):
        canvas.set_image_mode("full")
        output = buff
    else:
        canvas.set_image_mode("diff")
        output = np.where(buff != canvas._last_buff, buff, 0)
    canvas._last_buff = buff.copy()
    canvas._force_full = False
    canvas._png_is_old = False
    return encode_rgba(output.view(np.uint8).reshape((*output.shape, 4)))
