"""Field checks of the spec's dataclasses (:mod:`particula_mj.spec`).

Each check raises :class:`~particula_mj.errors.SpecError` naming the field, the bad value
and what is allowed; :mod:`particula_mj.spec` re-exports :data:`SEED_MAX`.
"""

from __future__ import annotations

import math
from typing import Any

from .errors import SpecError


def _require(name: str, value: Any, ok: bool, allowed: str) -> None:
    if not ok:
        raise SpecError(name, value, allowed)


def _positive(name: str, value: float | None, allow_none: bool = False) -> None:
    if value is None and allow_none:
        return
    _require(name, value, _is_number(value) and value > 0, "must be a finite number > 0")


def _nonnegative(name: str, value: float) -> None:
    _require(name, value, _is_number(value) and value >= 0, "must be a finite number >= 0")


def _is_number(value: Any) -> bool:
    """A finite real number (bools are not numbers here)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _positive_triple(name: str, value: Any) -> None:
    _require(name, value, isinstance(value, (tuple, list)) and len(value) == 3
             and all(_is_number(a) and a > 0 for a in value), "must be three finite numbers > 0")


SEED_MAX = 2**63 - 1
"""Largest seed: seeds are stored as 64-bit integers in pack files."""


def _seed(name: str, value: Any) -> None:
    _require(name, value, isinstance(value, int) and not isinstance(value, bool) and 0 <= value <= SEED_MAX,
             f"must be an integer in [0, 2**63 - 1 = {SEED_MAX}]")


def _choice(name: str, value: Any, options: tuple[str, ...]) -> None:
    _require(name, value, value in options, "must be one of " + ", ".join(repr(o) for o in options))


__all__ = ["SEED_MAX"]
