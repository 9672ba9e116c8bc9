"""The package's two ways to fail, one hierarchy for every backend.

* :class:`SpecError` (a ``ValueError``): the input is wrong; the message names the field, the
  value and what is allowed. The CLI prints one line and exits 2.
* :class:`RunFailed` (a ``RuntimeError``) and its subclasses: the input was valid but the run
  did not produce a sound pack. The CLI prints one line and exits 1.

Both survive pickling, so a worker process's error reaches the caller of a process pool
intact. This module imports nothing, so every layer (the MJX device side included) can use it.
"""

from __future__ import annotations

from typing import Any


class SpecError(ValueError):
    """A bad value in a spec: names the field, the value and what is allowed."""

    def __init__(self, field_name: str, value: Any, allowed: str):
        self.field = field_name
        self.value = value
        self.allowed = allowed
        super().__init__(f"{field_name} = {value!r}: {allowed}")

    def __reduce__(self):  # picklable: a worker process's error reaches the caller intact
        return SpecError, (self.field, self.value, self.allowed)

    def prefixed(self, prefix: str) -> "SpecError":
        return SpecError(f"{prefix}.{self.field}" if prefix else self.field, self.value, self.allowed)


class RunFailed(RuntimeError):
    """A valid spec whose run did not produce a sound pack."""


class LayerNotSettled(RunFailed):
    """A layer (or a batch of worlds) did not come to rest within solver.max_layer_time."""


class SimulationDiverged(RunFailed):
    """The state became NaN/Inf, MuJoCo reported bad accelerations, or a grain left the
    container while stepping (CPU), or a world's state became NaN/Inf (MJX)."""


class BudgetOverflow(RunFailed):
    """A MuJoCo Warp run outgrew a budget; the message names the budget to raise."""


class ContainerFull(RunFailed):
    """The pile reached the top of the walls before the layer was deposited."""

    def __init__(self, pile_top: float, ceiling: float):
        self.pile_top, self.ceiling = pile_top, ceiling
        super().__init__(f"the pile ({pile_top:.4g} m) reached the top of the container walls ({ceiling:.4g} m) "
                         f"before every grain was released: enlarge container.size, set container.auto_size = true "
                         f"or raise container.estimated_porosity")

    def __reduce__(self):  # picklable across the process pool
        return ContainerFull, (self.pile_top, self.ceiling)


__all__ = ["SpecError", "RunFailed", "LayerNotSettled", "SimulationDiverged", "BudgetOverflow", "ContainerFull"]
