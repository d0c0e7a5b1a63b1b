"""Screenshot encodings for the logs, and conversion for whatever shows them to people.

A rollout that logs every step spends most of its time encoding frames, so the format
is a choice (``--screenshot-format``), recorded in the run manifest. Every format here
is lossless and decodes with plain Pillow, so ``datasets.Image`` reads each of them:

- ``qoi``: the fastest to write (the ``qoi`` package, 10 times faster than PNG) and
  the smallest in a log: the shards' zstd compression
  (:data:`cua_bench.logs.tables.IPC_OPTIONS`), which spans an episode's frames, packs
  its byte-aligned runs to a fifth of a PNG. Plain Pillow decodes it slowly (50 ms a
  frame); :func:`decode_screenshot` uses the ``qoi`` package (under 1 ms).
- ``tga``: run-length-encoded TGA, three times faster than PNG and, in a log, a
  quarter of its size; plain Pillow decodes it fast.
- ``webp``: lossless WebP at its fastest effort: the smallest as a file on its own
  (a third of a PNG), a little faster than PNG.
- ``png``: level 1 deflate, the format of logs written before this choice existed.

``benchmarks/bench_screenshots.py`` measures them side by side. The Hub viewer, a web
page and model APIs want PNG, WebP or JPEG: :func:`viewable` converts anything else.
"""

from __future__ import annotations

import io
from typing import Any

import numpy as np
from PIL import Image

from cua_bench.vocabulary import DEFAULT_SCREENSHOT_FORMAT, SCREENSHOT_FORMATS

PNG_COMPRESS_LEVEL = 1  # fast: screenshots are flat UI colours that compress well anyway
VIEWABLE = ("png", "webp", "jpeg")
"""Formats browsers, the Hub viewer and model APIs all display."""

_MAGIC = (
    (b"\x89PNG\r\n\x1a\n", "png"),
    (b"\xff\xd8\xff", "jpeg"),
    (b"BM", "bmp"),
    (b"GIF8", "gif"),
    (b"qoif", "qoi"),
)


def _qoi() -> Any:
    import qoi

    return qoi


def _image(frame: Any) -> Image.Image:
    if isinstance(frame, Image.Image):
        return frame if frame.mode in ("RGB", "RGBA", "L") else frame.convert("RGB")
    return Image.fromarray(np.asarray(frame, dtype=np.uint8))


def encode_screenshot(frame: Any, fmt: str = DEFAULT_SCREENSHOT_FORMAT) -> bytes:
    """``frame`` (a PIL image or an HxWx3 uint8 array) encoded losslessly as ``fmt``."""
    if fmt == "qoi":
        pixels = frame if isinstance(frame, np.ndarray) else np.asarray(_image(frame))
        if pixels.dtype != np.uint8 or pixels.ndim != 3 or pixels.shape[2] not in (3, 4):
            pixels = np.asarray(_image(pixels).convert("RGB"))
        return bytes(_qoi().encode(np.ascontiguousarray(pixels)))
    img = _image(frame)
    buf = io.BytesIO()
    if fmt == "png":
        img.save(buf, "PNG", compress_level=PNG_COMPRESS_LEVEL)
    elif fmt == "webp":
        # method 1 / quality 0: the fastest lossless effort, still about 3x smaller
        # than PNG level 1 on sim frames (method 4, Pillow's default, is 2x slower)
        img.save(buf, "WEBP", lossless=True, method=1, quality=0, exact=True)
    elif fmt == "tga":
        img.save(buf, "TGA", compression="tga_rle")
    else:
        raise ValueError(
            f"unknown screenshot format {fmt!r} (one of {', '.join(SCREENSHOT_FORMATS)})"
        )
    return buf.getvalue()


def png_bytes(frame: Any) -> bytes:
    """PNG of an observation frame (a PIL image or an HxWx3 uint8 array)."""
    return encode_screenshot(frame, "png")


def _is_tga(data: bytes) -> bool:
    """TGA has no signature: a header with no colour map, true-colour (raw or RLE) at
    24 or 32 bits, the kind this module writes."""
    return len(data) >= 18 and data[1] == 0 and data[2] in (2, 10) and data[16] in (24, 32)


def image_format(data: bytes) -> str | None:
    """The format of encoded image bytes by their signature (``png``, ``webp``,
    ``jpeg``, ``bmp``, ``gif``, ``qoi``, ``tga``), None when unknown."""
    if data[:4] == b"RIFF" and data[8:12] == b"WEBP":
        return "webp"
    if _is_tga(data):
        return "tga"
    for magic, name in _MAGIC:
        if data.startswith(magic):
            return name
    return None


def decode_screenshot(data: bytes) -> Image.Image:
    """Encoded frame bytes as an RGB image. QOI goes through the ``qoi`` package (Pillow
    reads QOI too, but 50 times slower), after the same size check Pillow makes against
    decompression bombs; every other format through Pillow. Raises ``ValueError`` (or
    Pillow's ``UnidentifiedImageError``, an ``OSError``) for bytes that are no image."""
    if data[:4] == b"qoif":
        if len(data) < 14:
            raise ValueError("truncated QOI header")
        width, height = int.from_bytes(data[4:8], "big"), int.from_bytes(data[8:12], "big")
        limit = Image.MAX_IMAGE_PIXELS
        if limit is not None and width * height > 2 * limit:
            raise Image.DecompressionBombError(
                f"QOI image of {width}x{height} pixels is over the limit of {2 * limit}"
            )
        try:
            pixels = _qoi().decode(data)
        except Exception as err:  # the C decoder's own errors
            raise ValueError(f"not a readable QOI image ({err})") from None
        return Image.fromarray(pixels).convert("RGB")
    with Image.open(io.BytesIO(data)) as img:
        return img.convert("RGB")


def viewable(data: bytes) -> bytes:
    """``data`` as is when browsers and model APIs show it (PNG, WebP, JPEG), else
    decoded and re-encoded as PNG (a ``qoi`` or ``tga`` log frame, say)."""
    if image_format(data) in VIEWABLE:
        return data
    return png_bytes(decode_screenshot(data))
