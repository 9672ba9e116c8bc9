"""PNG files from RGB(A) images, with numpy and zlib only."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np


def _to_uint8(img: np.ndarray) -> np.ndarray:
    return np.clip(np.round(img * 255), 0, 255).astype(np.uint8)


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an RGB(A) uint8 image as PNG (zlib, per-row adaptive filters; no extra packages).

    Args:
        path: output file.
        image: (h, w, 3) or (h, w, 4) uint8 (float images in [0, 1] are converted).

    Returns:
        The path written.
    """
    img = np.asarray(image)
    if img.dtype != np.uint8:
        img = _to_uint8(np.asarray(img, float))
    if img.ndim != 3 or img.shape[2] not in (3, 4):
        raise ValueError(f"image shape {img.shape}: must be (h, w, 3) or (h, w, 4)")
    h, w, c = img.shape
    raw = img.reshape(h, w * c).astype(np.int16)
    left = np.zeros_like(raw)
    left[:, c:] = raw[:, :-c]
    up = np.zeros_like(raw)
    up[1:] = raw[:-1]
    upleft = np.zeros_like(raw)
    upleft[1:, c:] = raw[:-1, :-c]
    p = left + up - upleft
    pa, pb, pc = np.abs(p - left), np.abs(p - up), np.abs(p - upleft)
    paeth = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, up, upleft))
    cands = np.stack([raw, raw - left, raw - up, raw - (left + up) // 2, raw - paeth]) % 256
    cost = np.abs(cands.astype(np.int8).astype(np.int32)).sum(axis=2)        # (5, h)
    best = cost.argmin(axis=0)
    rows = cands[best, np.arange(h)].astype(np.uint8)
    data = np.column_stack([best.astype(np.uint8), rows]).tobytes()

    def chunk(tag: bytes, payload: bytes) -> bytes:
        return struct.pack(">I", len(payload)) + tag + payload + struct.pack(">I", zlib.crc32(tag + payload))

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2 if c == 3 else 6, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(data, 9)) + chunk(b"IEND", b""))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    from ..io._atomic import write_bytes

    return write_bytes(path, png)
