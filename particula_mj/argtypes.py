"""Value types for the command line: numbers checked against their allowed range.

Each is an argparse ``type=``: a bad value becomes argparse's usage error, which the CLI
prints as one line naming the option, the value and what is allowed, with exit code 2.
"""

from __future__ import annotations

import argparse
import math

from .spec import SEED_MAX


def _number(text: str, kind: type) -> float | int:
    try:
        value = kind(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not {'an integer' if kind is int else 'a number'}") from None
    if kind is float and not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} must be a finite number")
    return value


def positive_float(text: str) -> float:
    """A finite number > 0."""
    value = _number(text, float)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{text!r} must be > 0")
    return value


def nonnegative_float(text: str) -> float:
    """A finite number >= 0."""
    value = _number(text, float)
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r} must be >= 0")
    return value


def positive_int(text: str) -> int:
    """An integer >= 1."""
    value = _number(text, int)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r} must be an integer >= 1")
    return value


def seed(text: str) -> int:
    """An integer in [0, 2**63 - 1] (seeds are stored as 64-bit integers)."""
    value = _number(text, int)
    if not 0 <= value <= SEED_MAX:
        raise argparse.ArgumentTypeError(f"{text!r} must be an integer in [0, 2**63 - 1]")
    return value


__all__ = ["positive_float", "nonnegative_float", "positive_int", "seed"]
