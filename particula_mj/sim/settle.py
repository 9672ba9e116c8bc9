"""THE settle loop: step in ticks until every live grain is at rest (pour, shake and press use it).

A tick is :data:`TICK_SECONDS` of simulated time (whole timesteps, :func:`tick_steps`). The
rest test: every live (released, not cemented) grain slower than ``solver.settle_speed`` at
:data:`SETTLE_CHECKS` tick ends in a row, and at least ``min_time`` s simulated. A phase may
add its own condition (the lid: still) and hooks before and after each tick (shaking, the lid's
force ramp, a penetration record). :class:`Progress` is the optional terminal bar: released
grains while pouring, the fastest grain against the settle speed while settling.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Callable

from ..errors import LayerNotSettled
from ..plan.presets import SolverOptions
from .cpu import RELEASED, Simulation

TICK_SECONDS = 0.01
"""Simulated time between release/settle checks, s."""
SETTLE_CHECKS = 3
"""Consecutive checks below the settle speed that count as 'at rest'."""


def show_progress(progress: bool | str) -> bool:
    """Whether to draw a bar: ``True`` on a terminal only, ``'always'`` also into a pipe or file."""
    return progress == "always" or (progress is True and sys.stderr.isatty())


@dataclass
class Progress:
    """The terminal bar of a build, on stderr (see :func:`show_progress`).

    While grains are released it counts released grains against the total; while a phase
    settles it shows how far the fastest grain has come down towards the settle speed, on a
    log scale from the first speed of the phase (0 %) to the settle speed (100 %), with both
    speeds in m/s.
    """

    total: int
    enabled: bool | str

    def __post_init__(self):
        self.bar = None
        self._settling: tuple[str, float] | None = None  # (phase, fastest speed when it began)
        if show_progress(self.enabled):
            from tqdm import tqdm

            self.bar = tqdm(total=self.total, unit="grain", desc="pouring", leave=False, file=sys.stderr)

    def update(self, released: int, sim_time: float, energy: float, phase: str) -> None:
        """Grains released so far (pour), or a phase without a settle speed (shaking)."""
        if self.bar is not None:
            self._settling = None
            self.bar.total, self.bar.bar_format = self.total, None
            self.bar.n = released
            self.bar.set_description(phase)
            self.bar.set_postfix_str(f"t={sim_time:.2f}s KE={energy:.2e}J", refresh=False)
            self.bar.refresh()

    def settling(self, phase: str, max_speed: float, settle_speed: float, sim_time: float) -> None:
        """The fastest live grain against the settle speed, m/s."""
        if self.bar is None:
            return
        self.bar.set_description(f"{phase}: settling", refresh=False)
        self.bar.set_postfix_str(f"fastest {max_speed:.3g} m/s, settle {settle_speed:.3g} m/s, t={sim_time:.2f}s",
                                 refresh=False)
        if self._settling is None or self._settling[0] != phase:
            self._settling = (phase, max(max_speed, settle_speed))
            self.bar.bar_format = "{l_bar}{bar}| {elapsed}{postfix}"
            self.bar.reset(total=100)
        start = self._settling[1]
        done = 1.0 if max_speed <= settle_speed or start <= settle_speed else \
            math.log(start / max_speed) / math.log(start / settle_speed)
        self.bar.n = int(round(100 * min(max(done, 0.0), 1.0)))
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def tick_steps(opts: SolverOptions) -> int:
    """Timesteps in one tick (at least one)."""
    return max(1, int(round(TICK_SECONDS / opts.timestep)))


def report(sim: Simulation, progress: Progress | None, phase: str) -> None:
    """Update the progress bar (if any) with the released grains, time and kinetic energy."""
    if progress is not None:
        progress.update(int((sim.status >= RELEASED).sum()), sim.data.time, sim.kinetic_energy(), phase)


@dataclass(frozen=True)
class Settled:
    """Outcome of :func:`settle`.

    Attributes:
        at_rest: the rest test passed (False: ``max_time`` ran out).
        time: simulated seconds spent.
        max_speed: fastest live grain at the last tick, m/s.
    """

    at_rest: bool
    time: float
    max_speed: float


def settle(sim: Simulation, min_time: float, max_time: float, label: str, progress: Progress | None = None,
           on_tick: Callable[[Simulation], None] | None = None,
           after_tick: Callable[[Simulation], None] | None = None,
           still: Callable[[], bool] | None = None) -> Settled:
    """Step in ticks until at rest (see the module docstring) or ``max_time`` s have passed.

    Args:
        sim: the simulation.
        min_time: shortest time, simulated s.
        max_time: the loop gives up after this many simulated s.
        label: the phase, for the progress bar.
        progress: optional progress bar.
        on_tick: callable(sim) run before each tick (shaking, lid control...).
        after_tick: callable(sim) run after each tick, before the rest test.
        still: extra rest condition, checked with the speeds at each tick end.

    Returns:
        Whether it came to rest, the time spent and the last fastest speed.
    """
    nstep = tick_steps(sim.opts)
    t0 = sim.data.time
    calm = 0
    while True:
        if on_tick is not None:
            on_tick(sim)
        sim.step(nstep)
        if after_tick is not None:
            after_tick(sim)
        live = sim.live()
        vmax = float(sim.speeds(live).max()) if len(live) else 0.0
        calm = calm + 1 if vmax < sim.opts.settle_speed and (still is None or still()) else 0
        elapsed = sim.data.time - t0
        if progress is not None:
            progress.settling(label, vmax, sim.opts.settle_speed, sim.data.time)
        if calm >= SETTLE_CHECKS and elapsed >= min_time:
            return Settled(True, elapsed, vmax)
        if elapsed > max_time:
            return Settled(False, elapsed, vmax)


def run_until_rest(sim: Simulation, min_time: float, max_time: float, label: str,
                   progress: Progress | None = None, on_tick=None) -> dict:
    """:func:`settle`, and a layer that does not come to rest is an error.

    Returns:
        diagnostics: simulated time, final max speed, kinetic energy.

    Raises:
        LayerNotSettled: after ``max_time`` simulated seconds.
    """
    out = settle(sim, min_time, max_time, label, progress, on_tick)
    if not out.at_rest:
        raise LayerNotSettled(
            f"{label}: not at rest after {out.time:.2f} s simulated (fastest grain {out.max_speed:.3g} m/s, settle "
            f"speed {sim.opts.settle_speed:.3g} m/s): raise solver.max_layer_time, or use preset 'accurate' / a "
            f"smaller solver.timestep if grains keep jittering")
    return {"time": out.time, "max_speed": out.max_speed, "kinetic_energy": sim.kinetic_energy()}


__all__ = ["TICK_SECONDS", "SETTLE_CHECKS", "Progress", "tick_steps", "report", "Settled", "settle",
           "run_until_rest"]
