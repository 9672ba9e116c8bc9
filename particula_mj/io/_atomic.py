"""The one atomic writer: every file the package writes goes through :func:`atomic_path`.

The content goes to a temporary file in the destination's folder (same suffix, so writers
that look at it, numpy's ``.npy`` or trimesh's format, behave as for the final name), is
flushed to disk (``fsync``) and renamed over the destination (``os.replace``, atomic on one
file system). On any error, or an interrupt, the temporary file is removed: a reader sees the
old file or the complete new one, never a truncated file under the final name.

    with atomic_path("pack.h5") as tmp:          # h5py, np.save, tifffile.imwrite, mesh.export
        with h5py.File(tmp, "w") as f: ...
    write_text("spec.toml", text)                # text (TOML, JSON, Results.dat)
    write_bytes("pack.png", png)                 # bytes (PNG)

``keep=True`` starts the temporary file as a copy of an existing destination, for writers
that add to a file (HDF5 opened with mode 'a').
"""

from __future__ import annotations

import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


@contextmanager
def atomic_path(path: str | Path, keep: bool = False) -> Iterator[Path]:
    """A temporary path beside ``path`` to write to; renamed over ``path`` when the block ends
    without an error, removed otherwise.

    Args:
        path: the destination file; its folder must exist.
        keep: start from a copy of ``path`` when it exists (for writers that append).

    Yields:
        The temporary file's path (it exists, empty or the copy).
    """
    path = Path(path)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=f".part{path.suffix}")
    os.close(fd)
    tmp = Path(name)
    try:
        if keep and path.exists():
            shutil.copyfile(path, tmp)
        yield tmp
        _fsync(tmp)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp made it private; a file as open() makes it
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically. Returns the path."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return Path(path)


def write_text(path: str | Path, text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically (``\\n`` line ends on every platform). Returns the path."""
    with atomic_path(path) as tmp:
        with open(tmp, "w", encoding=encoding, newline="\n") as fh:
            fh.write(text)
    return Path(path)


__all__ = ["atomic_path", "write_bytes", "write_text"]
