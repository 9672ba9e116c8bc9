"""Output paths checked before any work is done.

A command that cannot write its result should say so in a second, not after a simulation of
minutes. :func:`check_output_file` and :func:`check_output_folder` test a path the way the
writer will use it (suffix, folder, permission to create a file there: a probe file is
created and removed at once) and raise :class:`~particula_mj.spec.SpecError` naming the flag,
the path and the reason.
"""

from __future__ import annotations

import errno
import os
import tempfile
from pathlib import Path

from ..spec import SpecError


def _reason(exc: OSError) -> str:
    if exc.errno in (errno.EACCES, errno.EPERM):
        return "permission denied (read-only or immutable folder?)"
    if exc.errno == errno.EROFS:
        return "the file system is read-only"
    if exc.errno == errno.ENOSPC:
        return "no space left on the device"
    if exc.errno == errno.ENOENT:
        return "the folder does not accept new files"
    return exc.strerror or type(exc).__name__


def _existing_ancestor(folder: Path) -> Path:
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    return folder


def _probe(flag: str, shown: str, folder: Path) -> None:
    """Create and remove a file in ``folder``; SpecError if that fails."""
    if not folder.is_dir():
        raise SpecError(flag, shown, f"{str(folder)!r} is not a folder")
    try:
        fd, name = tempfile.mkstemp(prefix=".particula_mj.", suffix=".probe", dir=folder)
    except OSError as exc:
        raise SpecError(flag, shown, f"cannot write into folder {str(folder)!r}: {_reason(exc)}") from None
    os.close(fd)
    os.unlink(name)


def check_output_file(flag: str, path: str | Path, suffixes: tuple[str, ...] = (),
                      create_parents: bool = False) -> Path:
    """Check that a file can be written at ``path``.

    Args:
        flag: the option that named the path (used in the message), e.g. ``--out``.
        path: the output file.
        suffixes: allowed suffixes, lower case with the dot (empty: any).
        create_parents: the writer creates missing folders; then the nearest existing one
            must be writable, else the parent folder must exist.

    Returns:
        ``path`` as a Path.
    """
    shown, path = str(path), Path(path)
    if suffixes and path.suffix.lower() not in suffixes:
        raise SpecError(flag, shown, f"must end in {' or '.join(suffixes)}")
    if path.is_dir():
        raise SpecError(flag, shown, "is a folder; give a file name inside it")
    parent = path.parent
    if not parent.exists() and not create_parents:
        raise SpecError(flag, shown, f"folder {str(parent)!r} does not exist")
    _probe(flag, shown, _existing_ancestor(parent))
    return path


def check_output_folder(flag: str, path: str | Path) -> Path:
    """Check that files can be written into folder ``path`` (created by the writer if missing)."""
    shown, path = str(path), Path(path)
    if path.exists() and not path.is_dir():
        raise SpecError(flag, shown, "is a file, not a folder")
    _probe(flag, shown, _existing_ancestor(path))
    return path


__all__ = ["check_output_file", "check_output_folder"]
